"""Damaged ensemble files are refused by name: CRC of every realisation, truncated and overwritten files.

Eight corrupted roll samples once turned the ergodicity verdict around without a word; every
reader now verifies the stored CRC-32 of each realisation. A truncated or overwritten file
gives a message naming the file, the problem and the fix, never a traceback.
"""

import shutil

import h5py
import numpy as np
import pytest

import seasim.cli as cli
from seasim.ensemble.store import read_ensemble_summary
from seasim.statistics.ensemble_file import EnsembleFileError, read_roll_ensemble, write_roll_ensemble


@pytest.fixture
def ensemble_file(tmp_path):
    rng = np.random.default_rng(8)
    t = np.arange(2000) * 0.5
    roll = np.radians(3.0) * rng.standard_normal((6, t.size))
    return write_roll_ensemble(tmp_path / "ens.h5", t, roll, base_seed=4)


def corrupt_roll(path, realisation: str, n: int = 8):
    with h5py.File(path, "a") as f:
        d = f[f"realisations/{realisation}/roll"]
        x = d[()]
        x[100:100 + n] += np.radians(40.0)
        d[...] = x


def test_eight_corrupted_samples_are_refused_by_name(ensemble_file, tmp_path, capsys):
    damaged = tmp_path / "copy.h5"
    shutil.copy(ensemble_file, damaged)
    corrupt_roll(damaged, "3")
    with pytest.raises(EnsembleFileError) as err:
        read_roll_ensemble(damaged)
    text = str(err.value)
    assert str(damaged) in text and "/realisations/3" in text and "CRC" in text
    assert "Delete the group /realisations/3" in text and "resumes" in text
    assert cli.main(["stats", str(damaged)]) == 2
    out = capsys.readouterr()
    assert "/realisations/3" in out.err and out.out == "" and "Traceback" not in out.err
    # the undamaged original still reads, every record intact
    assert len(read_roll_ensemble(ensemble_file).records) == 6


def test_a_deleted_dataset_in_a_runner_file_is_refused(ensemble_file, tmp_path):
    """A runner file (layout seasim-ensemble-1) whose group lost its checksum is not trusted."""
    damaged = tmp_path / "copy.h5"
    shutil.copy(ensemble_file, damaged)
    with h5py.File(damaged, "a") as f:
        f.attrs["layout"] = "seasim-ensemble-1"
        del f["realisations/1"].attrs["crc32"]
    with pytest.raises(EnsembleFileError, match="/realisations/1.*no crc32"):
        read_roll_ensemble(damaged)


@pytest.mark.parametrize("fraction", [0.0, 0.001, 0.01, 0.05, 0.1, 0.25, 0.4, 0.5, 0.6, 0.75, 0.9, 0.99, 0.9999])
def test_truncated_file_gives_a_clear_message(ensemble_file, tmp_path, capsys, fraction):
    size = ensemble_file.stat().st_size
    cut = tmp_path / "cut.h5"
    data = ensemble_file.read_bytes()[: int(fraction * size)]
    cut.write_bytes(data)
    rc = cli.main(["stats", str(cut)])
    out = capsys.readouterr()
    assert rc == 2, out.out[:300]
    assert str(cut) in out.err and "Traceback" not in out.err
    assert ("run the ensemble again" in out.err) or ("resumes" in out.err) or ("Run the ensemble first" in out.err)
    with pytest.raises((EnsembleFileError, ValueError)):
        read_ensemble_summary(cut)


@pytest.mark.parametrize("fraction", [0.02, 0.3, 0.6, 0.95])
def test_overwritten_bytes_give_a_clear_message_or_the_intact_result(ensemble_file, tmp_path, capsys, fraction):
    """1 kB of another file written over the middle: refused with a message, never a quiet wrong answer."""
    bad = tmp_path / "over.h5"
    data = bytearray(ensemble_file.read_bytes())
    at = int(fraction * len(data))
    data[at:at + 1024] = np.random.default_rng(1).integers(0, 256, 1024, dtype=np.uint8).tobytes()
    bad.write_bytes(bytes(data))
    rc = cli.main(["stats", str(bad), "--json"])
    out = capsys.readouterr()
    assert "Traceback" not in out.err
    if rc == 0:  # the bytes fell in free space: the statistics must be those of the intact file
        cli.main(["stats", str(ensemble_file), "--json"])
        assert out.out.replace(str(bad), "F") == capsys.readouterr().out.replace(str(ensemble_file), "F")
    else:
        assert rc == 2 and str(bad) in out.err


def test_a_directory_or_a_missing_file(tmp_path, capsys):
    assert cli.main(["stats", str(tmp_path)]) == 2
    assert "a directory" in capsys.readouterr().err
    assert cli.main(["stats", str(tmp_path / "none.h5")]) == 2
    assert "no such ensemble file" in capsys.readouterr().err
