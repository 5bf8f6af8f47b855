"""docs/python_reference.md is what python/tools/reference.py writes from the
docstrings: regenerate it after changing one."""
import os
import sys

SOURCE = os.environ.get("ACTPOLY_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
sys.path.insert(0, os.path.join(SOURCE, "python", "tools"))

import reference  # noqa: E402


def test_the_python_reference_page_is_current():
    with open(os.path.join(SOURCE, "docs", "python_reference.md"), encoding="utf-8") as file:
        page = file.read()
    assert page == reference.reference(), ("docs/python_reference.md is stale: run PYTHONPATH=build/python "
                                           "python3 python/tools/reference.py docs/python_reference.md")
    assert "### actpoly.compute_fwp" in page and "#### Stance.feasible_forces" in page
