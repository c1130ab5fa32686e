"""``seasim stats ENSEMBLE.h5``: statistics of a roll ensemble (non-ergodic parametric roll).

Reads the HDF5 layout of :mod:`seasim.statistics.ensemble_file`
(``/realisations/<i>/time``, ``/realisations/<i>/roll`` in rad, root attrs
``dt`` and ``seed``) and prints each realisation's roll variance with its
confidence interval (autocorrelation-aware), the ergodicity check (homogeneity
test and the paper's pairwise measure at six-sigma), kurtosis, exceedance of
the threshold, up-crossing rate vs Rice and the realisations a target
accuracy needs. Each realisation is used at its own full length; a capsized one
is a failure at its capsize time in the exceedance (survival) estimate, and the
report lists the realisations that ended early, when and why. Every realisation's
checksum is verified: a damaged one is refused by name. ``--discard-s`` defaults
to the scenario's ramp and initial-heel transient as recorded in the file.
``--json`` prints everything as JSON; ``--plot DIR`` writes the figures.
"""

from __future__ import annotations

import json
import math


def register(sub) -> None:
    p = sub.add_parser("stats", help="statistics of a roll ensemble: variance intervals, ergodicity, exceedance",
                       description=__doc__)
    p.add_argument("ensemble", help="ensemble HDF5 file (/realisations/<i>/{time,roll})")
    p.add_argument("--condition", type=int, default=None, metavar="C",
                   help="condition index of a multi-condition ensemble (/conditions/<C>/realisations)")
    p.add_argument("--threshold-deg", type=float, default=20.0, help="roll threshold, deg (default 20)")
    p.add_argument("--discard-s", type=float, default=None,
                   help="start-up transient to drop, s (default: the scenario's [sea] ramp_s plus, with an "
                        "initial heel, five roll periods; the report says what was dropped)")
    p.add_argument("--confidence", type=float, default=0.95,
                   help="confidence of the per-realisation variance intervals (default 0.95)")
    p.add_argument("--k-sigma", type=float, default=3.0,
                   help="half-width of the ergodicity intervals in sigmas (default 3: the paper's six-sigma)")
    p.add_argument("--accuracy", type=float, default=0.1,
                   help="target relative accuracy for the ensemble-size answer (default 0.1)")
    p.add_argument("--plot", metavar="DIR", default=None, help="write the figures into DIR")
    p.add_argument("--json", action="store_true", help="print the full result as JSON")
    p.set_defaults(func=run)


def run(args) -> int:
    from seasim.statistics import ensemble_statistics
    from seasim.statistics.ensemble_file import read_roll_ensemble
    from seasim.statistics.errors import StatisticsInputError

    if not math.isfinite(args.threshold_deg) or args.threshold_deg <= 0:
        raise StatisticsInputError("--threshold-deg", args.threshold_deg, "an angle > 0 in deg",
                                   "Give e.g. --threshold-deg 20.")
    ens = read_roll_ensemble(args.ensemble, condition=getattr(args, "condition", None))
    if args.discard_s is None:
        discard, why = ens.default_discard_s()
    else:
        discard, why = float(args.discard_s), "--discard-s"
    s = ensemble_statistics(ens.records, ens.dt, ends=ens.ends, threshold=math.radians(args.threshold_deg),
                            confidence=args.confidence, discard=discard,
                            ergodicity_k_sigma=args.k_sigma, relative_accuracy=args.accuracy)
    d = s.to_dict()
    d["file"] = str(args.ensemble)
    d["discard_reason"] = why
    d["base_seed"] = ens.base_seed
    d["seeds"] = ens.seeds
    d["realisation_names"] = list(ens.names)
    d["failed_realisations"] = dict(ens.failed)
    d["condition"] = getattr(args, "condition", None)
    if args.plot:
        d["plots"] = [str(p) for p in s.plot(args.plot, names=ens.names)]
    if args.json:
        print(json.dumps(d, indent=1, allow_nan=False))
        return 0
    print(_text_report(d))
    return 0


def _text_report(d: dict) -> str:
    e, x, m, n = d["ergodicity"], d["exceedance"], d["distribution"], d["sample_size"]
    r, names = d["realisations"], d["realisation_names"]
    early = d["ended_early"]
    lines = [
        f"{d['file']}: {d['n_realisations']} realisations at dt = {d['dt_s']:g} s, up to {d['duration_s']:g} s "
        f"analysed each; first {d['discard_s']:g} s discarded ({d['discard_reason']})",
    ]
    if early:
        kinds = {}
        for row in early:
            kinds.setdefault(row["event"], []).append(f"{names[row['index']]} at {row['time_s']:g} s")
        lines.append(f"  {len(early)} of {d['n_realisations']} ended early: "
                     + "; ".join(f"{ev}: {', '.join(w)}" for ev, w in kinds.items())
                     + " (each used at its own length; a capsize counts as an exceedance at its time)")
    for name, why in d.get("failed_realisations", {}).items():
        lines.append(f"  not analysed: realisation {name} failed ({why}); seasim ensemble retries it on resume")
    skipped = [names[i] for i in range(d["n_realisations"]) if i not in d["analysed_realisations"]]
    if skipped:
        lines.append(f"  realisations {', '.join(skipped)} end within the discarded transient: used only in the "
                     "exceedance estimate")
    lines.append(f"roll variance per realisation, {100 * d['confidence']:g} % interval ({d['interval_method']}):")
    for i in range(d["n_realisations"]):
        end = d["end_event"][i]
        tail = f"  {d['record_length_s'][i]:7.1f} s  {end}"
        if r["variance_deg2"][i] is None:
            lines.append(f"  {names[i]:>4}  {'-':>10}{tail}")
            continue
        lines.append(f"  {names[i]:>4}  {r['variance_deg2'][i]:10.4g} deg^2  [{r['variance_lower_deg2'][i]:10.4g}, "
                     f"{r['variance_upper_deg2'][i]:10.4g}]  n_eff {r['equivalent_independent_samples'][i]:7.1f}{tail}")
    lo, hi = x["probability_ever_exceeded_interval"]
    lines += [
        f"ensemble roll variance {d['ensemble_variance_deg2']:.4g} deg^2 (std {d['ensemble_std_deg']:.3g} deg)",
        f"ergodicity: homogeneity Q = {e['homogeneity_q']:.4g} on {e['homogeneity_dof']} dof, "
        f"p = {e['homogeneity_p_value']:.3g}, I^2 = {e['i_squared']:.2f} -> "
        f"{'ERGODIC' if e['ergodic'] else 'NON-ERGODIC'} at {100 * e['significance']:g} %",
        f"  pairwise error at {e['k_sigma']:g} sigma ({100 * e['confidence']:.2f} %): "
        f"{100 * e['pairwise_error_fraction']:.2f} % of pairs (ergodic baseline "
        f"{100 * e['pairwise_error_if_ergodic']:.2f} %); intervals containing the ensemble variance "
        f"{100 * e['containing_ensemble_fraction']:.0f} %",
        f"distribution: skewness {m['skewness']:.3g} +- {m['skewness_standard_error']:.2g}, excess kurtosis "
        f"{m['excess_kurtosis']:.3g} +- {m['excess_kurtosis_standard_error']:.2g}",
        f"threshold {x['threshold_deg']:g} deg: P(exceeded in the {x['horizon_s']:g} s analysed) "
        f"{x['probability_ever_exceeded']:.3g} [{lo:.3g}, {hi:.3g}] ({x['probability_ever_exceeded_method']}); "
        f"{x['n_censored']} realisations never exceed it",
        f"  time fraction {x['pooled_time_fraction']:.4g} (Gaussian {x['gaussian_time_fraction']:.4g}); up-crossing "
        f"rate {_rate(x['upcrossing_rate_per_s'])} /s (Rice, Gaussian: {x['rice_upcrossing_rate_per_s']:.4g} /s)",
        f"  first exceedance, s after the transient: " + ", ".join(
            f"{names[i]}: {'-' if t is None else format(t, '.1f')}"
            + (" (capsize)" if d["realisations"]["exceeded_by_end_event"][i] else "")
            for i, t in enumerate(r["first_exceedance_time_s"])),
        f"realisations for +-{100 * n['relative_accuracy']:g} % at {100 * n['confidence']:g} %: variance "
        f"{_n(n['realisations_for_variance'])}, time fraction {_n(n['realisations_for_time_fraction'])}, "
        f"P(ever exceeded) {_n(n['realisations_for_ever_exceeded'])}",
    ]
    if "plots" in d:
        lines.append("plots: " + ", ".join(d["plots"]))
    return "\n".join(lines)


def _rate(v) -> str:
    return "n/a" if v is None else f"{v:.4g}"


def _n(v) -> str:
    return "n/a (never observed)" if v is None else f"{int(v)}"
