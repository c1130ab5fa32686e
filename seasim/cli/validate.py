"""``seasim validate SCENARIO``: check a scenario file completely, without running it.

Reads the TOML (every misspelt key, missing field and bad value is reported at
once), builds the ship (the hull from the library or a file; a file's mesh must be in
metres, closed, consistently and outwardly wound, with finite coordinates; its loading
condition, the hydrostatics at the draft: GM must be positive and match any stated
gm_m), the sea (the spectrum, its seeded realisation and the frequency grid's repeat
period against the run's duration) and then the simulation exactly as ``seasim run``
does (force models and their settings, free DOFs, the calm-water equilibrium, and the
time step against RK4's reach for the fastest mode: radiation poles, natural
frequencies with added mass, encounter frequencies). It says first whether the ship's
hydrodynamic database (``database = "library"``) is shipped, cached or must be computed
by Capytaine (how long, where it is saved). Exits 0 when the scenario is valid, 2 when
it is not.
"""

from __future__ import annotations

import json
import math
import warnings


def register(sub) -> None:
    p = sub.add_parser("validate", help="check a scenario file: keys, values, ship, sea", description=__doc__)
    p.add_argument("scenario", help="scenario TOML file")
    p.add_argument("--json", action="store_true", help="print the checked scenario as JSON")
    p.set_defaults(func=run)


def run(args) -> int:
    from seasim.scenario import load_scenario
    from seasim.scenario.build import realisation_of, simulation_of
    from seasim.ship import ship_from_spec
    from seasim.simulator.time_step import largest_safe_dt

    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        scenario = load_scenario(args.scenario)
        ship = ship_from_spec(scenario.ship, source=str(args.scenario))
        wave = realisation_of(scenario)
        # said before any Capytaine solve the build below may start
        plan = _database_plan(scenario, ship)
        # everything `seasim run` checks before it starts, by the same function
        sim = simulation_of(scenario, ship=ship)
    safe_dt, mode = largest_safe_dt(sim)
    run_spec = scenario.run
    report = {
        "scenario": str(args.scenario),
        "title": scenario.title,
        "ship": ship.summary(),
        "sea": _sea_summary(scenario, wave),
        "run": {
            "speed_kn": run_spec.speed / (1852.0 / 3600.0),
            "heading_deg": math.degrees(run_spec.heading),
            "duration_s": run_spec.duration,
            "dt_s": run_spec.dt,
            "steps": int(round(run_spec.duration / run_spec.dt)),
            "dofs": list(run_spec.dofs),
            "initial_roll_deg": math.degrees(run_spec.initial_roll),
            "forces": list(run_spec.forces),
            "largest_safe_dt_s": safe_dt,
            "dt_limited_by": mode.mode if mode is not None else "nothing",
        },
        "warnings": [str(w.message) for w in caught],
    }
    if plan is not None:
        report["database"] = {"found": str(plan.found) if plan.found else None,
                              "must_compute": plan.must_compute, "cache_path": str(plan.cache_path),
                              "estimate_s": plan.estimate_s, "message": plan.message()}
    if args.json:
        print(json.dumps(report, indent=2, default=float))
        return 0
    print(f"{args.scenario}: valid" + (f" -- {scenario.title}" if scenario.title else ""))
    for section in ("ship", "sea", "run"):
        print(f"[{section}]")
        for key, value in report[section].items():
            print(f"  {key:<22} {_format(value)}")
    if plan is not None:
        print(f"[database]\n  {plan.message()}")
    for text in report["warnings"]:
        print(f"warning: {text}")
    return 0


def _database_plan(scenario, ship):
    """The plan of the ship's own database if a force uses database = "library", else None."""
    from seasim.scenario import tables
    from seasim.scenario.hydro_database import database_plan

    if any(scenario.force_settings.get(n, {}).get("database") == "library" for n in tables.DATABASE_FORCES):
        return database_plan(ship)
    return None


def _format(value) -> str:
    if isinstance(value, float):
        if math.isfinite(value) and abs(value) >= 1e4:
            return f"{value:,.0f}"
        return f"{value:.4g}"
    if isinstance(value, list):
        return ", ".join(map(str, value))
    return str(value)


def _sea_summary(scenario, wave) -> dict:
    sea = scenario.sea
    out: dict = {"kind": sea.kind}
    if wave is None:
        return out
    if sea.kind == "regular":
        out.update(height_m=sea.height, length_m=2 * math.pi / float(wave.k[0]),
                   period_s=2 * math.pi / float(wave.omega[0]))
        return out
    out.update(
        systems=", ".join(f"{s.spectrum} Hs {s.hs:g} m" if s.hs else s.spectrum for s in sea.systems),
        seed=sea.seed,
        realisation=sea.realisation,
        components=wave.n_components,
        hs_of_components_m=wave.hs,
        omega_min_rad_s=float(wave.omega.min()),
        omega_max_rad_s=float(wave.omega.max()),
        repeat_period_s=wave.repeat_period,
        depth_m=sea.depth,
    )
    from seasim.scenario.build import grid_choice_of

    choice = grid_choice_of(scenario)
    if choice is not None:
        out["frequency_grid"] = choice.line()
    return out
