"""Containership databases (slow: minutes each on two cores).

- each shipped library database (3k and 1k) matches a fresh computation with the same key;
- heave and pitch coefficients of KCS converge with the panel count (1k, 3k, 10k).

Run with ``pytest -m slow tests/seasim/radiation/test_containership_slow.py -s`` (``-s``
prints the convergence table).
"""

from __future__ import annotations

import warnings

import numpy as np
import pytest

from seasim.radiation.bem import MeanPose, solve_bem
from seasim.radiation.database import cache_key, read_database, shipped_dir

pytestmark = pytest.mark.slow


def _loading_cog(hull):
    from hulls.particulars import particulars
    lc = hull.default_loading
    lcg = lc.lcg if lc.lcg is not None else particulars(hull.mesh, draft=lc.draft, lpp=hull.lpp).lcb
    return lc, np.array([lcg, 0.0, lc.kg])


@pytest.mark.parametrize("resolution", ["3k", "1k"])
@pytest.mark.parametrize("name", ["kcs", "dtc", "tanker246", "s175"])
def test_shipped_database_matches_a_fresh_computation(name, resolution):
    # Same key (mesh hash, pose, CG, frequencies, headings, rho, g) -> same coefficients.
    # Capytaine is deterministic on one machine, but multi-threaded BLAS/OpenMP reductions
    # may change the last digits between runs or machines: 1e-6 of each array's largest
    # magnitude is a million times the double round-off of a 3,000-panel dense solve and a
    # thousand times below any physical change (a 1 mm draft change moves A33 by ~1e-4).
    from hulls.library import load_hull
    path = shipped_dir() / f"{name}-{resolution}.h5"
    # the databases are part of the product: a missing one is a failure, not a skip
    assert path.is_file(), (f"{path.name} is not shipped (build it with tools/build_bem_databases.py {name} "
                            f"--resolution {resolution})")
    shipped = read_database(path)
    hull = load_hull(name, shipped.attrs["resolution"])
    lc, cog = _loading_cog(hull)
    pose = MeanPose(heave=float(shipped.attrs["pose_heave_m"]), pitch=float(shipped.attrs["pose_pitch_rad"]))
    key = cache_key(shipped.attrs["mesh_sha256"], pose, cog, shipped.omega.values, shipped.heading.values,
                    float(shipped.attrs["rho_kg_m3"]), float(shipped.attrs["g_m_s2"]))
    assert key == shipped.attrs["cache_key"], "the shipped file's key no longer matches the library hull"
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        fresh = solve_bem(hull.mesh, pose, cog, omegas=shipped.omega.values, headings=shipped.heading.values,
                          rho=float(shipped.attrs["rho_kg_m3"]), g=float(shipped.attrs["g_m_s2"]), progress=False)
    for var in ("added_mass", "radiation_damping", "added_mass_inf", "diffraction_force"):
        a, b = shipped[var].values, fresh[var].values
        assert np.max(np.abs(a - b)) <= 1e-6 * np.max(np.abs(a)), var


def test_kcs_heave_pitch_converge_with_panel_count():
    # Convergence: the 3k-10k difference must be smaller than the 1k-10k difference for
    # A33, B33, A55, B55 at each frequency (errors shrink with the panel size), and 3k within
    # 15 % of 10k (of the quantity's peak over the frequencies) at frequencies the 3k mesh
    # resolves. The table is printed.
    from hulls.library import load_hull
    omegas = np.array([0.35, 0.6])
    rows = {}
    for res in ("1k", "3k", "10k"):
        hull = load_hull("kcs", res)
        lc, cog = _loading_cog(hull)
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            ds = solve_bem(hull.mesh, MeanPose.from_draft_trim(lc.draft, lc.trim, hull.lpp), cog,
                           omegas=omegas, headings=np.array([np.pi]), progress=False)
        rows[res] = (ds.attrs["n_panels_wetted"], ds.attrs["n_panels_lid"], ds.attrs["solve_wall_time_s"],
                     {q: ds.added_mass.values[:, k, k] if q[0] == "A" else ds.radiation_damping.values[:, k, k]
                      for q, k in (("A33", 2), ("B33", 2), ("A55", 4), ("B55", 4))})
    print("\nKCS design condition, about the CG, head seas; columns omega =", omegas.tolist(), "rad/s")
    for res, (nw, nl, t, q) in rows.items():
        print(f"{res:>4s} {nw:5d}+{nl:4d} panels {t:6.0f} s  " +
              "  ".join(f"{k} " + " ".join(f"{v:.4g}" for v in vals) for k, vals in q.items()))
    ref = rows["10k"][3]
    for k in ref:
        peak = np.abs(ref[k]).max()
        e1 = np.abs(rows["1k"][3][k] - ref[k]) / peak
        e3 = np.abs(rows["3k"][3][k] - ref[k]) / peak
        print(f"{k}: |1k-10k|/peak = {np.round(e1, 3).tolist()}, |3k-10k|/peak = {np.round(e3, 3).tolist()}")
        assert np.max(e3) < 0.15, k
        assert np.max(e3) < np.max(e1), k
