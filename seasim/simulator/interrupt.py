"""Ctrl-C as a stop request: the run ends at its next chunk and what was computed is saved.

    with StopOnInterrupt() as stop:
        result = run_simulation(sim, stop=stop)     # Ctrl-C: stop.requested becomes True
        write_result(result.to_dataset(), path)     # further presses cannot break the save

While the block runs, SIGINT does not raise KeyboardInterrupt: the first press sets
``requested`` (the loop checks it between chunks of about a quarter second of wall time)
and says so on stderr; later presses only repeat that the result is being saved.  The
previous handler is restored on exit.  Outside the main thread (where Python cannot
install signal handlers) the block does nothing and KeyboardInterrupt behaves as usual.
"""

from __future__ import annotations

import signal
import sys
import threading


class StopOnInterrupt:
    """A context manager turning SIGINT into a stop request (``requested``, ``presses``)."""

    def __init__(self, stream=None):
        self.requested = False
        self.presses = 0
        self._stream = stream
        self._previous = None
        self._installed = False

    def _handler(self, signum, frame) -> None:
        self.presses += 1
        self.requested = True
        stream = self._stream or sys.stderr
        text = ("\nseasim: stopping at the end of the current chunk; what was computed will be saved"
                if self.presses == 1 else "\nseasim: saving what was computed; please wait, the save is not "
                                          "interrupted")
        try:
            print(text, file=stream, flush=True)
        except (OSError, ValueError):
            pass

    def __enter__(self) -> "StopOnInterrupt":
        if threading.current_thread() is threading.main_thread():
            self._previous = signal.signal(signal.SIGINT, self._handler)
            self._installed = True
        return self

    def __exit__(self, *exc) -> None:
        if self._installed:
            signal.signal(signal.SIGINT, self._previous)
            self._installed = False
