"""actpoly: exact actuation, feasible and contact wrench polytopes of legged robots.

numpy arrays in and out; errors are ValueError with the C++ library's message.
See docs/python.md.
"""
import json as _json

from ._actpoly import *  # noqa: F401,F403
from ._actpoly import analyze_scenario_json as _analyze_scenario_json
from ._actpoly import check_trajectory_file_json as _check_trajectory_file_json
from ._actpoly import save_scenario_json as _save_scenario_json
from ._actpoly import scenario_json as _scenario_json


def analyze_scenario(path):
    """What `actpoly analyze PATH` writes (docs/scenario.md), as a dict."""
    return _json.loads(_analyze_scenario_json(path))


def check_trajectory_file(path):
    """What `actpoly trajectory PATH` writes (docs/trajectory.md), as a dict."""
    return _json.loads(_check_trajectory_file_json(path))


def load_scenario(path):
    """The scenario file at `path` as a dict, every default written out (docs/scenario.md)."""
    return _json.loads(_scenario_json(path))


def save_scenario(scenario, path):
    """Writes `scenario` (a dict as load_scenario returns) to `path`; ValueError, and no file, if it is invalid."""
    _save_scenario_json(_json.dumps(scenario, indent=2) + "\n", path)
