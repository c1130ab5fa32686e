"""A scenario runs end to end (library API and ``seasim run``); bad force settings are named."""

import math
import textwrap

import pytest

from seasim.forces import ForceSettingError, available_forces
from seasim.scenario import ScenarioError, load_scenario
from seasim.scenario import tables
from seasim.scenario.build import simulation_of
from seasim.simulator import run_simulation

SCENARIO = """
title = "box, oblique regular wave"
[ship]
hull = "box"
resolution = "1k"
loading = "even-keel"
[sea]
kind = "regular"
height_m = 2.0
length_m = 150.0
[run]
heading_deg = 150.0
duration_s = 10.0
dt_s = 0.05
dofs = ["heave", "roll", "pitch"]
initial_roll_deg = 2.0
forces = ["hydrostatics_froude_krylov", "gravity", "roll_damping"]  # the box has no database: no radiation
[forces.roll_damping]
model = "fraction_of_critical"
zeta = 0.05
"""


def write(tmp_path, text):
    path = tmp_path / "s.toml"
    path.write_text(textwrap.dedent(text))
    return path


def test_scenario_force_names_are_the_force_modules():
    assert set(tables.FORCE_NAMES) <= set(available_forces())
    assert set(tables.FORCE_TABLES) == set(tables.FORCE_NAMES)


def test_scenario_runs_and_cli_writes_result(tmp_path):
    from seasim.cli import run as run_cli
    from seasim.results import read_result
    import argparse

    scn = load_scenario(write(tmp_path, SCENARIO))
    sim = simulation_of(scn)
    assert sim.settings["force_settings"]["roll_damping"]["zeta"] == 0.05
    assert sim.initial_state[3] == pytest.approx(math.radians(2.0), abs=1e-9)
    res = run_simulation(sim)
    assert res.event == "completed" and res.time[-1] == pytest.approx(10.0)

    parser = argparse.ArgumentParser()
    run_cli.register(parser.add_subparsers())
    out = tmp_path / "r.h5"
    args = parser.parse_args(["run", str(tmp_path / "s.toml"), "-o", str(out), "--duration", "2", "--no-progress"])
    assert args.func(args) == 0
    ds = read_result(out)
    assert ds["time"].values[-1] == pytest.approx(2.0)
    assert "box, oblique regular wave" in ds.attrs["scenario"]


def test_force_table_for_an_unselected_force_is_an_error(tmp_path):
    text = SCENARIO.replace('"gravity", "roll_damping"]  # the box', '"gravity"]  # the box')
    with pytest.raises(ScenarioError, match=r"\[forces.roll_damping\] is set but 'roll_damping' is not in"):
        load_scenario(write(tmp_path, text))


def test_damping_key_of_another_model_is_named(tmp_path):
    with pytest.raises(ScenarioError, match="b1_Nms = 1.0 does not apply to model"):
        load_scenario(write(tmp_path, SCENARIO.replace("zeta = 0.05", "zeta = 0.05\nb1_Nms = 1.0")))


def test_unknown_force_name_in_library_call(box_ship):
    from seasim.simulator import build_simulation

    with pytest.raises(ForceSettingError, match="'wind'"):
        build_simulation(box_ship, None, forces=("gravity", "wind"), duration=1.0)


def test_decay_run_cli_recovers_the_scenario_damping(tmp_path, capsys):
    import argparse
    import json

    from seasim.cli import decay as decay_cli

    path = write(tmp_path, SCENARIO.replace("zeta = 0.05", "zeta = 0.04"))
    parser = argparse.ArgumentParser()
    decay_cli.register(parser.add_subparsers())
    args = parser.parse_args(["decay", "run", str(path), "--roll-deg", "3", "--duration", "150", "--json",
                              "--csv", str(tmp_path / "d.csv")])
    assert args.func(args) == 0
    out = json.loads(capsys.readouterr().out)
    # [sea] ignored (calm), zeta = 0.04 of critical on I44 (no radiation): recovered within 1 %
    assert out["zeta"] == pytest.approx(0.04, rel=0.01)
    assert out["small_amplitude_natural_period_s"] == pytest.approx(out["dry_period_from_gm_s"], rel=0.01)
    assert (tmp_path / "d.csv").read_text().startswith("time,phi\n")


def test_ctrl_c_between_chunks_keeps_what_was_computed(box_ship):
    from seasim.simulator import build_simulation

    sim = build_simulation(box_ship, None, dofs=("heave", "roll", "pitch"), dt=0.1, duration=10.0,
                           initial_roll=0.02)

    def interrupt(done, total):
        raise KeyboardInterrupt

    res = run_simulation(sim, chunk_steps=30, progress=interrupt)
    assert res.interrupted and res.event == "interrupted"
    assert res.steps_done == 30 and len(res.time) == 30 and res.time[-1] == pytest.approx(2.9)
    assert res.to_dataset().attrs["interrupted"] == 1
