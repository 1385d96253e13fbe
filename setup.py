"""setuptools' build of the heavesim package (pyproject.toml): CMake builds the extension,
the program and its modules, and `cmake --install --component runtime` lays them out in the
package, its prefix being heavesim/_install (heavesim/_paths.py reads it).

Environment: HEAVESIM_CMAKE_BUILD_DIR, the CMake build folder (default build-python in the
source tree, kept between builds; beside build/, so that ccache's CCACHE_BASEDIR finds the
same relative paths and the two builds share its cache); HEAVESIM_CMAKE_ARGS, more configure arguments
(e.g. -DCMAKE_CXX_COMPILER_LAUNCHER=ccache); CMAKE_BUILD_PARALLEL_LEVEL, the jobs.
"""

import os
import shlex
import subprocess
import sys

from setuptools import Distribution, setup
from setuptools.command.build_py import build_py

SOURCE_DIR = os.path.dirname(os.path.abspath(__file__))
TARGETS = ["heavesim", "heavesim_render_commands", "heavesim_import", "_heavesim"]


class BinaryDistribution(Distribution):
    """The wheel holds compiled files: tagged for this interpreter and platform."""

    def has_ext_modules(self):
        return True


class BuildWithCMake(build_py):
    """build_py, then CMake's build and install of the runtime into the built package."""

    def run(self):
        super().run()
        build_dir = os.environ.get("HEAVESIM_CMAKE_BUILD_DIR") or os.path.join(SOURCE_DIR, "build-python")
        package_dir = os.path.abspath(os.path.join(self.build_lib, "heavesim"))
        configure = ["cmake", "-S", SOURCE_DIR, "-B", build_dir, "-DCMAKE_BUILD_TYPE=Release",
                     "-DHEAVESIM_BUILD_TESTS=OFF", "-DHEAVESIM_BUILD_BENCH=OFF",
                     f"-DPython3_EXECUTABLE={sys.executable}",
                     # the prefix is heavesim/_install, so the package (PYTHONDIR/heavesim)
                     # is the prefix's ../../heavesim
                     "-DHEAVESIM_INSTALL_PYTHONDIR=../.."]
        configure += shlex.split(os.environ.get("HEAVESIM_CMAKE_ARGS", ""))
        jobs = os.environ.get("CMAKE_BUILD_PARALLEL_LEVEL") or str(os.cpu_count() or 2)
        for command in (configure,
                        ["cmake", "--build", build_dir, "-j", jobs, "--target", *TARGETS],
                        ["cmake", "--install", build_dir, "--component", "runtime",
                         "--prefix", os.path.join(package_dir, "_install")]):
            print("setup.py:", " ".join(command), flush=True)
            subprocess.run(command, check=True)
        # the path from the package to its prefix (cmake's own _layout.py counts it from a
        # prefix of which the package is no subfolder)
        with open(os.path.join(package_dir, "_layout.py"), "w", encoding="utf-8") as f:
            f.write('"""Written by setup.py: the path from this package to its prefix."""\n\n'
                    'PREFIX_FROM_PACKAGE = "_install"\n')


setup(distclass=BinaryDistribution, cmdclass={"build_py": BuildWithCMake})
