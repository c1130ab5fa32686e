"""Linear radiation and diffraction of a hull at its mean position, from Capytaine.

    pose = MeanPose.from_draft_trim(draft=10.8, trim=0.0, lpp=230.0)
    ds = solve_bem(hull.mesh, pose, cog=(lcg, 0.0, kg), omegas=w, headings=beta)

Frames (physics.md section 1). The hull mesh is in the body frame B (x forward, y to
port, z up; for library hulls the origin is midship, centreline, keel). The mean pose
places B in the mean-position frame E0 (origin on the calm waterline above the B origin,
z up): p_E0 = R_y(pitch) p_B + (0, 0, heave). The wetted surface is the posed hull
clipped at z = 0, with a lid on the inner waterplane against irregular frequencies.

What is computed (Capytaine, deep water, zero forward speed):

- added mass A(omega) and radiation damping B(omega), 6 x 6, and A_inf (Capytaine's
  omega = inf problem), about the **centre of gravity** (the point the equations of
  motion are written about), rotated into **body axes** (A_B = T^T A_E0 T with
  T = diag(R, R)); at even keel the two axis sets coincide;
- the **diffraction** force (scattering only) per heading, body axes;
- the linear Froude-Krylov force, stored as ``froude_krylov_check_only``: never apply it
  (seasim computes Froude-Krylov nonlinearly on the instantaneous hull).

Headings use the project's convention, which is also Capytaine's wave direction: the
direction the waves travel to, relative to the ship's x axis, 0 = following seas,
pi = head seas, pi/2 = waves travelling from starboard to port. Complex amplitudes use
Capytaine's exp(-i omega t) convention, phase referred to the origin of E0
(:data:`~seasim.radiation.variables.PHASE_CONVENTION`).

Forward speed is not in the coefficients (zero-speed Green function); the simulator
maps them with the encounter frequency, which is all this database supports.
"""

from __future__ import annotations

import hashlib
import logging
import math
import time
import warnings
from dataclasses import dataclass

import numpy as np
import xarray as xr

from hulls.clipping import clip_below
from hulls.mesh import HullMesh
from seasim.radiation.variables import DOF_NAMES, PHASE_CONVENTION, VARIABLES

__all__ = ["BEMInputError", "MeanPose", "wetted_surface", "capytaine_body", "solve_bem",
           "added_mass_limit", "mesh_hash",
           "default_omegas", "panel_resolved_omega"]

RHO_SEA = 1025.0   # kg/m^3
G = 9.80665        # m/s^2
_CPT_DOFS = ("Surge", "Sway", "Heave", "Roll", "Pitch", "Yaw")
#: height of the irregular-frequency lid, as a fraction of the draft (see capytaine_body)
LID_DEPTH_OVER_DRAFT = -0.1


class BEMInputError(ValueError):
    """Bad input to the radiation / diffraction solve (names the field and the fix)."""


# ------------------------------------------------------------------ mean position
@dataclass(frozen=True)
class MeanPose:
    """Mean position of the body frame in the mean-position frame E0.

    heave : z of the body-frame origin in E0, m (for a keel origin: minus the draft).
    pitch : rotation about the body y axis, rad, positive bow down.

    The equilibrium solver can hand its (heave, pitch) straight to :func:`solve_bem`.
    """

    heave: float
    pitch: float = 0.0

    def __post_init__(self):
        for name in ("heave", "pitch"):
            v = getattr(self, name)
            if not isinstance(v, (int, float, np.floating)) or not math.isfinite(float(v)):
                raise BEMInputError(f"MeanPose.{name}: got {v!r}; expected a finite number "
                                    f"({'m' if name == 'heave' else 'rad'}).")
        if abs(self.pitch) >= math.pi / 4:
            raise BEMInputError(f"MeanPose.pitch: got {self.pitch!r} rad; expected a small mean "
                                "trim angle (|pitch| < pi/4). Check that trim was given in metres.")

    @classmethod
    def from_draft_trim(cls, draft: float, trim: float = 0.0, lpp: float | None = None) -> "MeanPose":
        """Pose of a keel-origin hull at midship ``draft`` (m) and ``trim`` = T_aft - T_fwd (m,
        positive by the stern) over the perpendiculars ``lpp`` apart (m)."""
        if not (isinstance(draft, (int, float)) and math.isfinite(draft) and draft > 0):
            raise BEMInputError(f"draft: got {draft!r}; expected the midship draft above the keel, "
                                "metres, > 0.")
        if trim and (lpp is None or not lpp > 0):
            raise BEMInputError(f"lpp: got {lpp!r} with trim = {trim!r} m; expected the length "
                                "between perpendiculars (m, > 0) to turn the trim into an angle.")
        if trim and abs(trim) >= lpp:
            raise BEMInputError(f"trim: got {trim!r} m for lpp = {lpp!r} m; expected |trim| < lpp.")
        pitch = -math.asin(trim / lpp) if trim else 0.0   # stern down = bow up = negative pitch
        return cls(heave=-float(draft), pitch=pitch)

    @property
    def rotation(self) -> np.ndarray:
        """R_y(pitch): body axes -> E0 axes (3 x 3)."""
        c, s = math.cos(self.pitch), math.sin(self.pitch)
        return np.array([[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]])

    def to_mean_frame(self, points_body) -> np.ndarray:
        """Points (n, 3) in the body frame -> E0, m."""
        p = np.asarray(points_body, dtype=np.float64)
        return p @ self.rotation.T + np.array([0.0, 0.0, self.heave])


def mesh_hash(mesh: HullMesh) -> str:
    """sha256 of the vertices (float64) and faces (int64) bytes, C order."""
    h = hashlib.sha256()
    h.update(np.ascontiguousarray(mesh.vertices, dtype=np.float64).tobytes())
    h.update(np.ascontiguousarray(mesh.faces, dtype=np.int64).tobytes())
    return h.hexdigest()


def wetted_surface(mesh: HullMesh, pose: MeanPose, *, snap_fraction: float = 0.05) -> HullMesh:
    """The hull surface below the calm waterline at ``pose``, in E0 (m).

    Vertices closer to z = 0 than ``snap_fraction`` x the median edge length are moved
    onto it before clipping, so that the cut leaves no sliver panels (the hull moves by
    at most that much, locally, at the waterline). Zero-area faces are dropped.
    """
    v = pose.to_mean_frame(mesh.vertices)
    f = mesh.faces
    edges = np.linalg.norm(v[f[:, [1, 2, 0]]] - v[f], axis=-1)
    tol = snap_fraction * float(np.median(edges))
    v[:, 2] = np.where(np.abs(v[:, 2]) < tol, 0.0, v[:, 2])
    if v[:, 2].min() >= 0.0:
        raise BEMInputError(f"pose: heave = {pose.heave:g} m leaves the hull '{mesh.label}' out of "
                            "the water; expected the body origin below the waterline (heave = -draft).")
    if v[:, 2].max() <= 0.0:
        raise BEMInputError(f"pose: heave = {pose.heave:g} m sinks the hull '{mesh.label}' (its top "
                            f"is at z = {v[:, 2].max():.3g} m); expected a draft below the deck.")
    wet, _ = clip_below(HullMesh(v, f, name=mesh.name, source=mesh.source), 0.0)
    vv, ff = wet.vertices, wet.faces
    area = 0.5 * np.linalg.norm(np.cross(vv[ff[:, 1]] - vv[ff[:, 0]], vv[ff[:, 2]] - vv[ff[:, 0]]), axis=1)
    keep = area > 1e-12 * max(float(area.max()), 1e-300)
    return HullMesh(vv, ff[keep], name=f"{mesh.name or 'hull'} (wetted)",
                    source=f"{mesh.label} at heave {pose.heave:g} m, pitch {pose.pitch:g} rad, clipped at z = 0")


def panel_resolved_omega(radius_max: float, g: float = G) -> float:
    """Highest deep-water frequency whose wavelength is >= 8 panel radii, rad/s."""
    return math.sqrt(2.0 * math.pi * g / (8.0 * radius_max))


#: the default band starts at this fraction of the roll natural frequency (or lower)
ROLL_BAND_FRACTION = 0.5


def default_omegas(lpp: float, n: int = 30, g: float = G, *, roll_frequency: float | None = None) -> np.ndarray:
    """Default frequency set for a ship of length ``lpp`` (m): ``n`` equally spaced
    frequencies, rad/s, from the lower of wavelength 8 Lpp and ``ROLL_BAND_FRACTION`` x
    the natural roll frequency ``roll_frequency`` (rad/s, when given), up to wavelength
    Lpp/12 (KCS design: 0.086..1.79).

    The low end puts the roll resonance inside the band with room below it, so that
    A44 and B44 at resonance are interpolated, not extrapolated, and covers the low
    encounter frequencies of following and quartering seas down to half the roll
    frequency (parametric roll at 2:1 in following seas has omega_e = 2 omega_n, and the
    slow components of an irregular following sea reach far below it); below wavelength
    8 Lpp the heave and pitch damping have fallen to a small part of their peak. The
    high end takes the damping far enough down its decay for the impulse response K(t),
    while its wavelength (19 m for KCS) stays above 8 median panel radii of a 3k library
    mesh.
    """
    w_lo = math.sqrt(2 * math.pi * g / (8.0 * lpp))
    if roll_frequency is not None:
        w_lo = min(w_lo, ROLL_BAND_FRACTION * float(roll_frequency))
    w_hi = math.sqrt(2 * math.pi * g / (lpp / 12.0))
    return np.linspace(w_lo, w_hi, n)


# ------------------------------------------------------------------ checks
def _check_1d(name: str, values, unit: str, positive: bool) -> np.ndarray:
    a = np.atleast_1d(np.asarray(values, dtype=np.float64))
    if a.ndim != 1 or a.size == 0 or not np.all(np.isfinite(a)):
        raise BEMInputError(f"{name}: got {values!r}; expected a non-empty 1-D list of finite {unit}.")
    if positive and np.any(a <= 0):
        raise BEMInputError(f"{name}: got {a.tolist()}; expected frequencies > 0 {unit} "
                            "(A_inf is computed separately).")
    if np.any(np.diff(a) <= 0):
        raise BEMInputError(f"{name}: got {a.tolist()}; expected strictly increasing values, {unit}. Sort them.")
    return a


def _cog_array(cog) -> np.ndarray:
    c = np.asarray(cog, dtype=np.float64)
    if c.shape != (3,) or not np.all(np.isfinite(c)):
        raise BEMInputError(f"cog: got {cog!r}; expected the centre of gravity (x, y, z) in the body "
                            "frame, metres, e.g. (lcg, 0.0, kg).")
    return c


# ------------------------------------------------------------------ solve
def capytaine_body(mesh: HullMesh, pose: MeanPose, cog, *, lid: bool = True, g: float = G):
    """(Capytaine FloatingBody of the wetted surface with 6 rigid DOFs about the CG in E0,
    highest panel-resolved frequency rad/s, largest panel radius m)."""
    import capytaine as cpt

    cog = _cog_array(cog)
    wet = wetted_surface(mesh, pose)
    cmesh = cpt.Mesh(wet.vertices, wet.faces, name=wet.name)
    # Lid at z = -0.1 T (LID_DEPTH_OVER_DRAFT). Tried: z = -0.01 T gives a spurious
    # resonance on KCS near 1.40 rad/s (A33 -28 %, B33 -75 %); z = 0 and -0.1 T are smooth
    # there and agree within 1 %; on the test cylinder (irregular frequency 2.17 rad/s)
    # -0.1 T gives the most causal coefficients (Ogilvie A error 2-5 %, against 2-10 % at 0).
    draft = -float(wet.vertices[:, 2].min())
    lid_mesh = cmesh.generate_lid(z=LID_DEPTH_OVER_DRAFT * draft) if lid else None
    if lid_mesh is not None and lid_mesh.nb_faces == 0:
        lid_mesh = None
    cog_e = pose.to_mean_frame(cog[None, :])[0]
    body = cpt.FloatingBody(mesh=cmesh, lid_mesh=lid_mesh,
                            dofs=cpt.rigid_body_dofs(rotation_center=cog_e),
                            center_of_mass=cog_e, name=mesh.name or "hull")
    r_max = float(cmesh.faces_radiuses.max())
    if lid_mesh is not None:
        r_max = max(r_max, float(lid_mesh.faces_radiuses.max()))
    return body, panel_resolved_omega(r_max, g), r_max


def added_mass_limit(mesh: HullMesh, pose: MeanPose, cog, which: str, *, rho: float = RHO_SEA,
                     g: float = G, lid: bool = True) -> np.ndarray:
    """Added mass at zero (``which='zero'``: rigid-wall free surface) or infinite
    (``'inf'``: phi = 0 on the free surface) frequency, 6 x 6 about the CG, body axes."""
    import capytaine as cpt

    omega = {"zero": 0.0, "inf": np.inf}.get(which)
    if omega is None:
        raise BEMInputError(f"which: got {which!r}; expected 'zero' or 'inf'.")
    body, _, _ = capytaine_body(mesh, pose, cog, lid=lid, g=g)
    solver = cpt.BEMSolver()
    A = np.zeros((6, 6))
    for j, d in enumerate(_CPT_DOFS):
        pb = cpt.RadiationProblem(body=body, omega=omega, radiating_dof=d, rho=float(rho), g=float(g))
        res = solver.solve(pb, keep_details=False, _check_wavelength=False)
        A[:, j] = [res.added_mass[k] for k in _CPT_DOFS]
    T = np.zeros((6, 6)); T[:3, :3] = T[3:, 3:] = pose.rotation
    return T.T @ A @ T


def solve_bem(mesh: HullMesh, pose: MeanPose, cog, *, omegas, headings, rho: float = RHO_SEA,
              g: float = G, lid: bool = True, progress: bool = True,
              progress_desc: str = "BEM problems") -> xr.Dataset:
    """A(omega), B(omega), A_inf, diffraction force (and the check-only linear Froude-Krylov
    force) of ``mesh`` at ``pose``, about the CG ``cog`` (body frame, m), body axes.

    omegas : rad/s, > 0, increasing. headings : rad (0 following, pi head seas), increasing.
    Returns an ``xarray.Dataset`` with dims (omega, heading, influenced_dof, radiating_dof),
    ``long_name``/``units`` from :data:`~seasim.radiation.variables.VARIABLES` and the
    provenance in ``attrs``. Problems run sequentially (Capytaine's Green function and
    BLAS use the cores through OpenMP/BLAS threads); a failed problem raises.
    """
    import capytaine as cpt
    from tqdm.auto import tqdm

    omegas = _check_1d("omegas", omegas, "rad/s", positive=True)
    headings = _check_1d("headings", headings, "rad", positive=False)
    cog = _cog_array(cog)
    for name, v in (("rho", rho), ("g", g)):
        if not (isinstance(v, (int, float)) and math.isfinite(v) and v > 0):
            raise BEMInputError(f"{name}: got {v!r}; expected a positive number "
                                f"({'kg/m^3' if name == 'rho' else 'm/s^2'}).")

    body, w_ok, r_max = capytaine_body(mesh, pose, cog, lid=lid, g=g)
    cmesh, lid_mesh = body.mesh, body.lid_mesh
    if omegas.max() > w_ok:
        warnings.warn(f"omegas: up to {omegas.max():.3g} rad/s, but the largest panel (radius "
                      f"{r_max:.3g} m) resolves waves only up to {w_ok:.3g} rad/s (wavelength >= 8 "
                      "panel radii); the coefficients above it are less accurate. Use a finer mesh "
                      "or a lower top frequency.", stacklevel=2)

    common = dict(body=body, rho=float(rho), g=float(g), water_depth=np.inf)
    problems = []
    for w in omegas:
        problems += [cpt.RadiationProblem(omega=float(w), radiating_dof=d, **common) for d in _CPT_DOFS]
        problems += [cpt.DiffractionProblem(omega=float(w), wave_direction=float(b), **common)
                     for b in headings]
    problems += [cpt.RadiationProblem(omega=np.inf, radiating_dof=d, **common) for d in _CPT_DOFS]

    solver = cpt.BEMSolver()
    nw, nb = omegas.size, headings.size
    A = np.zeros((nw, 6, 6)); B = np.zeros((nw, 6, 6)); A_inf = np.zeros((6, 6))
    X_d = np.zeros((nw, nb, 6), complex); X_fk = np.zeros((nw, nb, 6), complex)
    iw = {float(w): i for i, w in enumerate(omegas)}
    ib = {float(b): i for i, b in enumerate(headings)}
    t0 = time.perf_counter()
    log = logging.getLogger("capytaine")
    level = log.level
    log.setLevel(logging.ERROR)      # its per-problem wavelength notes; we warned once above
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)
        for pb in tqdm(problems, desc=progress_desc, disable=not progress, unit="pb"):
            res = solver.solve(pb, keep_details=False, _check_wavelength=False)
            if isinstance(pb, cpt.RadiationProblem):
                j = _CPT_DOFS.index(pb.radiating_dof)
                am, bd = res.added_mass, res.radiation_damping
                col_a = np.array([am[d] for d in _CPT_DOFS])
                col_b = np.array([bd[d] for d in _CPT_DOFS])
                if float(pb.omega) == np.inf:
                    A_inf[:, j] = col_a
                else:
                    A[iw[float(pb.omega)], :, j] = col_a
                    B[iw[float(pb.omega)], :, j] = col_b
            else:
                i, k = iw[float(pb.omega)], ib[float(pb.wave_direction)]
                X_d[i, k] = [res.forces[d] for d in _CPT_DOFS]
                fk = cpt.bem.airy_waves.froude_krylov_force(pb)
                X_fk[i, k] = [fk[d] for d in _CPT_DOFS]
    elapsed = time.perf_counter() - t0
    log.setLevel(level)
    for name, arr in (("added mass", A), ("damping", B), ("A_inf", A_inf), ("diffraction", X_d)):
        if not np.all(np.isfinite(arr)):
            raise RuntimeError(f"Capytaine returned non-finite {name} for mesh '{mesh.label}': a BEM "
                               "problem failed. Check the mesh (closed, outward normals, below z = 0).")

    # E0 axes -> body axes: A_B = T^T A T, F_B = T^T F with T = diag(R, R)
    T = np.zeros((6, 6)); T[:3, :3] = T[3:, 3:] = pose.rotation
    A = np.einsum("ki,wkl,lj->wij", T, A, T); B = np.einsum("ki,wkl,lj->wij", T, B, T)
    A_inf = T.T @ A_inf @ T
    X_d = X_d @ T; X_fk = X_fk @ T

    import capytaine
    from seasim import __version__ as seasim_version
    dims6 = ("influenced_dof", "radiating_dof")
    ds = xr.Dataset(
        {
            "added_mass": (("omega",) + dims6, A),
            "radiation_damping": (("omega",) + dims6, B),
            "added_mass_inf": (dims6, A_inf),
            "diffraction_force": (("omega", "heading", "influenced_dof"), X_d),
            "froude_krylov_check_only": (("omega", "heading", "influenced_dof"), X_fk),
        },
        coords={"omega": omegas, "heading": headings,
                "influenced_dof": list(DOF_NAMES), "radiating_dof": list(DOF_NAMES)},
    )
    ds.attrs.update({
        "hull": mesh.name or mesh.label,
        "mesh_sha256": mesh_hash(mesh),
        "mesh_source": mesh.source,
        "n_faces_hull_mesh": int(mesh.n_faces),
        "n_panels_wetted": int(cmesh.nb_faces),
        "n_panels_lid": int(lid_mesh.nb_faces) if lid_mesh is not None else 0,
        "pose_heave_m": float(pose.heave), "pose_pitch_rad": float(pose.pitch),
        "draft_m": -float(pose.heave),
        "cog_body_m": cog, "reference_point_body_m": cog,
        "reference_point": "centre of gravity (body frame coordinates reference_point_body_m); body axes",
        "rho_kg_m3": float(rho), "g_m_s2": float(g), "water_depth": "infinite",
        "forward_speed": "zero-speed coefficients; forward speed enters only via the encounter frequency",
        "phase_convention": PHASE_CONVENTION,
        "heading_convention": VARIABLES["heading"][0],
        "omega_resolved_by_panels_rad_s": w_ok, "largest_panel_radius_m": r_max,
        "capytaine_version": capytaine.__version__, "seasim_version": seasim_version,
        "solve_wall_time_s": elapsed,
    })
    return annotate(ds)


def annotate(ds: xr.Dataset) -> xr.Dataset:
    """Set ``long_name`` and ``units`` of every variable and coordinate from the table."""
    for name in list(ds.variables):
        if name in VARIABLES:
            ds[name].attrs.update(long_name=VARIABLES[name][0], units=VARIABLES[name][1])
    return ds
