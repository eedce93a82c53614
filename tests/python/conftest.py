"""Shared fixtures of the Python module's tests (run from ctest, tests/python/tests.cmake): the
riskplan binary of the same build (RISKPLAN_CLI), the test data, and a scratch folder."""
import os
import pathlib
import re
import subprocess

import pytest

DATA = pathlib.Path(__file__).resolve().parent.parent / "data"


@pytest.fixture(scope="session")
def cli():
    path = os.environ.get("RISKPLAN_CLI")
    if not path or not os.access(path, os.X_OK):
        pytest.fail("RISKPLAN_CLI must name the riskplan binary (ctest sets it)")
    return path


@pytest.fixture(scope="session")
def data():
    return DATA


def run_cli(cli, *args, expect=0):
    """Runs riskplan; returns (stdout, stderr). Fails the test on another exit status."""
    r = subprocess.run([cli, *map(str, args)], capture_output=True, text=True, timeout=300)
    assert r.returncode == expect, f"riskplan {' '.join(map(str, args))}: exit {r.returncode}\n" \
                                   f"{r.stdout}\n{r.stderr}"
    return r.stdout, r.stderr


def cli_error(cli, *args, expect=2):
    """The message of a failing `riskplan` run, without its "riskplan <command>: " prefix."""
    _, err = run_cli(cli, *args, expect=expect)
    lines = [l for l in err.splitlines() if l.startswith("riskplan ")]
    if not lines:  # an option's own check (CLI11) prints the bare message first
        lines = [l for l in err.splitlines() if l.strip()][:1]
    assert lines, err
    return re.sub(r"^riskplan [a-z ]+?: ", "", lines[-1])


def cli_cost(cli, *args):
    """The path cost that `riskplan plan` reports (its FullReport's "cost X" on the status line,
    printed with 6 significant digits: compare with a relative tolerance of 1e-5)."""
    out, _ = run_cli(cli, "plan", *args)
    m = re.search(r"status solved, cost ([0-9.eE+-]+)", out)
    assert m, out
    return float(m.group(1))


@pytest.fixture(scope="session")
def flight(cli, tmp_path_factory):
    """A short `riskplan fly` (one goal in two-houses): its folder with flight.log and map.bt."""
    out = tmp_path_factory.mktemp("fly") / "flight"
    run_cli(cli, "fly", "--world", "two-houses", "--strategy", "smooth", "--planner", "staged",
            "--goals", "1", "--seed", "1", "--camera-width", "32", "--camera-height", "24",
            "--no-plots", "--no-progress", "--out", out)
    return out
