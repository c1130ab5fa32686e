"""`seasim risk`: output, JSON, the HDF5 file extended by a rerun, clear refusals; the sweep."""

import json
import math
from pathlib import Path

import numpy as np
import pytest

from seasim.cli import main
from seasim.risk.errors import RiskInputError
from seasim.risk.sweep import sea_state_sweep

ROOT = Path(__file__).resolve().parents[3]
MODEL = ROOT / "scenarios" / "models" / "roll_1dof_hs4_tz10.toml"


def test_model_file_is_shipped():
    assert MODEL.is_file()


def test_brute_json_and_extension(tmp_path, capsys):
    out = tmp_path / "r.h5"
    assert main(["risk", str(MODEL), "--angle", "20", "--hours", "3", "-o", str(out), "--json"]) == 0
    first = json.loads(capsys.readouterr().out)
    assert first["data"]["hours_simulated"] == pytest.approx(3.0)
    lo, hi = first["interval_per_hour"]
    assert lo <= first["rate_per_hour"] <= hi and first["rate_per_s"] == pytest.approx(first["rate_per_hour"] / 3600)
    assert main(["risk", str(MODEL), "--angle", "20", "--hours", "5", "-o", str(out), "--json"]) == 0
    second = json.loads(capsys.readouterr().out)
    assert second["data"]["realisations"] == 5
    assert second["data"]["upcrossings"] >= first["data"]["upcrossings"]      # the 3 first records reused
    assert second["capsize"]["count"] == 0 and second["capsize"]["interval_per_hour"][1] > 0
    import h5py

    with h5py.File(out, "r") as f:
        (key,) = list(f["cases"])
        assert f[f"cases/{key}/done"][...].sum() == 5


def test_text_output_names_the_data(tmp_path, capsys):
    assert main(["risk", str(MODEL), "--angle", "16", "--hours", "2", "-o", str(tmp_path / "r.h5")]) == 0
    text = capsys.readouterr().out
    assert "/h [" in text and "/s [" in text and "hours simulated 2" in text and "upcrossings" in text


@pytest.mark.parametrize("argv, says", [
    (["scenarios/kcs_head_seas.toml", "--angle", "30"], "roll_1dof"),
    ([str(MODEL), "--angle", "21", "--hours", "1"], "even angle"),
    ([str(MODEL), "--angle", "95"], "--angle"),
])
def test_refusals(tmp_path, capsys, argv, says):
    argv = [str(ROOT / a) if a.startswith("scenarios/") else a for a in argv]
    assert main(["risk", *argv, "-o", str(tmp_path / "r.h5")]) == 2
    assert says in capsys.readouterr().err
    assert main(["risk", str(MODEL), "--angle", "20", "--hours", "1", "-o", str(tmp_path / "r.txt")]) == 2
    assert ".h5" in capsys.readouterr().err
    with pytest.raises(RiskInputError):
        from seasim.risk.assess import assess, load_model

        assess(load_model(MODEL), math.radians(20), "nope", 1.0, tmp_path / "r.h5")


def test_sweep_weights_cells_by_their_probability():
    # a rate equal to Hs in every cell gives the table's mean Hs (cells >= 1e-3 kept)
    res = sea_state_sweep(lambda hs, tz: (hs, 0.5 * hs, 2.0 * hs), min_probability=0.0)
    import spectra

    t = spectra.north_atlantic_scatter()
    p = np.asarray(t.probability) / np.sum(t.probability)
    assert res.long_term == pytest.approx(float(np.sum(p * np.asarray(t.hs)[:, None])))
    assert res.long_term_bounds == (pytest.approx(0.5 * res.long_term), pytest.approx(2.0 * res.long_term))
    part = sea_state_sweep(lambda hs, tz: (1.0, 1.0, 1.0), min_probability=1e-2)
    assert part.long_term + part.left_out_probability == pytest.approx(1.0)
    assert math.isfinite(part.left_out_bound)
