"""Momentum (and continuity) pair terms of Hu & Adams 2006 (thesis eq. 4.2.6, spec §1.4).

For a fluid particle a and every neighbour b (fluid or wall), with V = 1/Θ:
  pressure  −(1/m_a)(p_a/Θ_a² + p_b/Θ_b²) ∇_a W_ab
  viscous   +(1/m_a) μ (1/Θ_a² + 1/Θ_b²) (x_ab·∇_a W_ab)/(r² + η²) u_ab   (dynamic μ, spec §4.2)
  artificial viscosity (switch, spec §4 item 12) as the pair pressure
            q_ab = −α ρ̄ c h (u_ab·x_ab)/(r² + 0.01h²) when u_ab·x_ab < 0
  continuity (switch) dρ_a/dt = ρ_a Σ_b V_b u_ab·∇_a W_ab + δ h c Σ_b V_b 2(ρ_b − ρ_a)
            (x_b − x_a)·∇_a W_ab / r²   (δ-SPH diffusion of Molteni & Colagrossi 2009)
With two fluids (spec §1.4): μ of a pair is the harmonic mean 2μ_aμ_b/(μ_a + μ_b) (μ_a for a
wall neighbour, spec §4 item 2), and with σ > 0 the capillary tensor joins the pressure,
−(1/m_a)Σ_b ((p_a I + Π_a)/Θ_a² + (p_b I + Π_b)/Θ_b²)∇_a W_ab (sph/surface_tension.py); the
interface correction (eq. 2.7.21, sign of spec §4 item 5: repulsive) adds
−(ε/m_a)Σ_{b fluid, other phase}(1/Θ_a² + 1/Θ_b²)∇_a W_ab.
With the transport-velocity formulation (Adami, Hu & Adams 2013, sph.transport_velocity) the
pressure of the pair term is p − p0, the background acceleration
  a_b = −(p0/m_a) Σ_b (1/Θ_a² + 1/Θ_b²) ∇_a W_ab
only moves the particles (sph/integrator.py), and the stress A = ρ u⊗(ũ − u) of the offset
between transport and momentum velocity joins in the Hu & Adams form of Adami's ∇·A,
+(1/m_a)Σ_b (A_a/Θ_a² + A_b/Θ_b²)∇_a W_ab (A = 0 for wall particles).
The pair force is antisymmetric, so momentum is conserved to round-off (without the correction,
and with its symmetrised form ½(L_a + L_b)).
"""

import taichi as ti

from ..geometry import FLUID
from .state import carries_phase


def make_viscous_coefficient(state, setup, flags, real):
    """``k(i, j, x_ab, r, ∇_a W_ab)`` = μ_ab (Θ_a⁻² + Θ_b⁻²)(x_ab·∇_a W_ab)/(r² + η²) ≤ 0, the
    weight of u_ab in the viscous pair term (symmetric in a, b: the term is a graph Laplacian
    of u, which sph/viscous_stepping.py integrates on its own)."""
    vol, phase, kind = state.vol, state.phase, state.kind
    mu, h = setup.mu, setup.h
    two_phase = len(setup.mu_phase) == 2
    mu_fluid, mu_second = (setup.mu_phase if two_phase else (mu, mu))
    mu_unlike = 2.0 * mu_fluid * mu_second / (mu_fluid + mu_second)
    eta2 = (flags.eta * h) ** 2

    @ti.func
    def coefficient(i, j, xij, r, grad):
        x_grad = xij.dot(grad) / (r * r + eta2)  # = F r²/(r² + η²)
        mu_ij = ti.cast(mu, real)
        if ti.static(two_phase):  # unlike fluids: their harmonic mean, a constant (7 % faster)
            mu_i = ti.select(phase[i] == 0, mu_fluid, mu_second)
            unlike = carries_phase(kind[j]) and phase[j] != phase[i]
            mu_ij = ti.select(unlike, mu_unlike, mu_i)
        return mu_ij * (vol[i] * vol[i] + vol[j] * vol[j]) * x_grad

    return coefficient


def make_accelerations(state, grid, F, setup, flags, real, viscous: bool = True):
    """``accelerations(i)``; ``viscous=False`` leaves the viscous term to
    sph/viscous_stepping.py (sph.viscous_time_stepping: rkl2)."""
    u, m, vol, rho, p, kind = state.u, state.m, state.vol, state.rho, state.p, state.kind
    L, phase, tension = state.L, state.phase, state.tension
    h, c = setup.h, setup.c
    two_phase = len(setup.mu_phase) == 2
    capillary = tension is not None
    eps_corr = setup.interface_epsilon
    interface_correction = two_phase and eps_corr > 0
    eta2 = (flags.eta * h) ** 2
    av_alpha, delta = flags.artificial_viscosity, flags.density_diffusion
    correction, continuity = flags.kernel_correction, flags.continuity
    av_eps2 = 0.01 * h * h
    transport = flags.transport_velocity
    p_momentum = setup.p0 if transport else 0.0  # taken off p in the pair term, into a_b
    offset = state.transport
    n_sums = 6 if transport else 4  # force, dρ/dt, count (, a_b)
    viscous_coefficient = make_viscous_coefficient(state, setup, flags, real)

    @ti.func
    def pair(i, j, xij, r, acc: ti.template()):
        grad = F(r) * xij
        vi, vj = vol[i], vol[j]
        inv_ti2 = vi * vi
        inv_tj2 = vj * vj
        gp = grad
        if ti.static(correction):
            Lj = ti.Matrix.identity(real, 2)
            if kind[j] == FLUID:
                Lj = L[j]
            gp = 0.5 * (L[i] + Lj) @ grad
        uij = u[i] - u[j]
        pair_p = (p[i] - p_momentum) * inv_ti2 + (p[j] - p_momentum) * inv_tj2
        if ti.static(av_alpha > 0):  # branch-free: only approaching pairs (u_ab·x_ab < 0)
            vr = ti.min(uij.dot(xij), 0.0)
            q = -av_alpha * 0.5 * (rho[i] + rho[j]) * c * h * vr / (r * r + av_eps2)
            pair_p += 0.5 * q * (inv_ti2 + inv_tj2)
        force = -pair_p * gp
        if ti.static(viscous):
            force += viscous_coefficient(i, j, xij, r, grad) * uij
        if ti.static(capillary):
            force -= (tension[i] * inv_ti2 + tension[j] * inv_tj2) @ gp
        if ti.static(interface_correction):  # fluid pairs of unlike phases push apart
            unlike = carries_phase(kind[j]) and phase[j] != phase[i]
            force -= ti.select(unlike, eps_corr, 0.0) * (inv_ti2 + inv_tj2) * gp
        if ti.static(transport):  # A_b = 0 for wall particles: their offset stays 0
            force += (rho[i] * inv_ti2 * offset[i].dot(gp)) * u[i] \
                + (rho[j] * inv_tj2 * offset[j].dot(gp)) * u[j]
            # plain ∇W (Adami's a_b; the p0 taken off the pair term went with the corrected gp)
            background = -p_momentum * (inv_ti2 + inv_tj2) * grad
            acc[4] += background[0]
            acc[5] += background[1]
        acc[0] += force[0]
        acc[1] += force[1]
        if ti.static(continuity):
            rate = rho[i] * vj * uij.dot(grad)
            if ti.static(delta > 0):
                x_grad = xij.dot(grad) / (r * r + eta2)
                rate -= delta * h * c * vj * 2.0 * (rho[j] - rho[i]) * x_grad
            acc[2] += rate
        acc[3] += 1.0

    @ti.func
    def accelerations(i):
        """(a_a without body force, dρ_a/dt, neighbour count including a itself, a_b: zero
        without the transport-velocity formulation)."""
        acc = ti.Vector([0.0] * n_sums, dt=real)
        grid.for_each_neighbour(i, pair, acc)
        background = ti.Vector([0.0, 0.0], dt=real)
        if ti.static(transport):
            background = ti.Vector([acc[4], acc[5]]) / m[i]
        return ti.Vector([acc[0], acc[1]]) / m[i], acc[2], ti.cast(acc[3], ti.i32), background

    return accelerations
