"""Which time step classic RK4 can integrate, checked before a run.

The fastest time scales of a prepared simulation, each as a rate |lambda| [1/s] of a
linear mode and the direction of lambda in the complex plane:

* the poles of the fitted radiation state-space models (eigenvalues of every A_ij);
* the heave, roll and pitch natural frequencies of the free DOFs with added mass,
  omega_n = sqrt(C / (M_RB + A_inf)) with C = rho g A_wp (heave), rho g V GM (roll),
  rho g V GM_L (pitch) (lambda = +- i omega_n: undamped, the worst case on the
  imaginary axis);
* the highest encounter frequency, at the run's speed and heading, of the components
  that carry 99 % of the wave variance (lambda = i omega_e: a forcing RK4 cannot follow
  past this step; the weak tail of a spectrum is forcing, not a mode, and cannot make
  the integration unstable, so it is left out).

RK4 is stable for a mode when |R(lambda dt)| <= 1, R(z) = 1 + z + z^2/2 + z^3/6 + z^4/24;
along the negative real axis that holds up to |lambda dt| = 2.785, along the imaginary
axis up to 2 sqrt(2) = 2.828, and in between along the region's boundary
(``rk4_stability_reach``).  A run is refused when dt exceeds, for any mode, that reach
divided by ``SAFETY_MARGIN``; the message names dt, the limiting mode and the largest
safe dt.

``ANGLE_STEP_LIMIT`` is the divergence criterion of the running loop: one step that
changes roll or pitch by more than 20 deg.  A ship going over rolls at about
0.35 rad/s (a box barge capsizing from 60 deg: 1 deg per 0.05 s step), so at the
shipped steps (0.05-0.1 s) the limit is 10-20 times what a capsize does in a step; a
blow-up does hundreds of degrees.  A step that large is not an integration of the
motion whatever its cause (the hull pressure and the Euler kinematics change far too
much within it), so it ends the run as numerical divergence, not as a capsize.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from seasim.simulator.model import SimulationSetupError

#: a safe dt is the RK4 stability reach of the fastest mode divided by this
SAFETY_MARGIN = 1.5
#: the encounter-frequency bound uses the components carrying this fraction of the variance
ENERGETIC_FRACTION = 0.99
#: rad: one step changing roll or pitch by more than this is numerical divergence
ANGLE_STEP_LIMIT = math.radians(20.0)


class TimeStepError(SimulationSetupError):
    """The time step is beyond what RK4 can integrate for the fastest mode of the run."""


@dataclass(frozen=True)
class TimeScale:
    """One linear mode: what it is, lambda [1/s] (complex), and the largest stable dt [s]."""

    mode: str
    eigenvalue: complex

    @property
    def stable_dt(self) -> float:
        rate = abs(self.eigenvalue)
        return math.inf if rate == 0.0 else rk4_stability_reach(self.eigenvalue) / rate

    @property
    def safe_dt(self) -> float:
        return self.stable_dt / SAFETY_MARGIN


def rk4_stability_reach(eigenvalue: complex) -> float:
    """The largest h with |R(h lambda/|lambda|)| <= 1 for all smaller h (RK4's stability
    region along the ray of lambda): 2.785 on the negative real axis, 2.828 on the imaginary
    axis; a pole in the right half-plane (unstable itself) is given the imaginary-axis reach."""
    z = complex(eigenvalue)
    if z == 0:
        return math.inf
    direction = z / abs(z)
    if direction.real > 0:
        direction = complex(0.0, 1.0)
    h = np.linspace(1e-3, 4.0, 40000)
    w = h * direction
    r = np.abs(1 + w + w ** 2 / 2 + w ** 3 / 6 + w ** 4 / 24)
    bad = np.flatnonzero(r > 1.0 + 1e-12)
    return float(h[bad[0] - 1]) if bad.size else float(h[-1])


def _state_space_poles(model) -> list[TimeScale]:
    pair_i, pair_j, _offset, order, a_start, _b, a_flat = model.params[:7]
    names = ("surge", "sway", "heave", "roll", "pitch", "yaw")
    out = []
    for p in range(len(pair_i)):
        n = int(order[p])
        a = np.asarray(a_flat[a_start[p]:a_start[p] + n * n]).reshape(n, n)
        eig = np.linalg.eigvals(a)
        fastest = eig[int(np.argmax(np.abs(eig)))]
        out.append(TimeScale(f"radiation state-space pole of the {names[pair_i[p]]}-{names[pair_j[p]]} "
                             f"memory (|lambda| = {abs(fastest):.3g} 1/s)", complex(fastest)))
    return out


def _natural_frequencies(sim) -> list[TimeScale]:
    ctx = sim.context
    ship = ctx.ship
    rho, g = ctx.rho, ctx.g
    m = sim.mass_matrix
    out = []
    restoring = {3: rho * g * ctx.volume * ctx.gm}
    h = getattr(ship, "hydrostatics", None)
    if h is not None:
        restoring[2] = rho * g * h.awp
        restoring[4] = rho * g * h.volume * (h.km_l - ship.kg)
    for i, name in ((2, "heave"), (3, "roll"), (4, "pitch")):
        c = restoring.get(i)
        if not sim.free[i] or c is None or not c > 0 or not m[i, i] > 0:
            continue
        omega = math.sqrt(c / m[i, i])
        out.append(TimeScale(f"{name} natural frequency with added mass (omega_n = {omega:.3g} rad/s, "
                             f"T_n = {2 * math.pi / omega:.3g} s)", complex(0.0, omega)))
    return out


def encounter_frequencies(waves, speed: float, heading: float) -> np.ndarray:
    """|omega - k U cos(beta + mu)| [rad/s] of every component (beta its direction, mu the heading)."""
    if not waves.n_components:
        return np.zeros(0)
    beta = np.arctan2(waves.sin_dir, waves.cos_dir)
    return np.abs(waves.omega - waves.k * speed * np.cos(beta + heading))


def main_components(waves, fraction: float = ENERGETIC_FRACTION) -> np.ndarray:
    """Indices of the largest components that together carry ``fraction`` of the wave variance."""
    var = np.asarray(waves.amplitude, dtype=float) ** 2
    if not var.size or not var.sum() > 0:
        return np.zeros(0, dtype=int)
    order = np.argsort(var)[::-1]
    return order[: int(np.searchsorted(np.cumsum(var[order]) / var.sum(), fraction) + 1)]


def _encounter(sim) -> list[TimeScale]:
    waves = sim.context.waves
    omega_e = encounter_frequencies(waves, sim.settings["speed_m_s"], sim.settings["heading_rad"])
    keep = main_components(waves)
    if not keep.size or not omega_e[keep].max() > 0:
        return []
    w = float(omega_e[keep].max())
    return [TimeScale(f"highest encounter frequency of the components carrying {ENERGETIC_FRACTION:.0%} of the "
                      f"wave variance (omega_e = {w:.3g} rad/s, T_e = {2 * math.pi / w:.3g} s)", complex(0.0, w))]


def time_scales(sim) -> list[TimeScale]:
    """The fastest linear modes of a prepared simulation, fastest (smallest stable dt) first."""
    scales = _natural_frequencies(sim) + _encounter(sim)
    for f in sim.forces:
        if f.name == "radiation_state_space":
            scales += _state_space_poles(f)
    return sorted(scales, key=lambda s: s.stable_dt)


def largest_safe_dt(sim) -> tuple[float, TimeScale | None]:
    """(safe dt [s], the limiting mode) of a prepared simulation; (inf, None) if nothing limits."""
    scales = time_scales(sim)
    if not scales:
        return math.inf, None
    return scales[0].safe_dt, scales[0]


def check_time_step(sim) -> None:
    """Raise :class:`TimeStepError` if sim.dt is beyond the safe dt of its fastest mode."""
    safe, mode = largest_safe_dt(sim)
    if mode is not None and sim.dt > safe:
        raise TimeStepError(
            f"dt: got {sim.dt:g} s, beyond what RK4 can integrate for the {mode.mode}: it is stable up to "
            f"dt = {mode.stable_dt:.3g} s; the largest safe dt (that limit / {SAFETY_MARGIN:g}) is "
            f"{_round_down(safe)} s. Set [run] dt_s = {_round_down(safe)} or less")


def _round_down(x: float) -> str:
    """x rounded down to 2 significant figures, as text."""
    if not math.isfinite(x) or x <= 0:
        return f"{x:g}"
    e = math.floor(math.log10(x)) - 1
    return f"{math.floor(x / 10 ** e) * 10 ** e:.{max(0, -e)}f}"
