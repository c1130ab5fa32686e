"""``seasim bem``: arguments, output file, summary."""

from __future__ import annotations

import argparse

import numpy as np
import pytest

from seasim.cli import bem as cli_bem


def _parser():
    p = argparse.ArgumentParser()
    sub = p.add_subparsers()
    cli_bem.register(sub)
    return p


def test_bem_command_writes_the_database(tmp_path, monkeypatch, capsys):
    monkeypatch.setenv("SEASIM_CACHE", str(tmp_path / "cache"))
    out = tmp_path / "box.h5"
    args = _parser().parse_args(["bem", "box", "--resolution", "1k", "--omega", "0.4", "1.2", "3",
                                 "--headings", "180,90", "-o", str(out), "--quiet"])
    assert args.func(args) == 0
    text = capsys.readouterr().out
    assert out.is_file() and str(out) in text
    assert "state space" in text and "panels" in text
    from seasim.radiation.database import read_database
    ds = read_database(out)
    assert np.allclose(ds.omega.values, [0.4, 0.8, 1.2])
    assert np.allclose(np.degrees(ds.heading.values), [90.0, 180.0])


def test_a_new_hull_gets_the_frequency_domain_state_space_fit(tmp_path, monkeypatch, capsys):
    # 8 frequencies (MIN_OMEGA_FREQUENCY_FIT) are enough for the rational fit to A and B
    monkeypatch.setenv("SEASIM_CACHE", str(tmp_path / "cache"))
    out = tmp_path / "box8.h5"
    args = _parser().parse_args(["bem", "box", "--resolution", "1k", "--omega", "0.3", "1.7", "8",
                                 "--headings", "180", "-o", str(out), "--quiet"])
    assert args.func(args) == 0
    from seasim.radiation.database import read_database
    ds = read_database(out)
    assert ds.attrs["state_space_method"].startswith("frequency-domain fit"), ds.attrs["state_space_method"]


@pytest.mark.parametrize("argv, field", [
    (["--omega", "1.2", "0.4", "3"], "--omega"),
    (["--omega", "a", "1", "3"], "--omega"),
    (["--omega-list", "0.4,x"], "--omega-list"),
    (["--headings", "north"], "--headings"),
    (["--panels", "-5"], "--panels"),
])
def test_bad_arguments_name_the_option(argv, field):
    args = _parser().parse_args(["bem", "box", *argv])
    with pytest.raises(cli_bem.BemArgumentError, match=field):
        args.func(args)


def test_panels_pick_the_nearest_library_resolution():
    args = _parser().parse_args(["bem", "kcs", "--panels", "2500"])
    assert cli_bem.resolution_from_args(args) == "3k"


def test_bem_command_takes_a_scenario_and_reuses_the_shipped_database(capsys):
    """`seasim bem SCENARIO`: the scenario's ship (KCS design loading) maps onto the shipped database."""
    from pathlib import Path

    from seasim.cli import main

    scenario = Path(__file__).parents[3] / "scenarios" / "kcs_parametric_roll.toml"
    assert main(["bem", str(scenario), "--quiet"]) == 0
    out = capsys.readouterr().out
    assert "kcs-3k.h5" in out and "reused (same key)" in out
