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
from ._actpoly import _analyze_scenario_json, _check_trajectory_file_json, _save_scenario_json, _scenario_json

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
