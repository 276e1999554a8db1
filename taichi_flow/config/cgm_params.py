"""Lattice parameters of a two-phase (colour-gradient) LBM case (spec seed-lbm §6, §7).

Red is the heavier fluid (``fluid`` when both densities are equal), blue the lighter, as in the
thesis. Lattice density unit: the light fluid, ρ_b⁰ = 1, ρ_r⁰ = γ. Rest weights from pressure
balance γ = (1 − α_b)/(1 − α_r) (the thesis' eq. 3.12.11 is inverted, spec §7.2), c_sk² =
3(1 − α_k)/5. Relaxation: with the Hermite-corrected equilibrium ν_k = c_sk²(1/ω_k − ½) (spec A6,
measured in tests/test_colour_gradient.py), else ν = (1/ω − ½)/3.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from .units import LatticeUnits, UnitError, spacing_and_count


@dataclass(frozen=True)
class ColourGradientSetup:
    units: LatticeUnits
    nx: int
    ny: int
    red_is_fluid: bool  # False: the case's second_fluid is the heavier (red) one
    rho0: tuple[float, float]  # lattice (red, blue) pure-phase densities
    alpha: tuple[float, float]
    cs2: tuple[float, float]
    tau: tuple[float, float]
    sigma: float  # lattice surface tension
    beta: float
    gravity: tuple[float, float]  # lattice acceleration
    mach: float  # largest prescribed speed over the smaller phase sound speed
    steps: int

    @property
    def omega(self) -> tuple[float, float]:
        return tuple(1.0 / t for t in self.tau)

    @property
    def pressure0(self) -> float:
        """Lattice pressure of both pure phases at rest, ρ_k⁰ c_sk² (equal by construction)."""
        return self.rho0[1] * self.cs2[1]


def rest_weights(gamma: float, alpha_light: float) -> tuple[float, float]:
    """(α_r, α_b) for density ratio γ = ρ_r⁰/ρ_b⁰ ≥ 1 (pressure balance, spec §7.2)."""
    heavy = alpha_light if gamma == 1.0 else 1.0 - (1.0 - alpha_light) / gamma
    return heavy, alpha_light


def tau_of(nu_lu: float, cs2: float, law: str, hermite: bool) -> float:
    if hermite and law == "measured":
        return nu_lu / cs2 + 0.5
    return 3.0 * nu_lu + 0.5


def derive_colour_gradient(case) -> ColourGradientSetup:
    lbm, cg = case.lbm, case.lbm.colour_gradient
    dx, nx = spacing_and_count(case, lbm.resolution, "Δx", 3)
    a, b = case.fluid, case.second_fluid
    red_is_fluid = a.density >= b.density
    red, blue = (a, b) if red_is_fluid else (b, a)
    gamma = red.density / blue.density
    alpha = rest_weights(gamma, cg.alpha_light)
    if not 0 < alpha[0] < 1:
        raise UnitError("lbm.colour_gradient.alpha_light", cg.alpha_light,
                        f"gives α_heavy = {alpha[0]:.4g} for density ratio {gamma:.4g}; "
                        "must be in (0, 1)")
    cs2 = tuple(0.6 * (1.0 - al) for al in alpha)
    hermite = cg.galilean_correction
    first = 0 if red_is_fluid else 1  # index of case.fluid among (red, blue)
    if lbm.u_lattice is not None:
        dt = lbm.u_lattice * dx / case.reference.velocity
        key, value = "lbm.u_lattice", lbm.u_lattice
    else:
        # Δt such that case.fluid relaxes with lbm.tau
        if not lbm.tau > 0.5:
            raise UnitError("lbm.tau", lbm.tau, "must be > 0.5 (BGK/MRT stability limit)")
        nu_lu = (lbm.tau - 0.5) * (cs2[first] if hermite and cg.viscosity_law == "measured"
                                   else 1.0 / 3.0)
        dt = nu_lu * dx**2 / case.fluid.viscosity
        key, value = "lbm.tau", lbm.tau
    units = LatticeUnits(dx=dx, dt=dt, rho0=blue.density)
    tau = tuple(tau_of(units.viscosity_to_lattice(f.viscosity), c, cg.viscosity_law, hermite)
                for f, c in zip((red, blue), cs2, strict=True))
    for name, t in zip(("heavy", "light"), tau, strict=True):
        if not t > 0.5 or not math.isfinite(t):
            raise UnitError(key, value, f"gives τ_{name} = {t:.6g}, must be > 0.5",
                            "raise lbm.resolution or lbm.u_lattice")
    sigma = case.surface_tension * dt**2 / (blue.density * dx**3)
    beta = cg.beta
    if cg.beta_reference_resolution:
        beta = min(1.0, beta * (cg.beta_reference_resolution / lbm.resolution) ** 0.625)
    speed = max(case.reference.velocity, math.hypot(*case.initial_velocity))
    mach = units.velocity_to_lattice(speed) / math.sqrt(min(cs2))
    if mach >= 0.3 and not lbm.allow_high_mach:
        raise UnitError(key, value, f"gives Mach {mach:.3f} in the heavy phase (c_s² = "
                        f"{min(cs2):.4g}), must be < 0.3",
                        "lower lbm.u_lattice (or raise lbm.tau) or set lbm.allow_high_mach")
    g = tuple(units.acceleration_to_lattice(v) for v in case.body_force)
    return ColourGradientSetup(units=units, nx=nx, ny=lbm.resolution, red_is_fluid=red_is_fluid,
                               rho0=(gamma, 1.0), alpha=alpha, cs2=cs2, tau=tau, sigma=sigma,
                               beta=beta, gravity=g, mach=mach,
                               steps=units.time_to_steps(case.time.t_end))
