"""In waves: symmetry keeps roll at zero in head seas; a box heaves with a long wave."""

import math

import numpy as np
import pytest

import spectra
from seasim.simulator import build_simulation, run_simulation

G = 9.80665


def test_symmetric_hull_in_head_seas_keeps_zero_roll(box_ship):
    # Box barge (port-starboard symmetric mesh), regular head wave lambda = L, H = 4 m,
    # 6 DOF free but surge held at 3 m/s.  Without a disturbance the roll, sway and yaw
    # stay at round-off: bound 1e-8 rad over 120 s.  With 1 deg roll it rolls.
    wave = spectra.RegularWave(4.0, length=100.0).realisation(ramp_duration=20.0)
    common = dict(dofs=("heave", "roll", "pitch", "sway", "yaw"), speed=3.0, heading=math.pi, dt=0.05,
                  duration=120.0)
    res = run_simulation(build_simulation(box_ship, wave, **common))
    assert res.event == "completed"
    assert np.abs(res.states[:, 3]).max() < 1e-8
    assert np.abs(res.states[:, 5] + math.pi).max() < 1e-8
    assert np.abs(res.states[:, 4]).max() > 1e-3  # it does pitch
    disturbed = run_simulation(build_simulation(box_ship, wave, initial_roll=math.radians(1.0), **common))
    assert np.abs(disturbed.states[:, 3]).max() > math.radians(0.5)


@pytest.mark.filterwarnings("ignore::seasim.kernels.hull_force.PanelResolutionWarning")
def test_symmetric_hull_in_irregular_head_seas_keeps_zero_roll(box_ship):
    # Long-crested JONSWAP head sea (100 components, seeded), 3-DOF: the port-starboard
    # symmetric box gets no roll moment; bound 1e-8 rad over 40 s.  (The 1k box is coarse
    # for the shortest components -- the warning -- which does not touch the symmetry.)
    state = spectra.SeaState(systems=[spectra.WaveSystem(spectrum=spectra.Jonswap(hs=4.0, tp=10.0))])
    waves = spectra.realise(state, n_components=100, seed=3, ramp_duration=10.0, duration=40.0)
    res = run_simulation(build_simulation(box_ship, waves, dofs=("heave", "roll", "pitch"), speed=4.0, dt=0.05,
                                          duration=40.0))
    assert np.abs(res.states[:, 3]).max() < 1e-8
    assert np.abs(res.states[:, 2] - res.states[0, 2]).max() > 0.05  # it does heave


def test_box_heave_follows_a_long_wave(box_ship):
    # Heave only, lambda = 20 L: hydrostatic limit.  Linear theory for the wall-sided box:
    # heave amplitude / a = exp(-k T) sinc(k L / 2) / (1 - (omega / omega_n)^2) with
    # omega_n^2 = rho g A_wp / m (no added mass: radiation is off).  Fitting the record
    # on the wave and the (undamped) free oscillation, the wave part matches to 0.5 %
    # (the residual: the 2nd-order FK terms of a 1 m wave, O(k a) = 3e-3).
    L, B, T = 100.0, 20.0, 6.0
    lam, a = 20 * L, 1.0
    k = 2 * math.pi / lam
    omega = math.sqrt(G * k)
    wave = spectra.RegularWave(2 * a, length=lam).realisation(ramp_duration=0.0)
    sim = build_simulation(box_ship, wave, dofs=("heave",), dt=0.1, duration=400.0,
                           force_settings={"roll_damping": {"model": "polynomial"}})
    res = run_simulation(sim)
    omega_n = math.sqrt(box_ship.rho * G * L * B / box_ship.mass)
    t = res.time
    z = res.states[:, 2] - sim.initial_state[2]
    basis = np.column_stack([np.cos(omega * t), np.sin(omega * t), np.cos(omega_n * t), np.sin(omega_n * t)])
    coef, *_ = np.linalg.lstsq(basis, z, rcond=None)
    amplitude = math.hypot(coef[0], coef[1])
    expected = a * math.exp(-k * T) * math.sin(k * L / 2) / (k * L / 2) / (1 - (omega / omega_n) ** 2)
    assert amplitude == pytest.approx(expected, rel=0.005)
    assert abs(amplitude - a) < 0.05 * a  # and close to the wave itself


def test_deck_edge_immersion_is_flagged_not_a_stop(box_ship):
    # Heave only, a 14 m regular wave (crest 7 m above the calm surface) on a box with 6 m
    # freeboard: a steep short wave the box cannot follow must wash over the deck edge;
    # a 2 m wave must not.  The run continues either way.
    def run(height):
        wave = spectra.RegularWave(height, length=150.0).realisation(ramp_duration=10.0)
        sim = build_simulation(box_ship, wave, dofs=("heave",), dt=0.05, duration=40.0)
        return run_simulation(sim)

    high, low = run(14.0), run(2.0)
    assert high.event == "completed" and high.deck_edge_immersed
    assert not low.deck_edge_immersed
    # wave elevation at G: the incident wave at x_G(t), bounded by its amplitude
    assert np.abs(low.wave_elevation_at_cg).max() == pytest.approx(1.0, rel=0.01)


def test_coarse_time_step_for_the_encounter_period_warns(box_ship):
    from seasim.simulator.model import TimeStepWarning

    wave = spectra.RegularWave(2.0, length=100.0).realisation()  # T = 8.0 s
    # head seas at 8 m/s: omega_e = omega + k U = 0.785 + 0.0628 * 8 -> T_e = 4.9 s, T_e/8 = 0.61 s
    with pytest.warns(TimeStepWarning, match="T_e/8 = 0.61"):
        build_simulation(box_ship, wave, speed=8.0, dt=0.7, duration=1.0)
    import warnings

    with warnings.catch_warnings():
        warnings.simplefilter("error", TimeStepWarning)
        build_simulation(box_ship, wave, speed=0.0, dt=0.7, duration=1.0)  # T/8 = 1.0 s at rest
