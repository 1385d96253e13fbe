"""The `heavesim` command a pip-installed package puts on PATH: the package's own program
(heavesim/_install/bin/heavesim), run with the same arguments."""

import os
import sys

from heavesim._paths import cli_path


def main():
    """Replaces this process with the heavesim program, arguments unchanged."""
    try:
        exe = cli_path()
    except FileNotFoundError as e:
        print(e, file=sys.stderr)
        return 2
    os.execv(exe, [exe] + sys.argv[1:])
    return 1  # not reached: execv returns only by raising


if __name__ == "__main__":
    sys.exit(main())
