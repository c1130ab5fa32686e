"""One call for everything: ``ensemble_statistics(roll, dt, ...)``.

Takes the roll of an ensemble (one time series per realisation, rad, sampled
at dt s, each record of its own length: a capsized realisation's record ends at
the capsize) and how each record ended, discards the start-up transient, and
returns an
:class:`EnsembleStatistics` holding the per-realisation variances with
autocorrelation-aware intervals, the ergodicity check, the pooled distribution
and moments, the maxima, the exceedance of the threshold and the ensemble size
a target accuracy needs. ``to_dict()`` is JSON-safe (angles in degrees where a
key ends in ``_deg``, variances in ``_deg2``, times in ``_s``); ``plot(dir)``
writes the figures; ``to_xarray()`` gives the per-realisation values as a
labelled Dataset.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from .distribution import (MaximaDistribution, MomentEstimate, PooledDensity, maxima_distribution, moments,
                           pooled_density)
from .ergodicity import ErgodicityCheck, ergodicity_of
from .errors import StatisticsInputError, as_records, require_positive
from .exceedance import ExceedanceStatistics, exceedance_statistics
from .survival import RecordEnd
from .sample_size import realisations_for_mean, realisations_for_probability
from .variance_confidence import DEFAULT_WINDOW_FACTOR, VarianceEstimate, realisation_variance

DEG = 180.0 / math.pi


def _listed(values) -> list:
    return _finite_or_none(values)


def _finite_or_none(values) -> list:
    return [None if not np.isfinite(v) else float(v) for v in np.asarray(values, dtype=float)]


def _num(v: float):
    return None if not math.isfinite(v) else float(v)


@dataclass(frozen=True)
class EnsembleStatistics:
    """Statistics of a roll ensemble (SI inside: rad, rad^2, s). See module docstring.

    ``records``: each realisation's roll after the discarded transient (rad), of its own
    length; ``ends``: how each ended (event name and time on the record's own axis, s).
    ``analysed``: indices of the records long enough (>= 8 samples after the transient)
    for the variance, ergodicity and distribution estimates; every record enters the
    exceedance survival estimate.
    """

    records: tuple
    ends: tuple
    analysed: tuple
    dt: float
    discard_s: float
    variance: VarianceEstimate
    ergodicity: ErgodicityCheck
    density: PooledDensity
    moments: MomentEstimate
    maxima: MaximaDistribution
    exceedance: ExceedanceStatistics
    relative_accuracy: float
    confidence: float
    realisations_for_variance: float
    realisations_for_time_fraction: float
    realisations_for_ever_exceeded: float

    @property
    def n_realisations(self) -> int:
        return len(self.records)

    @property
    def roll(self):
        """The records as one (realisation, time) array where they are of one length, else the list."""
        sizes = {r.size for r in self.records}
        return np.stack(self.records) if len(sizes) == 1 else list(self.records)

    @property
    def duration_s(self) -> float:
        """Analysed length of the longest record, s (after the discarded transient)."""
        return float(max(r.size for r in self.records) * self.dt)

    def _full(self, values) -> np.ndarray:
        """Per-analysed-record values spread over all realisations (NaN where not analysed)."""
        out = np.full(self.n_realisations, np.nan)
        out[list(self.analysed)] = np.asarray(values, dtype=float)
        return out

    def ended_early(self) -> list[dict]:
        """Records that did not complete: index, event, event time (s on the record's own axis), kind."""
        return [{"index": i, "event": e.event, "time_s": _num(e.time_s), "kind": e.kind}
                for i, e in enumerate(self.ends) if e.kind != "completed"]

    @property
    def ensemble_variance(self) -> float:
        """Mean of the realisation variances, rad^2."""
        return float(np.mean(self.variance.variance))

    def to_dict(self) -> dict:
        """JSON-safe summary; degrees at the edge where a key says ``_deg`` / ``_deg2``.

        Times to first exceedance and the survival curve are measured from the end
        of the discarded transient (``discard_s`` after the record's start);
        censored realisations have ``None``.
        """
        v, e, x, m = self.variance, self.ergodicity, self.exceedance, self.maxima
        ergodicity = e.to_dict()
        ergodicity["ensemble_variance_deg2"] = ergodicity.pop("ensemble_variance") * DEG**2
        analysed = list(self.analysed)
        return {
            "n_realisations": self.n_realisations,
            "analysed_realisations": analysed,
            "record_length_s": [r.size * self.dt for r in self.records],
            "end_event": [e.event for e in self.ends],
            "ended_early": self.ended_early(),
            "dt_s": self.dt,
            "discard_s": self.discard_s,
            "duration_s": self.duration_s,
            "confidence": v.confidence,
            "interval_method": v.method,
            "ensemble_variance_deg2": self.ensemble_variance * DEG**2,
            "ensemble_std_deg": math.sqrt(self.ensemble_variance) * DEG,
            "realisations": {  # one entry per realisation; None where a record was too short to analyse
                "mean_deg": _listed(self._full(v.mean) * DEG),
                "mean_standard_error_deg": _listed(self._full(v.mean_standard_error) * DEG),
                "variance_deg2": _listed(self._full(v.variance) * DEG**2),
                "variance_standard_error_deg2": _listed(self._full(v.variance_standard_error) * DEG**2),
                "variance_lower_deg2": _listed(self._full(v.lower) * DEG**2),
                "variance_upper_deg2": _listed(self._full(v.upper) * DEG**2),
                "equivalent_independent_samples": _listed(self._full(v.equivalent_independent_samples)),
                "correlation_time_s": _listed(self._full(v.correlation_time_s)),
                "acf_window_s": _listed(self._full(v.window_s)),
                "acf_window_resolved": [None if i not in self.analysed else bool(v.window_resolved[
                    self.analysed.index(i)]) for i in range(self.n_realisations)],
                "max_abs_roll_deg": _listed(self._full(m.realisation_maximum_abs) * DEG),
                "time_fraction_above_threshold": _listed(x.time_fraction),
                "ever_exceeded": x.ever_exceeded.tolist(),
                "exceeded_by_end_event": x.exceeded_by_end_event.tolist(),
                "first_exceedance_time_s": _finite_or_none(x.first_exceedance_time_s),
                "upcrossing_rate_per_s": _finite_or_none(x.upcrossing_rate),
            },
            "ergodicity": ergodicity,
            "distribution": {
                **self.moments.to_dict(),
                "maxima_count": int(m.cycle_maxima.size),
                "maxima_rayleigh_scale_deg": m.rayleigh_scale * DEG,
                "maxima_ks_distance_to_rayleigh": _num(m.ks_distance_to_rayleigh),
            },
            "exceedance": {
                "threshold_deg": x.threshold * DEG,
                "pooled_time_fraction": x.pooled_time_fraction,
                "gaussian_time_fraction": x.gaussian_time_fraction,
                "probability_ever_exceeded": x.probability_ever_exceeded,
                "probability_ever_exceeded_interval": list(x.probability_ever_exceeded_interval),
                "probability_ever_exceeded_method": x.probability_ever_exceeded_method,
                "horizon_s": x.duration_s,
                "upcrossing_rate_per_s": _num(x.pooled_upcrossing_rate),
                "rice_upcrossing_rate_per_s": x.rice_upcrossing_rate,
                "n_censored": int(x.censored.sum()),
                "survival_time_s": x.survival_time_s.tolist(),
                "survival": x.survival.tolist(),
            },
            "sample_size": {
                "relative_accuracy": self.relative_accuracy,
                "confidence": self.confidence,
                "realisations_for_variance": _num(self.realisations_for_variance),
                "realisations_for_time_fraction": _num(self.realisations_for_time_fraction),
                "realisations_for_ever_exceeded": _num(self.realisations_for_ever_exceeded),
            },
        }

    def to_xarray(self):
        """Per-realisation results as an ``xarray.Dataset`` on dimension ``realization`` (SI units)."""
        import xarray as xr

        v, x = self.variance, self.exceedance
        r = np.arange(self.n_realisations)

        def var(data, units, long_name):
            return ("realization", np.asarray(data, dtype=float), {"units": units, "long_name": long_name})

        ds = xr.Dataset(
            {
                "roll_mean": var(self._full(v.mean), "rad", "mean roll"),
                "roll_variance": var(self._full(v.variance), "rad^2", "roll variance"),
                "roll_variance_lower": var(self._full(v.lower), "rad^2", "lower confidence bound of the variance"),
                "roll_variance_upper": var(self._full(v.upper), "rad^2", "upper confidence bound of the variance"),
                "roll_variance_standard_error": var(self._full(v.variance_standard_error), "rad^2",
                                                    "standard error of the variance (autocorrelation-aware)"),
                "max_abs_roll": var(self._full(self.maxima.realisation_maximum_abs), "rad", "maximum |roll|"),
                "record_length": var([r.size * self.dt for r in self.records], "s", "analysed record length"),
                "time_fraction_above_threshold": var(x.time_fraction, "1", "fraction of time |roll| > threshold"),
                "first_exceedance_time": var(x.first_exceedance_time_s, "s",
                                             "time to first |roll| > threshold (a capsize counts; NaN: censored)"),
                "end_event": ("realization", np.array([e.event for e in self.ends], dtype=str),
                              {"long_name": "how the record ended"}),
            },
            coords={"realization": r},
            attrs={"dt_s": self.dt, "discard_s": self.discard_s, "threshold_rad": x.threshold,
                   "confidence": v.confidence, "interval_method": v.method,
                   "ergodic": int(self.ergodicity.ergodic),
                   "homogeneity_p_value": self.ergodicity.homogeneity_p_value},
        )
        return ds

    def plot(self, directory, names=None) -> list[Path]:
        """Write the Figure 38-40 style plots into ``directory`` (``names``: the realisations'
        labels, default 0, 1, ...); returns the paths."""
        from .plots import plot_ensemble_statistics

        return plot_ensemble_statistics(self, directory, names=names)


def ensemble_statistics(roll, dt: float, *, threshold: float = math.radians(20.0), confidence: float = 0.95,
                        k_sigma: float | None = None, discard: float = 0.0, method: str = "chi2",
                        ergodicity_k_sigma: float = 3.0, significance: float = 0.05,
                        relative_accuracy: float = 0.1, ends=None,
                        window_factor: float = DEFAULT_WINDOW_FACTOR) -> EnsembleStatistics:
    """Statistics of a roll ensemble.

    roll: 2-D array (realisation, time) or a list of 1-D records of their own lengths,
    rad, each starting at t = 0. ends: per record a :class:`RecordEnd` (event name and
    time, s) or an event name; None: every record completed. dt: sampling step, s.
    threshold: roll threshold, rad (default 20 deg). confidence or k_sigma: of the
    per-realisation variance intervals (method "chi2" or "normal"). discard: start-up
    transient removed from every record, s. ergodicity_k_sigma / significance: of the
    ergodicity check (3 sigma = the paper's six-sigma intervals; 5 %).
    relative_accuracy: target half-width of the ensemble estimates for the
    sample-size answer (0.1 = 10 %).

    Variance, ergodicity and distribution use every record at its own full length
    after the transient (records shorter than 8 samples after it are left out of them,
    listed in ``analysed``); exceedance and time to first exceedance are survival
    statistics over all records (:mod:`seasim.statistics.survival`).
    """
    dt = require_positive("dt", dt, "s")
    records = as_records("roll", roll, min_samples=1)
    if ends is None:
        ends = [RecordEnd("completed", (r.size - 1) * dt) for r in records]
    ends = [e if isinstance(e, RecordEnd) else RecordEnd(str(e), (r.size - 1) * dt) for e, r in zip(ends, records)]
    if len(ends) != len(records):
        raise StatisticsInputError("ends", f"{len(ends)} end events for {len(records)} records",
                                   "one end event per record", "Pass the ends read with the records.")
    discard = float(discard)
    if not math.isfinite(discard) or discard < 0.0:
        raise StatisticsInputError("discard", discard, "a transient length >= 0 in s",
                                   "Give the start-up time to drop, e.g. discard=300.")
    n0 = int(round(discard / dt))
    longest = max(r.size for r in records)
    if longest - n0 < 8:
        raise StatisticsInputError("discard", discard, f"less than the longest record, {longest * dt:g} s",
                                   "Discard a shorter transient or simulate longer.")
    kept = [np.ascontiguousarray(r[n0:]) for r in records]
    analysed = tuple(i for i, r in enumerate(kept) if r.size >= 8)
    if len(analysed) < 2:
        raise StatisticsInputError("roll", f"{len(analysed)} realisation(s) of >= 8 samples after the transient",
                                   "at least two realisations",
                                   "Ensemble statistics compare realisations; simulate two or more seeds "
                                   "(or discard a shorter transient).")
    x = [kept[i] for i in analysed]
    var = realisation_variance(x, dt, confidence=None if k_sigma is not None else confidence, k_sigma=k_sigma,
                               method=method, window_factor=window_factor)
    conf = var.confidence
    erg = ergodicity_of(var, k_sigma=ergodicity_k_sigma, significance=significance)
    exc = exceedance_statistics(kept, dt, threshold, confidence=conf, ends=ends)
    return EnsembleStatistics(
        records=tuple(kept), ends=tuple(ends), analysed=analysed, dt=dt, discard_s=n0 * dt, variance=var,
        ergodicity=erg, density=pooled_density(x), moments=moments(x), maxima=maxima_distribution(x),
        exceedance=exc, relative_accuracy=float(relative_accuracy), confidence=conf,
        realisations_for_variance=realisations_for_mean(var.variance, relative_accuracy, conf),
        realisations_for_time_fraction=realisations_for_mean(exc.time_fraction[list(analysed)], relative_accuracy,
                                                             conf),
        realisations_for_ever_exceeded=realisations_for_probability(exc.probability_ever_exceeded,
                                                                    relative_accuracy, conf),
    )
