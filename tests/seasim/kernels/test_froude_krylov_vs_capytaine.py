"""The nonlinear Froude-Krylov kernel's linear limit against Capytaine's Froude-Krylov force.

KCS (library mesh, 1k triangles) held at its design draft, even keel, in a regular wave of
1 cm amplitude: seasim's incident-wave load (hydrostatics + Froude-Krylov on the
instantaneous wetted surface, minus calm water) is linear in the amplitude to O((k a)^2);
its odd part (F(a) - F(-a)) / 2, sampled over one period, gives the complex amplitude per
metre of wave X with Re(X a exp(-i omega t)), Capytaine's convention. Capytaine
integrates the Airy incident-wave pressure over the mean wetted surface
(``FloatingBody.immersed_part``), its moments about G.

Two references, both from ``capytaine.bem.airy_waves``:

* ``froude_krylov_force`` itself: its one-point (panel centroid) rule is off by a few
  per cent on this mesh (pitch at lambda = 0.6 L most), so the bound is that error,
  computed against the Gauss-Legendre 2 integral below, plus the bound of that comparison;
* the same pressure ``airy_waves_pressure`` integrated with Capytaine's Gauss-Legendre 2
  quadrature points of the same panels (our sum is checked to reproduce
  ``froude_krylov_force`` to round-off with the centroid points). Then only the two
  quadratures differ: measured <= 1e-3 of |X| for surge, heave and pitch (falling ~10x on
  the 3k mesh), so the bound is 2e-3; 5e-3 for roll in oblique seas, a small difference
  of large port and starboard terms (measured 1.3e-3).
"""

from __future__ import annotations

import logging
import math

import capytaine as cpt  # a dependency of seasim: a missing one fails, never skips
import numpy as np
import pytest
from capytaine.bem.airy_waves import airy_waves_pressure, froude_krylov_force

from seasim.kernels.hull_force import HydrostaticFroudeKrylov
from seasim.scenario.model import ShipSpec
from seasim.ship import ship_from_spec


RHO, G = 1025.0, 9.80665
DOFS = ("Surge", "Sway", "Heave", "Roll", "Pitch", "Yaw")
AMPLITUDE = 0.01   # m
SAMPLES = 16       # per wave period


@pytest.fixture(scope="module")
def held_kcs():
    logging.getLogger("capytaine").setLevel(logging.WARNING)
    ship = ship_from_spec(ShipSpec(hull="kcs", resolution="1k", loading="design"))
    vertices = np.array(ship.mesh.vertices, dtype=float)
    faces = np.asarray(ship.mesh.faces)
    cog = np.array([ship.lcg, 0.0, ship.kg - ship.draft])      # G in the earth frame, keel at z = -T
    placed = vertices.copy()
    placed[:, 2] -= ship.draft
    body = cpt.FloatingBody(mesh=cpt.Mesh(vertices=placed, faces=faces),
                            dofs=cpt.rigid_body_dofs(rotation_center=cog), center_of_mass=cog).immersed_part()
    return ship, HydrostaticFroudeKrylov(vertices, faces), body, cog


def incident_pressure_load(body, problem, cog, quadrature):
    """(F, M about cog) of Capytaine's incident-wave pressure on the body's panels with the
    mesh's quadrature points ('None': centroids, as froude_krylov_force; 'Gauss-Legendre 2')."""
    mesh = body.mesh.with_quadrature(quadrature)
    points, weights = mesh.quadrature_points
    p = airy_waves_pressure(points.reshape(-1, 3), problem).reshape(weights.shape)
    n = mesh.faces_normals
    force = -np.einsum("fq,fq,fi->i", p, weights, n)
    moment = -np.einsum("fq,fq,fqi->i", p, weights, np.cross(points - cog, n[:, None, :]))
    return np.r_[force, moment]


def seasim_linear_amplitude(ship, hull, cog, omega, k, beta):
    """Complex amplitude per metre of wave of the kernel's odd-in-amplitude load."""
    period = 2 * math.pi / omega
    times = np.arange(SAMPLES) * period / SAMPLES
    pose = (0.0, 0.0, -ship.draft, 0.0, 0.0, 0.0)

    def load(phase, t):
        wave = {"amplitude": np.array([AMPLITUDE]), "omega": np.array([omega]), "k": np.array([k]),
                "cos_dir": np.array([math.cos(beta)]), "sin_dir": np.array([math.sin(beta)]),
                "phase": np.array([phase]), "depth": math.inf, "g": G, "ramp_duration": 0.0}
        r = hull.evaluate(pose, t, wave, reference_point=cog, rho=RHO, g=G)
        return np.r_[r.force, r.moment]

    odd = np.array([(load(0.0, t) - load(math.pi, t)) / 2 for t in times])
    return 2.0 / SAMPLES * (odd * np.exp(1j * omega * times)[:, None]).sum(axis=0) / AMPLITUDE


@pytest.mark.filterwarnings("ignore::seasim.kernels.hull_force.PanelResolutionWarning")
@pytest.mark.parametrize("lam_ratio, heading_deg", [(0.6, 180.0), (1.0, 180.0), (2.0, 180.0), (1.0, 135.0)])
def test_linear_limit_is_capytaines_froude_krylov_force(held_kcs, lam_ratio, heading_deg):
    ship, hull, body, cog = held_kcs
    beta = math.radians(heading_deg)
    k = 2 * math.pi / (lam_ratio * ship.hydrostatics.lpp)
    omega = math.sqrt(G * k)
    problem = cpt.DiffractionProblem(body=body, omega=omega, wave_direction=beta, rho=RHO, g=G)
    fk = froude_krylov_force(problem)
    capytaine_fk = np.array([complex(fk[d]) for d in DOFS])
    # our integration of Capytaine's pressure is Capytaine's own with its centroid rule
    centroid = incident_pressure_load(body, problem, cog, None)
    np.testing.assert_allclose(centroid, capytaine_fk, rtol=0, atol=1e-12 * np.abs(capytaine_fk).max())
    gauss = incident_pressure_load(body, problem, cog, "Gauss-Legendre 2")
    ours = seasim_linear_amplitude(ship, hull, cog, omega, k, beta)
    checked = {0: 2e-3, 2: 2e-3, 4: 2e-3}                       # surge, heave, pitch
    if heading_deg != 180.0:
        checked.update({1: 2e-3, 3: 5e-3, 5: 2e-3})             # sway, roll, yaw in oblique seas
    for dof, tol in checked.items():
        size = abs(gauss[dof])
        assert abs(ours[dof] - gauss[dof]) < tol * size, (DOFS[dof], ours[dof], gauss[dof])
        if dof in (0, 2, 4):
            # against froude_krylov_force itself: its centroid rule's own error on this mesh
            # (computed: froude_krylov_force against Gauss-Legendre 2) plus the bound above
            centroid_error = abs(capytaine_fk[dof] - gauss[dof])
            assert centroid_error < 0.05 * size, (DOFS[dof], centroid_error / size)
            assert abs(ours[dof] - capytaine_fk[dof]) < centroid_error + tol * size, (
                DOFS[dof], ours[dof], capytaine_fk[dof])
