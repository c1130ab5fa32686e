"""Forward-speed radiation terms: the moving-frame kinematics and the Salvesen-Tuck-Faltinsen
(STF) corrections they reproduce.  Theory: ``docs/theory/forward_speed.md``.

Frames.  The seakeeping (equilibrium) frame moves with the mean forward velocity U along
the mean heading; xi (6) are the small displacements of the ship in it (surge, sway, heave
of G; roll, pitch, yaw; x forward, z up, pitch positive bow down).  The simulator works in
body axes; to first order the body-axis perturbation velocities are

    dnu = nu - (U, 0, 0, 0, 0, 0) = xi' + U L xi,    L[2, 4] = +1 (w = z' + U theta),
                                                     L[1, 5] = -1 (v = y' - U psi),

so the velocities the radiation sees already carry U (the rigid-body Coriolis terms with U
in ``seasim.kernels.rigid_body`` are this same change of frame for the ship's own mass:
they cancel the U L xi' part of dnu', so M_RB gives M_RB xi'' and nothing else).

Radiation at speed.  With the zero-speed impedance Z(omega) = B(omega) - i omega A(omega)
(Capytaine, about G; exp(-i omega t)), the force

    F = -Z dnu + U L^T Z (integral of dnu dt)                                     (1)

i.e. in the time domain (Cummins; H(t) = int_0^t K, so Z/(-i omega) = A_inf + H^)

    F(t) = -A_inf dnu' - K * dnu  +  U L^T [A_inf dnu + H * dnu]                  (2)

reproduces, in the frequency domain of xi, STF's speed corrections exactly:

    A(U) = A + (U / omega^2) (L^T B - B L) + (U^2 / omega^2) L^T A L
    B(U) = B + U (A L - L^T A)           + (U^2 / omega^2) L^T B L                 (3)

whose heave-pitch entries are STF's table (zero-speed A, B symmetric): A35 - U B33/w^2,
B35 + U A33, A53 + U B33/w^2, B53 - U A33, A55 + U^2 A33/w^2, B55 + U^2 B33/w^2, and
sway-roll-yaw: A26 + U B22/w^2, B26 - U A22, A46 + U B24/w^2, B46 - U A24,
A62 - U B22/w^2, B62 + U A22, A66 + U^2 A22/w^2, B66 + U^2 B22/w^2 (w = omega_e).
The first part of (2) is Cummins on the body-axis velocities (heave and sway rows of
STF come from the kinematics alone); the second is the pitch and yaw rows: U L^T A_inf dnu
is the linearised added-mass Coriolis (Munk) moment of Perez & Fossen's -U A_inf L term,
and U L^T H * dnu its memory counterpart (STF's speed-dependent damping).  Kept: STF
without end (transom) terms; neglected: the surge added mass A11 in the Munk terms
(slender body), the steady wave system and its interaction with the unsteady flow, and
speed effects on the zero-speed coefficients themselves.  No hydrostatic restoring is
added: the U^2 L^T A L term is inertial (a Munk moment), the restoring comes only from
the pressure integral.  The symmetric part of B(U) is B_sym + (U^2/omega^2) L^T B_sym L
(U (A L - L^T A) is antisymmetric for a symmetric A): the terms are passive at every speed.
"""

from __future__ import annotations

import numpy as np

__all__ = ["SPEED_TERMS", "ForwardSpeedInputError", "speed_matrix", "stf_coefficients", "stf_heave_pitch_table",
           "speed_terms_setting"]

#: names of the ``speed_terms`` setting of the radiation force models
SPEED_TERMS = ("salvesen_tuck_faltinsen", "none")


class ForwardSpeedInputError(ValueError):
    """Bad input to a forward-speed calculation."""


def speed_matrix() -> np.ndarray:
    """L (6 x 6): dnu = xi' + U L xi to first order (body-axis velocities from the
    equilibrium-frame displacements; z up, pitch bow down)."""
    L = np.zeros((6, 6))
    L[2, 4] = 1.0
    L[1, 5] = -1.0
    return L


def speed_terms_setting(settings: dict) -> str:
    """The ``speed_terms`` setting (default: STF's), checked (ForwardSpeedInputError)."""
    value = settings.get("speed_terms", SPEED_TERMS[0])
    if value not in SPEED_TERMS:
        raise ForwardSpeedInputError(
            f"speed_terms: got {value!r}, expected one of {list(SPEED_TERMS)} ('none' drops the pitch/yaw "
            "forward-speed radiation terms: zero-speed radiation on the body-axis velocities only)")
    return value


def stf_coefficients(A, B, omega, speed):
    """Equation (3): A(U), B(U) (6 x 6, or (..., 6, 6)) at encounter frequency omega [rad/s]
    from zero-speed A, B at omega and speed U [m/s]."""
    A = np.asarray(A, float)
    B = np.asarray(B, float)
    w = np.asarray(omega, float)[..., None, None]
    if np.any(w <= 0):
        raise ForwardSpeedInputError(f"omega: got {np.asarray(omega)!r}; expected encounter frequencies > 0 rad/s")
    L = speed_matrix()
    U = float(speed)
    A_U = A + (U / w ** 2) * (L.T @ B - B @ L) + (U * U / w ** 2) * (L.T @ A @ L)
    B_U = B + U * (A @ L - L.T @ A) + (U * U / w ** 2) * (L.T @ B @ L)
    return A_U, B_U


def stf_heave_pitch_table(A, B, omega, speed):
    """The classical STF heave-pitch entries (no end terms), written out one by one as in
    Salvesen, Tuck & Faltinsen (1970): dict of A33..B55 at speed U from zero-speed A, B
    (6 x 6, indices 2 heave, 4 pitch) at omega.  An independent check of equation (3)."""
    w2 = float(omega) ** 2
    U = float(speed)
    a33, a35, a53, a55 = A[2, 2], A[2, 4], A[4, 2], A[4, 4]
    b33, b35, b53, b55 = B[2, 2], B[2, 4], B[4, 2], B[4, 4]
    return {"A33": a33, "B33": b33,
            "A35": a35 - U * b33 / w2, "B35": b35 + U * a33,
            "A53": a53 + U * b33 / w2, "B53": b53 - U * a33,
            "A55": a55 + U * U * a33 / w2, "B55": b55 + U * U * b33 / w2}
