"""Builds nvis._nvis with CMake: the version is the one of project(nvis
VERSION ...) in the repository's CMakeLists.txt, and the extension is the
CMake target nvis_python. NVIS_EXTENSION=path/to/_nvis*.so installs a module
already built (make test does, so pip compiles nothing); otherwise CMake
configures a tree of its own (NVIS_CMAKE_BUILD_DIR, default build/pip at the
repository root) and builds only that target with NVIS_JOBS jobs (2)."""
import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

HERE = Path(__file__).resolve().parent
ROOT = Path(os.environ.get("NVIS_SOURCE_DIR", HERE.parent)).resolve()


def cmake_version():
    text = (ROOT / "CMakeLists.txt").read_text()
    match = re.search(r"project\(\s*nvis\s+VERSION\s+([0-9.]+)", text)
    if not match:
        raise RuntimeError(f"no project(nvis VERSION ...) in {ROOT / 'CMakeLists.txt'}")
    return match.group(1)


class CMakeBuild(build_ext):
    def build_extension(self, ext):
        target = Path(self.get_ext_fullpath(ext.name))
        target.parent.mkdir(parents=True, exist_ok=True)
        built = os.environ.get("NVIS_EXTENSION") or self.cmake_build()
        shutil.copyfile(built, target)

    def cmake_build(self):
        tree = Path(os.environ.get("NVIS_CMAKE_BUILD_DIR", ROOT / "build" / "pip"))
        jobs = os.environ.get("NVIS_JOBS", "2")
        subprocess.run(["cmake", "-S", str(ROOT), "-B", str(tree), "-DCMAKE_BUILD_TYPE=Release",
                        "-DNVIS_BUILD_PYTHON=ON", "-DNVIS_BUILD_TESTS=OFF", "-DNVIS_BUILD_BENCH=OFF",
                        f"-DNVIS_PYTHON={sys.executable}"], check=True)
        subprocess.run(["cmake", "--build", str(tree), "--target", "nvis_python", "-j", jobs], check=True)
        return next((tree / "python").glob("_nvis*.so"))


setup(version=cmake_version(), ext_modules=[Extension("nvis._nvis", sources=[])],
      cmdclass={"build_ext": CMakeBuild})
