"""Linear heave-pitch response amplitude operators (RAOs) in regular waves, at forward speed.

Two frequency-domain models of a ship at speed U in a regular wave of frequency omega_0
(wavenumber k_0 = omega_0^2 / g, deep water) and heading b (0 following, pi head seas),
met at the encounter frequency omega_e = |omega_0 - k_0 U cos b|; complex amplitudes in
the database's exp(-i omega t) convention, per metre of wave amplitude; xi = (z_G, theta):
earth heave of G (up) and pitch (bow down).

1. :func:`time_domain_model_rao`: the linearisation of seasim's own time-domain model
   (``seasim.simulator``), term by term, so that a simulation in small waves can be
   checked against it like for like:

       [-omega_e^2 M - i omega_e Z_U(omega_e) + C] xi = X_FK(omega_0, b) + X_D(omega_e, b)

   - M = diag(m, I_55) and C the hydrostatic restoring (2 x 2, given by the caller: the
     simulator's nonlinear hull force linearised about its equilibrium);
   - Z_U (:func:`model_impedance`): the radiation of the time-domain model at speed,
     zero-speed Z = B - i omega A at the encounter frequency acting on the body-axis
     perturbation velocities dnu = xi' + U L xi (w = z' + U theta), plus the pitch and yaw
     rows' speed terms U L^T Z (integral of dnu) (``speed_terms = "salvesen_tuck_faltinsen"``,
     see ``seasim.radiation.forward_speed``: together Salvesen-Tuck-Faltinsen's A(U), B(U)
     exactly); with ``speed_terms = "none"`` only the kinematic part (the heave row's
     A_35 - U B_33/omega^2, B_35 + U A_33, and an unphysical U A_53 in B_55);
   - X_FK: the linear Froude-Krylov force of the incident wave at its own frequency
     omega_0 (the pressure field of the wave does not depend on the observer; the moving
     hull meets it at omega_e) - the simulator integrates this pressure nonlinearly;
   - X_D: Capytaine's forward-speed diffraction where the database has a speed axis, else
     the zero-speed diffraction force of the real wave at omega_0 (the diffraction force
     model's defaults; ``zero_speed_mapping="encounter_mapping"``: looked up at omega_e, a
     wave of wavenumber omega_e^2/g, not k_0).

   :func:`linearised_radiation` linearises a built radiation force model (its compiled
   kernel, by its exact Jacobian: the model is linear) into the same A(U), B(U), so the
   frequency-domain equation is checked against the code that runs.

2. :func:`capytaine_forward_speed_rao`: Capytaine's own forward-speed solution (3.0:
   ``forward_speed`` on the problems): zero-speed Green function at omega_e, radiation
   body condition with the uniform-stream "m-terms" (-U d(dof)/dx . n), pressure
   rho (i omega_e phi + U d phi/dx), diffraction of the true incident wave (k_0) at omega_e;
   motions in the steadily translating frame:

       [-omega_e^2 (M + A_U) - i omega_e B_U + C] xi = X_FK(omega_0, b) + X_D,U

What the time-domain model leaves out at forward speed, which (2) contains: the
interaction of the radiated waves with the uniform stream beyond STF's terms (Capytaine's
m-terms and U d phi/dx pressure on the 3-D body, end terms), and the diffraction of the
true incident wave at speed. Neither model has the steady wave system
of the hull or the interaction of the steady flow with the unsteady one beyond the
uniform-stream approximation.
"""

from __future__ import annotations

import math

import numpy as np

__all__ = ["encounter_frequency", "time_domain_model_rao", "capytaine_forward_speed_rao", "HEAVE_PITCH",
           "model_impedance", "linearised_radiation", "heave_pitch_restoring"]

HEAVE_PITCH = (2, 4)


def heave_pitch_restoring(sim) -> np.ndarray:
    """The 2 x 2 heave-pitch restoring matrix -d(load)/d(q) of a prepared simulation at its
    initial state (q = heave and pitch of G, loads in body axes about G), by central
    differences of the nonlinear hydrostatic force on the hull mesh (steps 1 mm, 1e-5 rad)."""
    from seasim.kernels.froude_krylov import rotation_matrix_zyx
    from seasim.kernels.hull_force import HydrostaticFroudeKrylov

    hull = HydrostaticFroudeKrylov(sim.context.vertices - sim.cg_body, sim.context.faces)
    s0 = sim.initial_state[:6].copy()

    def load(dq):
        p = s0 + dq
        r = hull.evaluate(p, 0.0, None, reference_point=p[:3])
        R = np.empty((3, 3))
        rotation_matrix_zyx(p[3], p[4], p[5], R)
        return np.r_[R.T @ r.force, R.T @ r.moment]

    C = np.zeros((2, 2))
    for b, (j, h) in enumerate(zip(HEAVE_PITCH, (1e-3, 1e-5))):
        e = np.zeros(6)
        e[j] = h
        C[:, b] = -((load(e) - load(-e)) / (2 * h))[list(HEAVE_PITCH)]
    return C


class RAOInputError(ValueError):
    """Bad input to an RAO calculation."""


def encounter_frequency(omega0: float, speed: float, heading: float, g: float = 9.80665) -> float:
    """|omega_0 - k_0 U cos b|, deep water, rad/s (heading b: 0 following, pi head seas)."""
    if not (omega0 > 0 and math.isfinite(omega0)):
        raise RAOInputError(f"omega0: got {omega0!r}; expected a wave frequency > 0 rad/s.")
    k0 = omega0 * omega0 / g
    return abs(omega0 - k0 * speed * math.cos(heading))


def model_impedance(A, B, omega, speed, speed_terms: str = "salvesen_tuck_faltinsen"):
    """(A_eff, B_eff) (6 x 6): the radiation force of the time-domain model, -Z dnu
    [+ U L^T Z int(dnu)] with dnu = xi' + U L xi, written as -A_eff xi'' - B_eff xi' at
    frequency omega, from zero-speed A, B (6 x 6) at omega."""
    from seasim.radiation.forward_speed import SPEED_TERMS, speed_matrix

    if speed_terms not in SPEED_TERMS:
        raise RAOInputError(f"speed_terms: got {speed_terms!r}; expected one of {list(SPEED_TERMS)}.")
    L = speed_matrix()
    U = float(speed)
    s = -1j * float(omega)
    Z = np.asarray(B, float) - 1j * omega * np.asarray(A, float)
    T = s * np.eye(6) + U * L          # dnu = T xi
    F = Z @ T                          # force = -F xi
    if speed_terms != "none":
        F = F - U * L.T @ Z @ (T / s)
    Zeff = F / s                       # force = -Zeff xi' = -(B_eff - i omega A_eff) xi'
    return -Zeff.imag / omega, Zeff.real


def linearised_radiation(model, omega, speed):
    """(A_eff, B_eff) (6 x 6) of a built linear radiation force model (``radiation_state_space``)
    at frequency omega: the exact Jacobian of its compiled kernel in the body velocities and its
    own states, the body-axis kinematics dnu = xi' + U L xi, and its A_inf on the left-hand side."""
    from seasim.radiation.forward_speed import speed_matrix

    n_x = int(model.n_extra_states)
    n = 12 + n_x
    base = np.zeros(n)
    base[6] = float(speed)

    def evaluate(state):
        out6 = np.zeros(6)
        dstate = np.zeros(n)
        model.kernel(0.0, state, model.params, out6, dstate)
        return out6, dstate[12:]

    f0, d0 = evaluate(base)
    J_fv = np.zeros((6, 6)); J_xv = np.zeros((n_x, 6))
    J_fx = np.zeros((6, n_x)); J_xx = np.zeros((n_x, n_x))
    for j in range(6):
        s = base.copy(); s[6 + j] += 1.0
        f, d = evaluate(s)
        J_fv[:, j] = f - f0; J_xv[:, j] = d - d0
    for j in range(n_x):
        s = base.copy(); s[12 + j] += 1.0
        f, d = evaluate(s)
        J_fx[:, j] = f - f0; J_xx[:, j] = d - d0
    s_ = -1j * float(omega)
    G = J_fv + J_fx @ np.linalg.solve(s_ * np.eye(n_x) - J_xx, J_xv) if n_x else J_fv.astype(complex)
    a_inf = np.zeros((6, 6)) if model.added_mass is None else np.asarray(model.added_mass)
    G = G - s_ * a_inf                 # force = G dnu, with -A_inf dnu'
    T = s_ * np.eye(6) + float(speed) * speed_matrix()
    Zeff = -(G @ T) / s_
    return -Zeff.imag / omega, Zeff.real


def _interp(w, grid, values):
    values = np.asarray(values)
    if np.iscomplexobj(values):
        return np.interp(w, grid, values.real) + 1j * np.interp(w, grid, values.imag)
    return np.interp(w, grid, values)


def _check_2x2(name, a):
    a = np.asarray(a, float)
    if a.shape != (2, 2) or not np.all(np.isfinite(a)):
        raise RAOInputError(f"{name}: got shape {a.shape}; expected a finite 2 x 2 heave-pitch matrix (SI).")
    return a


def time_domain_model_rao(ds, mass, restoring, omega0: float, *, speed: float = 0.0, heading: float = math.pi,
                          g: float = 9.80665, coefficients=None,
                          speed_terms: str = "salvesen_tuck_faltinsen", forward_speed=None,
                          zero_speed_mapping: str = "wave_frequency") -> np.ndarray:
    """(heave, pitch) complex RAO (m/m, rad/m) of the time-domain model's linearisation (model 1).

    ds: a radiation database (``seasim.radiation.database``) about G. mass: diag(m, I_55)
    (2 x 2, kg, kg m^2). restoring: 2 x 2 (N/m, N, N m/m, N m). Coefficients are linear in
    omega between the database frequencies; the heading is the database's nearest one.
    coefficients: optional callable omega -> (A, B) (6 x 6 each) replacing the database's
    A(omega), B(omega), e.g. the frequency response of the memory model the simulation
    actually uses (state-space fit or K(t)), to separate the fit error from the rest.
    speed_terms: as the radiation force models' setting ("salvesen_tuck_faltinsen" or "none").
    forward_speed: the database's forward-speed data (``seasim.radiation.forward_speed_database``):
    the diffraction force is then Capytaine's at speed, at omega_0 (the diffraction force
    model's ``speed_model = "forward_speed"``), instead of the zero-speed one at omega_e,
    where omega_0 is inside its frequency band (outside it, as the force model, the
    zero-speed coefficient).
    zero_speed_mapping: where the zero-speed diffraction is used, "wave_frequency" (at
    omega_0, the force model's default) or "encounter_mapping" (at omega_e, the apparent
    wave b + pi with the conjugate phase for an overtaken wave).
    """
    if zero_speed_mapping not in ("wave_frequency", "encounter_mapping"):
        raise RAOInputError(f"zero_speed_mapping: got {zero_speed_mapping!r}; expected 'wave_frequency' or "
                            "'encounter_mapping'.")
    M = _check_2x2("mass", mass)
    C = _check_2x2("restoring", restoring)
    om = ds["omega"].values
    we = encounter_frequency(omega0, speed, heading, g)
    for name, w in (("omega0", omega0), ("encounter frequency", we)):
        if not (om[0] <= w <= om[-1]):
            raise RAOInputError(f"{name}: {w:.4g} rad/s is outside the database's {om[0]:.4g}..{om[-1]:.4g} rad/s.")
    idx = list(HEAVE_PITCH)
    if coefficients is None:
        A6 = np.array([[_interp(we, om, ds["added_mass"].values[:, i, j]) for j in range(6)] for i in range(6)])
        B6 = np.array([[_interp(we, om, ds["radiation_damping"].values[:, i, j]) for j in range(6)] for i in range(6)])
    else:
        A6, B6 = coefficients(we)
    A_U, B_U = model_impedance(A6, B6, we, speed, speed_terms)
    A, B = A_U[np.ix_(idx, idx)], B_U[np.ix_(idx, idx)]
    def nearest(b):
        return int(np.argmin(np.abs(np.mod(ds["heading"].values - b + math.pi, 2 * math.pi) - math.pi)))

    X_fk = ds["froude_krylov_check_only"].values[:, nearest(heading), :]
    overtaken = omega0 - omega0 * omega0 / g * speed * math.cos(heading) < 0
    # an overtaken wave: the diffraction of the apparent wave (b + pi, conjugate phase), and the
    # whole excitation conjugated to the exp(-i |omega_e| t) of the response
    if zero_speed_mapping == "encounter_mapping":
        X_d = ds["diffraction_force"].values[:, nearest(heading + math.pi if overtaken else heading), :]
        X = np.array([_interp(omega0, om, X_fk[:, i]) + (np.conj(_interp(we, om, X_d[:, i])) if overtaken
                                                          else _interp(we, om, X_d[:, i])) for i in idx])
    else:
        # the real wave's zero-speed scattering at its own frequency, in the kernel's convention
        X_d = ds["diffraction_force"].values[:, nearest(heading), :]
        X = np.array([_interp(omega0, om, X_fk[:, i]) + _interp(omega0, om, X_d[:, i]) for i in idx])
    if overtaken:
        X = np.conj(X)
    if forward_speed is not None and speed > 0:
        from seasim.radiation.forward_speed_database import diffraction_at_speed

        om_fs, hd_fs, X_fs = diffraction_at_speed(forward_speed, ds, speed)
    if forward_speed is not None and speed > 0 and om_fs[0] <= omega0 <= om_fs[-1]:
        # outside the forward-speed band the diffraction force model falls back to the mapping
        hf = int(np.argmin(np.abs(np.mod(hd_fs - heading + math.pi, 2 * math.pi) - math.pi)))
        X = np.array([_interp(omega0, om, X_fk[:, i]) + _interp(omega0, om_fs, X_fs[:, hf, i]) for i in idx])
        if overtaken:
            X = np.conj(X)
    return np.linalg.solve(-we * we * (M + A) - 1j * we * B + C, X)


def capytaine_forward_speed_rao(body, mass, restoring, omega0: float, *, speed: float, heading: float = math.pi,
                                rho: float = 1025.0, g: float = 9.80665):
    """(heave, pitch) complex RAO of Capytaine's forward-speed solution (model 2), and the
    2 x 2 A_U, B_U it used. ``body``: a Capytaine FloatingBody with rigid DOFs about G
    (``seasim.radiation.bem.capytaine_body``); body axes = mean axes (even keel)."""
    import capytaine as cpt
    from capytaine.bem.airy_waves import froude_krylov_force

    M = _check_2x2("mass", mass)
    C = _check_2x2("restoring", restoring)
    dofs = ("Heave", "Pitch")
    solver = cpt.BEMSolver()
    common = dict(body=body, omega=float(omega0), forward_speed=float(speed), wave_direction=float(heading),
                  rho=float(rho), g=float(g), water_depth=np.inf)
    A = np.zeros((2, 2)); B = np.zeros((2, 2)); we = None
    for j, d in enumerate(dofs):
        pb = cpt.RadiationProblem(radiating_dof=d, **common)
        res = solver.solve(pb, keep_details=False)
        we = float(pb.encounter_omega)
        A[:, j] = [res.added_mass[k] for k in dofs]
        B[:, j] = [res.radiation_damping[k] for k in dofs]
    pb = cpt.DiffractionProblem(**common)
    res = solver.solve(pb, keep_details=False)
    fk = froude_krylov_force(pb)
    X = np.array([res.forces[k] + fk[k] for k in dofs])
    xi = np.linalg.solve(-we * we * (M + A) - 1j * we * B + C, X)
    return xi, A, B
