"""Verification of the criteria the paper's way: criteria vs simulation, case by case.

For one scenario's ship, at its speed in head seas (Shin, Belenky et al. 2004, Tables 9 and 15):

1. Regular waves of one height (ABS design height, Table 14, for lambda = L) at wave
   frequencies chosen so that the encounter frequency spans the principal resonance
   omega_e = 2 omega_m (ratios ``encounter_ratios`` of 2 omega_m). For each: the criteria
   (Mathieu p, q from the hull's GM_min/GM_max on that wave by the mesh method; the exact
   damped threshold on delta_bar and the Floquet growth exponent; eq 25 frequency
   condition; verdict = both conditions) and the time-domain simulation of the same
   wave (nonlinear Froude-Krylov; a wave steeper than 0.9 x Miche's H/lambda = 1/7 is
   lowered to that steepness, for criteria and simulation alike), started at the scenario's initial roll: the steady roll
   amplitude = max |roll| over the last third of the run, parametric roll = that
   amplitude above ``roll_threshold`` (default 5 deg) AND above the initial roll (it grew).
2. Irregular long-crested head seas (Bretschneider, Hs = that wave height, modal period
   = the period of the regular wave at exact resonance): a small ensemble; parametric
   roll = some realisation's max |roll| over ``roll_threshold``.

The criteria use the same damping ratio and the same roll inertia as the simulation
(the scenario's fraction-of-critical zeta, default 0.05, and omega_0 = sqrt(g GM_0)/kxx:
no added inertia without a radiation model), so a disagreement is the criteria's
idealisation (linear Mathieu, harmonic GM) against the nonlinear simulation.
SI and rad inside; deg and kn only in the tables.
"""

from __future__ import annotations

import copy
import json
import math
from dataclasses import asdict, dataclass, field
from pathlib import Path

import numpy as np

from seasim.ensemble.errors import EnsembleInputError
from seasim.ensemble.runner import run_ensemble

G = 9.80665
DEFAULT_RATIOS = (0.8, 0.9, 1.0, 1.1, 1.2)  # omega_e / (2 omega_m)
#: regular waves steeper than this fraction of the Miche limit H/lambda = 1/7 are lowered to it
STEEPNESS_CAP = 0.9 / 7.0
KNOT = 1852.0 / 3600.0


@dataclass
class RegularCase:
    """One wave frequency: criteria vs simulation (SI, rad)."""

    omega_w: float
    wave_length: float
    wave_height: float
    omega_e: float
    encounter_ratio: float        # omega_e / (2 omega_m)
    gm_min: float
    gm_max: float
    p: float
    q: float
    delta_bar: float
    threshold: float              # exact damped threshold on delta_bar
    growth_exponent: float
    frequency_condition: bool
    criteria_susceptible: bool
    steady_amplitude: float = math.nan
    max_roll: float = math.nan
    simulated_parametric_roll: bool | None = None
    event: str = ""
    error: str = ""

    @property
    def agree(self) -> bool | None:
        if self.simulated_parametric_roll is None:
            return None
        return self.criteria_susceptible == self.simulated_parametric_roll


@dataclass
class Verification:
    hull: str
    scenario: str
    speed: float
    zeta: float
    omega_0: float
    omega_m: float
    abs_first_check_susceptible: bool
    abs_susceptible: bool
    roll_threshold: float
    initial_roll: float
    regular_duration: float
    cases: list = field(default_factory=list)
    irregular_tp: float = math.nan
    irregular_hs: float = math.nan
    irregular_max_roll: list = field(default_factory=list)
    irregular_failed: int = 0
    irregular_duration: float = 0.0

    @property
    def irregular_parametric_roll(self) -> bool | None:
        good = [m for m in self.irregular_max_roll if math.isfinite(m)]
        return None if not good else bool(max(good) > self.roll_threshold)

    def to_dict(self) -> dict:
        d = asdict(self)
        d["cases"] = [dict(asdict(c), agree=c.agree) for c in self.cases]
        d["irregular_parametric_roll"] = self.irregular_parametric_roll
        d["summary"] = self.summary_row()
        return d

    def summary_row(self) -> dict:
        sim = [c for c in self.cases if c.simulated_parametric_roll is not None]
        return {"hull": self.hull, "speed_kn": round(self.speed / KNOT, 2),
                "abs_susceptible": self.abs_susceptible,
                "criteria_susceptible_cases": f"{sum(c.criteria_susceptible for c in self.cases)}/{len(self.cases)}",
                "simulated_pr_cases": f"{sum(bool(c.simulated_parametric_roll) for c in sim)}/{len(sim)}",
                "agreement_cases": f"{sum(bool(c.agree) for c in sim)}/{len(sim)}",
                "max_regular_roll_deg": round(math.degrees(max((c.max_roll for c in sim), default=math.nan)), 2),
                "irregular_max_roll_deg": round(math.degrees(max(self.irregular_max_roll, default=math.nan)), 2),
                "irregular_pr": self.irregular_parametric_roll}

    def table9_markdown(self) -> str:
        lines = [f"**{self.hull}**, {self.speed / KNOT:.1f} kn head seas, zeta = {self.zeta:.3g}, "
                 f"omega_0 = {self.omega_0:.4f} rad/s, omega_m = {self.omega_m:.4f} rad/s, "
                 f"h = {self.cases[0].wave_height:.2f} m, {self.regular_duration:.0f} s runs", "",
                 "| omega_w rad/s | lambda m | H m | omega_e/2omega_m | p | q | delta_bar | threshold | criteria | "
                 "steady amp deg | simulated PR | agree |", "|" + "---|" * 12]
        for c in self.cases:
            sim = "error" if c.error else ("yes" if c.simulated_parametric_roll else "no")
            lines.append(f"| {c.omega_w:.4f} | {c.wave_length:.1f} | {c.wave_height:.2f} | {c.encounter_ratio:.2f} | {c.p:.4f} | {c.q:.4f} | "
                         f"{c.delta_bar:.4f} | {c.threshold:.4f} | {'susceptible' if c.criteria_susceptible else 'no'} | "
                         f"{math.degrees(c.steady_amplitude):.2f} | {sim} | "
                         f"{'-' if c.agree is None else ('yes' if c.agree else 'NO')} |")
        return "\n".join(lines)


def table15_markdown(results) -> str:
    """The Table 15-style summary of several verifications."""
    lines = ["| ship | speed kn | ABS criteria | regular: criteria susceptible | regular: simulated PR | "
             "regular: agree | max regular roll deg | irregular max roll deg | irregular PR |", "|" + "---|" * 9]
    for v in results:
        r = v.summary_row()
        pr = {None: "-", True: "yes", False: "no"}[r["irregular_pr"]]
        lines.append(f"| {r['hull']} | {r['speed_kn']:g} | {'susceptible' if r['abs_susceptible'] else 'not susceptible'}"
                     f" | {r['criteria_susceptible_cases']} | {r['simulated_pr_cases']} | {r['agreement_cases']} | "
                     f"{r['max_regular_roll_deg']:.1f} | {r['irregular_max_roll_deg']:.1f} | {pr} |")
    return "\n".join(lines)


def _zeta_of(scenario) -> float:
    s = scenario.force_settings.get("roll_damping", {})
    if "roll_damping" not in scenario.run.forces:
        return 0.0
    if s.get("model", "fraction_of_critical") != "fraction_of_critical":
        raise EnsembleInputError("[forces.roll_damping] model", s.get("model"), "'fraction_of_critical'",
                                 "verify compares with the Mathieu criteria, which take one damping ratio zeta.")
    return float(s.get("zeta", 0.05))


def wave_frequency_for_encounter(omega_e: float, speed: float) -> float:
    """Head seas: omega_e = omega + omega^2 U / g, solved for omega (rad/s)."""
    if speed <= 0:
        return omega_e
    a = speed / G
    return (-1.0 + math.sqrt(1.0 + 4.0 * a * omega_e)) / (2.0 * a)


def verify_scenario(scenario, *, encounter_ratios=DEFAULT_RATIOS, regular_duration: float = 600.0,
                    n_irregular: int = 3, irregular_duration: float = 600.0, irregular_components: int = 200,
                    roll_threshold: float = math.radians(5.0),
                    resolution: str | None = "1k", dofs=("heave", "roll", "pitch"),
                    wave_height: float | None = None, output_dir, workers: int | None = None,
                    scheduler: str | None = None, progress=True) -> Verification:
    """Criteria then simulation for the scenario's ship at its speed, head seas (see the module text).

    irregular_components: wave components of the irregular sea (the scenario's count is replaced).
    resolution / dofs: override the scenario's mesh and degrees of freedom (None keeps them).
    wave_height [m]: of the regular waves and Hs of the irregular sea (default: the ABS
    design height of Table 14 for lambda = L, as the criteria take it).
    Files: output_dir/verify_regular.h5 and verify_irregular.h5 (resumable ensembles)."""
    import spectra
    from seasim.criteria.hull_based import check_ship_abs, hull_gm_range
    from seasim.criteria.mathieu import mathieu_parameters
    from seasim.criteria.susceptibility_check import evaluate_check
    from seasim.scenario.model import parse_scenario
    from seasim.ship import ship_from_spec

    ratios = [float(r) for r in encounter_ratios]
    if not ratios or any(not (0.3 <= r <= 3.0) for r in ratios):
        raise EnsembleInputError("encounter_ratios", encounter_ratios, "values in [0.3, 3] of 2 omega_m",
                                 "Give e.g. 0.8 0.9 1 1.1 1.2.")
    for name, v in (("regular_duration", regular_duration), ("irregular_duration", irregular_duration),
                    ("roll_threshold", roll_threshold)):
        if not (math.isfinite(v) and v > 0):
            raise EnsembleInputError(name, v, "a value > 0", "Give a positive duration (s) / angle.")
    raw = copy.deepcopy(scenario.raw)
    raw.setdefault("run", {})["heading_deg"] = 180.0
    if resolution is not None:
        raw.setdefault("ship", {})["resolution"] = resolution
    if dofs is not None:
        raw["run"]["dofs"] = list(dofs)
    initial_roll_deg = float(raw["run"].get("initial_roll_deg", 0.0)) or 2.0
    raw["run"]["initial_roll_deg"] = initial_roll_deg
    base = parse_scenario(raw, source=scenario.source, base_dir=Path(scenario.ship.base_dir))
    ship = ship_from_spec(base.ship, source=base.source)
    speed = base.run.speed
    zeta = _zeta_of(base)
    common = dict(gm_calm=ship.gm, beam=ship.hull.beam, damping_ratio=zeta, roll_gyradius=ship.kxx)
    abs_verdict, _ = check_ship_abs(ship, service_speed=speed, damping_ratio=zeta)
    gm_range = hull_gm_range(ship)
    L = ship.hull.lpp
    h = float(spectra.design_wave_height(L)) if wave_height is None else float(wave_height)
    if not (math.isfinite(h) and h > 0):
        raise EnsembleInputError("wave_height", wave_height, "a height > 0 in m (None: ABS design height)",
                                 "Give e.g. --wave-height-m 6.")
    lo, hi = gm_range(L, h)
    probe = mathieu_parameters(gm_min=lo, gm_max=hi, wave_length=L, speed=0.0, **common)
    omega_m = probe.omega_m
    cases = []
    for r in ratios:
        # lambda rounded to 1 cm (omega_w from it): the case is then the same in every run, so
        # its file resumes (the GM-in-waves solution can differ in the 12th digit between runs)
        lam = round(2.0 * math.pi * G / wave_frequency_for_encounter(2.0 * omega_m * r, speed) ** 2, 2)
        omega_w = math.sqrt(2.0 * math.pi * G / lam)
        h_c = min(h, round(STEEPNESS_CAP * lam, 3))  # the ABS height breaks on short waves: cap, and say so in the table
        lo, hi = gm_range(lam, h_c)
        m = mathieu_parameters(gm_min=lo, gm_max=hi, wave_length=lam, speed=speed, heading=math.pi, **common)
        chk = evaluate_check(m, label=f"omega_w = {omega_w:.4f}", wave_height=h_c, wave_height_source="ABS design (L)",
                             gm_source="mesh method", speed_rule="scenario speed")
        cases.append(RegularCase(omega_w, lam, h_c, m.omega_e, m.omega_e / (2 * m.omega_m), lo, hi, m.p, m.q,
                                 m.delta_bar, chk.threshold, chk.growth_exponent, chk.frequency_condition,
                                 chk.susceptible))
    out = Verification(ship.hull.name, scenario.source, speed, zeta, probe.omega_0, omega_m,
                       bool(abs_verdict.checks[0].susceptible), bool(abs_verdict.susceptible), roll_threshold,
                       math.radians(initial_roll_deg), regular_duration, cases)
    out_dir = Path(output_dir)
    # regular waves: one condition per frequency (the realisation index does not matter)
    reg = copy.deepcopy(raw)
    reg["sea"] = {"kind": "regular", "height_m": round(h, 3), "length_m": cases[0].wave_length,
                  "ramp_s": float(raw.get("sea", {}).get("ramp_s", 30.0))}
    reg_scn = parse_scenario(reg, source=f"{scenario.source} (verify, regular)", base_dir=Path(scenario.ship.base_dir))
    path = out_dir / "verify_regular.h5"
    conds = [{"length_m": c.wave_length} if c.wave_height == h else
             {"length_m": c.wave_length, "height_m": round(c.wave_height, 3)} for c in cases]
    run_ensemble(reg_scn, n_realisations=1, output=path, conditions=conds,
                 duration=regular_duration, workers=workers, scheduler=scheduler, progress=progress)
    _read_regular(path, cases, out)
    # irregular: Bretschneider, Hs = h, modal period of the resonant wave
    tp = round(2 * math.pi / wave_frequency_for_encounter(2.0 * omega_m, speed), 3)  # to 1 ms: resumable
    irr = copy.deepcopy(raw)
    sea = {k: v for k, v in raw.get("sea", {}).items() if k not in ("system", "height_m", "length_m", "period_s")}
    sea.update(kind="irregular", directions=1, system=[{"spectrum": "bretschneider", "hs_m": round(h, 3),
                                                        "tp_s": tp}])
    sea["components"] = int(irregular_components)
    irr["sea"] = sea
    irr_scn = parse_scenario(irr, source=f"{scenario.source} (verify, irregular)", base_dir=Path(scenario.ship.base_dir))
    out.irregular_tp, out.irregular_hs, out.irregular_duration = tp, h, irregular_duration
    if n_irregular > 0:
        path = out_dir / "verify_irregular.h5"
        run_ensemble(irr_scn, n_realisations=n_irregular, output=path, duration=irregular_duration, workers=workers,
                     scheduler=scheduler, progress=progress)
        from seasim.ensemble.store import read_ensemble_summary

        rows = read_ensemble_summary(path)
        out.irregular_max_roll = [r["max_abs_roll_rad"] for r in rows if "error" not in r]
        out.irregular_failed = sum("error" in r for r in rows)
    return out


def _read_regular(path, cases, out: Verification) -> None:
    from seasim.statistics.ensemble_file import open_ensemble, verify_realisation

    with open_ensemble(path) as f:
        for c, case in enumerate(cases):
            g = f[f"conditions/{c}/realisations/0"] if len(cases) > 1 else f["realisations/0"]
            if "error" in g.attrs:
                case.error = str(g.attrs["error"]).split("\nTraceback")[0]
                continue
            roll = verify_realisation(path, g, g.name)["roll"]
            case.event = str(g.attrs["event"])
            case.max_roll = float(np.max(np.abs(roll)))
            tail = roll[2 * roll.size // 3:]
            case.steady_amplitude = float(np.max(np.abs(tail))) if case.event == "completed" else case.max_roll
            case.simulated_parametric_roll = bool(case.steady_amplitude > max(out.roll_threshold, out.initial_roll)
                                                  or case.event == "capsize")


def write_verification(results, directory) -> list[Path]:
    """verify.json (everything), verify.md (Table 9 per ship + the Table 15 summary)."""
    directory = Path(directory)
    directory.mkdir(parents=True, exist_ok=True)
    js = directory / "verify.json"
    js.write_text(json.dumps([v.to_dict() for v in results], indent=1, default=float))
    md = directory / "verify.md"
    md.write_text("\n\n".join([v.table9_markdown() for v in results] + [table15_markdown(results)]) + "\n")
    return [js, md]
