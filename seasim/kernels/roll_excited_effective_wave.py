"""Compiled 1-DOF roll on a GZ surface in an effective wave, with a direct roll
excitation, recording the state: the variant of
:func:`seasim.criteria.imo.second_check_kernel.roll_in_effective_wave` that the rare-event
methods need (numba; arrays in SI units, no I/O).

    phi'' + lin phi' + quad phi' |phi'| + stiffness GZ(phi, A(t), x_c(t)) = e(t),
    e(t) = sum_n exc[n] sin(theta_n(t))            [rad/s^2]

The GZ lookup, the effective wave and its phasor rotation are those of the level-2
kernel (imported, not copied); what is added:

* the direct excitation e(t) on the same wave components, so that the roll is a
  stationary random process (with the effective wave alone, phi = 0 is an equilibrium
  and the roll decays to it between bursts);
* the state at every step written to ``out_phi`` / ``out_rate`` (the ensemble methods
  count upcrossings and take envelopes of it);
* a stop when |phi| falls below ``return_angle`` (a restart from an upcrossing ends
  when its excursion is over) besides the stop when |phi| exceeds ``stop_angle``.

With exc = 0 and return_angle = 0 it integrates exactly the level-2 kernel's equation
by the same RK4 steps (tested to agree to rounding).
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from seasim.criteria.imo.second_check_kernel import _accel, _rotate, _wave

__all__ = ["roll_excited_effective_wave"]


@njit(cache=True)
def _excitation(sin_t, exc):
    e = 0.0
    for n in range(sin_t.shape[0]):
        e += exc[n] * sin_t[n]
    return e


@njit(cache=True)
def roll_excited_effective_wave(amp_c, amp_s, exc, omega_e, phase, dt, n_steps, phi0, rate0, lin, quad,
                                stiffness, heel_step, amp_step, wavelength, table, stop_angle, return_angle,
                                out_phi, out_rate):
    """RK4 for up to n_steps of dt [s] from (phi0 [rad], rate0 [rad/s]) at wave phases
    ``phase`` (theta_n(0)); stops after the first step with |phi| > stop_angle or
    |phi| < return_angle. When out_phi / out_rate have n_steps + 1 entries the state
    after each step k is written to entry k (entry 0: the initial state); pass empty
    arrays not to record.

    Returns (steps done, max |phi| [rad], 1 if stopped at stop_angle (or non-finite),
    2 if stopped at return_angle, else 0)."""
    n = amp_c.shape[0]
    cos_t = np.empty(n)
    sin_t = np.empty(n)
    ch = np.empty(n)
    sh = np.empty(n)
    for k in range(n):
        cos_t[k] = math.cos(phase[k])
        sin_t[k] = math.sin(phase[k])
        ch[k] = math.cos(0.5 * omega_e[k] * dt)
        sh[k] = math.sin(0.5 * omega_e[k] * dt)
    record = out_phi.shape[0] > n_steps and out_rate.shape[0] > n_steps
    phi = phi0
    rate = rate0
    if record:
        out_phi[0] = phi
        out_rate[0] = rate
    max_phi = abs(phi)
    zc0, zs0 = _wave(cos_t, sin_t, amp_c, amp_s)
    e0 = _excitation(sin_t, exc)
    h = 0.5 * dt
    for step in range(n_steps):
        _rotate(cos_t, sin_t, ch, sh)
        zc1, zs1 = _wave(cos_t, sin_t, amp_c, amp_s)
        e1 = _excitation(sin_t, exc)
        _rotate(cos_t, sin_t, ch, sh)
        zc2, zs2 = _wave(cos_t, sin_t, amp_c, amp_s)
        e2 = _excitation(sin_t, exc)
        k1a, _ = _accel(phi, rate, zc0, zs0, lin, quad, stiffness, heel_step, amp_step, wavelength, table)
        k1a += e0
        k1p = rate
        k2a, _ = _accel(phi + h * k1p, rate + h * k1a, zc1, zs1, lin, quad, stiffness, heel_step, amp_step,
                        wavelength, table)
        k2a += e1
        k2p = rate + h * k1a
        k3a, _ = _accel(phi + h * k2p, rate + h * k2a, zc1, zs1, lin, quad, stiffness, heel_step, amp_step,
                        wavelength, table)
        k3a += e1
        k3p = rate + h * k2a
        k4a, _ = _accel(phi + dt * k3p, rate + dt * k3a, zc2, zs2, lin, quad, stiffness, heel_step, amp_step,
                        wavelength, table)
        k4a += e2
        k4p = rate + dt * k3a
        phi += dt / 6.0 * (k1p + 2.0 * k2p + 2.0 * k3p + k4p)
        rate += dt / 6.0 * (k1a + 2.0 * k2a + 2.0 * k3a + k4a)
        zc0 = zc2
        zs0 = zs2
        e0 = e2
        if record:
            out_phi[step + 1] = phi
            out_rate[step + 1] = rate
        a = abs(phi)
        if a > max_phi:
            max_phi = a
        if not math.isfinite(phi):
            return step + 1, math.inf, 1
        if a > stop_angle:
            return step + 1, max_phi, 1
        if a < return_angle:
            return step + 1, max_phi, 2
        if step % 4096 == 4095:  # keep the rotated phasors on the unit circle
            for k in range(n):
                r = math.sqrt(cos_t[k] * cos_t[k] + sin_t[k] * sin_t[k])
                cos_t[k] /= r
                sin_t[k] /= r
    return n_steps, max_phi, 0
