"""`seasim validate` and `seasim waves` through the real command line entry point."""

import json
from pathlib import Path

import pytest

from seasim.cli import main

ROOT = Path(__file__).parents[2]


def test_validate_shipped_scenario_json(capsys):
    assert main(["validate", str(ROOT / "scenarios/kcs_head_seas.toml"), "--json"]) == 0
    report = json.loads(capsys.readouterr().out)
    assert report["ship"]["hull"] == "kcs"
    assert report["ship"]["gm_m"] == pytest.approx(0.60, abs=0.01)  # the published KCS GM
    # the component count and grid follow from the run (spectra.choose_grid), printed in one line
    assert report["sea"]["components"] > 900
    assert report["sea"]["frequency_grid"].startswith(f"equal-wavenumber grid, {report['sea']['components']} ")
    assert "does not repeat within the run" in report["sea"]["frequency_grid"]
    assert report["run"]["steps"] == 18000


def test_validate_bad_scenario_exits_2_with_every_problem(tmp_path, capsys):
    bad = tmp_path / "bad.toml"
    bad.write_text('[ship]\nhull = "kcs"\nloadng = "design"\n[sea]\nkind = "irregular"\n'
                   '[[sea.system]]\nspectrum = "jonswap"\nhs_m = -2.0\ntp_s = 12.0\n')
    assert main(["validate", str(bad)]) == 2
    err = capsys.readouterr().err
    assert "bad.toml" in err and "did you mean 'loading'" in err and "hs_m = -2.0: must be > 0" in err


def test_validate_unstable_loading(tmp_path, capsys):
    path = tmp_path / "unstable.toml"
    path.write_text('[ship]\nhull = "kcs"\nloading = "design"\nkg_m = 16.0\n[sea]\nkind = "calm"\n')
    assert main(["validate", str(path)]) == 2
    assert "unstable upright" in capsys.readouterr().err


def test_waves_irregular_summary_plot_and_csv(tmp_path, capsys):
    code = main(["waves", str(ROOT / "scenarios/kcs_head_seas.toml"), "--json", "--plot", str(tmp_path),
                 "--csv", str(tmp_path / "eta.csv")])
    assert code == 0
    summary = json.loads(capsys.readouterr().out)
    # the realised record of 1800 s: Hs from 4 std within 5 % of the target (one 30-min record
    # scatters ~2-3 % by nature), Tp from the Welch peak within one Welch bin (~4 %)
    assert summary["realised_hs"] == pytest.approx(7.0, rel=0.05)
    assert summary["realised_tp"] == pytest.approx(13.0, rel=0.05)
    assert (tmp_path / "waves_spectrum.png").stat().st_size > 10_000
    lines = (tmp_path / "eta.csv").read_text().splitlines()
    assert lines[0] == "time_s,elevation_m" and len(lines) == 18001


def test_waves_regular(capsys):
    assert main(["waves", str(ROOT / "scenarios/kcs_regular_lambda_L.toml"), "--json"]) == 0
    summary = json.loads(capsys.readouterr().out)
    assert summary["height_m"] == pytest.approx(15.16)
    assert summary["length_m"] == pytest.approx(230.0, rel=1e-9)
    assert summary["period_s"] == pytest.approx((2 * 3.141592653589793 * 230.0 / 9.80665) ** 0.5, rel=1e-9)
