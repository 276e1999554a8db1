"""SPH parameters derived from a Case (spec seed-sph §1.2, §1.3, §1.12 and §4 items 1, 4, 13).

Everything is SI. Spacing Δp = Ly / sph.resolution, h = h_over_dp Δp, sound speed from the Morris
rule (thesis eq. 4.2.2, single phase: eq. 2.2.6), background pressure p0 = C c² ρ0/γ (eq. 2.4.6;
with surface tension at least k σ δ_flat, tension_pressure_floor), particle mass m = ρ0/Θ_lattice
so that ρ = ρ0 exactly on the initial lattice, and the constant time step as the minimum of the
viscous, body-force and acoustic limits (eq. 2.6.4-2.6.5; without the viscous one under
sph.viscous_time_stepping: rkl2, which takes as many RKL2 stages as that step needs).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

from ..sph.kernels import lattice_interface_delta, lattice_number_density, spec
from ..sph.rkl2 import rkl2_stages
from .units import UnitError, spacing_and_count

DT_VISCOUS, DT_BODY_FORCE, DT_ACOUSTIC, DT_SURFACE_TENSION = 0.125, 0.25, 0.25, 0.25


@dataclass(frozen=True)
class SPHSetup:
    dp: float  # particle spacing [m]
    h: float  # smoothing length [m]
    support: float  # κh [m]
    kernel: str
    nx: int  # lattice sites across the domain in x and y
    ny: int
    wall_layers: int
    c: float  # sound speed [m/s]
    gamma: float
    rho0: float
    mu: float  # dynamic viscosity [Pa s]
    B: float  # Tait stiffness c² ρ0 / γ [Pa]
    p0: float  # background pressure [Pa]
    theta_lattice: float  # Σ W on the initial lattice [1/m²]
    mass: float  # per unit depth [kg/m]
    dt: float
    dt_limits: dict = field(default_factory=dict)
    steps: int = 0
    sound_speed_terms: dict = field(default_factory=dict)
    # multiphase (spec §1.3, §4 item 4): per phase (fluid, second_fluid); one phase: length 1
    rho0_phase: tuple = ()
    mu_phase: tuple = ()
    mass_phase: tuple = ()
    c_phase: tuple = ()
    sigma: float = 0.0
    interface_epsilon: float = 0.0  # Pa; 0 = no interface correction
    viscous_stages: int = 0  # RKL2 stages per step (sph.viscous_time_stepping); 0 = explicit


def sound_speed_terms(case) -> dict:
    """The candidates of the Morris max() rule, eq. 4.2.2 (with two fluids: the larger kinematic
    viscosity and the σ term of the heavier fluid, see sph.capillary_sound_speed)."""
    s = case.sph
    u_ref, l_ref = case.reference.velocity, case.reference.length
    g = math.hypot(*case.body_force)
    d = s.density_variation
    fluids = [case.fluid] + ([case.second_fluid] if case.second_fluid is not None else [])
    nu = max(f.viscosity for f in fluids)
    terms = {"velocity": u_ref / math.sqrt(d),
             "body_force": math.sqrt(g * l_ref / d),
             "viscous": math.sqrt(nu * u_ref / (l_ref * d))}
    if case.surface_tension > 0:
        heavy = max(f.density for f in fluids)
        scale = 1.0 if s.capillary_sound_speed == "thesis_literal" else d
        terms["surface_tension"] = math.sqrt(case.surface_tension / (heavy * l_ref * scale))
    return terms


def interface_diffusivity(fluids) -> float:
    """The largest momentum diffusivity a particle sees: max over phases α and neighbour phases β
    of μ_αβ/ρ_α, with μ_αβ the harmonic mean the pair term uses (sph/momentum.py). A light
    particle next to a more viscous heavy phase diffuses faster than its own ν: ρ 100 / μ 10
    gives 0.0182 against ν_light = 0.01 m²/s, and with ν_max in eq. 2.6.4 the layered flow blew
    up at step 600 (measured)."""
    mus = [f.density * f.viscosity for f in fluids]
    return max(max(mu_a, *(2.0 * mu_a * mu_b / (mu_a + mu_b) for mu_b in mus)) / f.density
               for f, mu_a in zip(fluids, mus, strict=True))


def derive_sph(case) -> SPHSetup:
    """SPH parameters of a validated case; raises UnitError naming the key at fault."""
    s = case.sph
    lx, ly = case.domain.size
    dp, nx = spacing_and_count(case, s.resolution, "Δp", 2)
    k = spec(s.kernel)
    h = s.h_over_dp * dp
    support = k.support * h
    for axis, length in zip("xy", (lx, ly), strict=True):
        side = "left" if axis == "x" else "bottom"
        if getattr(case.boundaries, side).type == "periodic" and length < 3 * support:
            raise UnitError("sph.resolution", s.resolution,
                            f"periodic {axis}-extent {length} m must be ≥ 3 κh = "
                            f"{3 * support:.4g} m for the cell grid", "raise sph.resolution")
    for k, box in enumerate(case.solids):  # faces between lattice rows, as the walls' are
        for c in (*box.lower, *box.upper):
            if abs(c / dp - round(c / dp)) > 1e-6:
                raise UnitError("sph.resolution", s.resolution,
                                f"solids[{k}] face at {c:g} m is not on the particle lattice "
                                f"(Δp = {dp:.6g} m): its faces would fall on particle sites",
                                "pick a resolution whose Δp divides the box coordinates")
    terms = sound_speed_terms(case)
    fluids = [case.fluid] + ([case.second_fluid] if case.second_fluid is not None else [])
    heavy = max(f.density for f in fluids)
    # the heavier fluid takes eq. 4.2.2; every phase then has its B = c_α² ρ0_α / γ equal to
    # the heavy one's (corrected eq. 4.2.3: c_light = c_heavy √(ρ_heavy / ρ_light), one γ)
    c_heavy = s.sound_speed if s.sound_speed is not None else max(terms.values())
    c_phase = tuple(c_heavy * math.sqrt(heavy / f.density) for f in fluids)
    rho0, nu = case.fluid.density, case.fluid.viscosity
    c = c_phase[0]
    B = c * c * rho0 / s.gamma
    theta = lattice_number_density(s.kernel, s.h_over_dp) / dp**2
    g = math.hypot(*case.body_force)
    limits = {"viscous": DT_VISCOUS * h * h / interface_diffusivity(fluids),
              "acoustic": DT_ACOUSTIC * h / max(c_phase)}
    if g > 0:
        limits["body_force"] = DT_BODY_FORCE * math.sqrt(h / g)
    sigma = case.surface_tension if case.second_fluid is not None else 0.0
    if sigma > 0:  # eq. 4.2.7 with the lighter fluid's density (spec §1.12)
        light = min(f.density for f in fluids)
        limits["surface_tension"] = DT_SURFACE_TENSION * math.sqrt(
            h**3 * light / (2.0 * math.pi * sigma))
    stages = 0
    if s.viscous_time_stepping == "rkl2":  # sph/viscous_stepping.py: Δt without the ν limit
        dt = min(v for k, v in limits.items() if k != "viscous")
        stages = rkl2_stages(dt / limits["viscous"])
    else:
        dt = min(limits.values())
    p0 = s.background_pressure * B
    if sigma > 0 and p0 > 0:
        p0 = max(p0, tension_pressure_floor(case, dp))
    steps = max(1, int(math.ceil(case.time.t_end / dt - 1e-9)))
    layers = s.wall_layers if s.wall_layers is not None else int(math.ceil(support / dp - 1e-9))
    return SPHSetup(dp=dp, h=h, support=support, kernel=s.kernel, nx=nx, ny=s.resolution,
                    wall_layers=layers, c=c, gamma=s.gamma, rho0=rho0, mu=rho0 * nu, B=B,
                    p0=p0, theta_lattice=theta, mass=rho0 / theta,
                    dt=dt, dt_limits=limits, steps=steps, sound_speed_terms=terms,
                    rho0_phase=tuple(f.density for f in fluids),
                    mu_phase=tuple(f.density * f.viscosity for f in fluids),
                    mass_phase=tuple(f.density / theta for f in fluids), c_phase=c_phase,
                    sigma=sigma, interface_epsilon=_interface_epsilon(case, h),
                    viscous_stages=stages)


def flat_interface_delta(case, dp: float) -> float:
    """δ_flat [1/m]: |n| of the colour normal at a flat interface of the initial lattice
    (sph.kernels.lattice_interface_delta over Δp)."""
    return lattice_interface_delta(case.sph.kernel, case.sph.h_over_dp) / dp


def tension_pressure_floor(case, dp: float) -> float:
    """k σ δ_flat [Pa] (sph.tension_pressure_floor): CSF-Π adds −σδ/2 to the pressure along the
    interface (Π = −σ(I/2 − ñ⊗ñ)δ) and δ grows as 1/Δp, so a p0 fixed by eq. 2.4.6 is overtaken
    as the resolution rises; a negative tangential stress is the tensile instability. Measured
    (static bubble (1, 1), 100², 3 s): p0 = B (k = 1.27) 1.26 %, p0 = B/2 3.9 % with spurious
    |u| 0.15 m/s, p0 = 2B (k = 2.55) 0.32 %."""
    return case.sph.tension_pressure_floor * case.surface_tension * flat_interface_delta(case, dp)


def _interface_epsilon(case, h: float) -> float:
    """ε of the interface correction: sph.interface_correction, 'auto' = L_ref/h (SI, Pa)."""
    eps = case.sph.interface_correction
    if eps is None or case.second_fluid is None:
        return 0.0
    return case.reference.length / h if eps == "auto" else float(eps)
