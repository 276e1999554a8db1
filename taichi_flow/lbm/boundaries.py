"""Domain-side boundary conditions for the pull scheme (thesis §3.10, spec seed-lbm §8).

Each side of the box is one of

* ``periodic`` — modular streaming (thesis §3.10.1);
* ``wall`` with ``halfway`` bounce-back — a population that would come from outside is the node's
  own post-collision population in the opposite direction, f_i(x, t+1) = f̂_opp(i)(x, t)
  + 6 w_i ρ0 e_i·u_w for a wall moving with u_w (Ladd 1994; thesis §3.10.3). The wall sits half a
  spacing outside the boundary node;
* ``wall`` with ``fullway`` bounce-back — an extra layer of solid nodes outside the domain stores
  the reversed populations, f̂_i(x_s) = f̂_opp(i)(x_s + e_i) + 6 w_i ρ0 e_i·u_w, and returns them one
  step later (thesis §3.10.2); the wall again sits half-way between fluid and solid node;
* ``velocity`` / ``pressure`` — Zou & He (1997) on the boundary node after streaming, with the
  thesis' typos corrected (spec seed-lbm §8.4). Corner nodes shared with a wall belong to the wall
  (spec A16).

``make_boundaries`` returns Taichi functions specialised at compile time for one scene.
"""


from dataclasses import dataclass

import taichi as ti

from ..config.schema import SIDES
from .lattice import EX, EY, OPP, W


@dataclass(frozen=True)
class SideSpec:
    kind: str  # periodic | wall | velocity | pressure
    velocity: tuple = (0.0, 0.0)  # lattice units (wall speed or imposed velocity)
    density: float = 1.0  # lattice density imposed by a pressure side
    fullway: bool = False  # wall realised by a layer of solid nodes
    block_backflow: bool = False  # pressure side closed to inflow (u_n = 0 while u_n > 0)
    ramped: bool = False  # velocity side whose velocity is scaled by a run-time factor


def wall_term(i: int, velocity: tuple) -> float:
    """Momentum a moving wall gives population i on reflection: 6 w_i e_i·u_w (ρ0 = 1)."""
    return 6.0 * W[i] * (EX[i] * velocity[0] + EY[i] * velocity[1])


def make_boundaries(sides: dict[str, SideSpec], nx_total: int, ny_total: int, real,
                    wall_scale=None, inlet_scale=None):
    """Return ``(is_solid, solid_update, pull_boundary, open_boundary, has_fullway)``.

    ``wall_scale``: None, or a 0-D field multiplying every moving wall's velocity at run time
    (live controls). ``inlet_scale``: a field over SIDES whose entry multiplies the velocity of
    each ``ramped`` velocity side (the soft-start ramp).
    """
    NX, NY = nx_total, ny_total
    per_x, per_y = sides["left"].kind == "periodic", sides["bottom"].kind == "periodic"
    halfway_wall = {s: sides[s].kind == "wall" and not sides[s].fullway for s in SIDES}
    fullway_wall = {s: sides[s].kind == "wall" and sides[s].fullway for s in SIDES}
    has_fullway = any(fullway_wall.values())
    terms = {s: tuple(wall_term(i, sides[s].velocity) for i in range(9)) for s in SIDES}
    live_walls = wall_scale is not None

    @ti.func
    def wall_factor():
        factor = ti.cast(1.0, real)
        if ti.static(live_walls):
            factor = wall_scale[None]
        return factor

    @ti.func
    def is_solid(x, y) -> bool:
        solid = False
        if ti.static(fullway_wall["left"]):
            solid = solid or x == 0
        if ti.static(fullway_wall["right"]):
            solid = solid or x == NX - 1
        if ti.static(fullway_wall["bottom"]):
            solid = solid or y == 0
        if ti.static(fullway_wall["top"]):
            solid = solid or y == NY - 1
        return solid

    @ti.func
    def solid_update(src, dst, x, y):
        """Full-way bounce-back at a solid node: store reversed incoming populations."""
        for i in ti.static(range(9)):
            sx, sy = x + EX[i], y + EY[i]
            val = 0.0
            if 0 <= sx < NX and 0 <= sy < NY:
                val = src[OPP[i], sx, sy]
                # The wall a solid node belongs to: rows (bottom/top) take precedence at corners.
                if ti.static(fullway_wall["bottom"]):
                    if y == 0:
                        val += terms["bottom"][i] * wall_factor()
                if ti.static(fullway_wall["top"]):
                    if y == NY - 1:
                        val += terms["top"][i] * wall_factor()
                if ti.static(fullway_wall["left"]):
                    if x == 0 and 0 < y < NY - 1:
                        val += terms["left"][i] * wall_factor()
                if ti.static(fullway_wall["right"]):
                    if x == NX - 1 and 0 < y < NY - 1:
                        val += terms["right"][i] * wall_factor()
            dst[i, x, y] = val

    @ti.func
    def pull_boundary(src, x, y):
        """Streaming at a boundary node: periodic wrap or half-way bounce-back."""
        f = ti.Vector([0.0] * 9, dt=real)
        for i in ti.static(range(9)):
            sx, sy = x - EX[i], y - EY[i]
            if ti.static(per_x):
                sx = (sx + NX) % NX
            if ti.static(per_y):
                sy = (sy + NY) % NY
            if 0 <= sx < NX and 0 <= sy < NY:
                f[i] = src[i, sx, sy]
            else:
                # Outside the domain across a (half-way) wall, or across an open side where
                # Zou-He overwrites the unknowns afterwards. Rows take precedence at corners.
                term = 0.0
                if sy < 0:
                    term = terms["bottom"][i]
                elif sy >= NY:
                    term = terms["top"][i]
                elif sx < 0:
                    term = terms["left"][i]
                else:
                    term = terms["right"][i]
                f[i] = src[OPP[i], x, y] + term * wall_factor()
        return f

    def make_zou_he(side: str):
        """Zou-He closure of one open side (spec seed-lbm §8.4, written for any side).

        With n the inward normal and t the tangent (x for bottom/top, y for left/right), the
        unknowns are the populations with e·n > 0: f_a = f_opp(a) + (2/3) ρ u_n for the axial one
        and f_d = f_opp(d) − ½ (e_d·t)(f_{+t} − f_{−t}) + (1/6) ρ u_n + ½ (e_d·t) ρ u_t for the
        diagonals. A velocity side knows u and solves ρ = K/(1 − u_n); a pressure side knows ρ
        (u_t = 0) and solves u_n = 1 − K/ρ; K = Σ_{e·n=0} f + 2 Σ_{e·n<0} f. With backflow
        blocked, a node where that u_n > 0 (inflow) is closed instead: u_n = 0, ρ = K.
        """
        spec = sides[side]
        nx_, ny_ = {"left": (1, 0), "right": (-1, 0), "bottom": (0, 1), "top": (0, -1)}[side]
        tx, ty = abs(ny_), abs(nx_)
        en = tuple(EX[i] * nx_ + EY[i] * ny_ for i in range(9))
        et = tuple(EX[i] * tx + EY[i] * ty for i in range(9))
        t_plus, t_minus = et.index(1), et.index(-1)  # axial populations along ±t (en = 0)
        weight = tuple(1.0 if en[i] == 0 else (2.0 if en[i] < 0 else 0.0) for i in range(9))
        u_n = spec.velocity[0] * nx_ + spec.velocity[1] * ny_
        u_t = spec.velocity[0] * tx + spec.velocity[1] * ty
        velocity_side = spec.kind == "velocity"
        ramped, side_index = spec.ramped, SIDES.index(side)

        @ti.func
        def close(f, rho, un, ut):
            shear = 0.5 * (f[t_plus] - f[t_minus])
            for i in ti.static(range(9)):
                if ti.static(en[i] > 0):
                    if ti.static(et[i] == 0):
                        f[i] = f[OPP[i]] + 2.0 / 3.0 * rho * un
                    else:
                        f[i] = f[OPP[i]] - et[i] * shear + rho * un / 6.0 + 0.5 * et[i] * rho * ut
            return f

        @ti.func
        def zou_he(f):
            known = 0.0
            for i in ti.static(range(9)):
                if ti.static(weight[i] != 0.0):
                    known += weight[i] * f[i]
            if ti.static(velocity_side):
                un, ut = ti.cast(u_n, real), ti.cast(u_t, real)
                if ti.static(ramped):
                    un, ut = un * inlet_scale[side_index], ut * inlet_scale[side_index]
                f = close(f, known / (1.0 - un), un, ut)
            else:
                rho, un = spec.density, 1.0 - known / spec.density
                if ti.static(spec.block_backflow):  # inward u_n > 0: inflow
                    if un > 0.0:
                        rho, un = known, 0.0
                f = close(f, rho, un, 0.0)
            return f

        return zou_he

    def on_side_off_walls(side: str):
        """Nodes of an open side that do not also touch a half-way wall (spec A16)."""
        if side in ("left", "right"):
            x_side, lo, hi, n_across = True, "bottom", "top", NY
        else:
            x_side, lo, hi, n_across = False, "left", "right", NX
        edge = {"left": 0, "right": NX - 1, "bottom": 0, "top": NY - 1}[side]
        skip_lo, skip_hi = halfway_wall[lo], halfway_wall[hi]

        @ti.func
        def applies(x, y):
            along, other = x, y
            if ti.static(not x_side):
                along, other = y, x
            return (along == edge and (other > 0 or ti.static(not skip_lo))
                    and (other < n_across - 1 or ti.static(not skip_hi)))

        return applies

    open_sides = tuple(s for s in SIDES if sides[s].kind in ("velocity", "pressure"))
    closures = tuple((on_side_off_walls(s), make_zou_he(s)) for s in open_sides)

    @ti.func
    def open_boundary(f, x, y):
        """Zou-He velocity/pressure closure on the nodes of open sides (post-streaming)."""
        for k in ti.static(range(len(closures))):
            if closures[k][0](x, y):
                f = closures[k][1](f)
        return f

    return is_solid, solid_update, pull_boundary, open_boundary, has_fullway
