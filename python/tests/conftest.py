"""Fixtures of the Python tests (docs/python.md, "Tests"): the evovox program of the same build, run
side by side with the module, and a robot both can read."""
import os
import pathlib
import subprocess

import pytest

SOURCE_DIR = pathlib.Path(os.environ.get("EVOVOX_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))
BINARY = os.environ.get("EVOVOX_BINARY", str(SOURCE_DIR / "build" / "evovox"))


def run_cli(*args, cwd=None):
    """Runs the evovox program; returns (exit status, stdout, stderr)."""
    p = subprocess.run([BINARY, *map(str, args)], capture_output=True, text=True, cwd=cwd)
    return p.returncode, p.stdout, p.stderr


def cli_error(*args, cwd=None):
    """The message of a refused command: its stderr without "evovox: error: "."""
    code, _, err = run_cli(*args, cwd=cwd)
    assert code == 1, err
    prefix = "evovox: error: "
    assert err.startswith(prefix), err
    return err[len(prefix):].strip()


@pytest.fixture
def robot_file(tmp_path):
    """The robot `evovox develop --seed 1` grows, as its file."""
    path = tmp_path / "robot1.json"
    code, _, err = run_cli("develop", "--seed", 1, "-o", path)
    assert code == 0, err
    return path
