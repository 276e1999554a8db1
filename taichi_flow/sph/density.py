"""Number density, density and the Tait equation of state (thesis eq. 2.7.3, 4.2.1)."""

import numpy as np
import taichi as ti


def make_eos(B: float, rho0: float, gamma: float, p0: float, clamp: bool = False):
    """p(ρ) = B[(ρ/ρ0)^γ − 1] + p0 and its inverse, with B = c²ρ0/γ (eq. 4.2.1).

    ``clamp`` returns max(p, 0) (pressure clipping for free-surface flows with p0 = 0); the wall
    extrapolation, which averages these pressures, then stays non-negative as well.
    """
    integer = float(gamma).is_integer()
    exponent = int(gamma) if integer else float(gamma)
    inv_rho0, inv_B, inv_gamma = 1.0 / rho0, 1.0 / B, 1.0 / gamma

    @ti.func
    def pressure(rho):
        p = B * ((rho * inv_rho0) ** exponent - 1.0) + p0
        if ti.static(clamp):
            p = ti.max(p, 0.0)
        return p

    @ti.func
    def density(p):
        return rho0 * ti.max((p - p0) * inv_B + 1.0, 1e-6) ** inv_gamma

    return pressure, density


def tait_density(rho0: float, B: float, gamma: float, gauge: float) -> float:
    """The inverse of eq. 4.2.1 on the host: ρ at gauge pressure p − p0 (arrays allowed; the
    same floor as the kernel's inverse)."""
    return rho0 * np.maximum(gauge / B + 1.0, 1e-6) ** (1.0 / gamma)


def make_number_density(grid, W, real):
    """Θ_a = Σ_b W_ab over every particle kind, self term included (Hu & Adams 2006)."""

    @ti.func
    def pair(i, j, xij, r, acc: ti.template()):
        acc += W(r)

    @ti.func
    def number_density(i):
        theta = ti.cast(0.0, real)
        grid.for_each_neighbour(i, pair, theta)
        return theta

    return number_density
