"""Builds certimesh._certimesh with this CMake project (the metadata is in pyproject.toml).

The extension is the CMake target _certimesh, configured in build-pip/ (so it never touches
the `make` build in build/) for the interpreter that runs pip, without the test suite.
CMAKE_BUILD_PARALLEL_LEVEL sets the parallelism (default 2); CMAKE_ARGS adds configure
arguments (space-separated, e.g. CMAKE_ARGS=-DCERTIMESH_WERROR=ON).
"""
import os
import shutil
import subprocess
import sys
from pathlib import Path

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

ROOT = Path(__file__).resolve().parent


class CMakeBuild(build_ext):
    def build_extension(self, ext: Extension) -> None:
        build = ROOT / "build-pip"
        args = ["-S", str(ROOT), "-B", str(build), "-DCMAKE_BUILD_TYPE=Release", "-DCERTIMESH_TESTS=OFF",
                "-DCERTIMESH_PYTHON=ON", f"-DPython3_EXECUTABLE={sys.executable}"]
        args += os.environ.get("CMAKE_ARGS", "").split()
        if shutil.which("ccache"):
            args.append("-DCMAKE_CXX_COMPILER_LAUNCHER=ccache")
        subprocess.run(["cmake", *args], check=True)
        jobs = os.environ.get("CMAKE_BUILD_PARALLEL_LEVEL", "2")
        subprocess.run(["cmake", "--build", str(build), "--target", "_certimesh", "-j", jobs], check=True)
        built = next((build / "python" / "certimesh").glob("_certimesh*.so"))
        target = Path(self.get_ext_fullpath(ext.name))
        target.parent.mkdir(parents=True, exist_ok=True)
        shutil.copy2(built, target)


setup(ext_modules=[Extension("certimesh._certimesh", sources=[])], cmdclass={"build_ext": CMakeBuild},
      options={"build": {"build_base": "build-pip/setuptools"}})
