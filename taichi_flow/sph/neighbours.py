"""Uniform cell grid (cells of κh/R) built by counting sort + blocked prefix sum, a neighbour
list built from it once per step, and the one neighbour loop every SPH pass uses.

Cells are numbered row-major (x fastest), so the 2R + 1 cells of one row of the search window
are contiguous in the sorted order: a query scans 2R + 1 contiguous ranges, one per row (plus,
on a periodic x axis, the wrapped cells at either end). R = 2 (cells of κh/2) scans ~100
candidates for ~45 neighbours at h/Δp = 2, against ~144 with R = 1
(benchmarks/sph_throughput.py compares them). Periodic axes use wrapped cell indices and
minimum-image distances. Particles outside the grid are clamped into its edge cells, which keeps
the search exact (only slower) for splashes beyond the box.

The cell scan runs once per step and writes each particle's neighbours (r < κh) into a list of
``max_neighbours`` slots, branch-free (every candidate is stored, the count advances only if it
is near); the density, wall, tension, force and shifting passes then loop over exactly their
neighbours. Testing r < κh inside every pass cost a mispredicted branch per candidate once the
particles leave their start lattice: the same pipe step took 1.5x as long at t = 4 s as at
t = 0 (the density pass 2.4x), measured in one process. A particle with more neighbours than
slots (particles clumped) raises ``most_neighbours`` above the capacity, which the solver's
stability check reports.
"""

import math

import taichi as ti

from .. import backend


class CellGrid:
    """Cell lists over ``lo``..``hi`` for up to ``capacity`` particles at positions ``x``."""

    def __init__(self, x, capacity: int, lo, hi, support: float, periodic=(False, False),
                 cells_per_support: int = 2, max_neighbours: int = 128):
        self.x, self.capacity, self.support = x, capacity, support
        self.max_neighbours = int(max_neighbours)
        if capacity * self.max_neighbours >= 2**31:
            raise ValueError(f"{capacity} particles x {self.max_neighbours} neighbour slots "
                             "exceed the 2^31 entries of one neighbour list")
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
        # the list is per-step scratch, held by the kernels' closures only (checkpoints skip it)
        slots = ti.field(ti.i32, capacity * self.max_neighbours)
        count = ti.field(ti.i32, capacity)
        self.most_neighbours = ti.field(ti.i32, shape=())  # the largest count of the run
        self.sort_cells = self._make_sort()
        self.build_cells = self._make_list(self._make_scan(), slots, count)
        self.for_each_neighbour = self._make_loop(slots, count)

        @ti.kernel
        def build(n: ti.i32):
            self.build_cells(n)

        @ti.kernel
        def sort(n: ti.i32):
            self.sort_cells(n)

        self.build, self.sort = build, sort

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

    def _make_sort(self):
        x, count, start, block_offset = self.x, self.cell_count, self.cell_start, \
            self.block_offset
        pcell, slot, order = self.particle_cell, self.slot, self.order
        ncells, ncx, block, nblocks = self.ncells, self.ncx, self.block, self.nblocks
        cell_coord = self._cell_coord()
        serial = backend.serial_loops()  # one CPU thread: no thread-pool hand-off per loop

        @ti.func
        def sort_cells(n):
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

        return sort_cells

    def _make_scan(self):
        x, start = self.x, self.cell_start
        ncx, ncy = self.ncx, self.ncy
        px, py = self.periodic
        lx, ly = self.length
        R = self.reach
        cell_coord = self._cell_coord()

        @ti.func
        def scan_cells(i, range_fn: ti.template(), acc: ti.template()):
            """range_fn(i, x_row, k0, k1, acc) for every contiguous range order[k0:k1] of cells
            within R cells of particle i; ``x_row`` is x_i moved to the periodic image that faces
            that range (±L once per range of wrapped cells, no rounding per candidate)."""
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
                    range_fn(i, x_row, start[base + first], start[base + last + 1], acc)
                    if ti.static(px):  # cells across the periodic x frontier (empty ranges if none)
                        lo_first = ti.min(ncx + cx - R, ncx)  # the right end, seen at x_i + L_x
                        range_fn(i, x_row + ti.Vector([lx, 0.0]), start[base + lo_first],
                                 start[base + ncx], acc)
                        hi_last = ti.max(cx + R - ncx, -1)  # the left end, seen at x_i − L_x
                        range_fn(i, x_row - ti.Vector([lx, 0.0]), start[base],
                                 start[base + hi_last + 1], acc)

        return scan_cells

    def _make_list(self, scan_cells, slots, count):
        x, order, most = self.x, self.order, self.most_neighbours
        K = self.max_neighbours
        support2 = self.support**2
        sort_cells = self.sort_cells
        serial = backend.serial_loops()

        @ti.func
        def append_near(i, x_row, k0, k1, found: ti.template()):
            """Candidates k0..k1 of one range into i's slots, branch-free: each is stored at
            the next free slot, which advances only if r < κh."""
            base = i * K
            for k in range(k0, k1):
                j = order[k]
                xij = x_row - x[j]
                slots[base + ti.min(found, K - 1)] = j
                found += ti.select(xij.dot(xij) < support2, 1, 0)

        @ti.func
        def build_cells(n):
            """Counting sort by cell, then every particle's neighbour list (j = i included)."""
            sort_cells(n)
            ti.loop_config(serialize=serial)
            for i in range(n):
                found = 0
                scan_cells(i, append_near, found)
                count[i] = ti.min(found, K)
                ti.atomic_max(most[None], found)

        return build_cells

    def _make_loop(self, slots, count):
        x = self.x
        K = self.max_neighbours
        px, py = self.periodic
        lx, ly = self.length
        half_x, half_y = 0.5 * lx, 0.5 * ly

        @ti.func
        def for_each_neighbour(i, pair_fn: ti.template(), acc: ti.template()):
            """Call pair_fn(i, j, x_ij, r_ij, acc) for every j with r_ij < κh (j = i included),
            from the list of the last build_cells. Periodic axes: x_ij is the minimum image
            (exact: the grid holds at least 2R + 1 cells, so L > 2κh)."""
            xi = x[i]
            base = i * K
            for s in range(base, base + count[i]):
                j = slots[s]
                xij = xi - x[j]
                if ti.static(px):
                    xij[0] -= ti.select(xij[0] > half_x, lx, ti.select(xij[0] < -half_x, -lx, 0.0))
                if ti.static(py):
                    xij[1] -= ti.select(xij[1] > half_y, ly, ti.select(xij[1] < -half_y, -ly, 0.0))
                pair_fn(i, j, xij, ti.sqrt(xij.dot(xij)), acc)

        return for_each_neighbour
