"""Figures in the style of the paper's Figures 38-40 (matplotlib, Agg backend).

* ``roll_realisations.png`` -- the realisations of largest and smallest variance (Fig. 38),
  each named with its variance, length and end event;
* ``roll_variance_intervals.png`` -- variance and its confidence interval per
  realisation, with the ensemble variance (Fig. 39);
* ``roll_pdf.png`` -- pooled histogram, KDE and same-variance Gaussian, linear and log (Fig. 40);
* ``roll_maxima.png`` -- exceedance of cycle maxima vs Rayleigh, and the distribution of the
  largest maximum of each realisation vs the largest of n independent Rayleigh maxima;
* ``first_exceedance_survival.png`` -- Kaplan-Meier P(no exceedance before t).

Angles are plotted in degrees (the user's edge); the data stay in radians.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

DEG = 180.0 / math.pi


def _pyplot():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def plot_ensemble_statistics(stats, directory, names=None) -> list[Path]:
    """Write all figures of an :class:`EnsembleStatistics` into ``directory``; returns the paths.

    names: the realisations' labels (as in the file), default 0, 1, 2, ...
    """
    plt = _pyplot()
    from matplotlib.ticker import MaxNLocator

    names = [str(i) for i in range(stats.n_realisations)] if names is None else [str(n) for n in names]
    out = Path(directory)
    out.mkdir(parents=True, exist_ok=True)
    paths = []
    v, x, m, d = stats.variance, stats.exceedance, stats.maxima, stats.density
    analysed = list(stats.analysed)

    fig, axes = plt.subplots(2, 1, figsize=(9, 5), sharex=True, sharey=True)
    order = np.argsort(v.variance)
    for ax, k, why in zip(axes, (order[-1], order[0]), ("largest", "smallest")):
        i = analysed[k]
        t = np.arange(stats.records[i].size) * stats.dt + stats.discard_s
        ax.plot(t, stats.records[i] * DEG, lw=0.6)
        ax.axhline(x.threshold * DEG, color="r", ls=":", lw=0.8)
        ax.axhline(-x.threshold * DEG, color="r", ls=":", lw=0.8)
        ax.set_ylabel("roll, deg")
        ax.set_title(f"realisation {names[i]}, the {why} variance of {len(analysed)}: {v.variance[k] * DEG**2:.3g} "
                     f"deg$^2$; {t.size * stats.dt:.0f} s, ended: {stats.ends[i].event}", fontsize=9)
    axes[-1].set_xlabel("time, s")
    paths.append(_save(fig, out / "roll_realisations.png", plt))

    fig, ax = plt.subplots(figsize=(9, 4))
    idx = np.array(analysed)
    lo = (v.variance - v.lower) * DEG**2
    hi = (v.upper - v.variance) * DEG**2
    ax.errorbar(idx, v.variance * DEG**2, yerr=[lo, hi], fmt="o", ms=3, capsize=2,
                label=f"realisation variance, {100 * v.confidence:.4g} % interval ({v.method})")
    ax.axhline(stats.ensemble_variance * DEG**2, color="k", ls="--", label="ensemble variance")
    e = stats.ergodicity
    ax.set_title(f"ergodicity: homogeneity p = {e.homogeneity_p_value:.3g} ({'ergodic' if e.ergodic else 'non-ergodic'}"
                 f" at {100 * e.significance:g} %), pairwise error {100 * e.pairwise_error_fraction:.3g} % "
                 f"at {e.k_sigma:g} sigma", fontsize=9)
    early = [k for k, i in enumerate(analysed) if stats.ends[i].kind != "completed"]
    if early:
        ax.plot(idx[early], v.variance[early] * DEG**2, "x", color="r", ms=7, label="ended early (own length)")
    ax.set_xticks(idx, [names[i] for i in analysed] if len(analysed) <= 30 else None)
    if len(analysed) > 30:
        ax.xaxis.set_major_locator(MaxNLocator(integer=True))
    ax.set_xlabel(f"realisation ({len(analysed)} analysed of {stats.n_realisations})")
    ax.set_ylabel("roll variance, deg$^2$")
    ax.legend(fontsize=8)
    paths.append(_save(fig, out / "roll_variance_intervals.png", plt))

    fig, axes = plt.subplots(1, 2, figsize=(10, 4))
    for ax, log in zip(axes, (False, True)):
        ax.stairs(d.histogram / DEG, d.bin_edges * DEG, label="histogram")
        ax.plot(d.grid * DEG, d.kde / DEG, label="KDE")
        ax.plot(d.grid * DEG, d.gaussian / DEG, "k--", label="Gaussian, same variance")
        ax.set_xlabel("roll, deg")
        ax.set_ylabel("probability density, 1/deg")
        if log:
            ax.set_yscale("log")
            positive = d.histogram[d.histogram > 0]
            if positive.size:
                ax.set_ylim(0.3 * positive.min() / DEG, 2 * max(d.histogram.max(), d.gaussian.max()) / DEG)
    axes[0].legend(fontsize=8)
    fig.suptitle(f"pooled over realisations {_span(names, analysed)} at their own lengths", fontsize=9)
    axes[0].set_title(f"excess kurtosis {stats.moments.excess_kurtosis:.3g} "
                      f"+- {stats.moments.excess_kurtosis_standard_error:.2g}", fontsize=9)
    paths.append(_save(fig, out / "roll_pdf.png", plt))

    fig, axes = plt.subplots(1, 2, figsize=(10, 4))
    pos = np.sort(m.cycle_maxima[m.cycle_maxima > 0])
    if pos.size:
        p_emp = 1.0 - np.arange(pos.size) / pos.size
        axes[0].semilogy(pos * DEG, p_emp, ".", ms=2, label="cycle maxima")
        a = np.linspace(0, pos.max(), 200)
        axes[0].semilogy(a * DEG, m.rayleigh_exceedance(a), "k--", label="Rayleigh, same variance")
    axes[0].set_xlabel("cycle maximum, deg")
    axes[0].set_ylabel("P(maximum > a)")
    axes[0].legend(fontsize=8)
    largest = np.sort(m.realisation_largest_cycle_maximum[np.isfinite(m.realisation_largest_cycle_maximum)])
    if largest.size:
        axes[1].step(largest * DEG, np.arange(1, largest.size + 1) / largest.size, where="post",
                     label="largest cycle maximum per realisation")
        a = np.linspace(0, 1.2 * largest.max(), 300)
        axes[1].plot(a * DEG, m.rayleigh_largest_maximum_cdf(a), "k--",
                     label=f"largest of {m.cycles_per_realisation:.0f} Rayleigh maxima")
    axes[1].axvline(x.threshold * DEG, color="r", ls=":", label="threshold")
    axes[1].set_xlabel("largest roll maximum of a realisation, deg")
    axes[1].set_ylabel("fraction of realisations below")
    axes[1].legend(fontsize=8)
    paths.append(_save(fig, out / "roll_maxima.png", plt))

    fig, ax = plt.subplots(figsize=(6, 4))
    ts = np.concatenate([[0.0], x.survival_time_s, [x.duration_s]])
    ss = np.concatenate([[1.0], x.survival, [x.survival[-1] if x.survival.size else 1.0]])
    ax.step(ts + stats.discard_s, ss, where="post")
    ax.set_ylim(0, 1.05)
    ax.set_xlabel("time, s")
    ax.set_ylabel(f"P(no |roll| > {x.threshold * DEG:.3g} deg yet)")
    capsized = int(np.sum(x.exceeded_by_end_event))
    ax.set_title(f"Kaplan-Meier over all {x.censored.size} realisations: {int(x.censored.sum())} censored, "
                 f"{capsized} exceeded by capsize", fontsize=9)
    paths.append(_save(fig, out / "first_exceedance_survival.png", plt))
    return paths


def _span(names, indices) -> str:
    labels = [names[i] for i in indices]
    return ", ".join(labels) if len(labels) <= 8 else f"{labels[0]}..{labels[-1]} ({len(labels)})"


def _save(fig, path: Path, plt) -> Path:
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path
