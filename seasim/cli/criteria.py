"""``seasim criteria``: parametric-roll criteria of one loading condition.

Quick mode (no hull): the user gives GM in calm water and GM_min/GM_max on the
wave lambda = L (from any stability-in-waves calculation) and the ship's main
data; the command runs the ABS (2004) susceptibility criteria and prints the
report (or JSON), optionally with an Ince-Strutt diagram.

Hull mode (``seasim criteria SCENARIO``): the scenario's ship (any library hull), GM_0 =
KM - KG of its mesh, GM in waves from the hull by the mesh method (default) or the
spreadsheet method at each check's wave, the service speed from the scenario's
``[run] speed_kn`` (or ``--speed-kn``); ``--abs`` the ABS susceptibility criteria,
``--severity`` the severity criterion (numerical amplitude on the GZ(phi, x_c) surface and
the asymptotic cubic-fit amplitude) against ``--acceptance-deg`` (default 25); both when
neither is given (:mod:`seasim.criteria.hull_based`); ``--imo`` the IMO MSC.1/Circ.1627
parametric-roll criteria: level 1, level-2 first check C1 and second check C2 with its
seven terms (:mod:`seasim.criteria.imo`; alone unless ``--abs``/``--severity`` are given
too). Knots and degrees exist only here, at the user's edge.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

_QUICK_REQUIRED = ("gm_calm", "gm_min", "gm_max", "length", "speed_kn")


def register(subparsers) -> None:
    """Add the ``criteria`` sub-command to ``subparsers``."""
    p = subparsers.add_parser(
        "criteria",
        help="parametric-roll criteria (ABS 2004 susceptibility) of one loading condition",
        description=(
            "Parametric-roll susceptibility criteria (ABS 2004, Shin et al. 2004) with the exact "
            "Floquet damping threshold beside the approximate ones. Quick mode without a hull: "
            "give --gm-calm --gm-min --gm-max --length --speed-kn and --beam (or --roll-period)."
        ),
    )
    p.add_argument("scenario", nargs="?", metavar="SCENARIO",
                   help="scenario file: hull-based criteria for its [ship] (GM and GZ in waves computed on the hull)")
    p.add_argument("--abs", action="store_true",
                   help="ABS 2004 susceptibility criteria (the default, and the only one without a hull)")
    p.add_argument("--severity", action="store_true",
                   help="with SCENARIO: severity criterion (steady parametric roll amplitude) at each ABS check")
    p.add_argument("--imo", action="store_true",
                   help="with SCENARIO: IMO MSC.1/Circ.1627 parametric roll, level 1, level 2 first check C1 "
                        "and second check C2 (1-DOF roll in the Grim effective wave over the IACS Rec. 34 table)")
    p.add_argument("--c2-fast", action="store_true",
                   help="with --imo: coarse, fast C2 settings (900 s runs, 64 components; a quick look, not a verdict)")
    p.add_argument("--c2-wave-model", choices=("irregular", "regular_significant"), default="irregular",
                   help="with --imo: effective wave as a seeded realisation (default) or a regular wave of "
                        "the significant effective height")
    p.add_argument("--c2-crest-model", choices=("grim", "moving_crest"), default="grim",
                   help="with --imo: Grim's effective wave (crest or trough amidships, default) or a crest "
                        "anywhere along the ship")
    p.add_argument("--c2-seed", type=int, default=1, help="with --imo: seed of the effective-wave realisations")
    p.add_argument("--bilge-keel-length", type=float, default=0.0,
                   help="with --imo: bilge keel length (one side), m; 0 = none (default)")
    p.add_argument("--bilge-keel-breadth", type=float, default=0.0,
                   help="with --imo: bilge keel breadth, m; 0 = none (default). A_k = 2 x length x breadth")
    p.add_argument("--method", choices=("mesh", "spreadsheet"), default="mesh",
                   help="with SCENARIO: GM in waves by the mesh method (heave and trim balanced, default) "
                        "or the spreadsheet method (eqs 1-8, draft fixed)")
    p.add_argument("--acceptance-deg", type=float, default=25.0,
                   help="with SCENARIO: acceptance roll angle of the severity criterion, deg (default 25)")
    p.add_argument("--json", action="store_true", help="print the full result as JSON instead of the text report")
    p.add_argument("--plot", metavar="DIR", help="write the Ince-Strutt diagram: DIR/ince_strutt.png (quick mode) or "
                   "DIR/ince_strutt_<hull>.png (with a SCENARIO)")
    g = p.add_argument_group("quick mode (no hull)")
    g.add_argument("--gm-calm", type=float, help="GM in calm water GM_0, m")
    g.add_argument("--gm-min", type=float, help="smallest GM on the wave lambda = L (crest amidships), m")
    g.add_argument("--gm-max", type=float, help="largest GM on the wave lambda = L (trough amidships), m")
    g.add_argument("--gm-min-second", type=float, help="GM_min on the second-check wave, m (default: --gm-min)")
    g.add_argument("--gm-max-second", type=float, help="GM_max on the second-check wave, m (default: --gm-max)")
    g.add_argument("--beam", type=float, help="moulded breadth B, m (for T_0 = 0.8 B / sqrt(GM_0))")
    g.add_argument("--length", type=float, help="ship length L, m (= wave length of the first check)")
    g.add_argument("--speed-kn", type=float, help="service speed, knots (with SCENARIO: default its [run] speed_kn)")
    g.add_argument("--roll-period", type=float, help="natural roll period in calm water T_0, s (replaces eq 26)")
    g.add_argument("--damping", type=float, default=0.05, help="roll damping, fraction of critical (default 0.05)")
    g.add_argument("--mean-gm", choices=("waves", "calm"), default="waves",
                   help="GM giving omega_m: mean GM in waves (default) or calm-water GM_0 (the paper's Tables 8-9)")
    g.add_argument("--wave-height", type=float, help="wave height of the first check, m (default: Table 14 design height)")
    g.add_argument("--freeboard", type=float, help="freeboard, m: limits the design wave height")
    g.add_argument("--threshold", choices=("exact", "closed_form", "hayashi"), default="exact",
                   help="damping threshold deciding the verdict (default exact Floquet; all are reported)")
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    """Run the criteria; returns the exit status (0 done, 2 bad input)."""
    from seasim.criteria import CriteriaInputError, check_abs_susceptibility
    from seasim.criteria.report import KNOT

    if args.scenario is not None:
        return run_hull_based(args)
    missing = [n for n in _QUICK_REQUIRED if getattr(args, n) is None]
    if missing:
        flags = " ".join("--" + n.replace("_", "-") for n in missing)
        raise CriteriaInputError(flags, None, "values for the quick mode", f"Give {flags} (see seasim criteria --help).")
    if not args.speed_kn >= 0.0:
        raise CriteriaInputError("--speed-kn", args.speed_kn, "a service speed >= 0 in knots",
                                 "Give the ship's service speed in knots; head or following seas are chosen by the criteria.")
    verdict = check_abs_susceptibility(
        gm_calm=args.gm_calm, gm_min=args.gm_min, gm_max=args.gm_max, beam=args.beam,
        ship_length=args.length, service_speed=args.speed_kn * KNOT, roll_period=args.roll_period,
        damping_ratio=args.damping, mean_gm=args.mean_gm, wave_height=args.wave_height,
        freeboard=args.freeboard, gm_min_second=args.gm_min_second, gm_max_second=args.gm_max_second,
        threshold_method=args.threshold,
    )
    plot_path = None
    if args.plot:
        from seasim.criteria.ince_strutt import check_points, plot_ince_strutt
        out_dir = Path(args.plot)
        out_dir.mkdir(parents=True, exist_ok=True)
        plot_path = out_dir / "ince_strutt.png"
        fig = plot_ince_strutt(check_points(verdict.checks), path=plot_path,
                               verdict=_verdict_line(verdict))
        import matplotlib.pyplot as plt
        plt.close(fig)
    if args.json:
        d = verdict.to_dict()
        if plot_path is not None:
            d["plot"] = str(plot_path)
        print(json.dumps(d, indent=2))
    else:
        print(verdict.report())
        if plot_path is not None:
            print(f"Ince-Strutt diagram: {plot_path}")
    return 0


def _verdict_line(verdict) -> str:
    """The ABS verdict in one line, for the diagram's title."""
    return ("ABS: SUSCEPTIBLE to parametric roll" if verdict.susceptible else "ABS: not susceptible") + \
        f" (damping threshold: {verdict.threshold_method})"


def run_hull_based(args: argparse.Namespace) -> int:
    """``seasim criteria SCENARIO``: the criteria with GM and GZ in waves from the hull."""
    import math

    from seasim.criteria import CriteriaInputError
    from seasim.criteria.hull_based import hull_based_criteria
    from seasim.criteria.report import KNOT
    from seasim.scenario import load_scenario
    from seasim.ship import ship_from_spec

    if not Path(args.scenario).is_file():
        print(f"seasim criteria: error: scenario file not found: {args.scenario!r}. Give an existing scenario for "
              "the hull-based criteria (GM and GZ in waves computed on its hull by the stability module), or use "
              "the quick mode without a hull: --gm-calm --gm-min --gm-max --length --speed-kn --beam (see --help).",
              file=sys.stderr)
        return 2
    quick_only = [n for n in ("gm_calm", "gm_min", "gm_max", "gm_min_second", "gm_max_second", "beam", "length")
                  if getattr(args, n) is not None]
    if quick_only:
        flags = " ".join("--" + n.replace("_", "-") for n in quick_only)
        raise CriteriaInputError(flags, [getattr(args, n) for n in quick_only], "no quick-mode GM or main data with "
                                 "a SCENARIO", "The hull gives them; drop these flags or drop the SCENARIO.")
    if not (math.isfinite(args.acceptance_deg) and 0.0 < args.acceptance_deg < 90.0):
        raise CriteriaInputError("--acceptance-deg", args.acceptance_deg, "an angle between 0 and 90 deg",
                                 "Give the roll angle assumed in the lashing design (default 25).")
    scenario = load_scenario(args.scenario)
    ship = ship_from_spec(scenario.ship, source=str(args.scenario))
    if args.speed_kn is not None:
        if not args.speed_kn >= 0.0:
            raise CriteriaInputError("--speed-kn", args.speed_kn, "a service speed >= 0 in knots",
                                     "Give the ship's service speed in knots.")
        speed, speed_src = args.speed_kn * KNOT, "--speed-kn"
    else:
        speed, speed_src = scenario.run.speed, f"[run] speed_kn of {args.scenario}"
    imo = run_imo(args, ship, speed, speed_src) if args.imo else None
    if args.imo and not (args.abs or args.severity):
        if args.json:
            print(json.dumps({"scenario": str(args.scenario), "service_speed_source": speed_src,
                              "service_speed_kn": speed / KNOT, "ship": ship.summary(), "imo": imo["dict"]},
                             indent=2, default=_json_default))
        else:
            print(f"scenario {args.scenario}: service speed {speed / KNOT:.3g} kn ({speed_src})")
            print(imo["text"])
        return 0
    want_abs = args.abs or not args.severity
    want_severity = args.severity or not args.abs
    result = hull_based_criteria(ship, service_speed=speed, method=args.method, run_severity=want_severity,
                                 acceptance_angle=math.radians(args.acceptance_deg), damping_ratio=args.damping,
                                 mean_gm=args.mean_gm, threshold_method=args.threshold,
                                 roll_period=args.roll_period, wave_height=args.wave_height,
                                 freeboard=args.freeboard)
    plot_path = None
    if args.plot:
        from seasim.criteria.ince_strutt import check_points, plot_ince_strutt
        import matplotlib.pyplot as plt
        out_dir = Path(args.plot)
        out_dir.mkdir(parents=True, exist_ok=True)
        plot_path = out_dir / f"ince_strutt_{ship.hull.name}.png"
        plt.close(plot_ince_strutt(check_points(result.abs_verdict.checks, f"{ship.hull.name} "), path=plot_path,
                                   verdict=f"{ship.hull.name}: {_verdict_line(result.abs_verdict)}"))
    if args.json:
        d = result.to_dict()
        d["scenario"] = str(args.scenario)
        d["service_speed_source"] = speed_src
        d["service_speed_kn"] = speed / KNOT
        d["ship"] = ship.summary()
        if not want_abs:
            d["abs"] = {"note": "computed to fix the severity conditions; --abs prints it",
                        "checks": [c.to_dict() for c in result.abs_verdict.checks]}
        if plot_path is not None:
            d["plot"] = str(plot_path)
        if imo is not None:
            d["imo"] = imo["dict"]
        print(json.dumps(d, indent=2, default=_json_default))
    else:
        print(f"scenario {args.scenario}: service speed {speed / KNOT:.3g} kn ({speed_src})")
        print(result.report(include_abs=want_abs))
        if plot_path is not None:
            print(f"Ince-Strutt diagram: {plot_path}")
        if imo is not None:
            print("")
            print(imo["text"])
    return 0


def _json_default(x):
    import numpy as np
    if isinstance(x, np.ndarray):
        return x.tolist()
    if isinstance(x, np.generic):
        return x.item()
    raise TypeError(f"not JSON serialisable: {type(x).__name__}")


def run_imo(args: argparse.Namespace, ship, speed: float, speed_src: str) -> dict:
    """IMO MSC.1/Circ.1627 parametric roll for the scenario's ship: level 1, level 2 C1
    and C2; returns {"text": report, "dict": JSON-ready dict}. Progress on stderr."""
    import math
    import time

    from seasim.criteria import CriteriaInputError
    from seasim.criteria.imo import constants as C
    from seasim.criteria.imo.level1 import default_gm_in_wave, imo_level1
    from seasim.criteria.imo.level2 import imo_level2_first_check
    from seasim.criteria.imo.second_check import imo_level2_second_check_for_ship, natural_roll_period_of_ship
    from seasim.criteria.imo.second_check_settings import FAST_SETTINGS, SecondCheckSettings

    for name in ("bilge_keel_length", "bilge_keel_breadth"):
        v = getattr(args, name)
        if not (math.isfinite(v) and v >= 0.0):
            raise CriteriaInputError("--" + name.replace("_", "-"), v, "a length >= 0 in m", "Use 0 for none.")
    if speed <= 0.0:
        raise CriteriaInputError("--speed-kn", speed, "a service speed > 0 for the IMO checks",
                                 "Give the ship's service speed with --speed-kn.")
    hull = ship.hull
    area = 2.0 * args.bilge_keel_length * args.bilge_keel_breadth
    lv1 = imo_level1(ship.mesh, length=hull.lpp, beam=hull.beam, depth=hull.depth, draft=ship.draft, kg=ship.kg,
                     bilge_keel_area=area, full_load_draft=hull.design_draft or ship.draft, lcg=ship.lcg)
    if args.roll_period is not None:
        T, t_src = float(args.roll_period), "--roll-period"
    else:
        T, t_src = natural_roll_period_of_ship(ship)
    hook = default_gm_in_wave(ship.mesh, draft=ship.draft, kg=ship.kg, min_wave_length=float(C.WAVE_CASE_LENGTH.min()))
    lv2 = imo_level2_first_check(gm_calm=lv1.gm, r_pr=lv1.r_pr, service_speed=speed, roll_period=T, gm_in_wave=hook,
                                 lcg=ship.lcg, roll_period_source=t_src)
    base = FAST_SETTINGS if args.c2_fast else SecondCheckSettings()
    settings = base.replace(wave_model=args.c2_wave_model, crest_model=args.c2_crest_model, seed=args.c2_seed)
    start = time.monotonic()
    state = {"last": -1.0}

    def progress(done, total):
        now = time.monotonic()
        if done == total or now - state["last"] > 2.0:
            state["last"] = now
            print(f"\rC2: {done}/{total} sea-state runs, {now - start:.0f} s", end="" if done < total else "\n",
                  file=sys.stderr, flush=True)

    def table_progress(done, total):
        print(f"\rC2: GZ table in the effective wave, amplitude {done}/{total}", end="" if done < total else "\n",
              file=sys.stderr, flush=True)

    c2 = imo_level2_second_check_for_ship(ship, service_speed=speed, roll_period=T, settings=settings,
                                          bilge_keel_length=args.bilge_keel_length,
                                          bilge_keel_breadth=args.bilge_keel_breadth, progress=progress,
                                          table_progress=table_progress, roll_period_source=t_src)
    verdict = ("VULNERABLE at level 2 (C1 > R_PR1 and C2 > R_PR2)" if lv2.vulnerable and c2.vulnerable else
               "not vulnerable at level 2 (" + ("C1 <= R_PR1" if not lv2.vulnerable else "C2 <= R_PR2") + ")")
    if args.c2_fast:
        c2.notes.append("--c2-fast: coarse settings, a quick look and not a verdict")
    lines = [f"IMO MSC.1/Circ.1627 parametric roll: {hull.name}, service speed V_S {speed:.4g} m/s ({speed_src}), "
             f"bilge keel area A_k {area:.4g} m^2", "", lv1.report(), "", lv2.report(), "", c2.report(), "",
             "IMO VERDICT: " + verdict]
    return {"text": "\n".join(lines),
            "dict": {"level1": lv1.to_dict(), "level2_first_check": lv2.to_dict(), "level2_second_check": c2.to_dict(),
                     "verdict": verdict, "bilge_keel_area_m2": area}}
