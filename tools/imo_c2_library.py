"""IMO MSC.1/Circ.1627 parametric roll (level 1, level-2 C1 and C2) on the library hulls.

    python tools/imo_c2_library.py                 # default C2 settings (3-hour runs)
    python tools/imo_c2_library.py --fast          # coarse settings, a quick look
    python tools/imo_c2_library.py --hulls kcs tanker246 --seeds 1 2 3
    python tools/imo_c2_library.py --hulls kcs --crest-model moving_crest
    python tools/imo_c2_library.py --hulls kcs --bilge-keel 60 0.4

Prints one markdown row per hull and seed: GM, T_phi, level-1 dGM/GM against R_PR,
C1, the seven C2 terms, C2 and the level-2 verdict, and the wall time. No bilge keels
(A_k = 0; the library has none), T_phi the natural roll period with I44 + A44(omega_n)
from the shipped database (``natural_roll_period_of_ship``), the first loading condition of each hull, 3k meshes. Service speeds: the hulls' design
speeds (KCS 24 kn, DTC 25 kn, S175 22 kn, Fn ~ 0.22-0.27; the tanker's 15 kn is an
estimate).
"""

from __future__ import annotations

import argparse
import math
import time

from hulls.library import load_hull
from seasim.criteria.imo import constants as C
from seasim.criteria.imo.level1 import default_gm_in_wave, imo_level1
from seasim.criteria.imo.level2 import imo_level2_first_check
from seasim.criteria.imo.second_check import imo_level2_second_check_for_ship, natural_roll_period_of_ship
from seasim.criteria.imo.second_check_settings import FAST_SETTINGS, SecondCheckSettings
from seasim.scenario.model import ShipSpec
from seasim.ship import ship_from_spec

KNOT = 0.514444
SERVICE_SPEED_KN = {"kcs": 24.0, "dtc": 25.0, "s175": 22.0, "tanker246": 15.0}


def one(name: str, settings: SecondCheckSettings, resolution: str, bilge_keel=(0.0, 0.0)) -> str:
    t0 = time.monotonic()
    hull = load_hull(name, resolution)
    ship = ship_from_spec(ShipSpec(hull=name, resolution=resolution, loading=hull.default_loading.name))
    v = SERVICE_SPEED_KN[name] * KNOT
    lv1 = imo_level1(ship.mesh, length=hull.lpp, beam=hull.beam, depth=hull.depth, draft=ship.draft, kg=ship.kg,
                     bilge_keel_area=2.0 * bilge_keel[0] * bilge_keel[1], full_load_draft=hull.design_draft or ship.draft, lcg=ship.lcg)
    T, t_src = natural_roll_period_of_ship(ship)
    hook = default_gm_in_wave(ship.mesh, draft=ship.draft, kg=ship.kg, min_wave_length=float(C.WAVE_CASE_LENGTH.min()))
    lv2 = imo_level2_first_check(gm_calm=lv1.gm, r_pr=lv1.r_pr, service_speed=v, roll_period=T, gm_in_wave=hook,
                                 lcg=ship.lcg)
    c2 = imo_level2_second_check_for_ship(ship, service_speed=v, roll_period=T, settings=settings,
                                          roll_period_source=t_src, bilge_keel_length=bilge_keel[0],
                                          bilge_keel_breadth=bilge_keel[1])
    terms = " | ".join(f"{t.value:.4f}" for t in c2.terms)
    level2 = "vulnerable" if (lv2.vulnerable and c2.vulnerable) else "not vulnerable"
    return (f"| {name} | {ship.loading_name} | {SERVICE_SPEED_KN[name]:g} | {ship.gm:.3g} | {T:.3g} | "
            f"{lv1.ratio:.3g} / {lv1.r_pr:.3g} | {lv2.c1:.3f} | {terms} | {c2.c2:.4f} | {level2} | "
            f"{settings.seed} | {time.monotonic() - t0:.0f} |")


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--hulls", nargs="+", default=["kcs", "dtc", "s175", "tanker246"], choices=sorted(SERVICE_SPEED_KN))
    p.add_argument("--fast", action="store_true", help="coarse C2 settings (900 s runs, 64 components)")
    p.add_argument("--seeds", nargs="+", type=int, default=[1], help="seeds of the effective-wave realisations")
    p.add_argument("--resolution", default="3k", choices=("1k", "3k", "10k"))
    p.add_argument("--wave-model", default="irregular", choices=("irregular", "regular_significant"))
    p.add_argument("--crest-model", default="grim", choices=("grim", "moving_crest"))
    p.add_argument("--bilge-keel", nargs=2, type=float, default=(0.0, 0.0), metavar=("LENGTH", "BREADTH"),
                   help="bilge keel length (one side) and breadth, m (default none)")
    a = p.parse_args(argv)
    base = (FAST_SETTINGS if a.fast else SecondCheckSettings()).replace(wave_model=a.wave_model,
                                                                          crest_model=a.crest_model)
    print(f"C2 settings: {'fast' if a.fast else 'default'}: {base.duration:.0f} s x {base.n_realisations} per sea "
          f"state, dt {base.dt} s, {base.n_components} components, roll limit {math.degrees(base.roll_limit):g} deg; "
          f"R_PR1 {C.R_PR1}, R_PR2 {C.R_PR2}; wave model {base.wave_model}, crest model {base.crest_model}, "
          f"bilge keels {a.bilge_keel[0]:g} x {a.bilge_keel[1]:g} m")
    print("| hull | loading | V_S kn | GM m | T_phi s | L1 dGM/GM / R_PR | C1 | C2h(1) | C2h(0.866) | C2h(0.5) | C2h(0) "
          "| C2f(1) | C2f(0.866) | C2f(0.5) | C2 | level 2 | seed | s |")
    print("|" + "---|" * 18)
    for name in a.hulls:
        for seed in a.seeds:
            print(one(name, base.replace(seed=seed), a.resolution, tuple(a.bilge_keel)), flush=True)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
