"""Loaders: trimesh formats (round trips), WAMIT GDF (symmetry, collapsed quads,
T-junctions), and the real reference files."""

import gzip
import shutil

import numpy as np
import pytest

from hulls import (HullFileError, HullMesh, box_barge, check_mesh, close_deck, extend_topsides,
                   load_mesh,
                   particulars, read_gdf, repair, save_mesh, validate_mesh)


@pytest.mark.parametrize("suffix", [".stl", ".obj", ".ply"])
def test_round_trip_through_trimesh_formats(tmp_path, suffix):
    m = box_barge(30.0, 8.0, 4.0, n_length=6, n_beam=2, n_depth=2)
    path = save_mesh(m, tmp_path / f"barge{suffix}")
    back = load_mesh(path)
    # STL stores each triangle with its own corners: they must be merged again
    assert back.n_vertices == m.n_vertices and back.n_faces == m.n_faces
    assert back.name == "barge"
    assert check_mesh(back).ok
    # STL is float32: relative round-off ~1e-7 on coordinates of size 15
    assert back.volume == pytest.approx(m.volume, rel=1e-6)


def test_gzipped_stl_and_scale(tmp_path):
    m = box_barge(30.0, 8.0, 4.0).scaled(1000.0)          # the file is in millimetres
    raw = save_mesh(m, tmp_path / "mm.stl")
    gz = tmp_path / "mm.stl.gz"
    with open(raw, "rb") as src, gzip.open(gz, "wb") as dst:
        shutil.copyfileobj(src, dst)
    with pytest.raises(ValueError, match="millimetres; scale by 0.001"):
        validate_mesh(load_mesh(gz))
    ok = load_mesh(gz, scale=0.001, name="barge")
    assert validate_mesh(ok).ok and ok.name == "barge"
    assert ok.volume == pytest.approx(30 * 8 * 4, rel=1e-6)


def test_loader_errors_name_the_problem(tmp_path):
    with pytest.raises(HullFileError, match="does not exist"):
        load_mesh(tmp_path / "missing.stl")
    (tmp_path / "hull.xyz").write_text("1 2 3\n")
    with pytest.raises(HullFileError, match="unknown suffix"):
        load_mesh(tmp_path / "hull.xyz")
    (tmp_path / "hull.mgf").write_text("x\n")
    with pytest.raises(HullFileError, match="read_mgf"):
        load_mesh(tmp_path / "hull.mgf")


def _quad(x0, x1, y0, y1, z0, z1, normal):
    """A rectangle in an axis plane as 4 vertices anticlockwise seen from ``normal``'s side."""
    if normal in ("+y", "-y"):
        y = y0
        q = [(x0, y, z0), (x1, y, z0), (x1, y, z1), (x0, y, z1)]   # x cross z = -y
        return q if normal == "-y" else q[::-1]
    if normal in ("+x", "-x"):
        x = x0
        q = [(x, y0, z0), (x, y1, z0), (x, y1, z1), (x, y0, z1)]   # y cross z = +x
        return q if normal == "+x" else q[::-1]
    z = z0
    q = [(x0, y0, z), (x1, y0, z), (x1, y1, z), (x0, y1, z)]       # +z
    return q if normal == "+z" else q[::-1]


def _write_gdf(path, panels, isx=0, isy=1, title="test box"):
    lines = [title, "1.0 9.80665   ULEN GRAV", f"{isx} {isy}   ISX ISY", str(len(panels))]
    for p in panels:
        lines += [f"{x:.5f} {y:.5f} {z:.5f}" for x, y, z in p]
    path.write_text("\n".join(lines) + "\n")
    return path


def _half_box_panels(L=4.0, B=2.0, T=1.0, split_side=False):
    """Port half (y >= 0) of the wetted surface of a box, origin on the waterline."""
    h = B / 2
    panels = [_quad(-L / 2, L / 2, 0, h, -T, -T, "-z"),
              _quad(L / 2, L / 2, 0, h, -T, 0, "+x"),
              _quad(-L / 2, -L / 2, 0, h, -T, 0, "-x")]
    if split_side:       # two side panels against one bottom panel: a hanging vertex at x = 0
        panels += [_quad(-L / 2, 0, h, h, -T, 0, "+y"), _quad(0, L / 2, h, h, -T, 0, "+y")]
    else:
        panels.append(_quad(-L / 2, L / 2, h, h, -T, 0, "+y"))
    return panels


def test_gdf_half_hull_mirrored_with_isy(tmp_path):
    panels = _half_box_panels()
    # a collapsed quad (two equal vertices) must not leave a degenerate triangle
    a, b, c, _ = panels[0]
    panels.append([a, a, a, a])
    m = read_gdf(_write_gdf(tmp_path / "box.gdf", panels))
    assert m.name == "test box"
    r = check_mesh(m, expect_closed=False)
    assert r.ok and r.n_degenerate_faces == 0
    # the only open edges are the waterline (z = 0) of the full box: 2 (L + B) long
    assert np.allclose(m.bounds, [[-2, -1, -1], [2, 1, 0]])
    # volume by the divergence theorem: the missing lid lies in z = 0 through the origin
    # and contributes nothing, so L B T = 8 exactly
    assert m.volume == pytest.approx(8.0, rel=1e-12)
    closed = close_deck(m, z=0.0)
    assert check_mesh(closed).ok and closed.volume == pytest.approx(8.0, rel=1e-12)
    assert particulars(m, draft=1.0).volume == pytest.approx(8.0, rel=1e-12)


def test_gdf_quarter_hull_with_isx_and_isy(tmp_path):
    panels = [_quad(0, 2, 0, 1, -1, -1, "-z"), _quad(2, 2, 0, 1, -1, 0, "+x"),
              _quad(0, 2, 1, 1, -1, 0, "+y")]
    m = read_gdf(_write_gdf(tmp_path / "q.gdf", panels, isx=1, isy=1))
    assert check_mesh(close_deck(m, z=0.0)).ok
    assert m.volume == pytest.approx(8.0, rel=1e-12)


def test_gdf_t_junctions_are_made_conforming(tmp_path):
    path = _write_gdf(tmp_path / "t.gdf", _half_box_panels(split_side=True))
    raw = read_gdf(path, conform=False)
    assert check_mesh(close_deck_safe(raw)).n_boundary_edges > 0
    m = read_gdf(path)
    closed = close_deck(m, z=0.0)
    assert check_mesh(closed).ok and closed.volume == pytest.approx(8.0, rel=1e-12)


def close_deck_safe(m):
    """Cap only the loops at z = 0; T-junction edges stay open."""
    try:
        return close_deck(m, z=0.0)
    except ValueError:
        return m


def test_gdf_truncated_file(tmp_path):
    p = _write_gdf(tmp_path / "bad.gdf", _half_box_panels())
    text = p.read_text().splitlines()
    p.write_text("\n".join(text[:-3]) + "\n")
    with pytest.raises(HullFileError, match="truncated"):
        read_gdf(p)


# ---------------------------------------------------------------- reference files
def test_tanker246_gdf(hull_source):
    # README: half hull (ISY = 1), wetted surface, origin on the waterline;
    # V = 92,312 m^3 (WAMIT 92,309), Awp 10,221 m^2, Cb 0.816, LCB 3.93 m forward
    m = read_gdf(hull_source("tanker246/tanker246.gdf"))
    assert np.allclose(m.bounds[:, 2], [-10.0, 0.0])
    fixed = repair(m)       # closes a 0.14 m crack between two panel patches at x = 116.8 m
    closed = close_deck(fixed, z=0.0)
    assert check_mesh(closed).ok
    assert closed.volume == pytest.approx(92312.0, rel=5e-3)
    p = particulars(fixed, draft=10.0, lpp=246.0)
    # published particulars are given to 3-4 digits: 0.5 % and 0.02 m on LCB
    assert p.volume == pytest.approx(92312.0, rel=5e-3)
    assert p.awp == pytest.approx(10221.0, rel=5e-3)
    assert p.cb == pytest.approx(0.816, abs=2e-3)
    assert p.lcb == pytest.approx(3.93, abs=0.02)
    # topsides added wall-sided to a 25 m deck (z = +15 in the file's frame): watertight,
    # and the hull below the old top (the waterline) is untouched
    deep = extend_topsides(fixed, 15.0)
    assert check_mesh(deep).ok
    assert particulars(deep, draft=10.0, lpp=246.0).volume == pytest.approx(p.volume, rel=1e-12)


def test_dtc_stl(hull_source):
    # README (full scale, 1:59.407): V 173,398 m^3, LCB 174.06 m from AP, Awp 15,314 m^2,
    # KB 7.99 m, BMt 16.9 m; x = 0 at AP so midship is at x = 177.5 m
    m = load_mesh(hull_source("dtc/DTC-scaled.stl.gz")).scaled(59.407)
    assert check_mesh(m).ok
    p = particulars(m, draft=14.5, lpp=355.0, x_midship=177.5)
    assert p.volume == pytest.approx(173398.0, rel=1e-3)
    assert p.lcb_from_ap == pytest.approx(174.06, abs=0.05)
    assert p.awp == pytest.approx(15314.0, rel=1e-3)
    assert p.kb == pytest.approx(7.99, abs=0.01)
    assert p.bm_t == pytest.approx(16.9, abs=0.05)


def test_kcs_stl_needs_repair_and_flip(hull_source):
    # README: 2 boundary edges and non-manifold edges; z inverted (deck at z = -19)
    m = load_mesh(hull_source("kcs/KCS.stl"))
    assert not check_mesh(m).ok
    fixed, report = repair(m, return_report=True)
    assert report.watertight and check_mesh(fixed).ok
    up = HullMesh(fixed.vertices * [1.0, -1.0, -1.0], fixed.faces, name="kcs")  # 180 deg about x
    p = particulars(up, draft=10.8, lpp=230.0, x_midship=115.0, z_keel=0.0)
    # V = 52,002 m^3 (published 52,030), Cb 0.650, LCB -1.48 % Lpp, Awp 6,150, KB 5.91
    assert p.volume == pytest.approx(52002.0, rel=2e-3)
    assert p.cb == pytest.approx(0.650, abs=2e-3)
    assert p.lcb / 230.0 == pytest.approx(-0.0148, abs=2e-4)
    assert p.awp == pytest.approx(6150.0, rel=2e-3)
    assert p.kb == pytest.approx(5.91, abs=0.01)
