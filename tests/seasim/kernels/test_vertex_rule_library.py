"""The vertex quadrature against the edge-midpoint rule on every library hull.

Every library hull, at its shipped 1k and 3k meshes and its design draft, in a regular
wave of length L (H = L / 40), at 4 crest positions and 3 headings (head, bow-quartering
135 deg, beam): the wave-induced heave force and roll and pitch moments (the load minus the
calm-water load, about the waterline point at midship) by the vertex rule, against the
edge-midpoint rule on the same mesh and against the edge-midpoint rule on the 10k mesh.
Each difference is a fraction of that quantity's largest wave-induced value over the
positions and headings (roll: over the oblique and beam headings; in head seas it is zero
by symmetry).  ``python tests/seasim/kernels/test_vertex_rule_library.py`` prints the table.
"""

import math
import warnings

import numpy as np
import pytest

from hulls.library import available, load_hull
from seasim.kernels.hull_force import HydrostaticFroudeKrylov, PanelResolutionWarning

HEADINGS_DEG = (180.0, 135.0, 90.0)
PHASES = 4
TOLERANCE = 0.01  # vertex rule vs the edge-midpoint rule on the same mesh


def _wave_loads(name, resolution, quadrature):
    import spectra

    h = load_hull(name, resolution)
    draft, lpp = float(h.design_draft), float(h.lpp)
    hull = HydrostaticFroudeKrylov(h.mesh.vertices, h.mesh.faces)
    pose = np.array([0.0, 0.0, -draft, 0.0, 0.0, 0.0])
    ref = (0.0, 0.0, 0.0)  # earth frame: the waterline point at midship
    calm = hull.evaluate(pose, reference_point=ref, quadrature=quadrature)
    out = []
    for heading in HEADINGS_DEG:
        wave = spectra.RegularWave(lpp / 40.0, length=lpp, direction=math.radians(heading)).realisation()
        arrays = wave.component_arrays()
        period = 2 * math.pi / float(wave.omega[0])
        for t in np.arange(PHASES) * period / PHASES:
            with warnings.catch_warnings():
                warnings.simplefilter("ignore", PanelResolutionWarning)
                r = hull.evaluate(pose, t, arrays, reference_point=ref, quadrature=quadrature)
            out.append([r.force[2] - calm.force[2], r.moment[0] - calm.moment[0], r.moment[1] - calm.moment[1]])
    return np.array(out)  # (headings x phases, [Fz, Mx, My])


def _scale(loads):
    oblique = slice(PHASES, None)
    return np.array([np.abs(loads[:, 0]).max(), np.abs(loads[oblique, 1]).max(), np.abs(loads[:, 2]).max()])


def differences(name):
    """{resolution: (vertex vs edge same mesh, vertex vs 10k, edge vs 10k)}: each (Fz, Mx, My)."""
    ref10 = _wave_loads(name, "10k", "edge_midpoints")
    scale = _scale(ref10)
    out = {}
    for res in ("1k", "3k"):
        e = _wave_loads(name, res, "edge_midpoints")
        v = _wave_loads(name, res, "vertices")
        out[res] = tuple(np.abs(a - b).max(axis=0) / scale for a, b in ((v, e), (v, ref10), (e, ref10)))
    return out


@pytest.mark.parametrize("name", available())
def test_default_quadrature_within_one_percent(name):
    """Upright in a wave of length L the vertex rule on the 3k meshes is within 1 % of the
    edge-midpoint rule and, against the 10k mesh, no more than 1 % worse than it; the
    default ("auto") still keeps the edge-midpoint rule on the 1k and 3k meshes (a heeled
    3k hull in a steep wave is over 1 % off: test_froude_krylov_vertex_rule.py) and takes
    the vertex rule on the 10k ones."""
    from seasim.forces.hydrostatics_froude_krylov import DEFAULT_QUADRATURE, resolved_quadrature

    ref10 = _wave_loads(name, "10k", "edge_midpoints")
    scale = _scale(ref10)
    for res in ("1k", "3k", "10k"):
        rule = resolved_quadrature(DEFAULT_QUADRATURE, load_hull(name, res).mesh.n_faces)
        assert rule == ("vertices" if res == "10k" else "edge_midpoints")
    e = _wave_loads(name, "3k", "edge_midpoints")
    v = _wave_loads(name, "3k", "vertices")
    ve = np.abs(v - e).max(axis=0) / scale
    v10 = np.abs(v - ref10).max(axis=0) / scale
    e10 = np.abs(e - ref10).max(axis=0) / scale
    assert np.all(ve <= TOLERANCE), ve
    assert np.all(v10 <= e10 + TOLERANCE), (v10, e10)


if __name__ == "__main__":
    print(f"{'hull':10s} {'mesh':4s} {'vertex vs edge (Fz Mx My) %':>30s} {'vertex vs 10k %':>24s} {'edge vs 10k %':>24s}")
    for n in available():
        for res, rows in differences(n).items():
            print(f"{n:10s} {res:4s} " + "  ".join(" ".join(f"{100 * x:6.2f}" for x in r) for r in rows), flush=True)
