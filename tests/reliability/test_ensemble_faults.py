"""Ensembles that fail, or are asked to do what they cannot: a clear message, a non-zero exit,
nothing half-written; failed runs are retried on resume, capsizes are kept.

The real runs are the box barge of the ensemble tests (1k mesh, 20 components, 20 s at dt 0.2 s).
"""

import os
import shutil
import socket
import subprocess
import sys
import textwrap
import time
import warnings
from pathlib import Path

import h5py
import numpy as np
import pytest

import seasim.cli as cli
from seasim.ensemble import EnsembleInputError, run_ensemble
from seasim.statistics.ensemble_file import EnsembleFileError

REPO = Path(__file__).resolve().parents[2]

BOX = """
title = "box barge, bow-quartering JONSWAP (ensemble fault tests)"
[ship]
hull = "box"
resolution = "1k"
loading = "{loading}"
[sea]
kind = "irregular"
seed = {seed}
components = 20
[[sea.system]]
spectrum = "jonswap"
hs_m = 2.0
tp_s = 9.0
[run]
heading_deg = 150.0
duration_s = 20.0
dt_s = 0.2
dofs = ["heave", "roll", "pitch"]
initial_roll_deg = 2.0
[forces.roll_damping]
model = "fraction_of_critical"
zeta = 0.05
"""


@pytest.fixture(autouse=True)
def _workers_find_the_package(monkeypatch):
    """Spawned workers import seasim from this checkout, installed or not."""
    monkeypatch.setenv("PYTHONPATH", os.pathsep.join(filter(None, [str(REPO), os.environ.get("PYTHONPATH")])))


def scenario_file(tmp_path, *, loading="even-keel", seed=3) -> Path:
    path = tmp_path / f"box_{loading}_{seed}.toml"
    path.write_text(textwrap.dedent(BOX.format(loading=loading, seed=seed)))
    return path


def load(path):
    from seasim.scenario import load_scenario

    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        return load_scenario(path)


def leftovers(directory: Path) -> list[str]:
    return sorted(p.name for p in directory.iterdir() if p.suffix in (".h5", ".lock") or p.name.endswith(".lock"))


def groups(path) -> dict:
    out = {}
    with h5py.File(path, "r") as f:
        for name in f["realisations"]:
            g = f[f"realisations/{name}"]
            out[name] = dict(g.attrs) | {k: g[k][()] for k in g}
    return out


@pytest.fixture(scope="module")
def box_file(tmp_path_factory):
    """A complete 2-realisation ensemble file (made once; tests work on copies)."""
    tmp = tmp_path_factory.mktemp("box")
    old = os.environ.get("PYTHONPATH")
    os.environ["PYTHONPATH"] = os.pathsep.join(filter(None, [str(REPO), old]))
    try:
        run_ensemble(load(scenario_file(tmp)), n_realisations=2, output=tmp / "ens.h5", workers=1, progress=False)
    finally:
        if old is None:
            os.environ.pop("PYTHONPATH")
        else:
            os.environ["PYTHONPATH"] = old
    return tmp / "ens.h5"


def test_a_ship_that_cannot_be_built_is_refused_before_any_realisation(tmp_path, capsys):
    scn = scenario_file(tmp_path, loading="no-such-loading")
    rc = cli.main(["ensemble", str(scn), "-n", "2", "--workers", "1", "-o", str(tmp_path / "e.h5"), "--no-progress"])
    err = capsys.readouterr().err
    assert rc == 2 and "no-such-loading" in err
    assert not (tmp_path / "e.h5").exists() and not (tmp_path / "e.h5.lock").exists()


def test_every_realisation_failing_exits_non_zero_with_a_summary(tmp_path, capsys):
    # a time step RK4 cannot take is refused when each realisation builds its simulation
    scn = scenario_file(tmp_path)
    scn.write_text(scn.read_text().replace("dt_s = 0.2", "dt_s = 5.0"))
    rc = cli.main(["ensemble", str(scn), "-n", "2", "--workers", "1", "-o", str(tmp_path / "e.h5"), "--no-progress"])
    err = capsys.readouterr().err
    assert rc == 1
    assert "every realisation failed" in err and "realisations 0, 1:" in err and "beyond what RK4 can integrate" in err
    with h5py.File(tmp_path / "e.h5") as f:  # kept, with their error, for the next resume to retry
        assert all("error" in f[f"realisations/{i}"].attrs for i in "01")
    assert not (tmp_path / "e.h5.lock").exists()


def test_resume_retries_numerical_failures_and_keeps_capsizes(box_file, tmp_path):
    out = tmp_path / "ens.h5"
    shutil.copy(box_file, out)
    before = groups(out)
    with h5py.File(out, "a") as f:
        f["realisations/0"].attrs["event"] = "capsize"  # a physical result: kept as it is
        f["realisations/1"].attrs["event"] = "numerical_divergence"  # not a result: run again
    rep = run_ensemble(load(scenario_file(tmp_path)), n_realisations=2, output=out, workers=1, progress=False)
    assert rep.retried == ["/realisations/1"] and rep.ran == 1 and rep.already_done == 1
    after = groups(out)
    assert after["0"]["event"] == "capsize" and after["0"]["wall_time_s"] == before["0"]["wall_time_s"]
    assert after["1"]["event"] == "completed"
    for key in ("time", "roll", "heave", "pitch"):
        assert np.array_equal(after["1"][key], before["1"][key])


def test_a_numerical_failure_in_a_run_counts_as_failed(box_file, tmp_path, capsys):
    """seasim stats leaves a numerical_divergence realisation out, saying so."""
    out = tmp_path / "ens.h5"
    shutil.copy(box_file, out)
    with h5py.File(out, "a") as f:
        f["realisations/1"].attrs["event"] = "numerical_divergence"
        f["realisations/1"].attrs["event_time_s"] = 12.4
    from seasim.statistics.ensemble_file import read_roll_ensemble

    ens = read_roll_ensemble(out)
    assert ens.names == ["0"] and "numerical_divergence at 12.4 s" in ens.failed["1"]


@pytest.mark.parametrize("fraction", [0.0, 0.01, 0.2, 0.5, 0.8, 0.99])
def test_resume_into_a_truncated_file_is_refused_and_leaves_it_alone(box_file, tmp_path, capsys, fraction):
    out = tmp_path / "ens.h5"
    data = box_file.read_bytes()[: int(fraction * box_file.stat().st_size)]
    out.write_bytes(data)
    rc = cli.main(["ensemble", str(scenario_file(tmp_path)), "-n", "2", "-o", str(out), "--no-progress"])
    err = capsys.readouterr().err
    assert rc == 2 and str(out) in err and "--no-resume" in err and "Traceback" not in err
    assert out.read_bytes() == data and not Path(str(out) + ".lock").exists()
    assert cli.main(["stats", str(out)]) == 2  # and seasim stats says what is wrong with it
    err = capsys.readouterr().err
    assert str(out) in err and "Traceback" not in err and ("run the ensemble again" in err or "first" in err)


def test_a_second_ensemble_into_the_same_file_is_told_who_writes_it(tmp_path, capsys):
    out = tmp_path / "e.h5"
    holder = subprocess.Popen([sys.executable, "-c", textwrap.dedent(f"""
        import sys, time
        sys.argv = ["seasim", "ensemble", "first.toml"]
        from seasim.ensemble.store import EnsembleLock
        with EnsembleLock({str(out)!r}):
            print("locked", flush=True)
            time.sleep(60)
        """)], stdout=subprocess.PIPE, text=True, env=os.environ | {"PYTHONPATH": str(REPO)})
    try:
        assert holder.stdout.readline().strip() == "locked"
        rc = cli.main(["ensemble", str(scenario_file(tmp_path)), "-n", "1", "-o", str(out), "--no-progress"])
        err = capsys.readouterr().err
        assert rc == 2 and f"pid {holder.pid}" in err and "seasim ensemble first.toml" in err
        assert not out.exists()
    finally:
        holder.kill()
        holder.wait()
    # the lock dies with its holder, however it ends
    with __import__("seasim.ensemble.store", fromlist=["EnsembleLock"]).EnsembleLock(out):
        pass


def test_output_that_is_a_directory_or_unwritable_is_refused_before_running(tmp_path, capsys):
    scn = str(scenario_file(tmp_path))
    (tmp_path / "adir").mkdir()
    (tmp_path / "afile").write_text("x")
    cases = [(tmp_path / "adir", "not a directory"), (tmp_path / "afile" / "e.h5", "is a file"),
             (Path("/proc/seasim-nowhere/e.h5"), "not writable")]
    if os.geteuid() != 0:  # permissions do not stop root; the read-only /proc case above does
        ro = tmp_path / "readonly"
        ro.mkdir()
        ro.chmod(0o500)
        cases.append((ro / "e.h5", "not writable"))
    for target, words in cases:
        start = time.perf_counter()
        rc = cli.main(["ensemble", scn, "-n", "1", "-o", str(target), "--no-progress"])
        err = capsys.readouterr().err
        assert rc == 2 and words in err and "-o" in err, (target, err)
        assert time.perf_counter() - start < 5.0  # refused before any realisation ran
    assert leftovers(tmp_path) == [] and list((tmp_path / "adir").iterdir()) == []


def test_unreachable_or_malformed_scheduler_fails_fast_and_writes_nothing(tmp_path, capsys, monkeypatch):
    pytest.importorskip("distributed")
    from seasim.ensemble import backends

    monkeypatch.setattr(backends, "CONNECT_TIMEOUT_S", 2.0)
    with socket.socket() as s:  # a port nothing listens on
        s.bind(("127.0.0.1", 0))
        port = s.getsockname()[1]
    scn = str(scenario_file(tmp_path))
    for address, words in ((f"tcp://127.0.0.1:{port}", "answering within 2 s"), ("foo", "tcp://HOST:PORT")):
        start = time.perf_counter()
        rc = cli.main(["ensemble", scn, "-n", "1", "--scheduler", address, "-o", str(tmp_path / "e.h5"),
                       "--no-progress"])
        err = capsys.readouterr().err
        assert rc == 2 and words in err and address in err, err
        assert time.perf_counter() - start < 20.0
    assert leftovers(tmp_path) == []


def test_a_seed_beyond_64_bits_is_refused_at_validation(tmp_path, capsys):
    scn = scenario_file(tmp_path, seed=10**23)
    rc = cli.main(["ensemble", str(scn), "-n", "1", "-o", str(tmp_path / "e.h5"), "--no-progress"])
    err = capsys.readouterr().err
    assert rc == 2 and "[sea] seed" in err and "9223372036854775807" in err
    assert leftovers(tmp_path) == []
    with pytest.raises(EnsembleInputError):
        run_ensemble(load(scenario_file(tmp_path)), n_realisations=1, output=tmp_path, progress=False)
    with pytest.raises(EnsembleFileError):
        from seasim.statistics.ensemble_file import open_ensemble

        (tmp_path / "junk.h5").write_text("not hdf5")
        open_ensemble(tmp_path / "junk.h5")
