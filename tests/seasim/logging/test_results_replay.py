"""``seasim replay``: a saved result (seasim.results HDF5) or one ensemble realisation,
written as .rrd and .mcap, read back equal to the file's arrays."""

import argparse
import json
from pathlib import Path
import numpy as np
import pytest
import xarray as xr

from seasim.cli import replay
from seasim.results import attributes, write_result
from seasim.statistics.ensemble_file import write_roll_ensemble

SCENARIO = """
title = "box in a regular wave (replay test)"
[ship]
hull = "box"
resolution = "1k"
loading = "even-keel"
[sea]
kind = "regular"
height_m = 3.0
length_m = 100.0
[run]
duration_s = 30.0
forces = ["hydrostatics_froude_krylov", "gravity", "roll_damping"]  # the box has no database: no radiation
dt_s = 0.1
"""
N = 301


def _main(argv):
    parser = argparse.ArgumentParser()
    replay.register(parser.add_subparsers())
    args = parser.parse_args(["replay", *argv])
    return args.func(args)


@pytest.fixture(scope="module")
def result_file(tmp_path_factory):
    t = np.arange(N) * 0.1
    states = np.zeros((N, 12))
    states[:, 2] = 0.5 * np.sin(0.9 * t)
    states[:, 3] = np.radians(35.0) * np.sin(0.4 * t) * t / t[-1]  # grows past 20 deg
    states[:, 4] = 0.02 * np.cos(0.9 * t)
    loads = np.random.default_rng(2).normal(size=(N, 2, 6)) * 1e6
    # The variables replay reads, laid out as seasim.results.result_dataset writes them
    # (built here directly so the test does not depend on the simulator's result object).
    ds = xr.Dataset(
        {"position": (("time", "axis"), states[:, 0:3], attributes("position")),
         "attitude": (("time", "rotation"), states[:, 3:6], attributes("attitude")),
         "force": (("time", "force_model", "axis"), loads[:, :, 0:3], attributes("force")),
         "moment": (("time", "force_model", "rotation"), loads[:, :, 3:6], attributes("moment")),
         "deck_edge_immersion": (("time",), np.where(t > 25.0, 0.3, -1.0), attributes("deck_edge_immersion"))},
        coords={"time": t, "axis": ["x", "y", "z"], "rotation": ["roll", "pitch", "yaw"],
                "force_model": ["roll_damping", "gravity"]},
        attrs={"title": "seasim time-domain simulation", "event": "capsize", "event_time_s": 29.5,
               "interrupted": 0, "scenario": SCENARIO, "seed": 5})
    path = tmp_path_factory.mktemp("replay") / "run.h5"
    write_result(ds, path)
    out = path.parent
    assert _main([str(path), "--rrd", str(out / "run.rrd"), "--mcap", str(out / "run.mcap")]) == 0
    return path, ds


def test_rerun_replay_roll_equals_the_results(result_file, rrd):
    path, ds = result_file
    e = rrd.read_entities(path.parent / "run.rrd")
    assert {"/world/track/ship/hull", "/world/track/waves", "/plots/motions/roll_deg", "/plots/heave/heave_m",
            "/plots/roll_moments/roll_damping_Nm", "/plots/waves/elevation_at_cg_m", "/events"} <= set(e)
    times, roll = rrd.column(e["/plots/motions/roll_deg"], "Scalars:scalars")
    np.testing.assert_array_equal(np.concatenate(roll), np.degrees(ds["attitude"].sel(rotation="roll").values))
    np.testing.assert_allclose(times, ds["time"].values, atol=1e-9)
    _, texts = rrd.column(e["/events"], "TextLog:text")
    texts = [x[0] for x in texts]
    assert any(x.startswith("roll first exceeds 20.0 deg") for x in texts) and any("capsize" in x for x in texts)
    deck_times, deck_texts = rrd.column(e["/events"], "TextLog:text")
    first_wet = [tt for tt, x in zip(deck_times, deck_texts) if x[0].startswith("deck edge first immersed")]
    assert first_wet == [pytest.approx(ds["time"].values[ds["time"].values > 25.0][0], abs=1e-9)]


def test_mcap_replay_values_equal_the_results(result_file):
    from mcap.reader import make_reader

    path, ds = result_file
    with open(path.parent / "run.mcap", "rb") as fh:
        msgs = {}
        for _, channel, message in make_reader(fh).iter_messages():
            msgs.setdefault(channel.topic, []).append(json.loads(message.data))
    assert {"/ship/pose", "/ship/motions", "/waves/elevation", "/forces/roll_damping", "/forces/gravity",
            "/scene"} <= set(msgs)
    assert all(len(msgs[k]) == N for k in msgs if k != "/scene")
    np.testing.assert_array_equal([m["deck_edge_immersion_m"] for m in msgs["/ship/motions"]],
                                  ds["deck_edge_immersion"].values)
    np.testing.assert_array_equal([m["roll_rad"] for m in msgs["/ship/motions"]],
                                  ds["attitude"].sel(rotation="roll").values)
    np.testing.assert_array_equal([m["mx_Nm"] for m in msgs["/forces/gravity"]],
                                  ds["moment"].sel(force_model="gravity", rotation="roll").values)
    # The hull is drawn about G: scene points = library box vertices - (lcg, 0, kg) (kg = 6 m for this box).
    pts = np.array([[p["x"], p["y"], p["z"]] for p in msgs["/scene"][0]["entities"][0]["triangles"][0]["points"]])
    assert pts[:, 2].min() == pytest.approx(-6.0, abs=1e-9)


def test_ensemble_realisation_replay(tmp_path, rrd):
    t = np.arange(200) * 0.1
    roll = np.radians(np.array([5.0, 10.0, 30.0]))[:, None] * np.sin(0.5 * t)
    ens = write_roll_ensemble(tmp_path / "ens.h5", t, roll, seeds=[10, 11, 12], base_seed=10)
    assert _main([str(ens), "--realisation", "2", "--rrd", str(tmp_path / "r2.rrd")]) == 0
    _, values = rrd.column(rrd.read_entities(tmp_path / "r2.rrd")["/plots/motions/roll_deg"], "Scalars:scalars")
    np.testing.assert_array_equal(np.concatenate(values), np.degrees(roll[2]))
    with pytest.raises(ValueError, match="realisation"):
        _main([str(ens), "--realisation", "7", "--rrd", str(tmp_path / "r7.rrd")])


def test_replay_input_errors(result_file, tmp_path):
    path, _ = result_file
    with pytest.raises(ValueError, match="--rrd nor --mcap"):
        _main([str(path)])
    with pytest.raises(ValueError, match="--realisation"):
        _main([str(path), "--realisation", "1", "--mcap", str(tmp_path / "x.mcap")])
    with pytest.raises(ValueError, match="--spawn"):
        _main([str(path), "--spawn", "--mcap", str(tmp_path / "x.mcap")])
    with pytest.raises(FileNotFoundError):
        _main([str(tmp_path / "missing.h5"), "--rrd", str(tmp_path / "x.rrd")])


BOX_IRREGULAR = {"title": "box, irregular", "ship": {"hull": "box", "resolution": "1k", "loading": "even-keel"},
                 "sea": {"kind": "irregular", "seed": 4, "realisation": 0, "components": 40,
                         "system": [{"spectrum": "jonswap", "hs_m": 3.0, "tp_s": 9.0}]},
                 "run": {"duration_s": 10.0, "dt_s": 0.1, "speed_kn": 6.0, "heading_deg": 180.0}}


def _write_ensemble_file(path, t, roll):
    """A two-condition file in the seasim.ensemble.store layout (written here by hand, cheaply)."""
    import h5py

    with h5py.File(path, "w") as f:
        f.attrs.update({"layout": "seasim-ensemble-1", "dt": 0.1, "seed": 4, "scenario": json.dumps(BOX_IRREGULAR),
                        "scenario_source": str(path.parent / "box.toml"), "duration_s": 10.0})
        for c, cond in enumerate([{}, {"speed_kn": 12.0}]):
            g = f.create_group(f"conditions/{c}")
            g.attrs.update({"condition": json.dumps(cond), "dt": 0.1})
            for i in range(2):
                r = g.create_group(f"realisations/{i}")
                r.attrs.update({"seed": 4, "realisation": i, "condition": json.dumps(cond), "event": "completed",
                                "event_time_s": float("nan")})
                for key, units, values in (("time", "s", t), ("roll", "rad", roll * (i + 1 + 2 * c)),
                                           ("pitch", "rad", 0.1 * roll), ("heave", "m", 0.2 + 0.1 * roll)):
                    r.create_dataset(key, data=values).attrs["units"] = units
    return path


def test_seasim_ensemble_file_replays_one_realisation_with_its_scene(tmp_path):
    from seasim.logging.results_replay import ensemble_realisation_inputs

    t = np.arange(101) * 0.1
    roll = np.radians(8.0) * np.sin(0.6 * t)
    path = _write_ensemble_file(tmp_path / "ens.h5", t, roll)
    inputs = ensemble_realisation_inputs(path, 1, condition=1)
    np.testing.assert_array_equal(inputs.pose[:, 3], roll * 4)
    np.testing.assert_array_equal(inputs.pose[:, 2], 0.2 + 0.1 * roll)
    assert inputs.wave.realisation == 1 and inputs.wave.seed == 4  # realisation i of the file's seed
    # Head seas at 12 kn: G moves to -x at 12 * 1852 / 3600 m/s (surge fixed; 1e-9 m/s rounding).
    speed = np.polyfit(t, inputs.pose[:, 0], 1)[0]
    assert speed == pytest.approx(-12.0 * 1852.0 / 3600.0, abs=1e-9)
    assert _main([str(path), "--condition", "1", "--realisation", "1", "--rrd", str(tmp_path / "r.rrd"),
                  "--mcap", str(tmp_path / "r.mcap")]) == 0
    with pytest.raises(ValueError, match="condition"):
        ensemble_realisation_inputs(path, 0)  # two conditions: the condition must be named


@pytest.mark.slow
def test_replay_of_a_real_ensemble_run(tmp_path, rrd):
    # The runner's own file (KCS 3k, 2 conditions x 2 realisations of 8 s: ~25 s on 2 cores).
    import h5py

    from seasim.ensemble import run_ensemble
    from seasim.scenario import load_scenario

    scenario = load_scenario(Path(__file__).resolve().parents[3] / "scenarios" / "kcs_head_seas.toml")
    out = tmp_path / "ens.h5"
    run_ensemble(scenario, n_realisations=2, output=out, workers=1, progress=False, duration=8.0,
                 conditions=[{"speed_kn": 5}, {"speed_kn": 10}])
    assert _main([str(out), "--condition", "1", "--realisation", "1", "--rrd", str(tmp_path / "r.rrd")]) == 0
    with h5py.File(out, "r") as f:
        roll = f["conditions/1/realisations/1/roll"][()]
    _, values = rrd.column(rrd.read_entities(tmp_path / "r.rrd")["/plots/motions/roll_deg"], "Scalars:scalars")
    np.testing.assert_array_equal(np.concatenate(values), np.degrees(roll))
