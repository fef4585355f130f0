"""Shared fixtures: the pivot executable and the source tree, from the environment ctest sets."""
import os
import pathlib
import subprocess

import pytest


@pytest.fixture(scope="session")
def pivot_exe():
    exe = os.environ.get("PIVOT")
    if not exe:
        pytest.fail("PIVOT is not set: run these tests through ctest, which sets it")
    return exe


@pytest.fixture(scope="session")
def source():
    return pathlib.Path(os.environ.get("PIVOT_SOURCE_DIR", pathlib.Path(__file__).parents[2]))


def run(*args, cwd=None):
    """Runs a command, failing the test with its output when it exits non-zero."""
    r = subprocess.run([str(a) for a in args], capture_output=True, text=True, cwd=cwd)
    assert r.returncode == 0, f"{args}: exit {r.returncode}\n{r.stdout}\n{r.stderr}"
    return r.stdout
