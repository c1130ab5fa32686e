"""Linear diffraction force: the phase/heading convention of the database, checked two ways.

1. Synthetic coefficients: one regular component, the ship held (all DOFs fixed) or towed
   at U: the recorded load is Re[X a exp(i (eps + k x_0 cos beta - omega t))] with X looked
   up at the encounter frequency.
2. The database's own linear Froude-Krylov coefficients ("check only"), applied through
   the same force model, against the nonlinear Froude-Krylov kernel in a 5 cm wave on the
   held KCS: the same physics by two independent routes (slow; needs the database).
"""

import math
from pathlib import Path

import numpy as np
import pytest

import spectra
from seasim.simulator import body_origin_pose, build_simulation, run_simulation

BASE = ("hydrostatics_froude_krylov", "gravity", "diffraction")
DATABASE = Path(__file__).resolve().parents[3] / "seasim" / "data" / "bem" / "kcs-3k.h5"


def synthetic(slope=0.0):
    omega = np.linspace(0.1, 3.0, 30)
    heading = np.linspace(0.0, math.pi, 7)
    X = np.zeros((omega.size, heading.size, 6), dtype=complex)
    X[:, :, 2] = (1.0e6 + 2.0e6j) * (1.0 + slope * omega)[:, None]
    X[:, :, 4] = -3.0e7j
    return {"omega": omega, "heading": heading, "coefficients": X}


def test_held_ship_gets_the_closed_form_load(box_ship):
    a, lam = 1.0, 120.0
    wave = spectra.RegularWave(2 * a, length=lam).realisation()
    sim = build_simulation(box_ship, wave, forces=BASE, force_settings={"diffraction": synthetic()}, dofs=(),
                           heading=math.pi, dt=0.1, duration=20.0)
    res = run_simulation(sim)
    w = sim.context.waves
    x0 = body_origin_pose(sim.initial_state, sim.cg_body)[0]
    arg = w.phase[0] + w.k[0] * x0 * w.cos_dir[0] - w.omega[0] * res.time
    heave = np.real((1.0e6 + 2.0e6j) * a * np.exp(1j * arg))
    pitch = np.real(-3.0e7j * a * np.exp(1j * arg))
    i = res.force_names.index("diffraction")
    np.testing.assert_allclose(res.loads[:, i, 2], heave, rtol=0, atol=1e-6 * 2.3e6)
    np.testing.assert_allclose(res.loads[:, i, 4], pitch, rtol=0, atol=1e-6 * 3e7)


def test_towed_ship_sees_the_encounter_frequency(box_ship):
    # X_33 = (1 + 2i) 1e6 (1 + 0.5 omega): looked up at omega_e = omega + k U in head seas,
    # and the load oscillates at omega_e because the ship moves through the wave.
    a, lam, U = 1.0, 120.0, 6.0
    wave = spectra.RegularWave(2 * a, length=lam).realisation()
    sim = build_simulation(box_ship, wave, forces=BASE, force_settings={"diffraction": synthetic(0.5)}, dofs=(),
                           speed=U, heading=math.pi, dt=0.05, duration=60.0)
    res = run_simulation(sim)
    w = sim.context.waves
    omega_e = w.omega[0] + w.k[0] * U
    i = res.force_names.index("diffraction")
    f = res.loads[:, i, 2]
    expected_amp = a * abs(1.0e6 + 2.0e6j) * (1 + 0.5 * omega_e)
    assert np.abs(f).max() == pytest.approx(expected_amp, rel=1e-3)
    spectrum = np.abs(np.fft.rfft(f * np.hanning(f.size)))
    freqs = 2 * np.pi * np.fft.rfftfreq(f.size, d=0.05)
    assert freqs[np.argmax(spectrum)] == pytest.approx(omega_e, abs=2 * np.pi / 60.0)


@pytest.mark.slow
@pytest.mark.parametrize("lam_ratio, heading_deg", [(1.0, 180.0), (1.2, 60.0)])
def test_linear_fk_coefficients_reproduce_the_nonlinear_kernel(lam_ratio, heading_deg):
    from seasim.radiation.database import read_database
    from seasim.scenario.model import ShipSpec
    from seasim.ship import ship_from_spec

    # the database is part of the product: a missing one is a failure, not a skip
    assert DATABASE.is_file(), f"{DATABASE.name} is not shipped (build it with tools/build_bem_databases.py kcs)"
    ds = read_database(DATABASE)
    ship = ship_from_spec(ShipSpec(hull="kcs", resolution="3k", loading="design"))
    heading = math.radians(heading_deg)
    wave = spectra.RegularWave(0.1, length=lam_ratio * ship.hydrostatics.lpp).realisation()
    common = dict(dofs=(), heading=heading, dt=0.1)
    sim = build_simulation(ship, wave, forces=BASE, duration=30.0,
                           force_settings={"diffraction": {"database": ds, "force_name": "froude_krylov_check_only"}},
                           **common)
    res = run_simulation(sim)
    calm = run_simulation(build_simulation(ship, None, forces=BASE[:2], duration=0.1, **common))
    nonlinear = res.loads[:, 0, :] - calm.loads[0, 0, :]
    linear = res.loads[:, 2, :]
    # measured: heave 1.2 % / 0.24 %, pitch 0.39 % / 0.75 % of the amplitude; bound 2 %
    # (the 5 cm wave's second-order terms, the KCS mesh's small asymmetric heel at rest,
    # the database's panel mesh of the wetted surface vs the clipped hull mesh)
    for dof in (2, 4):
        amp = np.abs(linear[:, dof]).max()
        assert np.abs(nonlinear[:, dof] - linear[:, dof]).max() < 0.02 * amp, dof
