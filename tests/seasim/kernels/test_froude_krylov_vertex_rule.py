"""The vertex quadrature of the Froude-Krylov force (pressure at the vertices and the
waterline cut points, linear in between) against the edge-midpoint rule.

Calm water: both integrate the linear hydrostatic pressure exactly, so they agree to
round-off (1e-12 of the weight).  In waves the vertex rule interpolates the pressure
instead of evaluating it at the midpoints: an O(h^2) difference that must shrink with the
mesh.  Measured (KCS, regular head wave lambda = L = 230 m, H = 8 m, 5 deg heel, 8 phases):
wave-induced roll moment differs by 0.66 % of its amplitude at 3k triangles and 0.21 % at
10k; heave force 0.8 % and 0.26 %.  The tolerances below are those numbers with ~40 %
margin, and the refinement must reduce the difference by at least 2x (h^2: ~3x here).
"""

import math

import numpy as np
import pytest

from hulls.generators import box_barge
from seasim.kernels.hull_force import HydrostaticFroudeKrylov, QuadratureError, order_vertices_by_height


def test_calm_water_identical_to_edge_midpoint_rule():
    mesh = box_barge(120.0, 20.0, 12.0, n_length=24, n_beam=6, n_depth=4)
    hull = HydrostaticFroudeKrylov(mesh.vertices, mesh.faces)
    for pose in ([0, 0, -6.0, 0.0, 0.0, 0.0], [1.0, -2.0, -5.0, 0.3, 0.04, 0.2], [0, 0, -11.5, -0.6, 0.0, 0.0]):
        a = hull.evaluate(pose, reference_point=(0.5, 0.0, -3.0))
        b = hull.evaluate(pose, reference_point=(0.5, 0.0, -3.0), quadrature="vertices")
        weight = abs(a.force[2])
        np.testing.assert_allclose(b.force, a.force, rtol=0, atol=1e-12 * weight)
        np.testing.assert_allclose(b.moment, a.moment, rtol=0, atol=1e-12 * weight * 120.0)
        assert b.wetted_area == pytest.approx(a.wetted_area, rel=1e-12)
        np.testing.assert_allclose(b.wet_centroid, a.wet_centroid, atol=1e-9)


def _wave_load_difference(resolution):
    import spectra
    from seasim.scenario.model import ShipSpec
    from seasim.ship import ship_from_spec
    ship = ship_from_spec(ShipSpec(hull="kcs", resolution=resolution, loading="design"))
    hull = HydrostaticFroudeKrylov(ship.mesh.vertices, ship.mesh.faces)
    wave = spectra.RegularWave(8.0, length=230.0, direction=math.pi).realisation().component_arrays()
    pose = np.array([0.0, 0.0, -float(ship.draft), math.radians(5.0), 0.0, 0.0])
    calm = hull.evaluate(pose)
    rows = []
    for t in np.linspace(0.0, 2 * math.pi / wave["omega"][0], 9)[:-1]:
        a = hull.evaluate(pose, t, wave)
        b = hull.evaluate(pose, t, wave, quadrature="vertices")
        rows.append([a.force[2] - calm.force[2], b.force[2] - a.force[2],
                     a.moment[0] - calm.moment[0], b.moment[0] - a.moment[0]])
    r = np.abs(np.array(rows)).max(axis=0)
    return r[1] / r[0], r[3] / r[2]  # heave force, roll moment: difference / wave-induced amplitude


def test_wave_load_difference_is_small_and_shrinks_with_the_mesh():
    fz3, mx3 = _wave_load_difference("3k")
    fz10, mx10 = _wave_load_difference("10k")
    # measured on the symmetric library meshes: 3k 1.34 % (heave) and 1.12 % (roll), 10k
    # 0.49 % and 0.35 % (this heeled case in a steep wave is why "auto" keeps the
    # edge-midpoint rule on 3k meshes); bounds 15 % above those
    assert fz3 < 0.0155 and mx3 < 0.013
    assert fz10 < 0.0057 and mx10 < 0.0041
    assert fz10 < fz3 / 2 and mx10 < mx3 / 2


def test_vertex_order_does_not_change_the_load():
    import spectra
    mesh = box_barge(150.0, 24.0, 14.0, n_length=30, n_beam=6, n_depth=5)
    wave = spectra.RegularWave(5.0, length=150.0, direction=math.pi).realisation().component_arrays()
    pose = [0.0, 0.0, -7.0, 0.2, 0.01, 0.0]
    a = HydrostaticFroudeKrylov(mesh.vertices, mesh.faces).evaluate(pose, 3.0, wave, quadrature="vertices")
    v, f = order_vertices_by_height(mesh.vertices, mesh.faces)
    assert np.all(np.diff(v[:, 2]) >= 0)
    b = HydrostaticFroudeKrylov(v, f).evaluate(pose, 3.0, wave, quadrature="vertices")
    np.testing.assert_allclose(b.force, a.force, rtol=1e-13, atol=1e-9)
    np.testing.assert_allclose(b.moment, a.moment, rtol=1e-13, atol=1e-7)


def test_unknown_quadrature_is_refused_with_the_choices():
    mesh = box_barge(50.0, 10.0, 6.0)
    with pytest.raises(QuadratureError, match="edge_midpoints.*vertices"):
        HydrostaticFroudeKrylov(mesh.vertices, mesh.faces).evaluate([0, 0, -3, 0, 0, 0], quadrature="nodes")
