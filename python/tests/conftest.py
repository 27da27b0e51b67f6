"""Shared fixtures: the source tree, the CLI binary (ctest sets both) and bundled files."""

import json
import os
import pathlib
import subprocess

import pytest

SOURCE = pathlib.Path(os.environ.get("MANIPOPT_SOURCE_DIR",
                                     pathlib.Path(__file__).resolve().parents[2]))
CLI = os.environ.get("MANIPOPT_CLI", str(SOURCE / "build" / "bin" / "manipopt"))
BENCH = os.environ.get("MANIPOPT_BENCH", str(pathlib.Path(CLI).parent / "manipopt-bench"))
ROBOTS = SOURCE / "configs" / "robots"
SCENARIOS = SOURCE / "configs" / "scenarios"


def run_cli(*args, check=True):
    """Runs the manipopt CLI; returns the completed process (text)."""
    done = subprocess.run([CLI, *map(str, args)], capture_output=True, text=True)
    if check and done.returncode not in (0, 1):
        raise AssertionError(f"manipopt {' '.join(map(str, args))}: {done.stderr}")
    return done


def cli_json(*args):
    return json.loads(run_cli(*args, "--json").stdout)


@pytest.fixture(scope="session")
def source():
    return SOURCE


@pytest.fixture(scope="session")
def scenarios():
    return SCENARIOS


@pytest.fixture(scope="session")
def robots():
    return ROBOTS
