"""Ergodicity demonstration: the same tests call a linear roll ensemble ergodic and
Gaussian and a parametric-roll ensemble non-ergodic and non-Gaussian.

Two SIMULATED ensembles of the KCS (library hull, 1k mesh, design loading), 3 DOF
(heave, roll, pitch), the complete model: nonlinear Froude-Krylov + gravity + 5 % of
critical roll damping + radiation (state space, forward-speed terms) and diffraction from
the shipped KCS 1k database, JONSWAP seas
(400 components) realised with Rayleigh amplitudes and random phases (so that a linear response is a
truly Gaussian process):

* "linear":     Hs 1 m, Tp 13 s, 120 deg (bow-quartering), 10 kn: small, directly
                wave-excited roll.
* "parametric": Hs 8 m, Tp 13 s, 180 deg (head seas), 10 kn: lambda_p ~ 1.15 L, the
                encounter period near half the roll period; roll grows only through
                parametric excitation (head seas excite no roll directly), and does so
                in some realisations and not in others.

Each ensemble goes through ``seasim.statistics.ensemble_statistics`` with the same
settings; the tool prints the ergodicity verdict (Cochran's Q on log-variances, its
p-value, I^2), the pairwise error fraction vs its ergodic baseline, excess kurtosis
with its standard error and the largest roll, as a markdown table.

    PYTHONPATH=. .venv/bin/python tools/ergodicity_demo.py [-n 8] [--duration 900] [--components 400] [--workers 2] [--out DIR]

Component count matters (measured, seed 7): with 100 random-perturbed components the
"linear" ensemble came out NON-ergodic (Cochran Q 85.9, p 1e-13, I^2 0.87) and
non-Gaussian (excess kurtosis +2.0 +/- 0.26). That is the discrete sea, not the ship:
with 5 % damping the roll responds in a band ~2 zeta omega_n ~ 0.02 rad/s wide, which held
only one or two of 100 components; with Rayleigh amplitudes each realisation's variance
is then a sum of a few exponential variables (between-realisation CV of the variance
0.81, vs ~0.3 estimated inside each record), and the pooled density is a variance
mixture (positive kurtosis). A finite-component random-amplitude sea is not ergodic;
it only becomes so when many components fall in the response band. With 400 components
the same case is ergodic and Gaussian (Q 7.5, p 0.38, I^2 0.06, kurtosis +0.18 +/- 0.23).

The ensemble files are kept in --out (default: a temporary folder) and a finished
file is resumed, not rerun.
"""

from __future__ import annotations

import argparse
import copy
import math
import tempfile
import time
import warnings
from pathlib import Path

BASE = {
    "title": "ergodicity demo: KCS 1k, JONSWAP, Rayleigh amplitudes",
    "ship": {"hull": "kcs", "resolution": "1k", "loading": "design"},
    "sea": {"kind": "irregular", "seed": 7, "realisation": 0, "components": 400, "ramp_s": 30.0,
            "rayleigh_amplitudes": True,
            "system": [{"spectrum": "jonswap", "hs_m": 1.0, "tp_s": 13.0, "gamma": 3.3}]},
    "run": {"speed_kn": 10.0, "heading_deg": 120.0, "duration_s": 900.0, "dt_s": 0.1,
            "dofs": ["heave", "roll", "pitch"], "initial_roll_deg": 2.0,
            "forces": ["hydrostatics_froude_krylov", "gravity", "roll_damping", "radiation_state_space",
                       "diffraction"]},
    "forces": {"roll_damping": {"model": "fraction_of_critical", "zeta": 0.05}},
}

#: the two ensembles: name -> overrides of BASE (user units, as in a scenario file)
CASES = {
    # no initial heel: the waves excite the roll directly, and a 2 deg heel would still be
    # ~0.1 deg after 300 s of decay at 5 % damping -- comparable to the response itself
    "linear": {"hs_m": 1.0, "tp_s": 13.0, "heading_deg": 120.0, "initial_roll_deg": 0.0},
    # head seas excite no roll: the 2 deg initial heel is the seed parametric roll grows from
    "parametric": {"hs_m": 8.0, "tp_s": 13.0, "heading_deg": 180.0, "initial_roll_deg": 2.0},
}


def case_scenario(name: str, *, duration_s: float | None = None, dt_s: float | None = None,
                  components: int | None = None):
    """The checked ``Scenario`` of ensemble ``name`` (a key of CASES)."""
    from seasim.scenario import parse_scenario

    if name not in CASES:
        raise ValueError(f"case = {name!r}: expected one of {sorted(CASES)}; pick one of those names")
    raw = copy.deepcopy(BASE)
    over = CASES[name]
    raw["title"] = f"ergodicity demo ({name}): KCS 1k, Hs {over['hs_m']} m, Tp {over['tp_s']} s, " \
                   f"{over['heading_deg']} deg, 10 kn"
    raw["sea"]["system"][0]["hs_m"] = over["hs_m"]
    raw["sea"]["system"][0]["tp_s"] = over["tp_s"]
    raw["run"]["heading_deg"] = over["heading_deg"]
    raw["run"]["initial_roll_deg"] = over["initial_roll_deg"]
    if duration_s is not None:
        raw["run"]["duration_s"] = float(duration_s)
    if dt_s is not None:
        raw["run"]["dt_s"] = float(dt_s)
    if components is not None:
        raw["sea"]["components"] = int(components)
    return parse_scenario(raw, source=f"tools/ergodicity_demo.py:{name}", base_dir=Path("."))


def run_case(name: str, output: Path, *, n_realisations: int, duration_s: float, workers: int,
             dt_s: float | None = None, components: int | None = None, progress: bool = True) -> Path:
    """Run (or resume) ensemble ``name`` into ``output`` (HDF5); returns the path."""
    from seasim.ensemble import run_ensemble

    scen = case_scenario(name, duration_s=duration_s, dt_s=dt_s, components=components)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        run_ensemble(scen, n_realisations=n_realisations, output=output, workers=workers, progress=progress)
    return output


def case_statistics(path: Path, *, discard_s: float):
    """``EnsembleStatistics`` of one ensemble file, the ramp and start-up transient cut off."""
    from seasim.statistics import ensemble_statistics
    from seasim.statistics.ensemble_file import read_roll_ensemble

    ens = read_roll_ensemble(path)
    return ens, ensemble_statistics(ens.records, ens.dt, ends=ens.ends, discard=discard_s)


def summary_row(name: str, ens, stats) -> dict:
    """The quantities the demo compares, in SI (rad) plus a few degree fields for the table."""
    e, m = stats.ergodicity, stats.moments
    d = {
        "case": name,
        "n": len(ens.records),
        "verdict": "ergodic" if e.ergodic else "NON-ergodic",
        "cochran_q": float(e.homogeneity_q),
        "p_value": float(e.homogeneity_p_value),
        "i2": float(e.i_squared),
        "pair_err": float(e.pairwise_error_fraction),
        "pair_err_ergodic": float(e.pairwise_error_if_ergodic),
        "excess_kurtosis": float(m.excess_kurtosis),
        "kurtosis_se": float(m.excess_kurtosis_standard_error),
        "max_roll_deg": math.degrees(float(abs(stats.roll).max())),
        "std_min_deg": math.degrees(float(stats.variance.variance.min() ** 0.5)),
        "std_max_deg": math.degrees(float(stats.variance.variance.max() ** 0.5)),
    }
    d["gaussian"] = abs(d["excess_kurtosis"]) <= 2.0 * d["kurtosis_se"]
    return d


def markdown_table(rows: list[dict]) -> str:
    head = ("| ensemble | N | ergodicity | Cochran Q | p | I^2 | pairwise err (ergodic baseline) | "
            "excess kurtosis +/- se | Gaussian (|k| <= 2 se) | roll std range, deg | max roll, deg |")
    sep = "|" + "---|" * 11
    lines = [head, sep]
    for r in rows:
        lines.append(f"| {r['case']} | {r['n']} | {r['verdict']} | {r['cochran_q']:.1f} | {r['p_value']:.2g} | "
                     f"{r['i2']:.2f} | {r['pair_err']:.2f} ({r['pair_err_ergodic']:.2f}) | "
                     f"{r['excess_kurtosis']:+.2f} +/- {r['kurtosis_se']:.2f} | {'yes' if r['gaussian'] else 'no'} | "
                     f"{r['std_min_deg']:.2f}-{r['std_max_deg']:.2f} | {r['max_roll_deg']:.1f} |")
    return "\n".join(lines)


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("-n", type=int, default=8, help="realisations per ensemble (default 8)")
    ap.add_argument("--duration", type=float, default=900.0, help="simulated seconds per realisation (default 900)")
    ap.add_argument("--discard", type=float, default=300.0, help="initial seconds cut off each record (default 300: ramp + decay of the initial heel)")
    ap.add_argument("--dt", type=float, default=None, help="time step, s (default 0.1)")
    ap.add_argument("--components", type=int, default=None, help="wave components (default 400; 100 is too few, see the docstring)")
    ap.add_argument("--workers", type=int, default=2, help="local worker processes (default 2)")
    ap.add_argument("--cases", nargs="+", default=list(CASES), choices=list(CASES))
    ap.add_argument("--out", type=Path, default=None, help="folder for the ensemble files (default: temporary)")
    args = ap.parse_args()
    tmp = None
    out = args.out
    if out is None:
        tmp = tempfile.TemporaryDirectory()
        out = Path(tmp.name)
    out.mkdir(parents=True, exist_ok=True)
    rows = []
    for name in args.cases:
        t0 = time.perf_counter()
        path = run_case(name, out / f"{name}.h5", n_realisations=args.n, duration_s=args.duration,
                        workers=args.workers, dt_s=args.dt, components=args.components)
        wall = time.perf_counter() - t0
        ens, stats = case_statistics(path, discard_s=args.discard)
        row = summary_row(name, ens, stats)
        row["wall_s"] = wall
        rows.append(row)
        print(f"{name}: {row['n']} realisations in {wall:.0f} s -> {path}", flush=True)
    print()
    print(markdown_table(rows))
    if tmp is not None:
        tmp.cleanup()
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
