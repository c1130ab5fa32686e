"""check_mesh / validate_mesh: each defect is detected, counted and explained."""

import numpy as np
import pytest

from hulls import HullMesh, MeshError, box_barge, check_mesh, validate_mesh, wigley


@pytest.fixture
def hull():
    return wigley(100.0, 10.0, 6.0, 10.0, n_length=20, n_depth=6)


def test_generated_hull_passes(hull):
    r = check_mesh(hull)
    assert r.ok and r.watertight and r.winding_consistent and r.outward
    assert r.n_boundary_edges == r.n_nonmanifold_edges == r.n_degenerate_faces == 0
    assert validate_mesh(hull).ok


def test_removed_face_is_reported_not_watertight(hull):
    holed = HullMesh(hull.vertices, hull.faces[1:], name="holed")
    r = check_mesh(holed)
    assert not r.watertight
    assert r.n_boundary_edges == 3          # one missing triangle opens its 3 edges
    with pytest.raises(MeshError) as e:
        validate_mesh(holed)
    msg = str(e.value)
    assert "holed" in msg and "not watertight" in msg and "3 boundary edges" in msg
    assert "repair" in msg and "close_deck" in msg


def test_open_mesh_allowed_when_not_expected_closed(hull):
    holed = HullMesh(hull.vertices, hull.faces[1:], name="holed")
    assert check_mesh(holed, expect_closed=False).ok


def test_all_normals_flipped_detected(hull):
    inv = HullMesh(hull.vertices, hull.faces[:, ::-1], name="inside-out")
    r = check_mesh(inv)
    assert r.watertight and r.winding_consistent and not r.outward
    assert r.signed_volume == pytest.approx(-hull.volume, rel=1e-12)
    with pytest.raises(MeshError, match="inside-out: normals point inward"):
        validate_mesh(inv)


def test_some_normals_flipped_detected(hull):
    f = hull.faces.copy()
    f[[0, 10, 20]] = f[[0, 10, 20], ::-1]
    r = check_mesh(HullMesh(hull.vertices, f, name="mixed"))
    assert not r.winding_consistent
    # every flipped face that has all its neighbours unflipped reverses its 3 edges
    assert r.n_inconsistent_edges == 9
    assert any("inconsistent winding: 3 of" in m and "(9 edges traversed" in m for m in r.messages)


def test_millimetre_hull_flagged_with_the_fix():
    mm = box_barge(262.0, 32.0, 20.0).scaled(1000.0)
    mm.name = "ship_mm"
    r = check_mesh(mm)
    assert not r.plausible_units
    with pytest.raises(MeshError) as e:
        validate_mesh(mm)
    msg = str(e.value)
    assert "ship_mm" in msg and "implausible units: length 262000" in msg
    assert "millimetres; scale by 0.001" in msg


def test_degenerate_faces_counted():
    m = box_barge(10.0, 4.0, 2.0, n_length=2, n_beam=2, n_depth=2)
    v = np.vstack([m.vertices, [[0.0, 0.0, 1.0]]])        # a point on no face of the box
    n = len(v) - 1
    # two sliver triangles: collinear corners (zero area) and one repeated vertex
    extra = np.array([[0, 1, 1], [n, n, 2]])
    r = check_mesh(HullMesh(v, np.vstack([m.faces, extra]), name="slivers"))
    assert r.n_degenerate_faces == 2
    assert any("2 degenerate faces" in s for s in r.messages)


def test_length_range_validated():
    with pytest.raises(ValueError, match="length_range"):
        check_mesh(box_barge(1, 1, 1), length_range=(10.0, 1.0))


def test_reference_point_is_stated_and_departures_noted():
    ok = check_mesh(box_barge(100.0, 20.0, 10.0))
    assert ok.notes == [] and "z from 0 to 10 m" in ok.reference
    # DTC-like frame: x = 0 at the aft perpendicular; GDF-like: origin on the waterline
    r = check_mesh(box_barge(100.0, 20.0, 10.0).translated(dx=50.0, dz=-6.0))
    assert r.ok                                    # notes are not errors
    assert any("keel at z = -6 m" in n and "dz=6" in n for n in r.notes)
    assert any("not at midship" in n for n in r.notes)
