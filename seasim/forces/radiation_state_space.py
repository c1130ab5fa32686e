"""Linear radiation memory as a state-space model (Cummins; Perez & Fossen seakeeping frame).

    F_rad = -A_inf nu_r' - mu(t),   mu_i(t) = sum_j int_0^t K_ij(t - tau) nu_r,j(tau) dtau
    K_ij(t) ~ C_ij exp(A_ij t) B_ij:   x_ij' = A_ij x_ij + B_ij nu_r,j,   mu_i = sum_j C_ij x_ij

nu_r = nu - (U, 0, 0, 0, 0, 0): the perturbation of the body velocities about the
steady forward speed U (body axes).  A_inf (6x6, body axes about G) is returned as
``added_mass`` and goes to the left-hand side with M_RB (A_inf nu_r' = A_inf nu' at
constant U).

Forward speed (``speed_terms = "salvesen_tuck_faltinsen"``, the default; derivation in
``seasim.radiation.forward_speed``): the pitch and yaw rows get

    + U L^T [A_inf nu_r + H * nu_r],   H(t) = int_0^t K = C A^-1 (exp(A t) - I) B

read from the memory's own states (C A^-1 x_ij for the pairs of the heave and sway rows:
no extra states), so that the model's linearisation in the frequency domain has exactly
Salvesen-Tuck-Faltinsen's A(U), B(U) of the memory's own A(omega), B(omega).  The step
part of H, -C A^-1 B = the fit's B(omega -> 0) (zero for the exact kernel, where B(0) = 0),
is left out: it would turn a steady trim into a moment growing without bound.
``speed_terms = "none"``: zero-speed radiation on the body-axis velocities only (the
heave and sway rows of STF, not the pitch and yaw rows).  Not modelled: the rotation of
the seakeeping frame by the oscillating yaw, and any radiation nonlinearity.

Settings (library arrays, SI, body axes about G; the database layout of BEMIO):
``added_mass_infinite`` (6, 6) [kg, kg m, kg m^2]; ``A`` (6, 6, n, n) [1/s],
``B`` (6, 6, n, 1), ``C`` (6, 6, 1, n) (a pair with all-zero B or C is skipped), or
``state_space`` = a ``seasim.radiation.state_space.RadiationStateSpace``.
Or ``database``: a seasim radiation database (HDF5 path or Dataset) computed about G.
``speed_terms``: "salvesen_tuck_faltinsen" (default) or "none".
Extra states: the sum of the pair orders, initially zero.
"""

from __future__ import annotations

import numpy as np
from numba import njit

from seasim.forces.base import ForceContext, ForceModel, ForceSettingError, database_settings
from seasim.radiation.forward_speed import ForwardSpeedInputError, speed_matrix, speed_terms_setting

WHERE = "[forces.radiation_state_space] "


@njit(cache=True)
def kernel(t, state, params, out6, dstate):
    (pair_i, pair_j, offset, order, a_start, b_start, A_flat, B_flat, C_flat, speed, speed_row, D_flat,
     speed_inertia) = params
    for i in range(6):
        acc = 0.0
        for j in range(6):
            acc += speed_inertia[i, j] * (state[6 + j] - (speed if j == 0 else 0.0))
        out6[i] += acc
    for p in range(pair_i.shape[0]):
        i = pair_i[p]
        j = pair_j[p]
        n = order[p]
        o = offset[p]
        nu_r = state[6 + j] - (speed if j == 0 else 0.0)
        a0 = a_start[p]
        b0 = b_start[p]
        mu = 0.0
        mu_speed = 0.0
        for r in range(n):
            acc = B_flat[b0 + r] * nu_r
            for c in range(n):
                acc += A_flat[a0 + r * n + c] * state[o + c]
            dstate[o + r] = acc
            mu += C_flat[b0 + r] * state[o + r]
            mu_speed += D_flat[b0 + r] * state[o + r]
        out6[i] -= mu
        if speed_row[p] >= 0:
            out6[speed_row[p]] += mu_speed


def _arrays(settings: dict):
    if "state_space" in settings:
        A, B, C, _ = settings["state_space"].padded()
    else:
        missing = [k for k in ("A", "B", "C") if k not in settings]
        if missing:
            raise ForceSettingError(f"{WHERE}missing {missing}: give A (6,6,n,n), B (6,6,n,1), C (6,6,1,n) "
                                    "state-space arrays or state_space=RadiationStateSpace")
        A, B, C = (np.asarray(settings[k], dtype=float) for k in ("A", "B", "C"))
    n = A.shape[-1] if A.ndim == 4 else -1
    if A.shape != (6, 6, n, n) or B.shape != (6, 6, n, 1) or C.shape != (6, 6, 1, n):
        raise ForceSettingError(f"{WHERE}A, B, C: got shapes {A.shape}, {B.shape}, {C.shape}; expected "
                                "(6, 6, n, n), (6, 6, n, 1), (6, 6, 1, n) (BEMIO ss_A, ss_B, ss_C)")
    if not (np.all(np.isfinite(A)) and np.all(np.isfinite(B)) and np.all(np.isfinite(C))):
        raise ForceSettingError(f"{WHERE}A, B, C: contain non-finite values")
    return A, B, C


def build(context: ForceContext, settings: dict, state_offset: int) -> ForceModel:
    settings = database_settings(context, settings, WHERE)
    try:
        speed_terms = speed_terms_setting(settings)
    except ForwardSpeedInputError as e:
        raise ForceSettingError(f"{WHERE}{e}") from None
    settings = {k: v for k, v in settings.items() if k in ('added_mass_infinite', 'A', 'B', 'C', 'state_space')}
    a_inf = np.asarray(settings.get("added_mass_infinite", np.zeros((6, 6))), dtype=float)
    if a_inf.shape != (6, 6) or not np.all(np.isfinite(a_inf)):
        raise ForceSettingError(f"{WHERE}added_mass_infinite: got shape {a_inf.shape}, expected a finite (6, 6) "
                                "matrix in kg, kg m, kg m^2 (body axes about G)")
    A, B, C = _arrays(settings)
    pair_i, pair_j, offset, order, a_start, b_start = [], [], [], [], [], []
    A_parts, B_parts, C_parts, D_parts, speed_row = [], [], [], [], []
    U = float(context.speed) if speed_terms != "none" else 0.0
    LT = speed_matrix().T
    o = state_offset
    a0 = b0 = 0
    for i in range(6):
        for j in range(6):
            b, c = B[i, j, :, 0], C[i, j, 0, :]
            used = (b != 0) | (c != 0) | np.any(A[i, j] != 0, axis=0) | np.any(A[i, j] != 0, axis=1)
            nz = np.flatnonzero(used)
            if nz.size == 0 or not np.any(b) or not np.any(c):
                continue
            n = int(nz.max()) + 1
            eig = np.linalg.eigvals(A[i, j, :n, :n])
            if np.any(eig.real >= 0):
                raise ForceSettingError(f"{WHERE}A[{i},{j}]: eigenvalues {eig} with Re >= 0: the memory model must be "
                                        "stable (refit the kernel)")
            pair_i.append(i); pair_j.append(j); offset.append(o); order.append(n)
            a_start.append(a0); b_start.append(b0)
            A_parts.append(A[i, j, :n, :n].ravel()); B_parts.append(b[:n]); C_parts.append(c[:n])
            # U L^T (H * nu_r): row i of the memory feeds row k with L^T[k, i] != 0
            rows = np.flatnonzero(LT[:, i])
            if U != 0.0 and rows.size:
                speed_row.append(int(rows[0]))
                D_parts.append(U * LT[rows[0], i] * np.linalg.solve(A[i, j, :n, :n].T, c[:n]))
            else:
                speed_row.append(-1)
                D_parts.append(np.zeros(n))
            o += n; a0 += n * n; b0 += n
    ints = [np.ascontiguousarray(x, dtype=np.int64) for x in (pair_i, pair_j, offset, order, a_start, b_start)]
    cat = [np.ascontiguousarray(np.concatenate(x) if x else np.zeros(0)) for x in (A_parts, B_parts, C_parts)]
    d_cat = np.ascontiguousarray(np.concatenate(D_parts) if D_parts else np.zeros(0))
    speed_inertia = np.ascontiguousarray(U * (LT @ a_inf))
    n_states = o - state_offset
    names = tuple(f"x{pi}{pj}_{k}" for pi, pj, n in zip(pair_i, pair_j, order) for k in range(n))
    return ForceModel(name="radiation_state_space", kernel=kernel, params=(*ints, *cat, float(context.speed),
                                                                        np.ascontiguousarray(speed_row, dtype=np.int64),
                                                                        d_cat, speed_inertia),
                      n_extra_states=n_states, initial_extra_state=np.zeros(n_states), added_mass=a_inf,
                      settings={"n_pairs": len(pair_i), "n_states": n_states, "speed_m_s": float(context.speed),
                                "speed_terms": speed_terms, "added_mass_infinite": a_inf.tolist()},
                      extra_state_names=names)
