"""``seasim waves SCENARIO``: the scenario's sea state, realised.

Prints the target and realised Hs, Tp, Tz, the component count, frequency
range and the grid's repeat period, each with its unit and what it measures (the
realised Hs is 4 standard deviations of the record after the ramp; the plot's
Welch curve has a slightly different area, see its legend); with ``--plot DIR`` writes the target vs
Welch spectrum and an elevation time series (PNG), and with ``--csv FILE`` the
time series at the origin.
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np


def register(sub) -> None:
    p = sub.add_parser("waves", help="realise the scenario's sea state: Hs, Tp, spectrum plot, time series",
                       description=__doc__)
    p.add_argument("scenario", help="scenario TOML file")
    p.add_argument("--duration", type=float, default=None,
                   help="record length for the realised statistics, s (default: the run's duration_s)")
    p.add_argument("--dt", type=float, default=None, help="sampling step, s (default: the run's dt_s)")
    p.add_argument("--plot", metavar="DIR", default=None, help="write waves_spectrum.png into DIR")
    p.add_argument("--csv", metavar="FILE", default=None, help="write the elevation time series at the origin")
    p.add_argument("--json", action="store_true", help="print the summary as JSON")
    p.set_defaults(func=run)


def run(args) -> int:
    import spectra.report
    from seasim.scenario import load_scenario
    from seasim.scenario.build import realisation_of, sea_state_of

    scenario = load_scenario(args.scenario)
    wave = realisation_of(scenario, duration=args.duration)
    if wave is None:
        print(f"{args.scenario}: calm water (sea kind = \"calm\"): no waves to realise")
        return 0
    duration = args.duration or scenario.run.duration
    dt = args.dt or scenario.run.dt
    if scenario.sea.kind == "regular":
        # a single component: its height, length and period say everything
        summary = {
            "kind": "regular",
            "height_m": 2.0 * float(wave.amplitude[0]),
            "length_m": 2.0 * np.pi / float(wave.k[0]),
            "period_s": 2.0 * np.pi / float(wave.omega[0]),
            "steepness_H_over_lambda": float(wave.amplitude[0] * wave.k[0] / np.pi),
            "direction_deg": float(np.degrees(wave.direction[0])),
            "ramp_s": wave.ramp_duration,
        }
    else:
        summary = spectra.report.summarise_realisation(wave, duration=duration, dt=dt)
    summary = {"scenario": str(args.scenario), **summary}
    if "n_components" in summary and scenario.sea.systems:
        # [sea] components is per wave system: say how the total is made up
        items = list(summary.items())
        at = [k for k, _ in items].index("n_components") + 1
        extra = [("components_per_system", scenario.sea.components), ("wave_systems", len(scenario.sea.systems))]
        summary = dict(items[:at] + extra + items[at:])
    if args.plot:
        out = Path(args.plot)
        out.mkdir(parents=True, exist_ok=True)
        path = out / "waves_spectrum.png"
        spectra.report.plot_realisation(wave, sea_state_of(scenario.sea), duration=duration, dt=dt, path=path)
        summary["plot"] = str(path)
    if args.csv:
        t, zeta = wave.time_series(duration, dt)
        Path(args.csv).parent.mkdir(parents=True, exist_ok=True)
        np.savetxt(args.csv, np.column_stack([t, zeta]), delimiter=",", header="time_s,elevation_m",
                   comments="", fmt="%.6f")
        summary["csv"] = str(args.csv)
    if args.json:
        print(json.dumps(summary, indent=2, default=float))
    else:
        print(format_summary(summary))
    return 0


#: unit and meaning of each summary key, for the text output
UNITS = {
    "target_hs": ("m", "4 sqrt(m0) of the target spectrum"),
    "target_tp": ("s", "peak period of the target"),
    "target_tz": ("s", "zero-upcrossing period of the target"),
    "realised_hs": ("m", "4 std of the record at the origin, after the ramp"),
    "components_hs": ("m", "4 sqrt(sum a^2 / 2) of the components (the record's expectation)"),
    "realised_tp": ("s", "peak of the Welch estimate"),
    "realised_tz": ("s", "from the record's zero up-crossings"),
    "n_components": ("", "all wave systems together"),
    "components_per_system": ("", "[sea] components"),
    "wave_systems": ("", "[[sea.system]] tables"),
    "omega_min": ("rad/s", ""), "omega_max": ("rad/s", ""),
    "repeat_period": ("s", "the record repeats itself after this"),
    "duration": ("s", "record length"), "dt": ("s", "sampling step"),
    "welch_segment": ("s", "Welch segment length (frequency resolution 2 pi / segment)"),
    "height_m": ("m", ""), "length_m": ("m", ""), "period_s": ("s", ""), "direction_deg": ("deg", ""),
    "ramp_s": ("s", ""),
}


def format_summary(summary: dict) -> str:
    """One aligned line per key: name, value with its unit, and what it measures."""
    rows = []
    for key, value in summary.items():
        unit, meaning = UNITS.get(key, ("", ""))
        text = f"{value:.4g}" if isinstance(value, float) else str(value)
        rows.append((key, f"{text} {unit}".rstrip(), meaning))
    w0 = max(len(r[0]) for r in rows)
    w1 = max([len(r[1]) for r in rows if r[2]] or [0])
    return "\n".join(f"{k:<{w0}}  {v:<{w1}}  {m}".rstrip() for k, v, m in rows)
