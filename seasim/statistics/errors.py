"""Input errors and input checks of the statistics layer.

Every bad input is reported as a :class:`StatisticsInputError` (a ``ValueError``)
whose message names the field, the value received, what was expected and how to
fix it. Never ``assert`` on user input.
"""

from __future__ import annotations

import math
from typing import Sequence

import numpy as np

from seasim.errors import InputError


class StatisticsInputError(InputError):
    """An input of the statistics layer is missing, out of range or inconsistent."""


def require_positive(field: str, value: object, unit: str) -> float:
    """Return ``value`` as a finite float > 0, or raise naming the field and unit."""
    try:
        x = float(value)  # type: ignore[arg-type]
    except (TypeError, ValueError):
        raise StatisticsInputError(field, value, f"a number > 0 in {unit}",
                                   f"Give {field} in {unit}.") from None
    if not math.isfinite(x) or x <= 0.0:
        raise StatisticsInputError(field, value, f"a finite number > 0 in {unit}",
                                   f"Give {field} in {unit}, greater than zero.")
    return x


def require_probability(field: str, value: object) -> float:
    """Return ``value`` as a float strictly between 0 and 1, or raise."""
    try:
        p = float(value)  # type: ignore[arg-type]
    except (TypeError, ValueError):
        raise StatisticsInputError(field, value, "a probability in (0, 1)",
                                   "Give e.g. 0.95 for a 95 % interval.") from None
    if not (0.0 < p < 1.0):
        raise StatisticsInputError(field, value, "a probability strictly between 0 and 1",
                                   "Give e.g. 0.95 for a 95 % interval (not 95).")
    return p


def as_time_series(field: str, x: object, min_samples: int = 8) -> np.ndarray:
    """One time series as a contiguous 1-D float64 array of finite values."""
    a = np.ascontiguousarray(np.asarray(x, dtype=float))
    if a.ndim != 1:
        raise StatisticsInputError(field, f"array of shape {a.shape}", "a 1-D time series",
                                   "Pass one realisation at a time, or use the ensemble functions.")
    if a.size < min_samples:
        raise StatisticsInputError(field, f"{a.size} samples", f"at least {min_samples} samples",
                                   "Simulate longer or reduce the discarded transient.")
    if not np.all(np.isfinite(a)):
        raise StatisticsInputError(field, f"{int(np.sum(~np.isfinite(a)))} non-finite samples",
                                   "finite values only", "Remove NaN/inf (a capsized run?) before the statistics.")
    return a


def as_ensemble(field: str, x: object, min_samples: int = 8) -> np.ndarray:
    """An ensemble as a contiguous 2-D float64 array (realisation, time).

    Accepts a 2-D array or a sequence of equal-length 1-D arrays. Realisations of
    unequal length are refused here: the functions that take records of their own
    lengths use :func:`as_records` (cutting a capsized record's companions to its
    length would throw away the exceedances after it).
    """
    if isinstance(x, np.ndarray):
        a = np.asarray(x, dtype=float)
    else:
        seq: Sequence = list(x)  # type: ignore[arg-type]
        if len(seq) == 0:
            raise StatisticsInputError(field, "an empty list", "at least one realisation",
                                       "Pass a list of roll time series, one per realisation.")
        lengths = sorted({np.asarray(r).shape for r in seq})
        if len(lengths) != 1:
            raise StatisticsInputError(field, f"realisations of shapes {lengths[:4]}",
                                       "realisations of one common length",
                                       "Pass records of unequal length (e.g. capsized runs) to ensemble_statistics, "
                                       "which keeps each at its own length.")
        a = np.asarray(np.stack([np.asarray(r, dtype=float) for r in seq]), dtype=float)
    if a.ndim == 1:
        a = a[None, :]
    if a.ndim != 2:
        raise StatisticsInputError(field, f"array of shape {a.shape}", "a 2-D array (realisation, time)",
                                   "Stack the realisations along the first axis.")
    if a.shape[1] < min_samples:
        raise StatisticsInputError(field, f"{a.shape[1]} samples per realisation",
                                   f"at least {min_samples} samples",
                                   "Simulate longer or reduce the discarded transient.")
    bad = ~np.isfinite(a)
    if bad.any():
        rows = np.unique(np.nonzero(bad)[0])[:5].tolist()
        raise StatisticsInputError(field, f"non-finite samples in realisations {rows}",
                                   "finite values only",
                                   "Remove NaN/inf (a capsized run?) before the statistics.")
    return np.ascontiguousarray(a)


def as_records(field: str, x: object, min_samples: int = 8) -> list[np.ndarray]:
    """An ensemble as a list of 1-D float64 records, each of its own length.

    Accepts a 2-D array (realisation, time) or a sequence of 1-D arrays of any
    lengths (a capsized realisation's record is shorter: it is kept whole, never
    cut to a common length).
    """
    if isinstance(x, np.ndarray) and x.ndim == 2:
        return [np.ascontiguousarray(r) for r in as_ensemble(field, x, min_samples)]
    if isinstance(x, np.ndarray) and x.ndim == 1 and x.dtype != object:
        return [as_time_series(field, x, min_samples)]
    seq = list(x)  # type: ignore[arg-type]
    if len(seq) == 0:
        raise StatisticsInputError(field, "an empty list", "at least one realisation",
                                   "Pass a list of roll time series, one per realisation.")
    return [as_time_series(f"{field}[{i}]", r, min_samples) for i, r in enumerate(seq)]
