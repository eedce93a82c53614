"""Reading the command line's results: an experiment's CSV and a flight log, against what the
files hold (read here with the csv module and by splitting lines)."""
import csv
import importlib.util

import numpy as np
import pytest

import riskplan
from conftest import run_cli


@pytest.fixture(scope="module")
def experiment(cli, tmp_path_factory):
    out = tmp_path_factory.mktemp("experiment") / "selftest"
    run_cli(cli, "experiment", "selftest", "--quick", "--seed", "5", "--out", out,
            "--no-progress")
    return out


def test_an_experiment_csv_is_columns_and_provenance(experiment):
    paths = sorted(experiment.glob("*.csv"))
    assert paths
    for path in paths:
        t = riskplan.read_experiment_csv(path)
        assert t.metadata["seed"] == "5" and t.metadata["quick"] in ("1", "true")
        assert "git_revision" in t.metadata and "timing_columns" in t.metadata
        with open(path) as f:
            rows = list(csv.reader(l for l in f if not l.startswith("#")))
        assert list(t) == rows[0]
        for i, name in enumerate(rows[0]):
            column = [r[i] for r in rows[1:]]
            if t[name].dtype == np.float64:
                np.testing.assert_array_equal(t[name], [float(v) for v in column])
            else:
                assert list(t[name]) == column
        assert np.all(np.diff(t["run"]) >= 0)


@pytest.mark.skipif(importlib.util.find_spec("pandas") is None, reason="pandas not installed")
def test_an_experiment_csv_as_a_pandas_frame(experiment):
    path = sorted(experiment.glob("*.csv"))[0]
    frame = riskplan.read_experiment_csv(path, as_frame=True)
    table = riskplan.read_experiment_csv(path)
    assert list(frame.columns) == list(table)
    assert frame.attrs["seed"] == "5"
    for name in table:
        assert list(frame[name]) == list(table[name])


def test_a_flight_log_is_tables_per_record_type(flight):
    log = riskplan.read_flight_log(flight / "flight.log")
    assert log.complete
    assert log.metadata["program"] == "riskplan fly"
    lines = (flight / "flight.log").read_text().splitlines()
    for kind in ("state", "plan", "goal"):
        header = next(l.split("\t")[2:] for l in lines if l.startswith(f"columns\t{kind}\t"))
        records = [l.split("\t")[1:] for l in lines if l.startswith(f"{kind}\t")]
        assert list(log[kind]) == header
        assert len(log[kind][header[0]]) == len(records)
        first = header[0]
        if log[kind][first].dtype == np.float64:
            np.testing.assert_array_equal(log[kind][first], [float(r[0]) for r in records])
    t = log["state"]["t_s"] if "t_s" in log["state"] else log["state"][list(log["state"])[0]]
    assert np.all(np.diff(t) >= 0)


def test_a_cut_flight_log_reads_up_to_its_last_line(flight, tmp_path):
    text = (flight / "flight.log").read_text()
    cut = tmp_path / "cut.log"
    cut.write_text(text[: len(text) // 2 + 7])
    log = riskplan.read_flight_log(cut)
    assert not log.complete
    assert len(log["state"][list(log["state"])[0]]) < len(
        riskplan.read_flight_log(flight / "flight.log")["state"][list(log["state"])[0]])
