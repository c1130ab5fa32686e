"""Linear diffraction force: the phase/heading convention of the database, checked two ways.

1. Synthetic coefficients: one regular component, the ship held (all DOFs fixed) or towed
   at U: the recorded load is Re[X a exp(i (eps + k x_0 cos beta - omega t))] with X looked
   up at the wave frequency (the default without a speed axis) or at the encounter
   frequency (``speed_model = "encounter_mapping"``).
2. The database's own linear Froude-Krylov coefficients ("check only"), applied through
   the same force model, against the nonlinear Froude-Krylov kernel in a 5 cm wave on the
   held KCS: the same physics by two independent routes (slow; needs the database).
"""

import math
import sys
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


@pytest.mark.parametrize("speed_model", ["auto", "wave_frequency", "encounter_mapping"])
def test_towed_ship_sees_the_encounter_frequency(box_ship, speed_model):
    # X_33 = (1 + 2i) 1e6 (1 + 0.5 omega): looked up at omega (default: no speed axis) or at
    # omega_e = omega + k U in head seas (encounter mapping), and the load oscillates at
    # omega_e because the ship moves through the wave.
    a, lam, U = 1.0, 120.0, 6.0
    wave = spectra.RegularWave(2 * a, length=lam).realisation()
    sim = build_simulation(box_ship, wave, forces=BASE, dofs=(), speed=U, heading=math.pi, dt=0.05, duration=60.0,
                           force_settings={"diffraction": {**synthetic(0.5), "speed_model": speed_model}})
    res = run_simulation(sim)
    w = sim.context.waves
    omega_e = w.omega[0] + w.k[0] * U
    looked_up = omega_e if speed_model == "encounter_mapping" else w.omega[0]
    assert sim.settings["force_settings"]["diffraction"]["speed_model"] == (
        "encounter_mapping" if speed_model == "encounter_mapping" else "wave_frequency")
    i = res.force_names.index("diffraction")
    f = res.loads[:, i, 2]
    expected_amp = a * abs(1.0e6 + 2.0e6j) * (1 + 0.5 * looked_up)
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


def heading_dependent():
    """Synthetic coefficients that differ per heading (so a wrong apparent heading shows)."""
    omega = np.linspace(0.1, 3.0, 30)
    heading = np.linspace(0.0, math.pi, 7)
    X = np.zeros((omega.size, heading.size, 6), dtype=complex)
    X[:, :, 1] = (0.5e6 - 1.0e6j) * (1.0 + heading)[None, :]
    X[:, :, 2] = (1.0e6 + 2.0e6j) * (1.0 + 0.3 * omega)[:, None] * (1.0 + 2.0 * heading)[None, :]
    X[:, :, 4] = -3.0e7j * (1.0 + heading)[None, :] + 1.0e7
    return {"omega": omega, "heading": heading, "coefficients": X}


@pytest.mark.parametrize("relative_heading_deg", [0.0, 45.0, 315.0])
def test_overtaken_wave_is_the_apparent_wave_of_the_opposite_heading(box_ship, relative_heading_deg):
    """Following and quartering seas, ship faster than the wave's phase speed along its
    course (omega - k U cos b < 0): the load is that of a ship at rest in the apparent wave,
    heading b + pi, frequency |omega_e|, with the complex amplitude of the elevation the ship
    actually meets at its origin: Re[X(|omega_e|, b + pi) A_app exp(-i |omega_e| t)]."""
    a, lam, U = 1.0, 40.0, 14.0
    mu = math.radians(relative_heading_deg)
    wave = spectra.RegularWave(2 * a, length=lam).realisation()
    settings = {**heading_dependent(), "speed_model": "encounter_mapping"}
    sim = build_simulation(box_ship, wave, forces=BASE, force_settings={"diffraction": settings}, dofs=(),
                           speed=U, heading=mu, dt=0.05, duration=40.0)
    res = run_simulation(sim)
    w = sim.context.waves
    k, omega = w.k[0], w.omega[0]
    omega_e = omega - k * U * math.cos(mu)
    assert omega_e < -0.05                                  # overtaken
    model = sim.settings["force_settings"]["diffraction"]
    assert model["n_overtaken_components"] == 1 and model["speed_model"] == "encounter_mapping"
    # the elevation met at the moving body origin, as a sinusoid at |omega_e|
    x0 = np.array([body_origin_pose(s, sim.cg_body) for s in res.states[:, :12]])
    beta = math.atan2(w.sin_dir[0], w.cos_dir[0])
    eta = a * np.cos(k * (x0[:, 0] * math.cos(beta) + x0[:, 1] * math.sin(beta)) - omega * res.time + w.phase[0])
    basis = np.column_stack([np.cos(-omega_e * res.time), np.sin(-omega_e * res.time)])
    c, *_ = np.linalg.lstsq(basis, eta, rcond=None)
    A_app = c[0] + 1j * c[1]                                # eta = Re[A_app exp(-i |omega_e| t)]
    assert abs(A_app) == pytest.approx(a, rel=1e-6)
    b_app = np.mod(mu + math.pi, 2 * math.pi)
    mirror = b_app > math.pi
    b_look = 2 * math.pi - b_app if mirror else b_app
    sign = np.array([1, -1, 1, -1, 1, -1]) if mirror else np.ones(6)
    i = res.force_names.index("diffraction")
    for dof in (1, 2, 4):
        coeff = settings["coefficients"][:, :, dof]
        X_re = np.interp(b_look, settings["heading"], [np.interp(-omega_e, settings["omega"], coeff[:, h].real)
                                                       for h in range(7)])
        X_im = np.interp(b_look, settings["heading"], [np.interp(-omega_e, settings["omega"], coeff[:, h].imag)
                                                       for h in range(7)])
        expected = np.real(sign[dof] * (X_re + 1j * X_im) * A_app * np.exp(1j * omega_e * res.time))
        np.testing.assert_allclose(res.loads[:, i, dof], expected, rtol=0, atol=1e-6 * np.abs(expected).max())


def test_forward_speed_diffraction_is_read_at_the_wave_frequency_and_interpolated_in_speed(box_ship):
    """speed_model = "forward_speed": X(omega, b; U) linear in U between the stored speeds
    (U = 0: the zero-speed table), looked up at the wave's own frequency, and the overtaken
    components conjugated out of Capytaine's apparent-wave form."""
    import xarray as xr

    base = heading_dependent()
    speeds = np.array([5.0, 10.0])
    Xs = np.stack([base["coefficients"] * (1 + 0.1 * U) * np.exp(0.05j * U) for U in speeds])
    zero = xr.Dataset({"diffraction_force": (("omega", "heading", "influenced_dof"), base["coefficients"])},
                      coords={"omega": base["omega"], "heading": base["heading"]},
                      attrs={"g_m_s2": 9.80665, "cog_body_m": [0.0, 0.0, 6.0]})
    fs = xr.Dataset({"diffraction_force_speed": (("forward_speed", "omega", "heading", "influenced_dof"), Xs)},
                    coords={"forward_speed": speeds, "omega": base["omega"], "heading": base["heading"]})
    from seasim.radiation.forward_speed_database import diffraction_at_speed

    for U, lam, mu in ((7.5, 120.0, math.pi), (7.5, 40.0, 0.0)):
        om, hd, X = diffraction_at_speed(fs, zero, U)
        w0 = math.sqrt(9.80665 * 2 * math.pi / lam)
        k0 = w0 * w0 / 9.80665
        h = 0 if mu == 0.0 else 6
        row = 0.5 * (Xs[0] + Xs[1])
        overtaken = (w0 - k0 * 5.0 * math.cos(mu) < 0, w0 - k0 * 10.0 * math.cos(mu) < 0)
        wave = spectra.RegularWave(2.0, length=lam).realisation()
        sim = build_simulation(box_ship, wave, forces=BASE, dofs=(), speed=U, heading=mu, dt=0.05, duration=0.1,
                               force_settings={"diffraction": {"database": zero, "forward_speed": fs,
                                                               "speed_model": "forward_speed"}})
        m = next(f for f in sim.forces if f.name == "diffraction")
        got = m.params[0][0] + 1j * m.params[1][0]          # X a of the one component, amplitude 1 m
        expected = np.array([np.interp(w0, om, X[:, h, d].real) + 1j * np.interp(w0, om, X[:, h, d].imag)
                             for d in range(6)])
        np.testing.assert_allclose(got, expected, rtol=1e-12, atol=1e-6)
        if not any(overtaken):
            ref = np.array([np.interp(w0, base["omega"], row[:, h, d].real)
                            + 1j * np.interp(w0, base["omega"], row[:, h, d].imag) for d in range(6)])
            np.testing.assert_allclose(got, ref, rtol=1e-12, atol=1e-6)
        else:
            # at the stored 10 m/s this wave is overtaken: that row enters conjugated
            _, _, X10 = diffraction_at_speed(fs, zero, 10.0)
            over = om - om ** 2 / 9.80665 * 10.0 * math.cos(mu) < 0
            assert over.any() and (~over).any()
            np.testing.assert_allclose(X10[over, h], np.conj(Xs[1][over, h]), rtol=1e-12)
            np.testing.assert_allclose(X10[~over, h], Xs[1][~over, h], rtol=1e-12)


def test_forward_speed_diffraction_falls_back_where_it_has_no_headings(box_ship):
    """A forward-speed axis computed for head and following seas only does not serve a
    quartering wave (it would be interpolated across 180 deg): that component uses the
    encounter mapping, and the model says so."""
    import xarray as xr

    base = heading_dependent()
    fs = xr.Dataset({"diffraction_force_speed": (("forward_speed", "omega", "heading", "influenced_dof"),
                                                 base["coefficients"][None][:, :, [0, 6]] * 1.1)},
                    coords={"forward_speed": [8.0], "omega": base["omega"], "heading": [0.0, math.pi]})
    zero = xr.Dataset({"diffraction_force": (("omega", "heading", "influenced_dof"), base["coefficients"])},
                      coords={"omega": base["omega"], "heading": base["heading"]},
                      attrs={"g_m_s2": 9.80665, "cog_body_m": [0.0, 0.0, 6.0]})
    wave = spectra.RegularWave(2.0, length=120.0).realisation()
    counts = {}
    for mu_deg in (180.0, 135.0):
        sim = build_simulation(box_ship, wave, forces=BASE, dofs=(), speed=6.0, heading=math.radians(mu_deg),
                               dt=0.05, duration=0.1,
                               force_settings={"diffraction": {"database": zero, "forward_speed": fs}})
        model = sim.settings["force_settings"]["diffraction"]
        assert model["speed_model"] == "forward_speed"
        counts[mu_deg] = model["n_components_from_forward_speed_database"]
    assert counts == {180.0: 1, 135.0: 0}


@pytest.mark.parametrize("relative_heading_deg", [0.0, 45.0, 315.0])
def test_overtaken_wave_by_default_keeps_the_real_waves_coefficient(box_ship, relative_heading_deg):
    """No speed axis, default ("wave_frequency"): an overtaken component (omega_e < 0) keeps
    the zero-speed coefficient of the real wave, X(omega, b), and the load is
    Re[X a exp(i (eps + k x_0 cos beta - omega t))] at the moving body origin: its phase turns
    at omega_e < 0 by itself, with no conjugation."""
    a, lam, U = 1.0, 40.0, 14.0
    mu = math.radians(relative_heading_deg)
    wave = spectra.RegularWave(2 * a, length=lam).realisation()
    settings = heading_dependent()
    sim = build_simulation(box_ship, wave, forces=BASE, force_settings={"diffraction": settings}, dofs=(),
                           speed=U, heading=mu, dt=0.05, duration=40.0)
    res = run_simulation(sim)
    w = sim.context.waves
    k, omega = w.k[0], w.omega[0]
    assert omega - k * U * math.cos(mu) < -0.05                # overtaken
    model = sim.settings["force_settings"]["diffraction"]
    assert model["speed_model"] == "wave_frequency" and model["n_overtaken_components"] == 1
    x0 = np.array([body_origin_pose(s, sim.cg_body) for s in res.states[:, :12]])
    beta = math.atan2(w.sin_dir[0], w.cos_dir[0])
    arg = w.phase[0] + k * (x0[:, 0] * math.cos(beta) + x0[:, 1] * math.sin(beta)) - omega * res.time
    b = np.mod(mu, 2 * math.pi)
    mirror = b > math.pi
    b_look = 2 * math.pi - b if mirror else b
    sign = np.array([1, -1, 1, -1, 1, -1]) if mirror else np.ones(6)
    i = res.force_names.index("diffraction")
    for dof in (1, 2, 4):
        coeff = settings["coefficients"][:, :, dof]
        X = (np.interp(b_look, settings["heading"], [np.interp(omega, settings["omega"], coeff[:, h].real)
                                                     for h in range(7)])
             + 1j * np.interp(b_look, settings["heading"], [np.interp(omega, settings["omega"], coeff[:, h].imag)
                                                            for h in range(7)]))
        expected = np.real(sign[dof] * X * a * np.exp(1j * arg))
        np.testing.assert_allclose(res.loads[:, i, dof], expected, rtol=0, atol=1e-6 * np.abs(expected).max())


FORWARD_SPEED_DATABASES = [Path(__file__).resolve().parents[3] / "seasim" / "data" / "bem" / n
                           for n in ("s175-1k-kg955.h5", "kcs-1k-fwd.h5")]
# largest error of the wave-frequency mapping's heave force and pitch moment relative to the
# whole excitation (||X - X_cpt|| / ||X_FK + X_cpt|| over the speed axis' band) per speed and
# heading; measured by tools/diffraction_speed_mapping.py on the shipped databases: 0.16-0.32
# (S175), 0.21-0.51 (KCS, largest heave at Fn 0.25 in head seas); the encounter mapping's
# 0.26-1.06. The bound is the largest measured plus 10 %: a regression of the mapping or of
# the phase convention (a conjugate, a wrong heading) moves these errors to order 1.
WAVE_FREQUENCY_TOLERANCE = 0.56


@pytest.mark.parametrize("path", FORWARD_SPEED_DATABASES, ids=lambda p: p.stem)
def test_zero_speed_diffraction_at_the_wave_frequency_against_capytaine_at_speed(path):
    """The default zero-speed mapping (coefficient of the real wave at omega_0) against
    Capytaine's forward-speed diffraction of the shipped speed axes in head and following seas
    (S175: Fn 0.124, 0.25; KCS: Fn 0.1, 0.2, 0.25; in beam seas omega_e = omega_0 and the two
    mappings are one; the pitch excitation there is too small to measure them by): its error,
    relative to the whole wave excitation, stays within WAVE_FREQUENCY_TOLERANCE for the heave
    force and pitch moment at every speed and heading; it is smaller than that of the encounter
    mapping (a coefficient of a 40-60 % shorter wave) for the pitch moment in every case and
    for the heave force in total (S175 at Fn 0.25 in following seas: 0.30 against 0.26)."""
    sys.path.insert(0, str(Path(__file__).resolve().parents[3] / "tools"))
    from diffraction_speed_mapping import compare

    rows = [r for r in compare(str(path)) if r["heading_deg"] in (0.0, 180.0)]
    assert {r["heading_deg"] for r in rows} == {0.0, 180.0}
    err = {(r["U"], r["heading_deg"], r["dof"], r["mapping"]): r["err_excitation"] for r in rows}
    total = {"wave_frequency": 0.0, "encounter_mapping": 0.0}
    for (U, b, dof, mapping), e in err.items():
        total[mapping] += e
        if mapping == "wave_frequency":
            assert e < WAVE_FREQUENCY_TOLERANCE, (U, b, dof, e)
            if dof == "pitch":
                assert e < err[(U, b, dof, "encounter_mapping")], (U, b, e)
    assert total["wave_frequency"] < 0.75 * total["encounter_mapping"], total
