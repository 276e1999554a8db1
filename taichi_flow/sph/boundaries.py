"""Fixed ghost/dummy wall particles (thesis §2.5.1, spec seed-sph §1.9 and §4 item 11).

A wall particle g takes from the fluid in its support the zeroth-order Shepard averages
⟨A⟩_g = Σ_f A_f V_f W_gf / Σ_f V_f W_gf (V_f = 1/Θ_f): pressure ⟨p⟩ and number density ⟨Θ⟩
(thesis form), or the Adami 2012 pressure p_g = (Σ_f p_f W_gf + g·Σ_f ρ_f x_gf W_gf) / Σ_f W_gf
with Θ_g from the inverse EOS. Its velocity in the viscous term is 2u_w − ⟨u⟩ (no slip, moving
wall: eq. 2.5.1-2.5.3, 2.5.8-2.5.10) or ⟨u⟩ with the normal part reversed (free slip, 2.5.4-2.5.7).
Without fluid in its support a wall particle keeps p0, Θ_lattice and u_w. With two fluids and
surface tension it also takes the Shepard mean of the fluid's second-fluid fraction (its colour,
the SPH counterpart of LBM's ψ extrapolation into walls, thesis eq. 3.12.27), so that the colour
normals of fluid particles at a wall see the interface continued into it (sph/surface_tension.py).
A particle of a solid box averages only the fluid on its own side of the box (make_box_side).
"""

import taichi as ti

from ..geometry import FLUID, SLIP_WALL
from .state import carries_phase


def make_box_side(state):
    """``visible(i, x_ab)`` for a wall particle a and a fluid neighbour b: False when b lies
    beyond the far side of a's solid box (x_ab·n_e/d < −1, n_e into the box through the nearest
    face that borders fluid, d the depth of the opposite face; geometry.box), so that a plate
    thinner than two kernel supports does not mix the fluids of its two faces; always True for
    wall particles and without solid boxes (compiled away)."""
    side = state.wall_side
    solids = side is not None

    @ti.func
    def visible(i, xij):
        seen = True
        if ti.static(solids):
            seen = xij.dot(side[i]) >= -1.0
        return seen

    return visible


def make_wall_update(state, grid, W, inverse_eos, setup, acceleration, adami: bool, real):
    """The wall-particle update; ``acceleration()`` is the body force (Adami pressure)."""
    u, p, theta, vol, rho, kind = state.u, state.p, state.theta, state.vol, state.rho, state.kind
    wall_u, wall_n = state.wall_u, state.wall_n
    phase, wall_colour, m = state.phase, state.wall_colour, state.m
    colour = wall_colour is not None
    visible = make_box_side(state)
    p0, theta0, mass = setup.p0, setup.theta_lattice, setup.mass

    @ti.func
    def pair(i, j, xij, r, acc: ti.template()):
        seen = visible(i, xij)  # once per pair, for both sums
        if kind[j] == FLUID and seen:
            w = W(r)
            vw = w * vol[j]
            acc[0] += vw
            acc[1] += p[j] * vw
            acc[2] += u[j][0] * vw
            acc[3] += u[j][1] * vw
            acc[4] += w  # Σ Θ_f V_f W = Σ W
            if ti.static(adami):
                acc[5] += p[j] * w
                acc[6] += rho[j] * acceleration().dot(xij) * w
        if ti.static(colour):  # buffer particles carry their phase too
            if carries_phase(kind[j]) and seen:
                vw = W(r) * vol[j]
                acc[7] += ti.cast(phase[j], real) * vw
                acc[8] += vw

    @ti.func
    def update(i):
        acc = ti.Vector([0.0] * 9, dt=real)
        grid.for_each_neighbour(i, pair, acc)
        ug = wall_u[i]
        pg, thg = ti.cast(p0, real), ti.cast(theta0, real)
        if acc[0] > 0:
            mean_u = ti.Vector([acc[2], acc[3]]) / acc[0]
            if kind[i] == SLIP_WALL:
                n = wall_n[i]
                ug = mean_u - 2.0 * mean_u.dot(n) * n
            else:
                ug = 2.0 * wall_u[i] - mean_u
            if ti.static(adami):
                pg = (acc[5] + acc[6]) / acc[4]
                thg = inverse_eos(pg) / mass
            else:
                pg = acc[1] / acc[0]
                thg = acc[4] / acc[0]
        if ti.static(colour):
            wall_colour[i] = ti.select(acc[8] > 0, acc[7] / ti.max(acc[8], 1e-30), 0.0)
        p[i] = pg
        theta[i] = thg
        vol[i] = 1.0 / thg
        rho[i] = thg * m[i]
        u[i] = ug

    return update
