"""`seasim run` checks every output path before the simulation, keeps an existing result
unless --overwrite, announces the first compile, and Ctrl-C (pressed twice) still saves."""

import os
import re
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

import seasim.simulator as simulator
from seasim.cli import main
from seasim.results import read_result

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
dofs = ["heave", "roll", "pitch"]
initial_roll_deg = 5.0
[outputs]
directory = "{directory}"
"""


def _calm(tmp_path, duration=0.5, directory="out") -> Path:
    path = tmp_path / "calm.toml"
    path.write_text(CALM.format(duration=duration, directory=directory))
    return path


@pytest.fixture
def no_simulation(monkeypatch):
    """Fail the test if the simulation starts (the path checks must come first)."""
    def refuse(*args, **kwargs):
        raise AssertionError("the simulation started before the output paths were checked")

    monkeypatch.setattr(simulator, "run_simulation", refuse)


@pytest.mark.parametrize("option", ["-o", "--rrd", "--mcap"])
def test_an_output_onto_an_existing_folder_fails_first(tmp_path, capsys, no_simulation, option):
    folder = tmp_path / "already_a_folder"
    folder.mkdir()
    argv = ["run", str(_calm(tmp_path)), "--no-progress", option, str(folder)]
    if option != "-o":
        argv += ["-o", str(tmp_path / "r.h5")]
    assert main(argv) == 2
    err = capsys.readouterr().err
    assert f"{option} {folder}: is an existing folder" in err
    assert not list(tmp_path.rglob("*.h5"))


@pytest.mark.parametrize("option", ["-o", "--plot", "--rrd", "--mcap"])
def test_an_unwritable_place_fails_first(tmp_path, capsys, no_simulation, option):
    blocker = tmp_path / "a_file"
    blocker.write_text("x")
    target = blocker / "sub" / ("plots" if option == "--plot" else "result.h5")
    argv = ["run", str(_calm(tmp_path)), "--no-progress", option, str(target)]
    if option != "-o":
        argv += ["-o", str(tmp_path / "r.h5")]
    assert main(argv) == 2
    err = capsys.readouterr().err
    assert option in err and "is a file, not a folder" in err
    assert not list(tmp_path.rglob("*.h5"))


def test_a_folder_that_cannot_be_written(tmp_path, capsys, no_simulation):
    # /proc refuses new files even to root (chmod would not stop root)
    assert main(["run", str(_calm(tmp_path)), "--no-progress", "-o", "/proc/seasim-test/result.h5"]) == 2
    assert "cannot write into /proc/seasim-test" in capsys.readouterr().err


def test_plot_onto_a_file_fails_first(tmp_path, capsys, no_simulation):
    (tmp_path / "plots").write_text("x")
    assert main(["run", str(_calm(tmp_path)), "--no-progress", "-o", str(tmp_path / "r.h5"),
                 "--plot", str(tmp_path / "plots")]) == 2
    assert "--plot" in capsys.readouterr().err


def test_the_default_path_is_under_the_working_directory_and_never_overwritten(tmp_path, capsys, monkeypatch):
    (tmp_path / "scenarios").mkdir()
    scenario = _calm(tmp_path / "scenarios")
    work = tmp_path / "work"
    work.mkdir()
    monkeypatch.chdir(work)
    assert main(["run", str(scenario), "--no-progress"]) == 0
    result = work / "out" / "calm.h5"
    assert result.is_file() and not (scenario.parent / "out").exists()
    before = result.stat().st_mtime_ns
    capsys.readouterr()
    assert main(["run", str(scenario), "--no-progress"]) == 2
    assert "a result file is already there; pass --overwrite" in capsys.readouterr().err
    assert result.stat().st_mtime_ns == before
    assert main(["run", str(scenario), "--no-progress", "--overwrite"]) == 0
    assert read_result(result).attrs["event"] == "completed"


def test_the_first_run_says_it_is_compiling(tmp_path, capsys, monkeypatch):
    import seasim.simulator.compiled_loop as compiled_loop

    monkeypatch.setattr(compiled_loop, "loop_is_compiled", lambda sim: False)
    assert main(["run", str(_calm(tmp_path)), "--no-progress", "-o", str(tmp_path / "r.h5")]) == 0
    err = capsys.readouterr().err
    assert "compiling the time loop (first run only, about" in err
    monkeypatch.undo()
    # after a run in this process the loop is compiled: no message
    assert main(["run", str(_calm(tmp_path)), "--no-progress", "-o", str(tmp_path / "r2.h5")]) == 0
    assert "compiling" not in capsys.readouterr().err


def test_ctrl_c_twice_stops_within_a_second_or_two_and_saves(tmp_path):
    """The run is long (1e5 s simulated); SIGINT twice, 0.2 s apart, once it is running: the
    first press asks for a stop at the next chunk (about 0.25 s of wall time), the second
    must not break the save.  Exit 130, a readable file marked interrupted, no temporary left."""
    scenario = _calm(tmp_path, duration=100000.0)
    out = tmp_path / "long.h5"
    # compile (or load) the loop first so the subprocess loads it from the cache
    warm = tmp_path / "warm"
    warm.mkdir()
    assert main(["run", str(_calm(warm)), "--no-progress", "-o", str(warm / "warm.h5")]) == 0
    env = {**os.environ, "PYTHONPATH": str(ROOT), "MPLBACKEND": "Agg"}
    proc = subprocess.Popen([sys.executable, "-m", "seasim", "run", str(scenario), "-o", str(out)],
                            cwd=tmp_path, env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    err = ""
    deadline = time.monotonic() + 240
    while time.monotonic() < deadline:  # wait for the progress bar to move: the loop is running
        chunk = os.read(proc.stderr.fileno(), 4096)
        if not chunk:
            break
        err += chunk.decode(errors="replace")
        if re.search(r"\| *[1-9][0-9]*/2000000", err):
            break
    assert proc.poll() is None, err
    pressed = time.monotonic()
    proc.send_signal(signal.SIGINT)
    time.sleep(0.2)
    proc.send_signal(signal.SIGINT)
    stdout, rest = proc.communicate(timeout=120)
    waited = time.monotonic() - pressed
    err += rest.decode(errors="replace")
    assert proc.returncode == 130, err
    assert "stopping at the end of the current chunk" in err
    ds = read_result(out)
    assert ds.attrs["event"] == "interrupted" and 0 < ds.sizes["time"] < 2_000_000
    assert not [p for p in tmp_path.iterdir() if ".tmp" in p.name]
    assert waited < 30.0, waited  # includes writing the file and the interpreter's exit


def test_run_and_ensemble_default_outputs_follow_one_rule(tmp_path, monkeypatch):
    """`seasim ensemble` without -o writes under [outputs] directory relative to the working
    directory, as `seasim run` does (not relative to the scenario's folder)."""
    import seasim.ensemble as ensemble_pkg

    (tmp_path / "scenarios").mkdir()
    scenario = tmp_path / "scenarios" / "regular.toml"
    scenario.write_text(CALM.format(duration=0.5, directory="out").replace('kind = "calm"',
                                                                           'kind = "regular"\nheight_m = 1.0\n'
                                                                           'length_m = 100.0'))
    work = tmp_path / "work"
    work.mkdir()
    monkeypatch.chdir(work)
    seen = {}

    class _Report:
        path, ran, already_done, failed, backend, workers, wall_time = Path("x"), 0, 0, {}, "local", 1, 0.0
        events, discarded, retried, n_conditions, all_failed = {}, [], [], 1, False

    def fake_run_ensemble(scenario, **kwargs):
        seen["output"] = Path(kwargs["output"])
        return _Report()

    monkeypatch.setattr(ensemble_pkg, "run_ensemble", fake_run_ensemble)
    assert main(["ensemble", str(scenario), "-n", "1", "--no-progress"]) == 0
    assert seen["output"] == Path("out") / "ensemble.h5"
    assert (work / seen["output"]).parent.resolve() == (work / "out").resolve()
