"""The ensemble runner: backends agree bit for bit, failures are kept, the parent stays small."""

import json
import math

import h5py
import numpy as np
import pytest

from seasim.ensemble import EnsembleFileMismatch, EnsembleInputError, run_ensemble
from seasim.statistics.ensemble_file import read_roll_ensemble

from .helpers import assert_bit_identical, realisations


def test_local_workers_and_dask_localcluster_give_bit_identical_files(box_scenario, tmp_path):
    """Same seeds -> the same arrays, whoever runs them (exact equality: RK4 is deterministic).

    The Dask worker is in-process (processes=False, one thread): the client/scheduler/worker
    path is the one a tcp:// cluster uses; the spawn pool covers the process boundary."""
    import distributed  # a test dependency (dask[distributed]): missing, it fails, never skips
    local = run_ensemble(box_scenario, n_realisations=3, output=tmp_path / "local.h5", workers=2, progress=False)
    assert local.ran == 3 and not local.failed
    with distributed.LocalCluster(n_workers=1, threads_per_worker=1, processes=False, dashboard_address=None) as cl:
        dask = run_ensemble(box_scenario, n_realisations=3, output=tmp_path / "dask.h5", scheduler=cl.scheduler_address,
                            progress=False)
    assert dask.backend == "dask" and dask.ran == 3 and not dask.failed
    a, b = realisations(tmp_path / "local.h5"), realisations(tmp_path / "dask.h5")
    assert len(a) == 3
    assert_bit_identical(a, b, tmp_path / "local.h5", tmp_path / "dask.h5")
    # the realisations differ from one another (i selects a different sea), the seed is the scenario's
    assert not np.array_equal(a["realisations/0"]["roll"], a["realisations/1"]["roll"])
    assert {r["seed"] for r in a.values()} == {box_scenario.sea.seed}


def test_file_is_read_by_seasim_stats_layout_with_provenance(box_scenario, tmp_path):
    out = tmp_path / "e.h5"
    run_ensemble(box_scenario, n_realisations=2, output=out, workers=1, progress=False)
    ens = read_roll_ensemble(out)
    assert ens.roll.shape == (2, 101) and ens.dt == pytest.approx(0.2) and ens.base_seed == 3
    # first sample is the scenario's initial roll (2 deg): rad stored, not deg
    assert ens.roll[:, 0] == pytest.approx(math.radians(2.0), abs=1e-12)
    with h5py.File(out) as f:
        assert json.loads(f.attrs["scenario"])["title"] == box_scenario.title
        assert json.loads(f.attrs["conditions"]) == [{}]
        assert 'hull = "box"' in f.attrs["scenario_text"]
        g = f["realisations/1"]
        assert g.attrs["realisation"] == 1 and g.attrs["event"] == "completed" and g.attrs["wall_time_s"] > 0
        assert g.attrs["max_abs_roll_rad"] == pytest.approx(np.max(np.abs(g["roll"][()])), rel=0, abs=0)
        assert g["heave"].attrs["units"] == "m" and "_staging" not in f


def test_failing_condition_is_recorded_and_the_others_complete(box_scenario, tmp_path):
    """A loading the hull does not have fails in the worker (ship build): kept as attr error, no data."""
    out = tmp_path / "e.h5"
    rep = run_ensemble(box_scenario, n_realisations=2, output=out, workers=2, progress=False,
                       conditions=[{"heading_deg": 150.0}, {"loading": "no-such-loading"}])
    assert sorted(rep.failed) == [(1, 0), (1, 1)]
    assert "no-such-loading" in rep.failed[(1, 0)]
    with h5py.File(out) as f:
        bad = f["conditions/1/realisations/0"]
        assert "no-such-loading" in bad.attrs["error"] and len(bad) == 0
        assert "roll" in f["conditions/0/realisations/1"]
    ok = read_roll_ensemble(out, condition=0)
    assert ok.roll.shape[0] == 2 and ok.failed == {}
    from seasim.statistics.errors import StatisticsInputError
    with pytest.raises(StatisticsInputError, match="none with data"):
        read_roll_ensemble(out, condition=1)
    with pytest.raises(StatisticsInputError, match="--condition"):
        read_roll_ensemble(out)
    # seasim stats reads one condition of the file
    import argparse
    from seasim.cli import stats
    parser = argparse.ArgumentParser()
    stats.register(parser.add_subparsers())
    args = parser.parse_args(["stats", str(out), "--condition", "0", "--json"])
    assert args.func(args) == 0
    # resuming keeps the results and retries the failed runs (they fail again: the loading is wrong)
    again = run_ensemble(box_scenario, n_realisations=2, output=out, workers=1, progress=False,
                         conditions=[{"heading_deg": 150.0}, {"loading": "no-such-loading"}])
    assert again.ran == 2 and again.already_done == 2 and sorted(again.failed) == [(1, 0), (1, 1)]
    assert sorted(again.retried) == ["/conditions/1/realisations/0", "/conditions/1/realisations/1"]


def test_condition_heading_matches_a_scenario_with_that_heading(box_scenario, box_scenario_file, tmp_path):
    """A condition is the scenario file with that key changed: same arrays as the edited file."""
    from seasim.scenario import load_scenario

    run_ensemble(box_scenario, n_realisations=1, output=tmp_path / "c.h5", workers=1, progress=False,
                 conditions=[{"heading_deg": 150.0}, {"heading_deg": 120.0}])
    edited = tmp_path / "edited.toml"
    edited.write_text(box_scenario_file.read_text().replace("heading_deg = 150.0", "heading_deg = 120.0"))
    scn = load_scenario(edited)
    run_ensemble(scn, n_realisations=1, output=tmp_path / "e.h5", workers=1, progress=False)
    a = realisations(tmp_path / "c.h5")["conditions/1/realisations/0"]
    b = realisations(tmp_path / "e.h5")["realisations/0"]
    for key in ("time", "roll", "pitch", "heave"):
        assert np.array_equal(a[key], b[key])
    c0 = realisations(tmp_path / "c.h5")["conditions/0/realisations/0"]
    assert not np.array_equal(c0["roll"], a["roll"])


def test_parent_memory_does_not_grow_with_the_number_of_realisations(box_scenario, tmp_path):
    """tracemalloc peak of the parent for 8 vs 2 realisations of 60 s (4 x 301 float64 = 9.6 kB each).

    The runner keeps at most 2 x workers results in flight and drops each after writing it,
    so the extra peak for 6 more realisations must stay below 3 results (29 kB); holding them
    all would add >= 58 kB. (Measured: the two peaks agree within 3 kB.)"""
    import tracemalloc

    run_ensemble(box_scenario, n_realisations=1, output=tmp_path / "warm.h5", workers=1, progress=False, duration=60)
    peaks = {}
    for n in (2, 8):
        tracemalloc.start()
        run_ensemble(box_scenario, n_realisations=n, output=tmp_path / f"m{n}.h5", workers=1, progress=False,
                     duration=60)
        peaks[n] = tracemalloc.get_traced_memory()[1]
        tracemalloc.stop()
    print("tracemalloc peaks, bytes:", peaks)
    per_result = 4 * 301 * 8
    assert peaks[8] - peaks[2] < 3 * per_result, peaks


def test_resume_redoes_a_realisation_whose_data_was_damaged(box_scenario, tmp_path):
    """A kill during an HDF5 write can leave a named group with wrong data: its CRC-32 no
    longer matches, so resume deletes and reruns it, giving the original arrays back."""
    out = tmp_path / "e.h5"
    run_ensemble(box_scenario, n_realisations=2, output=out, workers=1, progress=False)
    before = realisations(out)
    with h5py.File(out, "a") as f:
        f["realisations/1/roll"][5] = 0.0  # damaged data under a complete-looking name
        del f["realisations/0/pitch"]        # a dataset that never reached the file
    rep = run_ensemble(box_scenario, n_realisations=2, output=out, workers=1, progress=False)
    assert sorted(rep.discarded) == ["/realisations/0", "/realisations/1"] and rep.ran == 2
    assert_bit_identical(realisations(out), before, out)


def test_resume_into_a_file_of_another_scenario_is_refused(box_scenario, tmp_path):
    out = tmp_path / "e.h5"
    run_ensemble(box_scenario, n_realisations=1, output=out, workers=1, progress=False)
    with pytest.raises(EnsembleFileMismatch, match="conditions"):
        run_ensemble(box_scenario, n_realisations=1, output=out, workers=1, progress=False,
                     conditions=[{"speed_kn": 5.0}])
    rep = run_ensemble(box_scenario, n_realisations=1, output=out, workers=1, progress=False,
                       conditions=[{"speed_kn": 5.0}], resume=False)
    assert rep.ran == 1


@pytest.mark.parametrize("kwargs, field", [
    ({"n_realisations": 0}, "n_realisations"),
    ({"n_realisations": 1, "workers": 0}, "workers"),
    ({"n_realisations": 1, "scheduler": "localhost"}, "scheduler"),
    ({"n_realisations": 1, "conditions": [{"speed": 5}]}, "key"),
    ({"n_realisations": 1, "duration": -1.0}, "duration"),
])
def test_bad_arguments_name_the_field(box_scenario, tmp_path, kwargs, field):
    with pytest.raises(EnsembleInputError, match=field):
        run_ensemble(box_scenario, output=tmp_path / "x.h5", progress=False, **kwargs)
