"""Time per Froude-Krylov force evaluation: the peer-comparison case and a component sweep.

Peer case (the size of xdyn's tutorial hull, 4,143 triangles, 20 components): the KCS
library 3k mesh with its longest edges bisected up to ~4,000 triangles (the hull
library's own refinement, ``tools/build_hull_library.split_longest_edges``), at its
design draft, in a sea of 20 components, half long-crested and half spread over 10
directions (JONSWAP Hs 7 m Tp 13 s), with the defaults (Wheeler stretching, the default
quadrature) and both quadratures; the reference figure is xdyn's 7.6 ms per evaluation
on the same size of case (a quarter of its RK4 step), so the target is <= 0.76 ms.

Sweep (``--sweep``): KCS 3k, long-crested JONSWAP, N components on the random-perturbed
(direct sums) and equal-wavenumber (phase recurrence) grids: ns per wet point and
component, against the bound of an AVX2 core (``FMA_PER_SECOND``) for two sweeps of one
complex multiply-add (4 FMA) each: the elevation, then the pressure at the stretched height.

One core; the kernel is called directly (no Python checks per call); median of --repeats
calls at poses stepping along a 10 kn head-sea track.

    PYTHONPATH=. .venv/bin/python tools/bench_peer.py [--repeats 200] [--sweep 300 900 2700]
"""

from __future__ import annotations

import argparse
import math
import os
import sys
import time

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

FMA_PER_SECOND = 2 * 4 * 3.0e9  # AVX2: 2 FMA units x 4 doubles x ~3 GHz


def peer_mesh():
    """KCS 3k refined to ~4,000 triangles by bisecting its longest edges."""
    from build_hull_library import split_longest_edges

    from hulls.library import load_hull

    return split_longest_edges(load_hull("kcs", "3k").mesh, 4000)


def peer_waves():
    """20 components: 10 long-crested from ahead, 10 spread (cos-2s, s = 10) over 10 directions."""
    import spectra

    lc = spectra.realise(spectra.SeaState(systems=[spectra.WaveSystem(spectrum=spectra.Jonswap(hs=5.0, tp=13.0))]),
                         n_components=10, seed=3, grid="random-perturbed")
    sc = spectra.realise(spectra.SeaState(systems=[spectra.WaveSystem(spectrum=spectra.Jonswap(hs=5.0, tp=13.0),
                                                                      spreading=spectra.Cos2s(10.0))]),
                         n_components=10, seed=4, n_directions=10, grid="random-perturbed")
    return spectra.WaveRealisation(**{key: np.concatenate([getattr(lc, key), getattr(sc, key)])
                                      for key in ("amplitude", "omega", "k", "direction", "phase")})


def time_evaluation(hull, waves, draft, quadrature, repeats):
    """(median s per evaluation, wet pressure points) of the kernel at poses along a track."""
    from seasim.kernels.froude_krylov import (VERTICES, hydrostatic_froude_krylov_kernel,
                                              hydrostatic_froude_krylov_vertex_kernel)
    from seasim.kernels.hull_force import HydrostaticFroudeKrylov, quadrature_code
    from seasim.kernels.wave_components import WaveComponents, pressure_model_code

    from seasim.kernels.hull_force import order_vertices_by_height

    vertex = quadrature_code(quadrature) == VERTICES
    if vertex:  # as the simulator's force model does: wave-sum blocks mostly all wet or all dry
        fk = HydrostaticFroudeKrylov(*order_vertices_by_height(hull.vertices, hull.faces))
    else:
        fk = HydrostaticFroudeKrylov.prepare(hull)
    w = WaveComponents.from_dict(waves.component_arrays())
    kernel = hydrostatic_froude_krylov_vertex_kernel if vertex else hydrostatic_froude_krylov_kernel
    extra = fk.vertex_work_arrays() if vertex else ()
    speed = 10 * 1852 / 3600

    def call(t):
        pose = np.array([speed * t, 0.0, -draft + 0.3 * math.sin(0.5 * t), 0.02 * math.sin(0.3 * t),
                         0.01 * math.sin(0.5 * t), math.pi])
        return kernel(fk.vertices, fk.faces, fk.edges, fk.face_edges, pose, t, w.amplitude, w.omega, w.k,
                      w.cos_dir, w.sin_dir, w.phase, w.depth, w.ramp_duration, 1025.0, w.g,
                      pressure_model_code("wheeler_stretching"), np.zeros(3), *fk.work_arrays(), *extra)

    call(0.0)  # compile or load the cache
    times = []
    for i in range(repeats):
        t = 0.025 * i
        t0 = time.perf_counter()
        call(t)
        times.append(time.perf_counter() - t0)
    z = fk.vertices[:, 2] - draft
    wet = z < 0.0
    cut = int(np.sum(wet[fk.edges[:, 0]] != wet[fk.edges[:, 1]]))
    points = int(wet.sum()) + cut if vertex else int(np.sum(wet[fk.edges[:, 0]] | wet[fk.edges[:, 1]])) + cut
    return float(np.median(times)), points


def main() -> int:
    import warnings

    import spectra
    from hulls.library import load_hull
    from seasim.kernels.hull_force import PanelResolutionWarning

    warnings.simplefilter("ignore", PanelResolutionWarning)
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeats", type=int, default=200)
    ap.add_argument("--sweep", type=int, nargs="*", default=None, help="component counts of the sweep")
    args = ap.parse_args()
    from seasim.forces.hydrostatics_froude_krylov import DEFAULT_QUADRATURE, resolved_quadrature

    draft = float(load_hull("kcs", "3k").design_draft)
    mesh = peer_mesh()
    waves = peer_waves()
    print(f"peer case: KCS refined to {mesh.n_faces} triangles, {waves.n_components} components "
          f"(10 long-crested, 10 short-crested), draft {draft:g} m; xdyn 7.6 ms, target <= 0.76 ms")
    default = resolved_quadrature(DEFAULT_QUADRATURE, mesh.n_faces)
    for quad in ("edge_midpoints", "vertices"):
        med, pts = time_evaluation(mesh, waves, draft, quad, args.repeats)
        tag = " (default)" if quad == default else ""
        print(f"  {quad:15s}{tag:10s} {1e3 * med:7.3f} ms per evaluation, {pts} wet points, "
              f"{7.6e-3 / med:5.1f} x faster than xdyn", flush=True)
    if args.sweep is None:
        return 0
    hull = load_hull("kcs", "3k").mesh
    sea = spectra.SeaState(systems=[spectra.WaveSystem(spectrum=spectra.Jonswap(hs=7.0, tp=13.0))])
    print(f"sweep: KCS {hull.n_faces} triangles, long-crested; bound {8 / FMA_PER_SECOND * 1e9:.3f} ns per "
          "point-component (two sweeps of 4 FMA: elevation, then pressure)")
    for n in args.sweep:
        for grid in ("random-perturbed", "equal-wavenumber"):
            w = spectra.realise(sea, n_components=n, seed=1, grid=grid)
            for quad in ("edge_midpoints", "vertices"):
                med, pts = time_evaluation(hull, w, draft, quad, max(10, args.repeats // 10))
                print(f"  {n:5d} {grid:16s} {quad:15s} {1e3 * med:8.3f} ms  {pts:5d} points  "
                      f"{1e9 * med / (pts * n):6.3f} ns/point-component  bound {1e3 * pts * n * 8 / FMA_PER_SECOND:6.3f} ms",
                      flush=True)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
