"""CSF-Π surface tension of Hu & Adams 2006 (thesis eqs. 2.7.14–2.7.18, spec seed-sph §1.5).

For a fluid particle a of phase α next to phase β, the colour normal (HA gradient form, eq. 2.7.15)
  n_a = Θ_a Σ_{b ∈ β} ∇_a W_ab / Θ_b²
points from α into β and vanishes farther than κh from β (wall particles count with the share of
β in their extrapolated colour, sph/boundaries.py, so a wall does not bend the normals); with
δ_a = |n_a| and ñ = n/|n| the trace-free capillary pressure tensor is
  Π_a = −σ (I/D − ñ ⊗ ñ) δ_a        (D = 2),
and the momentum equation adds −(1/m_a) Σ_b (Π_a/Θ_a² + Π_b/Θ_b²) ∇_a W_ab (sph/momentum.py):
F = −∇·Π, momentum-conserving, no curvature needed.

Wetting (three-phase form, spec §4 items 8–9): the wall is a phase s; with θ measured through
``fluid`` (w) and σ^{sw} = 0, Young's cos θ = (σ^{sn} − σ^{sw})/σ^{nw} gives σ^{sn} = σ cos θ per
wall particle (``wall_sigma``, from its wall's contact angle). A second-fluid particle adds
Π^{ns} from its normal towards the wall particles, and a wall particle carries
Π_g = Π^{sn}_g from its normal towards the second fluid; fluid–wall pairs carry none
(σ^{sw} = 0). Without a contact angle (θ = 90°) walls carry Π = 0.
"""

import taichi as ti

from ..geometry import FLUID


def make_capillary_tensor(state, grid, F, sigma: float, wetting: bool, real):
    """``update(i)``: colour normal and Π of particle i into state.normal / state.tension."""
    kind, phase, vol, theta = state.kind, state.phase, state.vol, state.theta
    normal, tension, wall_colour = state.normal, state.tension, state.wall_colour
    wall_sigma = state.wall_sigma if wetting else None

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
        if kind[j] == FLUID:
            other = phase[j] != phase[i]
            if ti.static(wetting):  # a wall particle i looks at the second fluid only
                other = ti.select(kind[i] == FLUID, phase[j] != phase[i], phase[j] == 1)
            if other:
                acc[0] += w * xij[0]
                acc[1] += w * xij[1]
        else:
            if kind[i] == FLUID:  # the interface continued into the wall by its colour
                share = ti.select(phase[i] == 0, wall_colour[j], 1.0 - wall_colour[j])
                acc[0] += share * w * xij[0]
                acc[1] += share * w * xij[1]
            if ti.static(wetting):  # second-fluid particle next to a wall: towards s
                if kind[i] == FLUID and phase[i] == 1:
                    acc[2] += w * xij[0]
                    acc[3] += w * xij[1]
                    acc[4] += wall_sigma[j] * w * r  # σ^{sn} weighted by |∇W/Θ²|
                    acc[5] += w * r

    @ti.func
    def update(i):
        acc = ti.Vector([0.0] * 6, dt=real)
        n = ti.Vector([0.0, 0.0], dt=real)
        pi = ti.Matrix.zero(real, 2, 2)
        if kind[i] == FLUID or ti.static(wetting):
            grid.for_each_neighbour(i, pair, acc)
            n = theta[i] * ti.Vector([acc[0], acc[1]])
            coefficient = ti.cast(sigma, real)
            if ti.static(wetting):
                if kind[i] != FLUID:
                    coefficient = wall_sigma[i]
            pi = tensor(n, coefficient)
            if ti.static(wetting):
                if acc[5] != 0:
                    pi += tensor(theta[i] * ti.Vector([acc[2], acc[3]]), acc[4] / acc[5])
        normal[i] = n
        tension[i] = pi

    return update
