"""Scenario files: read a TOML file into checked, SI-unit dataclasses.

    scenario = load_scenario("scenarios/kcs_head_seas.toml")

Every problem of a file is reported at once in one :class:`ScenarioError`
naming the file, the key, the value and the fix. Physically doubtful settings
(a time step above T_p/20, a steep regular wave, heave or pitch free without a
radiation model) give a :class:`ScenarioWarning`.
Checks that need the hull (GM, draft against the mesh) are done when the ship is
built, by :func:`seasim.scenario.build.build_ship`.
"""

from __future__ import annotations

import math
import tomllib
import warnings
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from seasim.scenario import tables
from seasim.scenario.schema import Problems, ScenarioError, check_table

KNOT = 1852.0 / 3600.0  # m/s per knot
MAX_SEED = 2 ** 63 - 1  # seeds and realisation indices are stored as 64-bit integers
MAX_SCENARIO_BYTES = 10_000_000  # a scenario is a short text file; a table spectrum fits easily


class ScenarioWarning(UserWarning):
    """A setting that is allowed but physically doubtful."""


@dataclass(frozen=True)
class ShipSpec:
    hull: str
    resolution: str = "3k"
    loading: str = ""
    draft: float | None = None
    trim: float | None = None
    kg: float | None = None
    lcg: float | None = None
    kxx: float | None = None
    kyy: float | None = None
    kzz: float | None = None
    gm: float | None = None
    base_dir: Path = Path(".")


@dataclass(frozen=True)
class WaveSystemSpec:
    spectrum: str
    hs: float | None
    tp: float | None
    tz: float | None
    t1: float | None
    gamma: float
    lambda_shape: float
    hs2: float | None
    tp2: float | None
    lambda2_shape: float
    omega: tuple[float, ...] | None
    density: tuple[float, ...] | None
    direction: float  # rad, where the waves travel to, relative to the first system
    spreading: str
    spreading_exponent: float


@dataclass(frozen=True)
class SeaSpec:
    kind: str
    seed: int = 0
    realisation: int = 0
    components: int | None = None  # None: from the run length (spectra.choose_grid)
    directions: int = 1
    rayleigh_amplitudes: bool = False
    frequency_grid: str = "auto"
    ramp_duration: float = 0.0
    depth: float = math.inf
    systems: tuple[WaveSystemSpec, ...] = ()
    height: float | None = None
    length: float | None = None
    period: float | None = None
    direction: float = 0.0


@dataclass(frozen=True)
class RunSpec:
    speed: float = 0.0  # m/s
    heading: float = math.pi  # rad, relative to the waves: pi = head seas
    duration: float = 600.0
    dt: float = 0.1
    dofs: tuple[str, ...] = tables.DOF_NAMES
    initial_roll: float = 0.0
    forces: tuple[str, ...] = tables.DEFAULT_FORCES
    capsize_roll: float = math.radians(70.0)  # rad
    record_every: int = 1


@dataclass(frozen=True)
class OutputSpec:
    directory: str = "out"
    hdf5: bool = True
    plots: bool = True
    rrd: bool = False
    mcap: bool = False
    extra_states: bool = False


@dataclass(frozen=True)
class Scenario:
    source: str
    title: str
    description: str
    ship: ShipSpec
    sea: SeaSpec
    run: RunSpec
    outputs: OutputSpec
    force_settings: dict[str, dict[str, Any]] = field(default_factory=dict)
    raw: dict[str, Any] = field(default_factory=dict, repr=False, compare=False)

    def summary(self) -> dict[str, Any]:
        """The scenario in the user's units, for reports and provenance."""
        return self.raw


def load_scenario(path: str | Path) -> Scenario:
    """Read and check a scenario file."""
    path = Path(path)
    if not path.is_file():
        raise FileNotFoundError(f"scenario file not found: {path}")
    if path.stat().st_size > MAX_SCENARIO_BYTES:
        raise ScenarioError(str(path), [f"the file is {path.stat().st_size:,} bytes: a scenario is a short text "
                                        f"file (at most {MAX_SCENARIO_BYTES:,} bytes); check the file name"])
    raw = path.read_bytes()
    try:
        text = raw.decode("utf-8")
    except UnicodeDecodeError as exc:
        line = raw[:exc.start].count(b"\n") + 1
        raise ScenarioError(str(path), [f"not UTF-8 text: byte 0x{raw[exc.start]:02x} on line {line} cannot be "
                                        "decoded; save the file as UTF-8 (TOML files are UTF-8)"]) from None
    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        raise ScenarioError(str(path), [f"not valid TOML: {exc}"]) from None
    except RecursionError:
        raise ScenarioError(str(path), ["not a usable TOML file: arrays or tables are nested too deeply to read; "
                                        "a scenario needs at most a few levels"]) from None
    return parse_scenario(data, source=str(path), base_dir=path.parent)


def parse_scenario(data: dict[str, Any], *, source: str = "<scenario>", base_dir: Path = Path(".")) -> Scenario:
    """Check a scenario given as a dict (the parsed TOML)."""
    problems = Problems(source)
    p = problems.items
    top = check_table(data, tables.TOP_LEVEL, "top level:", p, subtables=("ship", "sea", "run", "outputs", "forces"))
    for name in ("ship", "sea"):
        if name not in data:
            p.append(f"missing table [{name}]: every scenario needs [ship] and [sea]")
    ship = check_table(data.get("ship", {}), tables.SHIP, "[ship]", p)
    sea = check_table(data.get("sea", {}), tables.SEA, "[sea]", p, subtables=("system",))
    run = check_table(data.get("run", {}), tables.RUN, "[run]", p)
    outputs = check_table(data.get("outputs", {}), tables.OUTPUTS, "[outputs]", p)

    force_settings = _check_forces(data.get("forces", {}), run, p)
    systems = _check_systems(sea, p) if sea else []
    _check_sea_kind(sea, systems, p)
    _check_ship(ship, data.get("ship", {}), p)
    for key in ("seed", "realisation"):
        value = sea.get(key) if isinstance(sea, dict) else None
        if isinstance(value, int) and value > MAX_SEED:
            p.append(f"[sea] {key} = {value}: larger than 2^63 - 1 = {MAX_SEED}, which the result file "
                     f"cannot store; use a smaller {key}")
    problems.raise_if_any()

    ship_spec = ShipSpec(
        hull=ship["hull"],
        resolution=ship["resolution"],
        loading=ship["loading"],
        draft=ship["draft_m"],
        trim=ship["trim_m"],
        kg=ship["kg_m"],
        lcg=ship["lcg_m"],
        kxx=ship["kxx_m"],
        kyy=ship["kyy_m"],
        kzz=ship["kzz_m"],
        gm=ship["gm_m"],
        base_dir=Path(base_dir),
    )
    sea_spec = SeaSpec(
        kind=sea["kind"],
        seed=sea["seed"],
        realisation=sea["realisation"],
        components=sea["components"],
        directions=sea["directions"],
        rayleigh_amplitudes=sea["rayleigh_amplitudes"],
        frequency_grid=sea["frequency_grid"],
        ramp_duration=sea["ramp_s"],
        depth=sea["depth_m"],
        systems=tuple(systems),
        height=sea["height_m"],
        length=sea["length_m"],
        period=sea["period_s"],
        direction=math.radians(sea["direction_deg"]),
    )
    run_spec = RunSpec(
        speed=run["speed_kn"] * KNOT,
        heading=math.radians(run["heading_deg"]),
        duration=run["duration_s"],
        dt=run["dt_s"],
        dofs=tuple(run["dofs"]),
        initial_roll=math.radians(run["initial_roll_deg"]),
        forces=tuple(run["forces"]),
        capsize_roll=math.radians(run["capsize_roll_deg"]),
        record_every=run["record_every"],
    )
    _warn_doubtful(sea_spec, run_spec, source)
    _warn_incomplete_model(run_spec, source)
    return Scenario(
        source=source,
        title=top.get("title") or "",
        description=top.get("description") or "",
        ship=ship_spec,
        sea=sea_spec,
        run=run_spec,
        outputs=OutputSpec(**outputs),
        force_settings=force_settings,
        raw=data,
    )


def _check_forces(raw: Any, run: dict[str, Any], p: list[str]) -> dict[str, dict[str, Any]]:
    """Check the [forces.<name>] tables; return {name: {key: value}} of the keys given."""
    if not isinstance(raw, dict):
        p.append(f"[forces] must be a table of [forces.<name>] tables, got {raw!r}")
        return {}
    selected = run.get("forces") or list(tables.DEFAULT_FORCES)
    out: dict[str, dict[str, Any]] = {}
    for name, table in raw.items():
        if name not in tables.FORCE_TABLES:
            p.append(f"[forces.{name}]: no force model named '{name}'; known: {', '.join(tables.FORCE_NAMES)}")
            continue
        if name not in selected:
            p.append(f"[forces.{name}] is set but '{name}' is not in [run] forces = {selected}: add it there "
                     "or remove the table")
            continue
        checked = check_table(table, tables.FORCE_TABLES[name], f"[forces.{name}]", p)
        if isinstance(table, dict):
            out[name] = {k: checked[k] for k in table if k in checked}
            if name == "anti_roll_tank":
                from seasim.forces.anti_roll_tank import settings_mode
                from seasim.forces.base import ForceSettingError
                try:
                    settings_mode(table)
                except ForceSettingError as exc:
                    p.append(str(exc))
    for name in tables.DATABASE_FORCES:
        if name in selected:
            # the ship's own database unless a file is named (resolved when the ship is built)
            out.setdefault(name, {}).setdefault("database", "library")
    rd = out.get("roll_damping", {})
    model = rd.get("model", "fraction_of_critical")
    ikeda_only = ("roll_amplitude_deg", "bilge_keel_length_m", "bilge_keel_breadth_m", "out_of_range")
    wrong = {"fraction_of_critical": ("b1_Nms", "b2_Nms2", "b3_Nms3") + ikeda_only,
             "polynomial": ("zeta", "a44_kgm2") + ikeda_only,
             "ikeda": ("zeta", "b1_Nms", "b2_Nms2", "b3_Nms3")}[model]
    for key in wrong:
        if key in rd:
            p.append(f"[forces.roll_damping] {key} = {rd[key]!r} does not apply to model = \"{model}\"; remove it "
                     "or change the model")
    return out


_PERIODS_NEEDED = {
    "jonswap": (("tp_s",), "hs_m and tp_s"),
    "pierson-moskowitz": (("tp_s", "tz_s"), "hs_m and one of tp_s or tz_s"),
    "bretschneider": (("tp_s", "tz_s"), "hs_m and one of tp_s or tz_s"),
    "ittc": (("t1_s",), "hs_m and t1_s (the ITTC spectrum is defined by the mean period)"),
    "ochi-hubble": (("tp_s",), "hs_m, tp_s (swell part) and hs2_m, tp2_s (wind-sea part)"),
}


def _check_systems(sea: dict[str, Any], p: list[str]) -> list[WaveSystemSpec]:
    raw = sea.get("system", [])
    if isinstance(raw, dict):
        raw = [raw]
    if not isinstance(raw, list):
        p.append("[[sea.system]] must be an array of tables: write each wave system as [[sea.system]]")
        return []
    out = []
    for i, table in enumerate(raw, start=1):
        where = f"[[sea.system]] #{i}"
        s = check_table(table, tables.SYSTEM, where, p)
        if not s or "spectrum" not in s:
            continue
        name = s["spectrum"]
        if name == "table":
            om, de = s.get("omega_rad_s"), s.get("density_m2s")
            if om is None or de is None:
                p.append(f"{where} spectrum = \"table\" needs omega_rad_s and density_m2s (two lists of equal length)")
            elif len(om) != len(de) or len(om) < 2:
                p.append(f"{where} omega_rad_s has {len(om)} values and density_m2s {len(de)}: "
                         "give two lists of equal length, at least 2 values")
            elif any(b <= a for a, b in zip(om, om[1:])) or min(om) < 0 or min(de) < 0:
                p.append(f"{where} omega_rad_s must increase strictly from >= 0 and density_m2s must be >= 0")
        else:
            needed, text = _PERIODS_NEEDED[name]
            given = [k for k in ("tp_s", "tz_s", "t1_s") if k in table]
            if "hs_m" not in table:
                p.append(f"{where} spectrum = \"{name}\" needs {text}; hs_m is missing: set hs_m = 7.0 (m)")
            if not any(k in table for k in needed):
                p.append(f"{where} spectrum = \"{name}\" needs {text}; set e.g. {needed[0]} = 12.0 (s)")
            elif name == "ittc" and len(given) > 1:
                p.append(f"{where} spectrum = \"ittc\" takes t1_s only (got {', '.join(given)})")
            elif name == "ochi-hubble" and ("hs2_m" not in table or "tp2_s" not in table):
                p.append(f"{where} spectrum = \"ochi-hubble\" needs {text}: set hs2_m = 3.0 and tp2_s = 7.0")
            elif len(given) > 1:
                p.append(f"{where} gives {', '.join(given)}: give exactly one period, they are related by the "
                         "spectrum's shape")
        out.append(
            WaveSystemSpec(
                spectrum=name,
                hs=s.get("hs_m"),
                tp=s.get("tp_s"),
                tz=s.get("tz_s"),
                t1=s.get("t1_s"),
                gamma=s["gamma"],
                lambda_shape=s["lambda_shape"],
                hs2=s.get("hs2_m"),
                tp2=s.get("tp2_s"),
                lambda2_shape=s["lambda2_shape"],
                omega=tuple(s["omega_rad_s"]) if s.get("omega_rad_s") else None,
                density=tuple(s["density_m2s"]) if s.get("density_m2s") else None,
                direction=math.radians(s["direction_deg"]),
                spreading=s["spreading"],
                spreading_exponent=s["spreading_exponent"],
            )
        )
    return out


def _check_sea_kind(sea: dict[str, Any], systems: list, p: list[str]) -> None:
    if not sea or "kind" not in sea:
        return
    kind = sea["kind"]
    regular_keys = [k for k in ("height_m", "length_m", "period_s") if sea.get(k) is not None]
    if kind == "irregular":
        if not sea.get("system"):
            p.append('[sea] kind = "irregular" needs at least one [[sea.system]] table, e.g.\n'
                     '      [[sea.system]]\n      spectrum = "jonswap"\n      hs_m = 7.0\n      tp_s = 12.0')
        if regular_keys:
            p.append(f"[sea] {', '.join(regular_keys)} describe a regular wave but kind = \"irregular\": "
                     "remove them or set kind = \"regular\"")
    elif kind == "regular":
        if sea.get("system"):
            p.append('[sea] kind = "regular" takes height_m and length_m (or period_s), not [[sea.system]]')
        if sea.get("height_m") is None:
            p.append('[sea] kind = "regular" needs height_m: set height_m = 8.4 (m, crest to trough)')
        n_len = sum(sea.get(k) is not None for k in ("length_m", "period_s"))
        if n_len != 1:
            p.append("[sea] a regular wave needs exactly one of length_m or period_s "
                     f"(got {n_len}): they are related by the dispersion relation")
    elif kind == "calm":
        if sea.get("system") or regular_keys:
            p.append('[sea] kind = "calm" takes no wave systems or wave height: remove them or change kind')


def _check_ship(ship: dict[str, Any], raw: Any, p: list[str]) -> None:
    if not ship or "hull" not in ship:
        return
    if not ship.get("loading"):
        raw = raw if isinstance(raw, dict) else {}
        missing = [k for k in ("draft_m", "kg_m", "kxx_m", "kyy_m", "kzz_m") if k not in raw]
        if missing:
            p.append(
                f"[ship] without loading = \"<name>\" the loading condition must be given in full; missing "
                f"{', '.join(missing)}: name a library loading condition (seasim hull info {ship['hull']}) "
                "or give them"
            )
    kg, draft = ship.get("kg_m"), ship.get("draft_m")
    if kg is not None and draft is not None and kg > 4.0 * draft:
        p.append(f"[ship] kg_m = {kg} is more than 4 times draft_m = {draft}: no ship is stable like that; "
                 "check the units and the reference (KG is measured from the keel)")


def missing_radiation(run: RunSpec) -> list[str]:
    """The free DOFs (heave, pitch) that have no radiation model in ``run.forces``."""
    if any(f in run.forces for f in tables.RADIATION_FORCES):
        return []
    return [d for d in ("heave", "pitch") if d in run.dofs]


def _warn_incomplete_model(run: RunSpec, source: str) -> None:
    """Heave or pitch free without radiation: say what is missing and what it does."""
    free = missing_radiation(run)
    if not free:
        return
    diffraction = "" if "diffraction" in run.forces else (
        " Diffraction is left out too: the wave forces are Froude-Krylov only, without the scattered-wave part.")
    warnings.warn(
        f"{source}: [run] forces = {list(run.forces)} has no radiation model while {' and '.join(free)} "
        f"{'is' if len(free) == 1 else 'are'} free: heave and pitch get no added mass and no wave (radiation) "
        "damping, so their resonant response is too large and lightly damped, and the roll added inertia A44 "
        "is missing from the roll period and from a fraction-of-critical roll damping. The heave and pitch "
        "motions modulate GM, so parametric roll comes out wrong too." + diffraction + " Add "
        '"radiation_state_space" (and "diffraction") to [run] forces: they use the ship\'s own database '
        '(database = "library") unless a file is named.', ScenarioWarning, stacklevel=3)


def _warn_doubtful(sea: SeaSpec, run: RunSpec, source: str) -> None:
    periods = []
    for s in sea.systems:
        periods += [t for t in (s.tp, s.tz, s.t1) if t]
    if sea.kind == "regular":
        if sea.period is not None:
            periods.append(sea.period)
        elif sea.length is not None:
            periods.append(math.sqrt(2 * math.pi * sea.length / 9.80665))
        if sea.length is not None and sea.height is not None and sea.height / sea.length > 1 / 10:
            warnings.warn(f"{source}: [sea] height_m / length_m = {sea.height / sea.length:.3f} > 1/10: a very "
                          "steep wave (breaking at 1/7); linear wave kinematics are doubtful", ScenarioWarning,
                          stacklevel=3)
    if periods and run.dt > min(periods) / 20:
        warnings.warn(f"{source}: [run] dt_s = {run.dt} is larger than T/20 = {min(periods) / 20:.3f} s for the "
                      "shortest period given; reduce dt_s for an accurate RK4 solution", ScenarioWarning,
                      stacklevel=3)
    if sea.ramp_duration > run.duration:
        warnings.warn(f"{source}: [sea] ramp_s = {sea.ramp_duration:g} s is longer than [run] duration_s = "
                      f"{run.duration:g} s: the waves never reach their full height", ScenarioWarning, stacklevel=3)
    if run.duration / run.dt > 5e7:
        raise ScenarioError(source, [f"[run] duration_s / dt_s = {run.duration / run.dt:.3g} steps: too many; "
                                     "shorten the run or increase dt_s"])
