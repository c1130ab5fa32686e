"""Rate of exceedance against angle, per hour, with intervals, one line per method."""

from __future__ import annotations

from pathlib import Path

import numpy as np

__all__ = ["plot_rate_curves"]


def plot_rate_curves(curves: dict, directory, title: str = "") -> Path:
    """``curves``: method -> rows [angle_deg, rate_h, low_h, high_h]; writes rate_vs_angle.png."""
    import matplotlib

    matplotlib.use("Agg", force=False)
    import matplotlib.pyplot as plt

    d = Path(directory)
    d.mkdir(parents=True, exist_ok=True)
    fig, ax = plt.subplots(figsize=(7, 4.5))
    for (name, rows), marker in zip(curves.items(), "osd^v"):
        r = np.asarray(rows, dtype=float).reshape(-1, 4)
        keep = r[:, 1] > 0
        if not keep.any():
            continue
        r = r[keep]
        err = np.vstack([r[:, 1] - np.maximum(r[:, 2], 1e-300), r[:, 3] - r[:, 1]])
        ax.errorbar(r[:, 0], r[:, 1], yerr=err, marker=marker, capsize=3, lw=1, label=name)
    ax.set_yscale("log")
    ax.set_xlabel("roll angle, deg")
    ax.set_ylabel("rate of exceedance, 1/h (95 % interval)")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend()
    if title:
        ax.set_title(title, fontsize=9)
    path = d / "rate_vs_angle.png"
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path
