"""Add Capytaine forward-speed coefficients (diffraction per heading, heave-pitch radiation)
with a speed axis to a radiation database file (seasim.radiation.forward_speed_database).

    python tools/forward_speed_database.py seasim/data/bem/s175-1k-kg955.h5 --hull s175 \
        --resolution 1k --froude 0.124 0.25 --omega-min 0.4 --omega-max 0.8 --no-radiation --era
    python tools/forward_speed_database.py seasim/data/bem/kcs-1k-fwd.h5 --hull kcs \
        --resolution 1k --froude 0.1 0.2 0.25 --headings 0 180 --omega-min 0.4 --omega-max 0.69 \
        --no-radiation --era

(the S175 file is the library S175 1k database with KG 9.55 m: ``radiation_database("s175",
dataclasses.replace(load_hull("s175", "1k").loading["ittc"], kg=9.55), "1k", output=...)``;
the KCS one a copy of the shipped ``kcs-1k.h5``).

One BEM solve per (speed, frequency, heading) plus two per (speed, frequency): minutes on
a 1k mesh. The database must have been computed on the same library mesh (its pose and G
are used). Prints the wall time.
"""

from __future__ import annotations

import argparse
import math
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))


def main(argv=None) -> int:
    import numpy as np

    from hulls.library import load_hull
    from seasim.radiation.database import read_database
    from seasim.radiation.forward_speed_database import compute_forward_speed, write_forward_speed

    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("database")
    p.add_argument("--hull", required=True)
    p.add_argument("--resolution", default="1k")
    p.add_argument("--froude", type=float, nargs="+", default=[0.1, 0.2, 0.25])
    p.add_argument("--omega-stride", type=int, default=1, help="use every n-th database frequency")
    p.add_argument("--omega-min", type=float, default=None, help="only database frequencies from this, rad/s")
    p.add_argument("--omega-max", type=float, default=None, help="only database frequencies up to this, rad/s")
    p.add_argument("--headings", type=float, nargs="*", default=None, help="subset of the database headings, deg")
    p.add_argument("--no-radiation", action="store_true")
    p.add_argument("--era", action="store_true",
                   help="also refit the file's state space by ERA on its K(t) (the shipped forward-speed files: "
                        "the frequency-domain fit of these 1k meshes has a fast pitch pole or a poor heave fit)")
    args = p.parse_args(argv)
    ds = read_database(args.database)
    hull = load_hull(args.hull, args.resolution)
    speeds = np.array(args.froude) * math.sqrt(9.80665 * hull.lpp)
    omegas = ds.omega.values[::args.omega_stride]
    if args.omega_min is not None:
        omegas = omegas[omegas >= args.omega_min]
    if args.omega_max is not None:
        omegas = omegas[omegas <= args.omega_max]
    headings = None if args.headings is None else np.radians(args.headings)
    t0 = time.perf_counter()
    fs = compute_forward_speed(ds, hull.mesh, speeds, omegas=omegas, headings=headings,
                               radiation=not args.no_radiation,
                               progress=lambda s, w: print(f"  U {speeds[s]:.2f} m/s, omega {omegas[w]:.3f} rad/s",
                                                           flush=True))
    if args.era:
        from seasim.radiation.database import _put_state_space, write_database
        from seasim.radiation.state_space import damping_r2, fit_state_space

        ss = fit_state_space(ds.time.values, ds.impulse_response.values, r2_target=0.999)
        damping_r2(ss, ds.omega.values, ds.radiation_damping.values)
        for name in ("ss_A", "ss_B", "ss_C", "ss_order", "ss_r2_kernel", "ss_r2_damping"):
            if name in ds:
                del ds[name]
        _put_state_space(ds, ss)
        ds.attrs.update({"state_space_method": ss.notes, "state_space_dt_fit_s": ss.dt_fit})
        write_database(ds, args.database)
    write_forward_speed(fs, args.database)
    print(f"{args.database}: forward speeds {np.round(speeds, 3).tolist()} m/s (Fn {args.froude}), "
          f"{omegas.size} frequencies, {fs.heading.size} headings, {time.perf_counter() - t0:.0f} s")
    return 0


if __name__ == "__main__":
    sys.exit(main())
