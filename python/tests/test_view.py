"""The 3-D view in a real browser: headless Chromium opens the HyQ stance's
page and the HyQ crawl's motion page from file://, which must draw without
an error, with every layer, and look like what they show (pixel colours in
the screenshots)."""
import os
import re
import shutil
import subprocess

import matplotlib.image
import numpy as np
import pytest

import actpoly

SOURCE = os.environ.get("ACTPOLY_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
CHROMIUM = shutil.which("chromium-headless-shell") or shutil.which("chromium")
FLAGS = ["--no-sandbox", "--use-angle=swiftshader", "--enable-unsafe-swiftshader", "--window-size=900,650",
         "--virtual-time-budget=8000", "--hide-scrollbars"]


def browser(*arguments):
    assert CHROMIUM, "chromium-headless-shell is missing (scripts/install-deps installs it)"
    # The browser is not ours to instrument: no sanitizer runtime preloaded into it.
    env = {k: v for k, v in os.environ.items() if k not in ("LD_PRELOAD", "ASAN_OPTIONS")}
    return subprocess.run([CHROMIUM, *FLAGS, *arguments], capture_output=True, text=True, timeout=120, env=env)


def written_page(tmp_path_factory, folder, name):
    """The page of examples/FOLDER/NAME.json, written by actpoly.view."""
    path = str(tmp_path_factory.mktemp("view") / (name + ".html"))
    page = actpoly.view(os.path.join(SOURCE, "examples", folder, name + ".json"), path)
    assert isinstance(page, actpoly.ViewPage) and page == path
    html = page._repr_html_()  # Jupyter's inline display: the page in an IFrame, when IPython is there
    assert html is None or ("<iframe" in html and path in html)
    return path


def self_contained(path):
    """The page's text, checked to be under 2 MB and to load nothing."""
    assert os.path.getsize(path) < 2_000_000
    html = open(path, encoding="utf-8").read()
    assert not re.search(r"""(src|href)=["']?(https?:|//)""", html), "the page must not load anything"
    return html


@pytest.fixture(scope="module")
def page(tmp_path_factory):
    return written_page(tmp_path_factory, "scenarios", "hyq_stance")


def test_the_page_is_self_contained_and_small(page):
    html = self_contained(page)
    scene = html[html.index("const SCENE = "):]
    for layer in ("feasible forces F", "actuation P", "friction cones", "regions", "CoM", "feet", "robot",
                  "FWP slice at the required moment"):
        assert f'"layer":"{layer}"' in scene, layer
    assert "LF friction face" in scene and "torque at its" in scene  # facets named by their limits
    assert re.search(r"FWP facet: \w+ \(\d+ torque, \d+ friction\)", scene)  # and the FWP slice's by theirs


def test_the_page_draws_in_a_browser_without_errors(page):
    dom = browser("--dump-dom", "file://" + page)
    assert dom.returncode == 0, dom.stderr[-2000:]
    status = re.search(r'<div id="actpoly-status"[^>]*>([^<]*)</div>', dom.stdout)
    assert status and status.group(1) == "ready", (status.group(1) if status else dom.stdout[-2000:])
    for layer in ("feasible forces F", "actuation P", "friction cones", "regions"):
        assert f'data-layer="{layer}"' in dom.stdout, layer


def test_the_screenshot_shows_the_force_sets_and_the_regions(page, tmp_path):
    shot = str(tmp_path / "view.png")
    result = browser(f"--screenshot={shot}", "file://" + page)
    assert result.returncode == 0 and os.path.exists(shot), result.stderr[-2000:]
    image = matplotlib.image.imread(shot)[..., :3]
    assert image.shape[:2] == (650, 900)
    assert image.std() > 0.05, "a blank canvas"
    r, g, b = image[..., 0], image[..., 1], image[..., 2]
    greenish = (g > r + 0.1) & (g > b + 0.1)  # F (green) and the feasible region
    bluish = (b > r + 0.2) & (b > g + 0.1)    # the friction pyramids
    assert greenish.sum() > 2000, greenish.sum()
    assert bluish.sum() > 200, bluish.sum()


@pytest.fixture(scope="module")
def motion(tmp_path_factory):
    return written_page(tmp_path_factory, "trajectories", "hyq_crawl_pushed_out")


def test_the_motion_page_has_a_frame_per_sample_and_its_captions(motion):
    assert self_contained(motion).count('"caption":') == 21  # the crawl's samples
    dom = browser("--dump-dom", "file://" + motion + "#frame=15")
    assert dom.returncode == 0, dom.stderr[-2000:]
    status = re.search(r'<div id="actpoly-status" data-frame="(\d+)"[^>]*>([^<]*)</div>', dom.stdout)
    assert status and status.group(2) == "ready" and status.group(1) == "15", dom.stdout[-2000:]
    caption = re.search(r'<div id="actpoly-caption">([^<]*)</div>', dom.stdout).group(1)
    assert caption.startswith("t = 0.75 s: infeasible"), caption
    assert re.search(r'<input id="actpoly-time" type="range"[^>]* max="20"', dom.stdout)
    for layer in ("robot", "feasible forces F", "contact forces", "CoM", "CoM path", "regions"):
        assert f'data-layer="{layer}"' in dom.stdout, layer


def test_the_motion_screenshot_shows_an_infeasible_sample_in_red(motion, tmp_path):
    colours = {}
    for frame in (2, 15):  # feasible, then infeasible
        shot = str(tmp_path / f"frame{frame}.png")
        result = browser(f"--screenshot={shot}", "file://" + motion + f"#frame={frame}")
        assert result.returncode == 0 and os.path.exists(shot), result.stderr[-2000:]
        image = matplotlib.image.imread(shot)[..., :3]
        r, g, b = image[..., 0], image[..., 1], image[..., 2]
        colours[frame] = ((r > 0.6) & (g < 0.3) & (b < 0.3)).sum(), ((g > 0.4) & (r < 0.3) & (b < 0.3)).sum()
    red_then, green_then = colours[2]
    red_now, green_now = colours[15]
    assert green_then > 200 and red_now > 200, colours  # the CoM ball's colour follows the verdict
    assert red_now > red_then and green_now < green_then, colours


def test_the_trot_page_is_small_and_renders_its_frames_and_times_them(tmp_path_factory):
    # The 2 s trot, 201 frames each with its force sets: `#bench` shows
    # every frame three times in a row and the page keeps the median render
    # time (SwiftShader, software WebGL here).
    trot = written_page(tmp_path_factory, "trajectories", "hyq_trot")
    self_contained(trot)
    dom = browser("--dump-dom", "file://" + trot + "#bench")
    assert dom.returncode == 0, dom.stderr[-2000:]
    timing = re.search(r'data-frame="200" data-render-ms="([0-9.]+)"', dom.stdout)
    assert timing, dom.stdout[-2000:]
    print(f"median render {float(timing.group(1)):.3f} ms per frame")
    assert float(timing.group(1)) > 0.0
