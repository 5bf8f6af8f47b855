"""`pip install .` in a fresh virtual environment, then `import actpoly` from
another directory: the package a Python user gets, built from a copy of the
source tree by its own CMake (run by ctest as Python.PipInstall).

    python3 python/tests/pip_install.py SOURCE_DIR
"""
import os
import shutil
import subprocess
import sys
import tempfile

CHECK = """
import os, sys
import numpy as np
import actpoly, actpoly.plot
assert os.path.realpath(actpoly.__file__).startswith(os.path.realpath(sys.prefix)), actpoly.__file__
feet = {"LF": [0.35, 0.25, -0.55], "RF": [0.35, -0.25, -0.55], "LH": [-0.35, 0.25, -0.55], "RH": [-0.35, -0.25, -0.55]}
stance = actpoly.robot_stance(actpoly.make_hyq(), feet)
fwp = actpoly.compute_fwp(stance)
w = actpoly.required_wrench(85.0, [0.0, 0.0, 0.0])
assert fwp.status == "ok" and fwp.h_rep.contains(w) and actpoly.contains_lifted(stance, w).feasible
print("installed actpoly at", actpoly.__file__, "FWP facets", fwp.h_rep.num_inequalities)
"""


def main(source):
    with tempfile.TemporaryDirectory(prefix="actpoly-pip-") as work:
        tree = os.path.join(work, "actpoly")
        shutil.copytree(source, tree, ignore=shutil.ignore_patterns(".git", "build", "build-*", "__pycache__",
                                                                    "*.egg-info"))
        venv = os.path.join(work, "venv")
        subprocess.run([sys.executable, "-m", "venv", "--system-site-packages", venv], check=True)
        python = os.path.join(venv, "bin", "python3")
        subprocess.run([python, "-m", "pip", "install", "--no-build-isolation", "--no-index", "-q", tree], check=True)
        elsewhere = os.path.join(work, "elsewhere")
        os.mkdir(elsewhere)
        subprocess.run([python, "-c", CHECK], check=True, cwd=elsewhere)


if __name__ == "__main__":
    main(sys.argv[1])
