"""actpoly: exact actuation, feasible and contact wrench polytopes of legged robots.

numpy arrays in and out; points are columns everywhere (3 x n forces and
positions, 6 x n wrenches, 2 x n region vertices), and where a list of
points is expected an n x 3 (n x 6, n x 2) array is read as rows when that
is the only reading. Units are SI: m, N, N m, kg, rad. Bad values raise
ValueError with the library's message (the argument and the value), a wrong
type TypeError. `help(actpoly.compute_fwp)` and docs/python.md say the rest.
"""
import json as _json

from . import _arguments, _notebook
from ._actpoly import *  # noqa: F401,F403
from ._actpoly import _analyze_scenario_json, _check_trajectory_file_json, _save_scenario_json, _scenario_json, _view

_arguments.explain_module(globals())
_notebook.install(Region, Conversion)  # noqa: F405


def analyze_scenario(path):
    """Analyses a scenario file, as `actpoly analyze PATH` does.

    Parameters
    ----------
    path : str
        The scenario file (docs/scenario.md).

    Returns
    -------
    dict
        The RESULT.json document of docs/scenario.md.
    """
    return _json.loads(_analyze_scenario_json(path))


def check_trajectory_file(path):
    """Checks a trajectory file, as `actpoly trajectory PATH` does.

    Parameters
    ----------
    path : str
        The trajectory file (docs/trajectory.md).

    Returns
    -------
    dict
        The RESULT.json document of docs/trajectory.md.
    """
    return _json.loads(_check_trajectory_file_json(path))


def load_scenario(path):
    """Reads and validates a scenario file.

    Parameters
    ----------
    path : str
        The scenario file (docs/scenario.md).

    Returns
    -------
    dict
        The scenario with every default written out.
    """
    return _json.loads(_scenario_json(path))


def save_scenario(scenario, path):
    """Writes a scenario file after validating it (nothing is written when it is invalid).

    Parameters
    ----------
    scenario : dict
        A scenario, as `load_scenario` returns it.
    path : str
        The file to write.

    Returns
    -------
    None
    """
    _save_scenario_json(_json.dumps(scenario, indent=2) + "\n", path)


class ViewPage(str):
    """The path of a page `view` wrote; in Jupyter it shows itself, the page
    in an IFrame (900 x 600)."""

    def _repr_html_(self):
        try:
            from IPython.display import IFrame
        except ImportError:
            return None
        return IFrame(str(self), 900, 600)._repr_html_()


def view(scenario, page, three_js="/usr/share/javascript/three"):
    """Draws a scenario or a motion in 3-D as one self-contained HTML page, as `actpoly view` does.

    A scenario: the legs by their links, the feet, friction pyramids, force
    polytopes P and F at the feet (a facet names its limit under the
    mouse), the CoM and its required force, the FWP's slice of forces
    through the CoM, and the regions. A trajectory file: the motion checked,
    one frame per sample (the base, the legs' links, their force sets F,
    the contact forces, the CoM green or red by its verdict) under a time
    slider and a play button, with the margin against time. Each layer
    toggled, orbit controls (docs/view.md).

    Parameters
    ----------
    scenario : str
        The scenario (docs/scenario.md) or trajectory file (docs/trajectory.md).
    page : str
        The HTML file to write.
    three_js : str, default "/usr/share/javascript/three"
        The folder with three.min.js (Debian's libjs-three), inlined into the page.

    Returns
    -------
    ViewPage
        `page` (a str); the last value of a Jupyter cell, it shows the page
        inline.
    """
    _view(scenario, page, three_js)
    return ViewPage(page)
