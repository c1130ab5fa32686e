"""Errors of the rare-event rate methods: bad input, and data that cannot carry an estimate.

:class:`RiskInputError` is a bad argument (field, value, expected, fix). The two data
errors say that an estimate would not be trustworthy and give no number instead:
:class:`TooFewEventsError` (too few upcrossings, peaks or restarts for the fit or the
interval) and :class:`TailNotParetoError` (no candidate threshold at which the
generalized Pareto tail passes its goodness-of-fit test). Both are ``ValueError``
subclasses through :class:`seasim.errors.InputError`, so a caller catching bad input
catches them too; their ``fix`` says what data to add.
"""

from __future__ import annotations

import math

from seasim.errors import InputError


class RiskInputError(InputError):
    """A bad argument of a rate method: field, received, expected, fix."""


class TooFewEventsError(RiskInputError):
    """Too few upcrossings / peaks / restarts for the estimate to rest on."""


class TailNotParetoError(RiskInputError):
    """No threshold at which the excesses are consistent with a generalized Pareto tail."""


def require_positive(field: str, value, unit: str) -> float:
    """A finite float > 0, else :class:`RiskInputError`."""
    try:
        v = float(value)
    except (TypeError, ValueError):
        raise RiskInputError(field, value, f"a number > 0 in {unit}", f"Give {field} in {unit}.") from None
    if not (math.isfinite(v) and v > 0.0):
        raise RiskInputError(field, value, f"a finite number > 0 in {unit}", f"Give {field} in {unit}.")
    return v


def require_confidence(value) -> float:
    """A confidence level in (0, 1)."""
    try:
        c = float(value)
    except (TypeError, ValueError):
        c = math.nan
    if not (0.0 < c < 1.0):
        raise RiskInputError("confidence", value, "a level in (0, 1)", "Use 0.95 for a 95 % interval.")
    return c
