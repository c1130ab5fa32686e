"""Fixtures for the hulls tests (owned by the hulls-core tests; library tests may use them)."""

from pathlib import Path

import numpy as np
import pytest

import hulls

#: the hull library's data folder: each hull's original geometry file ships, with its
#: licence note, in ``<name>/source/``
HULL_DATA = Path(hulls.__file__).resolve().parent / "data"


@pytest.fixture
def hull_source():
    """Path to a shipped source geometry file, ``"<hull>/<file>"`` ->
    ``hulls/data/<hull>/source/<file>``. The files are part of the product: a missing one
    fails the test (it is never skipped)."""
    def get(relative: str) -> Path:
        name, _, filename = relative.partition("/")
        p = HULL_DATA / name / "source" / filename
        assert p.is_file(), f"shipped hull source {p} is missing"
        assert (p.parent / "LICENSE-NOTE.md").is_file(), f"{p.parent} ships no LICENSE-NOTE.md"
        return p
    return get


@pytest.fixture
def tetra():
    """Unit right tetrahedron (volume 1/6), outward winding."""
    from hulls import HullMesh

    v = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1.0]])
    f = np.array([[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]])
    return HullMesh(v, f, name="tetra")
