"""The ensemble HDF5 file: one writer (the parent), one realisation at a time, atomically.

Layout (readable by :func:`seasim.statistics.ensemble_file.read_roll_ensemble`)::

    /                          attrs: dt (s), seed (base seed), scenario (JSON of the parsed TOML),
                                      scenario_source, scenario_text (the file as read), conditions (JSON list), n_realisations,
                                      duration_s, versions (JSON), layout = "seasim-ensemble-1"
    one condition:   /realisations/<i>/{time, heave, roll, pitch}
    several:         /conditions/<c>/realisations/<i>/{time, heave, roll, pitch}
                     /conditions/<c>  attrs: condition (JSON), label, dt (s)
    /.../realisations/<i>      attrs: seed, realisation, condition_index, condition (JSON),
                               wall_time_s, event, event_time_s, max_abs_roll_rad, roll_std_rad,
                               deck_edge_immersed, warnings (JSON); a failed one: error (text), no data

Units: time s, heave m, roll and pitch rad (each dataset has attrs units).

Atomicity: a realisation is written under ``/_staging/<c>_<i>`` with a CRC-32 of its
arrays (attr ``crc32``) and the file is closed (the data is in the OS's hands); it is
then moved to its final name in a second open. A SIGKILL between writes leaves a
closed, readable file. HDF5 is not journalled, so a kill *during* a write can leave a
group whose data did not reach the file: on resume, staged groups are discarded and
every final group is checked (datasets present, CRC matches) and redone if not. A
realisation is complete iff its final group exists and passes that check.
"""

from __future__ import annotations

import json
import math
import os
from pathlib import Path

import numpy as np

from seasim.ensemble.errors import EnsembleFileMismatch, EnsembleInputError
from seasim.statistics.ensemble_file import EnsembleFileError, crc32_of, open_ensemble
from seasim.statistics.survival import ERROR_EVENTS

LAYOUT = "seasim-ensemble-1"
STAGING = "_staging"
UNITS = {"time": "s", "heave": "m", "roll": "rad", "pitch": "rad"}


def _versions() -> str:
    import h5py
    import numba

    import seasim

    return json.dumps({"seasim": seasim.__version__, "numpy": np.__version__, "numba": numba.__version__,
                       "h5py": h5py.__version__})


def check_output_path(path) -> Path:
    """Refuse, before anything runs, an output that is a directory or lies where nothing can be written."""
    path = Path(path)
    if path.is_dir():
        raise EnsembleInputError("-o/--output", str(path), "an HDF5 file path, not a directory",
                                 f"Give a file name, e.g. -o {path / 'ensemble.h5'}.")
    parent = path.parent
    while not parent.exists() and parent != parent.parent:
        parent = parent.parent
    if not parent.is_dir():
        raise EnsembleInputError("-o/--output", str(path), "a path under a directory",
                                 f"{parent} is a file; choose another output.")
    if path.exists() and not os.access(path, os.W_OK):
        raise EnsembleInputError("-o/--output", str(path), "a file this user can write",
                                 f"{path} is read-only: choose another -o.")
    import tempfile

    try:  # a real write: permissions, read-only file systems and quotas all show here
        with tempfile.NamedTemporaryFile(dir=parent, prefix=".seasim-write-check-"):
            pass
    except OSError as exc:
        raise EnsembleInputError("-o/--output", str(path), "a location this user can write",
                                 f"{parent} is not writable ({exc.strerror or exc}): choose another -o.") from None
    return path


class EnsembleLock:
    """An exclusive lock on ``<output>.lock`` (``fcntl.flock``) held while an ensemble writes.

    The operating system releases it when the process ends, however it ends, so a killed
    run never blocks the next; the file holds the holder's pid and command for the message
    a second writer gets.
    """

    def __init__(self, path):
        self.path = Path(str(path) + ".lock")
        self._fd: int | None = None

    def __enter__(self):
        import fcntl
        import sys

        self.path.parent.mkdir(parents=True, exist_ok=True)
        fd = os.open(self.path, os.O_RDWR | os.O_CREAT, 0o644)
        try:
            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except OSError:
            holder = os.pread(fd, 400, 0).decode(errors="replace").strip() or "another process"
            os.close(fd)
            raise EnsembleInputError("-o/--output", str(self.path)[:-5], "a file no other ensemble is writing",
                                     f"It is being written by {holder}. Wait for that run to end, or give "
                                     "another -o.") from None
        os.ftruncate(fd, 0)
        os.pwrite(fd, f"pid {os.getpid()} ({' '.join(sys.argv)[:200]})".encode(), 0)
        self._fd = fd
        return self

    def __exit__(self, *exc):
        if self._fd is not None:
            try:
                self.path.unlink()
            except OSError:
                pass
            os.close(self._fd)
            self._fd = None
        return False


def realisation_path(condition_index: int, realisation: int, n_conditions: int) -> str:
    """HDF5 path of a realisation's group."""
    if n_conditions == 1:
        return f"realisations/{realisation}"
    return f"conditions/{condition_index}/realisations/{realisation}"


class EnsembleStore:
    """The parent's handle on the ensemble file (opens the file for each write)."""

    def __init__(self, path, *, scenario_json: str, source: str, conditions: list[dict], base_seed: int,
                 n_realisations: int, duration: float | None, resume: bool = True, scenario_text: str = ""):
        import h5py

        self.path = Path(path)
        self.n_conditions = len(conditions)
        self.discarded: list[str] = []
        self.retried: list[str] = []
        conditions_json = json.dumps(conditions, sort_keys=True)
        if resume and self.path.exists():
            try:
                open_ensemble(self.path, "r").close()  # a read-only look first: 'a' would write into a wreck
                f = open_ensemble(self.path, "a")
            except EnsembleFileError as exc:
                raise EnsembleFileError(str(self.path), "not readable as HDF5 (truncated or overwritten)",
                                        "an ensemble file to resume",
                                        "Delete it, or pass --no-resume to start afresh (its realisations "
                                        f"are lost either way). ({exc.received})") from None
            with f:
                if f.attrs.get("layout", None) is None or "scenario" not in f.attrs:
                    raise EnsembleFileError(str(self.path), "an HDF5 file that is not a seasim ensemble",
                                            "an ensemble file to resume",
                                            "Give another -o, or pass --no-resume to overwrite it.")
                for key, mine in (("scenario", scenario_json), ("conditions", conditions_json)):
                    theirs = f.attrs.get(key, "")
                    theirs = theirs.decode() if isinstance(theirs, bytes) else str(theirs)
                    if theirs != mine:
                        raise EnsembleFileMismatch(f"{self.path}:/ attrs[{key!r}]", theirs[:120] + "...",
                                                   f"the same {key} as this run",
                                                   "Resume with the same scenario and conditions, or pass "
                                                   "resume=False (--no-resume) to overwrite, or another output.")
                if STAGING in f:
                    del f[STAGING]  # a write cut by a kill: not complete, will be redone
                self.discarded, self.retried = _discard_damaged(f)
                f.attrs["n_realisations"] = max(int(f.attrs.get("n_realisations", 0)), int(n_realisations))
            return
        self.path.parent.mkdir(parents=True, exist_ok=True)
        with h5py.File(self.path, "w", libver="latest") as f:
            f.attrs["layout"] = LAYOUT
            f.attrs["scenario"] = scenario_json
            f.attrs["scenario_source"] = str(source)
            f.attrs["scenario_text"] = str(scenario_text)
            f.attrs["conditions"] = conditions_json
            f.attrs["seed"] = int(base_seed)
            f.attrs["n_realisations"] = int(n_realisations)
            f.attrs["duration_s"] = math.nan if duration is None else float(duration)
            f.attrs["versions"] = _versions()
            if self.n_conditions > 1:
                from seasim.ensemble.conditions import condition_label

                for c, cond in enumerate(conditions):
                    g = f.create_group(f"conditions/{c}")
                    g.attrs["condition"] = json.dumps(cond, sort_keys=True)
                    g.attrs["label"] = condition_label(cond)

    def completed(self) -> set[tuple[int, int]]:
        """(condition, realisation) pairs whose final group exists (failed runs found on opening were removed)."""
        import h5py

        done: set[tuple[int, int]] = set()
        with h5py.File(self.path, "r", libver="latest") as f:
            if self.n_conditions == 1:
                done = {(0, int(name)) for name in f.get("realisations", {})}
            else:
                for c in f.get("conditions", {}):
                    done |= {(int(c), int(name)) for name in f[f"conditions/{c}"].get("realisations", {})}
        return done

    def write(self, payload: dict, condition: dict) -> str:
        """Write one task's payload atomically; returns the group path."""
        import h5py

        c, i = int(payload["condition_index"]), int(payload["realisation"])
        final = realisation_path(c, i, self.n_conditions)
        staged = f"{STAGING}/{c}_{i}"
        with h5py.File(self.path, "a", libver="latest") as f:
            if final in f:
                return final  # already complete (a duplicate result): never written twice
            if staged in f:
                del f[staged]
            g = f.create_group(staged)
            g.attrs["realisation"] = i
            g.attrs["condition_index"] = c
            g.attrs["condition"] = json.dumps(condition, sort_keys=True)
            g.attrs["wall_time_s"] = float(payload.get("wall_time", math.nan))
            if "error" in payload:
                g.attrs["error"] = str(payload["error"])
            else:
                g.attrs["seed"] = int(payload["seed"])
                g.attrs["event"] = payload["event"]
                g.attrs["event_time_s"] = payload["event_time"]
                g.attrs["max_abs_roll_rad"] = payload["max_abs_roll"]
                g.attrs["roll_std_rad"] = payload["roll_std"]
                g.attrs["deck_edge_immersed"] = payload["deck_edge_immersed"]
                g.attrs["warnings"] = json.dumps(payload["warnings"])
                for key, values in payload["arrays"].items():
                    d = g.create_dataset(key, data=values)
                    d.attrs["units"] = UNITS[key]
                g.attrs["crc32"] = _crc(payload["arrays"])
                dt = float(payload["dt"])
                if "dt" not in f.attrs:
                    f.attrs["dt"] = dt
                if self.n_conditions > 1 and "dt" not in f[f"conditions/{c}"].attrs:
                    f[f"conditions/{c}"].attrs["dt"] = dt
        with h5py.File(self.path, "a", libver="latest") as f:  # the data is written: now name it
            f.move(staged, final)
            if len(f[STAGING]) == 0:
                del f[STAGING]
        return final


def _crc(arrays: dict) -> int:
    return crc32_of(arrays)


def _discard_damaged(f) -> tuple[list[str], list[str]]:
    """Delete final realisation groups whose data is missing or fails its CRC, and failed runs
    (an error, or an end event of :data:`ERROR_EVENTS`); returns (damaged, failed) group paths."""
    groups = []
    if "realisations" in f:
        groups.append(f["realisations"])
    for c in f.get("conditions", {}):
        if "realisations" in f[f"conditions/{c}"]:
            groups.append(f[f"conditions/{c}/realisations"])
    damaged, retried = [], []
    for g in groups:
        for name in list(g):
            r = g[name]
            if "error" in r.attrs or _event(r) in ERROR_EVENTS:
                retried.append(r.name)
                del g[name]  # a failed run (error, numerical failure) is not a result: retried on resume
                continue
            try:
                arrays = {k: r[k][()] for k in UNITS}
                ok = "crc32" in r.attrs and _crc(arrays) == int(r.attrs["crc32"])
            except (KeyError, OSError, ValueError):
                ok = False
            if not ok:
                damaged.append(r.name)
                del g[name]
    return damaged, retried


def _event(group) -> str:
    e = group.attrs.get("event", "")
    return e.decode() if isinstance(e, bytes) else str(e)


def read_ensemble_summary(path) -> list[dict]:
    """Per-realisation attrs of every written realisation (condition_index, realisation, max_abs_roll_rad, ...),
    each realisation's CRC verified first (a damaged one is an ``EnsembleFileError`` naming it)."""
    from seasim.statistics.ensemble_file import verify_realisation

    rows = []
    try:
        with open_ensemble(path) as f:
            groups = []
            if "realisations" in f:
                groups.append(f["realisations"])
            for c in f.get("conditions", {}):
                if "realisations" in f[f"conditions/{c}"]:
                    groups.append(f[f"conditions/{c}/realisations"])
            for g in groups:
                for name in sorted(g, key=int):
                    if "error" not in g[name].attrs:
                        verify_realisation(path, g[name], g[name].name)
                    a = {k: (v.decode() if isinstance(v, bytes) else v) for k, v in g[name].attrs.items()}
                    a = {k: (v.item() if isinstance(v, np.generic) else v) for k, v in a.items()}
                    a["condition"] = json.loads(a["condition"])
                    rows.append(a)
    except EnsembleFileError:
        raise
    except (OSError, RuntimeError, KeyError, ValueError, TypeError) as exc:
        raise EnsembleFileError(str(path), f"unreadable ({type(exc).__name__}: {str(exc)[:80]})",
                                "an ensemble file as seasim ensemble writes it",
                                "The file is truncated, overwritten or damaged: delete it (or pass "
                                "--no-resume) and run the ensemble again.") from None
    return rows
