"""Builds the extension `actpoly._actpoly` with the project's CMake for the
interpreter that runs pip; the pure-Python package comes from pyproject.toml.

ACTPOLY_CMAKE_ARGS (space-separated) adds CMake options, e.g.
"-DACTPOLY_WITH_CGAL=OFF"; the build uses every core unless
CMAKE_BUILD_PARALLEL_LEVEL says otherwise.
"""
import os
import shutil
import subprocess
import sys
from pathlib import Path

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

ROOT = Path(__file__).resolve().parent


def _pybind11_cmake_dir():
    """pybind11's CMake files from the pybind11 Python package (build
    isolation), or None to let CMake find Debian's pybind11-dev."""
    try:
        import pybind11
    except ImportError:
        return None
    return pybind11.get_cmake_dir()


class CMakeBuild(build_ext):
    def build_extension(self, ext):
        target = Path(self.get_ext_fullpath(ext.name)).resolve()
        build = Path(self.build_temp).resolve() / "cmake"
        options = [
            "-DCMAKE_BUILD_TYPE=Release",
            f"-DPython3_EXECUTABLE={sys.executable}",
            "-DACTPOLY_BUILD_TESTS=OFF",
            "-DACTPOLY_BUILD_BENCHMARKS=OFF",
        ]
        if shutil.which("ninja"):
            options += ["-G", "Ninja"]
        pybind11_dir = _pybind11_cmake_dir()
        if pybind11_dir:
            options.append(f"-Dpybind11_DIR={pybind11_dir}")
        options += os.environ.get("ACTPOLY_CMAKE_ARGS", "").split()
        jobs = os.environ.get("CMAKE_BUILD_PARALLEL_LEVEL", str(os.cpu_count() or 1))
        subprocess.run(["cmake", "-S", str(ROOT), "-B", str(build), *options], check=True)
        subprocess.run(["cmake", "--build", str(build), "--target", "actpoly_python", "--parallel", jobs], check=True)
        built = build / "python" / "actpoly" / target.name
        target.parent.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(built, target)


setup(ext_modules=[Extension("actpoly._actpoly", sources=[])], cmdclass={"build_ext": CMakeBuild})
