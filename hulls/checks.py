"""Geometric checks of a hull mesh: closed, consistently and outwardly wound,
no degenerate faces, plausible units.

``check_mesh`` returns a :class:`MeshReport`; ``validate_mesh`` raises
:class:`~hulls.errors.MeshError` with a message naming the mesh, the problem,
the number of bad edges or faces, and the fix.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from hulls.errors import HullInputError, MeshError
from hulls.mesh import HullMesh

__all__ = ["MeshReport", "check_mesh", "validate_mesh", "edge_counts", "boundary_edges", "misoriented_faces"]

#: a face is degenerate when its area is below this fraction of L^2 (L = largest extent)
DEGENERATE_AREA_FRACTION = 1e-12

#: (factor, unit name) tried when the size is outside the plausible range
_UNIT_GUESSES = ((0.001, "millimetres"), (0.01, "centimetres"), (0.0254, "inches"),
                 (0.3048, "feet"), (1000.0, "kilometres"))


def edge_counts(faces: np.ndarray):
    """Undirected edges and how many faces use each.

    Returns (edges (k, 2) int64 sorted per row, counts (k,), directed_duplicates)
    where ``directed_duplicates`` is the number of directed edges (a -> b) used by
    more than one face: zero for a consistently wound manifold mesh.
    """
    f = np.asarray(faces, dtype=np.int64)
    directed = np.concatenate([f[:, [0, 1]], f[:, [1, 2]], f[:, [2, 0]]])
    # drop collapsed edges (a == a) of degenerate triangles
    directed = directed[directed[:, 0] != directed[:, 1]]
    und = np.sort(directed, axis=1)
    edges, counts = np.unique(und, axis=0, return_counts=True)
    _, dcounts = np.unique(directed, axis=0, return_counts=True)
    return edges, counts, int((dcounts - 1)[dcounts > 1].sum())


def misoriented_faces(faces: np.ndarray) -> int:
    """How many faces must be flipped to make the winding consistent.

    Walks each connected patch (faces joined by manifold edges) from one face, giving
    every neighbour the orientation that traverses the shared edge in the opposite
    direction; in each patch the smaller of the two orientation classes is the count
    of flipped faces (for a closed hull, which class points outward is then settled by
    the sign of the volume).
    """
    f = np.asarray(faces, dtype=np.int64)
    n = f.shape[0]
    if n == 0:
        return 0
    directed = np.concatenate([f[:, [0, 1]], f[:, [1, 2]], f[:, [2, 0]]])
    owner = np.tile(np.arange(n), 3)
    keep = directed[:, 0] != directed[:, 1]
    directed, owner = directed[keep], owner[keep]
    und = np.sort(directed, axis=1)
    same_dir = directed[:, 0] == und[:, 0]
    _, inv, counts = np.unique(und, axis=0, return_inverse=True, return_counts=True)
    inv = inv.ravel()
    manifold = counts[inv] == 2
    order = np.argsort(inv[manifold], kind="stable")
    e_owner = owner[manifold][order].reshape(-1, 2)
    e_same = same_dir[manifold][order].reshape(-1, 2)
    # two faces agree when they traverse the shared edge in opposite directions
    flip_rel = e_same[:, 0] == e_same[:, 1]
    neighbours: list[list[tuple[int, bool]]] = [[] for _ in range(n)]
    for (a, b), rel in zip(e_owner.tolist(), flip_rel.tolist()):
        neighbours[a].append((b, rel))
        neighbours[b].append((a, rel))
    orient = np.full(n, -1, dtype=np.int8)
    total = 0
    for start in range(n):
        if orient[start] >= 0:
            continue
        orient[start] = 0
        stack = [start]
        ones = zeros = 0
        while stack:
            a = stack.pop()
            if orient[a]:
                ones += 1
            else:
                zeros += 1
            for b, rel in neighbours[a]:
                if orient[b] < 0:
                    orient[b] = orient[a] ^ int(rel)
                    stack.append(b)
        total += min(ones, zeros)
    return total


def boundary_edges(mesh: HullMesh) -> np.ndarray:
    """(k, 2) directed boundary edges (used by exactly one face), in the face's order."""
    f = mesh.faces
    directed = np.concatenate([f[:, [0, 1]], f[:, [1, 2]], f[:, [2, 0]]])
    directed = directed[directed[:, 0] != directed[:, 1]]
    und = np.sort(directed, axis=1)
    _, inv, counts = np.unique(und, axis=0, return_inverse=True, return_counts=True)
    return directed[counts[inv.ravel()] == 1]


@dataclass
class MeshReport:
    """Outcome of :func:`check_mesh`. ``ok`` is True when nothing needs fixing."""

    name: str
    n_vertices: int
    n_faces: int
    length: float
    watertight: bool
    n_boundary_edges: int
    n_nonmanifold_edges: int
    winding_consistent: bool
    n_inconsistent_edges: int
    outward: bool
    signed_volume: float
    n_degenerate_faces: int
    plausible_units: bool
    expect_closed: bool = True
    messages: list[str] = field(default_factory=list)
    #: where the origin lies relative to the hull (informational)
    reference: str = ""
    #: departures from the library convention (keel at z = 0, origin at midship on
    #: the centreline); not errors: a GDF file's origin on the waterline is legitimate
    notes: list[str] = field(default_factory=list)

    @property
    def ok(self) -> bool:
        return not self.messages

    def __str__(self) -> str:
        head = (f"mesh '{self.name}': {self.n_faces} faces, {self.n_vertices} vertices, "
                f"length {self.length:.6g} m, signed volume {self.signed_volume:.6g} m^3")
        tail = "".join(f"\n  note: {n}" for n in self.notes)
        if self.ok:
            return head + ": OK" + tail
        return head + "\n  - " + "\n  - ".join(self.messages) + tail


def _units_message(label: str, length: float, lo: float, hi: float) -> str:
    guess = ""
    for factor, unit in _UNIT_GUESSES:
        if lo <= length * factor <= hi:
            guess = f" — this looks like {unit}; scale by {factor:g}"
            break
    return (f"{label}: implausible units: length {length:.6g}{guess} "
            f"(expected a ship length in metres within [{lo:g}, {hi:g}]; "
            f"use mesh.scaled(factor) or load_mesh(path, scale=factor), "
            f"or pass length_range if this size is intended)")


def check_mesh(mesh: HullMesh, *, expect_closed: bool = True,
               length_range: tuple[float, float] = (1.0, 600.0)) -> MeshReport:
    """Check a mesh and report problems (never raises for a bad mesh).

    Parameters
    ----------
    mesh : the hull.
    expect_closed : if False, boundary edges are allowed (a wetted surface such as
        a GDF file, open at the waterline) and "outward" is not judged from the
        signed volume (which is meaningless for an open surface).
    length_range : plausible largest extent in metres; outside it the units are
        reported as implausible, with a guess at the unit actually used.
    """
    if not isinstance(mesh, HullMesh):
        raise HullInputError(f"check_mesh: mesh is a {type(mesh).__name__}; expected a "
                             "hulls.HullMesh (use HullMesh.from_trimesh or load_mesh).")
    lo, hi = (float(length_range[0]), float(length_range[1]))
    if not (0 < lo < hi):
        raise HullInputError(f"check_mesh: length_range = {length_range!r}; expected "
                             "(lo, hi) metres with 0 < lo < hi.")
    label = mesh.label
    msgs: list[str] = []
    if mesh.n_faces == 0:
        return MeshReport(label, mesh.n_vertices, 0, 0.0, False, 0, 0, False, 0, False,
                          0.0, 0, False, expect_closed,
                          [f"{label}: the mesh has no faces; load a non-empty file."])
    length = float(mesh.extents.max())
    edges, counts, n_dir_dup = edge_counts(mesh.faces)
    n_boundary = int((counts == 1).sum())
    n_nonmanifold = int((counts > 2).sum())
    watertight = n_boundary == 0 and n_nonmanifold == 0
    winding_ok = n_dir_dup == 0
    vol = mesh.volume
    outward = vol > 0.0
    areas = mesh.face_areas
    n_degen = int((areas < DEGENERATE_AREA_FRACTION * length**2).sum())
    plausible = lo <= length <= hi

    if expect_closed and n_boundary:
        msgs.append(f"{label}: not watertight: {n_boundary} boundary edges (holes or an "
                    "open deck); run hulls.tools.repair(mesh) for small holes or close "
                    "the deck with hulls.tools.close_deck(mesh)")
    if n_nonmanifold:
        msgs.append(f"{label}: {n_nonmanifold} non-manifold edges (shared by more than "
                    "two faces); run hulls.tools.repair(mesh) or fix the source geometry")
    if not winding_ok:
        n_flipped = misoriented_faces(mesh.faces)
        msgs.append(f"{label}: inconsistent winding: {n_flipped} of {mesh.n_faces} faces are flipped "
                    f"against their neighbours ({n_dir_dup} edges traversed in the same direction by "
                    "two faces), so the volume and the pressure forces are wrong; run "
                    "hulls.tools.repair(mesh) to fix the winding")
    if expect_closed and watertight and winding_ok and not outward:
        msgs.append(f"{label}: normals point inward (signed volume {vol:.6g} m^3 < 0); "
                    "run hulls.tools.repair(mesh), which flips them outward")
    if n_degen:
        msgs.append(f"{label}: {n_degen} degenerate faces (area < "
                    f"{DEGENERATE_AREA_FRACTION:g} L^2); run hulls.tools.repair(mesh) "
                    "to remove them")
    if not plausible:
        msgs.append(_units_message(label, length, lo, hi))
    reference, notes = _reference(mesh, length)
    return MeshReport(label, mesh.n_vertices, mesh.n_faces, length, watertight, n_boundary,
                      n_nonmanifold, winding_ok, n_dir_dup, outward, vol, n_degen,
                      plausible, expect_closed, msgs, reference, notes)


def _reference(mesh: HullMesh, length: float) -> tuple[str, list[str]]:
    """Describe the origin against the hull and note departures from the library frame."""
    (x0, y0, z0), (x1, y1, z1) = mesh.bounds
    ref = (f"x from {x0:.6g} to {x1:.6g} m, y from {y0:.6g} to {y1:.6g} m, "
           f"z from {z0:.6g} to {z1:.6g} m")
    notes = []
    tol = 1e-3 * length
    if abs(z0) > tol:
        notes.append(f"keel at z = {z0:.6g} m, not 0 (library meshes have the keel at "
                     f"z = 0: mesh.translated(dz={-z0:.6g}))")
    if abs(x0 + x1) > 0.1 * length:
        notes.append(f"x is not centred on the origin ({x0:.6g} to {x1:.6g} m): the origin "
                     "is not at midship (pass x_midship to hulls.particulars, or translate)")
    if abs(y0 + y1) > 0.01 * max(y1 - y0, tol):
        notes.append(f"y is not symmetric about 0 ({y0:.6g} to {y1:.6g} m): a half hull "
                     "(hulls.tools.mirror_half) or off the centreline")
    return ref, notes


def validate_mesh(mesh: HullMesh, **kw) -> MeshReport:
    """Run :func:`check_mesh` and raise :class:`MeshError` listing every problem.

    Keyword arguments go to :func:`check_mesh`. Returns the report when the mesh is fine.
    """
    report = check_mesh(mesh, **kw)
    if not report.ok:
        raise MeshError("mesh check failed:\n  - " + "\n  - ".join(report.messages))
    return report
