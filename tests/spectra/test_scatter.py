"""IACS Rec. 34 North Atlantic scatter table vs the IMO C1 weights (criteria.md section 8)."""

import math
import tomllib
from pathlib import Path

import numpy as np
import pytest

import spectra
from spectra import north_atlantic_scatter

# criteria.md section 8: W_i for Tz = 3.5 ... 18.5 s (reference data of the test).
IMO_C1_WEIGHTS = [0.000013, 0.001654, 0.020912, 0.092799, 0.199218, 0.248788, 0.208699,
                  0.128984, 0.062446, 0.024790, 0.008367, 0.002473, 0.000658, 0.000158,
                  0.000034, 0.000007]
IMO_C1_LENGTHS = [22.574, 37.316, 55.743, 77.857, 103.655, 133.139, 166.309, 203.164, 243.705,
                  287.931, 335.843, 387.440, 442.723, 501.691, 564.345, 630.684]


def test_total_and_shape():
    table = north_atlantic_scatter()
    assert table.occurrence.shape == (17, 18)
    assert table.total == pytest.approx(100_000.0, abs=1e-6)  # sum of 0.1-resolution entries
    np.testing.assert_allclose(table.hs, np.arange(0.5, 17.0, 1.0))
    np.testing.assert_allclose(table.tz, np.arange(1.5, 19.0, 1.0))
    assert "IACS" in table.provenance


def test_tz_marginals_are_imo_weights():
    table = north_atlantic_scatter()
    marg = table.tz_marginal()
    assert np.all(marg[:2] == 0.0)  # Tz 1.5 and 2.5 s never observed
    np.testing.assert_allclose(marg[2:], IMO_C1_WEIGHTS, atol=5e-7)  # 6 decimals
    # The IMO wave lengths follow from Tz: lambda = g (1.0864 Tz)^2 / (2 pi), with the
    # Circular's g = 9.81 m/s^2 (with 9.80665 they come out 0.034 % short: 22.566 m).
    lam = 9.81 * (1.0864 * table.tz[2:]) ** 2 / (2 * math.pi)
    np.testing.assert_allclose(lam, IMO_C1_LENGTHS, atol=5e-3)


def test_table_is_read_from_the_shipped_file():
    # The table is part of the product: the file ships in the package (package data), with
    # its licence note, and the loader reads that file and nothing else. A missing file fails.
    data = Path(spectra.__file__).resolve().parent / "data"
    shipped = data / "iacs-rec34-north-atlantic.csv"
    assert shipped.is_file(), f"{shipped} is not shipped"
    assert (data / "LICENSE-NOTE.md").is_file(), f"{data} ships no LICENSE-NOTE.md for the IACS table"
    pyproject = tomllib.loads((Path(__file__).parents[2] / "pyproject.toml").read_text(encoding="utf-8"))
    assert "data/*" in pyproject["tool"]["setuptools"]["package-data"]["spectra"]
    # the loader's rows are the file's rows (first data row: Hs 0.5 m)
    rows = [line for line in shipped.read_text(encoding="utf-8").splitlines()
            if line.strip() and not line.startswith("#")][1:]
    first = np.array([float(v) for v in rows[0].split(",")])
    table = north_atlantic_scatter()
    assert len(rows) == table.hs.size
    np.testing.assert_array_equal(table.occurrence[0], first[1:])
    assert table.hs[0] == first[0]
