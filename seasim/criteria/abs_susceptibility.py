"""ABS (2004) parametric-roll susceptibility criteria for one loading condition.

The first check puts the ship in head (or following) seas with wave length
lambda = L at the speed of eqs 36-38; if the ship cannot reach the resonance
speed, a second check follows at the service speed and the wave length that
makes omega_e = 2 omega_m (eqs 39-42). Each check applies the frequency
condition (eq 25) and the damping-threshold condition (criteria.md section 4).
The design wave height (Table 14) comes from :func:`spectra.design_wave_height`.

GM values are INPUTS: either fixed ``gm_min``/``gm_max`` for lambda = L, or a
callable ``gm_range(wave_length, wave_height) -> (GM_min, GM_max)`` (m, m -> m, m)
from a hull-based stability-in-waves computation, called for each check.
"""

from __future__ import annotations

import dataclasses
import math
from typing import Callable

import spectra

from .errors import CriteriaInputError, require_finite, require_positive
from .mathieu import DEFAULT_DAMPING_RATIO, GRAVITY, mathieu_parameters
from .speed_choice import SpeedChoice, choose_check_speed, resonant_wave_length
from .susceptibility_check import SusceptibilityCheck, evaluate_check

GmRange = Callable[[float, float], tuple[float, float]]


@dataclasses.dataclass(frozen=True)
class AbsVerdict:
    """Verdict of the ABS susceptibility criteria with every check and its reasons.

    ``susceptible`` is True if any check satisfies both conditions.
    """

    susceptible: bool
    checks: tuple[SusceptibilityCheck, ...]
    speed_choice: SpeedChoice
    threshold_method: str
    mean_gm: str
    reasons: tuple[str, ...]

    def to_dict(self) -> dict:
        """JSON-ready dictionary (SI units; speeds also in knots under ``*_kn``)."""
        from .report import KNOT
        sc = self.speed_choice.to_dict()
        for key in ("resonance_speed", "service_speed", "check_speed"):
            sc[key + "_kn"] = sc[key] / KNOT
        return {"criterion": "ABS 2004 parametric roll susceptibility",
                "susceptible": self.susceptible, "threshold_method": self.threshold_method,
                "mean_gm": self.mean_gm, "speed_choice": sc,
                "checks": [c.to_dict() for c in self.checks], "reasons": list(self.reasons)}

    def report(self) -> str:
        """Text report listing every intermediate number (see :mod:`seasim.criteria.report`)."""
        from .report import format_abs_report
        return format_abs_report(self)


def _gm_pair(gm_range, gm_min, gm_max, wave_length, wave_height, field_hint):
    if gm_range is not None:
        out = gm_range(wave_length, wave_height)
        try:
            lo, hi = (float(v) for v in out)
        except (TypeError, ValueError):
            raise CriteriaInputError("gm_range", out, "a pair (GM_min, GM_max) in m",
                                     "gm_range(wave_length, wave_height) must return two numbers.") from None
        return lo, hi, f"gm_range({wave_length:.1f} m, {wave_height:.2f} m)"
    if gm_min is None or gm_max is None:
        raise CriteriaInputError(field_hint, (gm_min, gm_max), "GM_min and GM_max in m, or a gm_range callable",
                                 "Give gm_min and gm_max from a stability-in-waves calculation, or gm_range.")
    return float(gm_min), float(gm_max), "given"


def check_abs_susceptibility(*, gm_calm: float, ship_length: float, service_speed: float,
                             beam: float | None = None, gm_min: float | None = None,
                             gm_max: float | None = None, gm_range: GmRange | None = None,
                             gm_min_second: float | None = None, gm_max_second: float | None = None,
                             wave_height: float | None = None, freeboard: float | None = None,
                             damping_ratio: float = DEFAULT_DAMPING_RATIO, mean_gm: str = "waves",
                             roll_period: float | None = None, roll_gyradius: float | None = None,
                             roll_inertia: float | None = None, displacement_mass: float | None = None,
                             threshold_method: str = "exact", gravity: float = GRAVITY) -> AbsVerdict:
    """ABS susceptibility of one loading condition. SI units throughout.

    ``gm_calm``, ``gm_min``, ``gm_max`` in m (GM_min/GM_max on the wave lambda = L);
    ``ship_length`` L and ``beam`` B in m; ``service_speed`` V_S in m/s;
    ``wave_height`` (m) overrides the design height of the first check;
    ``freeboard`` (m) caps the design heights; ``damping_ratio`` zeta;
    ``roll_period`` (s) / ``roll_gyradius`` (m) / ``roll_inertia`` (kg m^2, with
    ``displacement_mass`` in kg) replace eq 26. For the second check the GM
    range comes from ``gm_range``, else ``gm_min_second``/``gm_max_second``, else
    the first check's values (said in the reasons).
    ``threshold_method``: "exact" (Floquet, default), "closed_form" or "hayashi".
    """
    L = require_positive("ship_length", ship_length, "m")
    g = require_positive("gravity", gravity, "m/s^2")
    if gm_range is not None and not callable(gm_range):
        raise CriteriaInputError("gm_range", gm_range, "a callable (wave_length, wave_height) -> (GM_min, GM_max)",
                                 "Pass a function, or give gm_min and gm_max instead.")
    common = dict(gm_calm=gm_calm, beam=beam, damping_ratio=damping_ratio, mean_gm=mean_gm,
                  roll_period=roll_period, roll_gyradius=roll_gyradius, roll_inertia=roll_inertia,
                  displacement_mass=displacement_mass, gravity=g)

    # First check: lambda = L.
    if wave_height is None:
        h1 = float(spectra.design_wave_height(L, freeboard=freeboard))
        h1_src = "design wave height (Table 14)" + (f", freeboard {freeboard} m" if freeboard is not None else "")
    else:
        h1 = require_positive("wave_height", wave_height, "m")
        h1_src = "given"
    lo1, hi1, gm_src1 = _gm_pair(gm_range, gm_min, gm_max, L, h1, "gm_min, gm_max")
    # omega_m decides the speed: reduce once at zero speed to get it (it does not depend on speed).
    probe = mathieu_parameters(gm_min=lo1, gm_max=hi1, wave_length=L, speed=0.0, heading=math.pi, **common)
    choice = choose_check_speed(probe.omega_m, L, require_finite("service_speed", service_speed), g)
    m1 = mathieu_parameters(gm_min=lo1, gm_max=hi1, wave_length=L, speed=choice.check_speed,
                            heading=choice.heading, **common)
    first = evaluate_check(m1, label="first check: wave length = ship length", wave_height=h1,
                           wave_height_source=h1_src, gm_source=gm_src1, speed_rule=choice.rule,
                           threshold_method=threshold_method)
    checks = [first]
    reasons = [f"{first.label}: " + "; ".join(first.reasons)]

    if choice.second_check:
        lam2 = resonant_wave_length(probe.omega_m, choice.service_speed, g)
        try:
            h2 = float(spectra.design_wave_height(lam2, freeboard=freeboard))
            h2_src = "design wave height (Table 14)"
        except ValueError as exc:
            if gm_range is not None:  # the hull needs a height: say why there is none
                raise CriteriaInputError("ship_length, service_speed", (L, service_speed),
                                         "a second-check wave length inside Table 14 (50-450 m)",
                                         f"The resonant wave length {lam2:.1f} m has no design height ({exc}).") from exc
            h2, h2_src = None, f"none: {lam2:.1f} m is outside Table 14 (50-450 m); not needed for given GM values"
        if gm_range is not None:
            lo2, hi2, gm_src2 = _gm_pair(gm_range, None, None, lam2, h2, "gm_range")
        elif gm_min_second is not None and gm_max_second is not None:
            lo2, hi2, gm_src2 = float(gm_min_second), float(gm_max_second), "given for the second check"
        else:
            lo2, hi2 = lo1, hi1
            gm_src2 = ("ASSUMED equal to the first check's GM_min/GM_max (no hull, no gm_range): "
                       "give GM_min/GM_max on this wave (seasim criteria --gm-min-second/--gm-max-second; "
                       "library: gm_min_second/gm_max_second or gm_range)")
        m2 = mathieu_parameters(gm_min=lo2, gm_max=hi2, wave_length=lam2, speed=choice.service_speed,
                                heading=math.pi, **common)
        second = evaluate_check(m2, label="second check: resonant wave length at service speed (eqs 39-42)",
                                wave_height=h2, wave_height_source=h2_src, gm_source=gm_src2,
                                speed_rule="eqs 39-42: omega_e = 2 omega_m at V_S, head seas",
                                threshold_method=threshold_method)
        checks.append(second)
        reasons.append(f"{second.label}: " + "; ".join(second.reasons))
    susceptible = any(c.susceptible for c in checks)
    reasons.insert(0, ("SUSCEPTIBLE to parametric roll: " if susceptible else "NOT susceptible: ")
                   + ", ".join(f"{c.label.split(':')[0]} {'satisfies' if c.susceptible else 'fails'} the criteria"
                               for c in checks)
                   + f" (damping threshold: {threshold_method}; omega_m from GM {'in waves' if mean_gm == 'waves' else 'in calm water'})")
    return AbsVerdict(susceptible=susceptible, checks=tuple(checks), speed_choice=choice,
                      threshold_method=threshold_method, mean_gm=mean_gm, reasons=tuple(reasons))
