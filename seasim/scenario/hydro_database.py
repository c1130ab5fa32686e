"""The ship's own hydrodynamic database (``database = "library"``): found, or to be computed.

    plan = database_plan(ship)       # where it is, or how long a Capytaine solve will take
    print(plan.message())
    ds = library_database(ship)      # read it, or compute it (saying so first) and cache it

A database is the ship's when its cache key matches: the mesh (so the hull and its
resolution), the mean pose (draft, trim), G, the frequencies, the headings, rho and g
(:func:`seasim.radiation.database.cache_key`). The files shipped in ``seasim/data/bem/``
are the library hulls' first loading conditions on their 3k and 1k meshes; any other hull,
loading, resolution or G is computed once by Capytaine and kept in the user cache. The
time of a solve is estimated from the shipped solves' own recorded wall times, scaled by
the number of frequencies and the square of the number of panels (the cost of filling
the influence matrices; the dense solves grow faster, so a much finer mesh takes longer
than the estimate).
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import h5py
import numpy as np

from seasim.radiation import database as db
from seasim.radiation.bem import G, MeanPose, mesh_hash, wetted_surface


@dataclass(frozen=True)
class DatabasePlan:
    """Where the ship's database is (``found``), or where it will be saved after a solve."""

    found: Path | None
    cache_path: Path
    n_panels: int                # wetted panels of the mesh at the mean pose
    estimate_s: float | None     # estimated Capytaine wall time (None: no shipped timing to scale)
    description: str             # hull, resolution, loading

    @property
    def must_compute(self) -> bool:
        return self.found is None

    def message(self) -> str:
        if self.found is not None:
            where = "shipped with seasim" if self.found.parent == db.shipped_dir() else "cached"
            return f"hydrodynamic database of {self.description}: {where}, {self.found}"
        eta = (f"about {_duration(self.estimate_s)} (estimated from the shipped solves; longer on a busy machine)"
               if self.estimate_s is not None else "several minutes")
        return (f"no hydrodynamic database of {self.description} is shipped or cached: Capytaine will solve "
                f"{self.n_panels} wetted panels x {db.DEFAULT_N_OMEGA} frequencies x {db.DEFAULT_HEADINGS.size} "
                f"headings before the run, {eta}, once: the result is saved to {self.cache_path} and reused "
                "(seasim bem computes it ahead)")


def _duration(seconds: float) -> str:
    return f"{seconds:.0f} s" if seconds < 90 else f"{seconds / 60:.0f} min"


def solve_rate() -> tuple[float, float] | None:
    """(the largest wall time per frequency and squared panel count, the largest ratio of lid
    to wetted panels) among the shipped solves; None when none records its time."""
    rates = []
    for p in sorted(db.shipped_dir().glob("*.h5")):
        with h5py.File(p, "r") as f:
            a = f.attrs
            if "solve_wall_time_s" not in a or "n_panels_wetted" not in a:
                continue
            n = float(a["n_panels_wetted"]) + float(a.get("n_panels_lid", 0))
            n_omega = f["simulation_parameters/w"].shape[0]
            lid_fraction = float(a.get("n_panels_lid", 0)) / float(a["n_panels_wetted"])
            rates.append((float(a["solve_wall_time_s"]) / (n_omega * n * n), lid_fraction))
    if not rates:
        return None
    return max(r for r, _ in rates), max(f for _, f in rates)


def database_plan(ship) -> DatabasePlan:
    """Find the database of ``ship`` (a ShipCondition), or say what computing it will take."""
    pose, cog, omegas = db.ship_key_inputs(ship)
    key = db.cache_key(mesh_hash(ship.mesh), pose, cog, omegas, db.DEFAULT_HEADINGS, float(ship.rho), G)
    loading = ship.loading_name or "scenario"
    description = (f"{ship.hull.name} {ship.hull.resolution} '{loading}' (draft {ship.draft:.2f} m, "
                   f"KG {ship.kg:.3f} m, LCG {ship.lcg:.3f} m)")
    found = db.find_cached(key)
    n_panels = int(wetted_surface(ship.mesh, pose).faces.shape[0]) if found is None else 0
    estimate = None
    if found is None:
        rate = solve_rate()
        if rate is not None:
            per, lid_fraction = rate
            n = n_panels * (1.0 + lid_fraction)
            estimate = per * db.DEFAULT_N_OMEGA * n * n
    cache_path = db.cache_dirs()[1] / f"{ship.hull.name}-{ship.hull.resolution}-{loading}-{key[:12]}.h5"
    return DatabasePlan(found=found, cache_path=cache_path, n_panels=n_panels, estimate_s=estimate,
                        description=description)


def library_database(ship, *, progress: bool = True, say=print):
    """The ship's database as a Dataset: read when found, else computed (``say`` tells first)."""
    plan = database_plan(ship)
    if plan.must_compute:
        say(plan.message())
    ds = db.ship_radiation_database(ship, progress=progress)
    return ds


def ensure_library_databases(scenarios, *, progress: bool = True, say=None) -> list[DatabasePlan]:
    """Compute (once each) the missing ``database = "library"`` files of ``scenarios``, before
    parallel workers start: each worker then finds the file instead of solving it again."""
    import sys

    from seasim.scenario import tables
    from seasim.ship import ship_from_spec

    say = say or (lambda text: print(text, file=sys.stderr, flush=True))
    plans, seen = [], set()
    for scenario in scenarios:
        if not any(scenario.force_settings.get(n, {}).get("database") == "library" for n in tables.DATABASE_FORCES):
            continue
        ship = ship_from_spec(scenario.ship, source=scenario.source)
        plan = database_plan(ship)
        if plan.cache_path in seen:
            continue
        seen.add(plan.cache_path)
        if plan.must_compute:
            library_database(ship, progress=progress, say=say)
        plans.append(plan)
    return plans


__all__ = ["DatabasePlan", "database_plan", "ensure_library_databases", "library_database"]
