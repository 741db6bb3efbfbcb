"""setuptools driving CMake: `pip install --no-build-isolation .` builds the extension
mapfbench._core and the mapfbench CLI with the project's CMakeLists.txt (the CMake target
mapfbench_python_package, which stages the package in <cmake build>/python) and installs the
staged package: the Python sources, the extension, and the CLI as mapfbench/_bin/mapfbench.

Environment:
  MAPFBENCH_CMAKE_ARGS  extra configure arguments, e.g. "-DCMAKE_BUILD_TYPE=RelWithDebInfo"
  MAPFBENCH_JOBS        build parallelism (default: the machine's cores)
  MAPFBENCH_PREBUILT    a staged package folder (<build>/python) to install instead of building
"""

import os
import shlex
import shutil
import subprocess
import sys

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

ROOT = os.path.dirname(os.path.abspath(__file__))


class CMakeBuild(build_ext):
    def build_extension(self, ext):
        staged = os.environ.get("MAPFBENCH_PREBUILT")
        if not staged:
            staged = self.cmake_build()
        package = os.path.join(staged, "mapfbench")
        cores = [f for f in os.listdir(package) if f.startswith("_core.") and f.endswith(".so")]
        if len(cores) != 1:
            raise RuntimeError("%s: expected one built extension _core.*.so, found %s"
                               % (package, cores or "none"))
        target = self.get_ext_fullpath(ext.name)
        os.makedirs(os.path.dirname(target), exist_ok=True)
        shutil.copyfile(os.path.join(package, cores[0]), target)
        cli = os.path.join(os.path.dirname(target), "_bin", "mapfbench")
        os.makedirs(os.path.dirname(cli), exist_ok=True)
        shutil.copyfile(os.path.join(package, "_bin", "mapfbench"), cli)
        os.chmod(cli, 0o755)

    def cmake_build(self):
        build = os.path.abspath(os.path.join(self.build_temp, "cmake"))
        args = ["-S", ROOT, "-B", build, "-DCMAKE_BUILD_TYPE=Release",
                "-DMAPFBENCH_BUILD_TESTS=OFF", "-DMAPFBENCH_BUILD_BENCH=OFF",
                "-DMAPFBENCH_BUILD_PYTHON=ON",
                # The extension is built for the interpreter that installs it.
                "-DPython3_EXECUTABLE=" + sys.executable]
        args += shlex.split(os.environ.get("MAPFBENCH_CMAKE_ARGS", ""))
        jobs = os.environ.get("MAPFBENCH_JOBS", str(os.cpu_count() or 1))
        subprocess.check_call(["cmake"] + args)
        subprocess.check_call(["cmake", "--build", build, "--target", "mapfbench_python_package",
                               "-j", jobs])
        return os.path.join(build, "python")


# setuptools' own build folder, apart from the CMake build folders under build/.
SETUPTOOLS_BUILD = os.path.join("build", "setuptools")
os.makedirs(SETUPTOOLS_BUILD, exist_ok=True)

setup(
    packages=["mapfbench", "mapfbench.analysis"],
    package_dir={"": "python"},
    ext_modules=[Extension("mapfbench._core", sources=[])],
    cmdclass={"build_ext": CMakeBuild},
    options={"build": {"build_base": SETUPTOOLS_BUILD}, "egg_info": {"egg_base": SETUPTOOLS_BUILD}},
    zip_safe=False,
)
