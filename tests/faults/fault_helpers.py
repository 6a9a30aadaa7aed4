"""Helpers of the fault tests: run the command line in a fresh process, check the one-line promise."""

import os
import subprocess
import sys


def run_cli(*args, env=None, timeout=300):
    """``echofusion ARGS`` in a fresh process: (exit status, stdout, stderr)."""
    result = subprocess.run([sys.executable, "-m", "echofusion", *map(str, args)], capture_output=True, text=True,
                            timeout=timeout, env={**os.environ, **(env or {})})
    return result.returncode, result.stdout, result.stderr


def one_line_error(rc: int, err: str) -> bool:
    """The promise: exit status 2 and exactly one line on stderr (progress lines aside), no traceback."""
    lines = [line for line in err.strip().splitlines() if line.startswith("echofusion ") and ": error: " in line]
    return rc == 2 and "Traceback" not in err and len(lines) == 1


def partials(folder):
    """Temporary files and folders left in ``folder`` (and below)."""
    return [p for p in folder.rglob("*") if ".partial-" in p.name or ".replaced-" in p.name]
