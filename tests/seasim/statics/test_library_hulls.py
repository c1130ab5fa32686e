"""Hydrostatics of the library's real hulls at their design drafts against published values.

The published volumes are of the real ships (or, for tanker246, WAMIT on the same GDF);
the library meshes are decimated to ~3k triangles, which loses up to ~0.15 % of the volume
here (observed -0.12 % DTC, -0.14 % KCS, -0.08 % S175, +0.003 % tanker246).  Tolerance
0.3 % on the volume and 0.05 m on the published LCB.
"""

import pytest

# the hull library is part of the product: an import failure fails the test, not a skip
import hulls.library as hull_library
from seasim.statics import calm_water_hydrostatics


@pytest.mark.parametrize("name", ["dtc", "kcs", "s175", "tanker246"])
def test_design_draft_volume_and_lcb_match_published(name):
    hull = hull_library.load_hull(name, "3k")
    published = hull.info["published"]
    h = calm_water_hydrostatics(hull.mesh, z_position=-hull.design_draft)
    assert h.volume == pytest.approx(published["volume_m3"], rel=3e-3)
    if "lcb_m" in published:
        assert h.centre_of_buoyancy_body[0] == pytest.approx(published["lcb_m"], abs=0.05)
    assert abs(h.centre_of_buoyancy_body[1]) < 1e-3 * hull.beam  # port-starboard symmetric
