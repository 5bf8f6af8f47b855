"""actpoly: exact actuation, feasible and contact wrench polytopes of legged robots.

numpy arrays in and out; errors are ValueError with the C++ library's message.
See docs/python.md.
"""
import json as _json

from ._actpoly import *  # noqa: F401,F403
from ._actpoly import analyze_scenario_json as _analyze_scenario_json


def analyze_scenario(path):
    """What `actpoly analyze PATH` writes (docs/scenario.md), as a dict."""
    return _json.loads(_analyze_scenario_json(path))
