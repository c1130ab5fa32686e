"""`seasim validate` refuses the meshes `seasim run` or the physics would refuse: units,
consistent winding, finite coordinates, readable files; and a good file hull passes."""

from pathlib import Path

import numpy as np
import pytest
import trimesh

from hulls.checks import misoriented_faces
from hulls.library import load_hull
from seasim.cli import main

SCENARIO = """
[ship]
hull = "{hull}"
draft_m = 6.0
kg_m = 6.0
kxx_m = 7.0
kyy_m = 25.0
kzz_m = 25.0
[sea]
kind = "calm"
[run]
duration_s = 1.0
dt_s = 0.05
dofs = ["heave", "roll", "pitch"]
"""


@pytest.fixture(scope="module")
def box():
    return load_hull("box", "1k").mesh


def _scenario(tmp_path: Path, vertices, faces, name: str) -> Path:
    trimesh.Trimesh(vertices, faces, process=False).export(tmp_path / f"{name}.stl")
    path = tmp_path / f"{name}.toml"
    path.write_text(SCENARIO.format(hull=f"{name}.stl"))
    return path


def _validate(path, capsys):
    code = main(["validate", str(path)])
    captured = capsys.readouterr()
    return code, captured.out + captured.err


def test_a_good_file_hull_is_valid(tmp_path, box, capsys):
    code, text = _validate(_scenario(tmp_path, box.vertices, box.faces, "barge"), capsys)
    assert code == 0, text
    assert "valid" in text and "largest_safe_dt_s" in text


def test_a_hull_in_millimetres_fails_suggesting_the_scale(tmp_path, box, capsys):
    code, text = _validate(_scenario(tmp_path, box.vertices * 1000.0, box.faces, "barge_mm"), capsys)
    assert code == 2
    assert "implausible units" in text and "millimetres" in text and "scale by 0.001" in text


def test_every_7th_face_flipped_fails_naming_how_many(tmp_path, box, capsys):
    faces = box.faces.copy()
    faces[::7] = faces[::7, ::-1]
    n_flipped = len(faces[::7])
    assert misoriented_faces(faces) == n_flipped and misoriented_faces(box.faces) == 0
    code, text = _validate(_scenario(tmp_path, box.vertices, faces, "flipped"), capsys)
    assert code == 2
    assert f"{n_flipped} of {len(faces)} faces are flipped" in text


@pytest.mark.parametrize("bad", [np.nan, np.inf])
def test_non_finite_vertices_are_refused_not_dropped(tmp_path, box, capsys, bad):
    v = box.vertices.copy()
    v[5, 2] = bad
    code, text = _validate(_scenario(tmp_path, v, box.faces, "holed"), capsys)
    assert code == 2
    assert "non-finite coordinates" in text and "not dropped" in text


def test_a_garbage_stl_is_named_without_a_missing_module(tmp_path, capsys):
    (tmp_path / "junk.stl").write_bytes(np.random.default_rng(1).integers(0, 256, 5000, dtype=np.uint8).tobytes())
    path = tmp_path / "junk.toml"
    path.write_text(SCENARIO.format(hull="junk.stl"))
    for command in ("validate", "run"):
        code = main([command, str(path), "--no-progress"] if command == "run" else [command, str(path)])
        text = capsys.readouterr().err
        assert code == 2 and "is not an STL file" in text and "junk.stl" in text
        assert "module" not in text and "Traceback" not in text
    assert not list(tmp_path.rglob("*.h5"))


def test_an_ascii_stl_still_loads(tmp_path, box):
    from hulls.io_mesh import load_mesh

    path = tmp_path / "ascii.stl"
    path.write_bytes(trimesh.exchange.stl.export_stl_ascii(trimesh.Trimesh(box.vertices, box.faces,
                                                                           process=False)).encode())
    mesh = load_mesh(path)
    assert mesh.n_faces == box.n_faces and mesh.volume == pytest.approx(box.volume, rel=1e-6)
