"""KCS 3k heave and pitch in regular head waves (1 m wave) against frequency-domain RAOs
from the same Capytaine database.

Zero speed (``test_heave_pitch_rao_head_seas``):

    RAO = [-omega^2 (M_RB + A(omega)) - i omega B(omega) + C]^-1 (X_FK + X_D) a

with C the heave-pitch restoring of the nonlinear kernel itself, linearised by central
differences about the equilibrium (so both sides share the hydrostatics). The time
domain uses: nonlinear Froude-Krylov + hydrostatics, radiation memory (the state-space fit
or the convolution with K(t), both from the database), linear diffraction. Bound 4 %: the
memory model (the state-space fit reproduces A, B within 2 % for heave and 5 % for pitch
of their range, tests/seasim/radiation/test_shipped_state_space.py), the nonlinear FK at
H/lambda = 1/230 and the wetted-mesh difference. Measured ratios time/frequency domain
(``pytest -m slow -s``, printed) are in the README notes.

Forward speed (``test_heave_pitch_rao_head_seas_forward_speed``, Fn = 0.1, U = 4.75 m/s):
the simulator at constant speed against :func:`seasim.radiation.rao.time_domain_model_rao`,
the frequency-domain equation of the same physics at the encounter frequency omega_e:
zero-speed A, B at omega_e on the body-axis velocities (w = z' + U theta) plus the pitch-row
speed terms (together Salvesen-Tuck-Faltinsen's A(U), B(U), ``seasim.radiation.forward_speed``),
the Froude-Krylov force of the wave at its own frequency omega_0, the zero-speed diffraction
at omega_e (this 3k database has no forward-speed axis). A, B are those of the memory model
the run uses (the state-space fit's or K(t)'s own frequency response), so the check is of
the model's dynamics, not of the fit: 4 % bound for the nonlinear FK and the time
integration. Measured (``-s``): 0.976-0.999 heave, 0.992-1.005 pitch; with Capytaine's A, B
instead 0.937-0.997 and 0.996-1.037. lambda = 0.8 L is left out at this speed: omega_e =
0.74 rad/s is the heave resonance, where the heave RAO hangs on the damping and the
coupling. Capytaine's own forward-speed RAO and the S175 at 10 and 20 kn:
``python tools/rao_forward_speed.py`` and ``test_rao_forward_speed_s175.py``.
"""

import math
from pathlib import Path

import numpy as np
import pytest

import spectra
from seasim.radiation.rao import HEAVE_PITCH, encounter_frequency, time_domain_model_rao
from seasim.simulator import build_simulation, run_simulation

DATABASE = Path(__file__).resolve().parents[3] / "seasim" / "data" / "bem" / "kcs-3k.h5"
FROUDE = 0.1


def read_shipped_database():
    """The shipped KCS 3k database; it is part of the product, so a missing one fails."""
    from seasim.radiation.database import read_database

    assert DATABASE.is_file(), f"{DATABASE} is not shipped (build it: python tools/build_bem_databases.py kcs)"
    return read_database(DATABASE)


def restoring_matrix(sim):
    """-d(load)/d(q) for q = heave, pitch of G about the initial state (body axes about G)."""
    from seasim.radiation.rao import heave_pitch_restoring

    return heave_pitch_restoring(sim)


def simulate_heave_pitch(ds, lam_ratio, radiation, speed=0.0, a=0.5):
    """Time-domain heave and pitch amplitudes at the encounter frequency, and the simulation."""
    from seasim.scenario.model import ShipSpec
    from seasim.ship import ship_from_spec

    ship = ship_from_spec(ShipSpec(hull="kcs", resolution="3k", loading="design"))
    wave = spectra.RegularWave(2 * a, length=lam_ratio * ship.hydrostatics.lpp).realisation(ramp_duration=30.0)
    sim = build_simulation(ship, wave, forces=("hydrostatics_froude_krylov", "gravity", radiation, "diffraction"),
                           force_settings={radiation: {"database": ds}, "diffraction": {"database": ds}},
                           dofs=("heave", "pitch"), heading=math.pi, speed=speed, dt=0.1, duration=250.0)
    res = run_simulation(sim)
    w0 = float(sim.context.waves.omega[0])
    we = encounter_frequency(w0, speed, math.pi, float(sim.context.waves.g))
    steady = res.time > 130.0
    t = res.time[steady]
    basis = np.column_stack([np.cos(we * t), np.sin(we * t), np.ones_like(t)])
    simulated = []
    for i in HEAVE_PITCH:
        c, *_ = np.linalg.lstsq(basis, res.states[steady, i], rcond=None)
        simulated.append(math.hypot(c[0], c[1]))
    return np.array(simulated), sim, w0, we


def mass_matrix(sim):
    return np.diag([sim.mass, sim.inertia[1, 1]])


@pytest.mark.slow
@pytest.mark.parametrize("radiation", ["radiation_state_space", "radiation_convolution"])
@pytest.mark.parametrize("lam_ratio", [0.8, 1.0, 1.3])
def test_heave_pitch_rao_head_seas(lam_ratio, radiation):
    ds = read_shipped_database()
    a = 0.5
    simulated, sim, w0, _ = simulate_heave_pitch(ds, lam_ratio, radiation, 0.0, a)
    rao = time_domain_model_rao(ds, mass_matrix(sim), restoring_matrix(sim), w0) * a
    print(f"\nzero speed, lambda/L = {lam_ratio}, {radiation}: time/frequency domain heave "
          f"{simulated[0] / abs(rao[0]):.4f}, pitch {simulated[1] / abs(rao[1]):.4f}")
    np.testing.assert_allclose(simulated, np.abs(rao), rtol=0.04)


def memory_coefficients(ds, radiation):
    """omega -> (A, B) 6 x 6 of the memory model the simulation uses (its own frequency response)."""
    from seasim.radiation.database import state_space_of
    from seasim.radiation.impulse_response import ogilvie_coefficients
    from seasim.radiation.state_space import frequency_response

    a_inf = ds["added_mass_inf"].values
    if radiation == "radiation_state_space":
        ss = state_space_of(ds)
        return lambda w: tuple(x[0] for x in frequency_response(ss, [w], a_inf))
    return lambda w: tuple(x[0] for x in ogilvie_coefficients(ds["time"].values, ds["impulse_response"].values,
                                                                a_inf, np.array([w])))


@pytest.mark.slow
@pytest.mark.parametrize("radiation", ["radiation_state_space", "radiation_convolution"])
@pytest.mark.parametrize("lam_ratio", [1.0, 1.3])
def test_heave_pitch_rao_head_seas_forward_speed(lam_ratio, radiation):
    ds = read_shipped_database()
    a = 0.5
    speed = FROUDE * math.sqrt(9.80665 * 230.0)
    simulated, sim, w0, we = simulate_heave_pitch(ds, lam_ratio, radiation, speed, a)
    M, C = mass_matrix(sim), restoring_matrix(sim)
    own = time_domain_model_rao(ds, M, C, w0, speed=speed, coefficients=memory_coefficients(ds, radiation)) * a
    bem = time_domain_model_rao(ds, M, C, w0, speed=speed) * a
    no_speed_terms = time_domain_model_rao(ds, M, C, w0, speed=0.0) * a
    print(f"\nFn {FROUDE}, lambda/L = {lam_ratio}, omega_0 {w0:.4f}, omega_e {we:.4f} rad/s, {radiation}: "
          f"time domain heave {simulated[0] / a:.4f} m/m, pitch {math.degrees(simulated[1]) / a:.4f} deg/m; "
          f"ratio to the FD model with the memory's own A, B: {simulated[0] / abs(own[0]):.4f}, "
          f"{simulated[1] / abs(own[1]):.4f}; with Capytaine's A, B: {simulated[0] / abs(bem[0]):.4f}, "
          f"{simulated[1] / abs(bem[1]):.4f}")
    # the speed terms of the model matter here: without them the RAO is off by more than the bound
    assert np.max(np.abs(simulated / np.abs(no_speed_terms) - 1)) > 0.04
    np.testing.assert_allclose(simulated, np.abs(own), rtol=0.04)
