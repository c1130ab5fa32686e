"""1-DOF roll with a GZ(phi, x_crest) surface: the severity criterion's model (paper eqs 50-54).

    phi'' + 2 delta phi' + omega_0^2 GZ(phi, x_c(t)) / GM = 0

GZ [m] is a table over an even grid of roll angles phi [rad] and crest positions x_c
[m] (0 .. lambda, periodic), interpolated bilinearly (linearly extrapolated in phi
beyond the table); the crest passes the ship at the encounter celerity,
x_c(t) = x_c0 + (lambda / T_e) t (mod lambda).  delta [1/s] = zeta omega_0.  It shares
the RK4 loop of the 6-DOF ship (``seasim.simulator.compiled_loop.compiled_loop_for``).
State: (phi [rad], phi' [rad/s]).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numba import njit

from seasim.kernels.integrator import EVENT_NAMES
from seasim.simulator.time_step import ANGLE_STEP_LIMIT
from seasim.simulator.compiled_loop import compiled_loop_for


class RollModelInputError(ValueError):
    """Bad input to the 1-DOF roll model."""


@njit(cache=True)
def righting_arm_from_table(phi, x_crest, phi0, dphi, xc0, dxc, wavelength, table):
    """Bilinear GZ [m] from table (n_phi, n_x) on phi0 + i dphi [rad] and xc0 + j dxc [m], periodic in x."""
    n_phi = table.shape[0]
    n_x = table.shape[1]
    s = (phi - phi0) / dphi
    i = int(math.floor(s))
    if i < 0:
        i = 0
    elif i > n_phi - 2:
        i = n_phi - 2
    a = s - i
    xr = (x_crest - xc0) % wavelength
    u = xr / dxc
    j = int(math.floor(u))
    b = u - j
    j0 = j % n_x
    j1 = (j + 1) % n_x
    g0 = table[i, j0] + a * (table[i + 1, j0] - table[i, j0])
    g1 = table[i, j1] + a * (table[i + 1, j1] - table[i, j1])
    return g0 + b * (g1 - g0)


@njit(cache=True)
def roll_gz_derivative(t, state, system, loads, dstate):
    """system = (table (n_phi, n_x) [m], phi0, dphi [rad], xc0, dxc, wavelength [m],
    omega0^2 / GM [1/(m s^2)], 2 delta [1/s], x_c0 [m], celerity [m/s])."""
    table, phi0, dphi, xc0, dxc, wavelength, stiffness, two_delta, x_start, celerity = system
    x_crest = x_start + celerity * t
    gz = righting_arm_from_table(state[0], x_crest, phi0, dphi, xc0, dxc, wavelength, table)
    dstate[0] = state[1]
    dstate[1] = -two_delta * state[1] - stiffness * gz


@dataclass(frozen=True)
class RollRecord:
    time: np.ndarray  # s
    roll: np.ndarray  # rad
    roll_rate: np.ndarray  # rad/s
    event: str


def simulate_roll_gz(*, phi_grid, crest_grid, gz_table, wavelength: float, gm: float, natural_frequency: float,
                     damping_ratio: float, encounter_period: float, initial_roll: float, initial_rate: float = 0.0,
                     crest_start: float = 0.0, dt: float, duration: float, roll_limit: float = math.pi / 2
                     ) -> RollRecord:
    """Integrate the 1-DOF roll model.  phi_grid [rad] and crest_grid [m] evenly spaced
    (crest_grid over one wavelength, without the periodic end point), gz_table [m]
    (len(phi_grid), len(crest_grid)); gm [m], natural_frequency omega_0 [rad/s],
    damping_ratio zeta, encounter_period T_e [s] (inf: the crest stays put), dt, duration [s]."""
    phi = np.ascontiguousarray(phi_grid, dtype=float)
    xc = np.ascontiguousarray(crest_grid, dtype=float)
    table = np.ascontiguousarray(gz_table, dtype=float)
    for name, g in (("phi_grid", phi), ("crest_grid", xc)):
        if g.ndim != 1 or g.size < 2 or not np.allclose(np.diff(g), g[1] - g[0], rtol=1e-9) or g[1] <= g[0]:
            raise RollModelInputError(f"{name}: expected an evenly spaced increasing 1-D grid of >= 2 values")
    if table.shape != (phi.size, xc.size) or not np.all(np.isfinite(table)):
        raise RollModelInputError(f"gz_table: got shape {table.shape}, expected finite ({phi.size}, {xc.size}) "
                                  "values in m (rows: roll angles, columns: crest positions)")
    if not abs((xc[1] - xc[0]) * xc.size - wavelength) < 1e-6 * wavelength:
        raise RollModelInputError(f"crest_grid: spacing x count = {(xc[1] - xc[0]) * xc.size} m, expected the "
                                  f"wavelength {wavelength} m (periodic grid without its end point)")
    for name, v in (("gm", gm), ("natural_frequency", natural_frequency), ("dt", dt), ("duration", duration)):
        if not (np.isfinite(v) and v > 0):
            raise RollModelInputError(f"{name}: got {v!r}, expected a positive finite number (SI)")
    celerity = 0.0 if math.isinf(encounter_period) else wavelength / encounter_period
    system = (table, float(phi[0]), float(phi[1] - phi[0]), float(xc[0]), float(xc[1] - xc[0]), float(wavelength),
              natural_frequency ** 2 / gm, 2.0 * damping_ratio * natural_frequency, float(crest_start),
              float(celerity))
    n = int(round(duration / dt))
    state = np.array([initial_roll, initial_rate], dtype=float)
    times = np.empty(n + 2)
    states = np.empty((n + 2, 2))
    loads_out = np.empty((n + 2, 0, 6))
    loop = compiled_loop_for(roll_gz_derivative)
    steps, recs, event = loop.rk4_run(system, 0.0, float(dt), n, 0, 1, True, state, 0, -1, float(roll_limit),
                                      ANGLE_STEP_LIMIT,
                                      np.zeros((0, 6)), times, states, loads_out)
    return RollRecord(time=times[:recs].copy(), roll=states[:recs, 0].copy(), roll_rate=states[:recs, 1].copy(),
                      event=EVENT_NAMES[event])


def simulate_roll_in_waves(stability, *, gm: float, natural_frequency: float, damping_ratio: float,
                           encounter_period: float, initial_roll: float, dt: float, duration: float,
                           **kwargs) -> RollRecord:
    """The 1-DOF roll model on the GZ(phi, x_c) surface of a
    ``seasim.statics.stability_in_waves.StabilityInWaves`` (heels evenly spaced [rad],
    crest positions evenly spaced over one wavelength [m], without the end point);
    gm [m] is the calm-water GM the equation divides by."""
    heels = np.asarray(stability.heels, dtype=float)
    crests = np.asarray(stability.crest_positions, dtype=float)
    if heels.size < 2:
        raise RollModelInputError("stability.heels: the GZ surface needs >= 2 heels (ask stability_in_waves for them)")
    order = np.argsort(crests)
    crests = crests[order] - crests[order][0]
    table = np.asarray(stability.gz, dtype=float)[order].T  # (n_heels, n_crests)
    return simulate_roll_gz(phi_grid=heels, crest_grid=crests, gz_table=table, wavelength=stability.wavelength,
                            gm=gm, natural_frequency=natural_frequency, damping_ratio=damping_ratio,
                            encounter_period=encounter_period, initial_roll=initial_roll, dt=dt, duration=duration,
                            crest_start=kwargs.pop("crest_start", 0.0) - float(np.asarray(stability.crest_positions)
                                                                             [order][0]), **kwargs)
