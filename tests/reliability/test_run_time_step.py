"""Time steps RK4 cannot integrate are refused before a run; divergence during a run is
reported as numerical_divergence, never as a capsize; a genuine capsize still is one."""

import dataclasses
import math
from pathlib import Path

import numpy as np
import pytest

from seasim.cli import main
from seasim.scenario import load_scenario
from seasim.scenario.build import simulation_of
from seasim.scenario.model import ShipSpec
from seasim.ship import ship_from_spec
from seasim.simulator import build_simulation, run_simulation
from seasim.simulator.time_step import (ANGLE_STEP_LIMIT, TimeStepError, rk4_stability_reach, time_scales)

ROOT = Path(__file__).parents[2]
MAIN_JOB = ROOT / "scenarios" / "kcs_parametric_roll.toml"


@pytest.fixture(scope="module")
def box_ship():
    return ship_from_spec(ShipSpec(hull="box", resolution="1k", loading="even-keel"))


def test_rk4_stability_reach_matches_the_textbook_values():
    # R(z) = 1 + z + z^2/2 + z^3/6 + z^4/24: |R(-2.7853)| = 1 on the real axis, |R(i 2 sqrt 2)| = 1
    assert rk4_stability_reach(-1.0) == pytest.approx(2.7853, abs=2e-4)
    assert rk4_stability_reach(1j) == pytest.approx(2 * math.sqrt(2), abs=2e-4)
    z = 2.5 * np.exp(1j * 3 * math.pi / 4)  # inside the region along the 135 deg ray
    assert abs(1 + z + z ** 2 / 2 + z ** 3 / 6 + z ** 4 / 24) < 1 and rk4_stability_reach(z) > 2.5


def test_natural_frequency_is_the_box_heave_frequency(box_ship):
    # box 100 x 20 m at 6 m draft, rigid mass only: omega_n^2 = rho g A_wp / (rho V) = g / T
    sim = build_simulation(box_ship, None, dofs=("heave", "roll", "pitch"), dt=0.05, duration=1.0)
    heave = next(s for s in time_scales(sim) if s.mode.startswith("heave"))
    assert abs(heave.eigenvalue) == pytest.approx(math.sqrt(9.80665 / 6.0), rel=0.01)


def test_dt_5_s_is_refused_before_the_run_naming_the_mode_and_the_safe_dt(box_ship):
    with pytest.raises(TimeStepError) as err:
        build_simulation(box_ship, None, dofs=("heave", "roll", "pitch"), dt=5.0, duration=600.0)
    text = str(err.value)
    # pitch is the fastest: GM_L = KB + L^2 / (12 T) - KG = 3 + 138.9 - 6 m, kyy = 25 m,
    # omega_n = sqrt(g GM_L) / kyy = 1.460 rad/s: stable to 2.828 / 1.460 = 1.94 s, safe 1.94 / 1.5 = 1.29 s
    omega = math.sqrt(9.80665 * (3.0 + 100.0 ** 2 / 72.0 - 6.0)) / 25.0
    assert "dt: got 5 s" in text and "pitch natural frequency" in text and "largest safe dt" in text
    assert f"omega_n = {omega:.3g} rad/s" in text and "is 1.2 s" in text


def test_dt_5_s_in_a_scenario_exits_2_and_writes_nothing(tmp_path, capsys):
    text = MAIN_JOB.read_text().replace("dt_s = 0.05", "dt_s = 5.0")
    path = tmp_path / "coarse.toml"
    path.write_text(text)
    out = tmp_path / "coarse.h5"
    assert main(["run", str(path), "-o", str(out), "--no-progress"]) == 2
    err = capsys.readouterr().err
    assert "dt: got 5 s" in err and "largest safe dt" in err
    assert not out.exists() and not list(tmp_path.glob("*.h5*")) and not list(tmp_path.glob(".*tmp*"))
    assert main(["validate", str(path)]) == 2
    assert "dt: got 5 s" in capsys.readouterr().err


def test_state_space_radiation_at_a_coarse_dt_is_refused_by_its_fastest_pole():
    scenario = load_scenario(MAIN_JOB)
    # the shipped KCS fit's fastest pole is |lambda| = 3.05 1/s: dt = 2 s puts |lambda dt| = 6.1
    # far outside RK4's stability region (reach 2.785 on the real axis, 2.83 on the imaginary)
    coarse = dataclasses.replace(scenario, run=dataclasses.replace(scenario.run, dt=2.0))
    with pytest.raises(TimeStepError, match=r"dt: got 2 s.*radiation state-space pole of the"):
        simulation_of(coarse)
    # the shipped dt passes, with the pole as the limit
    sim = simulation_of(scenario, duration=1.0)
    assert time_scales(sim)[0].mode.startswith("radiation state-space pole")
    assert sim.dt <= time_scales(sim)[0].safe_dt


def test_state_space_radiation_at_a_coarse_dt_diverges_and_is_never_a_capsize(monkeypatch):
    """A coarse dt run anyway (check switched off): the fastest memory pole at |lambda| =
    3.05 1/s gives |lambda dt| = 6.1 at dt = 2 s, far outside RK4's region; the run must end
    as numerical_divergence with a message, not as capsize or pitch_limit."""
    import seasim.simulator.time_step as time_step

    monkeypatch.setattr(time_step, "check_time_step", lambda sim: None)
    scenario = load_scenario(MAIN_JOB)
    scenario = dataclasses.replace(scenario, run=dataclasses.replace(scenario.run, dt=2.0))
    res = run_simulation(simulation_of(scenario, duration=120.0))
    assert res.event == "numerical_divergence", (res.event, res.message)
    assert res.diverged and "numerical divergence" in res.message and "not a capsize" in res.message
    assert res.time[-1] < 120.0
    assert res.to_dataset().attrs["event"] == "numerical_divergence"


def test_cli_exits_3_on_divergence_and_keeps_the_record(tmp_path, capsys, monkeypatch):
    import seasim.simulator.time_step as time_step

    monkeypatch.setattr(time_step, "check_time_step", lambda sim: None)
    text = MAIN_JOB.read_text().replace("dt_s = 0.05", "dt_s = 2.0")
    path = tmp_path / "diverges.toml"
    path.write_text(text)
    out = tmp_path / "diverges.h5"
    assert main(["run", str(path), "-o", str(out), "--no-progress", "--duration", "120"]) == 3
    captured = capsys.readouterr()
    assert "numerical divergence" in captured.err and "capsize " not in captured.out.replace("capsize_", "")
    from seasim.results import read_result

    ds = read_result(out)
    assert ds.attrs["event"] == "numerical_divergence" and "numerical divergence" in ds.attrs["event_message"]


def test_a_non_finite_state_is_divergence(box_ship):
    sim = build_simulation(box_ship, None, dofs=("heave", "roll", "pitch"), dt=0.05, duration=1.0)
    sim.initial_state[8] = math.nan  # heave velocity
    res = run_simulation(sim)
    assert res.event == "numerical_divergence" and res.steps_done == 1
    assert "non-finite state" in res.message and "w" in res.message


def test_a_genuine_capsize_is_still_a_capsize(box_ship):
    """Box barge with KG raised to 8.4 m (GM 0.16 m) released at 60 deg, past its angle of
    vanishing stability (between 55 and 60 deg: released at 55 deg it swings back): it rolls over
    on a smooth path (about 1 deg per step, a twentieth of the divergence limit) and ends as a
    capsize at the 80 deg limit."""
    ship = ship_from_spec(ShipSpec(hull="box", resolution="1k", loading="even-keel", kg=8.4))
    sim = build_simulation(ship, None, dofs=("heave", "roll", "pitch"), dt=0.05, duration=60.0,
                           initial_roll=math.radians(60.0), roll_limit=math.radians(80.0))
    res = run_simulation(sim)
    assert res.event == "capsize", (res.event, res.message)
    assert abs(res.roll[-1]) > math.radians(80.0) and res.steps_done > 10
    steps = np.abs(np.diff(res.states[:, 3:5], axis=0))
    assert steps.max() < 0.1 * ANGLE_STEP_LIMIT
    assert res.message.startswith("capsize at t =")
    sim.initial_state[3] = math.radians(55.0)  # inside the vanishing angle: no capsize
    assert run_simulation(sim).event == "completed"


@pytest.mark.parametrize("path", sorted((ROOT / "scenarios").glob("*.toml")), ids=lambda p: p.stem)
def test_every_shipped_scenario_has_a_safe_and_accurate_time_step(path):
    """Refused here if dt were unstable; and the accuracy warning (T_e/8) agrees with the
    shipped dt (measured converged: tools/timestep_convergence.py, see TimeStepWarning)."""
    import warnings

    from seasim.simulator import TimeStepWarning

    with warnings.catch_warnings():
        warnings.simplefilter("error", TimeStepWarning)
        sim = simulation_of(load_scenario(path), duration=1.0)
    fastest = time_scales(sim)[0]
    assert sim.dt <= fastest.safe_dt, fastest.mode


def test_the_result_does_not_depend_on_how_the_run_is_chunked(box_ship):
    """Chunks follow wall time, so their lengths vary from run to run: the time of step n is
    n dt from the run's origin in every chunking, and the records are bit-identical."""
    wave = __import__("spectra").RegularWave(2.0, length=100.0).realisation()
    sim = build_simulation(box_ship, wave, dofs=("heave", "roll", "pitch"), dt=0.05, duration=20.0,
                           initial_roll=math.radians(3.0), speed=3.0)
    a = run_simulation(sim, chunk_steps=7)
    b = run_simulation(sim, chunk_seconds=0.01)
    c = run_simulation(sim, chunk_steps=400)
    for other in (b, c):
        assert np.array_equal(a.time, other.time) and np.array_equal(a.states, other.states)
        assert np.array_equal(a.loads, other.loads)
