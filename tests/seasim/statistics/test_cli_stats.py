"""``seasim stats`` and the ensemble HDF5 layout (seasim.cli.stats, seasim.statistics.ensemble_file)."""

import json

import h5py
import numpy as np
import pytest

import seasim.cli as cli
from seasim.statistics import StatisticsInputError
from seasim.statistics.ensemble_file import read_roll_ensemble, write_roll_ensemble


@pytest.fixture(autouse=True)
def only_stats_command(monkeypatch):
    # Register this command alone, isolated from the other commands.
    monkeypatch.setattr(cli, "_COMMAND_MODULES", ["seasim.cli.stats"])


@pytest.fixture(scope="module")
def mixture_file(tmp_path_factory, mixture_50):
    roll, _ = mixture_50
    t = np.arange(roll.shape[1]) * 0.5
    path = tmp_path_factory.mktemp("ens") / "mixture.h5"
    return write_roll_ensemble(path, t, roll, seeds=range(100, 150), base_seed=100)


def test_round_trip(mixture_file, mixture_50):
    e = read_roll_ensemble(mixture_file)
    np.testing.assert_array_equal(e.roll, mixture_50[0])
    assert e.dt == 0.5 and e.base_seed == 100 and e.seeds[3] == 103 and e.ended_early() == []


def test_json_output_says_non_ergodic(mixture_file, capsys):
    # (the figures themselves are tested in test_ensemble.py)
    assert cli.main(["stats", str(mixture_file), "--json", "--discard-s", "60"]) == 0
    d = json.loads(capsys.readouterr().out)
    assert d["n_realisations"] == 50 and d["discard_s"] == 60.0
    assert d["ergodicity"]["ergodic"] is False
    assert d["exceedance"]["threshold_deg"] == pytest.approx(20.0)
    assert "plots" not in d


def test_text_report(mixture_file, capsys):
    assert cli.main(["stats", str(mixture_file), "--threshold-deg", "15"]) == 0
    out = capsys.readouterr().out
    assert "NON-ERGODIC" in out and "threshold 15 deg" in out and "Rice" in out


def test_unequal_lengths_are_kept_whole_and_degrees_converted(tmp_path):
    path = tmp_path / "e.h5"
    rng = np.random.default_rng(0)
    with h5py.File(path, "w") as f:
        f.attrs["dt"] = 0.5
        g = f.create_group("realisations")
        for i, n in enumerate([300, 250, 300]):
            r = g.create_group(str(i))
            r["time"] = np.arange(n) * 0.5
            r["roll"] = rng.standard_normal(n)
            r["roll"].attrs["units"] = "deg"
    e = read_roll_ensemble(path)
    assert [r.size for r in e.records] == [300, 250, 300]
    assert max(np.max(np.abs(r)) for r in e.records) < np.radians(6.0)


def test_bad_files(tmp_path, capsys):
    path = tmp_path / "nodt.h5"
    with h5py.File(path, "w") as f:
        f.create_group("realisations")
    with pytest.raises(StatisticsInputError, match="dt"):
        read_roll_ensemble(path)
    path2 = tmp_path / "badstep.h5"
    with h5py.File(path2, "w") as f:
        f.attrs["dt"] = 0.5
        r = f.create_group("realisations").create_group("0")
        r["time"] = np.arange(100) * 0.4
        r["roll"] = np.zeros(100)
    with pytest.raises(StatisticsInputError, match="time"):
        read_roll_ensemble(path2)
    assert cli.main(["stats", str(tmp_path / "missing.h5")]) == 2
    assert "no such ensemble file" in capsys.readouterr().err
