"""Roll statistics on the equal-wavenumber grid agree with the random-perturbed grid's.

KCS 1k, heave-roll-pitch, 5 kn in a bow-quartering (120 deg) long-crested JONSWAP sea,
Hs 3 m Tp 10 s, 300 s per realisation (dt 0.2 s, 20 s ramp), each grid with the
component count of its own rule (``spectra.choose_grid``; neither record repeats within
the run), 40 realisations each (realisations 0-39 through the ensemble runner, 2 workers), the
same vertex quadrature for both.  The per-realisation roll variance after 60 s is
averaged; the two means must agree within the 95 % interval of their difference,
1.96 sqrt(se_1^2 + se_2^2) (a two-sample z test at 5 %, deterministic with these seeds).
A grid that lost or misplaced energy near the roll response (or repeated its record,
which shrinks the realisation-to-realisation spread) would fail.
Measured, 40 each: equal-wavenumber 1.840 deg rms roll, variance 1.031e-3 +- 0.14e-3 rad^2
(standard error), random-perturbed 1.862 deg, 1.057e-3 +- 0.11e-3: 0.15 combined standard
errors apart.  (With 16 each the equal-wavenumber mean was 7.2e-4 +- 0.8e-4, 1.6 standard
errors below: the per-realisation roll variance is heavy-tailed, so fewer are not enough.)
Run: ``pytest -m slow tests/seasim/ensemble/test_grid_ensemble.py -s`` (7 minutes on the
loaded 2-core machine); ``SEASIM_GRID_ENSEMBLE_N=16`` for a quicker, weaker check.
"""

import math
import os
import textwrap
import time
import warnings

import h5py
import numpy as np
import pytest

CASE = """
title = "grid ensemble check: KCS 1k, JONSWAP Hs 3 m Tp 10 s, 120 deg, 5 kn"
[ship]
hull = "kcs"
resolution = "1k"
loading = "design"
[sea]
kind = "irregular"
seed = 0
ramp_s = 20.0
frequency_grid = "{grid}"
[[sea.system]]
spectrum = "jonswap"
hs_m = 3.0
tp_s = 10.0
[run]
speed_kn = 5.0
heading_deg = 120.0
duration_s = 300.0
dt_s = 0.2
dofs = ["heave", "roll", "pitch"]
[forces.hydrostatics_froude_krylov]
quadrature = "vertices"
"""
N = int(os.environ.get("SEASIM_GRID_ENSEMBLE_N", "40"))  # realisations per grid (more: a sharper test)


def _roll_variances(path):
    out = []
    with h5py.File(path, "r") as f:
        for name in sorted(f["realisations"], key=int):
            g = f["realisations"][name]
            t, roll = g["time"][:], g["roll"][:]
            out.append(float(np.var(roll[t >= 60.0])))
    return np.array(out)


@pytest.mark.slow
def test_equal_wavenumber_roll_variance_matches_random_perturbed(tmp_path):
    from seasim.ensemble import run_ensemble
    from seasim.scenario import load_scenario
    from seasim.scenario.build import grid_choice_of

    stats = {}
    for grid in ("equal-wavenumber", "random-perturbed"):
        path = tmp_path / f"{grid}.toml"
        path.write_text(textwrap.dedent(CASE.format(grid=grid)))
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            scenario = load_scenario(path)
        choice = grid_choice_of(scenario)
        assert choice.grid == grid and choice.repeat.encounter_s >= 300.0
        t0 = time.perf_counter()
        rep = run_ensemble(scenario, n_realisations=N, output=tmp_path / f"{grid}.h5", workers=2, progress=False)
        assert not rep.failed
        v = _roll_variances(tmp_path / f"{grid}.h5")
        stats[grid] = (v.mean(), v.std(ddof=1) / math.sqrt(v.size))
        print(f"{grid}: {choice.n_components} components, roll variance {math.degrees(math.sqrt(v.mean())):.3f} deg "
              f"rms, mean {v.mean():.4g} +- {stats[grid][1]:.2g} rad^2 (se), {time.perf_counter() - t0:.0f} s")
    (m1, s1), (m2, s2) = stats.values()
    assert m1 > 0 and m2 > 0
    assert abs(m1 - m2) <= 1.96 * math.hypot(s1, s2), stats
