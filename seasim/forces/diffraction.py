"""Linear diffraction (scattering) force from the hydrodynamic database, per wave component.

Convention of the database (``seasim.radiation.variables.PHASE_CONVENTION``): for the
incident wave eta = Re[a exp(i (k x cos b + k y sin b - omega t))] in the ship's mean
frame (origin on the calm surface above the body origin), the force is
F = Re[X(omega, b) a exp(-i omega t)], moments about G, b the heading relative to the
ship (0 following, pi head seas).  A component of the earth-frame sea,
a cos(k (X cos beta + Y sin beta) - omega t + eps), seen from a ship whose body origin
is at (X_0, Y_0) with mean yaw psi_0 has b = beta - psi_0 and the complex amplitude
a exp(i (eps + k (X_0 cos beta + Y_0 sin beta))), so

    F_D(t) = r(t) sum_j Re[ X(omega_e,j, b_j) a_j exp(i (eps_j + k_j (X_0 cos beta_j + Y_0 sin beta_j) - omega_j t)) ]

with (X_0, Y_0) the body origin's actual horizontal position (its forward motion makes
the encounter frequency appear: omega_j - k_j U cos b_j, signed) and r(t) the realisation's
start ramp.  Each component's X, by ``speed_model``:

* ``"wave_frequency"``: the zero-speed coefficient of the real incident wave, looked up at
  its own frequency omega_j (wavenumber k_j) and heading b_j, the force oscillating at the
  encounter frequency through the kernel's phase (the body origin moves through the wave
  pattern).  The scattering is taken as the zero-speed one of the wave the ship actually
  meets; no conjugation is needed for an overtaken component (omega_e < 0): the kernel's
  phase -omega_e t already turns, so the force is continuous in U through omega_e = 0.
* ``"encounter_mapping"``: the zero-speed coefficient looked up at the encounter frequency
  |omega_e|.  A component the ship overtakes (omega_e < 0, following and quartering seas)
  is seen in the ship's frame as the apparent wave of heading b + pi, frequency |omega_e|
  and conjugate phase: a cos(k x cos b - omega_e t + eps) = a cos(k x cos(b + pi) - |omega_e| t
  - eps), so X = conj(X_0(|omega_e|, b + pi)).  The coefficient belongs to a wave of
  wavenumber omega_e^2/g, 40-60 % shorter (head seas) than the real one at Fn 0.1-0.25.
* ``"forward_speed"``: Capytaine's forward-speed diffraction of the true incident wave
  (``seasim.radiation.forward_speed_database``: a speed axis in the database file), at the
  wave frequency omega_j and heading b_j, linear in U between the stored speeds (U = 0: the
  zero-speed coefficient), overtaken components conjugated out of the apparent-wave form;
  components outside its frequency band, or at headings it does not resolve (between two
  stored headings further apart than the database's own step), fall back to
  "wave_frequency" (counted in the model's settings).
* ``"auto"`` (default): "forward_speed" when the database holds a speed axis covering the
  run's speed, else "wave_frequency" (at U = 0 all are the zero-speed coefficient).

Why "wave_frequency" rather than the encounter mapping where there is no speed axis:
against Capytaine's forward-speed diffraction on the S175 and KCS (1k meshes, Fn 0.1-0.25,
head and following seas; ``python tools/diffraction_speed_mapping.py DB``) the coefficient
at omega_0 is the closer of the two for the heave force and pitch moment (see
``docs/theory/forward_speed.md`` for the numbers).

Linear in omega between database frequencies; below the lowest, linear to 0 at omega = 0
(the scattering vanishes in long waves); 0 above the highest (no diffraction is resolved
there); linear in heading, and for b in (pi, 2 pi) mirrored from 2 pi - b with sway, roll
and yaw changing sign (a port-starboard symmetric hull); body axes taken as the mean frame
(linear theory).

Settings: ``database`` (HDF5 path or Dataset of ``seasim.radiation.database``), or
arrays ``omega`` (n_w,) [rad/s], ``heading`` (n_b,) [rad] in [0, pi], ``coefficients``
(n_w, n_b, 6) complex [N/m, N m/m]; ``force_name`` picks the database variable
(default "diffraction_force"; "froude_krylov_check_only" only for checks); ``speed_model``
("auto", "wave_frequency", "encounter_mapping", "forward_speed"); ``forward_speed`` (a Dataset of
``compute_forward_speed``) when the database is given as a Dataset without it.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from seasim.forces.base import ForceContext, ForceModel, ForceSettingError
from seasim.kernels.froude_krylov import rotation_matrix_zyx
from seasim.kernels.wave_field import ramp_factor

WHERE = "[forces.diffraction] "
MIRROR_SIGN = np.array([1.0, -1.0, 1.0, -1.0, 1.0, -1.0])


@njit(cache=True)
def kernel(t, state, params, out6, dstate):
    x_re, x_im, k, cos_dir, sin_dir, omega, phase, ramp, cg_body, R = params
    rotation_matrix_zyx(state[3], state[4], state[5], R)
    x0 = state[0] - (R[0, 0] * cg_body[0] + R[0, 1] * cg_body[1] + R[0, 2] * cg_body[2])
    y0 = state[1] - (R[1, 0] * cg_body[0] + R[1, 1] * cg_body[1] + R[1, 2] * cg_body[2])
    r = ramp_factor(t, ramp)
    for j in range(k.shape[0]):
        arg = phase[j] + k[j] * (x0 * cos_dir[j] + y0 * sin_dir[j]) - omega[j] * t
        c = math.cos(arg)
        s = math.sin(arg)
        for i in range(6):
            out6[i] += r * (x_re[j, i] * c - x_im[j, i] * s)


SPEED_MODELS = ("auto", "wave_frequency", "encounter_mapping", "forward_speed")
ZERO_SPEED_MAPPINGS = ("wave_frequency", "encounter_mapping")


def _interpolate(omega_db, heading_db, coeff, omega_e, b):
    """X at (omega_e, b) for each component: linear in omega (to 0 at omega = 0 below the
    grid, 0 above it), linear in heading."""
    grid = np.concatenate([[0.0], omega_db]) if omega_db[0] > 0 else omega_db
    coeff = np.concatenate([np.zeros((1,) + coeff.shape[1:], complex), coeff]) if omega_db[0] > 0 else coeff
    omega_db = grid
    b = np.mod(b, 2 * np.pi)
    mirror = b > np.pi
    b = np.where(mirror, 2 * np.pi - b, b)
    n = omega_e.size
    out = np.zeros((n, 6), dtype=complex)
    for j in range(n):
        per_heading = np.empty((heading_db.size, 6), dtype=complex)
        for h in range(heading_db.size):
            for i in range(6):
                c = coeff[:, h, i]
                per_heading[h, i] = (np.interp(omega_e[j], omega_db, c.real, left=0.0, right=0.0)
                                     + 1j * np.interp(omega_e[j], omega_db, c.imag, left=0.0, right=0.0))
        for i in range(6):
            out[j, i] = (np.interp(b[j], heading_db, per_heading[:, i].real)
                         + 1j * np.interp(b[j], heading_db, per_heading[:, i].imag))
        if mirror[j]:
            out[j] *= MIRROR_SIGN
    return out


def zero_speed_diffraction(omega_db, heading_db, coeff, omega, omega_signed, b, mapping: str) -> np.ndarray:
    """X (n, 6) of components of wave frequency ``omega``, signed encounter frequency
    ``omega_signed`` (omega - k U cos b) and heading ``b`` from the zero-speed coefficients
    ``coeff`` (n_w, n_b, 6) on (``omega_db``, ``heading_db``), in the kernel's convention
    (Re[X a exp(i (phase + k x_0 ... - omega t))]), by ``mapping`` ("wave_frequency": at
    omega; "encounter_mapping": at |omega_e|, overtaken components as the conjugate of the
    apparent wave b + pi)."""
    omega, omega_signed, b = (np.asarray(x, float) for x in (omega, omega_signed, b))
    if mapping == "wave_frequency":
        return _interpolate(omega_db, heading_db, coeff, omega, b)
    if mapping != "encounter_mapping":
        raise ValueError(f"mapping: got {mapping!r}, expected one of {list(ZERO_SPEED_MAPPINGS)}")
    overtaken = omega_signed < 0
    X = _interpolate(omega_db, heading_db, coeff, np.abs(omega_signed), np.where(overtaken, b + np.pi, b))
    X[overtaken] = np.conj(X[overtaken])
    return X


def _covered(hd_fs, heading_db, b):
    """Components whose heading (folded into [0, pi]) the forward-speed headings resolve: on
    one of them, or between two no further apart than the database's own heading step."""
    f = np.mod(b, 2 * np.pi)
    f = np.where(f > np.pi, 2 * np.pi - f, f)
    step = float(np.max(np.diff(heading_db))) if heading_db.size > 1 else 0.0
    out = np.zeros(f.size, bool)
    for j, x in enumerate(f):
        on = np.abs(hd_fs - x) < 1e-9
        k = np.searchsorted(hd_fs, x)
        between = 0 < k < hd_fs.size and hd_fs[k] - hd_fs[k - 1] <= step + 1e-9
        out[j] = bool(on.any() or between)
    return out


def _zero_speed_dataset(settings):
    from seasim.radiation.database import read_database

    db = settings["database"]
    return read_database(db) if not hasattr(db, "data_vars") else db


def _forward_speed_data(settings, name):
    """The database's forward-speed diffraction (None if absent or not the diffraction force)."""
    if name != "diffraction_force":
        return None
    if "forward_speed" in settings:
        return settings["forward_speed"]
    if "database" not in settings:
        return None
    from seasim.radiation.forward_speed_database import read_forward_speed

    return read_forward_speed(settings["database"])


def build(context: ForceContext, settings: dict, state_offset: int, *, mean_yaw: float = 0.0) -> ForceModel:
    name = settings.get("force_name", "diffraction_force")
    if "database" in settings:
        from seasim.radiation.database import read_database

        db = settings["database"]
        ds = read_database(db) if not hasattr(db, "data_vars") else db
        cog = np.asarray(ds.attrs.get("cog_body_m", [np.nan] * 3), dtype=float)
        if not np.all(np.abs(cog - context.cg_body) < 0.01):
            raise ForceSettingError(f"{WHERE}database: moments about {cog.tolist()} m but the ship's G is "
                                    f"{context.cg_body.tolist()} m; recompute it for this loading")
        if name not in ds:
            raise ForceSettingError(f"{WHERE}force_name: {name!r} is not in the database; expected "
                                    "'diffraction_force' (or 'froude_krylov_check_only' for checks)")
        omega_db, heading_db = ds["omega"].values, ds["heading"].values
        coeff = ds[name].transpose("omega", "heading", "influenced_dof").values
    else:
        missing = [k for k in ("omega", "heading", "coefficients") if k not in settings]
        if missing:
            raise ForceSettingError(f"{WHERE}missing {missing}: give database = <file> or omega, heading, coefficients")
        omega_db = np.asarray(settings["omega"], dtype=float)
        heading_db = np.asarray(settings["heading"], dtype=float)
        coeff = np.asarray(settings["coefficients"], dtype=complex)
    if coeff.shape != (omega_db.size, heading_db.size, 6) or not np.all(np.isfinite(coeff)):
        raise ForceSettingError(f"{WHERE}coefficients: got shape {coeff.shape}, expected finite "
                                f"({omega_db.size}, {heading_db.size}, 6) complex values")
    if np.any(np.diff(omega_db) <= 0) or (heading_db.size > 1 and np.any(np.diff(heading_db) <= 0)):
        raise ForceSettingError(f"{WHERE}omega and heading must increase strictly")
    if heading_db.min() < -1e-9 or heading_db.max() > np.pi + 1e-9:
        raise ForceSettingError(f"{WHERE}heading: got {heading_db.min():.3g}..{heading_db.max():.3g} rad, expected "
                                "headings in [0, pi] (the other half is mirrored)")
    speed_model = settings.get("speed_model", "auto")
    if speed_model not in SPEED_MODELS:
        raise ForceSettingError(f"{WHERE}speed_model: got {speed_model!r}, expected one of {list(SPEED_MODELS)}")
    fs = _forward_speed_data(settings, name)
    U = float(context.speed)
    if speed_model == "forward_speed" and fs is None:
        raise ForceSettingError(f"{WHERE}speed_model: 'forward_speed' needs a database with a speed axis "
                                "(python tools/forward_speed_database.py <database> --hull ...); this one has none")
    if speed_model == "auto":
        speed_model = ("forward_speed" if fs is not None and U > 0 and U <= fs.forward_speed.values[-1] * (1 + 1e-9)
                       else "wave_frequency")
    zero_speed_mapping = "encounter_mapping" if speed_model == "encounter_mapping" else "wave_frequency"
    w = context.waves
    beta = np.arctan2(w.sin_dir, w.cos_dir)
    b = beta - mean_yaw
    omega_signed = w.omega - w.k * U * np.cos(b)
    if speed_model == "forward_speed" and U > 0:
        from seasim.radiation.forward_speed_database import ForwardSpeedDatabaseError, diffraction_at_speed

        try:
            om_fs, hd_fs, X_fs = diffraction_at_speed(fs, _zero_speed_dataset(settings), U)
        except ForwardSpeedDatabaseError as e:
            raise ForceSettingError(f"{WHERE}{e}") from None
    # every component by the zero-speed mapping first; those inside the forward-speed
    # database's frequency band then from it
    X = zero_speed_diffraction(omega_db, heading_db, coeff, w.omega, omega_signed, b, zero_speed_mapping)
    n_speed_db = 0
    if speed_model == "forward_speed" and U > 0:
        inside = (w.omega >= om_fs[0] - 1e-12) & (w.omega <= om_fs[-1] + 1e-12) & _covered(hd_fs, heading_db, b)
        n_speed_db = int(inside.sum())
        if n_speed_db:
            X[inside] = _interpolate(om_fs, hd_fs, X_fs, w.omega[inside], b[inside])
    else:
        speed_model = zero_speed_mapping
    omega_e = np.abs(omega_signed)
    X = X * w.amplitude[:, None]
    params = (np.ascontiguousarray(X.real), np.ascontiguousarray(X.imag), w.k, w.cos_dir, w.sin_dir, w.omega,
              w.phase, float(w.ramp_duration), np.ascontiguousarray(context.cg_body, dtype=float), np.zeros((3, 3)))
    return ForceModel(name="diffraction", kernel=kernel, params=params,
                      settings={"force_name": name, "n_components": int(w.n_components), "speed_model": speed_model,
                                "zero_speed_mapping": zero_speed_mapping,
                                "n_overtaken_components": int(np.sum(omega_signed < 0)),
                                "n_components_from_forward_speed_database": n_speed_db,
                                "mean_yaw_rad": float(mean_yaw), "speed_m_s": float(context.speed),
                                "encounter_frequency_range_rad_s": [float(omega_e.min()), float(omega_e.max())]
                                if omega_e.size else []})
