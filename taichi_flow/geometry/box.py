"""The rectangular domain of a case as SPH particles: fluid lattice plus wall layers.

Fluid sites sit at ((i + ½)Δp, (j + ½)Δp) inside the domain (and inside ``fluid_region``); each
wall side adds ``layers`` rows of dummy particles at (k + ½)Δp outside the wall line (Adami
convention, spec seed-sph §4 item 10). Periodic and open sides add none. A velocity (inlet) or
pressure (outlet) side adds ``layers`` columns of buffer particles (kinds INLET / OUTLET, thesis
§4.2) and the walls along it run on over the buffer. Behind a velocity inlet the rows between the
walls (buffers and fluid) are sheared: row j moves along x by ({jG} − ½)Δp with G = (3 − √5)/2,
so that the inlet particles of one column cross x = 0 one row at a time, spread evenly over the
column period Δp/u, not all together (a whole column converting at once made the fluid particle
count in the thesis' check band jump by one column, and the heavy phase's mean inlet velocity
spike by up to 40 %, measured in the two-phase check). A sheared square lattice keeps its number
density (Wendland C2, h = 2Δp: 1.5·10⁻⁶ relative). Corner blocks belong to the left/right walls
(to the bottom/top walls next to a buffer), so a moving lid spans only the fluid's width (a lid
running over the corner blocks drags fluid into the side wall: measured in the cavity at 100²,
particles crossed the right wall at t = 15 s). The wall line is where LBM's half-way bounce-back
puts it, so both methods see the same box. Lattice sites inside a solid box of the case
(``solids``) become no-slip (or free-slip) wall particles, with the normal of the box face
nearest to them (pointing into the box): the box is its own wall layers, so a box should be one
kernel support plus a row thick for no wall particle to see the fluid on both of its sides.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..config.schema import SIDES
from .regions import inside_box

FLUID, NO_SLIP_WALL, SLIP_WALL, INLET, OUTLET = 0, 1, 2, 3, 4
BUFFER_KINDS = {"velocity": INLET, "pressure": OUTLET}
INLET_ROW_SHEAR = (3.0 - 5.0**0.5) / 2.0  # G: row offsets {jG} spread evenly over [0, 1)
_NORMALS = {"left": (-1.0, 0.0), "right": (1.0, 0.0), "bottom": (0.0, -1.0), "top": (0.0, 1.0)}
# normals into a solid box through its left, right, bottom and top face
_BOX_FACE_NORMALS = np.array([(1.0, 0.0), (-1.0, 0.0), (0.0, 1.0), (0.0, -1.0)])


@dataclass(frozen=True)
class ParticleLayout:
    positions: np.ndarray  # (n, 2)
    kind: np.ndarray  # (n,) FLUID / NO_SLIP_WALL / SLIP_WALL / INLET / OUTLET
    wall_velocity: np.ndarray  # (n, 2) prescribed wall velocity (0 for fluid)
    wall_normal: np.ndarray  # (n, 2) outward normal of the owning wall (0 for fluid)
    solid_index: np.ndarray  # (n,) index of the solid box a wall particle is part of, else -1
    # (n, 2) of a solid-box particle: n_e / d, n_e the normal into the box through the nearest
    # face that borders fluid, d the depth of the opposite face; fluid b with x_ab·side < −1
    # lies beyond the box's other side (0 elsewhere: every neighbour visible)
    wall_side: np.ndarray
    bounds: tuple[tuple[float, float], tuple[float, float]]  # box enclosing every particle

    @property
    def n_fluid(self) -> int:
        return int(np.count_nonzero(self.kind == FLUID))


def _faces_bordering_fluid(box, xf, yf, dp, lengths, periodic) -> np.ndarray:
    """(4,) bool, faces left/right/bottom/top of a solid box with a fluid site within Δp
    outside them (across a periodic side too)."""
    (x0, y0), (x1, y1) = box.lower, box.upper

    def gap(a, b, length, wrap):  # a − b, wrapped into [−L/2, L/2) on a periodic axis
        d = a - b
        return (d + 0.5 * length) % length - 0.5 * length if wrap else d

    along_y, along_x = (yf > y0) & (yf < y1), (xf > x0) & (xf < x1)
    beyond = [gap(x0, xf, lengths[0], periodic[0]), gap(xf, x1, lengths[0], periodic[0]),
              gap(y0, yf, lengths[1], periodic[1]), gap(yf, y1, lengths[1], periodic[1])]
    return np.array([bool(((d > 0) & (d < dp) & along).any())
                     for d, along in zip(beyond, (along_y, along_y, along_x, along_x),
                                         strict=True)])


def box_particles(case, dp: float, nx: int, ny: int, layers: int) -> ParticleLayout:
    """Fluid and wall particles of the case's box at spacing ``dp`` (nx × ny lattice sites)."""
    b = case.boundaries
    walls = {side: getattr(b, side).type == "wall" for side in SIDES}
    buffers = {side: getattr(b, side).type in BUFFER_KINDS for side in SIDES}
    ext = {side: layers if walls[side] or buffers[side] else 0 for side in SIDES}
    i = np.arange(-ext["left"], nx + ext["right"])
    j = np.arange(-ext["bottom"], ny + ext["top"])
    ii, jj = (a.ravel() for a in np.meshgrid(i, j, indexing="ij"))
    pos = np.column_stack([(ii + 0.5) * dp, (jj + 0.5) * dp])
    if b.left.type == "velocity" and case.sph is not None and case.sph.inlet_row_shear:
        rows = (jj >= 0) & (jj < ny)
        pos[rows, 0] += ((jj[rows] * INLET_ROW_SHEAR) % 1.0 - 0.5) * dp
    inside = (ii >= 0) & (ii < nx) & (jj >= 0) & (jj < ny)
    owner = np.full(ii.shape, "", dtype=object)
    owner[jj < 0], owner[jj >= ny] = "bottom", "top"
    for side, column in (("left", ii < 0), ("right", ii >= nx)):  # walls own corners
        if walls[side]:
            owner[column] = side
    fluid = inside
    if case.fluid_region is not None:
        (x0, y0), (x1, y1) = case.fluid_region
        fluid = inside & (pos[:, 0] >= x0) & (pos[:, 0] < x1) & (pos[:, 1] >= y0) & \
            (pos[:, 1] < y1)
    keep = fluid | ~inside
    kind = np.where(fluid, FLUID, NO_SLIP_WALL)
    velocity = np.zeros((len(ii), 2))
    for side, column in (("left", ii < 0), ("right", ii >= nx)):
        if buffers[side]:
            sel = column & (jj >= 0) & (jj < ny)
            kind[sel] = BUFFER_KINDS[getattr(b, side).type]
    normal = np.zeros((len(ii), 2))
    for side in SIDES:
        sel = owner == side
        bc = getattr(b, side)
        if bc.slip:
            kind[sel] = SLIP_WALL
        velocity[sel] = bc.velocity or (0.0, 0.0)
        normal[sel] = _NORMALS[side]
    solid_index = np.full(len(ii), -1)
    side = np.zeros((len(ii), 2))
    x, y = pos[:, 0], pos[:, 1]
    carved = []
    for k, box in enumerate(case.solids):
        (x0, y0), (x1, y1) = box.lower, box.upper
        sel = fluid & inside_box(box.lower, box.upper, x, y)
        depth = np.column_stack([x[sel] - x0, x1 - x[sel], y[sel] - y0, y1 - y[sel]])
        kind[sel] = SLIP_WALL if box.slip else NO_SLIP_WALL
        normal[sel], solid_index[sel] = _BOX_FACE_NORMALS[depth.argmin(1)], k
        fluid = fluid & ~sel
        carved.append((box, sel, depth))
    for box, sel, depth in carved:  # once every box is carved: which faces border fluid
        exposed = _faces_bordering_fluid(box, x[fluid], y[fluid], dp, (nx * dp, ny * dp),
                                         (b.left.type == "periodic", b.bottom.type == "periodic"))
        if exposed.any():
            near = np.where(exposed[None, :], depth, np.inf).argmin(1)
            far = depth[np.arange(len(near)), near ^ 1]  # left↔right, bottom↔top
            side[sel] = _BOX_FACE_NORMALS[near] / far[:, None]
    lo = (-ext["left"] * dp, -ext["bottom"] * dp)
    hi = ((nx + ext["right"]) * dp, (ny + ext["top"]) * dp)
    return ParticleLayout(positions=pos[keep], kind=kind[keep].astype(np.int32),
                          wall_velocity=velocity[keep], wall_normal=normal[keep],
                          solid_index=solid_index[keep], wall_side=side[keep],
                          bounds=((lo[0], hi[0]), (lo[1], hi[1])))
