"""Reading hull meshes: STL / OBJ / PLY (optionally gzipped) through trimesh,
and WAMIT low-order GDF files.
"""

from __future__ import annotations

import gzip
import io
import logging
from pathlib import Path

import numpy as np

from hulls.errors import HullFileError, HullInputError
from hulls.mesh import HullMesh
from hulls.welding import drop_degenerate_faces, split_t_junctions, weld_vertices

__all__ = ["load_mesh", "read_gdf", "save_mesh", "MESH_SUFFIXES"]

log = logging.getLogger(__name__)

#: suffixes read through trimesh
MESH_SUFFIXES = (".stl", ".obj", ".ply")


def _suffix(path: Path) -> tuple[str, bool]:
    suffixes = [s.lower() for s in path.suffixes]
    gz = bool(suffixes) and suffixes[-1] == ".gz"
    if gz:
        suffixes = suffixes[:-1]
    return (suffixes[-1] if suffixes else ""), gz


def load_mesh(path, *, name: str | None = None, scale: float = 1.0) -> HullMesh:
    """Read a hull mesh file into a :class:`HullMesh` (metres after ``scale``).

    ``.stl``, ``.obj``, ``.ply`` (each optionally ``.gz``) are read by trimesh,
    duplicate vertices merged (STL stores each triangle separately);
    ``.gdf`` goes to :func:`read_gdf`. Offsets tables (``.mgf``) are not meshes:
    use ``read_mgf(path).loft(...)``. No check is made here: run
    :func:`hulls.check_mesh` on the result.

    Parameters
    ----------
    path : file name.
    name : mesh name (default: the file name without suffixes).
    scale : factor applied to the coordinates (0.001 for a file in millimetres).
    """
    path = Path(path)
    if not path.is_file():
        raise HullFileError(f"load_mesh: file {str(path)!r} does not exist; expected a path "
                            "to an .stl, .obj, .ply (optionally .gz) or .gdf file.")
    scale = float(scale)
    if not np.isfinite(scale) or scale <= 0:
        raise HullInputError(f"load_mesh: scale = {scale!r}; expected a factor > 0 "
                             "(0.001 for millimetres).")
    suffix, gz = _suffix(path)
    label = name if name is not None else path.name.split(".")[0]
    if suffix == ".gdf":
        mesh = read_gdf(path)
        mesh.name = label
    elif suffix in MESH_SUFFIXES:
        mesh = _read_trimesh(path, suffix, gz, label)
    elif suffix == ".mgf":
        raise HullFileError(f"load_mesh: {path.name} is an offsets table (MGF), not a mesh; "
                            "use hulls.read_mgf(path).loft(n_stations=..., n_girth=...).")
    else:
        raise HullFileError(f"load_mesh: unknown suffix {suffix!r} of {path.name}; expected "
                            ".stl, .obj, .ply (optionally .gz) or .gdf.")
    return mesh.scaled(scale) if scale != 1.0 else mesh


def _check_stl_bytes(path: Path, data: bytes) -> None:
    """Refuse a file that is neither a binary STL (84 + 50 n bytes, n in the header)
    nor an ASCII STL (text starting with 'solid'), before trimesh guesses at it."""
    if len(data) >= 84:
        n = int.from_bytes(data[80:84], "little")
        if len(data) == 84 + 50 * n and n > 0:
            return
    head = data[:512].lstrip()
    if head[:5].lower() == b"solid":
        try:
            data.decode("ascii")
            return
        except UnicodeDecodeError:
            pass
    n_header = int.from_bytes(data[80:84], "little") if len(data) >= 84 else None
    raise HullFileError(
        f"load_mesh: {path} is not an STL file: not binary STL ({len(data)} bytes, but a binary STL "
        f"with the {n_header} triangles its header claims has 84 + 50 x {n_header} bytes) and not "
        "ASCII STL (text starting with 'solid'); export the hull again as STL, OBJ or PLY.")


def _read_trimesh(path: Path, suffix: str, gz: bool, label: str) -> HullMesh:
    import trimesh

    try:
        with (gzip.open(path, "rb") if gz else open(path, "rb")) as fh:
            data = fh.read()
    except (OSError, EOFError) as exc:
        raise HullFileError(f"load_mesh: cannot read {path}: {exc}.") from None
    if suffix == ".stl":
        _check_stl_bytes(path, data)
    try:
        # process=False: trimesh would silently drop non-finite vertices and their faces
        tm = trimesh.load(io.BytesIO(data), file_type=suffix[1:], force="mesh", process=False)
    except Exception as exc:  # trimesh raises many types for a bad file
        raise HullFileError(f"load_mesh: trimesh could not read {path}: {exc}. Check that "
                            f"the file is a valid {suffix[1:].upper()} mesh.") from exc
    if not hasattr(tm, "faces") or len(tm.faces) == 0:
        raise HullFileError(f"load_mesh: {path} contains no triangles.")
    vertices = np.asarray(tm.vertices, dtype=float)
    bad = ~np.all(np.isfinite(vertices), axis=1)
    if bad.any():
        n_faces = int(np.any(bad[np.asarray(tm.faces)], axis=1).sum())
        raise HullFileError(f"load_mesh: {path} has {int(bad.sum())} vertex records with non-finite coordinates "
                            f"(NaN or inf), used by {n_faces} faces; fix or re-export the geometry (they are "
                            "not dropped: the hull would have holes).")
    tm.merge_vertices()
    return HullMesh.from_trimesh(tm, name=label, source=str(path))


def save_mesh(mesh: HullMesh, path) -> Path:
    """Write a mesh with trimesh (format from the suffix: .stl, .obj, .ply)."""
    path = Path(path)
    suffix, gz = _suffix(path)
    if suffix not in MESH_SUFFIXES or gz:
        raise HullInputError(f"save_mesh: suffix of {path.name!r} not supported; expected "
                             ".stl, .obj or .ply (uncompressed).")
    mesh.to_trimesh().export(str(path))
    return path


def _mirror(v: np.ndarray, f: np.ndarray, axis: int):
    m = v.copy()
    m[:, axis] *= -1.0
    return np.concatenate([v, m]), np.concatenate([f, f[:, ::-1] + len(v)])


def read_gdf(path, *, conform: bool = True) -> HullMesh:
    """Read a WAMIT low-order geometry file (.gdf).

    Layout: a title line; "ULEN GRAV"; "ISX ISY"; the number of panels NPAN;
    then 4 vertices (x y z) per panel, in any line breaking. Each quad is split
    into two triangles; triangles of collapsed quads (two equal vertices) are
    dropped. ISX = 1 / ISY = 1 mean the file holds half (or a quarter) of the
    body, symmetric about x = 0 / y = 0: the missing part is added by mirroring
    with reversed winding, and the vertices on the symmetry plane are welded.
    WAMIT orders panel vertices anticlockwise seen from the fluid, so the
    normals point out of the body, as in this package. Coordinates are taken
    as metres (ULEN is WAMIT's length scale, not a unit conversion) in the
    file's own frame (often origin on the waterline). The result is the
    surface as given: usually the wetted surface, open at the waterline.

    With ``conform=True`` (default) hanging vertices where panel patches of
    different sizes meet (T-junctions) are inserted into the neighbouring
    edges (:func:`hulls.welding.split_t_junctions`), so that the only open
    edges left are the real boundary (the waterline); the geometry is unchanged.
    """
    path = Path(path)
    if not path.is_file():
        raise HullFileError(f"read_gdf: file {str(path)!r} does not exist.")
    opener = gzip.open if path.suffix.lower() == ".gz" else open
    with opener(path, "rt") as fh:
        lines = fh.read().splitlines()
    try:
        title = lines[0].strip()
        isx, isy = (int(float(t)) for t in lines[2].split()[:2])
        npan = int(float(lines[3].split()[0]))
        nums = np.array(" ".join(lines[4:]).split(), dtype=np.float64)
    except (IndexError, ValueError) as exc:
        raise HullFileError(f"read_gdf: {path.name}: cannot parse the header ({exc}); "
                            "expected a title, 'ULEN GRAV', 'ISX ISY', NPAN, then 4 "
                            "vertices per panel.") from exc
    if nums.size < 12 * npan:
        raise HullFileError(f"read_gdf: {path.name}: NPAN = {npan} needs {12 * npan} "
                            f"coordinates, found {nums.size}; the file is truncated.")
    if isx not in (0, 1) or isy not in (0, 1):
        raise HullFileError(f"read_gdf: {path.name}: ISX ISY = {isx} {isy}; expected 0 or 1.")
    quads = nums[:12 * npan].reshape(npan, 4, 3)
    v = quads.reshape(-1, 3)
    q = np.arange(4 * npan).reshape(npan, 4)
    f = np.concatenate([q[:, [0, 1, 2]], q[:, [0, 2, 3]]])
    size = float(np.ptp(v, axis=0).max())
    tol = 1e-7 * size          # GDF coordinates are printed to ~5 decimals
    v, f = weld_vertices(v, f, tol)
    f, n_bad = drop_degenerate_faces(v, f, min_area=1e-12 * size**2)
    if isy:
        v, f = _mirror(v, f, 1)
    if isx:
        v, f = _mirror(v, f, 0)
    if isx or isy:
        v, f = weld_vertices(v, f, tol)
    n_hang = 0
    if conform:
        f, n_hang = split_t_junctions(v, f, tol=1e-6 * size)
    log.debug("read_gdf %s: %d panels -> %d triangles (%d degenerate dropped, "
              "%d hanging vertices inserted)", path.name, npan, len(f), n_bad, n_hang)
    return HullMesh(v, f, name=title or path.stem, source=str(path))
