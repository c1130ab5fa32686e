"""Build the shipped radiation databases into seasim/data/bem/ (one command per hull).

    python tools/build_bem_databases.py kcs dtc tanker246 s175
    python tools/build_bem_databases.py kcs dtc tanker246 s175 --resolution 1k

Each is the hull's first loading condition (s175: "ittc") at the defaults of
:func:`seasim.radiation.database.radiation_database` (3k or 1k mesh, written as
``<hull>-<resolution>.h5``, the key ``database = "library"`` looks for; 40 frequencies from the
lower of wavelength 8 Lpp and half the roll natural frequency up to wavelength Lpp/12,
headings 0..180 deg every 30; the frequency-domain state-space fit). Prints the wall time.

    python tools/build_bem_databases.py kcs dtc tanker246 --refit-state-space

refits only the state-space models of the shipped files from their own A(omega), B(omega),
A_inf and K(t) (seconds, no BEM solve), after checking that each file's cache key still
matches the library hull; the coefficients (what the slow test "shipped == fresh"
compares with a new solve) are left bit for bit as they were.
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from seasim.radiation.database import (DEFAULT_N_OMEGA, DEFAULT_RESOLUTION,  # noqa: E402
                                       radiation_database, read_database, refit_state_space, shipped_dir,
                                       write_database)

SHIPPED = ("kcs", "dtc", "tanker246", "s175")


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("hulls", nargs="+", choices=SHIPPED)
    p.add_argument("--resolution", default=DEFAULT_RESOLUTION)
    p.add_argument("--n-omega", type=int, default=DEFAULT_N_OMEGA)
    p.add_argument("--refit-state-space", action="store_true",
                   help="refit the state-space models of the shipped files only (no BEM solve)")
    p.add_argument("--era", action="store_true",
                   help="with --refit-state-space: fit by ERA on K(t) instead of the frequency-domain fit "
                        "(the 1k meshes' coefficients are too rough for the rational fit: S175 1k gets a "
                        "277 1/s pitch pole from it)")
    args = p.parse_args(argv)
    if args.refit_state_space:
        return refit(args.hulls, args.resolution, fit="era" if args.era else "frequency")
    for name in args.hulls:
        t0 = time.perf_counter()
        out = shipped_dir() / f"{name}-{args.resolution}.h5"
        ds, path = radiation_database(name, None, args.resolution, n_omega=args.n_omega, output=out,
                                      force=True, return_path=True)
        print(f"{name}: {path} {path.stat().st_size / 1e6:.2f} MB, {ds.attrs['n_panels_wetted']} + "
              f"{ds.attrs['n_panels_lid']} panels, {ds.omega.size} omegas, {ds.heading.size} headings, "
              f"solve {ds.attrs['solve_wall_time_s']:.0f} s, total {time.perf_counter() - t0:.0f} s")
    return 0


def _key_of_library_hull(ds, name):
    from hulls.library import load_hull
    from hulls.particulars import particulars
    from seasim.radiation.bem import MeanPose
    from seasim.radiation.database import cache_key

    hull = load_hull(name, ds.attrs["resolution"])
    lc = hull.default_loading
    lcg = lc.lcg if lc.lcg is not None else particulars(hull.mesh, draft=lc.draft, lpp=hull.lpp).lcb
    pose = MeanPose(heave=float(ds.attrs["pose_heave_m"]), pitch=float(ds.attrs["pose_pitch_rad"]))
    return cache_key(ds.attrs["mesh_sha256"], pose, np.array([lcg, 0.0, lc.kg]), ds.omega.values,
                     ds.heading.values, float(ds.attrs["rho_kg_m3"]), float(ds.attrs["g_m_s2"]))


def refit(hulls, resolution, fit="frequency") -> int:
    for name in hulls:
        t0 = time.perf_counter()
        path = shipped_dir() / f"{name}-{resolution}.h5"
        ds = read_database(path)
        if _key_of_library_hull(ds, name) != ds.attrs.get("cache_key"):
            print(f"{name}: {path} no longer matches the library hull (cache key); rebuild it fully "
                  f"(python tools/build_bem_databases.py {name})", file=sys.stderr)
            return 1
        ss = refit_state_space(ds, fit=fit)
        write_database(ds, path)
        print(f"{name}: {path} state space refitted in {time.perf_counter() - t0:.0f} s, orders "
              f"{ss.order[np.triu_indices(6)][ss.order[np.triu_indices(6)] > 0].tolist()}; {ss.notes}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
