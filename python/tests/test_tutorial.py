"""The Python on the pages runs: docs/python.md's blocks in order, in one
namespace, in a scratch directory (where its figures go); README.md's too."""
import os
import re

SOURCE = os.environ.get("ACTPOLY_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))


def run_blocks(page):
    """Runs the python blocks of `page` (relative to the source tree); their namespace."""
    with open(os.path.join(SOURCE, page), encoding="utf-8") as file:
        blocks = re.findall(r"```python\n(.*?)```", file.read(), re.S)
    assert blocks, page
    namespace = {}
    for number, block in enumerate(blocks, 1):
        exec(compile(block, f"{page} block {number}", "exec"), namespace)
    return namespace


def test_the_readme_python_runs(tmp_path, monkeypatch, capsys):
    monkeypatch.chdir(tmp_path)
    run_blocks("README.md")
    assert capsys.readouterr().out.startswith("True ")


def test_the_python_tutorial_runs(tmp_path, monkeypatch, capsys):
    monkeypatch.chdir(tmp_path)
    namespace = run_blocks(os.path.join("docs", "python.md"))
    assert (tmp_path / "hyq_regions.png").stat().st_size > 5000
    assert (tmp_path / "lf_forces.svg").stat().st_size > 2000
    assert (tmp_path / "crawl.html").stat().st_size > 100_000
    assert namespace["check"].first_infeasible == 0.5  # the motion block: LF lifts off with the CoM ahead
    assert "Region(status='ok'" in capsys.readouterr().out
