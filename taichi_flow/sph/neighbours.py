"""Uniform cell grid (cells of κh/R) built by counting sort + blocked prefix sum, and the one
neighbour loop every SPH pass uses.

Cells are numbered row-major (x fastest), so the 2R + 1 cells of one row of the search window
are contiguous in the sorted order: a query scans 2R + 1 contiguous ranges, one per row (plus,
on a periodic x axis, the wrapped cells at either end). R = 2 (cells of κh/2) scans ~100
candidates for ~45 neighbours at h/Δp = 2, against ~144 with R = 1
(benchmarks/sph_throughput.py compares them). Periodic axes use wrapped cell indices and
minimum-image distances. Particles outside the grid are clamped into its edge cells, which keeps
the search exact (only slower) for splashes beyond the box.
"""

import math

import taichi as ti

from .. import backend


class CellGrid:
    """Cell lists over ``lo``..``hi`` for up to ``capacity`` particles at positions ``x``."""

    def __init__(self, x, capacity: int, lo, hi, support: float, periodic=(False, False),
                 cells_per_support: int = 2):
        self.x, self.capacity, self.support = x, capacity, support
        self.reach = R = int(cells_per_support)
        cell = support / R
        self.periodic = tuple(bool(p) for p in periodic)
        self.lo = tuple(float(v) for v in lo)
        self.length = tuple(float(b) - float(a) for a, b in zip(lo, hi, strict=True))
        counts = []
        for axis in range(2):
            n = int(math.floor(self.length[axis] / cell)) if self.periodic[axis] else \
                int(math.ceil(self.length[axis] / cell))
            if self.periodic[axis] and n < 2 * R + 1:
                raise ValueError(f"periodic extent {self.length[axis]} holds {n} cells of "
                                 f"{cell:.4g}; need {2 * R + 1}")
            counts.append(max(n, 1))
        self.ncx, self.ncy = counts
        self.cell_size = tuple(self.length[a] / counts[a] if self.periodic[a] else cell
                               for a in range(2))
        self.ncells = self.ncx * self.ncy
        self.block = 256
        self.nblocks = (self.ncells + self.block - 1) // self.block
        self.cell_start = ti.field(ti.i32, self.ncells + 1)
        self.cell_count = ti.field(ti.i32, self.ncells)
        self.block_offset = ti.field(ti.i32, self.nblocks)
        self.particle_cell = ti.field(ti.i32, capacity)
        self.slot = ti.field(ti.i32, capacity)
        self.order = ti.field(ti.i32, capacity)
        self.build_cells = self._make_build()
        self.for_each_neighbour = self._make_loop()

        @ti.kernel
        def build(n: ti.i32):
            self.build_cells(n)

        self.build = build

    # -- cell coordinates -------------------------------------------------------------------
    def _cell_coord(self):
        lo0, lo1 = self.lo
        inv0, inv1 = 1.0 / self.cell_size[0], 1.0 / self.cell_size[1]
        ncx, ncy = self.ncx, self.ncy

        @ti.func
        def cell_coord(p):
            cx = ti.min(ti.max(ti.cast(ti.floor((p[0] - lo0) * inv0), ti.i32), 0), ncx - 1)
            cy = ti.min(ti.max(ti.cast(ti.floor((p[1] - lo1) * inv1), ti.i32), 0), ncy - 1)
            return cx, cy

        return cell_coord

    def _make_build(self):
        x, count, start, block_offset = self.x, self.cell_count, self.cell_start, \
            self.block_offset
        pcell, slot, order = self.particle_cell, self.slot, self.order
        ncells, ncx, block, nblocks = self.ncells, self.ncx, self.block, self.nblocks
        cell_coord = self._cell_coord()
        serial = backend.serial_loops()  # one CPU thread: no thread-pool hand-off per loop

        @ti.func
        def build_cells(n):
            """Counting sort of particles 0..n-1 by cell: cell_start, order (Green 2008)."""
            ti.loop_config(serialize=serial)
            for c in range(ncells):
                count[c] = 0
            ti.loop_config(serialize=serial)
            for i in range(n):
                cx, cy = cell_coord(x[i])
                c = cy * ncx + cx
                pcell[i] = c
                slot[i] = ti.atomic_add(count[c], 1)
            ti.loop_config(serialize=serial)
            for b in range(nblocks):  # exclusive scan inside each block, in parallel
                s = 0
                for c in range(b * block, ti.min((b + 1) * block, ncells)):
                    start[c] = s
                    s += count[c]
                block_offset[b] = s
            ti.loop_config(serialize=True)
            for _ in range(1):  # scan of the block totals (nblocks is small)
                s = 0
                for k in range(nblocks):
                    t = block_offset[k]
                    block_offset[k] = s
                    s += t
                start[ncells] = s
            ti.loop_config(serialize=serial)
            for c in range(ncells):
                start[c] += block_offset[c // block]
            ti.loop_config(serialize=serial)
            for i in range(n):
                order[start[pcell[i]] + slot[i]] = i

        return build_cells

    def _make_loop(self):
        x, start, order = self.x, self.cell_start, self.order
        ncx, ncy = self.ncx, self.ncy
        px, py = self.periodic
        lx, ly = self.length
        R = self.reach
        support2 = self.support**2
        cell_coord = self._cell_coord()

        @ti.func
        def pair_range(i, xi, k0, k1, pair_fn: ti.template(), acc: ti.template()):
            """The candidates k0..k1 of one row of cells; ``xi`` is x_i already moved to the
            periodic image that faces them."""
            for k in range(k0, k1):
                j = order[k]
                xij = xi - x[j]
                r2 = xij.dot(xij)
                if r2 < support2:
                    pair_fn(i, j, xij, ti.sqrt(r2), acc)

        @ti.func
        def for_each_neighbour(i, pair_fn: ti.template(), acc: ti.template()):
            """Call pair_fn(i, j, x_ij, r_ij, acc) for every j with r_ij < κh (j = i included).

            Periodic axes: x_ij is the minimum image, by shifting x_i once per range of wrapped
            cells (±L) rather than rounding x_ij per candidate (ti.round is a libm call here:
            24 % of a periodic-pipe step, measured)."""
            xi = x[i]
            cx, cy = cell_coord(xi)
            for dy in ti.static(range(-R, R + 1)):
                row = cy + dy
                inside = True
                x_row = xi
                if ti.static(py):  # rows across the bottom / top frontier: x_i ± L_y
                    x_row[1] += ti.select(row < 0, ly, ti.select(row >= ncy, -ly, 0.0))
                    row = (row + ncy) % ncy
                else:
                    inside = 0 <= row < ncy
                if inside:
                    base = row * ncx
                    first = ti.max(cx - R, 0)
                    last = ti.min(cx + R, ncx - 1)
                    pair_range(i, x_row, start[base + first], start[base + last + 1], pair_fn,
                               acc)
                    if ti.static(px):  # cells across the periodic x frontier (empty ranges if none)
                        lo_first = ti.min(ncx + cx - R, ncx)  # the right end, seen at x_i + L_x
                        pair_range(i, x_row + ti.Vector([lx, 0.0]), start[base + lo_first],
                                   start[base + ncx], pair_fn, acc)
                        hi_last = ti.max(cx + R - ncx, -1)  # the left end, seen at x_i − L_x
                        pair_range(i, x_row - ti.Vector([lx, 0.0]), start[base],
                                   start[base + hi_last + 1], pair_fn, acc)

        return for_each_neighbour
