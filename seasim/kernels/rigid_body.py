"""6-DOF rigid-body equations of motion about the centre of gravity (numba, SI).

State vector (length 12 + extra states):

    s[0:3]  = x_G, y_G, z_G    position of the centre of gravity G in the earth frame E [m]
    s[3:6]  = phi, theta, psi  Z-Y-X Euler angles (roll, pitch, yaw) [rad], R = Rz Ry Rx
    s[6:9]  = u, v, w          velocity of G in body axes [m/s]
    s[9:12] = p, q, r          angular velocity in body axes [rad/s]
    s[12:]  = extra states owned by force models (radiation, tank)

Kinematics:  d(x_G)/dt = R (u, v, w);  d(phi, theta, psi)/dt = T(phi, theta) (p, q, r) with

    T = [[1, sin(phi) tan(theta), cos(phi) tan(theta)],
         [0, cos(phi),            -sin(phi)          ],
         [0, sin(phi)/cos(theta), cos(phi)/cos(theta)]]

singular at |theta| = pi/2 (the integrator stops the run before, see ``PITCH_LIMIT``).

Kinetics (Newton-Euler about G in body axes, Fossen 2011 eq 3.44 with r_G = 0):

    (M_RB + A_inf) nu' + C_RB(nu) nu = tau,   C_RB(nu) nu = [m omega x v ; omega x (I omega)]

M_RB = diag(m, m, m, I) with I the 3x3 inertia tensor about G.  A_inf (infinite-
frequency added mass, body axes) sits on the left-hand side.  At forward speed the
Coriolis terms with u = U are the change to the moving frame for the ship's own mass
(m w' - m U q = m z'': M_RB alone gives M_RB xi'' in the seakeeping frame); the added
mass's U-dependent terms (the linearised Munk moment U L^T A_inf dnu and its memory part)
belong to the radiation force models, not here (``seasim.radiation.forward_speed``);
the added mass's Coriolis terms quadratic in the perturbation velocities are dropped.

Fixed degrees of freedom: their body-axis velocity is prescribed (kept at its initial
value, e.g. u = U for a fixed surge) and their acceleration is zero.  The free block
of the mass matrix is inverted once in Python (``free_inverse_mass``); the fixed rows
and columns of the embedded inverse are zero, so the constraint forces are never
needed.  Fixing acts on body-axis velocities, as in seakeeping codes: with yaw rate r
fixed to 0 the heading still changes by sin(phi) q / cos(theta), a second-order effect.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from seasim.kernels.froude_krylov import rotation_matrix_zyx

N_RIGID = 12
PITCH_LIMIT = 1.4  # rad (80 deg): beyond it the Euler-angle kinematics are too close to singular


def free_inverse_mass(mass_matrix: np.ndarray, free: np.ndarray) -> np.ndarray:
    """Inverse of the free-DOF block of the 6x6 mass matrix, embedded in a 6x6 array
    whose fixed rows and columns are zero.  free: 6 booleans (surge..yaw)."""
    m = np.asarray(mass_matrix, dtype=np.float64)
    f = np.asarray(free, dtype=bool)
    out = np.zeros((6, 6))
    idx = np.flatnonzero(f)
    if idx.size:
        block = m[np.ix_(idx, idx)]
        out[np.ix_(idx, idx)] = np.linalg.inv(block)
    return np.ascontiguousarray(out)


@njit(cache=True)
def euler_angle_rates(phi, theta, p, q, r, out3):
    """(phi', theta', psi') [rad/s] from body rates (p, q, r) [rad/s], into out3."""
    sf, cf = math.sin(phi), math.cos(phi)
    ct = math.cos(theta)
    tt = math.tan(theta)
    out3[0] = p + (sf * q + cf * r) * tt
    out3[1] = cf * q - sf * r
    out3[2] = (sf * q + cf * r) / ct


@njit(cache=True)
def rigid_body_derivative(state, tau, mass, inertia, inverse_mass, R, dstate):
    """Fill dstate[0:12] from the state and the total body-axis load tau (6,) about G.

    mass [kg], inertia (3, 3) [kg m^2] about G in body axes, inverse_mass (6, 6) from
    ``free_inverse_mass``, R (3, 3) work array (overwritten with the rotation matrix).
    """
    phi, theta, psi = state[3], state[4], state[5]
    u, v, w = state[6], state[7], state[8]
    p, q, r = state[9], state[10], state[11]
    rotation_matrix_zyx(phi, theta, psi, R)
    for i in range(3):
        dstate[i] = R[i, 0] * u + R[i, 1] * v + R[i, 2] * w
    sf, cf = math.sin(phi), math.cos(phi)
    ct = math.cos(theta)
    a = sf * q + cf * r
    dstate[3] = p + a * math.tan(theta)
    dstate[4] = cf * q - sf * r
    dstate[5] = a / ct
    # right-hand side tau - C_RB(nu) nu
    Ip0 = inertia[0, 0] * p + inertia[0, 1] * q + inertia[0, 2] * r
    Ip1 = inertia[1, 0] * p + inertia[1, 1] * q + inertia[1, 2] * r
    Ip2 = inertia[2, 0] * p + inertia[2, 1] * q + inertia[2, 2] * r
    f0 = tau[0] - mass * (q * w - r * v)
    f1 = tau[1] - mass * (r * u - p * w)
    f2 = tau[2] - mass * (p * v - q * u)
    f3 = tau[3] - (q * Ip2 - r * Ip1)
    f4 = tau[4] - (r * Ip0 - p * Ip2)
    f5 = tau[5] - (p * Ip1 - q * Ip0)
    for i in range(6):
        dstate[6 + i] = (inverse_mass[i, 0] * f0 + inverse_mass[i, 1] * f1 + inverse_mass[i, 2] * f2
                         + inverse_mass[i, 3] * f3 + inverse_mass[i, 4] * f4 + inverse_mass[i, 5] * f5)


@njit(cache=True)
def kinetic_energy(state, mass_matrix):
    """0.5 nu^T M nu [J] of the 6 body velocities state[6:12] with the 6x6 mass matrix."""
    e = 0.0
    for i in range(6):
        for j in range(6):
            e += state[6 + i] * mass_matrix[i, j] * state[6 + j]
    return 0.5 * e
