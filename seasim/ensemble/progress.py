"""One progress bar over the time steps of every realisation of an ensemble.

Local workers report their steps after each chunk of the time loop by writing a small
file ``<c>_<i>`` (the steps done) into a private temporary directory; the parent sums
them with the completed realisations (each counted as a full realisation, even one
that ended early in a capsize) and shows one ``tqdm`` bar of steps with its rate and
estimated time left. On a Dask cluster the workers may not share a disk with the
parent: the bar then advances by whole realisations.
"""

from __future__ import annotations

import os
import shutil
import tempfile
from pathlib import Path


def report_steps(directory: str | None, condition: int, realisation: int, done: int) -> None:
    """Worker side: record that realisation (condition, realisation) has run ``done`` steps."""
    if not directory:
        return
    target = Path(directory) / f"{condition}_{realisation}"
    tmp = target.with_suffix(".tmp")
    try:
        tmp.write_text(str(int(done)))
        os.replace(tmp, target)
    except OSError:  # progress is a courtesy: never let it fail a realisation
        pass


class StepProgress:
    """The parent's bar: ``n_tasks`` realisations of ``steps_per_task`` steps each."""

    def __init__(self, n_tasks: int, steps_per_task: int, *, local: bool = True):
        from tqdm import tqdm

        self.steps_per_task = int(steps_per_task)
        self.directory = tempfile.mkdtemp(prefix="seasim-progress-") if local else None
        self._finished: set = set()
        self._bar = tqdm(total=n_tasks * self.steps_per_task, unit="step", unit_scale=True,
                         desc=f"ensemble 0/{n_tasks} realisations", dynamic_ncols=True)
        self._n_tasks = n_tasks

    def _running_steps(self) -> int:
        if self.directory is None:
            return 0
        total = 0
        for entry in os.scandir(self.directory):
            if entry.name.endswith(".tmp"):
                continue
            c, _, i = entry.name.partition("_")
            if (int(c), int(i)) in self._finished:
                continue
            try:
                total += min(int(Path(entry.path).read_text() or 0), self.steps_per_task)
            except (OSError, ValueError):
                continue
        return total

    def poll(self) -> None:
        """Bring the bar up to the steps done so far."""
        done = len(self._finished) * self.steps_per_task + self._running_steps()
        if done > self._bar.n:
            self._bar.update(done - self._bar.n)

    def finished(self, condition: int, realisation: int) -> None:
        self._finished.add((int(condition), int(realisation)))
        self._bar.set_description(f"ensemble {len(self._finished)}/{self._n_tasks} realisations")
        self.poll()

    def close(self) -> None:
        self._bar.close()
        if self.directory is not None:
            shutil.rmtree(self.directory, ignore_errors=True)
