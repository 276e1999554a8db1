"""Memory roofline of a lattice run, measured in the run's own process.

An LBM node update is memory-bound. Its least traffic is ``solver.values_per_node`` values
(18 for one D2Q9 set streamed read + write, 38 for the colour-gradient pair plus the colour
field, see the solvers); the ceiling on MLUPS is the copy bandwidth of this machine divided by
that traffic (Williams, Waterman & Patterson 2009, "Roofline", CACM 52(4)). The copy runs over as
many bytes as the solver's populations occupy, in the layout the solver streams, on the same
threads, so the ceiling is that of the memory level the run's populations live in (cache for
small pipes). ``share_of_moved`` compares with what the solver's kernels really move
(``values_moved_per_node``), which separates use of the hardware from the algorithm's headroom.
"""

from __future__ import annotations

import statistics
import time
from pathlib import Path

import numpy as np
import taichi as ti

from .. import backend

COPIES_PER_LAUNCH = 8  # unrolled top-level loops, each its own parallel task


def last_level_cache_bytes() -> int | None:
    """Size of the largest CPU cache the OS reports (sysfs); None on a GPU or where unknown."""
    if backend.info().on_gpu:
        return None
    sizes = []
    for path in Path("/sys/devices/system/cpu/cpu0/cache").glob("index*/size"):
        try:
            text = path.read_text().strip().upper()
            scale = {"K": 2**10, "M": 2**20, "G": 2**30}.get(text[-1:], 1)
            sizes.append(int(text.rstrip("KMG")) * scale)
        except (OSError, ValueError):
            continue
    return max(sizes) if sizes else None


def copy_bandwidth(shape: tuple[int, int, int], repeats: int = 5,
                   min_seconds: float = 0.03) -> float:
    """Median read + write bandwidth (GB/s) of copying one ``shape`` field into another.

    ``shape`` is (planes, x, y) with y the fastest extent, as the solvers store populations.
    Each sample repeats launches until it lasts ``min_seconds``, so that the timer's resolution
    does not set it; every launch still pays its tasks' dispatch, as a solver step does, which
    bounds the figure on lattices of a few thousand nodes.
    """
    planes, nx, ny = shape
    builder = ti.FieldsBuilder()
    src, dst = ti.field(backend.real()), ti.field(backend.real())
    builder.dense(ti.ijk, shape).place(src, dst)
    tree = builder.finalize()

    @ti.kernel
    def copies():
        for _ in ti.static(range(COPIES_PER_LAUNCH // 2)):
            for x, y in ti.ndrange(nx, ny):
                for q in ti.static(range(planes)):
                    dst[q, x, y] = src[q, x, y]
            for x, y in ti.ndrange(nx, ny):
                for q in ti.static(range(planes)):
                    src[q, x, y] = dst[q, x, y]

    def seconds(launches: int) -> float:
        t0 = time.perf_counter()
        for _ in range(launches):
            copies()
        backend.synchronize()
        return time.perf_counter() - t0

    seconds(1)  # compile
    launches = 1
    while (elapsed := seconds(launches)) < min_seconds and launches < 2**16:
        launches *= 2
    nbytes = 2 * planes * nx * ny * np.dtype(backend.numpy_real()).itemsize * COPIES_PER_LAUNCH
    samples = [elapsed] + [seconds(launches) for _ in range(repeats - 1)]
    tree.destroy()
    return statistics.median(nbytes * launches / s / 1e9 for s in samples)


def measure(solver, mlups: float) -> dict:
    """The run's MLUPS against its copy-bandwidth ceiling (summary.json ``roofline``)."""
    planes, nx, ny = solver.population_shape
    sets = solver.population_sets
    itemsize = np.dtype(backend.numpy_real()).itemsize
    bandwidth = copy_bandwidth((planes * sets // 2, nx, ny))
    ceiling = bandwidth * 1e9 / (solver.values_per_node * itemsize) / 1e6
    working_set = sets * planes * nx * ny * itemsize
    llc = last_level_cache_bytes()
    return {
        "mlups": mlups,
        "copy_bandwidth_gb_s": bandwidth,
        "values_per_node": solver.values_per_node,
        "roofline_mlups": ceiling,
        "share": mlups / ceiling,
        "values_moved_per_node": solver.values_moved_per_node,
        "share_of_moved": mlups / ceiling * solver.values_moved_per_node / solver.values_per_node,
        "population_bytes": working_set,
        "last_level_cache_bytes": llc,
        "populations_fit_in_cache": working_set <= llc if llc else None,
    }
