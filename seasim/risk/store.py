"""Results I/O: the per-realisation counts of a brute-force ensemble in HDF5, extendable.

One file holds any number of cases (a model in one sea state), each in the group
``cases/<key>``, key = the first 16 hex digits of the SHA-1 of the model's parameters
as JSON (attribute ``model``), so a run with the same model and angles finds its
realisations and adds only the missing ones. Datasets (first axis: realisation index,
resizable): ``done`` (bool), ``exposure_s``, ``capsized`` (bool),
``capsized_in_transient`` (bool), ``max_roll_rad``, ``roll_upcrossings`` and
``envelope_upcrossings`` (int64, one column per angle of ``angles_rad``).
A realisation is written together with its ``done`` flag, so an interrupted run leaves
no half-written row that counts.
"""

from __future__ import annotations

import hashlib
import json
from pathlib import Path

import numpy as np

from seasim.risk.errors import RiskInputError

__all__ = ["case_key", "CaseStore"]


def case_key(model_dict: dict, angles: np.ndarray) -> str:
    text = json.dumps({"model": model_dict, "angles": [round(float(a), 12) for a in angles]}, sort_keys=True)
    return hashlib.sha1(text.encode()).hexdigest()[:16]


class CaseStore:
    """The counts of one case in an HDF5 file (opened per call: safe to interrupt)."""

    FIELDS = {"exposure_s": np.float64, "capsized": bool, "capsized_in_transient": bool, "max_roll_rad": np.float64}

    def __init__(self, path, model_dict: dict, angles: np.ndarray):
        self.path = Path(path)
        self.model_dict = dict(model_dict)
        self.angles = np.asarray(angles, dtype=float)
        self.key = case_key(self.model_dict, self.angles)
        if self.path.suffix.lower() not in (".h5", ".hdf5"):
            raise RiskInputError("output", str(path), "a file name ending in .h5", "Use e.g. -o risk.h5.")

    def _group(self, f, create: bool):
        name = f"cases/{self.key}"
        if name in f:
            return f[name]
        if not create:
            return None
        g = f.create_group(name)
        g.attrs["model"] = json.dumps(self.model_dict, sort_keys=True)
        g.create_dataset("angles_rad", data=self.angles)
        g.create_dataset("done", shape=(0,), maxshape=(None,), dtype=bool, chunks=(4096,))
        for k, t in self.FIELDS.items():
            g.create_dataset(k, shape=(0,), maxshape=(None,), dtype=t, chunks=(4096,))
        for k in ("roll_upcrossings", "envelope_upcrossings"):
            g.create_dataset(k, shape=(0, self.angles.size), maxshape=(None, self.angles.size), dtype=np.int64,
                             chunks=(1024, self.angles.size))
        return g

    def done_mask(self) -> np.ndarray:
        import h5py

        if not self.path.exists():
            return np.zeros(0, dtype=bool)
        with h5py.File(self.path, "r") as f:
            g = self._group(f, False)
            return np.zeros(0, dtype=bool) if g is None else g["done"][...]

    def write(self, start: int, rows: dict) -> None:
        """Rows for realisations start, start + 1, ... (dict of arrays, same length)."""
        import h5py

        n = len(rows["exposure_s"])
        with h5py.File(self.path, "a") as f:
            g = self._group(f, True)
            end = start + n
            if g["done"].shape[0] < end:
                for name in ["done", *self.FIELDS, "roll_upcrossings", "envelope_upcrossings"]:
                    g[name].resize(end, axis=0)
            for k in self.FIELDS:
                g[k][start:end] = rows[k]
            g["roll_upcrossings"][start:end] = rows["roll_upcrossings"]
            g["envelope_upcrossings"][start:end] = rows["envelope_upcrossings"]
            g["done"][start:end] = True
            f.flush()

    def read(self) -> dict:
        """All done realisations: ``index`` and each dataset restricted to them."""
        import h5py

        if not self.path.exists():
            raise RiskInputError("output", str(self.path), "an existing results file", "Run the ensemble first.")
        with h5py.File(self.path, "r") as f:
            g = self._group(f, False)
            if g is None:
                raise RiskInputError("output", str(self.path), f"a case {self.key} in the file",
                                     "The file holds other models or angles; run this case into it first.")
            done = g["done"][...]
            out = {"index": np.nonzero(done)[0]}
            for k in [*self.FIELDS, "roll_upcrossings", "envelope_upcrossings"]:
                out[k] = g[k][...][done]
        return out
