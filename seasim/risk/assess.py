"""One call per method for the command line: the rate of exceeding an angle in a model
file, with the data it rests on, as a dict (JSON-ready), and the rate-angle curve for
the plot.

The model file (TOML) holds the :class:`~seasim.risk.roll_model.RollModel` of a 1-DOF
case under ``[roll_1dof]`` (SI units; angles as ``vanishing_angle_deg``). A simulator
scenario (3-DOF / 6-DOF) is refused with a clear error: the rate methods run on the
1-DOF model here; restarting the simulator from an upcrossing state is not built.

Brute force keeps its counts in the HDF5 file (``-o``), and a rerun with more hours
adds realisations; EPOT and split-time use realisations 0 .. n - 1 of the same model
(deterministic: the same records as brute force's first ones) and their results are
stored as JSON attributes under ``results/<method>`` of the same file.
"""

from __future__ import annotations

import dataclasses
import json
import math
import time
import tomllib
from pathlib import Path

import numpy as np

from seasim.risk.ensemble import brute_force_rates, run_brute_force
from seasim.risk.epot import fit_epot
from seasim.risk.errors import RiskInputError
from seasim.risk.roll_model import RollModel, simulate_record
from seasim.risk.split_time import critical_rates, split_time_rate, upcrossing_states

__all__ = ["load_model", "assess", "BRUTE_ANGLES"]

BRUTE_ANGLES = np.radians(np.arange(2.0, 62.0, 2.0))
_DEG_FIELDS = ("vanishing_angle",)


def load_model(path) -> RollModel:
    p = Path(path)
    try:
        with p.open("rb") as fh:
            data = tomllib.load(fh)
    except FileNotFoundError:
        raise RiskInputError("scenario", str(path), "an existing TOML file", "Check the path.") from None
    except tomllib.TOMLDecodeError as exc:
        raise RiskInputError("scenario", str(path), "valid TOML", f"Fix the file: {exc}.") from None
    if "roll_1dof" not in data:
        raise RiskInputError("scenario", str(path), "a [roll_1dof] model table",
                             "The rate methods run on the 1-DOF roll model; restarting the 3-DOF/6-DOF simulator "
                             "from upcrossing states is not built. Write a [roll_1dof] table (docs/risk.md).")
    d = dict(data["roll_1dof"])
    fields = {f.name for f in dataclasses.fields(RollModel)}
    for name in _DEG_FIELDS:
        if f"{name}_deg" in d:
            d[name] = math.radians(float(d.pop(f"{name}_deg")))
    unknown = sorted(set(d) - fields)
    if unknown:
        raise RiskInputError("roll_1dof", unknown, f"fields among {sorted(fields)}", "Remove or rename them.")
    return RollModel(**d)


def _rate_entry(rate_s, interval_s) -> dict:
    return {"rate_per_s": rate_s, "interval_per_s": list(interval_s), "rate_per_hour": 3600 * rate_s,
            "interval_per_hour": [3600 * interval_s[0], 3600 * interval_s[1]]}


def _records(model: RollModel, hours: float):
    n = max(1, int(math.ceil(hours * 3600.0 / model.record_s)))
    return [simulate_record(model, r) for r in range(n)]


def assess(model: RollModel, angle: float, method: str, hours: float, output, *, level: float | None = None,
           workers: int | None = None, scheduler: str | None = None, confidence: float = 0.95,
           curve: bool = False) -> dict:
    """Rate of exceeding ``angle`` [rad] by ``method`` from ``hours`` of simulation."""
    if method not in ("brute", "epot", "split-time"):
        raise RiskInputError("method", method, "brute, epot or split-time", "Use --method brute.")
    if not (math.isfinite(hours) and hours > 0):
        raise RiskInputError("hours", hours, "hours > 0", "Give --hours 100.")
    t0 = time.time()
    out: dict = {"method": method, "angle_deg": math.degrees(angle), "model": model.to_dict()}
    if method == "brute":
        n = max(1, int(math.ceil(hours * 3600.0 / model.record_s)))
        store = run_brute_force(model, BRUTE_ANGLES, n, output, workers=workers, scheduler=scheduler)
        b = brute_force_rates(store, confidence, realisations=np.arange(n))
        rates = b.roll
        j = int(np.argmin(np.abs(BRUTE_ANGLES - angle)))
        if abs(BRUTE_ANGLES[j] - angle) > 1e-9:
            raise RiskInputError("angle", math.degrees(angle), "an even angle in deg 2 .. 60 for brute force",
                                 "Brute force counts on a 2 deg grid: give e.g. --angle 30.")
        r = rates[j]
        out.update(_rate_entry(r.per_s, r.interval_per_s))
        out["data"] = {"hours_simulated": b.exposure_s / 3600.0, "realisations": b.n_realisations,
                       "upcrossings": r.count, "capsizes": b.capsize.count,
                       "dispersion_index": None if not math.isfinite(b.roll_dispersion[j]) else b.roll_dispersion[j]}
        out["capsize"] = b.capsize.to_dict()
        out["capsize_within_record"] = b.to_dict()["capsize_within_record"]
        out["quantity"] = "upcrossings of |roll| through the angle per unit exposure"
        if curve:
            out["curve"] = [[math.degrees(a), x.per_hour, *x.interval_per_hour] for a, x in zip(BRUTE_ANGLES, rates)]
    elif method == "epot":
        recs = _records(model, hours)
        f = fit_epot(recs, confidence=confidence)
        r, iv = f.rate(angle)
        out.update(_rate_entry(r, iv))
        out["fit"] = f.to_dict()
        out["data"] = {"hours_simulated": f.exposure_s / 3600.0, "realisations": len(recs),
                       "envelope_peaks_above_threshold": f.n_peaks}
        out["quantity"] = "envelope peaks (wave groups) above the angle per unit exposure"
        if curve:
            out["curve"] = [[math.degrees(a), 3600 * f.rate(a)[0], 3600 * f.rate(a)[1][0], 3600 * f.rate(a)[1][1]]
                            for a in BRUTE_ANGLES if f.threshold <= a < model.capsize_angle]
    else:
        recs = _records(model, hours)
        lvl = 0.5 * angle if level is None else float(level)
        up = upcrossing_states(recs, lvl)
        cr = critical_rates(model, up, angle)
        s = split_time_rate(model, recs, lvl, angle, upcrossings=up, critical=cr, confidence=confidence)
        out.update(_rate_entry(s.rate, s.interval))
        out["fit"] = s.to_dict()
        out["data"] = {"hours_simulated": s.exposure_s / 3600.0, "realisations": len(recs),
                       "upcrossings": s.n_upcrossings, "restarts": s.restarts}
        out["quantity"] = "upcrossings of |roll| through the angle per unit exposure"
        if curve:
            pts = []
            for a in BRUTE_ANGLES:
                if lvl + math.radians(2.0) <= a < model.capsize_angle:
                    c = critical_rates(model, up, a)
                    sa = split_time_rate(model, recs, lvl, a, upcrossings=up, critical=c, confidence=confidence)
                    pts.append([math.degrees(a), 3600 * sa.rate, 3600 * sa.interval[0], 3600 * sa.interval[1]])
            out["curve"] = pts
    out["compute_s"] = time.time() - t0
    if method != "brute" and output is not None:
        _store_result(output, model, method, out)
    return out


def _store_result(path, model: RollModel, method: str, result: dict) -> None:
    import h5py

    from seasim.risk.store import case_key

    key = case_key(model.to_dict(), BRUTE_ANGLES)
    with h5py.File(path, "a") as f:
        g = f.require_group(f"results/{key}/{method}")
        g.attrs[f"angle_{result['angle_deg']:.3f}_deg"] = json.dumps(result)
