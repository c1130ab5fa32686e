"""Forward-speed radiation terms: the time-domain model against Salvesen-Tuck-Faltinsen.

1. The formulation (``seasim.radiation.forward_speed``, eq. 1: zero-speed Z on the
   body-axis velocities plus U L^T Z int(dnu)) written in the frequency domain
   (``seasim.radiation.rao.model_impedance``) equals STF's table entry by entry
   (``stf_heave_pitch_table``, written out independently) and its matrix form (eq. 3),
   to round-off, on the shipped KCS coefficients (symmetrised: STF's table assumes
   A35 = A53 at zero speed).
2. The compiled ``radiation_state_space`` kernel, linearised by its exact Jacobian
   (``linearised_radiation``), equals eq. 3 of the fit's own A(omega), B(omega)
   (``seasim.radiation.state_space.frequency_response``) to round-off, at several speeds
   and frequencies: the code that runs is the formulation.
3. Physics: pitch damping grows with speed as U^2 B33/omega^2 (heave damping B33 is
   speed-independent in STF); the radiation terms are passive (symmetric part of B(U)
   positive semi-definite) at every speed up to Fn 0.35; "none" drops exactly the pitch
   and yaw speed terms.
"""

import math
from pathlib import Path

import numpy as np
import pytest

from seasim.forces.base import ForceContext, ForceSettingError
from seasim.radiation.forward_speed import speed_matrix, stf_coefficients, stf_heave_pitch_table
from seasim.radiation.rao import linearised_radiation, model_impedance

DATABASE = Path(__file__).resolve().parents[3] / "seasim" / "data" / "bem" / "kcs-3k.h5"
LPP = 230.0


@pytest.fixture(scope="module")
def kcs():
    from seasim.radiation.database import read_database

    assert DATABASE.is_file(), f"{DATABASE} is not shipped (python tools/build_bem_databases.py kcs)"
    return read_database(DATABASE)


def context(ds, speed):
    cg = np.asarray(ds.attrs["cog_body_m"], float)
    return ForceContext(mass=1.0, inertia=np.eye(3), cg_body=cg, vertices=np.zeros((0, 3)), faces=np.zeros((0, 3), int),
                        waves=None, rho=1025.0, g=9.80665, speed=float(speed), gm=1.0, volume=1.0, time_step=0.1)


def speeds():
    return [fn * math.sqrt(9.80665 * LPP) for fn in (0.1, 0.2, 0.25)]


def test_formulation_reproduces_stf_table_to_round_off(kcs):
    om = kcs.omega.values
    for k in (3, 10, 20):
        A = kcs.added_mass.values[k]; B = kcs.radiation_damping.values[k]
        A = 0.5 * (A + A.T); B = 0.5 * (B + B.T)
        for U in speeds():
            A_U, B_U = model_impedance(A, B, om[k], U)
            A_3, B_3 = stf_coefficients(A, B, om[k], U)
            np.testing.assert_allclose(A_U, A_3, rtol=1e-12, atol=1e-12 * np.abs(A).max())
            np.testing.assert_allclose(B_U, B_3, rtol=1e-12, atol=1e-12 * np.abs(B).max())
            table = stf_heave_pitch_table(A, B, om[k], U)
            for name, value in table.items():
                i, j = int(name[1]) - 1, int(name[2]) - 1
                got = (A_U if name[0] == "A" else B_U)[i, j]
                assert got == pytest.approx(value, rel=1e-12, abs=1e-12 * abs(value) + 1e-9), name


def test_state_space_kernel_linearisation_is_stf_of_its_own_coefficients(kcs):
    from seasim.forces import radiation_state_space
    from seasim.radiation.database import state_space_of
    from seasim.radiation.state_space import frequency_response

    ss = state_space_of(kcs)
    a_inf = kcs.added_mass_inf.values
    for U in [0.0] + speeds():
        model = radiation_state_space.build(context(kcs, U), {"database": kcs}, 12)
        for w in (0.3, 0.6, 0.9, 1.4):
            A0, B0 = (x[0] for x in frequency_response(ss, [w], a_inf))
            A_lin, B_lin = linearised_radiation(model, w, U)
            A_ref, B_ref = stf_coefficients(A0, B0, w, U)
            # the heave-pitch block and the sway-roll-yaw block, scaled per entry by its DOFs' magnitude
            scale_a = np.sqrt(np.outer(np.diag(np.abs(A0)), np.diag(np.abs(A0)))) + 1.0
            scale_b = np.sqrt(np.outer(np.diag(np.abs(A0)), np.diag(np.abs(A0)))) * w + 1.0
            assert np.max(np.abs(A_lin - A_ref) / scale_a) < 1e-9, (U, w)
            assert np.max(np.abs(B_lin - B_ref) / scale_b) < 1e-9, (U, w)


def test_speed_terms_none_keeps_only_the_kinematic_part(kcs):
    from seasim.forces import radiation_state_space
    from seasim.radiation.database import state_space_of
    from seasim.radiation.state_space import frequency_response

    ss = state_space_of(kcs)
    U, w = speeds()[1], 0.7
    model = radiation_state_space.build(context(kcs, U), {"database": kcs, "speed_terms": "none"}, 12)
    A0, B0 = (x[0] for x in frequency_response(ss, [w], kcs.added_mass_inf.values))
    A_lin, B_lin = linearised_radiation(model, w, U)
    A_ref, B_ref = model_impedance(A0, B0, w, U, "none")
    np.testing.assert_allclose(A_lin[2:5:2, 2:5:2], A_ref[2:5:2, 2:5:2], rtol=1e-9)
    np.testing.assert_allclose(B_lin[2:5:2, 2:5:2], B_ref[2:5:2, 2:5:2], rtol=1e-9)
    # the heave row is already STF's, the pitch row is not
    A_stf, B_stf = stf_coefficients(A0, B0, w, U)
    assert A_lin[2, 4] == pytest.approx(A_stf[2, 4], rel=1e-9)
    assert B_lin[4, 2] - B_stf[4, 2] == pytest.approx(U * A0[2, 2], rel=1e-9)
    assert A_lin[4, 2] - A_stf[4, 2] == pytest.approx(-U * B0[2, 2] / w ** 2, rel=1e-9)


def test_bad_speed_terms_setting_is_refused(kcs):
    from seasim.forces import radiation_convolution, radiation_state_space

    for module in (radiation_state_space, radiation_convolution):
        with pytest.raises(ForceSettingError, match="speed_terms"):
            module.build(context(kcs, 5.0), {"database": kcs, "speed_terms": "stf"}, 12)


def test_pitch_damping_grows_with_speed_heave_damping_does_not(kcs):
    om = kcs.omega.values
    A = kcs.added_mass.values; B = kcs.radiation_damping.values
    # zero-speed A35 = A53 by symmetry; the database's own asymmetry is its numerical error,
    # and the speed term U (A53 - A35) inherits it. Growth is asserted where that error is
    # under 5 % (it is 0.03-1.1 % below 1.7 rad/s and 8.9 % at the band's top, 1.79 rad/s,
    # lambda = L/12, where the 3k mesh no longer resolves the waves)
    asymmetry = np.abs(A[:, 4, 2] - A[:, 2, 4]) / np.abs(A[:, 2, 4])
    for k in range(0, om.size, 3):
        if asymmetry[k] > 0.05:
            continue
        previous = None
        for U in [0.0] + speeds():
            A_U, B_U = model_impedance(A[k], B[k], om[k], U)
            assert B_U[2, 2] == pytest.approx(B[k, 2, 2], rel=1e-12)
            assert B_U[4, 4] - B[k, 4, 4] == pytest.approx(U * U * B[k, 2, 2] / om[k] ** 2 + U * (A[k, 4, 2] - A[k, 2, 4]),
                                                           rel=1e-9, abs=1e-6 * B[k, 4, 4])
            if previous is not None:
                assert B_U[4, 4] > previous
            previous = B_U[4, 4]


def test_radiation_terms_are_passive_at_every_speed(kcs):
    """Mean power absorbed by the radiation force in any harmonic motion xi at omega_e,
    (omega^2/2) xi^H B_sym(U) xi, is >= 0: the symmetric part of B(U) is positive
    semi-definite for U up to Fn 0.35 at every database frequency (the heave-pitch and
    sway-roll-yaw blocks, where the speed terms act), from the state-space model's
    linearised kernel."""
    from seasim.forces import radiation_state_space

    for fn in (0.0, 0.1, 0.2, 0.25, 0.35):
        U = fn * math.sqrt(9.80665 * LPP)
        model = radiation_state_space.build(context(kcs, U), {"database": kcs}, 12)
        for w in np.linspace(0.2, 1.8, 9):
            _, B_lin = linearised_radiation(model, w, U)
            for block in ([2, 4], [1, 3, 5]):
                Bs = B_lin[np.ix_(block, block)]
                Bs = 0.5 * (Bs + Bs.T)
                d = np.sqrt(np.abs(np.diag(Bs))) + 1e-30
                eig = np.linalg.eigvalsh(Bs / np.outer(d, d))
                # measured: smallest normalised eigenvalue 0.053 (Fn 0) rising to 0.099 (Fn 0.35)
                assert eig.min() > 0.0, (fn, w, block, eig)


def test_convolution_speed_terms_in_time_match_the_formulation(kcs):
    """radiation_convolution driven by harmonic heave and pitch velocities at Fn 0.2: the
    change of its steady pitch moment made by the speed terms (STF minus "none") against
    eq. (2) in the frequency domain with Capytaine's A, B at that frequency,
    U Z_3j dnu_j / (-i omega).  Bound 3 %: K(t) truncated and resampled at dt/2 (the
    memory itself differs from the database's A, B by a few % at this frequency)."""
    from seasim.forces import radiation_convolution

    U = speeds()[1]
    dt, n, w = 0.1, 2000, 0.6
    nu_hat = np.zeros(6, complex)
    nu_hat[2], nu_hat[4] = 0.3, 0.004j            # w = 0.3 cos(wt), q = 0.004 sin(wt)
    t = np.arange(n) * dt
    steady = t > 120.0
    basis = np.column_stack([np.cos(w * t[steady]), np.sin(w * t[steady])])
    amplitude = {}
    for speed_terms in ("salvesen_tuck_faltinsen", "none"):
        model = radiation_convolution.build(context(kcs, U), {"database": kcs, "speed_terms": speed_terms}, 12)
        moment = []
        for step in range(n):
            state = np.zeros(12)
            state[6] = U
            state[6:12] += (nu_hat * np.exp(-1j * w * t[step])).real
            out6 = np.zeros(6)
            model.kernel(t[step], state, model.params, out6, np.zeros(12))
            moment.append(out6[4])
        c, *_ = np.linalg.lstsq(basis, np.asarray(moment)[steady], rcond=None)
        amplitude[speed_terms] = c[0] + 1j * c[1]   # Re[F exp(-i w t)]
    om = kcs.omega.values
    A = np.array([[np.interp(w, om, kcs.added_mass.values[:, i, j]) for j in range(6)] for i in range(6)])
    B = np.array([[np.interp(w, om, kcs.radiation_damping.values[:, i, j]) for j in range(6)] for i in range(6)])
    expected = (U * speed_matrix().T @ (B - 1j * w * A) @ nu_hat / (-1j * w))[4]
    got = amplitude["salvesen_tuck_faltinsen"] - amplitude["none"]
    assert abs(got - expected) < 0.03 * abs(expected), (got, expected)
    assert abs(expected) > 0.2 * abs(amplitude["none"])   # and the speed terms matter here


def test_rigid_body_coriolis_is_only_the_change_of_frame():
    """At speed U with pitch rate q, the body-axis heave acceleration from the rigid-body
    kernel is tau_z/m + U q: the earth heave acceleration z'' = w' - U q (w = z' + U theta)
    is tau_z/m, with no U term left over for the radiation to duplicate."""
    from seasim.kernels.rigid_body import free_inverse_mass, rigid_body_derivative

    m, U, q, tau_z = 2.0e7, 9.0, 0.013, 3.0e6
    inertia = np.diag([1e9, 5e10, 5e10])
    M = np.zeros((6, 6)); M[:3, :3] = m * np.eye(3); M[3:, 3:] = inertia
    inv = free_inverse_mass(M, np.ones(6, bool))
    state = np.zeros(12); state[6] = U; state[10] = q
    d = np.zeros(12)
    tau = np.zeros(6); tau[2] = tau_z
    rigid_body_derivative(state, tau, m, inertia, inv, np.empty((3, 3)), d)
    assert d[8] - U * q == pytest.approx(tau_z / m, rel=1e-12)
