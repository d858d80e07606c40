"""Shared fixtures of the aubs pytest suite: where the repository's test data, the aubs CLI and
../shared are (CMake's test_python entry sets AUBS_SOURCE_DIR, AUBS_CLI and AUBS_SHARED_DIR)."""

import json
import os
import subprocess
from pathlib import Path

import pytest

SOURCE = Path(os.environ.get("AUBS_SOURCE_DIR", Path(__file__).resolve().parents[2]))
DATA = SOURCE / "tests" / "data"
SHARED = Path(os.environ.get("AUBS_SHARED_DIR", SOURCE.parent / "shared"))
CLI = os.environ.get("AUBS_CLI", "")


def require_shared(relative):
    """The path inside ../shared, or a skip (a failure in CI, which always has ../shared)."""
    path = SHARED / relative
    if not path.exists():
        if os.environ.get("CI") == "true":
            pytest.fail(f"required in CI: ../shared is absent: {relative}")
        pytest.skip(f"../shared is absent on this machine: {relative}")
    return path


@pytest.fixture(scope="session")
def cli():
    if not CLI or not os.access(CLI, os.X_OK):
        if os.environ.get("CI") == "true":
            pytest.fail("required in CI: the aubs CLI (AUBS_CLI)")
        pytest.skip("AUBS_CLI does not name the built aubs command line")

    def run(*args):
        done = subprocess.run([CLI, *map(str, args)], capture_output=True, text=True, timeout=300)
        assert done.returncode == 0, done.stderr
        return done.stdout

    def inspect(path):
        return json.loads(run("inspect", path, "--json"))

    run.inspect = inspect
    return run
