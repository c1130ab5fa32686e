"""The scenario reference (docs/scenario-reference.md), generated from the schema.

    python -m seasim.scenario.reference > docs/scenario-reference.md

Every key of every table with its type, unit, default and allowed values comes from
:mod:`seasim.scenario.tables`; the hulls that ``database = "library"`` finds shipped
from the files in ``seasim/data/bem/``; the result file's variables from
:mod:`seasim.results.units`. A test checks that the committed file equals a fresh
generation, so the document cannot drift from the code.
"""

from __future__ import annotations

import math
import sys

import h5py

from seasim.scenario import tables
from seasim.scenario.schema import Field

_TYPES = {bool: "true/false", int: "integer", float: "number", str: "string", list: "list"}
_UNIT_SUFFIXES = (("_kgm2_s", "kg m^2/s"), ("_kgm2", "kg m^2"), ("_kg_m3", "kg/m^3"), ("_Nms3", "N m s^3"),
                  ("_Nms2", "N m s^2"), ("_Nms", "N m s"), ("_Nm_s", "N m/s"), ("_Nm", "N m"), ("_m2s", "m^2 s/rad"),
                  ("_rad_s", "rad/s"), ("_deg", "deg"), ("_kn", "knots"), ("_m", "m"), ("_s", "s"))


def unit_of(key: str) -> str:
    """The unit a key's name carries (``_m``, ``_s``, ``_deg`` ...), or "-" for none."""
    for suffix, unit in _UNIT_SUFFIXES:
        if key.endswith(suffix):
            return unit
    return "-"


def _value(v) -> str:
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, float) and math.isinf(v):
        return "inf"
    if isinstance(v, str):
        return f'"{v}"'
    if isinstance(v, list):
        return "[" + ", ".join(_value(x) for x in v) + "]"
    return str(v)


def _allowed(f: Field) -> str:
    if f.choices:
        return ", ".join(f'"{c}"' for c in f.choices)
    parts = []
    if f.minimum is not None:
        parts.append(f"{'>' if f.exclusive_minimum else '>='} {f.minimum:g}")
    if f.maximum is not None:
        parts.append(f"<= {f.maximum:g}")
    return ", ".join(parts)


def _cell(text: str) -> str:
    return text.replace("|", "\\|").replace("\n", " ")


def table_markdown(fields: dict[str, Field]) -> str:
    """One markdown table: key, type, unit, default, allowed values, meaning."""
    rows = ["| key | type | unit | default | allowed | meaning |", "|---|---|---|---|---|---|"]
    for key, f in fields.items():
        kind = _TYPES.get(f.kind, f.kind.__name__)
        if f.kind is list and f.item is not None:
            kind = f"list of {_TYPES.get(f.item, f.item.__name__)}"
        default = "**required**" if f.required else (_value(f.default) if f.default is not None else "(none)")
        rows.append(f"| `{key}` | {kind} | {unit_of(key)} | {_cell(default)} | {_cell(_allowed(f))} | "
                    f"{_cell(f.doc)} |")
    return "\n".join(rows)


def shipped_databases() -> list[dict]:
    """hull, resolution, loading, KG, LCG, trim of each database in seasim/data/bem/."""
    from seasim.radiation.database import shipped_dir

    out = []
    for p in sorted(shipped_dir().glob("*.h5")):
        with h5py.File(p, "r") as f:
            a = {k: f.attrs[k] for k in ("hull", "resolution", "loading", "kg_m", "lcg_m", "trim_m") if k in f.attrs}
        out.append({"file": p.name, **{k: (v.decode() if isinstance(v, bytes) else v) for k, v in a.items()}})
    return out


def scenario_reference() -> str:
    """The whole reference as markdown."""
    from seasim.results.units import COORDINATES, VARIABLES

    out = ["# Scenario reference", "",
           "Generated from the schema (`seasim/scenario/tables.py`) by "
           "`python -m seasim.scenario.reference > docs/scenario-reference.md`; a test checks that this file "
           "matches the code. Units are in the key names (`_m`, `_s`, `_kn`, `_deg`); inside seasim everything is "
           "SI and radians. `seasim validate SCENARIO` checks a file against this schema and reports every "
           "problem at once.", ""]
    sections = [("Top level", tables.TOP_LEVEL, ""),
                ("[ship]", tables.SHIP, "The ship: a library hull (`seasim hull list`) and a loading condition "
                 "(`seasim hull info HULL`), any key below overriding the loading."),
                ("[sea]", tables.SEA, "The sea: irregular (one or more `[[sea.system]]` tables), regular (one "
                 "wave) or calm."),
                ("[[sea.system]]", tables.SYSTEM, "One wave system of an irregular sea (repeat the table for "
                 "several: wind sea and swell)."),
                ("[run]", tables.RUN, ""),
                ("[outputs]", tables.OUTPUTS, "")]
    for title, fields, text in sections:
        out += [f"## {title}", ""] + ([text, ""] if text else []) + [table_markdown(fields), ""]
    out += ["## Force models", "",
            "`[run] forces` lists the force models summed in the equations of motion. The default is the complete "
            "model: " + ", ".join(f"`{n}`" for n in tables.DEFAULT_FORCES) + ". A scenario that leaves out "
            "radiation while heave or pitch is free is warned: heave and pitch then have no added mass and no wave "
            "damping.", "", "| force | needs |", "|---|---|"]
    out += [f"| `{n}` | {_cell(tables.FORCE_NEEDS[n])} |" for n in tables.FORCE_NAMES]
    out += ["", "Settings of each force model go in a `[forces.<name>]` table (only for a force listed in "
            "`[run] forces`).", ""]
    for name in tables.FORCE_NAMES:
        fields = tables.FORCE_TABLES[name]
        out += [f"### [forces.{name}]", ""]
        out += [table_markdown(fields), ""] if fields else ["No settings.", ""]
    out += ["## `database = \"library\"`", "", tables.LIBRARY_DATABASE[0].upper() + tables.LIBRARY_DATABASE[1:] +
            ". Shipped with seasim:", "", "| file | hull | resolution | loading | KG, m | LCG, m | trim, m |",
            "|---|---|---|---|---|---|---|"]
    for d in shipped_databases():
        out.append(f"| `{d['file']}` | {d.get('hull', '')} | {d.get('resolution', '')} | {d.get('loading', '')} | "
                   f"{d.get('kg_m', math.nan):.3f} | {d.get('lcg_m', math.nan):.3f} | {d.get('trim_m', math.nan):.2f} |")
    out += ["", "Any other hull, loading condition, mesh resolution or G (a `kg_m` or `lcg_m` of the scenario) has "
            "another cache key: its database is computed by Capytaine before the first run (minutes; `seasim "
            "validate` says how long and where it will be saved) and found in the user cache afterwards. `seasim "
            "bem SCENARIO` computes it ahead.", "",
            "## The result file (`seasim run -o FILE.h5`)", "",
            "An HDF5 file written by xarray (`xarray.open_dataset(FILE)` reads it back, or "
            "`seasim.results.read_result`). SI units and radians throughout; each variable's `units` and "
            "`long_name` attributes say so. The roll angle is `ds.attitude.sel(rotation=\"roll\")`, in rad "
            "(`numpy.degrees` for degrees); heave is `ds.position.sel(axis=\"z\")`, the height of G in the earth "
            "frame (its first sample is the calm-water equilibrium).", "",
            "| variable | units | meaning |", "|---|---|---|"]
    out += [f"| `{k}` | {u} | {_cell(d)} |" for k, (u, d) in VARIABLES.items()]
    out += ["", "| coordinate | values |", "|---|---|"]
    out += [f"| `{k}` | {_cell(d)} |" for k, (_, d) in COORDINATES.items()]
    out += ["", "Root attributes: the scenario text, the seed, the run settings (JSON), the event that ended the run "
            "(`completed`, `capsized`, ...), versions, the integrator.", ""]
    return "\n".join(out)


if __name__ == "__main__":  # pragma: no cover
    sys.stdout.write(scenario_reference())
