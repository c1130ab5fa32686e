"""Ergodicity and Gaussianity of SIMULATED ensembles (tools/ergodicity_demo.py).

The same statistics (Cochran's homogeneity test on the log-variances of the
realisations, excess kurtosis against its between-realisation standard error) must call
a linear KCS roll ensemble (Hs 1 m, 120 deg, no initial heel) ergodic and Gaussian, and a
parametric-roll ensemble (Hs 8 m, head seas, 2 deg initial heel) non-ergodic and
non-Gaussian. Each realisation is deterministic (seed 7, realisation index i), so the
run is reproducible; the thresholds below are the statistical tests' own levels, not
tuned to the numbers.

Slow: 2 x N_REAL realisations of DURATION_S s of a 1k-mesh 3-DOF simulation (measured 428 s
on two cores).
"""

import importlib.util
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[3]
N_REAL = 8
DURATION_S = 900.0
COMPONENTS = 400
DISCARD_S = 300.0


def _demo():
    spec = importlib.util.spec_from_file_location("ergodicity_demo", REPO / "tools" / "ergodicity_demo.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


@pytest.fixture(scope="module")
def rows(tmp_path_factory):
    demo = _demo()
    out = tmp_path_factory.mktemp("ergodicity_demo")
    res = {}
    for name in ("linear", "parametric"):
        path = demo.run_case(name, out / f"{name}.h5", n_realisations=N_REAL, duration_s=DURATION_S, workers=2,
                             components=COMPONENTS,
                             progress=False)
        ens, stats = demo.case_statistics(path, discard_s=DISCARD_S)
        res[name] = demo.summary_row(name, ens, stats)
    print("\n" + demo.markdown_table(list(res.values())))
    return res


@pytest.mark.slow
def test_linear_roll_ensemble_is_ergodic_and_gaussian(rows):
    r = rows["linear"]
    # Cochran's Q at the 5 % level (the statistics package's default significance)
    assert r["verdict"] == "ergodic", r
    assert r["p_value"] > 0.05, r
    # a linear response to a Gaussian sea is Gaussian: excess kurtosis 0 within 3 standard
    # errors (3 se: a two-sided 0.3 % false alarm for a normal estimator)
    assert abs(r["excess_kurtosis"]) <= 3.0 * r["kurtosis_se"], r


@pytest.mark.slow
def test_parametric_roll_ensemble_is_non_ergodic_and_non_gaussian(rows):
    r = rows["parametric"]
    assert r["verdict"] == "NON-ergodic", r
    assert r["p_value"] < 0.05, r
    # heavy tails from the realisations in which parametric roll grew: kurtosis far
    # (more than 3 se) above the Gaussian 0
    assert r["excess_kurtosis"] > 3.0 * r["kurtosis_se"], r
    # and the verdicts really come from the ensembles' difference: the parametric
    # ensemble's realisation variances spread far more than the linear ones (I^2)
    assert r["i2"] > rows["linear"]["i2"], (r, rows["linear"])
