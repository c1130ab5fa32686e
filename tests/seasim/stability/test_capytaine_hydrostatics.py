"""Calm-water hydrostatics of KCS and DTC: the kernel against Capytaine 3.

Capytaine integrates on its own clipped mesh (``immersed_part``). With its default
one-point (panel centroid) quadrature the volume (linear integrand on a flat panel) and
C33 (the waterplane area) are exact, but z_B, int y^2 dA and int x^2 dA (quadratic
integrands) are not: the differences measure that quadrature error (KCS: z_B 6e-4 of the
draft, C55 1.1e-3, C44 32 % because KCS's GM is only 0.6 m and C44 = rho g V GM is a small
difference of large terms). With "Gauss-Legendre 2", exact for quadratics, everything
agrees with our exact polyhedral integrals to round-off (measured <= 3e-14).
"""

import importlib.util
import sys
from pathlib import Path

import capytaine  # noqa: F401  (a dependency of seasim: a missing one fails, never skips)
import pytest

from seasim.scenario import ShipSpec
from seasim.ship import ship_from_spec

_TOOL = Path(__file__).resolve().parents[3] / "tools" / "compare_capytaine_hydrostatics.py"
_spec = importlib.util.spec_from_file_location("compare_capytaine_hydrostatics", _TOOL)
compare = importlib.util.module_from_spec(_spec)
sys.modules[_spec.name] = compare
_spec.loader.exec_module(compare)


@pytest.fixture(scope="module", params=["kcs", "dtc"])
def both(request):
    ship = ship_from_spec(ShipSpec(hull=request.param, resolution="3k", loading="design"))
    return (ship, compare.kernel_hydrostatics(ship), compare.capytaine_hydrostatics(ship),
            compare.capytaine_hydrostatics(ship, "Gauss-Legendre 2"))


def test_gauss_legendre_capytaine_matches_to_round_off(both):
    ship, ours, _, gl2 = both
    d = compare.relative_differences(ours, gl2, ship)
    for key, value in d.items():
        assert value < 1e-10, (key, value)   # measured <= 3e-14


def test_centroid_capytaine_differs_only_by_its_quadrature(both):
    ship, ours, centroid, _ = both
    d = compare.relative_differences(ours, centroid, ship)
    assert d["volume"] < 1e-12 and d["c33"] < 1e-12     # exact under both rules
    # quadratic integrands, one-point rule: measured x_B 1.2e-5 L, z_B 6e-4 T, C55 1.1e-3;
    # tolerances 1e-4, 3e-3, 5e-3
    assert d["x_b"] < 1e-4 and d["z_b"] < 3e-3 and d["c55"] < 5e-3
    # C44 = rho g (int y^2 dA + V (z_B - z_G)): judge its error against rho g V BM, the
    # size of the waterplane term the quadrature touches (measured 2.1 % KCS, 0.8 % DTC)
    rgv_bm = 1025.0 * 9.80665 * ours["volume"] * ship.hydrostatics.bm_t
    assert abs(centroid["c44"] - ours["c44"]) < 0.04 * rgv_bm
    assert centroid["c44"] < ours["c44"]  # the centroid rule underestimates int y^2 dA
