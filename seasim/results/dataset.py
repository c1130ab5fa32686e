"""A simulation result as an ``xarray.Dataset`` with units and provenance.

Dimensions: time, axis (x, y, z), rotation (roll, pitch, yaw), force_model, extra.
Attributes: seasim/numpy/numba versions, the scenario text (if given), seed, the run
settings (JSON), the event that ended the run, whether it was interrupted.
"""

from __future__ import annotations

import json

import numpy as np
import xarray as xr

from seasim.results.units import attributes


def _versions() -> dict[str, str]:
    import numba

    import seasim

    return {"seasim": getattr(seasim, "__version__", "unknown"), "numpy": np.__version__,
            "numba": numba.__version__, "xarray": xr.__version__}


def _jsonable(value):
    if isinstance(value, dict):
        return {str(k): _jsonable(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_jsonable(v) for v in value]
    if isinstance(value, np.ndarray):
        return value.tolist()
    if isinstance(value, (np.floating, np.integer, np.bool_)):
        return value.item()
    return value


# force models whose extra states are internal (the radiation memory: tens of states, most
# of a file's size); other models' states (a tank's angle, a rudder moment) are results
INTERNAL_STATE_MODELS = ("radiation_state_space", "radiation_convolution")


def recorded_extra_states(state_names, extra_states: bool = False) -> list[int]:
    """Columns of the extra states a result file holds: every model's but those of
    ``INTERNAL_STATE_MODELS``, which only with ``extra_states``."""
    return [i for i, name in enumerate(state_names[12:], start=12)
            if extra_states or name.partition(":")[0] not in INTERNAL_STATE_MODELS]


def result_dataset(result, *, scenario_text: str = "", seed: int | None = None, extra_attrs: dict | None = None,
                   extra_states: bool = False) -> xr.Dataset:
    """The Dataset of a ``SimulationResult`` (SI units in attrs from ``seasim.results.units``);
    ``extra_states``: also the force models' internal states (see ``recorded_extra_states``)."""
    s = result.states
    sim = result.simulation
    data = {
        "position": (("time", "axis"), s[:, 0:3]),
        "attitude": (("time", "rotation"), s[:, 3:6]),
        "linear_velocity": (("time", "axis"), s[:, 6:9]),
        "angular_velocity": (("time", "rotation"), s[:, 9:12]),
        "force": (("time", "force_model", "axis"), result.loads[:, :, 0:3]),
        "moment": (("time", "force_model", "rotation"), result.loads[:, :, 3:6]),
    }
    coords = {"time": result.time, "axis": ["x", "y", "z"], "rotation": ["roll", "pitch", "yaw"],
              "force_model": list(result.force_names)}
    if result.deck_edge_immersion is not None:
        data["deck_edge_immersion"] = (("time",), result.deck_edge_immersion)
        data["wave_elevation_at_cg"] = (("time",), result.wave_elevation_at_cg)
    keep = recorded_extra_states(result.state_names, extra_states)
    if keep:
        data["extra_state"] = (("time", "extra"), s[:, keep])
        coords["extra"] = [result.state_names[i] for i in keep]
    ds = xr.Dataset({k: xr.Variable(dims, v, attrs=attributes(k)) for k, (dims, v) in data.items()},
                    coords=coords)
    for name in coords:
        ds[name].attrs.update(attributes(name))
    ds.attrs.update({
        "title": "seasim time-domain simulation",
        "versions": json.dumps(_versions()),
        "settings": json.dumps(_jsonable(sim.settings)),
        "event": result.event,
        "event_time_s": float(result.event_time) if result.event_time is not None else float("nan"),
        "interrupted": int(result.interrupted),
        "deck_edge_immersed": int(result.deck_edge_immersed),
        "steps_done": int(result.steps_done),
        "wall_time_s": float(result.wall_time),
        "scenario": scenario_text,
        "seed": -1 if seed is None else int(seed),
        "integrator": "classic RK4, fixed step, forces evaluated at every stage",
    })
    if extra_attrs:
        ds.attrs.update({k: (json.dumps(_jsonable(v)) if isinstance(v, (dict, list)) else v)
                         for k, v in extra_attrs.items()})
    return ds
