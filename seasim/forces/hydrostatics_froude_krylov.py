"""Nonlinear hydrostatic + Froude-Krylov load at the true pose, rotated into body axes.

The mesh is shifted so that its origin is the centre of gravity G; the pose handed to
``hydrostatic_froude_krylov_kernel`` is then the state's (x_G, y_G, z_G, phi, theta,
psi), the moment reference is G, and the earth-frame load (F_E, M_E) becomes the body
load (R^T F_E, R^T M_E).  Restoring comes only from here (no linear stiffness matrix):
weight is ``gravity``.  Settings: ``pressure_model`` ("wheeler_stretching" default, or
"vertical_extrapolation"); ``quadrature`` ("edge_midpoints": the pressure evaluated at the
edge midpoints of every wet sub-triangle; "vertices": evaluated at the vertices and the
waterline cut points and taken linear in between, ~2.3x fewer wave sums, see
``seasim.kernels.froude_krylov.hydrostatic_froude_krylov_vertex_kernel``; "auto", the
default: the vertex rule on meshes of >= ``VERTEX_RULE_MIN_FACES`` triangles, see
``resolved_quadrature``).
"""

from __future__ import annotations

import numpy as np
from numba import njit

from seasim.forces.base import ForceContext, ForceModel, ForceSettingError
from seasim.kernels.froude_krylov import (
    VERTICES,
    hydrostatic_froude_krylov_kernel,
    hydrostatic_froude_krylov_vertex_kernel,
    rotation_matrix_zyx,
)
from seasim.kernels.hull_force import (
    HydrostaticFroudeKrylov,
    QuadratureError,
    order_vertices_by_height,
    quadrature_code,
)
from seasim.kernels.wave_components import PressureModelError, pressure_model_code


# "auto": the vertex rule on meshes of at least VERTEX_RULE_MIN_FACES triangles (the 10k
# library meshes), the edge-midpoint rule below that. On the 3k meshes the vertex rule is
# within 0.6 % of the edge-midpoint rule upright in a wave of length L, H = L/40
# (tests/seasim/kernels/test_vertex_rule_library.py), but on the KCS 3k heeled 5 deg in the
# main job's 8 m wave its heave force is 1.3 % and its roll moment 1.1 % off, above the 1 %
# a default may cost; on the 10k mesh 0.5 % and 0.35 %
# (tests/seasim/kernels/test_froude_krylov_vertex_rule.py)
DEFAULT_QUADRATURE = "auto"
VERTEX_RULE_MIN_FACES = 8000


def resolved_quadrature(quadrature: str, n_faces: int) -> str:
    """The quadrature "auto" stands for on a mesh of ``n_faces`` triangles (others as given)."""
    if quadrature != "auto":
        return quadrature
    return "vertices" if n_faces >= VERTEX_RULE_MIN_FACES else "edge_midpoints"


@njit(cache=True)
def kernel(t, state, params, out6, dstate):
    (vertices, faces, edges, face_edges, amplitude, omega, k, cos_dir, sin_dir, phase, depth, ramp,
     rho, g, mode, pose, vertices_earth, zeta_vertices, h, edge_point, points, zeta_points, pressure,
     tri, tri_points, fk_out, R, quadrature, pressure_vertices, edge_cut, cut_points, zeta_cut,
     pressure_cut) = params
    for i in range(6):
        pose[i] = state[i]
    if quadrature == VERTICES:
        hydrostatic_froude_krylov_vertex_kernel(
            vertices, faces, edges, face_edges, pose, t, amplitude, omega, k, cos_dir, sin_dir, phase,
            depth, ramp, rho, g, mode, pose[0:3], vertices_earth, zeta_vertices, h, edge_point, points,
            zeta_points, pressure, tri, tri_points, fk_out, pressure_vertices, edge_cut, cut_points,
            zeta_cut, pressure_cut)
    else:
        hydrostatic_froude_krylov_kernel(vertices, faces, edges, face_edges, pose, t, amplitude, omega,
                                         k, cos_dir, sin_dir, phase, depth, ramp, rho, g, mode,
                                         pose[0:3], vertices_earth, zeta_vertices, h, edge_point,
                                         points, zeta_points, pressure, tri, tri_points, fk_out)
    rotation_matrix_zyx(state[3], state[4], state[5], R)
    for i in range(3):
        out6[i] += R[0, i] * fk_out[0] + R[1, i] * fk_out[1] + R[2, i] * fk_out[2]
        out6[3 + i] += R[0, i] * fk_out[3] + R[1, i] * fk_out[4] + R[2, i] * fk_out[5]


def build(context: ForceContext, settings: dict, state_offset: int) -> ForceModel:
    pressure_model = settings.get("pressure_model", context.pressure_model)
    try:
        mode = pressure_model_code(pressure_model)
    except PressureModelError as exc:
        raise ForceSettingError(f"[forces.hydrostatics_froude_krylov] {exc}") from None
    quadrature = resolved_quadrature(settings.get("quadrature", DEFAULT_QUADRATURE), int(context.faces.shape[0]))
    try:
        quadrature_id = quadrature_code(quadrature)
    except QuadratureError as exc:
        raise ForceSettingError(f"[forces.hydrostatics_froude_krylov] {exc}") from None
    shifted = np.ascontiguousarray(np.asarray(context.vertices, dtype=np.float64) - context.cg_body[None, :])
    faces = context.faces
    if quadrature_id == VERTICES:
        shifted, faces = order_vertices_by_height(shifted, faces)
    hull = HydrostaticFroudeKrylov(shifted, faces)
    w = context.waves
    if w.n_components:
        hull.check_resolution(w)
    (vertices_earth, zeta_vertices, h, edge_point, points, zeta_points, pressure, tri, tri_points,
     fk_out) = hull.work_arrays()
    params = (hull.vertices, hull.faces, hull.edges, hull.face_edges, w.amplitude, w.omega, w.k, w.cos_dir,
              w.sin_dir, w.phase, float(w.depth), float(w.ramp_duration), float(context.rho), float(w.g),
              np.int64(mode), np.zeros(6), vertices_earth, zeta_vertices, h, edge_point, points, zeta_points,
              pressure, tri, tri_points, fk_out, np.zeros((3, 3)), np.int64(quadrature_id))
    params = params + hull.vertex_work_arrays()
    return ForceModel(name="hydrostatics_froude_krylov", kernel=kernel, params=params,
                      settings={"pressure_model": pressure_model, "quadrature": quadrature, "n_faces": int(hull.n_faces),
                                "n_wave_components": int(w.n_components)})
