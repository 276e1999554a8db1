"""Colour-gradient phases: rest weights, equilibria, colour field, interface viscosity.

Spec seed-lbm §7.1–§7.5 (thesis §3.12.1 with its typos corrected). Numbering is the standard D2Q9
one of :mod:`.lattice`; the thesis lists φ_i, B_i and ξ_i in Reis & Phillips parity, so here they
are defined by class (rest / axial / diagonal), spec A1.

The formulas are plain Python arithmetic on scalars or arrays, so the numpy reference used by the
tests and the Taichi kernels (which trace them like inlined functions) share one copy.
"""

from __future__ import annotations

import warnings

from .lattice import EX, EY, Q, W

AXIAL = (1, 2, 3, 4)
DIAGONAL = (5, 6, 7, 8)


def rest_weights_phi(alpha: float) -> tuple:
    """φ_i^k of a phase with rest weight α: α, (1 − α)/5 axial, (1 − α)/20 diagonal (§7.2)."""
    return (alpha,) + ((1.0 - alpha) / 5.0,) * 4 + ((1.0 - alpha) / 20.0,) * 4


def sound_speed2(alpha: float) -> float:
    """c_sk² = 3(1 − α_k)/5 (thesis eq. 3.12.12)."""
    return 0.6 * (1.0 - alpha)


def hermite_factor(i: int, cs2: float, hermite: bool) -> float:
    """G_i^k of eq. 3.12.18 (with the (3|e_i|² − 4) reading, spec A7); 1 without correction."""
    if not hermite or i == 0:
        return 1.0
    return 1.5 - 1.5 * cs2 if i in AXIAL else 3.0 * cs2


def equilibrium_i(i: int, rho_k, alpha: float, ux, uy, hermite: bool):
    """f_i^{k,eq}: Reis & Phillips (eq. 3.12.10) or Hermite-corrected (eq. 3.12.18)."""
    phi = rest_weights_phi(alpha)[i]
    eu = EX[i] * ux + EY[i] * uy
    g = hermite_factor(i, sound_speed2(alpha), hermite)
    return rho_k * phi + rho_k * W[i] * (3.0 * eu * g + 4.5 * eu * eu
                                          - 1.5 * (ux * ux + uy * uy))


def equilibrium_moments(rho_k, alpha: float, ux, uy, hermite: bool) -> tuple:
    """m^{k,eq} = M f^{k,eq} in the Lallemand–Luo basis (spec §7.3, checked against M f_eq)."""
    usq = ux * ux + uy * uy
    qfac = (1.8 * alpha + 0.2) if hermite else 1.0
    return (rho_k, rho_k * (-3.6 * alpha - 0.4 + 3.0 * usq),
            rho_k * (5.4 * alpha - 1.4 - 3.0 * usq), rho_k * ux, -qfac * rho_k * ux,
            rho_k * uy, -qfac * rho_k * uy, rho_k * (ux * ux - uy * uy), rho_k * ux * uy)


def correction_flux_factor(alpha: float) -> float:
    """Q^k = (1.8 α_k − 0.8) ρ_k u, the D2Q9 third-moment deficit (spec §7.5)."""
    return 1.8 * alpha - 0.8


def colour_field(rho_r, rho_b, rho_r0: float, rho_b0: float):
    """ψ = (ρ_r/ρ_r⁰ − ρ_b/ρ_b⁰)/(ρ_r/ρ_r⁰ + ρ_b/ρ_b⁰) ∈ [−1, 1], +1 in pure red (eq. 3.12.13)."""
    a, b = rho_r / rho_r0, rho_b / rho_b0
    return (a - b) / (a + b)


def interface_omega(psi, omega_r: float, omega_b: float, delta: float, select):
    """ω_eff(ψ), C¹ quadratic interpolation across |ψ| ≤ δ (eqs. 3.12.14–3.12.16).

    ``select(cond, a, b)`` is ``numpy.where`` or ``ti.select``.
    """
    chi = 2.0 * omega_r * omega_b / (omega_r + omega_b)
    eta = 2.0 * (omega_r - chi) / delta
    kap = -eta / (2.0 * delta)
    lam = 2.0 * (chi - omega_b) / delta
    nuq = lam / (2.0 * delta)
    red_side = chi + eta * psi + kap * psi * psi
    blue_side = chi + lam * psi + nuq * psi * psi
    mixed = select(psi > 0.0, red_side, blue_side)
    return select(psi > delta, omega_r, select(psi < -delta, omega_b, mixed))


# Taichi traces these plain functions into the kernels; it warns about every such call.
for _name in ("rest_weights_phi", "sound_speed2", "hermite_factor", "equilibrium_i",
              "equilibrium_moments", "correction_flux_factor", "colour_field",
              "interface_omega"):
    warnings.filterwarnings("ignore", message=rf'.*Calling non-taichi function "(\w+\.)?{_name}"')

__all__ = ["AXIAL", "DIAGONAL", "Q", "colour_field", "correction_flux_factor",
           "equilibrium_i", "equilibrium_moments", "hermite_factor", "interface_omega",
           "rest_weights_phi", "sound_speed2"]
