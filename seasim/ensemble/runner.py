"""Monte-Carlo ensembles: N realisations x a list of conditions, into one HDF5 file.

    from seasim.ensemble import run_ensemble
    report = run_ensemble(load_scenario("scenarios/kcs_head_seas.toml"), n_realisations=50,
                          output="kcs.h5", workers=2)

Each task (condition c, realisation i) runs in a worker (local spawn processes, or a
Dask cluster via ``scheduler="tcp://HOST:PORT"``: the same code path) and returns
compact arrays; the parent is the only writer and writes each realisation atomically
as it completes (:mod:`seasim.ensemble.store`). Realisation i uses the scenario's
``[sea] seed`` s and ``realisation = i``, for every condition (common random numbers
across conditions), so the result does not depend on the backend, the number of
workers or the order of completion. ``resume=True`` runs only the pairs missing from
an existing file; a failing task is written with its error and the others go on.
"""

from __future__ import annotations

import json
import time
from dataclasses import dataclass, field
from pathlib import Path

from seasim.ensemble.backends import DaskScheduler, LocalProcesses, default_workers
from seasim.ensemble.conditions import check_conditions
from seasim.ensemble.errors import EnsembleInputError
from seasim.ensemble.store import EnsembleStore
from seasim.ensemble.task import run_task


@dataclass
class EnsembleReport:
    """What a run did: the file, pairs run now / found done, failures {(c, i): first error line}, wall time [s]."""

    path: Path
    n_conditions: int
    n_realisations: int
    ran: int
    already_done: int
    failed: dict = field(default_factory=dict)
    wall_time: float = 0.0
    workers: int = 1
    backend: str = "local"
    discarded: list = field(default_factory=list)  # groups found damaged on resume (redone)

    @property
    def realisations_per_minute(self) -> float:
        return 60.0 * self.ran / self.wall_time if self.wall_time > 0 else float("nan")


def _task(scenario, condition, c, i, duration):
    return {"raw": scenario.raw, "condition": condition, "condition_index": c, "realisation": i,
            "source": scenario.source, "base_dir": str(scenario.ship.base_dir), "duration": duration}


def _scenario_text(scenario) -> str:
    """The scenario file as written by its user (empty for a scenario built from a dict)."""
    try:
        path = Path(scenario.source)
        return path.read_text() if path.is_file() else ""
    except (OSError, ValueError):
        return ""


def run_ensemble(scenario, *, n_realisations: int, output, conditions=None, workers: int | None = None,
                 scheduler: str | None = None, resume: bool = True, progress=True, duration: float | None = None,
                 on_written=None) -> EnsembleReport:
    """Run realisations 0..n_realisations-1 of ``scenario`` under each condition into ``output``.

    scenario: a ``seasim.scenario.Scenario``; conditions: list of override dicts
    (:mod:`seasim.ensemble.conditions`, user units as in the scenario file) or None;
    workers: local processes (default min(2, cpus)); scheduler: a Dask address (then
    ``workers`` is ignored); duration [s]: overrides ``[run] duration_s``; progress:
    True for a tqdm bar, False for none; on_written(c, i, group_path): called after each write.
    """
    if not isinstance(n_realisations, int) or isinstance(n_realisations, bool) or n_realisations < 1:
        raise EnsembleInputError("n_realisations", n_realisations, "an integer >= 1", "Give e.g. -n 50.")
    if duration is not None and not (isinstance(duration, (int, float)) and duration > 0):
        raise EnsembleInputError("duration", duration, "a duration > 0 in s (or None for [run] duration_s)",
                                 "Give e.g. --duration 600.")
    if scenario.sea.kind == "calm":
        raise EnsembleInputError("[sea] kind", "calm", "'irregular' or 'regular' waves",
                                 "An ensemble of calm-water runs has one member; use seasim run or seasim decay.")
    conds = check_conditions(conditions)
    # a condition that does not parse is the user's error: say so now, not once per realisation
    from seasim.ensemble.conditions import realisation_scenario
    checked = [realisation_scenario(scenario.raw, cond, 0, source=f"{scenario.source} (condition {c}: {cond})",
                                    base_dir=str(scenario.ship.base_dir), duration=duration)
               for c, cond in enumerate(conds)]
    # the ship's own hydrodynamic database: computed here once (if it must be), not in every worker
    from seasim.scenario.hydro_database import ensure_library_databases
    ensure_library_databases(checked, progress=bool(progress))
    store = EnsembleStore(output, scenario_json=json.dumps(scenario.raw, sort_keys=True), source=scenario.source,
                          conditions=conds, base_seed=scenario.sea.seed, n_realisations=n_realisations,
                          duration=duration, resume=resume, scenario_text=_scenario_text(scenario))
    done = store.completed()
    todo = [(c, i) for c in range(len(conds)) for i in range(n_realisations) if (c, i) not in done]
    report = EnsembleReport(Path(output), len(conds), n_realisations, 0, len(done), discarded=list(store.discarded))
    if not todo:
        return report
    backend = DaskScheduler(scheduler) if scheduler is not None else LocalProcesses(
        default_workers() if workers is None else workers)
    report.workers, report.backend = backend.workers, "dask" if scheduler is not None else "local"
    bar = None
    if progress:
        from tqdm import tqdm

        bar = tqdm(total=len(todo), unit="realisation", desc="ensemble")
    start = time.perf_counter()
    pending = iter(todo)
    in_flight: set = set()
    cancel = True
    try:
        for _ in range(2 * backend.workers):
            pair = next(pending, None)
            if pair is not None:
                in_flight.add(backend.submit(run_task, _task(scenario, conds[pair[0]], *pair, duration)))
        while in_flight:
            finished, in_flight = backend.wait_one(in_flight)
            for fut in finished:
                payload = backend.result(fut)
                c, i = payload["condition_index"], payload["realisation"]
                path = store.write(payload, conds[c])
                report.ran += 1
                if "error" in payload:
                    report.failed[(c, i)] = payload["error"].split("\nTraceback")[0].strip()
                del payload
                if on_written is not None:
                    on_written(c, i, path)
                if bar is not None:
                    bar.update(1)
                pair = next(pending, None)
                if pair is not None:
                    in_flight.add(backend.submit(run_task, _task(scenario, conds[pair[0]], *pair, duration)))
            del finished
        cancel = False
    finally:
        if bar is not None:
            bar.close()
        backend.close(cancel=cancel)
    report.wall_time = time.perf_counter() - start
    return report
