"""Offsets tables: MGF reading (x positive aft -> forward), lofting into closed meshes."""

import numpy as np
import pytest

from hulls import (HullFileError, HullInputError, Offsets, check_mesh, extend_topsides,
                   particulars, read_mgf)
from hulls.offsets import cosine_stations, resample_by_arc_length


def _write_mgf(path, lpp, stations):
    """stations: list of (number, x_file, [(half-breadth, z) top -> keel])."""
    lines = ["tiny ship", " ", " ", f"{lpp}"]
    for num, x, pts in stations:
        lines += [str(num), f"{x:.8f}", str(len(pts))]
        lines += [f"{y:.8f}    {z:.8f}" for y, z in pts]
    path.write_text("\n".join(lines) + "\n\n")
    return path


def test_mgf_x_is_converted_from_positive_aft_to_forward(tmp_path):
    # station 0 at the aft perpendicular: file x = +Lpp/2; station 2 at the FP: file x = -Lpp/2.
    # Aft sections are wide (5 m), forward ones narrow (2 m).
    p = _write_mgf(tmp_path / "t.mgf", 20.0, [
        (0, 10.0, [(5, 10), (5, 0), (0, 0)]),
        (1, 0.0, [(3.5, 10), (3.5, 0), (0, 0)]),
        (2, -10.0, [(2, 10), (2, 0), (0, 0)]),
    ])
    o = read_mgf(p)
    assert o.name == "tiny ship" and o.lpp == 20.0
    assert np.array_equal(o.stations_x, [-10.0, 0.0, 10.0])    # forward from midship, ascending
    assert o.sections[0][:, 0].max() == 5.0                  # aft (x = -10) is the wide one
    assert o.sections[-1][:, 0].max() == 2.0                 # forward (x = +10) narrow
    # sections are stored keel -> top
    assert np.array_equal(o.sections[0], [[0, 0], [5, 0], [5, 10]])
    m = o.loft(n_stations=11, n_girth=16)
    assert check_mesh(m).ok
    fwd = m.vertices[np.isclose(m.vertices[:, 0], 10.0)]
    aft = m.vertices[np.isclose(m.vertices[:, 0], -10.0)]
    assert np.abs(fwd[:, 1]).max() == pytest.approx(2.0) and np.abs(aft[:, 1]).max() == pytest.approx(5.0)


def test_loft_of_a_prismatic_table_is_exact(tmp_path):
    # rectangular section half-breadth 5, depth 10: girth 15, n_girth = 4 puts samples at
    # the keel, the bilge corner, mid-side and the top, so the loft is the exact box
    # V = 20 * 10 * 10 (round-off only)
    sec = [(5, 10), (5, 0), (0, 0)]
    p = _write_mgf(tmp_path / "b.mgf", 20.0, [(0, 10.0, sec), (1, -10.0, sec)])
    for n_stations in (None, 2, 9):
        m = read_mgf(p).loft(n_stations=n_stations, n_girth=4)
        assert check_mesh(m).ok
        assert m.volume == pytest.approx(2000.0, rel=1e-12)
        pt = particulars(m, draft=4.0, lpp=20.0)
        assert pt.cb == pytest.approx(1.0, rel=1e-12) and pt.bm_t == pytest.approx(100 / 48, rel=1e-12)


def test_loft_zero_width_keel_ends_and_deck_line(tmp_path):
    # pointed ends (zero-width end stations), V-sections (zero half-breadth at the keel),
    # and a deck line back to the centreline at the top (as in the supply MGF):
    # no degenerate faces, watertight, outward
    v = [(0.0, 8.0), (3.0, 8.0), (3.0, 6.0), (0.0, 0.0)]
    p = _write_mgf(tmp_path / "v.mgf", 30.0, [
        (0, 15.0, [(0.0, 8.0), (0.0, 4.0), (0.0, 0.0)]),
        (1, 0.0, v),
        (2, -15.0, [(0.0, 8.0), (0.0, 0.0)]),
    ])
    o = read_mgf(p)
    m = o.loft(n_stations=21, n_girth=12)
    r = check_mesh(m)
    assert r.ok and r.n_degenerate_faces == 0
    assert m.bounds[1, 2] == pytest.approx(8.0)
    # midship section of the table: V + wall, 2 * (3*6/2 + 3*2) = 30 m^2. Arc-length
    # resampling inscribes a polygon that cuts the knuckle at z = 6 (chord of one
    # girth spacing, 8.7/11 m): the area is a little below 30, by < 1 %
    pt = particulars(m, draft=8.0 - 1e-9, lpp=30.0)
    assert 29.7 < pt.midship_area <= 30.0


def test_extend_offsets_wall_sided(tmp_path):
    p = _write_mgf(tmp_path / "t.mgf", 20.0, [
        (0, 10.0, [(5, 8), (4, 0), (0, 0)]), (1, -10.0, [(2, 6), (1, 0), (0, 0)])])
    o = read_mgf(p)
    e = extend_topsides(o, 12.0)
    for a, b in zip(o.sections, e.sections):
        assert np.array_equal(b[:len(a)], a)          # the table is kept ...
        assert np.array_equal(b[-1], [a[-1, 0], 12.0])  # ... and carried straight up
    with pytest.raises(HullInputError, match="depth"):
        o.extended_to(7.0)


def test_resampling_and_station_spacing():
    sec = np.array([[0.0, 0.0], [3.0, 4.0], [3.0, 9.0]])   # lengths 5 + 5
    r = resample_by_arc_length(sec, 5)
    assert np.allclose(r, [[0, 0], [1.5, 2], [3, 4], [3, 6.5], [3, 9]])
    x = cosine_stations(-1.0, 1.0, 5)
    assert np.allclose(x, [-1, -np.sqrt(0.5), 0, np.sqrt(0.5), 1])


def test_bad_offsets_raise():
    with pytest.raises(HullInputError, match="half-breadth"):
        Offsets([0.0, 1.0], [np.array([[0, 0], [-1, 1.0]]), np.array([[0, 0], [1, 1.0]])], 1.0)
    with pytest.raises(HullInputError, match="sections"):
        Offsets([0.0, 1.0, 2.0], [np.array([[0, 0], [1, 1.0]])] * 2, 1.0)


def test_mgf_parse_error(tmp_path):
    p = tmp_path / "bad.mgf"
    p.write_text("name\n\n100.0\n1\n-50.0\n5\n1 2\n")
    with pytest.raises(HullFileError, match="station 1 declares 5 points"):
        read_mgf(p)


# ---------------------------------------------------------------- reference files
def test_s175_mgf(hull_source):
    # README: 24 stations (station 24 at file x = -87.5 is the FP), sections to z = 11 m;
    # V = 24,015 m^3, Cb 0.569, Cwp 0.709, LCB 2.547 m aft of midship, KB 5.207 m.
    o = read_mgf(hull_source("s175/s175_offsets.mgf"))
    assert len(o.sections) == 24 and o.lpp == 175.0
    assert o.stations_x[-1] == pytest.approx(87.5)                 # FP forward
    assert o.top_z == pytest.approx(11.0)
    m = o.loft(n_stations=None, n_girth=60)
    assert check_mesh(m).ok
    p = particulars(m, draft=9.5, lpp=175.0)
    # the loft is piecewise linear between the table's stations and resampled in girth,
    # so it cuts corners: 0.5 % on V, 0.01 on the coefficients, 0.1 m on LCB / KB
    assert p.volume == pytest.approx(24015.0, rel=5e-3)
    assert p.cb == pytest.approx(0.569, abs=0.01) and p.cwp == pytest.approx(0.709, abs=0.01)
    assert p.lcb == pytest.approx(-2.547, abs=0.1) and p.kb == pytest.approx(5.207, abs=0.1)
    # topsides extended wall-sided to the 15.4 m depth for large-angle work
    deep = o.loft(n_stations=None, n_girth=60, depth=15.4)
    assert check_mesh(deep).ok and deep.bounds[1, 2] == pytest.approx(15.4)
    assert particulars(deep, draft=9.5, lpp=175.0).volume == pytest.approx(p.volume, rel=2e-3)


def test_supply_mgf(hull_source):
    # README: 41 stations, sections to z = 14 m; V = 6,209 m^3, Cb 0.651 at T = 6 m
    o = read_mgf(hull_source("supply/supply_offsets.mgf"))
    assert len(o.sections) == 41 and o.lpp == pytest.approx(82.8)
    m = o.loft(n_stations=80, n_girth=40)
    assert check_mesh(m).ok
    p = particulars(m, draft=6.0, lpp=82.8)
    assert p.volume == pytest.approx(6209.0, rel=5e-3)
    assert p.cb == pytest.approx(0.651, abs=0.01)
