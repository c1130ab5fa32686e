"""Shared coarse BEM solutions for the radiation tests (computed once per session).

A truncated vertical cylinder (R = 5 m, draft 10 m, 24 x 8 wall panels: about 300
wetted panels + lid) over 30 frequencies, and a box barge (20 x 8 m, draft 4 m, 1 m panels) at four
frequencies and 24 headings round the compass for the Haskind check. Coarse on purpose:
the tests state tolerances that cover the discretisation error of these meshes.
"""

from __future__ import annotations

import warnings

import numpy as np
import pytest

from hulls.generators import box_barge, vertical_cylinder
from seasim.radiation.bem import MeanPose, solve_bem
from seasim.radiation.database import compute_database

RHO = 1025.0
G = 9.80665
CYL_R, CYL_T = 5.0, 10.0


@pytest.fixture(scope="session")
def cylinder_db():
    mesh = vertical_cylinder(CYL_R, 2 * CYL_T, n_theta=24, n_z=8, name="cylinder")
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")   # the top frequencies are beyond the panel resolution, on purpose
        return compute_database(mesh, MeanPose(heave=-CYL_T), (0.0, 0.0, 0.5 * CYL_T),
                                omegas=np.linspace(0.1, 3.0, 30), headings=np.radians([0.0, 90.0, 180.0]),
                                rho=RHO, g=G, progress=False, key="test-cylinder", fit="era")


@pytest.fixture(scope="session")
def box_haskind():
    mesh = box_barge(20.0, 8.0, 8.0, n_length=16, n_beam=8, n_depth=8, name="box")   # 1.25 x 1 x 1 m panels
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        return solve_bem(mesh, MeanPose(heave=-4.0), (0.0, 0.0, 3.0),
                         omegas=np.array([0.6, 0.9, 1.2, 1.5]),
                         headings=np.arange(24) * (2 * np.pi / 24), rho=RHO, g=G, progress=False)
