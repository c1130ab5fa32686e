"""Summaries and plots of a wave realisation against its target (for ``seasim waves``).

Plots use matplotlib's object API with the Agg canvas (no global backend change,
no display needed).
"""

from __future__ import annotations

import math
import os

import numpy as np

from .errors import bad_input
from .realisation import WaveRealisation
from .regular import RegularWave
from .seastate import SeaState
from .spectrum import Spectrum
from .welch import realised_spectrum

__all__ = ["summarise_realisation", "plot_realisation"]


def _target(source):
    """(hs, tp, tz, spectrum or None) of what was realised."""
    if isinstance(source, SeaState):
        return source.hs, source.tp, source.tz, source.spectrum
    if isinstance(source, Spectrum):
        return source.hs, source.tp, source.tz, source
    if isinstance(source, RegularWave):
        # A regular wave of height H has variance H^2/8: "Hs" = 4 sqrt(m0) = sqrt(2) H.
        return math.sqrt(2.0) * source.height, source.period, source.period, None
    return math.nan, math.nan, math.nan, None


def _check(realisation):
    if not isinstance(realisation, WaveRealisation):
        raise bad_input("realisation", realisation, "a WaveRealisation",
                        "make one with spectra.realise(sea_state, ...) or RegularWave(...).realisation()")


def summarise_realisation(realisation, duration, dt) -> dict:
    """Target vs realised statistics of ``realisation`` over a record of ``duration`` s
    sampled at ``dt`` s at the origin.

    Keys (SI): ``target_hs`` (m), ``target_tp`` (s), ``target_tz`` (s),
    ``realised_hs`` (m, 4 std of the record), ``components_hs`` (m, 4 sqrt(sum a^2/2)),
    ``realised_tp`` (s, Welch peak; resolution 2 pi / ``welch_segment`` rad/s),
    ``realised_tz`` (s, from zero up-crossings of the record), ``n_components``,
    ``omega_min``/``omega_max`` (rad/s), ``repeat_period`` (s), ``repeats_within_record``,
    ``duration``, ``dt``, ``welch_segment`` (s), ``seed``, ``realisation``, ``grid``.
    For a regular wave the target "Hs" is sqrt(2) H (the same variance).
    """
    _check(realisation)
    t, z = realisation.time_series(duration, dt)
    steady = t >= realisation.ramp_duration
    zs = z[steady] if np.count_nonzero(steady) >= 16 else z
    est = realised_spectrum(zs, dt)
    hs_t, tp_t, tz_t, _ = _target(realisation.source)
    zc = zs - zs.mean()
    up = np.count_nonzero((zc[:-1] < 0.0) & (zc[1:] >= 0.0))
    span = (zs.size - 1) * dt
    return {
        "target_hs": float(hs_t), "target_tp": float(tp_t), "target_tz": float(tz_t),
        "realised_hs": float(4.0 * zs.std()), "components_hs": realisation.hs,
        "realised_tp": est.tp, "realised_tz": float(span / up) if up else math.nan,
        "n_components": realisation.n_components,
        "omega_min": float(realisation.omega.min()), "omega_max": float(realisation.omega.max()),
        "repeat_period": realisation.repeat_period,
        "repeats_within_record": bool(duration > realisation.repeat_period),
        "duration": float(duration), "dt": float(dt), "welch_segment": est.segment_duration,
        "seed": realisation.seed, "realisation": realisation.realisation, "grid": realisation.grid,
    }


def plot_realisation(realisation, target_sea_state, duration, dt, path):
    """Write a two-panel figure to ``path``: target S(omega) vs the Welch estimate of
    the record at the origin (top), and the elevation time series (bottom).

    ``target_sea_state``: a SeaState or Spectrum (or None to use the realisation's
    source). Returns ``path``.
    """
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    _check(realisation)
    target = realisation.source if target_sea_state is None else target_sea_state
    t, z = realisation.time_series(duration, dt)
    est = realised_spectrum(z[t >= realisation.ramp_duration] if
                            np.count_nonzero(t >= realisation.ramp_duration) >= 16 else z, dt)
    fig = Figure(figsize=(9.0, 7.0), layout="constrained")
    FigureCanvasAgg(fig)
    ax1, ax2 = fig.subplots(2, 1)
    w_hi = float(realisation.omega.max()) * 1.1
    keep = est.omega <= w_hi
    record = z[t >= realisation.ramp_duration] if np.count_nonzero(t >= realisation.ramp_duration) >= 16 else z
    # the area of a Hann-windowed, half-overlapping Welch estimate weights the middle of
    # each segment and the record's ends less: 4 sqrt(its m0) is not the record's Hs
    ax1.plot(est.omega[keep], est.density[keep], lw=1.0,
             label=f"Welch estimate of the record (Hann, {est.segment_duration:.0f} s segments): "
                   f"4 sqrt(area) = {est.hs:.3g} m")
    ax1.plot([], [], " ", label=f"record: Hs = 4 std = {4.0 * float(np.std(record)):.4g} m")
    hs_t, tp_t, _, spec = _target(target)
    if spec is not None:
        w = np.linspace(0.0, w_hi, 2000)
        ax1.plot(w, spec.density(w), "k--", lw=1.5,
                 label=f"target (Hs = {hs_t:.3g} m, Tp = {tp_t:.3g} s)")
    ax1.set_xlabel("omega, rad/s")
    ax1.set_ylabel("S(omega), m^2 s/rad")
    ax1.set_xlim(0.0, w_hi)
    ax1.legend(loc="upper right")
    per = realisation.settings.get("n_components_per_system")
    systems = f" ({per} per wave system)" if per and per != realisation.n_components else ""
    ax1.set_title(f"{realisation.n_components} components{systems}, seed {realisation.seed}, "
                  f"realisation {realisation.realisation}, grid {realisation.grid}, "
                  f"repeat period {realisation.repeat_period:.4g} s")
    ax2.plot(t, z, lw=0.6)
    ax2.set_xlabel("t, s")
    ax2.set_ylabel("zeta(0, 0, t), m")
    ax2.set_xlim(0.0, t[-1])
    os.makedirs(os.path.dirname(os.path.abspath(path)) or ".", exist_ok=True)
    fig.savefig(path, dpi=110)
    return path
