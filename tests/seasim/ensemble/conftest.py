"""A small, fast ensemble case: box barge 1k, 20 JONSWAP components, 20 s at dt 0.2 s."""

import os
import textwrap
import warnings
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[3]

BOX_IRREGULAR = """
title = "box barge, bow-quartering JONSWAP (ensemble tests)"
[ship]
hull = "box"
resolution = "1k"
loading = "even-keel"
[sea]
kind = "irregular"
seed = 3
components = 20
frequency_grid = "random-perturbed"   # the sea these tests' thresholds were set in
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
forces = ["hydrostatics_froude_krylov", "gravity", "roll_damping"]  # the box has no database: no radiation
[forces.roll_damping]
model = "fraction_of_critical"
zeta = 0.05
"""


@pytest.fixture(autouse=True)
def _workers_find_the_package(monkeypatch):
    """Spawned workers (and Dask nannies) import seasim from this checkout, installed or not."""
    monkeypatch.setenv("PYTHONPATH", os.pathsep.join(filter(None, [str(REPO), os.environ.get("PYTHONPATH")])))


@pytest.fixture
def box_scenario_file(tmp_path):
    path = tmp_path / "box.toml"
    path.write_text(textwrap.dedent(BOX_IRREGULAR))
    return path


@pytest.fixture
def box_scenario(box_scenario_file):
    from seasim.scenario import load_scenario

    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        return load_scenario(box_scenario_file)
