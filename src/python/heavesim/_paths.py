"""Where the package finds the heavesim program, its render and import modules and its
data (scenarios/, assets/), from the package's own folder: no path of the build is
compiled in (docs/install.md, "Layout").

An installed package (cmake --install, the .deb, the wheel) carries _layout.py, written at
install time with the path from the package to its prefix P, which holds P/bin/heavesim,
P/lib/heavesim/ and P/share/heavesim/ (the wheel's prefix is heavesim/_install inside the
package). Without _layout.py the package is the build tree's build/python/heavesim, whose
program and modules are in build/ and data in build/share/heavesim.
"""

import os

_PACKAGE_DIR = os.path.dirname(os.path.abspath(__file__))

try:
    from heavesim._layout import PREFIX_FROM_PACKAGE
except ImportError:  # the build tree
    PREFIX_FROM_PACKAGE = None

if PREFIX_FROM_PACKAGE is None:
    _BUILD_DIR = os.path.normpath(os.path.join(_PACKAGE_DIR, "..", ".."))
    CLI = os.path.join(_BUILD_DIR, "heavesim")
    MODULE_DIR = _BUILD_DIR
    DATA_DIR = os.path.join(_BUILD_DIR, "share", "heavesim")
else:
    PREFIX = os.path.normpath(os.path.join(_PACKAGE_DIR, PREFIX_FROM_PACKAGE))
    CLI = os.path.join(PREFIX, "bin", "heavesim")
    MODULE_DIR = os.path.join(PREFIX, "lib", "heavesim")
    DATA_DIR = os.path.join(PREFIX, "share", "heavesim")


def data_path(*parts):
    """The path of a file shipped with HeaveSim, under its data directory (scenarios/,
    assets/): data_path("scenarios", "default.yaml"). $HEAVESIM_DATA_DIR, when set, is that
    directory. Raises FileNotFoundError when the path does not exist."""
    base = os.environ.get("HEAVESIM_DATA_DIR") or DATA_DIR
    path = os.path.join(base, *[os.fspath(p) for p in parts])
    if not os.path.exists(path):
        raise FileNotFoundError(f"heavesim.data_path: no {path} (HeaveSim's data directory is {base})")
    return path


def cli_path():
    """The heavesim program of this package: $HEAVESIM_EXE when set, else the one installed
    beside the package. Raises FileNotFoundError when it is not there."""
    exe = os.environ.get("HEAVESIM_EXE") or CLI
    if not os.access(exe, os.X_OK):
        raise FileNotFoundError(f"heavesim: no heavesim program at {exe} (set HEAVESIM_EXE)")
    return exe
