"""`pip install .`: the package python/skyherd with its extension skyherd._core
built by skyherd's CMake build (no compiler flags of setuptools' own, so the
extension is the one `cmake --build` makes, with the same results).

The CMake build tree is $SKYHERD_BUILD_DIR when set, else build/ of the
source tree: configured here if it is not already (Release, with this
interpreter), and only the extension's target is built, so after the
README's build `pip install .` takes seconds."""

import importlib.machinery
import os
import pathlib
import shutil
import subprocess
import sys

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

SOURCE = pathlib.Path(__file__).resolve().parent


class CMakeBuild(build_ext):
    def build_extension(self, ext):
        build = pathlib.Path(os.environ.get("SKYHERD_BUILD_DIR", SOURCE / "build")).resolve()
        if not (build / "CMakeCache.txt").exists():
            subprocess.run(["cmake", "-S", str(SOURCE), "-B", str(build), "-DCMAKE_BUILD_TYPE=Release",
                            "-DSKYHERD_PYTHON=ON", f"-DPython3_EXECUTABLE={sys.executable}"], check=True)
        jobs = os.environ.get("CMAKE_BUILD_PARALLEL_LEVEL", "2")
        subprocess.run(["cmake", "--build", str(build), "--target", "skyherd_python_core", "skyherd_osmesa",
                        "-j", jobs], check=True)
        suffix = importlib.machinery.EXTENSION_SUFFIXES[0]
        built = build / "python" / "skyherd" / ("_core" + suffix)
        if not built.exists():
            found = sorted(p.name for p in (build / "python" / "skyherd").glob("_core*"))
            raise RuntimeError(f"{build} holds {found or 'no extension'}, not _core{suffix}: it was configured "
                               f"for another Python; set SKYHERD_BUILD_DIR to a new directory")
        target = pathlib.Path(self.get_ext_fullpath(ext.name))
        target.parent.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(built, target)
        # The render back end, a module opened on the first frame: beside the
        # extension is where the renderer looks first (render/backend.cpp).
        module = build / "render" / "libskyherd_osmesa.so"
        shutil.copyfile(module, target.parent / module.name)


# setuptools' own files in build-setuptools/, not in CMake's build/ or python/.
os.makedirs(SOURCE / "build-setuptools", exist_ok=True)
setup(ext_modules=[Extension("skyherd._core", sources=[])], cmdclass={"build_ext": CMakeBuild},
      options={"build": {"build_base": "build-setuptools"}, "egg_info": {"egg_base": "build-setuptools"}})
