"""Where ensemble tasks run: local worker processes (default) or a Dask cluster.

Both backends expose ``submit(fn, arg) -> future`` and ``wait_one(futures) -> (done, rest)``;
the runner keeps a bounded number of tasks in flight, so the parent never holds more
than a few results at a time. Dask (the optional extra ``distributed``) is imported
only when a scheduler address is given.
"""

from __future__ import annotations

import multiprocessing
import os

from seasim.ensemble.errors import EnsembleInputError


def _exit_when_orphaned(parent_pid: int, period: float = 1.0) -> None:
    """Worker initializer: a daemon thread that ends the worker once its parent is gone
    (a SIGKILL of the ensemble leaves no worker idling or computing for nobody)."""
    import threading
    import time

    def watch():
        while os.getppid() == parent_pid:
            time.sleep(period)
        os._exit(3)

    threading.Thread(target=watch, name="seasim-parent-watch", daemon=True).start()


def default_workers() -> int:
    """min(2, cpus): the embedded default."""
    return max(1, min(2, os.cpu_count() or 1))


class LocalProcesses:
    """A ProcessPoolExecutor with the 'spawn' start method (no state inherited from the parent)."""

    def __init__(self, workers: int):
        from concurrent.futures import ProcessPoolExecutor

        if not isinstance(workers, int) or isinstance(workers, bool) or workers < 1:
            raise EnsembleInputError("workers", workers, "an integer >= 1", "Give e.g. workers=2 (--workers 2).")
        self.workers = workers
        self._pool = ProcessPoolExecutor(max_workers=workers, mp_context=multiprocessing.get_context("spawn"),
                                         initializer=_exit_when_orphaned, initargs=(os.getpid(),))

    def submit(self, fn, arg):
        return self._pool.submit(fn, arg)

    @staticmethod
    def wait_one(futures, timeout=None):
        """(done, rest): at least one done, or none after ``timeout`` s."""
        from concurrent.futures import FIRST_COMPLETED, wait

        done, rest = wait(futures, timeout=timeout, return_when=FIRST_COMPLETED)
        return done, rest

    @staticmethod
    def result(future):
        return future.result()

    def close(self, cancel: bool = False):
        self._pool.shutdown(wait=not cancel, cancel_futures=cancel)


CONNECT_TIMEOUT_S = 10.0  # how long to wait for a Dask scheduler before giving up


class DaskScheduler:
    """A dask.distributed Client on ``address`` ("tcp://HOST:PORT"); slots = the cluster's threads."""

    def __init__(self, address: str):
        if not isinstance(address, str) or "://" not in address or not address.split("://", 1)[1]:
            raise EnsembleInputError("scheduler", address, "an address like 'tcp://HOST:PORT'",
                                     "Give the Dask scheduler's address (dask scheduler prints it).")
        try:
            from distributed import Client
        except ImportError:  # pragma: no cover - depends on the install
            raise EnsembleInputError("scheduler", address, "dask.distributed installed",
                                     "Install the extra: pip install 'seasim[distributed]'.") from None
        try:
            self._client = Client(address, timeout=CONNECT_TIMEOUT_S)
        except (OSError, TimeoutError) as exc:
            raise EnsembleInputError("scheduler", address, f"a Dask scheduler answering within {CONNECT_TIMEOUT_S:g} s",
                                     "Start one (dask scheduler prints its address) or check host and port; "
                                     f"nothing was run or written. ({type(exc).__name__})") from None
        info = self._client.scheduler_info()
        self.workers = max(1, sum(w.get("nthreads", 1) for w in info.get("workers", {}).values()))

    def submit(self, fn, arg):
        # pure=False: each task is run even if its arguments repeat
        return self._client.submit(fn, arg, pure=False)

    @staticmethod
    def wait_one(futures, timeout=None):
        from distributed import wait

        try:
            done, rest = wait(list(futures), timeout=timeout, return_when="FIRST_COMPLETED")
        except TimeoutError:
            return set(), set(futures)
        return set(done), set(rest)

    @staticmethod
    def result(future):
        out = future.result()
        future.release()
        return out

    def close(self, cancel: bool = False):
        self._client.close()
