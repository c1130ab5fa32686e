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
an existing file; a failing task is written with its error and the others go on, and
is retried on the next resume (as is a run that ended in a numerical failure, e.g.
``numerical_divergence``); a capsize is a physical result, kept and never retried.

Before anything runs, the output path is checked (not a directory, writable), a Dask
scheduler is connected (a clear error within ``CONNECT_TIMEOUT_S``), and an exclusive
lock on ``<output>.lock`` is taken, so a second ensemble into the same file is told who
writes it. With ``progress``, one bar counts the time steps of all running realisations
(reported by local workers after each chunk) and estimates the time left.
"""

from __future__ import annotations

import json
import time
from dataclasses import dataclass, field
from pathlib import Path

from seasim.ensemble.backends import DaskScheduler, LocalProcesses, default_workers
from seasim.ensemble.conditions import check_conditions
from seasim.ensemble.errors import EnsembleInputError
from seasim.ensemble.progress import StepProgress
from seasim.ensemble.store import EnsembleLock, EnsembleStore, check_output_path
from seasim.ensemble.task import run_task
from seasim.statistics.survival import ERROR_EVENTS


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
    retried: list = field(default_factory=list)  # failed runs found on resume (run again)
    events: dict = field(default_factory=dict)  # {(c, i): end event} of the realisations run now

    @property
    def all_failed(self) -> bool:
        """Every realisation run now failed (and none was found complete)."""
        return self.ran > 0 and len(self.failed) == self.ran and self.already_done == 0

    @property
    def realisations_per_minute(self) -> float:
        return 60.0 * self.ran / self.wall_time if self.wall_time > 0 else float("nan")


def _task(scenario, condition, c, i, duration, progress_dir=None):
    return {"raw": scenario.raw, "condition": condition, "condition_index": c, "realisation": i,
            "source": scenario.source, "base_dir": str(scenario.ship.base_dir), "duration": duration,
            "progress_dir": progress_dir}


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
    output = check_output_path(output)
    backend = DaskScheduler(scheduler) if scheduler is not None else None  # connect before any file is made
    try:
        # the ship's own hydrodynamic database: computed here once (if it must be), not in every worker
        from seasim.scenario.hydro_database import ensure_library_databases
        ensure_library_databases(checked, progress=bool(progress))
        with EnsembleLock(output):
            return _run(scenario, conds, n_realisations, output, backend, workers, scheduler, resume, progress,
                        duration, on_written)
    finally:
        if backend is not None:
            backend.close()


def _run(scenario, conds, n_realisations, output, backend, workers, scheduler, resume, progress, duration,
         on_written) -> EnsembleReport:
    store = EnsembleStore(output, scenario_json=json.dumps(scenario.raw, sort_keys=True), source=scenario.source,
                          conditions=conds, base_seed=scenario.sea.seed, n_realisations=n_realisations,
                          duration=duration, resume=resume, scenario_text=_scenario_text(scenario))
    done = store.completed()
    todo = [(c, i) for c in range(len(conds)) for i in range(n_realisations) if (c, i) not in done]
    report = EnsembleReport(Path(output), len(conds), n_realisations, 0, len(done), discarded=list(store.discarded),
                            retried=list(store.retried))
    if not todo:
        return report
    if backend is None:
        backend = LocalProcesses(default_workers() if workers is None else workers)
    report.workers, report.backend = backend.workers, "dask" if scheduler is not None else "local"
    steps_per_task = _steps_per_task(scenario, duration)
    bar = StepProgress(len(todo), steps_per_task, local=scheduler is None) if progress else None
    progress_dir = bar.directory if bar is not None else None
    start = time.perf_counter()
    pending = iter(todo)
    in_flight: set = set()
    cancel = True
    try:
        for _ in range(2 * backend.workers):
            pair = next(pending, None)
            if pair is not None:
                in_flight.add(backend.submit(run_task, _task(scenario, conds[pair[0]], *pair, duration,
                                                             progress_dir)))
        while in_flight:
            finished, in_flight = backend.wait_one(in_flight, timeout=0.5 if bar is not None else None)
            if bar is not None:
                bar.poll()
            for fut in finished:
                payload = backend.result(fut)
                c, i = payload["condition_index"], payload["realisation"]
                path = store.write(payload, conds[c])
                report.ran += 1
                if "error" in payload:
                    report.failed[(c, i)] = payload["error"].split("\nTraceback")[0].strip()
                else:
                    report.events[(c, i)] = payload["event"]
                    if payload["event"] in ERROR_EVENTS:
                        report.failed[(c, i)] = f"{payload['event']} at t = {payload['event_time']:g} s"
                del payload
                if on_written is not None:
                    on_written(c, i, path)
                if bar is not None:
                    bar.finished(c, i)
                pair = next(pending, None)
                if pair is not None:
                    in_flight.add(backend.submit(run_task, _task(scenario, conds[pair[0]], *pair, duration,
                                                                 progress_dir)))
            del finished
        cancel = False
    finally:
        if bar is not None:
            bar.close()
        if scheduler is None:
            backend.close(cancel=cancel)
    report.wall_time = time.perf_counter() - start
    return report


def _steps_per_task(scenario, duration) -> int:
    """Time steps of one realisation (for the progress bar's total)."""
    d = float(duration if duration is not None else scenario.run.duration)
    return max(1, int(round(d / float(scenario.run.dt))))
