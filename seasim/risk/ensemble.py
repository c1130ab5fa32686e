"""Running the brute-force ensemble of the 1-DOF model: chunks of realisations on
local worker processes or a Dask cluster (the ensemble runner's backends), counts
written to HDF5 as each chunk ends, a rerun adding only the missing realisations.

:func:`brute_force_rates` turns the stored counts into rates (:mod:`seasim.risk.brute`).
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np

from seasim.statistics.survival import first_exceedance
from seasim.risk.brute import PoissonRate, count_record, dispersion_index, poisson_rate
from seasim.risk.errors import RiskInputError
from seasim.risk.roll_model import RollModel, simulate_record
from seasim.risk.store import CaseStore

__all__ = ["run_brute_force", "BruteForce", "brute_force_rates", "count_chunk"]


def count_chunk(arg) -> tuple[int, dict]:
    """Worker task: (model dict, first, last + 1, angles) -> (first, rows)."""
    model_dict, start, stop, angles = arg
    model = RollModel(**model_dict)
    angles = np.asarray(angles, dtype=float)
    rows = {"exposure_s": [], "capsized": [], "capsized_in_transient": [], "max_roll_rad": [],
            "roll_upcrossings": [], "envelope_upcrossings": []}
    for r in range(start, stop):
        rec = simulate_record(model, r)
        c = count_record(rec, angles)
        rows["exposure_s"].append(c.exposure_s)
        rows["capsized"].append(c.capsized)
        rows["capsized_in_transient"].append(rec.capsize_s < 0.0)
        rows["max_roll_rad"].append(c.max_roll)
        rows["roll_upcrossings"].append(c.roll_upcrossings)
        rows["envelope_upcrossings"].append(c.envelope_upcrossings)
    return start, {k: np.asarray(v) for k, v in rows.items()}


def run_brute_force(model: RollModel, angles, n_realisations: int, output, *, workers: int | None = None,
                    scheduler: str | None = None, chunk: int = 200, progress=None) -> CaseStore:
    """Simulate realisations 0 .. n_realisations - 1 of ``model`` not yet in ``output``."""
    angles = np.asarray(angles, dtype=float)
    if angles.ndim != 1 or angles.size == 0 or np.any(angles <= 0) or np.any(np.diff(angles) <= 0):
        raise RiskInputError("angles", angles.tolist(), "increasing angles > 0 rad", "Give e.g. 10-40 deg.")
    n = int(n_realisations)
    if n < 1:
        raise RiskInputError("hours", n_realisations, "at least one realisation", "Give --hours >= the record length.")
    store = CaseStore(output, model.to_dict(), angles)
    done = store.done_mask()
    todo = [r for r in range(n) if r >= done.size or not done[r]]
    blocks = []
    for r in todo:
        if blocks and blocks[-1][1] == r and blocks[-1][1] - blocks[-1][0] < chunk:
            blocks[-1][1] = r + 1
        else:
            blocks.append([r, r + 1])
    tasks = [(model.to_dict(), a, b, angles.tolist()) for a, b in blocks]
    if not tasks:
        return store
    if scheduler is None and (workers is None or workers <= 1):
        for t in tasks:
            start, rows = count_chunk(t)
            store.write(start, rows)
            if progress:
                progress(len(rows["exposure_s"]))
        return store
    from seasim.ensemble.backends import DaskScheduler, LocalProcesses

    backend = DaskScheduler(scheduler) if scheduler else LocalProcesses(int(workers))
    try:
        pending = list(tasks)
        flying = set()
        while pending or flying:
            while pending and len(flying) < 2 * backend.workers:
                flying.add(backend.submit(count_chunk, pending.pop(0)))
            done_f, flying = backend.wait_one(flying)
            flying = set(flying)
            for fut in done_f:
                start, rows = backend.result(fut)
                store.write(start, rows)
                if progress:
                    progress(len(rows["exposure_s"]))
    finally:
        backend.close()
    return store


@dataclasses.dataclass(frozen=True)
class BruteForce:
    """Brute-force rates at each angle (roll upcrossings and envelope upcrossings) and of
    capsize; with the probability of capsize within one record's duration by the survival
    statistics of :mod:`seasim.statistics.survival` (capsized records are failures at
    their time, completed ones censored at their end)."""

    angles: np.ndarray
    roll: list
    envelope: list
    capsize: PoissonRate
    n_realisations: int
    exposure_s: float
    capsized_in_transient: int
    roll_dispersion: np.ndarray
    capsize_within_record: object = None   # seasim.statistics.FirstExceedance

    def to_dict(self) -> dict:
        return {"angles_deg": np.degrees(self.angles).tolist(), "n_realisations": self.n_realisations,
                "hours_simulated": self.exposure_s / 3600.0, "capsized_in_transient": self.capsized_in_transient,
                "roll_upcrossings": [r.to_dict() for r in self.roll],
                "envelope_upcrossings": [r.to_dict() for r in self.envelope],
                "roll_dispersion_index": [None if not math.isfinite(d) else float(d) for d in self.roll_dispersion],
                "capsize": self.capsize.to_dict(),
                "capsize_within_record": None if self.capsize_within_record is None else {
                    "probability": self.capsize_within_record.probability,
                    "interval": list(self.capsize_within_record.interval),
                    "method": self.capsize_within_record.interval_method}}


def brute_force_rates(store: CaseStore, confidence: float = 0.95, realisations=None) -> BruteForce:
    """Rates from the stored counts (of the realisations ``realisations``, default all done)."""
    d = store.read()
    keep = np.ones(d["index"].size, dtype=bool) if realisations is None else np.isin(d["index"], realisations)
    if not np.any(keep):
        raise RiskInputError("realisations", realisations, "realisations present in the file", "Run them first.")
    t = d["exposure_s"][keep]
    total = float(t.sum())
    up = d["roll_upcrossings"][keep]
    env = d["envelope_upcrossings"][keep]
    roll = [poisson_rate(int(up[:, j].sum()), total, confidence) for j in range(store.angles.size)]
    envelope = [poisson_rate(int(env[:, j].sum()), total, confidence) for j in range(store.angles.size)]
    disp = np.array([dispersion_index(up[:, j], t) for j in range(store.angles.size)])
    cap = poisson_rate(int(d["capsized"][keep].sum()), total, confidence)
    record_s = float(store.model_dict.get("record_s", t.max()))
    dt = float(store.model_dict.get("dt", 1.0))
    capsized = d["capsized"][keep]
    km = first_exceedance(np.where(capsized, t, np.nan), t, capsized, horizon_s=record_s, confidence=confidence,
                          tolerance_s=dt)
    return BruteForce(store.angles, roll, envelope, cap, int(keep.sum()), total,
                      int(d["capsized_in_transient"][keep].sum()), disp, km)
