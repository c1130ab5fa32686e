"""Hostile scenario files give one clear message naming the file (exit 2), never a traceback;
a real bug keeps its traceback; settings that would give an empty or meaningless run are refused."""

from pathlib import Path

import pytest

from seasim.cli import main, user_error_message
from seasim.scenario.model import ShipSpec
from seasim.ship import ship_from_spec
from seasim.simulator import SimulationSetupError, build_simulation

ROOT = Path(__file__).parents[2]
CALM = """
[ship]
hull = "box"
resolution = "1k"
loading = "even-keel"
[sea]
kind = "calm"
[run]
duration_s = {duration}
dt_s = 0.05
dofs = {dofs}
record_every = {record_every}
"""


def _calm(tmp_path, duration=1.0, dofs='["heave", "roll", "pitch"]', record_every=1) -> Path:
    path = tmp_path / "calm.toml"
    path.write_text(CALM.format(duration=duration, dofs=dofs, record_every=record_every))
    return path


def _both(path, capsys):
    """(exit, stderr) of validate and of run on the same file."""
    out = []
    for argv in (["validate", str(path)], ["run", str(path), "--no-progress", "-o", str(path.with_suffix(".h5"))]):
        code = main(argv)
        out.append((code, capsys.readouterr().err))
    return out


@pytest.fixture(scope="module")
def box_ship():
    return ship_from_spec(ShipSpec(hull="box", resolution="1k", loading="even-keel"))


def test_toml_nested_5000_deep(tmp_path, capsys):
    path = tmp_path / "deep.toml"
    path.write_text("x = " + "[" * 5000 + "]" * 5000 + "\n")
    for code, err in _both(path, capsys):
        assert code == 2 and "deep.toml" in err and "nested too deeply" in err
    assert not list(tmp_path.glob("*.h5"))


def test_non_utf8_scenario_names_the_file_and_the_line(tmp_path, capsys):
    path = tmp_path / "latin1.toml"
    path.write_bytes('title = "Kaj\u00e9"\n[ship]\nhull = "box"\n'.encode("latin-1"))
    for code, err in _both(path, capsys):
        assert code == 2 and "latin1.toml" in err and "not UTF-8" in err and "line 1" in err


@pytest.mark.parametrize("content", [b"", b"\x00\x01\x02garbage", b"[ship\n", b"ship = 3\n"])
def test_empty_binary_or_broken_files_are_messages(tmp_path, capsys, content):
    path = tmp_path / "broken.toml"
    path.write_bytes(content)
    for code, err in _both(path, capsys):
        assert code == 2 and "broken.toml" in err and "Traceback" not in err


def test_a_folder_or_a_missing_file_as_scenario(tmp_path, capsys):
    for path in (tmp_path, tmp_path / "missing.toml"):
        for code, err in _both(path, capsys):
            assert code == 2 and str(path) in err


def test_a_hull_path_that_is_not_a_mesh(tmp_path, capsys):
    (tmp_path / "hull.txt").write_text("not a mesh")
    path = tmp_path / "s.toml"
    path.write_text(CALM.format(duration=1.0, dofs='["roll"]', record_every=1).replace('"box"', '"hull.txt"'))
    for code, err in _both(path, capsys):
        assert code == 2 and "hull.txt" in err and "Traceback" not in err


def test_duration_shorter_than_dt_is_refused(tmp_path, box_ship, capsys):
    with pytest.raises(SimulationSetupError, match="shorter than one time step"):
        build_simulation(box_ship, None, dt=0.05, duration=0.01)
    for code, err in _both(_calm(tmp_path, duration=0.01), capsys):
        assert code == 2 and "duration: got 0.01 s, shorter than one time step dt = 0.05 s" in err
    assert not list(tmp_path.glob("*.h5"))


@pytest.mark.parametrize("dofs, match", [("[]", r"dofs = \[\]: must list at least one free DOF"),
                                         ('["roll", "heave", "roll"]', r"lists \['roll'\] more than once")])
def test_empty_or_repeated_dofs_are_refused(tmp_path, capsys, dofs, match):
    import re

    for code, err in _both(_calm(tmp_path, dofs=dofs), capsys):
        assert code == 2 and re.search(match, err), err


def test_record_every_beyond_the_run_is_refused(tmp_path, capsys):
    for code, err in _both(_calm(tmp_path, duration=1.0, record_every=50), capsys):
        assert code == 2 and "record_every: got 50 steps, more than the run's 20 steps" in err


def test_a_bug_keeps_its_traceback():
    import numpy as np

    try:
        np.zeros(3).reshape(2, 2)  # a ValueError raised inside numpy, as a bug in seasim would
    except ValueError as exc:
        assert user_error_message(exc) is None
    try:
        raise SimulationSetupError("dt: got -1")
    except ValueError as exc:
        assert user_error_message(exc) == "dt: got -1"
    try:
        open("/nonexistent-folder/x.h5", "w")
    except OSError as exc:
        assert "/nonexistent-folder/x.h5" in user_error_message(exc)


def test_warnings_print_their_message_only():
    from seasim.cli import _format_warning

    text = _format_warning(UserWarning("raise components"), UserWarning, "/x/y.py", 12, "warnings.warn(...)")
    assert text == "warning (UserWarning): raise components\n"


IRREGULAR = """
[ship]
hull = "box"
resolution = "1k"
loading = "even-keel"
[sea]
kind = "irregular"
{sea}
[[sea.system]]
spectrum = "jonswap"
hs_m = 3.0
tp_s = 10.0
[run]
duration_s = 1.0
dt_s = 0.05
"""


@pytest.mark.parametrize("sea, match", [
    ("seed = 100000000000000000000000", "must be <= 9223372036854775807 (2**63 - 1"),  # h5py cannot store it: refused before the run
    ("depth_m = 0.001", "is not deeper than the ship's draft 6 m"),
])
def test_sea_settings_the_run_cannot_use(tmp_path, capsys, sea, match):
    path = tmp_path / "sea.toml"
    path.write_text(IRREGULAR.format(sea=sea))
    for code, err in _both(path, capsys):
        assert code == 2 and match in err, err
    assert not list(tmp_path.glob("*.h5"))
