"""CSF-Π surface tension of Hu & Adams 2006 (thesis eqs. 2.7.14–2.7.18, spec seed-sph §1.5).

For a fluid particle a of phase α next to phase β, the colour normal (HA gradient form, eq. 2.7.15)
  n_a = Θ_a Σ_{b ∈ β} ∇_a W_ab / Θ_b²
points from α into β and vanishes farther than κh from β (wall particles count with the share of
β in their extrapolated colour, sph/boundaries.py, so a wall does not bend the normals); with
δ_a = |n_a| and ñ = n/|n| the trace-free capillary pressure tensor is
  Π_a = −σ (I/D − ñ ⊗ ñ) δ_a        (D = 2),
and the momentum equation adds −(1/m_a) Σ_b (Π_a/Θ_a² + Π_b/Θ_b²) ∇_a W_ab (sph/momentum.py):
F = −∇·Π, momentum-conserving, no curvature needed.

Wetting (three-phase form, spec §4 items 8–9): the wall is a phase s. With θ measured through
``fluid`` (w), Young's cos θ = (σ^{sn} − σ^{sw})/σ^{nw}; of the two wall tensions only the
difference matters, and this takes the non-negative pair σ^{sn} = max(σ cos θ, 0),
σ^{sw} = max(−σ cos θ, 0) (``wall_sigma`` = σ cos θ per wall particle, from its wall's angle)
rather than σ^{sw} = 0 with a negative σ^{sn} for θ > 90° (measured at 50²: 120° → 106.5°,
150° → 131.0° with the negative form). A fluid particle next to a wall adds Π^{αs} from its
normal towards the wall particles; a wall particle carries Π^{sn} + Π^{sw} from its normals
towards each fluid. Without a contact angle (θ = 90°) walls carry Π = 0.
"""

import taichi as ti

from .boundaries import make_box_side
from .state import carries_phase


def make_capillary_tensor(state, grid, F, sigma: float, wetting: bool, real):
    """``update(i)``: colour normal and Π of particle i into state.normal / state.tension."""
    kind, phase, vol, theta = state.kind, state.phase, state.vol, state.theta
    normal, tension, wall_colour = state.normal, state.tension, state.wall_colour
    walls = wall_colour is not None  # allocated only when the scene has wall particles
    wall_sigma = state.wall_sigma if wetting else None
    visible = make_box_side(state)

    @ti.func
    def tensor(n, coefficient):
        """−σ (I/2 − ñ ⊗ ñ)|n| (zero for n = 0)."""
        delta = n.norm()
        pi = ti.Matrix.zero(real, 2, 2)
        if delta > 0:
            t = n / delta
            pi = -coefficient * delta * (0.5 * ti.Matrix.identity(real, 2) - t.outer_product(t))
        return pi

    @ti.func
    def pair(i, j, xij, r, acc: ti.template()):
        w = vol[j] * vol[j] * F(r)  # ∇_a W_ab / Θ_b² = F(r) x_ab / Θ_b²
        if carries_phase(kind[j]):
            if carries_phase(kind[i]):
                if phase[j] != phase[i]:
                    acc[0] += w * xij[0]
                    acc[1] += w * xij[1]
            elif ti.static(wetting):  # wall particle i: towards the second fluid / the fluid
                if visible(i, xij):  # of its own side of a solid box
                    k = ti.select(phase[j] == 1, 0, 2)
                    acc[k] += w * xij[0]
                    acc[k + 1] += w * xij[1]
        elif carries_phase(kind[i]):
            if ti.static(walls):  # the interface continued into the wall by its colour
                share = ti.select(phase[i] == 0, wall_colour[j], 1.0 - wall_colour[j])
                acc[0] += share * w * xij[0]
                acc[1] += share * w * xij[1]
            if ti.static(wetting):  # towards s, with σ^{αs} of the wall neighbours
                s_j = wall_sigma[j]
                coefficient = ti.select(phase[i] == 1, ti.max(s_j, 0.0), ti.max(-s_j, 0.0))
                acc[2] += w * xij[0]
                acc[3] += w * xij[1]
                acc[4] += coefficient * w * r  # weighted by |∇W/Θ²|
                acc[5] += w * r

    @ti.func
    def update(i):
        acc = ti.Vector([0.0] * 6, dt=real)
        n = ti.Vector([0.0, 0.0], dt=real)
        pi = ti.Matrix.zero(real, 2, 2)
        if carries_phase(kind[i]) or ti.static(wetting):
            grid.for_each_neighbour(i, pair, acc)
            n = theta[i] * ti.Vector([acc[0], acc[1]])
            second = theta[i] * ti.Vector([acc[2], acc[3]])
            if carries_phase(kind[i]):
                pi = tensor(n, sigma)
                if ti.static(wetting):
                    if acc[5] != 0:
                        pi += tensor(second, acc[4] / acc[5])
            elif ti.static(wetting):  # Π^{sn} + Π^{sw} of a wall particle
                s_i = wall_sigma[i]
                pi = tensor(n, ti.max(s_i, 0.0)) + tensor(second, ti.max(-s_i, 0.0))
        normal[i] = n
        tension[i] = pi

    return update
