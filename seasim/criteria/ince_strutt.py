"""Ince-Strutt diagram of the damped Mathieu equation with Floquet damping contours.

In the (p, q) plane of x'' + (p + q cos tau) x = 0 (p already holding
-delta_bar^2, eq 20), the damped roll grows iff the characteristic exponent
exceeds delta_bar, i.e. iff |trace M| / 2 > cosh(2 pi delta_bar), M the undamped
monodromy matrix. The contour |trace M|/2 = cosh(2 pi delta_bar) is therefore
the boundary of the zone of growth at damping delta_bar; delta_bar = 0 gives the
exact zone boundaries (Mathieu a_r, b_r). The trace is computed on the grid by
the numba half-period kernel (:mod:`seasim.criteria.floquet_kernel`).
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Sequence
from pathlib import Path

import numpy as np

from .errors import CriteriaInputError
from .floquet import undamped_trace_grid
from .instability_zones import first_zone_exact, first_zone_hayashi, first_zone_linear, second_zone_exact

DEFAULT_DAMPING_LEVELS = (0.0, 0.02, 0.05, 0.1)
#: RK4 steps per period on the diagram grid: trace error ~1e-9, invisible on a plot.
DIAGRAM_STEPS_PER_PERIOD = 400


@dataclasses.dataclass(frozen=True)
class InceStruttGrid:
    """|trace M|/2 of the undamped Mathieu equation on a (q, p) grid (rows q, columns p)."""

    p: np.ndarray            # (n_p,)
    q: np.ndarray            # (n_q,)
    half_trace: np.ndarray   # (n_q, n_p), |trace M| / 2

    def growth_region(self, delta_bar: float) -> np.ndarray:
        """Boolean (n_q, n_p): where roll with damping delta_bar grows."""
        return self.half_trace > math.cosh(2.0 * math.pi * delta_bar)


def ince_strutt_grid(p_range: tuple[float, float] = (-0.1, 1.2), q_range: tuple[float, float] = (0.0, 0.8),
                     n_p: int = 326, n_q: int = 161,
                     n_steps: int = DIAGRAM_STEPS_PER_PERIOD) -> InceStruttGrid:
    """Compute |trace M|/2 on a regular grid (dimensionless p, q)."""
    for name, r in (("p_range", p_range), ("q_range", q_range)):
        if len(r) != 2 or not (np.isfinite(r[0]) and np.isfinite(r[1]) and r[0] < r[1]):
            raise CriteriaInputError(name, r, "(low, high) with low < high", f"Give {name} as two increasing numbers.")
    if q_range[0] < 0.0:
        raise CriteriaInputError("q_range", q_range, "q >= 0", "q = (omega_a/omega_e)^2 is never negative.")
    p = np.linspace(p_range[0], p_range[1], int(n_p))
    q = np.linspace(q_range[0], q_range[1], int(n_q))
    pp, qq = np.meshgrid(p, q)
    return InceStruttGrid(p, q, 0.5 * np.abs(undamped_trace_grid(pp, qq, n_steps)))


def damping_to_suppress(grid: InceStruttGrid) -> np.ndarray:
    """delta_bar needed to suppress the growth at each grid point (0 outside the zones):
    the damped roll grows iff delta_bar < arccosh(|trace M| / 2) / (2 pi)."""
    return np.arccosh(np.maximum(grid.half_trace, 1.0)) / (2.0 * math.pi)


def check_points(checks, prefix: str = "") -> list[tuple[float, float, str, float, bool]]:
    """(p, q, label, delta_bar, susceptible) of susceptibility checks, for :func:`plot_ince_strutt`."""
    return [(c.mathieu.p, c.mathieu.q, f"{prefix}{c.label.split(':')[0]}", c.mathieu.delta_bar, bool(c.susceptible))
            for c in checks]


def plot_ince_strutt(points: Sequence[tuple] = (), *,
                     damping_levels: Sequence[float] = DEFAULT_DAMPING_LEVELS,
                     grid: InceStruttGrid | None = None, ax=None, path: str | Path | None = None,
                     title: str = "Ince-Strutt diagram, damped Mathieu equation (Floquet)",
                     verdict: str | None = None):
    """Draw the diagram; return the matplotlib Figure (Agg backend; saved to ``path`` if given).

    ``points``: (p, q, label) of the ship's checks, or (p, q, label, delta_bar,
    susceptible) to draw the growth boundary at the ship's own damping delta_bar and
    mark each check as growing (red) or decaying (green). The shading is the damping
    delta_bar needed to suppress the growth (colour bar); thin black lines: its
    contours at ``damping_levels``; thick black: the exact undamped zone boundaries;
    dashed red: Hayashi first-zone series; dotted: linear. ``verdict``: a line of text
    drawn under the title. The legend sits below the axes so it hides nothing.
    """
    import matplotlib
    if ax is None:
        matplotlib.use("Agg", force=False)
    import matplotlib.pyplot as plt
    from matplotlib.colors import BoundaryNorm, ListedColormap

    g = grid if grid is not None else ince_strutt_grid()
    if ax is None:
        fig, ax = plt.subplots(figsize=(8.5, 7.0), layout="constrained")
    else:
        fig = ax.figure
    levels = sorted(float(d) for d in damping_levels)
    if any(d < 0 for d in levels):
        raise CriteriaInputError("damping_levels", damping_levels, "delta_bar >= 0", "Damping levels are non-negative.")
    need = damping_to_suppress(g)
    top = max(float(need.max()), levels[-1] * 1.5 if levels else 0.1)
    bounds = sorted(set([0.0] + [d for d in levels if d > 0.0] + [top]))
    bounds = [b for b in bounds if b <= top]
    cmap = ListedColormap(plt.get_cmap("Blues")(np.linspace(0.2, 0.9, len(bounds) - 1)))
    norm = BoundaryNorm(bounds, cmap.N)
    shaded = np.ma.masked_where(need <= 0.0, need)
    mesh = ax.pcolormesh(g.p, g.q, shaded, cmap=cmap, norm=norm, shading="auto", alpha=0.85)
    bar = fig.colorbar(mesh, ax=ax, ticks=bounds, format="%.2f", pad=0.01)
    bar.set_label("damping δ̄ needed to suppress the roll growth")
    positive = [d for d in levels if d > 0.0]
    if positive:
        ax.contour(g.p, g.q, need, levels=positive, colors="k", linewidths=0.5)
    qq = np.linspace(g.q[0], g.q[-1], 200)
    lo_e, hi_e = first_zone_exact(qq)
    lo2, hi2 = second_zone_exact(qq)
    for i, x in enumerate((lo_e, hi_e, lo2, hi2)):
        ax.plot(x, qq, "k-", lw=1.5, label="exact zones, no damping (Mathieu a_r, b_r)" if i == 0 else None)
    lo_h, hi_h = first_zone_hayashi(qq)
    ax.plot(lo_h, qq, "r--", lw=1, label="Hayashi series (eqs 22-23)")
    ax.plot(hi_h, qq, "r--", lw=1)
    lo_l, hi_l = first_zone_linear(qq)
    ax.plot(lo_l, qq, "m:", lw=1, label="linear (eq 21)")
    ax.plot(hi_l, qq, "m:", lw=1)
    _draw_points(ax, g, need, points)
    ax.set_xlim(g.p[0], g.p[-1])
    ax.set_ylim(g.q[0], g.q[-1])
    ax.set_xlabel("p = (ω_m/ω_e)² − δ̄²")
    ax.set_ylabel("q = (ω_a/ω_e)²")
    ax.set_title(title if verdict is None else f"{title}\n{verdict}", fontsize=10)
    ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.12), ncol=2, fontsize=8, frameon=False)
    if path is not None:
        fig.savefig(path, dpi=120, bbox_inches="tight")
    return fig


def _damping_clusters(values: list[float], rel: float = 0.05) -> list[list[float]]:
    """Group damping values within ``rel`` of each other (one boundary drawn per group)."""
    clusters: list[list[float]] = []
    for d in sorted(values):
        if clusters and d <= clusters[-1][0] * (1.0 + rel) + 1e-12:
            clusters[-1].append(d)
        else:
            clusters.append([d])
    return clusters


def _draw_points(ax, g: InceStruttGrid, need: np.ndarray, points) -> None:
    """The ship's checks and the growth boundary at the ship's own damping; points at the
    same (p, q) share one marker and one label."""
    named = {float(pt[3]): [] for pt in points if len(pt) >= 5}
    for pt in points:
        if len(pt) >= 5:
            named[float(pt[3])].append(str(pt[2]))
    for k, group in enumerate(_damping_clusters(list(named))):
        d = float(np.mean(group))
        text = f"{group[0]:.4f}" if group[-1] - group[0] < 5e-5 else f"{group[0]:.4f}-{group[-1]:.4f}"
        text += " (" + ", ".join(n for v in group for n in named[v]) + ")"
        ax.contour(g.p, g.q, need, levels=[d], colors="red", linewidths=1.8,
                   linestyles="solid" if k == 0 else "dashdot")
        ax.plot([], [], "-" if k == 0 else "-.", color="red", lw=1.8,
                label=f"growth boundary at the ship's damping δ̄ = {text}")
    groups: dict[tuple, list] = {}
    for pt in points:
        groups.setdefault((round(float(pt[0]), 3), round(float(pt[1]), 3)), []).append(pt)
    for i, members in enumerate(groups.values()):
        p, q = float(np.mean([m[0] for m in members])), float(np.mean([m[1] for m in members]))
        label = " & ".join(m[2] for m in members)
        if all(len(m) >= 5 for m in members):
            grows = [bool(m[4]) for m in members]
            colour = "red" if all(grows) else ("green" if not any(grows) else "orange")
            word = ("roll grows: susceptible" if all(grows) else
                    "roll decays: not susceptible" if not any(grows) else "mixed")
            text = f"{label}: {word}"
        else:
            colour, text = "orange", label
        ax.plot(p, q, "o", color=colour, mec="k", ms=7, zorder=5)
        ax.annotate(text, (p, q), textcoords="offset points", xytext=(8, 6 + 14 * i), fontsize=8, zorder=6,
                    bbox=dict(boxstyle="round,pad=0.2", fc="white", ec=colour, alpha=0.9))
