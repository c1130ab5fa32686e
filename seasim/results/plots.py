"""Time-history figure of a simulation result (``seasim run --plot``).

Four panels sharing the time axis: the wave elevation at the CG (incident wave, earth
frame), heave as the displacement of G from the calm-water equilibrium the run starts
at (not the absolute height of G), roll with the +/- 20 deg threshold of the run
summary and the exceedance statistics, and pitch. SI inside; degrees on the axes.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from seasim.simulator.summary import ROLL_THRESHOLD


def motion_series(ds) -> dict[str, np.ndarray | float]:
    """What the figure draws: time [s], heave [m] about the equilibrium z_G0 [m] the run
    starts at, roll and pitch [deg], the wave elevation at the CG [m] (None if not recorded)."""
    z = ds["position"].sel(axis="z").values
    return {"time": ds["time"].values, "z_equilibrium": float(z[0]), "heave": z - z[0],
            "roll_deg": np.degrees(ds["attitude"].sel(rotation="roll").values),
            "pitch_deg": np.degrees(ds["attitude"].sel(rotation="pitch").values),
            "wave_at_cg": ds["wave_elevation_at_cg"].values if "wave_elevation_at_cg" in ds else None}


def plot_motions(ds, path: str | Path, *, title: str = "", threshold: float = ROLL_THRESHOLD) -> Path:
    """Write the motions figure of result Dataset ``ds`` to ``path``; threshold [rad]."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    m = motion_series(ds)
    t, heave, roll, pitch = m["time"], m["heave"], m["roll_deg"], m["pitch_deg"]
    has_wave = m["wave_at_cg"] is not None
    fig = Figure(figsize=(9.5, 9.0 if has_wave else 7.5), layout="constrained")
    FigureCanvasAgg(fig)
    axes = fig.subplots(4 if has_wave else 3, 1, sharex=True)
    k = 0
    if has_wave:
        axes[0].plot(t, m["wave_at_cg"], lw=0.7, color="tab:blue")
        axes[0].set_ylabel("wave at CG [m]")
        axes[0].set_title("incident-wave elevation at the CG's horizontal position", fontsize=9, loc="left")
        k = 1
    axes[k].plot(t, heave, lw=0.8, color="tab:green")
    axes[k].axhline(0.0, color="0.5", lw=0.6)
    axes[k].set_ylabel("heave [m]")
    axes[k].set_title(f"heave: z_G from its calm-water equilibrium (G {m['z_equilibrium']:.3f} m above the "
                      "calm water line), up positive", fontsize=9, loc="left")
    a = axes[k + 1]
    a.plot(t, roll, lw=0.8, color="tab:red")
    limit = math.degrees(threshold)
    for sign in (1, -1):
        a.axhline(sign * limit, color="k", ls="--", lw=0.8, label=f"+/-{limit:g} deg threshold" if sign > 0 else None)
    exceed = np.flatnonzero(np.abs(roll) > limit)
    note = f"first exceedance at t = {t[exceed[0]]:.1f} s" if exceed.size else "threshold not exceeded"
    a.set_ylabel("roll [deg]")
    a.set_title(f"roll (max |roll| {np.nanmax(np.abs(roll)):.1f} deg; {note})", fontsize=9, loc="left")
    a.legend(loc="upper left", fontsize=8)
    axes[k + 2].plot(t, pitch, lw=0.8, color="tab:purple")
    axes[k + 2].axhline(0.0, color="0.5", lw=0.6)
    axes[k + 2].set_ylabel("pitch [deg]")
    axes[k + 2].set_xlabel("time [s]")
    if title:
        fig.suptitle(title)
    fig.savefig(path, dpi=110)
    return path


__all__ = ["motion_series", "plot_motions"]
