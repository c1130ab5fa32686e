"""The hydrodynamic database: compute, write/read HDF5 (WEC-Sim BEMIO names), cache.

    ds = radiation_database("kcs")                  # shipped, cached, or computed and saved
    ds = compute_database(mesh, pose, cog, omegas=w, headings=beta)
    write_database(ds, "kcs.h5"); ds2 = read_database("kcs.h5")   # bit-for-bit round trip

The ``xarray.Dataset`` holds A(omega), B(omega), A_inf, the diffraction force, the
check-only linear Froude-Krylov force, K(t) and the state-space models
(``ss_A``, ``ss_B``, ``ss_C``, ``ss_order``, ``ss_r2_kernel``, ``ss_r2_damping``), with
``units``/``long_name`` from :data:`seasim.radiation.variables.VARIABLES`.

HDF5 layout: BEMIO dataset names and BEMIO's array order as a C/h5py reader sees it
(DOF first, frequency or time last: ``added_mass/all`` is (6, 6, n_omega), excitation
(6, n_heading, n_omega), ``impulse_response_fun/K`` (6, 6, n_t)); each dataset's ``dims``
attribute names its axes. seasim stores everything dimensional, SI (BEMIO's own files
divide A by rho, B by rho omega and X by rho g; a reader of those must multiply back):

    /simulation_parameters/w, T, wave_dir (deg, BEMIO), wave_dir_rad, rho, g, water_depth
    /body1/properties/name, cg, dof, body_number
    /body1/hydro_coeffs/added_mass/all, inf_freq
    /body1/hydro_coeffs/radiation_damping/all
    /body1/hydro_coeffs/radiation_damping/impulse_response_fun/K, t
    /body1/hydro_coeffs/radiation_damping/state_space/A/all, B/all, C/all, D/all, it, r2t, r2b
    /body1/hydro_coeffs/excitation/scattering/re, im           diffraction only
    /body1/hydro_coeffs/excitation/froude-krylov/re, im        CHECK ONLY - never apply

There is deliberately no ``excitation/re|im`` (BEMIO's total = Froude-Krylov +
diffraction): seasim applies diffraction only. Root attributes carry the cache key and
provenance (mesh sha256, draft, pitch, KG, LCG, reference point, rho, g, versions, ...).

Cache: :func:`radiation_database` looks for a file with the same ``cache_key`` in the
shipped folder ``seasim/data/bem/`` and in the user cache (``$SEASIM_CACHE/bem``, else
``~/.cache/seasim/bem``); otherwise it computes and saves atomically (tmp + os.replace).
"""

from __future__ import annotations

import hashlib
import importlib.resources
import json
import os
import tempfile
from pathlib import Path

import h5py
import numpy as np
import xarray as xr

from hulls.mesh import HullMesh
from seasim.radiation.bem import (BEMInputError, G, RHO_SEA, MeanPose, annotate, default_omegas,
                                  mesh_hash, solve_bem)
from seasim.radiation.impulse_response import impulse_response
from seasim.radiation.state_space import RadiationStateSpace, damping_r2, fit_state_space
from seasim.radiation.variables import DOF_NAMES, FK_CHECK_ONLY_NOTE, VARIABLES, bemio_path

__all__ = ["compute_database", "write_database", "read_database", "cache_key", "cache_dirs",
           "shipped_dir", "find_cached", "ship_key_inputs", "cached_ship_database", "radiation_database", "ship_radiation_database", "state_space_of",
           "refit_state_space",
           "DEFAULT_HEADINGS", "DEFAULT_N_OMEGA", "DEFAULT_RESOLUTION", "FORMAT_VERSION"]

FORMAT_VERSION = 1
DEFAULT_RESOLUTION = "3k"
DEFAULT_N_OMEGA = 40
#: headings 0 (following) .. pi (head) every 30 deg: a port-starboard symmetric hull needs no more
DEFAULT_HEADINGS = np.radians(np.arange(0.0, 181.0, 30.0))

#: below this many frequencies the state space is fitted by ERA on K(t), not to A and B
MIN_OMEGA_FREQUENCY_FIT = 8
_HC = "/body1/hydro_coeffs"
_SS = _HC + "/radiation_damping/state_space"


# ------------------------------------------------------------------ compute
def compute_database(mesh: HullMesh, pose: MeanPose, cog, *, omegas, headings, rho: float = RHO_SEA,
                     g: float = G, lid: bool = True, progress: bool = True,
                     key: str | None = None, fit: str = "frequency") -> xr.Dataset:
    """Capytaine coefficients + K(t) + state-space fit, as one annotated Dataset.

    fit: "frequency" (default: the frequency-domain fit to A and B, :func:`refit_state_space`)
    or "era" (the realisation of K(t), R^2 target 0.999)."""
    if fit not in ("frequency", "era"):
        raise BEMInputError(f"fit: got {fit!r}; expected 'frequency' or 'era'.")
    ds = solve_bem(mesh, pose, cog, omegas=omegas, headings=headings, rho=rho, g=g, lid=lid,
                   progress=progress)
    ir = impulse_response(ds.omega.values, ds.radiation_damping.values)
    ds = ds.assign_coords(time=ir.time)
    ds["impulse_response"] = (("time", "influenced_dof", "radiating_dof"), ir.K)
    ds["K_tail_exponent"] = (("influenced_dof", "radiating_dof"), np.asarray(ir.tail_exponent, float))
    ds.attrs.update({"impulse_response_dt_s": ir.notes["dt_s"], "impulse_response_t_max_s": ir.notes["t_max_s"],
                     "impulse_response_tail": f"B_N (omega_N/omega)^p to {ir.tail_factor:g} omega_N "
                                              "(see seasim.radiation.impulse_response)",
                     "lid": int(bool(lid)), "format_version": FORMAT_VERSION})
    if fit == "frequency":   # the fit to A(omega), B(omega) (ERA below MIN_OMEGA_FREQUENCY_FIT)
        refit_state_space(ds)
    else:
        ss = fit_state_space(ir.time, ir.K, r2_target=0.999)
        damping_r2(ss, ds.omega.values, ds.radiation_damping.values)
        _put_state_space(ds, ss)
        ds.attrs.update({"state_space_method": ss.notes, "state_space_dt_fit_s": ss.dt_fit})
    if key is not None:
        ds.attrs["cache_key"] = key
    return annotate(ds)


def refit_state_space(ds: xr.Dataset, *, fit: str = "frequency") -> RadiationStateSpace:
    """(Re)fit the state-space models of ``ds`` from its own A(omega), B(omega), A_inf and
    K(t) and store them in ``ds`` in place; no BEM solve. Returns the models.
    ``fit="frequency"``: the frequency-domain fit (see :mod:`seasim.radiation.state_space`);
    with fewer than ``MIN_OMEGA_FREQUENCY_FIT`` frequencies (too few for a rational fit), or
    with ``fit="era"``, ERA on K(t) (R^2 target 0.999)."""
    if fit not in ("frequency", "era"):
        raise ValueError(f"fit: got {fit!r}; expected 'frequency' or 'era'")
    if fit == "era" or ds.omega.size < MIN_OMEGA_FREQUENCY_FIT:
        ss = fit_state_space(ds.time.values, ds.impulse_response.values, r2_target=0.999)
    else:
        ss = fit_state_space(ds.time.values, ds.impulse_response.values, omega=ds.omega.values,
                             added_mass=ds.added_mass.values, damping=ds.radiation_damping.values,
                             added_mass_inf=ds.added_mass_inf.values)
    damping_r2(ss, ds.omega.values, ds.radiation_damping.values)
    for name in ("ss_A", "ss_B", "ss_C", "ss_order", "ss_r2_kernel", "ss_r2_damping"):
        if name in ds:
            del ds[name]          # the padded state size may change
    _put_state_space(ds, ss)
    ds.attrs.update({"state_space_method": ss.notes, "state_space_dt_fit_s": ss.dt_fit})
    return ss


def _put_state_space(ds: xr.Dataset, ss: RadiationStateSpace) -> None:
    A, B, C, _ = ss.padded()
    d6 = ("influenced_dof", "radiating_dof")
    ds["ss_A"] = (d6 + ("ss_state", "ss_state_"), A)
    ds["ss_B"] = (d6 + ("ss_state", "ss_one"), B)
    ds["ss_C"] = (d6 + ("ss_one", "ss_state"), C)
    ds["ss_order"] = (d6, ss.order.astype(np.int64))
    ds["ss_r2_kernel"] = (d6, ss.r2_kernel)
    ds["ss_r2_damping"] = (d6, ss.r2_damping)
    _put_state_space_attrs(ds)


def state_space_of(ds: xr.Dataset) -> RadiationStateSpace:
    """The :class:`RadiationStateSpace` stored in a database."""
    return RadiationStateSpace.from_padded(ds.ss_A.values, ds.ss_B.values, ds.ss_C.values, ds.ss_order.values,
                                           ds.ss_r2_kernel.values, ds.ss_r2_damping.values,
                                           ds.attrs.get("state_space_dt_fit_s", float("nan")))


# ------------------------------------------------------------------ HDF5
def _attr_value(v):
    if isinstance(v, (list, tuple)):
        return np.asarray(v)
    return v


def write_database(ds: xr.Dataset, path) -> Path:
    """Write ``ds`` to ``path`` (HDF5, BEMIO names) atomically: tmp file, then os.replace."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=path.name + ".", suffix=".tmp", dir=path.parent)
    os.close(fd)
    try:
        with h5py.File(tmp, "w") as f:
            for k, v in ds.attrs.items():
                f.attrs[k] = _attr_value(v)
            sp = f.create_group("simulation_parameters")
            _dset(sp, "w", ds.omega.values, "omega")
            sp.create_dataset("T", data=2.0 * np.pi / ds.omega.values).attrs["units"] = "s"
            wd = sp.create_dataset("wave_dir", data=np.degrees(ds.heading.values))
            wd.attrs.update(units="deg", long_name="wave heading (BEMIO convention: degrees)")
            _dset(sp, "wave_dir_rad", ds.heading.values, "heading")
            sp.create_dataset("rho", data=float(ds.attrs["rho_kg_m3"])).attrs["units"] = "kg/m^3"
            sp.create_dataset("g", data=float(ds.attrs["g_m_s2"])).attrs["units"] = "m/s^2"
            sp.create_dataset("water_depth", data=np.inf).attrs["units"] = "m"
            pr = f.create_group("body1/properties")
            pr.create_dataset("name", data=str(ds.attrs.get("hull", "hull")))
            pr.create_dataset("cg", data=np.asarray(ds.attrs["cog_body_m"], float)).attrs["units"] = "m"
            pr.create_dataset("dof", data=6)
            pr.create_dataset("body_number", data=1)
            pr.create_dataset("dof_names", data=np.array(DOF_NAMES, dtype="S"))
            for name in ("added_mass", "added_mass_inf", "radiation_damping", "impulse_response"):
                da = ds[name].transpose("influenced_dof", "radiating_dof", ...)
                _dset(f, bemio_path(name), da.values, name, dims=da.dims)
            _dset(f, bemio_path("time"), ds.time.values, "time")
            f[bemio_path("impulse_response")].attrs["tail_exponent"] = ds.K_tail_exponent.values
            for name in ("diffraction_force", "froude_krylov_check_only"):
                g = f.create_group(bemio_path(name))
                da = ds[name].transpose("influenced_dof", "heading", "omega")
                g.attrs.update(long_name=VARIABLES[name][0], units=VARIABLES[name][1],
                               dims=", ".join(da.dims))
                g.create_dataset("re", data=da.values.real)
                g.create_dataset("im", data=da.values.imag)
            f[bemio_path("froude_krylov_check_only")].attrs["CHECK_ONLY_NEVER_APPLY"] = FK_CHECK_ONLY_NOTE
            for key, var in (("A/all", "ss_A"), ("B/all", "ss_B"), ("C/all", "ss_C")):
                f.create_dataset(f"{_SS}/{key}", data=ds[var].values)
            f.create_dataset(f"{_SS}/D/all", data=np.zeros((6, 6)))
            f.create_dataset(f"{_SS}/it", data=ds.ss_order.values)
            f.create_dataset(f"{_SS}/r2t", data=ds.ss_r2_kernel.values)
            f.create_dataset(f"{_SS}/r2b", data=ds.ss_r2_damping.values)
        umask = os.umask(0); os.umask(umask)
        os.chmod(tmp, 0o666 & ~umask)          # mkstemp makes it 0600; a database is to be shared
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise
    return path


def _dset(parent, path, data, name, dims=None):
    d = parent.create_dataset(path, data=data)
    d.attrs.update(long_name=VARIABLES[name][0], units=VARIABLES[name][1])
    if dims is not None:
        d.attrs["dims"] = ", ".join(dims)
    return d


def read_database(path) -> xr.Dataset:
    """Load a database written by :func:`write_database` into an annotated Dataset."""
    path = Path(path)
    if not path.is_file():
        raise FileNotFoundError(f"radiation database: no file {path}; build one with `seasim bem HULL -o {path}`.")
    with h5py.File(path, "r") as f:
        attrs = {k: (v.decode() if isinstance(v, bytes) else v) for k, v in f.attrs.items()}
        omega = f["simulation_parameters/w"][()]
        sp = f["simulation_parameters"]
        heading = sp["wave_dir_rad"][()] if "wave_dir_rad" in sp else np.radians(sp["wave_dir"][()])
        get = lambda name: np.moveaxis(f[bemio_path(name)][()], -1, 0)  # noqa: E731  (6,6,n) -> (n,6,6)
        cplx = lambda name: np.transpose(f[bemio_path(name) + "/re"][()] + 1j * f[bemio_path(name) + "/im"][()])  # noqa: E731
        d6 = ("influenced_dof", "radiating_dof")
        ds = xr.Dataset(
            {"added_mass": (("omega",) + d6, get("added_mass")),
             "radiation_damping": (("omega",) + d6, get("radiation_damping")),
             "added_mass_inf": (d6, f[bemio_path("added_mass_inf")][()]),
             "diffraction_force": (("omega", "heading", "influenced_dof"), cplx("diffraction_force")),
             "froude_krylov_check_only": (("omega", "heading", "influenced_dof"), cplx("froude_krylov_check_only")),
             "impulse_response": (("time",) + d6, get("impulse_response")),
             "K_tail_exponent": (d6, f[bemio_path("impulse_response")].attrs["tail_exponent"]),
             "ss_A": (d6 + ("ss_state", "ss_state_"), f[f"{_SS}/A/all"][()]),
             "ss_B": (d6 + ("ss_state", "ss_one"), f[f"{_SS}/B/all"][()]),
             "ss_C": (d6 + ("ss_one", "ss_state"), f[f"{_SS}/C/all"][()]),
             "ss_order": (d6, f[f"{_SS}/it"][()]),
             "ss_r2_kernel": (d6, f[f"{_SS}/r2t"][()]),
             "ss_r2_damping": (d6, f[f"{_SS}/r2b"][()])},
            coords={"omega": omega, "heading": heading, "time": f[bemio_path("time")][()],
                    "influenced_dof": list(DOF_NAMES), "radiating_dof": list(DOF_NAMES)},
            attrs=attrs)
    _put_state_space_attrs(ds)
    return annotate(ds)


def _put_state_space_attrs(ds):
    ds["ss_A"].attrs.update(long_name="state-space A of each K_ij (padded to the largest order)", units="1/s")
    ds["ss_order"].attrs.update(long_name="state-space order of K_ij (0: K_ij treated as zero)", units="1")
    ds["ss_r2_kernel"].attrs.update(long_name="R^2 of the state-space K_ij(t) against K(t)", units="1")
    ds["ss_r2_damping"].attrs.update(long_name="R^2 of the state-space B_ij(omega) against Capytaine's", units="1")


# ------------------------------------------------------------------ cache
def cache_key(mesh_sha256: str, pose: MeanPose, cog, omegas, headings, rho: float, g: float,
              lid: bool = True) -> str:
    """sha256 of the inputs that fix the coefficients (floats as exact hex)."""
    hx = lambda a: [float(x).hex() for x in np.atleast_1d(np.asarray(a, float))]  # noqa: E731
    payload = {"format": FORMAT_VERSION, "mesh": mesh_sha256, "heave": hx(pose.heave), "pitch": hx(pose.pitch),
               "cog": hx(cog), "omegas": hx(omegas), "headings": hx(headings), "rho": hx(rho), "g": hx(g),
               "lid": bool(lid)}
    return hashlib.sha256(json.dumps(payload, sort_keys=True).encode()).hexdigest()


def shipped_dir() -> Path:
    """``seasim/data/bem`` inside the installed package."""
    return Path(str(importlib.resources.files("seasim") / "data" / "bem"))


def cache_dirs() -> list[Path]:
    """Where databases are looked for: the shipped folder, then the user cache."""
    env = os.environ.get("SEASIM_CACHE")
    user = Path(env) / "bem" if env else Path.home() / ".cache" / "seasim" / "bem"
    return [shipped_dir(), user]


def find_cached(key: str, dirs=None) -> Path | None:
    """The first ``*.h5`` in ``dirs`` whose root attribute ``cache_key`` equals ``key``; in a
    folder holding several, one without a forward-speed axis first (a copy of a database with
    Capytaine's forward-speed diffraction added is used where a scenario names its file)."""
    for d in dirs or cache_dirs():
        if not Path(d).is_dir():
            continue
        hits = []
        for p in sorted(Path(d).glob("*.h5")):
            try:
                with h5py.File(p, "r") as f:
                    k = f.attrs.get("cache_key")
                    speed_axis = "simulation_parameters/forward_speed" in f
            except OSError:
                continue
            if (k.decode() if isinstance(k, bytes) else k) == key:
                hits.append((speed_axis, p))
        if hits:
            return min(hits, key=lambda h: h[0])[1]
    return None


def radiation_database(hull_name: str, loading=None, resolution: str = DEFAULT_RESOLUTION, *,
                       omegas=None, n_omega: int = DEFAULT_N_OMEGA, headings=None, rho: float = RHO_SEA,
                       g: float = G, pose: MeanPose | None = None, force: bool = False,
                       output: str | os.PathLike | None = None, progress: bool = True,
                       return_path: bool = False):
    """The radiation database of library hull ``hull_name`` in ``loading`` (a name, a
    :class:`~hulls.library.LoadingCondition`, or None for the first one), reused from the
    shipped folder or the user cache when its key matches, else computed and saved.

    omegas : rad/s (default :func:`~seasim.radiation.bem.default_omegas` of Lpp, ``n_omega``
    and the loading's roll frequency estimate).
    headings : rad (default 0..pi every 30 deg). pose : the mean pose (default the loading's
    draft and trim; the equilibrium solver's pose can be passed here). CG at (LCG, 0, KG),
    LCG defaulting to the LCB at the draft.
    """
    from hulls.library import load_hull
    from hulls.particulars import particulars

    hull = load_hull(hull_name, resolution)
    if loading is None or isinstance(loading, str):
        if not hull.loading:
            raise BEMInputError(f"loading: hull '{hull_name}' has no loading condition; pass a "
                                "LoadingCondition or use compute_database with a pose and CG.")
        name = loading or next(iter(hull.loading))
        if name not in hull.loading:
            raise BEMInputError(f"loading: got {name!r}; hull '{hull_name}' has {', '.join(hull.loading)}.")
        loading = hull.loading[name]
    lpp = hull.lpp or float(np.ptp(hull.mesh.vertices[:, 0]))
    if pose is None:
        pose = MeanPose.from_draft_trim(float(loading.draft), float(loading.trim), lpp)
    lcg = loading.lcg
    if lcg is None:
        lcg = particulars(hull.mesh, draft=float(loading.draft), lpp=hull.lpp).lcb
    cog = np.array([float(lcg), 0.0, float(loading.kg)])
    extra = {"hull": hull_name, "resolution": resolution, "loading": loading.name,
             "kg_m": float(loading.kg), "lcg_m": float(lcg), "trim_m": float(loading.trim)}
    w_roll = None
    if omegas is None:       # the default band starts from the roll frequency estimate
        hp = particulars(hull.mesh, draft=float(loading.draft), lpp=hull.lpp)
        w_roll = _ship_roll_frequency(rho * hp.volume, float(loading.kxx), hp.volume, hp.km_t - float(loading.kg),
                                      rho, g)
    return _cached_or_computed(hull.mesh, hull_name, lpp, pose, cog, extra, omegas=omegas, n_omega=n_omega,
                               headings=headings, rho=rho, g=g, force=force, output=output,
                               progress=progress, return_path=return_path, roll_frequency=w_roll)


def ship_radiation_database(ship, *, omegas=None, n_omega: int = DEFAULT_N_OMEGA, headings=None,
                            g: float = G, pose: MeanPose | None = None, force: bool = False,
                            output=None, progress: bool = True, return_path: bool = False):
    """:func:`radiation_database` for a :class:`seasim.ship.ShipCondition` (its mesh, draft,
    trim, KG, LCG and rho); ``pose`` overrides the draft/trim pose (equilibrium solver)."""
    lpp = ship.hull.lpp or float(np.ptp(ship.mesh.vertices[:, 0]))
    if pose is None:
        pose = MeanPose.from_draft_trim(float(ship.draft), float(ship.trim), lpp)
    cog = np.array([float(ship.lcg), 0.0, float(ship.kg)])
    extra = {"hull": ship.hull.name, "resolution": ship.hull.resolution, "loading": ship.loading_name or "scenario",
             "kg_m": float(ship.kg), "lcg_m": float(ship.lcg), "trim_m": float(ship.trim)}
    w_roll = (None if omegas is not None else
              _ship_roll_frequency(ship.mass, ship.kxx, ship.volume, ship.gm, float(ship.rho), g))
    return _cached_or_computed(ship.mesh, ship.hull.name, lpp, pose, cog, extra, omegas=omegas, n_omega=n_omega,
                               headings=headings, rho=float(ship.rho), g=g, force=force, output=output,
                               progress=progress, return_path=return_path, roll_frequency=w_roll)


def _ship_roll_frequency(mass: float, kxx: float, volume: float, gm: float, rho: float, g: float) -> float | None:
    """The roll frequency estimate (no database) that sets the low end of the default band."""
    if not (gm > 0 and kxx > 0):
        return None
    from seasim.damping.natural_roll import natural_roll

    return natural_roll(dry_inertia=mass * kxx**2, restoring=rho * g * volume * gm).omega


def ship_key_inputs(ship, *, n_omega: int = DEFAULT_N_OMEGA, g: float = G):
    """(mean pose, G, default frequencies) of ``ship``'s database: what its cache key is made
    of besides the mesh, headings, rho and g (the frequencies start below the ship's roll
    frequency estimate, as :func:`ship_radiation_database` computes them)."""
    lpp = ship.hull.lpp or float(np.ptp(ship.mesh.vertices[:, 0]))
    pose = MeanPose.from_draft_trim(float(ship.draft), float(ship.trim), lpp)
    cog = np.array([float(ship.lcg), 0.0, float(ship.kg)])
    omegas = default_omegas(lpp, n_omega, g, roll_frequency=_ship_roll_frequency(
        ship.mass, ship.kxx, ship.volume, ship.gm, float(ship.rho), g))
    return pose, cog, omegas


def cached_ship_database(ship, *, n_omega: int = DEFAULT_N_OMEGA, g: float = G):
    """The radiation database of ``ship`` at the default frequencies and headings if one is
    shipped or in the user cache (same key), else None; never computes one."""
    pose, cog, omegas = ship_key_inputs(ship, n_omega=n_omega, g=g)
    key = cache_key(mesh_hash(ship.mesh), pose, cog, omegas, DEFAULT_HEADINGS, float(ship.rho), g)
    hit = find_cached(key, cache_dirs())
    return None if hit is None else read_database(hit)


def _cached_or_computed(mesh, name, lpp, pose, cog, extra, *, omegas, n_omega, headings, rho, g, force,
                        output, progress, return_path, roll_frequency=None):
    omegas = (default_omegas(lpp, n_omega, g, roll_frequency=roll_frequency) if omegas is None
              else np.asarray(omegas, float))
    headings = DEFAULT_HEADINGS if headings is None else np.asarray(headings, float)
    key = cache_key(mesh_hash(mesh), pose, cog, omegas, headings, rho, g)
    hit = None if force else find_cached(key, ([Path(output).parent] if output else []) + cache_dirs())
    if hit is not None:
        ds = read_database(hit)
        return (ds, hit) if return_path else ds
    mesh.name = mesh.name or name
    ds = compute_database(mesh, pose, cog, omegas=omegas, headings=headings, rho=rho, g=g,
                          progress=progress, key=key)
    ds.attrs.update(extra)
    path = Path(output) if output else (
        cache_dirs()[1] / f"{name}-{extra['resolution']}-{extra['loading']}-{key[:12]}.h5")
    write_database(ds, path)
    return (ds, path) if return_path else ds
