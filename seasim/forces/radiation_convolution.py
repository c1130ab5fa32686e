"""Linear radiation memory by direct convolution over the recent history (Cummins).

    F_rad = -A_inf nu_r' - int_{t - T_K}^{t} K(t - tau) nu_r(tau) dtau,   nu_r = nu - (U, 0, ..., 0)

A_inf goes to the left-hand side (``added_mass``).  The history of nu_r is kept at the
RK4 step points t_n = n dt (a ring buffer): a call at a step point stores the velocity
it is given (the last stage of a step stores a prediction, which the first stage of the
next step, at the same time, overwrites with the accepted value), so the integral uses
accepted velocities for tau < t_n and the stage's own velocity at tau = t.  Quadrature:
trapezoidal on the dt grid plus the half segment of the mid-stages: the memory term is
second order in dt (the rest of the RK4 step stays fourth order); K is resampled
linearly at dt/2.  The state-space model (``radiation_state_space``) avoids both costs.

Forward speed (``speed_terms = "salvesen_tuck_faltinsen"``, default; derivation in
``seasim.radiation.forward_speed``): the pitch and yaw rows get + U L^T [A_inf nu_r +
H * nu_r] with H(t) = int_0^t K (cumulative trapezoid of the K samples), convolved with
the same quadrature as K (the kernel convolved is K - U L^T H); "none" drops them.

Settings (library arrays, SI, body axes about G): ``added_mass_infinite`` (6, 6),
``kernel`` K(t) samples (n_t, 6, 6) at t = k ``kernel_dt`` [s] from 0 to T_K; or
``database``: a seasim radiation database (HDF5 path or Dataset) computed about G.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from seasim.forces.base import ForceContext, ForceModel, ForceSettingError, database_settings
from seasim.radiation.forward_speed import ForwardSpeedInputError, speed_matrix, speed_terms_setting

WHERE = "[forces.radiation_convolution] "


@njit(cache=True)
def kernel(t, state, params, out6, dstate):
    k_half, history, dt, speed, n_memory, active, speed_inertia = params
    n_hist = history.shape[0]
    s = t / dt
    n = int(math.floor(s + 1e-7))
    half = s - n > 0.25
    current = np.empty(6)
    for j in range(6):
        current[j] = state[6 + j]
    current[0] -= speed
    for i in range(6):
        acc = 0.0
        for j in range(6):
            acc += speed_inertia[i, j] * current[j]
        out6[i] += acc
    if not half:
        for j in range(6):
            history[n % n_hist, j] = current[j]
    m0 = n - n_memory
    if m0 < 0:
        m0 = 0
    shift = 1 if half else 0
    n_k = k_half.shape[0]
    for a in range(active.shape[0]):
        i = active[a, 0]
        j = active[a, 1]
        acc = 0.0
        for m in range(m0, n + 1):
            idx = 2 * (n - m) + shift
            if idx >= n_k:
                continue
            w = dt
            if m == m0 or m == n:
                w = 0.5 * dt
            acc += w * k_half[idx, i, j] * history[m % n_hist, j]
        if half:
            # half segment [t_n, t]: (dt/4) (K(dt/2) nu_n + K(0) nu(t))
            acc += 0.25 * dt * (k_half[1, i, j] * history[n % n_hist, j] + k_half[0, i, j] * current[j])
        elif n == m0:
            acc = 0.0
        out6[i] -= acc


def build(context: ForceContext, settings: dict, state_offset: int) -> ForceModel:
    settings = database_settings(context, settings, WHERE)
    try:
        speed_terms = speed_terms_setting(settings)
    except ForwardSpeedInputError as e:
        raise ForceSettingError(f"{WHERE}{e}") from None
    settings = {k: v for k, v in settings.items() if k in ('added_mass_infinite', 'kernel', 'kernel_dt')}
    a_inf = np.asarray(settings.get("added_mass_infinite", np.zeros((6, 6))), dtype=float)
    if a_inf.shape != (6, 6) or not np.all(np.isfinite(a_inf)):
        raise ForceSettingError(f"{WHERE}added_mass_infinite: got shape {a_inf.shape}, expected a finite (6, 6) "
                                "matrix in kg, kg m, kg m^2")
    if "kernel" not in settings or "kernel_dt" not in settings:
        raise ForceSettingError(f"{WHERE}needs kernel (n_t, 6, 6) samples of K(t) and kernel_dt [s] (their spacing)")
    K = np.asarray(settings["kernel"], dtype=float)
    dtk = float(settings["kernel_dt"])
    if K.ndim != 3 or K.shape[1:] != (6, 6) or K.shape[0] < 2 or not np.all(np.isfinite(K)):
        raise ForceSettingError(f"{WHERE}kernel: got shape {K.shape}, expected finite (n_t >= 2, 6, 6) samples")
    if not (np.isfinite(dtk) and dtk > 0):
        raise ForceSettingError(f"{WHERE}kernel_dt: got {settings['kernel_dt']!r}, expected a positive spacing in s")
    dt = context.time_step
    if not dt > 0:
        raise ForceSettingError(f"{WHERE}the time step is unknown; build through seasim.simulator.build_simulation")
    t_k = (K.shape[0] - 1) * dtk
    U = float(context.speed) if speed_terms != "none" else 0.0
    LT = speed_matrix().T
    if U != 0.0:
        # cumulative trapezoid: H(t_k) = int_0^t_k K
        H = np.concatenate([np.zeros((1, 6, 6)), np.cumsum(0.5 * dtk * (K[1:] + K[:-1]), axis=0)])
        K = K - U * np.einsum("ki,tij->tkj", LT, H)
    t_half = np.arange(0.0, t_k + 1e-9, 0.5 * dt)
    k_half = np.empty((t_half.size, 6, 6))
    for i in range(6):
        for j in range(6):
            k_half[:, i, j] = np.interp(t_half, np.arange(K.shape[0]) * dtk, K[:, i, j])
    n_memory = int(math.floor(t_k / dt))
    active = np.ascontiguousarray(np.argwhere(np.any(K != 0.0, axis=0)), dtype=np.int64)
    params = (np.ascontiguousarray(k_half), np.zeros((n_memory + 2, 6)), float(dt), float(context.speed),
              np.int64(n_memory), active, np.ascontiguousarray(U * (LT @ a_inf)))
    return ForceModel(name="radiation_convolution", kernel=kernel, params=params, added_mass=a_inf,
                      settings={"memory_s": t_k, "n_memory_steps": n_memory, "active_pairs": active.tolist(),
                                "speed_m_s": float(context.speed), "speed_terms": speed_terms,
                                "added_mass_infinite": a_inf.tolist()})
