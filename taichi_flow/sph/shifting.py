"""Multiphase particle shifting of Mokos et al. 2016 (thesis eqs. 2.7.19–2.7.20, spec §1.8 and
§4 item 7, with its corrections).

At x^n, with V = 1/Θ, every fluid particle gets
  ∇C_a = Σ_b V_b ∇_a W_ab   (all particles, walls included: a flat wall gives no gradient),
  D_a = A_s h |u_a| Δt      (A_s = 2; the printed A_s |u| Δt lacks the length h),
  δr_a = −D_a ∇C_a                                   light phase, and heavy particles with no
                                                     light neighbour,
  δr_a = −D_a (∂_s C s + α_n (∂_n C − β_n) n)        heavy particles next to the light phase,
with n the unit normal towards the light phase (from the unlike neighbours), s ⊥ n, α_n = 0.1
and β_n = 0 (both phases start on one lattice). |δr| is capped at 0.1 Δp; the leapfrog adds δr
after the drift. Only fluid particles move; ρ and u are not corrected (ρ is re-summed).
"""

import taichi as ti

from .state import carries_phase


def make_shifting(state, grid, F, setup, coefficient: float, alpha_n: float, real):
    """``displacement(i, dt)``: δr of fluid particle i at the current positions."""
    kind, phase, vol, u = state.kind, state.phase, state.vol, state.u
    h, cap = setup.h, 0.1 * setup.dp
    rho0 = setup.rho0_phase
    light_phase = 0 if len(rho0) == 2 and rho0[0] < rho0[1] else 1  # one phase: none is light
    two_phase = len(rho0) == 2

    @ti.func
    def pair(i, j, xij, r, acc: ti.template()):
        g = vol[j] * F(r) * xij  # V_b ∇_a W_ab
        acc[0] += g[0]
        acc[1] += g[1]
        if ti.static(two_phase):
            if carries_phase(kind[j]) and phase[j] != phase[i]:
                acc[2] += g[0]
                acc[3] += g[1]

    @ti.func
    def displacement(i, dt):
        acc = ti.Vector([0.0] * 4, dt=real)
        grid.for_each_neighbour(i, pair, acc)
        grad = ti.Vector([acc[0], acc[1]])
        towards = ti.Vector([acc[2], acc[3]])
        diffusion = coefficient * h * u[i].norm() * dt
        step = -diffusion * grad
        if ti.static(two_phase):
            tn = towards.norm()
            if phase[i] != light_phase and tn > 0:
                n = towards / tn
                s = ti.Vector([-n[1], n[0]])
                step = -diffusion * (grad.dot(s) * s + alpha_n * grad.dot(n) * n)
        length = step.norm()
        if length > cap:
            step *= cap / length
        return step

    return displacement
