"""Runs a test's Python in a child interpreter, so that a crash (a signal) is a failed
test with the child's output, not a dead pytest."""

import os
import subprocess
import sys
import textwrap

from conftest import CASE1

PRELUDE = f"""
import sys
import heavesim
CASE1 = {str(CASE1)!r}
"""


def run_child(code, timeout=300, **kwargs):
    """The child's CompletedProcess (text); its own heavesim is this session's."""
    return subprocess.run([sys.executable, "-c", PRELUDE + textwrap.dedent(code)], capture_output=True, text=True,
                          timeout=timeout, env=dict(os.environ), **kwargs)


def require_clean_exit(result):
    """A child that exited 0; its stdout. A signal's death names the signal."""
    assert result.returncode == 0, (
        f"child exited {result.returncode}" + (" (killed by a signal)" if result.returncode < 0 else "") +
        f"\nstdout:\n{result.stdout[-4000:]}\nstderr (its last lines):\n" +
        "\n".join(result.stderr.splitlines()[-25:]))
    return result.stdout
