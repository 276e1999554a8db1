"""CSF-Π surface tension of Hu & Adams 2006 (thesis eqs. 2.7.14–2.7.18, spec seed-sph §1.5).

For a fluid particle a of phase α next to phase β, the colour normal (HA gradient form, eq. 2.7.15)
  n_a = Θ_a Σ_{b ∈ β} ∇_a W_ab / Θ_b²
points from α into β and vanishes farther than κh from β; with δ_a = |n_a| and ñ = n/|n| the
trace-free capillary pressure tensor is
  Π_a = −σ (I/D − ñ ⊗ ñ) δ_a        (D = 2),
and the momentum equation adds −(1/m_a) Σ_b (Π_a/Θ_a² + Π_b/Θ_b²) ∇_a W_ab (sph/momentum.py):
F = −∇·Π, momentum-conserving, no curvature needed. Walls carry Π = 0 (no wetting yet).
"""

import taichi as ti

from ..geometry import FLUID


def make_capillary_tensor(state, grid, F, sigma: float, real):
    """``update(i)``: colour normal and Π of particle i into state.normal / state.tension."""
    kind, phase, vol, theta = state.kind, state.phase, state.vol, state.theta
    normal, tension = state.normal, state.tension

    @ti.func
    def pair(i, j, xij, r, acc: ti.template()):
        if kind[j] == FLUID and phase[j] != phase[i]:
            w = vol[j] * vol[j] * F(r)  # ∇_a W_ab / Θ_b² = F(r) x_ab / Θ_b²
            acc[0] += w * xij[0]
            acc[1] += w * xij[1]

    @ti.func
    def update(i):
        n = ti.Vector([0.0, 0.0], dt=real)
        if kind[i] == FLUID:
            acc = ti.Vector([0.0, 0.0], dt=real)
            grid.for_each_neighbour(i, pair, acc)
            n = theta[i] * acc
        delta = n.norm()
        pi = ti.Matrix.zero(real, 2, 2)
        if delta > 0:
            t = n / delta
            pi = -sigma * delta * (0.5 * ti.Matrix.identity(real, 2) - t.outer_product(t))
        normal[i] = n
        tension[i] = pi

    return update
