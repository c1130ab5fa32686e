"""The roll-ensemble HDF5 layout read by ``seasim stats`` (and written by the ensemble runner).

Layout (h5py; one group per realisation, names 0, 1, 2, ... in any order)::

    /                         attrs: dt (s, required), seed (int, optional: the ensemble's base seed)
    /realisations/<i>/time    float64 (n_i,), s, uniformly spaced by dt
    /realisations/<i>/roll    float64 (n_i,), rad  (attr units = "rad"; "deg" is converted)
    /realisations/<i>         attrs: seed (int, optional: this realisation's seed)

Several conditions (written by ``seasim.ensemble``): ``/conditions/<c>/realisations/<i>/...``
with the condition's ``dt`` in ``/conditions/<c>`` attrs (else the root's); read one with
``read_roll_ensemble(path, condition=c)``. A realisation group with attr ``error`` (a
failed run, no data) is skipped and listed in ``RollEnsemble.failed``.

Each realisation group of the ensemble runner also carries attrs ``event`` and
``event_time_s`` (how the run ended) and ``crc32`` (CRC-32 of its datasets' float64
bytes, in sorted name order). The root attr ``scenario`` (JSON) gives the default
transient to discard.

Realisations are read in numeric order of <i>, each at its own full length (a capsized
record is short; it is never cut, nor are the others cut to it). Every realisation's
CRC is verified: a damaged one is refused by name. A run that ended in a numerical
failure (``numerical_divergence``, ...) is listed in ``failed``, not analysed.
"""

from __future__ import annotations

import json
import math
import zlib
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from .errors import StatisticsInputError
from .survival import ERROR_EVENTS, RecordEnd

DT_TOLERANCE = 1e-6  # relative mismatch allowed between time steps and the dt attribute



class EnsembleFileError(StatisticsInputError):
    """An ensemble file that cannot be read as written: truncated, overwritten or damaged."""


def crc32_of(arrays: dict) -> int:
    """CRC-32 of a realisation's arrays: float64 bytes of each, in sorted name order."""
    crc = 0
    for key in sorted(arrays):
        crc = zlib.crc32(np.ascontiguousarray(arrays[key], dtype=np.float64).tobytes(), crc)
    return int(crc)


@dataclass(frozen=True)
class RollEnsemble:
    """Roll of an ensemble, each realisation at its own length.

    ``records``: roll per realisation (rad); ``ends``: how each record ended
    (:class:`RecordEnd`: event, time s); ``failed``: {name: reason} of realisations not
    analysed (an error, or a numerical failure); ``scenario``: the parsed scenario the
    file records ({} if none).
    """

    records: tuple
    dt: float
    names: list[str]
    seeds: list[int | None]
    base_seed: int | None
    ends: tuple
    failed: dict
    scenario: dict
    path: Path

    @property
    def roll(self):
        """(realisation, time) array where every record has one length, else the list of records."""
        return np.stack(self.records) if len({r.size for r in self.records}) == 1 else list(self.records)

    @property
    def time(self) -> np.ndarray:
        """Time of the longest record, s (t = 0 at the start)."""
        return np.arange(max(r.size for r in self.records)) * self.dt

    def ended_early(self) -> list[tuple[str, str, float]]:
        """(name, event, time s) of every analysed record that did not complete."""
        return [(n, e.event, e.time_s) for n, e in zip(self.names, self.ends) if e.event != "completed"]

    def default_discard_s(self) -> tuple[float, str]:
        """The start-up time to drop by default, s, and what it is made of.

        The scenario's ``[sea] ramp_s`` plus, where ``[run] initial_roll_deg`` is not
        zero, the initial-heel transient: five roll periods (the mean zero up-crossing
        period of the records, after the ramp) -- the time a roll decay of 5 % of
        critical damping takes to fall to a fifth (exp(-2 pi 0.05 5) = 0.21). The
        transient is kept (and the reason says so) where dropping it would leave less
        than half of the longest record: there the heel is what seeds the roll.
        """
        ramp = float(self.scenario.get("sea", {}).get("ramp_s", 0.0) or 0.0)
        heel = float(self.scenario.get("run", {}).get("initial_roll_deg", 0.0) or 0.0)
        parts = [f"ramp_s {ramp:g} s"]
        total = ramp
        if heel != 0.0:
            n0 = int(round(ramp / self.dt))
            periods = []
            for r in self.records:
                x = r[n0:] - np.mean(r[n0:]) if r.size > n0 + 8 else np.empty(0)
                ups = np.nonzero((x[:-1] < 0) & (x[1:] >= 0))[0]
                if ups.size >= 2:
                    periods.append((ups[-1] - ups[0]) * self.dt / (ups.size - 1))
            longest = max(r.size for r in self.records) * self.dt
            if periods:
                t_roll = float(np.mean(periods))
                if ramp + 5.0 * t_roll <= 0.5 * longest:
                    total += 5.0 * t_roll
                    parts.append(f"initial-heel ({heel:g} deg) transient 5 x roll period {t_roll:.3g} s")
                else:
                    parts.append(f"initial-heel ({heel:g} deg) transient kept: 5 roll periods ({5 * t_roll:.0f} s) "
                                 f"exceed half the longest record ({longest:.0f} s)")
        return total, " + ".join(parts)


def _text(v) -> str:
    return v.decode() if isinstance(v, bytes) else str(v)


def _damaged(path, what: str) -> EnsembleFileError:
    return EnsembleFileError(f"{path}", what, "an ensemble file as seasim ensemble writes it",
                             "The file is truncated, overwritten or damaged: delete it (or pass "
                             "seasim ensemble --no-resume) and run the ensemble again.")


def open_ensemble(path, mode: str = "r"):
    """Open an ensemble file with h5py, turning an unreadable file into a clear error."""
    import h5py

    path = Path(path)
    if not path.exists():
        raise FileNotFoundError(f"{path}: no such ensemble file")
    if path.is_dir():
        raise EnsembleFileError(f"{path}", "a directory", "an ensemble HDF5 file", "Give the .h5 file's path.")
    try:
        return h5py.File(path, mode, libver="latest") if mode != "r" else h5py.File(path, "r")
    except (OSError, RuntimeError, KeyError, ValueError) as exc:
        if isinstance(exc, BlockingIOError) or "unable to lock" in str(exc).lower():
            raise EnsembleFileError(f"{path}", "locked by another process", "a file no one is writing",
                                    "Another program (a running seasim ensemble?) has it open for writing: "
                                    "wait for it to finish, or read a copy.") from None
        raise _damaged(path, f"not readable as HDF5 ({type(exc).__name__}: {str(exc)[:80]})") from None


def verify_realisation(path, group, label: str) -> dict:
    """The arrays of a realisation group, after checking its datasets and stored CRC-32.

    A mismatch is an :class:`EnsembleFileError` naming the realisation and the fix.
    """
    fix = (f"Delete the group {group.name} (or the file) and run the ensemble again: "
           "seasim ensemble resumes and redoes only what is missing.")
    import h5py

    try:
        arrays = {k: np.asarray(group[k][()]) for k in group if isinstance(group[k], h5py.Dataset)}
    except (OSError, RuntimeError, KeyError, ValueError) as exc:
        raise EnsembleFileError(f"{path}:{group.name}", f"unreadable data ({type(exc).__name__})",
                                f"the datasets of realisation {label}", fix) from None
    if "crc32" in group.attrs:
        stored = int(group.attrs["crc32"])
        if crc32_of(arrays) != stored:
            raise EnsembleFileError(f"{path}:{group.name}", f"CRC-32 {crc32_of(arrays)} of its data",
                                    f"the stored CRC-32 {stored} (realisation {label} is damaged)", fix)
    return arrays


def read_roll_ensemble(path, condition: int | None = None) -> RollEnsemble:
    """Read the layout above (``condition``: index under /conditions, for multi-condition files);
    every departure is a :class:`StatisticsInputError` naming the item; a damaged or truncated
    file an :class:`EnsembleFileError`."""
    path = Path(path)
    f = open_ensemble(path)
    try:
        with f:
            return _read(f, path, condition)
    except StatisticsInputError:
        raise
    except (OSError, RuntimeError, KeyError, ValueError, TypeError) as exc:
        raise _damaged(path, f"unreadable ({type(exc).__name__}: {str(exc)[:80]})") from None


def _read(f, path: Path, condition) -> RollEnsemble:
    root = f
    if condition is not None or ("realisations" not in f and "conditions" in f):
        names_c = sorted(f.get("conditions", {}), key=str)
        if condition is None or str(condition) not in f.get("conditions", {}):
            raise StatisticsInputError(f"{path}: condition", condition, f"one of {names_c}",
                                       "Choose the condition with --condition C (seasim stats).")
        root = f[f"conditions/{condition}"]
    if "dt" not in f.attrs and "dt" not in root.attrs:
        raise StatisticsInputError(f"{path}:/ attrs['dt']", "missing", "the sampling step in s",
                                   "The ensemble runner writes attrs dt with the first realisation: "
                                   "has any realisation been written?")
    dt = float(root.attrs["dt"] if "dt" in root.attrs else f.attrs["dt"])
    if not math.isfinite(dt) or dt <= 0:
        raise StatisticsInputError(f"{path}:/ attrs['dt']", dt, "a step > 0 in s", "Rewrite the file.")
    base_seed = int(f.attrs["seed"]) if "seed" in f.attrs else None
    checked = _text(f.attrs.get("layout", "")).startswith("seasim-ensemble")
    try:
        scenario = json.loads(_text(f.attrs.get("scenario", "{}")) or "{}")
    except ValueError:
        scenario = {}
    if "realisations" not in root or len(root["realisations"]) == 0:
        raise StatisticsInputError(f"{path}:/realisations", "missing or empty",
                                   "one group per realisation with datasets time and roll",
                                   "Run the ensemble first (see seasim.statistics.ensemble_file).")
    group = root["realisations"]
    try:
        names = sorted(group, key=int)
    except ValueError:
        raise StatisticsInputError(f"{path}:/realisations", sorted(group)[:5], "groups named 0, 1, 2, ...",
                                   "Name realisation groups by their index.") from None
    rows, seeds, failed, ends, kept = [], [], {}, [], []
    for name in names:
        r = group[name]
        if "error" in r.attrs:
            failed[name] = _text(r.attrs["error"]).split("\n")[0]
            continue
        event = _text(r.attrs.get("event", "completed"))
        if checked and "crc32" not in r.attrs:
            raise EnsembleFileError(f"{path}:{r.name}", "no crc32 attr", "a checksummed realisation",
                                    "Delete this group (or the file) and rerun the ensemble: it resumes.")
        arrays = verify_realisation(path, r, name)
        for key in ("time", "roll"):
            if key not in arrays:
                raise StatisticsInputError(f"{path}:/realisations/{name}/{key}", "missing",
                                           "a 1-D float dataset", "Rewrite this realisation.")
        if event in ERROR_EVENTS:
            failed[name] = f"event {event} at {float(r.attrs.get('event_time_s', math.nan)):g} s"
            continue
        t = np.asarray(arrays["time"], dtype=float)
        x = np.asarray(arrays["roll"], dtype=float)
        units = _text(r["roll"].attrs.get("units", "rad"))
        if units == "deg":
            x = np.radians(x)
        elif units != "rad":
            raise StatisticsInputError(f"{path}:/realisations/{name}/roll attrs['units']", units,
                                       "'rad' or 'deg'", "Store roll in rad.")
        if t.ndim != 1 or x.shape != t.shape or t.size < 2:
            raise StatisticsInputError(f"{path}:/realisations/{name}", f"time {t.shape}, roll {x.shape}",
                                       "1-D time and roll of one length >= 2", "Rewrite this realisation.")
        steps = np.diff(t)
        if np.max(np.abs(steps - dt)) > DT_TOLERANCE * dt:
            raise StatisticsInputError(f"{path}:/realisations/{name}/time",
                                       f"steps {steps.min():g}..{steps.max():g} s",
                                       f"uniform steps equal to attrs dt = {dt:g} s",
                                       "Resample the record to the file's dt.")
        end_t = float(r.attrs.get("event_time_s", math.nan))
        ends.append(RecordEnd(event, end_t if math.isfinite(end_t) else float(t[-1] - t[0])))
        rows.append(np.ascontiguousarray(x))
        kept.append(name)
        seeds.append(int(r.attrs["seed"]) if "seed" in r.attrs else None)
    if not rows:
        raise StatisticsInputError(f"{path}:/realisations", f"{len(failed)} failed realisations, none with data",
                                   "at least one realisation with time and roll",
                                   "Read the error attrs of the realisation groups and fix the scenario: "
                                   + "; ".join(f"{k}: {v}" for k, v in list(failed.items())[:3]))
    return RollEnsemble(tuple(rows), dt, kept, seeds, base_seed, tuple(ends), failed, scenario, path)


def write_roll_ensemble(path, time: np.ndarray, roll, *, seeds=None, base_seed: int | None = None,
                        events=None, scenario: dict | None = None) -> Path:
    """Write the layout above: time (n,) s shared by all, roll (realisation, n) rad, or lists of
    per-realisation time and roll of their own lengths; events: per realisation (event, time s)."""
    import h5py

    x_list = [np.asarray(r, dtype=float) for r in roll]
    ragged = isinstance(time, (list, tuple)) and len(time) > 0 and np.ndim(time[0]) == 1
    t_list = [np.asarray(t, dtype=float) for t in time] if ragged else [np.asarray(time, dtype=float)] * len(x_list)
    for t, x in zip(t_list, x_list):
        if x.ndim != 1 or x.shape != t.shape or t.size < 2:
            raise StatisticsInputError("roll", f"shape {x.shape} with time of {t.size} samples",
                                       "each roll record of its time's length (>= 2)",
                                       "Stack the realisations as rows.")
    path = Path(path)
    with h5py.File(path, "w") as f:
        f.attrs["dt"] = float(t_list[0][1] - t_list[0][0])
        if base_seed is not None:
            f.attrs["seed"] = int(base_seed)
        if scenario is not None:
            f.attrs["scenario"] = json.dumps(scenario, sort_keys=True)
        g = f.create_group("realisations")
        for i, (t, row) in enumerate(zip(t_list, x_list)):
            r = g.create_group(str(i))
            r.create_dataset("time", data=t)
            d = r.create_dataset("roll", data=row)
            d.attrs["units"] = "rad"
            r.attrs["crc32"] = crc32_of({"time": t, "roll": row})
            if seeds is not None:
                r.attrs["seed"] = int(seeds[i])
            if events is not None:
                r.attrs["event"], r.attrs["event_time_s"] = str(events[i][0]), float(events[i][1])
    return path
