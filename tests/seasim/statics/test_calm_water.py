"""Every library hull floats upright in calm water: its meshes are exactly port-starboard
symmetric, so the transverse centre of buoyancy and the free list vanish to round-off.

The built meshes are a port half mirrored about y = 0 (``tools/build_hull_library.py``);
box and Wigley are generated symmetric. A mesh that is symmetric only approximately
(decimated as a whole) floated the KCS 1k with a 1.1 deg list, as large as the initial
heels of the studies, and broke the symmetry the diffraction mirroring assumes.
Tolerances: y_B below 1e-9 B (round-off of sums over ~10^4 triangles of magnitude B)
and the free heel below 1e-7 rad (the equilibrium solver's step tolerance is 1e-11
relative; 1e-7 rad is 6e-6 deg).
"""

from __future__ import annotations

import numpy as np
import pytest

from hulls.library import RESOLUTIONS, available, load_hull
from seasim.statics import calm_water_hydrostatics
from seasim.statics.equilibrium import static_equilibrium

CASES = [(name, res) for name in available() for res in RESOLUTIONS]
#: hulls whose meshes are built from sources (box and Wigley are generated in code)
BUILT = [(name, res) for name, res in CASES
         if load_hull(name, res).info["build"]["kind"] not in ("box", "wigley")]


def test_built_hulls_are_listed():
    assert {n for n, _ in BUILT} == {"dtc", "kcs", "s175", "supply", "tanker246"}


@pytest.mark.parametrize("name,res", BUILT)
def test_mesh_is_its_own_mirror_image(name, res):
    mesh = load_hull(name, res).mesh
    v = mesh.vertices
    mirror = v * np.array([1.0, -1.0, 1.0])
    key = np.lexsort(v.T[::-1])
    key_m = np.lexsort(mirror.T[::-1])
    assert np.array_equal(v[key], mirror[key_m]), f"{name} {res}: vertices are not mirror pairs"
    # and the faces too: each face's mirror image (reversed winding) is a face
    index_of_mirror = np.empty(len(v), dtype=np.int64)
    index_of_mirror[key] = key_m
    faces = {tuple(np.roll(f, -int(np.argmin(f)))) for f in mesh.faces}
    for f in mesh.faces:
        m = index_of_mirror[f][::-1]
        assert tuple(np.roll(m, -int(np.argmin(m)))) in faces, f"{name} {res}: face {f} has no mirror"


@pytest.mark.parametrize("name,res", CASES)
def test_zero_transverse_centre_of_buoyancy_and_zero_list(name, res):
    hull = load_hull(name, res)
    lc = hull.default_loading
    h = calm_water_hydrostatics(hull.mesh, z_position=-float(lc.draft))
    assert abs(h.centre_of_buoyancy_body[1]) < 1e-9 * hull.beam
    eq = static_equilibrium(hull.mesh, mass=h.displacement_mass,
                            centre_of_gravity_body=[h.centre_of_buoyancy_body[0], 0.0, float(lc.kg)],
                            heel_free=True)
    assert abs(eq.heel) < 1e-7, f"{name} {res}: list {np.degrees(eq.heel):.3g} deg"
