"""Build the hull library's meshes from the sources shipped in ``hulls/data/<name>/source``.

    python tools/build_hull_library.py [--only NAME]

For each hull it makes one closed, outward-oriented, full-scale surface in the library
frame (x forward, y to port, z up, metres; origin at midship = Lpp/2 forward of the AP,
on the centreline, at the keel), up to the deck, and writes it at the resolutions of
``RESOLUTIONS`` as ``hulls/data/<name>/<name>-<res>.npz`` (arrays ``vertices`` float64
(n, 3) and ``faces`` int64 (m, 3)). What is done to each source (scale, rotation, origin
shift, mirror, topsides, cut, repair) is driven by the ``[build]`` table of its
``hull.toml`` and printed.

Why .npz and not STL: the arrays are stored exactly (float64; STL rounds to float32) and
with their connectivity (STL repeats each vertex per triangle, so a reader must merge
vertices by a tolerance, which can reopen or pinch a decimated mesh). The rebuild test
compares the arrays bit for bit. ``hulls.io_mesh`` / trimesh export STL when a viewer
needs one.

The build is deterministic: no random numbers, no dictionary-order or time dependence;
quadric decimation (fast-simplification) and lofting are deterministic for a given input.
"""

from __future__ import annotations

import argparse
import gzip
import heapq
import sys
import time
import tomllib
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parents[1]
if str(REPO) not in sys.path:  # allow `python tools/build_hull_library.py` without install
    sys.path.insert(0, str(REPO))

from hulls.errors import MeshError  # noqa: E402
from hulls.mesh import HullMesh  # noqa: E402
from hulls.checks import check_mesh  # noqa: E402

DATA = REPO / "hulls" / "data"
#: resolution label -> target number of triangles (the result is within ~15 %)
RESOLUTIONS = {"1k": 1000, "3k": 3000, "10k": 10000}
#: hulls built from shipped source files (box and wigley are generated in code)
BUILT_HULLS = ("dtc", "kcs", "s175", "supply", "tanker246")
#: relative tolerance on the triangle count
COUNT_TOLERANCE = 0.15
#: largest accepted relative change of draft volume / waterplane area by decimation
SURVIVAL = 0.01
#: vertices closer than this to the baseline (m) are put on it
BASELINE_SNAP = 1e-3
#: edges longer than this fraction of Lpp are split even beyond the target count (up to
#: its tolerance): wave pressure is integrated over the panels
MAX_EDGE_LPP = {"1k": 0.12, "3k": 0.08, "10k": 0.05}
#: weight of |dLCB| / L against |dV/V| + |dAwp/Awp| when a symmetric decimation is scored
LCB_WEIGHT = 10.0
#: decimation targets of a closed half hull, as fractions of half the target (its cap is
#: dropped after decimation: see decimate)
SYMMETRIC_FACTORS = (1.0, 1.1, 1.2, 1.3)
#: vertices closer than this to the centreplane (m) are put on it before mirroring
CENTRELINE_SNAP = 1e-3
#: decimate to this fraction of the target, then bisect the longest edges up to it
DECIMATE_FRACTION = 0.8
#: fast-simplification "agg" values tried (lower: more careful collapses)
AGGRESSIVENESS = (5.0, 7.0, 9.0)


def read_toml(name: str) -> dict:
    with open(DATA / name / "hull.toml", "rb") as f:
        return tomllib.load(f)


# --------------------------------------------------------------------------- geometry
def compact(vertices: np.ndarray, faces: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Drop unused vertices and renumber faces (keeps the vertices' order)."""
    used = np.unique(faces)
    remap = np.full(len(vertices), -1, dtype=np.int64)
    remap[used] = np.arange(len(used))
    return np.ascontiguousarray(vertices[used]), remap[faces]


def largest_component(mesh: HullMesh) -> tuple[HullMesh, int]:
    """Keep the connected component with the most faces; return it and faces dropped."""
    import trimesh

    tm = mesh.to_trimesh()
    labels = trimesh.graph.connected_component_labels(tm.face_adjacency, len(tm.faces))
    keep = labels == int(np.argmax(np.bincount(labels)))
    v, f = compact(mesh.vertices, mesh.faces[keep])
    return HullMesh(v, f, name=mesh.name, source=mesh.source), int((~keep).sum())


def draft_volume(mesh: HullMesh, draft: float) -> tuple[float, float]:
    """(volume below z = draft, waterplane area) of a closed mesh at even keel (m^3, m^2).

    From the wetted part S of the surface alone (``hulls.clipping.clip_below``), no cap
    needed: the closed surface's integral of n_z vanishes, so Awp = -int_S n_z dA, and
    the divergence theorem over S plus the (flat, n = +z) waterplane gives
    V = (1/3) int_S p.n dA + (1/3) draft Awp.
    """
    from hulls.clipping import clip_below

    wet, _ = clip_below(mesh, draft)
    v = wet.vertices
    a, b, c = v[wet.faces[:, 0]], v[wet.faces[:, 1]], v[wet.faces[:, 2]]
    cross = np.cross(b - a, c - a)                  # 2 x area x normal
    awp = float(-0.5 * cross[:, 2].sum())
    vol = float(np.einsum("ij,ij->i", a, np.cross(b, c)).sum() / 6.0 + draft * awp / 3.0)
    return vol, awp


def draft_lcb(mesh: HullMesh, draft: float) -> float:
    """x of the centre of buoyancy below z = draft of a closed mesh at even keel (m).

    As :func:`draft_volume`: int_V x dV = (1/2) int_S x^2 n_x dA over the wetted part S
    (the waterplane has n_x = 0), with the exact integral of x^2 over each triangle.
    """
    from hulls.clipping import clip_below

    wet, _ = clip_below(mesh, draft)
    v = wet.vertices
    a, b, c = v[wet.faces[:, 0]], v[wet.faces[:, 1]], v[wet.faces[:, 2]]
    cross = np.cross(b - a, c - a)                  # 2 x area x normal
    xa, xb, xc = a[:, 0], b[:, 0], c[:, 0]
    x2 = (xa * xa + xb * xb + xc * xc + xa * xb + xb * xc + xa * xc) / 6.0   # int x^2 dA / A
    moment = float(0.5 * np.sum(x2 * 0.5 * cross[:, 0]))
    vol, _ = draft_volume(mesh, draft)
    return moment / vol


def _decimate_once(mesh: HullMesh, target_faces: int, agg: float) -> HullMesh:
    import fast_simplification

    v, f = fast_simplification.simplify(mesh.vertices, mesh.faces.astype(np.int32),
                                        target_count=int(target_faces), agg=float(agg))
    v, f = compact(np.asarray(v, dtype=np.float64), np.asarray(f, dtype=np.int64))
    return on_baseline(HullMesh(v, f, name=mesh.name, source=mesh.source))


def on_baseline(mesh: HullMesh) -> HullMesh:
    """Vertices below the baseline z = 0, or less than ``BASELINE_SNAP`` above it, moved
    onto it (the library's keel is z = 0).

    Quadric decimation places a collapsed vertex where it best fits its neighbours'
    planes, which can be a few centimetres below a flat bottom (up to 0.1 m at 1k); the
    KCS source itself has vertices 4.8 mm below its baseline. Clamping keeps "lowest
    vertex = keel = 0", which hydrostatics take as the keel by default.
    """
    low = mesh.vertices[:, 2] < BASELINE_SNAP
    if not np.any(low & (mesh.vertices[:, 2] != 0.0)):
        return mesh
    v = mesh.vertices.copy()
    v[low, 2] = 0.0
    return HullMesh(v, mesh.faces, name=mesh.name, source=mesh.source)


def decimate(sources: list[HullMesh], target_faces: int, draft: float,
             reference: HullMesh | None = None) -> HullMesh:
    """Quadric decimation to about ``target_faces`` triangles (deterministic).

    The same quadric decimation as ``hulls.tools.remesh`` (fast-simplification), called
    directly with fixed target counts and aggressiveness so that the shipped meshes do
    not change when remesh's defaults do. Each of ``sources`` (the full surface, and the
    next finer library mesh) is decimated to the targets ``target_faces + 2j``,
    j = -3..3, with each aggressiveness of ``AGGRESSIVENESS``; a candidate is
    acceptable when it passes :func:`check_mesh` (after ``hulls.tools.repair`` if
    needed), has its
    triangle count within ``COUNT_TOLERANCE`` and keeps the draft volume and waterplane
    area within ``SURVIVAL`` of the full surface's. The acceptable candidate with the
    smallest |dV/V| + |dAwp/Awp| is returned (a single collapse order can fold a face or
    stall on a flat deck: the search makes the result robust, and stays deterministic).

    With a ``reference`` (the full surface), ``sources`` are closed half hulls
    (:func:`closed_half`): each is decimated to ``SYMMETRIC_FACTORS`` x ``target_faces``
    / 2 (+ 2j, j = -1..1), the decimated half is mirrored (:func:`mirrored_half`,
    which drops its centreplane cap) and that symmetric candidate is checked against
    ``target_faces`` and scored against the reference, its LCB included
    (``LCB_WEIGHT``).
    """
    from hulls.tools import repair

    symmetric = reference is not None
    ref_mesh = reference if symmetric else sources[0]
    ref_v, ref_a = draft_volume(ref_mesh, draft)
    ref_x = draft_lcb(ref_mesh, draft) if symmetric else 0.0
    best, best_err, why = None, np.inf, ""
    if symmetric:
        candidates = [(src, int(round(f * target_faces / 2)) + 2 * j, agg) for src in sources
                      for agg in AGGRESSIVENESS for f in SYMMETRIC_FACTORS for j in (-1, 0, 1)]
    else:
        candidates = [(src, target_faces + 2 * j, agg) for src in sources
                      for agg in AGGRESSIVENESS for j in range(-3, 4)]
    for src, t, agg in candidates:
        if t >= src.n_faces:
            continue
        out = _decimate_once(src, t, agg)
        if symmetric:
            try:
                out = mirrored_half(out)
            except MeshError as exc:
                why = str(exc)
                continue
        if not check_mesh(out).ok:   # e.g. a face collapsed onto coincident vertices
            try:
                out = repair(out)
            except MeshError as exc:
                why = str(exc)
                continue
            if not check_mesh(out).ok:
                why = str(check_mesh(out))
                continue
        if abs(out.n_faces / target_faces - 1.0) > COUNT_TOLERANCE:
            why = f"{out.n_faces} triangles"
            continue
        vol, awp = draft_volume(out, draft)
        err = abs(vol / ref_v - 1.0) + abs(awp / ref_a - 1.0)
        if symmetric:   # the LCB too (weight: its test tolerance is 1/15 of the volume's)
            span = float(np.ptp(ref_mesh.vertices[:, 0]))
            err += LCB_WEIGHT * abs(draft_lcb(out, draft) - ref_x) / span
        if abs(vol / ref_v - 1) > SURVIVAL or abs(awp / ref_a - 1) > SURVIVAL:
            why = f"V {vol:.1f} vs {ref_v:.1f}, Awp {awp:.1f} vs {ref_a:.1f}"
            continue
        if err < best_err:
            best, best_err = out, err
    if best is None:
        raise RuntimeError(f"{sources[0].label}: no decimation near {target_faces} "
                           f"triangles is acceptable; last: {why}")
    return best


def port_half(mesh: HullMesh) -> HullMesh:
    """The port half (y >= 0) of a closed ``mesh``, open along the centreplane y = 0.

    Cut by ``hulls.clipping.clip_mesh`` (one new vertex per crossing edge, placed exactly
    on the plane); vertices within ``CENTRELINE_SNAP`` of the plane are put on it
    first, so the cut makes no sliver faces.
    """
    from hulls.clipping import clip_mesh

    v = mesh.vertices.copy()
    v[np.abs(v[:, 1]) < CENTRELINE_SNAP, 1] = 0.0
    half, _ = clip_mesh(HullMesh(v, mesh.faces, name=mesh.name, source=mesh.source), (0.0, -1.0, 0.0), 0.0)
    return half


def closed_half(mesh: HullMesh) -> HullMesh:
    """The port half of a closed ``mesh`` closed by a flat cap on the centreplane y = 0
    (``hulls.tools.close_deck``, refined), so that it can be decimated as a solid."""
    from hulls.tools import close_deck

    half = port_half(mesh)
    turn = np.array([[1.0, 0.0, 0.0], [0.0, 0.0, -1.0], [0.0, 1.0, 0.0]])   # 90 deg about x: z' = y
    up = HullMesh(half.vertices @ turn.T, half.faces, name=half.name, source=half.source)
    capped = close_deck(up, z=0.0)
    v = capped.vertices @ turn          # back (turn is orthogonal)
    v[np.abs(v[:, 1]) < 1e-9 * float(np.ptp(v[:, 0])), 1] = 0.0
    return HullMesh(v, capped.faces, name=mesh.name, source=mesh.source)


def mirrored_half(half: HullMesh) -> HullMesh:
    """The full hull from a decimated :func:`closed_half`: the vertices of its cap (the
    faces facing starboard, n_y < -0.999; decimation moves them up to a few mm off the
    plane) and any within ``CENTRELINE_SNAP`` of y = 0 are put on it, the cap (now lying
    in the plane) is dropped and the rest mirrored (:func:`mirrored`). Raises MeshError
    if the half still crosses y = 0."""
    v = half.vertices.copy()
    cap = half.face_normals[:, 1] < -0.999
    v[np.unique(half.faces[cap]), 1] = 0.0
    v[np.abs(v[:, 1]) < CENTRELINE_SNAP, 1] = 0.0
    return mirrored(HullMesh(v, half.faces, name=half.name, source=half.source))


def mirrored(half: HullMesh) -> HullMesh:
    """The full hull from its port half, reflected exactly about y = 0
    (``hulls.tools.mirror_half``: reversed winding, centreplane vertices welded)."""
    from hulls.tools import mirror_half

    full = mirror_half(half, "y")
    return HullMesh(full.vertices, full.faces, name=half.name, source=half.source)


def split_longest_edges(mesh: HullMesh, target_faces: int, max_edge: float = np.inf,
                        max_faces: int | None = None) -> HullMesh:
    """Bisect the longest edges until the mesh has about ``target_faces`` triangles, and
    beyond (up to ``max_faces``) while an edge is longer than ``max_edge`` (m).

    Quadric decimation keeps curvature and leaves flat sides and decks as a few long
    slivers (edges up to half the ship: 140 m on the 1k KCS), too coarse to integrate a
    wave's pressure over. Each bisection splits both faces of the longest edge at its
    midpoint (conforming, so the mesh stays closed and consistently wound; an open edge,
    the centreplane of a half hull, splits its one face); the surface itself, and so
    every hydrostatic integral, is unchanged. Ties are broken by vertex index:
    deterministic.
    """
    V = [tuple(p) for p in mesh.vertices]
    F = [list(map(int, f)) for f in mesh.faces]
    emap = {}
    for fi, f in enumerate(F):
        for k in range(3):
            a, b = f[k], f[(k + 1) % 3]
            emap.setdefault((min(a, b), max(a, b)), []).append(fi)
    def length(a, b):
        pa, pb = V[a], V[b]
        return ((pa[0]-pb[0])**2 + (pa[1]-pb[1])**2 + (pa[2]-pb[2])**2) ** 0.5
    heap = [(-length(a, b), a, b) for (a, b) in emap]
    heapq.heapify(heap)
    def third(f, a, b):
        """The vertex of face f opposite its directed edge a -> b (None if f has b -> a)."""
        for k in range(3):
            if f[k] == a and f[(k + 1) % 3] == b:
                return f[(k + 2) % 3], k
        return None, None
    def replace(key, old, new):
        lst = emap[key]
        lst[lst.index(old)] = new
    cap = target_faces if max_faces is None else max_faces
    while heap:
        negl, a, b = heap[0]
        key = (a, b)
        if key not in emap:               # split already
            heapq.heappop(heap)
            continue
        if len(F) >= cap - 1 or (len(F) >= target_faces - 1 and -negl <= max_edge):
            break
        heapq.heappop(heap)
        if len(emap[key]) == 1:            # an open edge (the centreplane of a half hull)
            f1 = emap[key][0]
            c, _ = third(F[f1], a, b)
            if c is None:
                a, b = b, a
                c, _ = third(F[f1], a, b)
            m, n1 = len(V), len(F)
            pa, pb = V[a], V[b]
            V.append(((pa[0]+pb[0])/2, (pa[1]+pb[1])/2, (pa[2]+pb[2])/2))
            F[f1] = [a, m, c]; F.append([m, b, c])
            del emap[key]
            replace((min(b, c), max(b, c)), f1, n1)
            emap[(min(a, m), max(a, m))] = [f1]
            emap[(min(m, b), max(m, b))] = [n1]
            emap[(min(m, c), max(m, c))] = [f1, n1]
            for (u, w) in ((a, m), (m, b), (m, c)):
                heapq.heappush(heap, (-length(u, w), min(u, w), max(u, w)))
            continue
        f1, f2 = emap[key]
        c, k1 = third(F[f1], a, b)
        if c is None:
            f1, f2 = f2, f1
            c, k1 = third(F[f1], a, b)
        d, k2 = third(F[f2], b, a)
        m = len(V)
        pa, pb = V[a], V[b]
        V.append(((pa[0]+pb[0])/2, (pa[1]+pb[1])/2, (pa[2]+pb[2])/2))
        n1, n2 = len(F), len(F) + 1
        F[f1] = [a, m, c]; F.append([m, b, c])
        F[f2] = [b, m, d]; F.append([m, a, d])
        del emap[key]
        replace((min(b, c), max(b, c)), f1, n1)
        replace((min(a, d), max(a, d)), f2, n2)
        emap[(min(a, m), max(a, m))] = [f1, n2]
        emap[(min(m, b), max(m, b))] = [n1, f2]
        emap[(min(m, c), max(m, c))] = [f1, n1]
        emap[(min(m, d), max(m, d))] = [f2, n2]
        for (u, w) in ((a, m), (m, b), (m, c), (m, d)):
            heapq.heappush(heap, (-length(u, w), min(u, w), max(u, w)))
    return HullMesh(np.array(V), np.array(F, dtype=np.int64), name=mesh.name, source=mesh.source)


# ------------------------------------------------------------------ source surfaces
def _read_stl(path: Path) -> HullMesh:
    import trimesh

    if path.suffix == ".gz":
        with gzip.open(path, "rb") as fh:
            tm = trimesh.load(fh, file_type="stl", process=True)
    else:
        tm = trimesh.load(path, file_type="stl", process=True)
    return HullMesh.from_trimesh(tm, name=path.stem, source=str(path.name))


def stl_surface(name: str, info: dict, log) -> HullMesh:
    """The closed full-scale surface of an STL-sourced hull, in the library frame."""
    from hulls.tools import cut_below

    b = info["build"]
    mesh = _read_stl(DATA / name / b["source_file"])
    log(f"  read {b['source_file']}: {mesh.n_faces} triangles")
    mesh, dropped = largest_component(mesh)
    if dropped:
        log(f"  repair: dropped {dropped} stray triangle(s) not connected to the hull")
    v = mesh.vertices * float(b.get("scale", 1.0))
    if b.get("scale", 1.0) != 1.0:
        log(f"  scale x{b['scale']} (model to full scale)")
    if b.get("rotate_x_180", False):
        v = v * np.array([1.0, -1.0, -1.0])   # 180 deg about x: proper rotation, keeps winding
        log("  rotate 180 deg about x (source z points down)")
    x_mid = float(b.get("x_of_ap_m", 0.0)) + 0.5 * float(info["lpp_m"])
    z_keel = float(b["z_of_keel_m"]) if "z_of_keel_m" in b else float(v[:, 2].min())
    v = v - np.array([x_mid, 0.0, z_keel])
    log(f"  origin: x - {x_mid:.3f} m (midship = AP + Lpp/2), z - {z_keel:.4f} m (keel; "
        f"lowest vertex then at z = {float(v[:, 2].min()):.4f} m)")
    mesh = on_baseline(HullMesh(v, mesh.faces, name=name, source=b["source_file"]))
    if b.get("cut_at_depth", False):
        depth = float(info["depth_m"])
        top = float(mesh.bounds[1, 2])
        mesh = cut_below(mesh, depth, cap=True)
        log(f"  cut at the depth z = {depth} m (source top {top:.2f} m) and capped flat "
            "(hulls.tools.cut_below)")
    return mesh


def gdf_surface(name: str, info: dict, log) -> HullMesh:
    """Closed full-scale surface of a GDF-sourced hull (wetted surface, open at the
    waterline), with wall-sided topsides to the depth and a flat deck."""
    from hulls.io_mesh import read_gdf
    from hulls.tools import extend_topsides, repair

    b = info["build"]
    mesh = read_gdf(DATA / name / b["source_file"])
    log(f"  read {b['source_file']}: {mesh.n_faces} triangles after splitting quads and "
        "mirroring the half hull about y = 0")
    T, D = float(b["z_of_waterline_m"]), float(info["depth_m"])
    mesh = mesh.translated(dz=T)
    log(f"  origin: z + {T:g} m (GDF origin on the waterline -> keel at z = 0)")
    mesh, report = repair(mesh, return_report=True)
    log(f"  repair (hulls.tools.repair): {report}")
    mesh = extend_topsides(mesh, D)
    log(f"  topsides: waterline carried wall-sided from z = {T:g} to {D:g} m, flat deck "
        "(hulls.tools.extend_topsides)")
    return HullMesh(mesh.vertices, mesh.faces, name=name, source=b["source_file"])


def sections_below(offsets, z_cut: float):
    """The offsets with every section cut at z = z_cut (m): points above are dropped and
    the crossing point added; stations lying wholly above the cut are dropped."""
    from hulls.offsets import Offsets

    xs, secs = [], []
    for x, sec in zip(offsets.stations_x, offsets.sections):
        sec = np.asarray(sec, dtype=np.float64)
        if sec[:, 1].min() >= z_cut:
            continue
        kept = [sec[0]]
        for p, q in zip(sec[:-1], sec[1:]):
            if q[1] <= z_cut:
                kept.append(q)
                continue
            if p[1] < z_cut:
                kept.append(p + (z_cut - p[1]) / (q[1] - p[1]) * (q - p))
            break
        xs.append(x)
        secs.append(np.array(kept))
    return Offsets(np.array(xs), secs, offsets.lpp, offsets.name, offsets.source)


def offsets_surface(name: str, info: dict, log) -> HullMesh:
    """Closed surface of an offsets-sourced hull, lofted finely ([build]
    ``loft_stations_girth`` of hull.toml: draft volume within 0.1 % of the offsets).

    The library meshes are this loft decimated to each target: at 1k triangles a
    quadric-decimated fine loft keeps the draft volume about 4x better than a coarse
    structured loft (S175: -0.3 % against -1.3 %; supply: -0.6 % against -1.8 %).
    """
    from hulls.offsets import read_mgf

    b = info["build"]
    offsets = read_mgf(DATA / name / b["source_file"])
    top = offsets.top_z
    depth = float(info["depth_m"])
    if b.get("cut_at_depth", False):
        offsets = sections_below(offsets, depth)
        log(f"  sections cut at the main deck z = {depth:g} m (offsets reach {top:g} m); "
            f"{len(offsets.stations_x)} stations reach below it")
    loft_depth = depth if b.get("extend_to_depth", False) or b.get("cut_at_depth") else top
    n_st, n_gi = b["loft_stations_girth"]
    fine = offsets.loft(n_stations=int(n_st), n_girth=int(n_gi), depth=loft_depth)
    log(f"  read {b['source_file']}: {len(offsets.stations_x)} stations, x turned "
        f"forward-positive; lofted {n_st} x {n_gi} -> {fine.n_faces} triangles")
    if loft_depth > top:
        log(f"  topsides: sections carried wall-sided from their tops (z <= {top:g} m) "
            f"to the depth {depth:g} m, flat deck")
    return HullMesh(fine.vertices, fine.faces, name=name, source=b["source_file"])


def full_surface(name: str, log=lambda s: None) -> HullMesh:
    """The closed full-resolution surface of a hull, before decimation."""
    info = read_toml(name)
    kind = info["build"]["kind"]
    if kind == "stl":
        return stl_surface(name, info, log)
    if kind == "gdf":
        return gdf_surface(name, info, log)
    if kind == "mgf":
        return offsets_surface(name, info, log)
    raise ValueError(f"hulls/data/{name}/hull.toml: [build] kind = {kind!r}; expected "
                     "'stl', 'gdf' or 'mgf'")


def library_meshes(name: str, log=lambda s: None,
                   full: HullMesh | None = None) -> dict[str, HullMesh]:
    """The library meshes of ``name`` at every resolution (the finest is built first).

    Each resolution is decimated to ``DECIMATE_FRACTION`` of its target from the full
    surface (made here unless given) or from the next finer resolution, whichever keeps
    the draft volume, waterplane and LCB better: the port half of the source, closed on
    the centreplane (:func:`closed_half`), is decimated and mirrored (see
    :func:`decimate`); then the port half of the result (:func:`port_half`) has
    its longest edges bisected up to half the target, and beyond while an edge is longer
    than ``MAX_EDGE_LPP`` (more even panels, same surface),
    and is mirrored onto starboard (:func:`mirrored`): every library mesh is exactly
    symmetric. Decimation and edge splitting do not keep
    port and starboard alike (before this step the KCS 1k mesh listed 1.1 deg in calm
    water); the library's ships are symmetric, and the diffraction and radiation
    solvers use that symmetry. Every starboard vertex is the exact mirror image of a
    port one: the transverse centre of buoyancy and the list vanish to round-off.
    """
    if full is None:
        full = full_surface(name, log)
    info = read_toml(name)
    draft, lpp = float(info["design_draft_m"]), float(info["lpp_m"])
    out: dict[str, HullMesh] = {}
    finer: list[HullMesh] = []
    full_half = closed_half(full)
    for res in sorted(RESOLUTIONS, key=RESOLUTIONS.get, reverse=True):
        target = RESOLUTIONS[res]
        sym = decimate([full_half] + [closed_half(m) for m in finer], int(round(DECIMATE_FRACTION * target)),
                       draft, reference=full)
        half = port_half(sym)
        mesh = mirrored(split_longest_edges(half, target // 2, max_edge=MAX_EDGE_LPP[res] * lpp,
                                            max_faces=int(target * (1 + COUNT_TOLERANCE) / 2)))
        report = check_mesh(mesh)
        if not report.ok or abs(mesh.n_faces / target - 1.0) > COUNT_TOLERANCE:
            raise RuntimeError(f"{name} {res}: the built mesh fails its checks or has "
                               f"{mesh.n_faces} triangles for {target}:\n{report}")
        out[res] = HullMesh(mesh.vertices, mesh.faces, name=name,
                            source=f"hulls/data/{name}/{name}-{res}.npz")
        finer = [mesh]
    return {res: out[res] for res in RESOLUTIONS}


# ----------------------------------------------------------------------- driver
def build_one(name: str, log=print) -> dict[str, HullMesh]:
    """Build, check and write the library meshes of ``name``; return them by resolution."""
    info = read_toml(name)
    T = float(info["design_draft_m"])
    full = full_surface(name, log)
    v0, a0 = draft_volume(full, T)
    log(f"  full surface: {full.n_faces} triangles, V(T={T:g}) = {v0:.1f} m^3, "
        f"Awp = {a0:.1f} m^2")
    meshes = library_meshes(name, log, full=full)
    ref = info.get("published", {}).get("volume_m3") or \
        info.get("reference_check", {}).get("volume_m3")
    for res, mesh in meshes.items():
        vol, awp = draft_volume(mesh, T)
        change = f" ({100 * (vol / ref - 1):+.2f} % vs {ref:g} reference)" if ref else ""
        log(f"  {res:>3}: {mesh.n_faces:5d} triangles, V {100 * (vol / v0 - 1):+.2f} % and "
            f"Awp {100 * (awp / a0 - 1):+.2f} % vs the full surface; V = {vol:9.1f} m^3"
            f"{change}")
        np.savez_compressed(DATA / name / f"{name}-{res}.npz", vertices=mesh.vertices,
                            faces=mesh.faces)
    return meshes


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--only", metavar="NAME", choices=BUILT_HULLS,
                        help="build only this hull (default: all of "
                             f"{', '.join(BUILT_HULLS)})")
    args = parser.parse_args(argv)
    names = [args.only] if args.only else list(BUILT_HULLS)
    t_all = time.perf_counter()
    for name in names:
        print(f"{name}:")
        t0 = time.perf_counter()
        build_one(name)
        print(f"  built in {time.perf_counter() - t0:.1f} s")
    print(f"done in {time.perf_counter() - t_all:.1f} s")
    return 0


if __name__ == "__main__":
    sys.exit(main())
