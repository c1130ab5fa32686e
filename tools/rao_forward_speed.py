"""Heave and pitch RAOs in regular head waves at forward speed, one table: the simulator
(time domain), the frequency-domain linearisation of the same model, and Capytaine's own
forward-speed solution, with their ratios.

    python tools/rao_forward_speed.py --hull s175 --database seasim/data/bem/s175-1k-kg955.h5 \
        --kg 9.55 --froude 0 0.1 0.2 0.25 --lam 0.8 1.0 1.3 1.5 [--time-domain]
    python tools/rao_forward_speed.py --hull kcs --resolution 1k --froude 0.1 0.2 --lam 1.0 1.3

Columns per (Fn, lambda/L): omega_e; the frequency-domain model
(seasim.radiation.rao.time_domain_model_rao) with the forward-speed radiation terms and
the zero-speed diffraction of the real wave at omega_0 ("FD stf": the defaults for a
database without a speed axis), the same with the zero-speed diffraction at omega_e
("FD stf D(we)"), the same with the database's forward-speed diffraction
("FD stf+fsD", where it has a speed axis), and the old model ("FD none": zero-speed
radiation on body-axis velocities only and zero-speed diffraction at omega_e); Capytaine's
forward-speed RAO ("cpt U": speed-dependent A, B and diffraction, 3-D, on the same mesh);
with --time-domain the simulator (state-space memory, 1 m wave, 300 s, the last 140 s fitted
at omega_e) and its ratio to "FD stf". Heave in m/m, pitch in deg/m; "stf/cpt" is the ratio.
"""

from __future__ import annotations

import argparse
import math
import sys
import warnings
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

G = 9.80665


def build_ship(hull: str, resolution: str, loading: str, kg: float | None):
    from seasim.scenario.model import ShipSpec
    from seasim.ship import ship_from_spec

    return ship_from_spec(ShipSpec(hull=hull, resolution=resolution, loading=loading, kg=kg))


def restoring_matrix(sim):
    """The heave-pitch restoring matrix of the simulation (``seasim.radiation.rao``)."""
    from seasim.radiation.rao import heave_pitch_restoring

    return heave_pitch_restoring(sim)


def heave_pitch_simulation(ship, ds, lam_ratio, speed, *, amplitude=0.5, duration=300.0, dt=0.1, run=True,
                           speed_terms="salvesen_tuck_faltinsen", radiation="radiation_state_space",
                           heading=math.pi):
    """(amplitudes (heave m, pitch rad) at omega_e or None, simulation, omega_0, omega_e)."""
    import numpy as np

    import spectra
    from seasim.radiation.rao import HEAVE_PITCH, encounter_frequency
    from seasim.simulator import build_simulation, run_simulation

    wave = spectra.RegularWave(2 * amplitude, length=lam_ratio * ship.hydrostatics.lpp).realisation(ramp_duration=30.0)
    sim = build_simulation(ship, wave, forces=("hydrostatics_froude_krylov", "gravity", radiation, "diffraction"),
                           force_settings={radiation: {"database": ds, "speed_terms": speed_terms},
                                           "diffraction": {"database": ds}},
                           dofs=("heave", "pitch"), heading=heading, speed=speed, dt=dt, duration=duration)
    w0 = float(sim.context.waves.omega[0])
    we = encounter_frequency(w0, speed, heading, float(sim.context.waves.g))
    if not run:
        return None, sim, w0, we
    res = run_simulation(sim)
    steady = res.time > duration - 140.0
    t = res.time[steady]
    basis = np.column_stack([np.cos(we * t), np.sin(we * t), np.ones_like(t)])
    amp = []
    for i in HEAVE_PITCH:
        c, *_ = np.linalg.lstsq(basis, res.states[steady, i], rcond=None)
        amp.append(math.hypot(c[0], c[1]))
    return np.array(amp), sim, w0, we


def rao_rows(hull, resolution, loading, kg, database, froudes, lams, *, time_domain=False, capytaine=True):
    """One dict per (Fn, lambda/L) with the RAO magnitudes of each model (m/m, rad/m)."""
    import numpy as np

    from hulls.library import load_hull
    from seasim.radiation.bem import MeanPose, capytaine_body
    from seasim.radiation.database import read_database
    from seasim.radiation.forward_speed_database import read_forward_speed
    from seasim.radiation.rao import capytaine_forward_speed_rao, time_domain_model_rao

    ds = read_database(database)
    fs = read_forward_speed(database)
    ship = build_ship(hull, resolution, loading, kg)
    lpp = ship.hydrostatics.lpp
    body = None
    if capytaine:
        pose = MeanPose(heave=float(ds.attrs["pose_heave_m"]), pitch=float(ds.attrs["pose_pitch_rad"]))
        body, _, _ = capytaine_body(load_hull(hull, resolution).mesh, pose, np.asarray(ds.attrs["cog_body_m"], float))
    rows = []
    for fn in froudes:
        speed = fn * math.sqrt(G * lpp)
        for lam in lams:
            with warnings.catch_warnings():
                warnings.simplefilter("ignore")
                amp, sim, w0, we = heave_pitch_simulation(ship, database, lam, speed, run=time_domain)
            M = np.diag([sim.mass, sim.inertia[1, 1]])
            C = restoring_matrix(sim)
            row = {"fn": fn, "speed": speed, "lam": lam, "omega0": w0, "omega_e": we,
                   "stf": np.abs(time_domain_model_rao(ds, M, C, w0, speed=speed)),
                   "stf_we": np.abs(time_domain_model_rao(ds, M, C, w0, speed=speed,
                                                          zero_speed_mapping="encounter_mapping")),
                   "none": np.abs(time_domain_model_rao(ds, M, C, w0, speed=speed, speed_terms="none",
                                                        zero_speed_mapping="encounter_mapping"))}
            if fs is not None:
                row["stf_fsd"] = np.abs(time_domain_model_rao(ds, M, C, w0, speed=speed, forward_speed=fs))
            if capytaine:
                row["cpt"] = np.abs(capytaine_forward_speed_rao(body, M, C, w0, speed=speed,
                                                                rho=float(ds.attrs["rho_kg_m3"]),
                                                                g=float(ds.attrs["g_m_s2"]))[0])
            if time_domain:
                row["td"] = amp / 0.5
            rows.append(row)
    return rows


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--hull", default="kcs")
    p.add_argument("--resolution", default="1k")
    p.add_argument("--loading", default="")
    p.add_argument("--kg", type=float, default=None, help="KG override, m")
    p.add_argument("--database", default=None, help="radiation database (default: seasim/data/bem/<hull>-3k.h5)")
    p.add_argument("--froude", type=float, nargs="+", default=[0.0, 0.1, 0.2, 0.25])
    p.add_argument("--lam", type=float, nargs="+", default=[0.8, 1.0, 1.3, 1.5])
    p.add_argument("--time-domain", action="store_true", help="also run the simulator (minutes per row)")
    p.add_argument("--no-capytaine", action="store_true")
    args = p.parse_args(argv)
    database = args.database or str(ROOT / "seasim" / "data" / "bem" / f"{args.hull}-3k.h5")
    rows = rao_rows(args.hull, args.resolution, args.loading, args.kg, database, args.froude, args.lam,
                    time_domain=args.time_domain, capytaine=not args.no_capytaine)
    print(f"{args.hull} {args.resolution} mesh, database {Path(database).name}, head seas; heave m/m, pitch deg/m")
    cols = [("none", "FD none"), ("stf_we", "FD stf D(we)"), ("stf", "FD stf"), ("stf_fsd", "FD stf+fsD"), ("td", "TD"), ("cpt", "cpt U")]
    cols = [(k, n) for k, n in cols if k in rows[0]]
    head = "| Fn | lambda/L | omega_e | " + " | ".join(f"{n} h, p" for _, n in cols) + " |"
    ref = "cpt" if "cpt" in rows[0] else None
    if ref:
        head += " " + " | ".join(f"{n}/cpt h, p" for k, n in cols if k != "cpt") + " |"
    print(head)
    print("|" + "---|" * (head.count("|") - 1))
    for r in rows:
        line = f"| {r['fn']:.3f} | {r['lam']:.2f} | {r['omega_e']:.3f} | "
        line += " | ".join(f"{r[k][0]:.3f}, {math.degrees(r[k][1]):.3f}" for k, _ in cols) + " |"
        if ref:
            line += " " + " | ".join(f"{r[k][0] / r[ref][0]:.3f}, {r[k][1] / r[ref][1]:.3f}"
                                     for k, _ in cols if k != "cpt") + " |"
        print(line, flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
