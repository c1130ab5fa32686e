"""Zero-speed diffraction at forward speed against Capytaine's forward-speed diffraction.

    python tools/diffraction_speed_mapping.py seasim/data/bem/s175-1k-kg955.h5 seasim/data/bem/kcs-1k-fwd.h5

For every stored speed, heading and wave frequency omega_0 of a database's speed axis
(``tools/forward_speed_database.py``), the heave force and pitch moment of the diffraction
force model's two zero-speed mappings (``seasim.forces.diffraction.zero_speed_diffraction``:
the coefficient at the wave frequency omega_0, and at the encounter frequency |omega_e|)
beside Capytaine's forward-speed solution of the same incident wave, all in the force
model's convention (complex amplitude per unit wave amplitude, force oscillating at
omega_e).  Prints, per speed and heading, the magnitude ratio to Capytaine (min..max over
the band) and the complex error over the band, ||X - X_cpt|| / ||X_cpt|| (2-norms over the
band's frequencies), and the same error relative to the whole wave excitation
||X_FK + X_cpt|| (Froude-Krylov of the true wave plus diffraction, what drives the motion).
"""

from __future__ import annotations

import argparse
import math
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

MAPPINGS = ("wave_frequency", "encounter_mapping")


def compare(path: str) -> list[dict]:
    """One row per (speed, heading, dof, mapping): ratio range and rms complex errors."""
    from seasim.forces.diffraction import zero_speed_diffraction
    from seasim.radiation.database import read_database
    from seasim.radiation.forward_speed_database import diffraction_at_speed, read_forward_speed

    ds = read_database(path)
    fs = read_forward_speed(path)
    if fs is None:
        raise SystemExit(f"{path}: no forward-speed axis (python tools/forward_speed_database.py {path} --hull ...)")
    g = float(ds.attrs.get("g_m_s2", 9.80665))
    lpp = float(ds.attrs.get("lpp_m", 0.0)) or None
    om_db, hd_db = ds.omega.values, ds.heading.values
    Xd = ds["diffraction_force"].transpose("omega", "heading", "influenced_dof").values
    Xfk = ds["froude_krylov_check_only"].transpose("omega", "heading", "influenced_dof").values
    rows = []
    for U in fs.forward_speed.values:
        om, hd, X_cpt = diffraction_at_speed(fs, ds, float(U))
        for h, b in enumerate(hd):
            bb = np.full(om.size, b)
            we = om - om * om / g * U * math.cos(b)
            fk = zero_speed_diffraction(om_db, hd_db, Xfk, om, we, bb, "wave_frequency")
            for mapping in MAPPINGS:
                X = zero_speed_diffraction(om_db, hd_db, Xd, om, we, bb, mapping)
                for d, name in ((2, "heave"), (4, "pitch")):
                    ref = X_cpt[:, h, d]
                    ratio = np.abs(X[:, d]) / np.abs(ref)
                    err_d = float(np.linalg.norm(X[:, d] - ref) / np.linalg.norm(ref))
                    err_t = float(np.linalg.norm(X[:, d] - ref) / np.linalg.norm(fk[:, d] + ref))
                    rows.append(dict(hull=ds.attrs.get("hull", Path(path).stem), U=float(U),
                                     Fn=float(U) / math.sqrt(g * lpp) if lpp else float("nan"),
                                     heading_deg=math.degrees(b), dof=name, mapping=mapping,
                                     ratio_min=float(ratio.min()), ratio_max=float(ratio.max()),
                                     err_diffraction=float(err_d), err_excitation=float(err_t),
                                     overtaken=int(np.sum(we < 0)), n=int(om.size)))
    return rows


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("databases", nargs="+")
    p.add_argument("--lpp", type=float, nargs="*", default=None, help="Lpp per database, m (for Fn)")
    args = p.parse_args(argv)
    print("hull | U m/s | heading | dof | mapping | |X|/|X_cpt| min..max | err / diffraction | "
          "err / excitation | overtaken/n")
    for path in args.databases:
        for r in compare(path):
            print(f"{r['hull']} | {r['U']:.2f} | {r['heading_deg']:.0f} | {r['dof']} | {r['mapping']} | "
                  f"{r['ratio_min']:.2f}..{r['ratio_max']:.2f} | {r['err_diffraction']:.2f} | "
                  f"{r['err_excitation']:.2f} | {r['overtaken']}/{r['n']}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
