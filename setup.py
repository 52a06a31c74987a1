"""The extension of `pip install .` (pyproject.toml), built from the C++ sources by CMake: only
the module's target (swarmbuild_python) and the libraries it links, in Release. The environment
steers the build as it steers CMake's own:
  CMAKE_BUILD_PARALLEL_LEVEL     jobs (CMake reads it)
  CMAKE_CXX_COMPILER_LAUNCHER    a compiler launcher; unset, ccache when it is installed
  CMAKE_GENERATOR                unset, Ninja when it is installed
  SWARMBUILD_CMAKE_BUILD_DIR     build in this folder (an existing build tree is reused: only what
                                 changed is built again); unset, a folder under setuptools' build
"""
import os
import pathlib
import re
import shutil
import subprocess
import sys

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

SOURCE = pathlib.Path(__file__).resolve().parent


def version():
    """The project's version, from CMakeLists.txt's project() (one place for it)."""
    text = (SOURCE / "CMakeLists.txt").read_text(encoding="utf-8")
    return re.search(r"project\(swarmbuild VERSION ([0-9.]+)", text).group(1)


class CMakeBuild(build_ext):
    def build_extension(self, ext):
        build = pathlib.Path(os.environ.get("SWARMBUILD_CMAKE_BUILD_DIR") or
                             pathlib.Path(self.build_temp).resolve() / "cmake")
        # the interpreter the module is for: the one a virtual environment was made from
        python = getattr(sys, "_base_executable", None) or sys.executable
        configure = ["cmake", "-S", str(SOURCE), "-B", str(build), "-DCMAKE_BUILD_TYPE=Release",
                     "-DCMAKE_UNITY_BUILD=ON", "-DSWARMBUILD_PYTHON=ON", f"-DPython_EXECUTABLE={python}"]
        if not (build / "CMakeCache.txt").exists():
            # a tree of its own: no tests, benchmarks or MPI to configure
            configure += ["-DSWARMBUILD_BUILD_TESTS=OFF", "-DSWARMBUILD_BUILD_BENCH=OFF", "-DSWARMBUILD_MPI=OFF"]
            if "CMAKE_GENERATOR" not in os.environ and shutil.which("ninja"):
                configure += ["-G", "Ninja"]
        if "CMAKE_CXX_COMPILER_LAUNCHER" not in os.environ and shutil.which("ccache"):
            configure.append("-DCMAKE_CXX_COMPILER_LAUNCHER=ccache")
        subprocess.run(configure, check=True)
        subprocess.run(["cmake", "--build", str(build), "--target", "swarmbuild_python"], check=True)
        built = list((build / "python" / "swarmbuild").glob("_core.*.so"))
        if len(built) != 1:
            sys.exit(f"error: {build}/python/swarmbuild: expected one _core module, found {len(built)}")
        target = pathlib.Path(self.get_ext_fullpath(ext.name))
        target.parent.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(built[0], target)


setup(
    version=version(),
    ext_modules=[Extension("swarmbuild._core", sources=[])],
    cmdclass={"build_ext": CMakeBuild},
    # setuptools' own folder inside the CMake build folder a checkout may already have
    options={"build": {"build_base": "build/setuptools"}},
)
