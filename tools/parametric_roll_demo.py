"""Parametric-roll demonstrations: simulator vs criteria.

Runs the time-domain simulator (``seasim.scenario.build.simulation_of`` +
``seasim.simulator.run_simulation``) on regular head-wave scenarios and sets each run
beside what ``seasim.criteria`` says about the same ship, wave and speed:

* the ABS susceptibility check (frequency condition, exact Floquet damping condition)
  with the Mathieu parameters p, q of the ship *as simulated*: omega_0 from the
  simulator's own roll inertia I_44 + A_44(inf) and restoring rho g V GM_0, the damping
  ratio of the simulator's linear roll damping b1 on that inertia
  (``simulated_damping_ratio``: below the scenario's zeta when roll_damping is built
  before the radiation force and so took the dry inertia), GM_min/GM_max on the scenario's wave by the
  mesh method (``hull_gm_range``);
* the severity criterion's 1-DOF steady amplitude (``numerical_severity_amplitude``) on
  the GZ(phi, x_c) surface of the mesh method at the scenario's wave height (not the
  design height the CLI uses), started from the simulator's initial heel.

From each run it measures (``roll_cycle_analysis``): the initial heel, the steady
amplitude (mean |roll| peak over the last ``window_cycles`` roll cycles), the spread of
those peaks relative to their mean (steadiness), the roll period from zero up-crossings,
and the encounter period from zero up-crossings of the incident-wave elevation at the
CG recorded by the simulator, i.e. the encounter period the ship actually experiences.

Usage (from the repository root)::

    .venv/bin/python tools/parametric_roll_demo.py [--plots DIR] [--cases kcs,kcs_out,tanker]

prints a markdown table and writes one roll-history plot per case to DIR.
SI inside, degrees only in the printed table and plot labels.
"""

from __future__ import annotations

import argparse
import dataclasses
import math
import sys
import time as _time
import warnings
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parents[1]
if str(REPO) not in sys.path:
    sys.path.insert(0, str(REPO))

#: The demonstration cases: key -> (scenario file relative to the repository, label).
CASES = {
    "kcs": ("scenarios/kcs_parametric_roll.toml", "KCS, lambda = L, 5 kn (in the zone)"),
    "kcs_out": ("scenarios/kcs_out_of_zone.toml", "KCS, lambda = 0.6 L, 5 kn (out of the zone)"),
    "tanker": ("scenarios/tanker246_regular_head.toml", "tanker246, 12 kn, 2nd-check wave (paper's Table 12)"),
    # the same scenario with the wave of the criteria's first check (lambda = L, design height),
    # computed by check_ship_abs at the scenario's speed (paper's Table 11)
    "tanker_1st": ("scenarios/tanker246_regular_head.toml", "tanker246, 12 kn, 1st-check wave lambda = L (Table 11)"),
}


class DemoInputError(ValueError):
    """Bad input to the demonstration analysis (names the field, value and the fix)."""


@dataclasses.dataclass(frozen=True)
class RollCycles:
    """Roll history measured from a run (SI: rad, s)."""

    initial_amplitude: float     # |roll(0)|, rad
    steady_amplitude: float      # mean |roll| peak over the window, rad
    peak_spread: float           # (max - min) / mean of the |roll| peaks in the window (-)
    max_amplitude: float         # max |roll| over the whole run, rad
    final_amplitude: float       # max |roll| over the last window, rad
    roll_period: float           # s, mean spacing of roll zero up-crossings in the window (nan if < 2)
    encounter_period: float      # s, mean spacing of wave-elevation zero up-crossings in the window
    window: tuple[float, float]  # s, the analysis window
    n_peaks: int                 # |roll| peaks in the window
    growth_rate: float           # 1/s, slope of ln|roll peak| while 1.5 phi_0 < peak < 0.3 max (nan if < 3 peaks)

    @property
    def period_ratio(self) -> float:
        return self.roll_period / self.encounter_period


def _up_crossings(t: np.ndarray, y: np.ndarray) -> np.ndarray:
    """Times [s] where y crosses zero upwards, linearly interpolated between samples."""
    i = np.nonzero((y[:-1] < 0.0) & (y[1:] >= 0.0))[0]
    return t[i] - y[i] * (t[i + 1] - t[i]) / (y[i + 1] - y[i])


def _abs_peaks(y: np.ndarray) -> np.ndarray:
    """Local maxima of |y| (one per half cycle of an oscillation), parabola-refined."""
    a = np.abs(y)
    i = np.nonzero((a[1:-1] >= a[:-2]) & (a[1:-1] > a[2:]))[0] + 1
    if i.size == 0:
        return np.array([a.max()])
    y0, y1, y2 = a[i - 1], a[i], a[i + 1]
    den = y0 - 2.0 * y1 + y2
    safe = np.where(den != 0.0, den, 1.0)
    return np.where(den != 0.0, y1 - 0.125 * (y2 - y0) ** 2 / safe, y1)


def roll_cycle_analysis(time, roll, wave_elevation, *, equilibrium_roll: float = 0.0,
                        window_cycles: int = 10) -> RollCycles:
    """Measure a roll history: time [s] (n,), roll [rad] (n,), incident-wave elevation at the
    CG [m] (n,). Amplitudes and crossings are of roll - equilibrium_roll [rad] (the calm-water
    heel of a mesh that is not exactly symmetric). The window is the last ``window_cycles``
    encounter periods x 2 (= roll cycles at 2:1 resonance) of the record."""
    t = np.asarray(time, dtype=float)
    r = np.asarray(roll, dtype=float) - float(equilibrium_roll)
    z = np.asarray(wave_elevation, dtype=float)
    if not (t.ndim == 1 and r.shape == t.shape and z.shape == t.shape and t.size >= 8):
        raise DemoInputError(f"time, roll, wave_elevation: got shapes {t.shape}, {r.shape}, {z.shape}; "
                             "expected three equal 1-D arrays of at least 8 samples; pass result.time, "
                             "result.roll, result.wave_elevation_at_cg")
    if int(window_cycles) != window_cycles or window_cycles < 1:
        raise DemoInputError(f"window_cycles: got {window_cycles!r}, expected an integer >= 1")
    zc = _up_crossings(t, z)
    if zc.size < 3:
        raise DemoInputError(f"wave_elevation: {zc.size} zero up-crossings in the record, expected >= 3; "
                             "run longer or check that the sea is not calm")
    te = float(np.mean(np.diff(zc[-min(zc.size, 2 * window_cycles + 1):])))
    start = max(t[-1] - 2.0 * window_cycles * te, t[0])
    w = t >= start
    peaks = _abs_peaks(r[w])
    rc = _up_crossings(t[w], r[w])
    tr = float(np.mean(np.diff(rc))) if rc.size >= 2 else math.nan
    zw = zc[zc >= start]
    te_w = float(np.mean(np.diff(zw))) if zw.size >= 2 else te
    mean_peak = float(np.mean(peaks))
    i_all = np.nonzero((np.abs(r[1:-1]) >= np.abs(r[:-2])) & (np.abs(r[1:-1]) > np.abs(r[2:])))[0] + 1
    a_all = np.abs(r[i_all])
    grow = (a_all > 1.5 * abs(r[0])) & (a_all < 0.3 * np.abs(r).max())
    if np.count_nonzero(grow) >= 3:
        last = np.nonzero(grow)[0][-1]
        first = np.nonzero(grow)[0][0]
        sel = slice(first, last + 1)
        growth = float(np.polyfit(t[i_all[sel]], np.log(a_all[sel]), 1)[0])
    else:
        growth = math.nan
    return RollCycles(initial_amplitude=float(abs(r[0])), steady_amplitude=mean_peak,
                      peak_spread=float((peaks.max() - peaks.min()) / mean_peak) if mean_peak > 0 else math.nan,
                      max_amplitude=float(np.abs(r).max()), final_amplitude=float(np.abs(r[w]).max()),
                      roll_period=tr, encounter_period=te_w, window=(float(start), float(t[-1])),
                      n_peaks=int(peaks.size), growth_rate=growth)


def scenario_wave(scn):
    """(wave length [m], wave height [m], speed [m/s], heading [rad], zeta) of a regular-wave
    scenario with fraction-of-critical roll damping."""
    sea = scn.sea
    if getattr(sea, "kind", None) != "regular":
        raise DemoInputError(f"[sea] kind: got {getattr(sea, 'kind', None)!r}, expected 'regular' "
                             "(the criteria compared here are for one regular longitudinal wave)")
    rd = scn.force_settings.get("roll_damping", {})
    if rd.get("model", "fraction_of_critical") != "fraction_of_critical":
        raise DemoInputError(f"[forces.roll_damping] model: got {rd.get('model')!r}, expected "
                             "'fraction_of_critical' (the criteria's damping ratio)")
    return (float(sea.length), float(sea.height), float(scn.run.speed), float(scn.run.heading),
            float(rd.get("zeta", 0.05)))


def simulated_damping_ratio(sim) -> float:
    """Linear roll damping of the built simulation as a fraction of critical on its own roll
    inertia: b1 / (2 sqrt((I_44 + A_44(inf)) C_44)). Differs from the scenario's zeta when
    roll_damping is built before the radiation force (it then takes A_44 = 0: dry inertia)."""
    rd = sim.settings["force_settings"].get("roll_damping")
    if rd is None or "b1_Nms" not in rd:
        raise DemoInputError("[forces.roll_damping]: not in the simulation; the criteria need a linear roll "
                             "damping (model = 'fraction_of_critical' or 'polynomial' with b1_Nms)")
    c = sim.context
    c44 = c.rho * c.g * c.volume * c.gm
    return float(rd["b1_Nms"]) / (2.0 * math.sqrt(float(sim.mass_matrix[3, 3]) * c44))


def criteria_check(ship, sim, *, wave_length: float, wave_height: float, speed: float, heading: float,
                   zeta: float | None = None, n_crests: int = 21):
    """ABS-style susceptibility check of the ship as simulated (module docstring): a
    ``seasim.criteria.SusceptibilityCheck`` on this wave and speed. zeta: fraction of
    critical roll damping (default: the simulation's own, ``simulated_damping_ratio``)."""
    zeta = simulated_damping_ratio(sim) if zeta is None else zeta
    from seasim.criteria import evaluate_check, mathieu_parameters
    from seasim.criteria.hull_based import hull_gm_range

    gm_min, gm_max = hull_gm_range(ship, n_crests=n_crests)(wave_length, wave_height)
    # The simulator's roll: heading pi (head seas) in both (wave direction relative to the ship).
    m = mathieu_parameters(gm_calm=ship.gm, gm_min=gm_min, gm_max=gm_max, wave_length=wave_length, speed=speed,
                           heading=math.pi if abs(math.cos(heading) + 1.0) < 1e-9 else 0.0,
                           damping_ratio=zeta, roll_inertia=float(sim.mass_matrix[3, 3]),
                           displacement_mass=float(sim.mass), gravity=float(sim.context.g))
    return evaluate_check(m, label=f"lambda = {wave_length:g} m, H = {wave_height:g} m, V = {speed:.4g} m/s",
                          wave_height=wave_height, wave_height_source="the scenario's wave",
                          gm_source="mesh method on the scenario's wave",
                          speed_rule="the scenario's speed")


def severity_amplitude(ship, check, *, initial_roll: float, n_crests: int = 21, duration: float | None = None):
    """1-DOF steady amplitude [rad] (``NumericalSeverity``) on the mesh-method GZ surface of
    the check's wave (its height, not the design height)."""
    from seasim.criteria.hull_based import SEVERITY_HEELS, _crests
    from seasim.criteria.severity_numerical import GZSurface, numerical_severity_amplitude
    from seasim.kernels.hull_force import PanelResolutionWarning
    from seasim.statics import stability_in_waves

    m = check.mathieu
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", PanelResolutionWarning)
        s = stability_in_waves(ship.mesh, mass=ship.mass, centre_of_gravity_body=[ship.lcg, 0.0, ship.kg],
                               wave_height=check.wave_height, wavelength=m.wave_length,
                               crest_positions=_crests(m.wave_length, n_crests), heels=SEVERITY_HEELS, rho=ship.rho)
    return numerical_severity_amplitude(GZSurface.from_stability(s), gm_mean=m.gm_mean, omega_m=m.omega_m,
                                        delta=m.delta, speed=m.speed, heading=m.heading, duration=duration,
                                        initial_roll=initial_roll, gravity=m.gravity)


@dataclasses.dataclass
class CaseResult:
    key: str
    label: str
    check: object            # SusceptibilityCheck
    cycles: RollCycles
    severity: object | None  # NumericalSeverity
    equilibrium_heel: float  # rad, calm-water heel of the mesh (subtracted in ``cycles``)
    run_wall_s: float
    result: object = dataclasses.field(repr=False, default=None)


def first_check_wave(ship, speed: float) -> tuple[float, float]:
    """(wave length [m], height [m]) of the ABS first check (lambda = L, design height) at
    ``speed`` [m/s], as ``seasim criteria`` computes it."""
    from seasim.criteria.hull_based import check_ship_abs

    verdict, _ = check_ship_abs(ship, service_speed=speed)
    first = verdict.checks[0]
    return float(first.wave_length), float(first.wave_height)


def run_case(key: str, *, scenario: str | Path | None = None, with_severity: bool = True,
             duration: float | None = None, resolution: str | None = None) -> CaseResult:
    """Simulate one case and evaluate the criteria for it. duration [s] and resolution
    ('1k', '3k', ...) override the scenario's; key 'tanker_1st' replaces the scenario's
    wave by the criteria's first-check wave (``first_check_wave``)."""
    from seasim.scenario import load_scenario
    from seasim.scenario.build import simulation_of
    from seasim.ship import ship_from_spec
    from seasim.simulator import run_simulation

    path = REPO / CASES[key][0] if scenario is None else Path(scenario)
    scn = load_scenario(path)
    spec = scn.ship if resolution is None else dataclasses.replace(scn.ship, resolution=resolution)
    ship = ship_from_spec(spec, source=scn.source)
    if key == "tanker_1st":
        lam1, h1 = first_check_wave(ship, scn.run.speed)
        scn = dataclasses.replace(scn, sea=dataclasses.replace(scn.sea, length=lam1, height=h1))
    sim = simulation_of(scn, ship, duration=duration)
    lam, h, v, heading, zeta = scenario_wave(scn)
    check = criteria_check(ship, sim, wave_length=lam, wave_height=h, speed=v, heading=heading)
    started = _time.perf_counter()
    res = run_simulation(sim)
    wall = _time.perf_counter() - started
    if res.event != "completed":
        raise RuntimeError(f"{key}: the run ended with {res.event!r} at {res.event_time} s")
    # equilibrium_state puts the initial heel on top of the calm-water equilibrium heel
    heel0 = float(sim.initial_state[3]) - float(scn.run.initial_roll)
    cycles = roll_cycle_analysis(res.time, res.roll, res.wave_elevation_at_cg, equilibrium_roll=heel0)
    sev = severity_amplitude(ship, check, initial_roll=float(scn.run.initial_roll)) if with_severity else None
    return CaseResult(key=key, label=CASES.get(key, (None, key))[1], check=check, cycles=cycles, severity=sev,
                      equilibrium_heel=heel0, run_wall_s=wall, result=res)


def severity_variants(ship, sim, check, *, initial_roll: float, n_crests: int = 21) -> dict:
    """1-DOF severity amplitudes [rad] for the discussion of 1-DOF vs simulator: 'base' (the
    criterion: hydrostatic pressure on the wave profile, I_44 + A_44(inf)); 'smith' (GZ
    surface with Wheeler-stretched pressure, as the simulator's Froude-Krylov force);
    'a44_at_roll' (roll inertia I_44 + A_44(omega_e / 2) from the ship's radiation
    database, the added inertia at the 2:1 roll frequency instead of the infinite-frequency
    one the simulator's mass matrix holds; same damping moment coefficient b1). Needs the
    scenario's radiation database (``database = "library"``)."""
    from seasim.criteria import mathieu_parameters
    from seasim.criteria.hull_based import SEVERITY_HEELS, _crests
    from seasim.criteria.severity_numerical import GZSurface, numerical_severity_amplitude
    from seasim.kernels.hull_force import PanelResolutionWarning
    from seasim.radiation.database import ship_radiation_database
    from seasim.statics import stability_in_waves

    m = check.mathieu
    ds = ship_radiation_database(ship)   # the scenario's database = "library" (shipped for the KCS)
    a44 = float(np.interp(0.5 * m.omega_e, ds["omega"].values, ds["added_mass"].values[:, 3, 3]))
    a44_inf = float(ds["added_mass_inf"].values[3, 3])
    out = {}
    for label, pressure in (("base", "hydrostatic_wave"), ("smith", "wheeler_stretching")):
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", PanelResolutionWarning)
            st = stability_in_waves(ship.mesh, mass=ship.mass, centre_of_gravity_body=[ship.lcg, 0.0, ship.kg],
                                    wave_height=check.wave_height, wavelength=m.wave_length,
                                    crest_positions=_crests(m.wave_length, n_crests), heels=SEVERITY_HEELS,
                                    rho=ship.rho, pressure_model=pressure)
        surface = GZSurface.from_stability(st)
        mm = m if label == "base" else mathieu_parameters(
            gm_calm=m.gm_calm, gm_min=float(st.gm.min()), gm_max=float(st.gm.max()), wave_length=m.wave_length,
            speed=m.speed, heading=m.heading, damping_ratio=m.damping_ratio, gravity=m.gravity,
            roll_inertia=float(sim.mass_matrix[3, 3]), displacement_mass=float(sim.mass))
        out[label] = numerical_severity_amplitude(surface, gm_mean=mm.gm_mean, omega_m=mm.omega_m, delta=mm.delta,
                                                  speed=mm.speed, heading=mm.heading, initial_roll=initial_roll,
                                                  gravity=mm.gravity)
        if label == "base":
            inertia = float(sim.mass_matrix[3, 3]) - a44_inf + a44
            ma = mathieu_parameters(gm_calm=m.gm_calm, gm_min=m.gm_min, gm_max=m.gm_max, wave_length=m.wave_length,
                                    speed=m.speed, heading=m.heading, damping_ratio=m.damping_ratio,
                                    gravity=m.gravity, roll_inertia=inertia, displacement_mass=float(sim.mass))
            delta = m.delta * float(sim.mass_matrix[3, 3]) / inertia     # same b1 = 2 delta (I + A)
            out["a44_at_roll"] = numerical_severity_amplitude(surface, gm_mean=ma.gm_mean, omega_m=ma.omega_m,
                                                              delta=delta, speed=ma.speed, heading=ma.heading,
                                                              initial_roll=initial_roll, gravity=ma.gravity)
            out["a44_at_roll_p"] = ma.p
            out["a44_kgm2"] = (a44_inf, a44)
    return out


def markdown_table(results) -> str:
    rows = ["| case | criteria verdict | zeta | p | q | growth exp. | sim. initial [deg] | sim. steady [deg] "
            "| peak spread | T_roll / T_e | growth rate sim / Floquet [1/s] | severity 1-DOF [deg] |",
            "|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in results:
        c, m, y = r.check, r.check.mathieu, r.cycles
        verdict = "susceptible" if c.susceptible else (
            "not susceptible (" + ", ".join(n for n, ok in (("frequency", c.frequency_condition),
                                                           ("damping", c.damping_condition)) if not ok) + ")")
        sev = "-" if r.severity is None else ("capsize" if r.severity.capsized
                                              else f"{math.degrees(r.severity.amplitude):.2f}")
        rows.append(f"| {r.label} | {verdict} | {m.damping_ratio:.4f} | {m.p:.4f} | {m.q:.4f} | {c.growth_exponent:+.4f} "
                    f"| {math.degrees(y.initial_amplitude):.2f} | {math.degrees(y.steady_amplitude):.3f} "
                    f"| {y.peak_spread:.4f} | {y.period_ratio:.4f} "
                    f"| {y.growth_rate:.4f} / {c.growth_exponent * m.omega_e:.4f} | {sev} |")
    return "\n".join(rows)


def plot_case(r: CaseResult, directory: Path) -> Path:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    res = r.result
    fig, ax = plt.subplots(2, 1, figsize=(10, 6), sharex=True)
    ax[0].plot(res.time, np.degrees(res.roll), lw=0.8, label="roll (simulator)")
    if r.severity is not None and not r.severity.capsized:
        a = math.degrees(r.severity.amplitude)
        ax[0].axhline(a, color="C3", ls="--", lw=0.8, label=f"severity 1-DOF amplitude {a:.1f} deg")
        ax[0].axhline(-a, color="C3", ls="--", lw=0.8)
    ax[0].set_ylabel("roll [deg]")
    ax[0].legend(loc="upper left", fontsize=8)
    ax[0].set_title(f"{r.label}: p = {r.check.mathieu.p:.3f}, q = {r.check.mathieu.q:.4f}, "
                    + ("susceptible" if r.check.susceptible else "not susceptible"))
    ax[1].plot(res.time, res.wave_elevation_at_cg, lw=0.8, color="C2")
    ax[1].set_ylabel("wave at CG [m]")
    ax[1].set_xlabel("time [s]")
    directory.mkdir(parents=True, exist_ok=True)
    path = directory / f"parametric_roll_{r.key}.png"
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--plots", type=Path, default=REPO / "out" / "parametric_roll_demo",
                    help="directory for the roll plots (default out/parametric_roll_demo)")
    ap.add_argument("--cases", default=",".join(CASES), help=f"comma-separated, of {', '.join(CASES)}")
    ap.add_argument("--no-severity", action="store_true", help="skip the 1-DOF severity amplitude")
    ap.add_argument("--discussion", action="store_true",
                    help="also: KCS 1-DOF severity variants (Smith effect, A_44 at the roll frequency) and "
                         "the KCS run with roll as the only free DOF")
    args = ap.parse_args(argv)
    keys = [k.strip() for k in args.cases.split(",") if k.strip()]
    unknown = [k for k in keys if k not in CASES]
    if unknown:
        ap.error(f"--cases: got {unknown}, expected some of {list(CASES)}")
    results = []
    for k in keys:
        r = run_case(k, with_severity=not args.no_severity)
        results.append(r)
        y = r.cycles
        print(f"{k}: run {r.run_wall_s:.1f} s wall; window {y.window[0]:.0f}-{y.window[1]:.0f} s, "
              f"{y.n_peaks} peaks; calm-water heel {math.degrees(r.equilibrium_heel):.3f} deg; "
              f"T_roll {y.roll_period:.4f} s, T_e {y.encounter_period:.4f} s; "
              f"omega_m {r.check.mathieu.omega_m:.4f} rad/s, omega_e {r.check.mathieu.omega_e:.4f} rad/s; "
              f"plot {plot_case(r, args.plots)}", file=sys.stderr)
    print(markdown_table(results))
    if args.discussion:
        print(discussion())
    return 0


def discussion() -> str:
    """KCS: why the 1-DOF severity amplitude and the 3-DOF simulator differ (markdown)."""
    from seasim.scenario import load_scenario
    from seasim.scenario.build import simulation_of
    from seasim.ship import ship_from_spec
    from seasim.simulator import run_simulation

    scn = load_scenario(REPO / CASES["kcs"][0])
    ship = ship_from_spec(scn.ship, source=scn.source)
    sim = simulation_of(scn, ship)
    lam, h, v, heading, zeta = scenario_wave(scn)
    check = criteria_check(ship, sim, wave_length=lam, wave_height=h, speed=v, heading=heading)
    var = severity_variants(ship, sim, check, initial_roll=float(scn.run.initial_roll))
    roll_only = dataclasses.replace(scn, run=dataclasses.replace(scn.run, dofs=("roll",)))
    sim1 = simulation_of(roll_only, ship)
    res = run_simulation(sim1)
    heel0 = float(sim1.initial_state[3]) - float(scn.run.initial_roll)
    y1 = roll_cycle_analysis(res.time, res.roll, res.wave_elevation_at_cg, equilibrium_roll=heel0)

    def deg(n):
        return "capsize" if n.capsized else f"{math.degrees(n.amplitude):.2f}"

    a_inf, a_w = var["a44_kgm2"]
    return "\n".join([
        "", "| KCS, lambda = L, H = 8 m, 5 kn: variant | roll amplitude [deg] |", "|---|---|",
        f"| 1-DOF severity (criterion: hydrostatic pressure on the wave, I + A44(inf)) | {deg(var['base'])} |",
        f"| 1-DOF, GZ surface with Wheeler-stretched pressure (Smith effect) | {deg(var['smith'])} |",
        f"| 1-DOF, I + A44(omega_e/2) = {a_w:.4g} (not A44(inf) = {a_inf:.4g}) kg m^2, p = "
        f"{var['a44_at_roll_p']:.4f} | {deg(var['a44_at_roll'])} |",
        f"| simulator, roll the only free DOF (heave, pitch held at calm equilibrium) | "
        f"{math.degrees(y1.final_amplitude):.2f} (max over the last window; max of run "
        f"{math.degrees(y1.max_amplitude):.2f}) |"])


if __name__ == "__main__":
    raise SystemExit(main())
