"""How each realisation ended, and the time to first exceedance as a survival statistic.

A realisation of an ensemble ends in one of three ways, and each says something
different about the time T_a at which |roll| first exceeds a threshold a:

* **completed**: the record ran to its end. If |roll| never exceeded a, T_a is
  *censored* at the record's end (it did not happen within the record);
* **failure** (``capsize``): the ship capsized at the event time. A capsized ship has
  rolled past every angle below the capsize angle and then over, so T_a is observed,
  at the first in-record exceedance or at the capsize time at the latest. This holds
  for any threshold (the ship does not come back);
* **other end** (``pitch_limit`` or any other event a physical run may stop on): the
  record is valid up to its end, nothing is known after it: censored at its end.

Runs that ended in a numerical failure (``numerical_divergence``, ``non_finite_state``,
``interrupted``) carry no valid physics: they are not analysed, and the ensemble runner
retries them on resume (:data:`ERROR_EVENTS`).

With censoring, the fraction of realisations that exceeded a is biased low (a short,
capsized record has less time to show an exceedance than a long one, and cutting every
record to the shortest throws failures away). The Kaplan-Meier estimate S(t) =
P(no exceedance before t) uses every record for as long as it is observed;
P(ever exceeded within the analysed duration D) = 1 - S(D).

Interval of P(ever exceeded): where every realisation is either a failure or observed
to the full duration D (no censoring before D), the Kaplan-Meier estimate is exactly
the binomial fraction k/n and the interval is the exact Clopper-Pearson interval
(``scipy.stats.binomtest``); otherwise it is Greenwood's interval of S(D) on the
log(-log) scale (``scipy.stats.ecdf``), which stays inside [0, 1].

Times in s from the start of the analysed record (after any discarded transient).
"""

from __future__ import annotations

import math
import warnings
from dataclasses import dataclass

import numpy as np
from scipy import stats

from .errors import StatisticsInputError

COMPLETED = "completed"
FAILURE_EVENTS = frozenset({"capsize"})
ERROR_EVENTS = frozenset({"numerical_divergence", "non_finite_state", "interrupted"})


def end_kind(event: str) -> str:
    """'completed', 'failure' (a capsize), 'error' (a numerical failure: not analysed) or 'other'."""
    if event == COMPLETED:
        return "completed"
    if event in FAILURE_EVENTS:
        return "failure"
    if event in ERROR_EVENTS:
        return "error"
    return "other"


@dataclass(frozen=True)
class RecordEnd:
    """How one realisation's record ended: ``event`` name and ``time_s`` (its end, s, on the
    record's own time axis)."""

    event: str
    time_s: float

    @property
    def kind(self) -> str:
        return end_kind(self.event)


def kaplan_meier(times, observed) -> tuple[np.ndarray, np.ndarray]:
    """Kaplan-Meier survival S(t) at the distinct observed event times.

    times: event or censoring time per subject (s); observed: True for an event,
    False for censored. Returns (event_times, survival just after each), a step
    function starting from S = 1 at t = 0 (``scipy.stats.ecdf`` of right-censored data).
    """
    t = np.asarray(times, dtype=float)
    e = np.asarray(observed, dtype=bool)
    if t.shape != e.shape or t.ndim != 1:
        raise StatisticsInputError("times / observed", (t.shape, e.shape), "two 1-D arrays of one length",
                                   "Give one time and one event flag per realisation.")
    ev = np.unique(t[e])
    if ev.size == 0:
        return ev, np.empty(0)
    res = stats.ecdf(stats.CensoredData(uncensored=t[e], right=t[~e]))
    return ev, np.asarray(res.sf.evaluate(ev), dtype=float)


@dataclass(frozen=True)
class FirstExceedance:
    """Time to first exceedance per realisation and the ensemble's survival estimate.

    ``time_s``: first-exceedance time where ``observed``, else the censoring time (s);
    ``from_end_event``: observed only through the end event (a capsize without an
    in-record exceedance); ``horizon_s``: the analysed duration D;
    ``probability``: P(ever exceeded within D) = 1 - S(D), with ``interval`` of
    ``confidence`` by ``interval_method``.
    """

    time_s: np.ndarray
    observed: np.ndarray
    from_end_event: np.ndarray
    horizon_s: float
    survival_time_s: np.ndarray
    survival: np.ndarray
    probability: float
    interval: tuple[float, float]
    interval_method: str
    confidence: float

    @property
    def censored(self) -> np.ndarray:
        return ~self.observed


def first_exceedance(first_in_record_s, observed_to_s, ends_failure, *, horizon_s: float,
                     confidence: float, tolerance_s: float) -> FirstExceedance:
    """Survival of the time to first exceedance.

    first_in_record_s: per realisation, the first in-record exceedance time (NaN: none);
    observed_to_s: the time of each record's last sample (s); ends_failure: True where
    the record ended in a failure (capsize) there; horizon_s: D; tolerance_s: a
    censoring time within this of D counts as observed to D (about one sample).
    """
    first = np.asarray(first_in_record_s, dtype=float)
    length = np.asarray(observed_to_s, dtype=float)
    fail = np.asarray(ends_failure, dtype=bool)
    seen = np.isfinite(first)
    observed = seen | fail
    from_end = fail & ~seen
    t = np.where(seen, first, np.minimum(length, horizon_s))
    n, k = t.size, int(observed.sum())
    early_censoring = bool(np.any(~observed & (t < horizon_s - tolerance_s)))
    ev, surv = kaplan_meier(t, observed)
    if not early_censoring:
        p = k / n
        ci = stats.binomtest(k, n).proportion_ci(confidence_level=confidence, method="exact")
        interval, method = (float(ci.low), float(ci.high)), "Clopper-Pearson exact (no censoring before D)"
    else:
        res = stats.ecdf(stats.CensoredData(uncensored=t[observed], right=t[~observed]))
        s_d = float(res.sf.evaluate(horizon_s))
        p = 1.0 - s_d
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", RuntimeWarning)  # undefined where S = 0 or 1: handled below
            ci = res.sf.confidence_interval(confidence_level=confidence, method="log-log")
            lo, hi = float(ci.low.evaluate(horizon_s)), float(ci.high.evaluate(horizon_s))
        if not (math.isfinite(lo) and math.isfinite(hi)):  # S(D) = 0 or 1: the log-log form is undefined
            ci = stats.binomtest(k, n).proportion_ci(confidence_level=confidence, method="exact")
            interval = (float(ci.low), float(ci.high))
            method = "Clopper-Pearson exact of the observed fraction (Greenwood undefined at S = 0 or 1)"
        else:
            interval, method = (1.0 - hi, 1.0 - lo), "Kaplan-Meier, Greenwood log(-log) interval"
    return FirstExceedance(t, observed, from_end, float(horizon_s), ev, surv, float(p), interval, method,
                           float(confidence))
