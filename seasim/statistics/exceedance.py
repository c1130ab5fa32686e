"""Exceedance of a roll threshold: time fraction, ever-exceeded, up-crossings, first passage.

For a threshold a > 0 (20 deg = 0.349 rad is the paper's):

* time fraction with |x| > a, per realisation and pooled; the Gaussian
  reference is erfc(a / (sigma sqrt 2)) for a zero-mean process;
* whether a realisation ever exceeds |x| > a (a capsize counts), and the ensemble
  probability of that as a survival estimate over records of unequal length
  (:mod:`seasim.statistics.survival`: capsize = failure at its time, a completed
  record = censored at its end);
* up-crossings of +a (x[i] < a <= x[i+1]) per second, against Rice's formula
  nu+(a) = (1 / 2 pi) sqrt(m2 / m0) exp(-a^2 / (2 m0)) for a Gaussian process
  (m0 = variance, m2 = variance of the derivative);
* time to first exceedance of |x| > a from the start of the analysed record,
  censored at the record's end when never exceeded, with the Kaplan-Meier
  survival estimate P(no exceedance before t).

Every record is used at its own full length; a time fraction or rate is per second
that the record was observed.

Units: x and a in one unit (rad for roll), times in s, rates in 1/s.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy import special

from .errors import StatisticsInputError, as_records, require_positive
from .survival import end_kind, first_exceedance, kaplan_meier  # noqa: F401  (kaplan_meier: re-exported)


def rice_upcrossing_rate(level: float, m0: float, m2: float) -> float:
    """Rice's mean up-crossing rate of ``level`` by a zero-mean Gaussian process, 1/s.

    m0: variance (unit^2); m2: variance of the time derivative (unit^2/s^2).
    """
    m0 = require_positive("m0", m0, "unit^2 (the process variance)")
    m2 = require_positive("m2", m2, "unit^2/s^2 (the variance of the derivative)")
    return float(math.sqrt(m2 / m0) / (2.0 * math.pi) * math.exp(-0.5 * level**2 / m0))


def spectral_moments_from_series(roll, dt: float) -> tuple[float, float]:
    """(m0, m2) of the pooled ensemble: variance and variance of the central-difference derivative
    (records of any lengths)."""
    records = as_records("roll", roll)
    dt = require_positive("dt", dt, "s")
    mean = float(np.mean(np.concatenate(records)))
    n = sum(r.size for r in records)
    n2 = sum(r.size - 2 for r in records)
    m0 = sum(float(np.sum((r - mean) ** 2)) for r in records) / n
    m2 = sum(float(np.sum(((r[2:] - r[:-2]) / (2.0 * dt)) ** 2)) for r in records) / n2
    return m0, m2


def upcrossing_counts(roll, level: float) -> np.ndarray:
    """Per realisation, the number of up-crossings of ``level`` (x[i] < level <= x[i+1])."""
    return np.array([int(np.sum((r[:-1] < level) & (r[1:] >= level))) for r in as_records("roll", roll)])


@dataclass(frozen=True)
class ExceedanceStatistics:
    """Exceedance of |x| > threshold; per-realisation arrays have one entry each.

    threshold in the input unit (rad); times in s from the start of the analysed
    record; rates in 1/s. ``duration_s`` is the analysed duration D (the longest
    record); ``record_length_s`` each record's own analysed length. ``ever_exceeded``
    counts a capsize as an exceedance; ``first_exceedance_time_s`` is NaN where
    ``censored`` (never exceeded while observed); ``probability_ever_exceeded`` is the
    survival estimate 1 - S(D) (:mod:`seasim.statistics.survival`).
    """

    threshold: float
    duration_s: float
    record_length_s: np.ndarray
    end_event: tuple
    time_fraction: np.ndarray
    pooled_time_fraction: float
    gaussian_time_fraction: float
    ever_exceeded: np.ndarray
    probability_ever_exceeded: float
    probability_ever_exceeded_interval: tuple[float, float]
    probability_ever_exceeded_method: str
    upcrossing_rate: np.ndarray
    pooled_upcrossing_rate: float
    rice_upcrossing_rate: float
    first_exceedance_time_s: np.ndarray
    exceeded_by_end_event: np.ndarray
    censored: np.ndarray
    survival_time_s: np.ndarray
    survival: np.ndarray


def exceedance_statistics(roll, dt: float, threshold: float, *, confidence: float = 0.95,
                          ends=None) -> ExceedanceStatistics:
    """All exceedance measures of |x| > threshold for an ensemble sampled at dt (s).

    roll: 2-D array or a list of records of their own lengths. ends: per record its
    :class:`RecordEnd` (or just the event name) -- 'capsize' makes the record a failure
    at its end; None: every record completed.
    """
    records = as_records("roll", roll, min_samples=0)  # a record may end (capsize) within the transient
    dt = require_positive("dt", dt, "s")
    a = require_positive("threshold", threshold, "the unit of the roll (rad)")
    events = ["completed"] * len(records) if ends is None else [getattr(e, "event", e) for e in ends]
    if len(events) != len(records):
        raise StatisticsInputError("ends", f"{len(events)} end events for {len(records)} records",
                                   "one end event per record", "Pass the ends read with the records.")
    lengths = np.array([r.size * dt for r in records])
    observed_to = np.array([max(r.size - 1, 0) * dt for r in records])  # time of each record's last sample
    horizon = float(observed_to.max())
    if horizon <= 0:
        raise StatisticsInputError("roll", "records of at most 1 sample", "at least one record of 2 samples",
                                   "Discard a shorter transient.")
    over = [np.abs(r) > a for r in records]
    frac = np.array([o.mean() if o.size else np.nan for o in over])
    m0, m2 = spectral_moments_from_series([r for r in records if r.size >= 8], dt)
    seen = np.array([o.any() for o in over])
    first_t = np.array([np.argmax(o) * dt if o.any() else np.nan for o in over])
    failure = np.array([end_kind(e) == "failure" for e in events])
    fe = first_exceedance(first_t, observed_to, failure, horizon_s=horizon, confidence=confidence, tolerance_s=1.5 * dt)
    first_all = np.where(fe.observed, fe.time_s, np.nan)
    counts = np.array([int(np.sum((r[:-1] < a) & (r[1:] >= a))) for r in records])
    with np.errstate(invalid="ignore", divide="ignore"):
        rates = np.where(lengths > 0, counts / np.maximum(lengths, dt), np.nan)
    return ExceedanceStatistics(
        threshold=a, duration_s=horizon, record_length_s=lengths, end_event=tuple(events), time_fraction=frac,
        pooled_time_fraction=float(sum(int(o.sum()) for o in over) / sum(o.size for o in over)),
        gaussian_time_fraction=float(special.erfc(a / math.sqrt(2.0 * m0))),
        ever_exceeded=fe.observed, probability_ever_exceeded=fe.probability,
        probability_ever_exceeded_interval=fe.interval, probability_ever_exceeded_method=fe.interval_method,
        upcrossing_rate=rates, pooled_upcrossing_rate=float(counts.sum() / lengths.sum()),
        rice_upcrossing_rate=rice_upcrossing_rate(a, m0, m2),
        first_exceedance_time_s=first_all, exceeded_by_end_event=fe.from_end_event & ~seen,
        censored=fe.censored, survival_time_s=fe.survival_time_s, survival=fe.survival,
    )
