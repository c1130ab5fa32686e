"""Natural roll frequency and virtual roll inertia of a ship: I44 + A44(omega_n).

The undamped small-amplitude roll of a ship obeys (I44 + A44(omega)) phi'' + C44 phi = 0
with the restoring C44 = rho g V GM and the dry inertia I44 about G. The added inertia
A44 depends on the frequency, so the natural frequency is the root of

    omega_n = sqrt(C44 / (I44 + A44(omega_n))),

found here by fixed-point iteration omega_{k+1} = sqrt(C44 / (I44 + A44(omega_k))) from
omega_0 = sqrt(C44 / (I44 + A44_inf)), with A44(omega) interpolated linearly in the
radiation database's frequencies. The map is a contraction for ships: its slope is
|omega dA44/domega| / (2 (I44 + A44)), a few percent. This is the roll frequency the
time-domain model itself has (A_inf on the left-hand side plus the radiation memory give
A44(omega) at every omega), so every model that needs "the" roll period takes it from
here: the simulator's damping models (fraction of critical, Ikeda), Ikeda's method, the
hull-based criteria and the IMO second check (which also print the period their own
formula prescribes).

Without a database the added inertia is estimated as ``ADDED_INERTIA_ESTIMATE`` x I44
(0.17: the KVLCC2 roll-decay model tests give 0.17 from the measured and dry periods,
tests/data/kvlcc2-roll-decay; Capytaine gives 0.18 for the KCS design condition; the
usual range of full ship forms is 0.1-0.3, so the period is uncertain by about +-5 %).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from seasim.damping.errors import DampingInputError, require_non_negative, require_positive

__all__ = ["ADDED_INERTIA_ESTIMATE", "NaturalRoll", "natural_roll", "natural_roll_of_ship", "roll_added_inertia_curve"]

ADDED_INERTIA_ESTIMATE = 0.17
"""A44 / I44 used when no radiation database is at hand (see the module docstring)."""

G = 9.80665


@dataclass(frozen=True)
class NaturalRoll:
    """Undamped natural roll of a ship: frequency (rad/s), inertias (kg m^2), C44 (N m/rad).

    ``source`` says where A44 came from; ``iterations`` is the number of fixed-point steps
    (0 for a constant A44); ``extrapolated`` is True when omega_n lies outside the
    database's frequencies (A44 then held at the nearest end value).
    """

    omega: float
    dry_inertia: float
    added_inertia: float
    restoring: float
    source: str
    iterations: int = 0
    extrapolated: bool = False

    @property
    def period(self) -> float:
        """2 pi / omega_n, s."""
        return 2.0 * math.pi / self.omega

    @property
    def virtual_inertia(self) -> float:
        """I44 + A44(omega_n), kg m^2."""
        return self.dry_inertia + self.added_inertia

    @property
    def dry_period(self) -> float:
        """2 pi sqrt(I44 / C44), s: the period without added inertia."""
        return 2.0 * math.pi * math.sqrt(self.dry_inertia / self.restoring)

    def describe(self) -> str:
        """One line: the period, the frequency and where A44 came from."""
        return (f"T_n = {self.period:.4g} s (omega_n {self.omega:.4g} rad/s; I44 + A44, "
                f"A44/I44 = {self.added_inertia / self.dry_inertia:.3f} from {self.source})")

    def to_dict(self) -> dict:
        return {"natural_roll_period_s": self.period, "natural_roll_frequency_rad_s": self.omega,
                "dry_roll_inertia_kgm2": self.dry_inertia, "added_roll_inertia_kgm2": self.added_inertia,
                "virtual_roll_inertia_kgm2": self.virtual_inertia, "c44_Nm": self.restoring,
                "added_inertia_source": self.source, "iterations": self.iterations,
                "extrapolated": self.extrapolated}


def natural_roll(*, dry_inertia: float, restoring: float, omega=None, added_inertia=None,
                 added_inertia_inf: float | None = None, source: str = "",
                 tolerance: float = 1e-12, max_iterations: int = 200) -> NaturalRoll:
    """Natural roll frequency omega_n = sqrt(C44 / (I44 + A44(omega_n))).

    dry_inertia I44 (kg m^2, about G), restoring C44 = rho g V GM (N m/rad). A44 is
    either a curve (``omega`` rad/s increasing, ``added_inertia`` kg m^2 at those
    frequencies; ``added_inertia_inf`` the start, default the last value), iterated to a
    relative change below ``tolerance``; or a number ``added_inertia`` (kg m^2, constant);
    or None: the estimate ``ADDED_INERTIA_ESTIMATE`` x I44.
    """
    i44 = require_positive("dry_inertia", dry_inertia, "kg m^2 (I44 about G)")
    c44 = require_positive("restoring", restoring, "N m/rad (C44 = rho g V GM; GM must be > 0)")
    if added_inertia is None:
        a44 = ADDED_INERTIA_ESTIMATE * i44
        return NaturalRoll(math.sqrt(c44 / (i44 + a44)), i44, a44, c44,
                           source or f"the estimate A44 = {ADDED_INERTIA_ESTIMATE:g} I44 (no radiation database)")
    if omega is None:
        a44 = require_non_negative("added_inertia", added_inertia, "kg m^2")
        return NaturalRoll(math.sqrt(c44 / (i44 + a44)), i44, a44, c44, source or "a given A44")
    w = np.asarray(omega, dtype=float)
    a = np.asarray(added_inertia, dtype=float)
    if w.ndim != 1 or w.shape != a.shape or w.size < 2 or np.any(np.diff(w) <= 0) or not np.all(np.isfinite(a)):
        raise DampingInputError("omega/added_inertia", (w.shape, a.shape),
                                "two 1-D arrays of the same length >= 2, omega strictly increasing",
                                "Pass the database's omega and A44(omega).")
    start = float(a[-1]) if added_inertia_inf is None else float(added_inertia_inf)
    x = math.sqrt(c44 / (i44 + max(start, 0.0)))
    for k in range(1, max_iterations + 1):
        x_new = math.sqrt(c44 / (i44 + float(np.interp(x, w, a))))
        if abs(x_new - x) <= tolerance * x_new:
            x = x_new
            break
        x = x_new
    else:
        raise DampingInputError("added_inertia", "A44(omega)", "a curve for which the roll frequency converges",
                                f"The fixed-point iteration did not settle in {max_iterations} steps; "
                                "check the database's A44.")
    outside = not (w[0] <= x <= w[-1])
    return NaturalRoll(x, i44, float(np.interp(x, w, a)), c44, source or "A44(omega) of a radiation database",
                       iterations=k, extrapolated=outside)


def roll_added_inertia_curve(ds) -> tuple[np.ndarray, np.ndarray, float]:
    """(omega rad/s, A44(omega) kg m^2, A44_inf kg m^2) of a seasim radiation database
    (a Dataset of :mod:`seasim.radiation.database` or a path to one)."""
    if not hasattr(ds, "data_vars"):
        from seasim.radiation.database import read_database

        ds = read_database(ds)
    return (np.asarray(ds.omega.values, float), np.asarray(ds["added_mass"].values[:, 3, 3], float),
            float(ds["added_mass_inf"].values[3, 3]))


def natural_roll_of_ship(ship, database=None, *, gravity: float = G) -> NaturalRoll:
    """:func:`natural_roll` of a :class:`seasim.ship.ShipCondition` (I44 = m kxx^2,
    C44 = rho g V GM).

    database: a radiation database (Dataset or path) computed about this ship's G;
    None: the ship's own database if one is shipped or cached (never computed here);
    False: the estimate without a database.
    """
    i44 = ship.mass * ship.kxx**2
    c44 = ship.rho * gravity * ship.volume * ship.gm
    if database is None:
        from seasim.radiation.database import cached_ship_database

        database = cached_ship_database(ship)
    if database is None or database is False:
        return natural_roll(dry_inertia=i44, restoring=c44)
    w, a, a_inf = roll_added_inertia_curve(database)
    label = getattr(database, "attrs", {}).get("hull", "") if hasattr(database, "attrs") else str(database)
    return natural_roll(dry_inertia=i44, restoring=c44, omega=w, added_inertia=a, added_inertia_inf=a_inf,
                        source=f"A44(omega) of the Capytaine database{(' ' + label) if label else ''}")
