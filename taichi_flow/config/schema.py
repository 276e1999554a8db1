"""Case schema (pydantic): every key, its type and its allowed range, in SI units.

A Case describes physics; method-specific numerics live under ``lbm:`` or ``sph:``.
Unknown keys are errors, so a typo never silently falls back to a default.
"""

from __future__ import annotations

from typing import Literal

from pydantic import BaseModel, ConfigDict, Field, model_validator

Vector = tuple[float, float]
SIDES = ("left", "right", "bottom", "top")


class Strict(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)


class Backend(Strict):
    arch: Literal["auto", "cpu", "gpu"] = "auto"
    precision: Literal["f32", "f64"] = "f64"
    threads: int | None = Field(None, ge=1, le=1024)


class Domain(Strict):
    size: tuple[float, float] = Field(description="[Lx, Ly] in m")

    @model_validator(mode="after")
    def _positive(self):
        for axis, length in zip("xy", self.size, strict=True):
            if not length > 0:
                raise ValueError(f"domain.size: {axis}-extent {length} m — must be > 0 "
                                 "(empty domain)")
        return self


class Fluid(Strict):
    density: float = Field(gt=0, description="kg/m^3")
    viscosity: float = Field(gt=0, description="kinematic viscosity, m^2/s")


class Region(Strict):
    """One part of the initial second-fluid region (the region is the union of its parts).

    circle: ``centre``, ``radius``; box: ``lower``, ``upper`` corners; layer: everything below
    (or, with ``above: true``, above) y = level + amplitude cos(2π x / wavelength) (or sin with
    ``waveform: sin``); bubbles:
    ``count`` circles of ``radius`` placed at random (reproducibly from ``seed``) inside the
    domain, apart from each other and from the walls by ``gap`` × radius; with ``repeat: k``
    the layout of count / k bubbles is drawn in the first 1/k of a periodic pipe and copied k
    times along x (the thesis's LBM gave k identical Taylor bubbles, §4.4.1).
    """

    shape: Literal["circle", "box", "layer", "bubbles"]
    count: int | None = Field(None, ge=1, le=10000)
    seed: int = 0
    gap: float = Field(0.2, ge=0, le=5)
    repeat: int = Field(1, ge=1, le=100, description=(
        "bubbles: the layout repeats this many times along a periodic x"))
    centre: Vector | None = None
    radius: float | None = Field(None, gt=0, description="m")
    lower: Vector | None = None
    upper: Vector | None = None
    level: float | None = Field(None, description="m")
    amplitude: float = Field(0.0, description="m")
    wavelength: float | None = Field(None, gt=0, description="m")
    waveform: Literal["cos", "sin"] = "cos"
    above: bool = False

    @model_validator(mode="after")
    def _keys_of_shape(self):
        need = {"circle": ("centre", "radius"), "box": ("lower", "upper"),
                "layer": ("level",), "bubbles": ("count", "radius")}[self.shape]
        for key in need:
            if getattr(self, key) is None:
                raise ValueError(f"second_fluid.regions: shape '{self.shape}' needs '{key}'")
        if self.shape == "box" and not all(a < b for a, b in zip(self.lower, self.upper,
                                                                 strict=True)):
            raise ValueError(f"second_fluid.regions: box lower {list(self.lower)} must be below "
                             f"and left of upper {list(self.upper)}")
        if self.repeat > 1 and (self.shape != "bubbles" or self.count % self.repeat):
            raise ValueError(f"second_fluid.regions: 'repeat' ({self.repeat}) is for shape "
                             "'bubbles' and must divide 'count' "
                             f"({self.count}); allowed: a divisor of count, 1 to 100")
        if self.shape == "layer" and self.amplitude != 0 and self.wavelength is None:
            raise ValueError("second_fluid.regions: a layer with an amplitude needs 'wavelength'")
        return self


class Solid(Strict):
    """A solid box inside the domain (no-slip, half-way bounce-back), optionally wetting."""

    lower: Vector
    upper: Vector
    contact_angle: float | None = Field(None, gt=0, lt=180, description=(
        "degrees, measured through `fluid`; default 90 (neutral)"))
    slip: bool = Field(False, description=(
        "free-slip faces (SPH only): the wall particles mirror the normal velocity of the face "
        "nearest to them"))

    @model_validator(mode="after")
    def _ordered(self):
        if not all(a < b for a, b in zip(self.lower, self.upper, strict=True)):
            raise ValueError(f"solids: lower {list(self.lower)} must be below and left of upper "
                             f"{list(self.upper)}")
        return self


class SecondFluid(Fluid):
    """The other phase of a two-phase case and where it starts."""

    regions: list[Region] = Field(min_length=1)


class InterfaceDisturbance(Strict):
    """Inlet interface moved by a band-limited random signal (geometry/disturbance.py)."""

    amplitude: float = Field(gt=0, description="RMS displacement of the span edges [m]")
    band: tuple[float, float] = Field((0.25, 4.0), description="[f0, f1] in Hz, 0 < f0 < f1")
    modes: int = Field(64, ge=1, le=1024, description="sinusoids at random frequencies in the "
                       "band")
    seed: int = Field(0, ge=0, description="random phases")

    @model_validator(mode="after")
    def _band(self):
        f0, f1 = self.band
        if not 0 < f0 < f1:
            raise ValueError(f"interface_disturbance.band: {list(self.band)} Hz — need "
                             "0 < f0 < f1")
        return self


class Boundary(Strict):
    type: Literal["wall", "periodic", "velocity", "pressure", "open"]
    velocity: Vector | None = None  # wall: tangential wall speed; velocity: imposed u (m/s)
    pressure: float | None = None  # pressure: imposed gauge pressure (Pa)
    slip: bool = False  # wall: free slip instead of no slip (SPH, two-phase LBM)
    second_fluid_velocity: Vector | None = None  # two-phase velocity inlet: u of second_fluid
    second_fluid_span: tuple[float, float] | None = Field(None, description=(
        "two-phase velocity inlet: [s0, s1] in m along the side carrying second_fluid (the "
        "rest carries fluid at `velocity`)"))
    interface_disturbance: InterfaceDisturbance | None = Field(None, description=(
        "two-phase velocity inlet: the second_fluid_span edges move by a random signal, the "
        "inlet disturbance that seeds interfacial waves"))
    ramp_time: float = Field(0.0, ge=0.0, le=1.0e4, description=(
        "velocity side: s; the imposed velocities rise as ½(1 − cos πt/ramp_time) from 0 "
        "(a soft start; an impulsive inlet sends a pressure wave ρ c u into the pipe, which "
        "rings between inlet and outlet)"))
    backflow: Literal["allow", "block"] = Field("allow", description=(
        "pressure side: 'block' closes a node to inflow while its normal velocity points into "
        "the domain (stops a leaving bubble from drawing the outlet back in)"))
    contact_angle: float | None = Field(None, gt=0, lt=180, description=(
        "wall: static contact angle in degrees, measured through `fluid` (two-phase); "
        "default 90 (neutral)"))


class Boundaries(Strict):
    left: Boundary
    right: Boundary
    bottom: Boundary
    top: Boundary

    @model_validator(mode="after")
    def _consistent(self):
        for a, b in (("left", "right"), ("bottom", "top")):
            pa, pb = getattr(self, a).type == "periodic", getattr(self, b).type == "periodic"
            if pa != pb:
                raise ValueError(f"boundaries.{a}/{b}: periodic must be set on both opposite sides")
        for side in SIDES:
            bc = getattr(self, side)
            normal = 0 if side in ("left", "right") else 1
            if bc.type == "velocity" and bc.velocity is None:
                raise ValueError(f"boundaries.{side}.velocity: required for type 'velocity'")
            if bc.type == "pressure" and bc.pressure is None:
                raise ValueError(f"boundaries.{side}.pressure: required for type 'pressure'")
            if bc.type != "pressure" and bc.pressure is not None:
                raise ValueError(f"boundaries.{side}.pressure: only allowed with type 'pressure'")
            if bc.type in ("periodic", "pressure") and bc.velocity is not None:
                raise ValueError(f"boundaries.{side}.velocity: not allowed with type '{bc.type}'")
            if (bc.second_fluid_span is not None or bc.second_fluid_velocity is not None) and \
                    bc.type != "velocity":
                raise ValueError(f"boundaries.{side}: second_fluid_span/velocity only with "
                                 "type 'velocity'")
            if bc.interface_disturbance is not None and bc.second_fluid_span is None:
                raise ValueError(f"boundaries.{side}.interface_disturbance: needs "
                                 "second_fluid_span (a two-phase velocity inlet)")
            if bc.ramp_time > 0 and bc.type != "velocity":
                raise ValueError(f"boundaries.{side}.ramp_time: only with type 'velocity'")
            if bc.backflow != "allow" and bc.type != "pressure":
                raise ValueError(f"boundaries.{side}.backflow: only with type 'pressure'")
            if bc.slip and bc.type != "wall":
                raise ValueError(f"boundaries.{side}.slip: only allowed with type 'wall'")
            if bc.slip and bc.velocity is not None:
                raise ValueError(f"boundaries.{side}.slip: a free-slip wall cannot move")
            if bc.contact_angle is not None and bc.type != "wall":
                raise ValueError(f"boundaries.{side}.contact_angle: only allowed on walls")
            if bc.type == "open" and bc.velocity is not None:
                raise ValueError(f"boundaries.{side}.velocity: not allowed with type 'open'")
            if bc.type == "wall" and bc.velocity is not None and bc.velocity[normal] != 0:
                raise ValueError(f"boundaries.{side}.velocity: a wall moves tangentially only; "
                                 f"normal component {bc.velocity[normal]} must be 0")
        return self


class Time(Strict):
    t_end: float = Field(gt=0, description="s")


class Steady(Strict):
    """Stop early once the flow is steady (thesis §4.3.1)."""

    quantity: Literal["density", "velocity"] = "velocity"
    tolerance: float = Field(gt=0, lt=1)
    interval: float = Field(gt=0, description="s between checks")


class Reference(Strict):
    velocity: float = Field(gt=0, description="m/s; sets the lattice time step and Re")
    length: float = Field(gt=0, description="m")


class ColourGradient(Strict):
    """Colour-gradient two-phase model (thesis §3.12.1, Tab. 4.1; spec seed-lbm §7)."""

    beta: float = Field(0.99, gt=0, le=1.0, description="recolouring β (eq. 3.12.26)")
    beta_reference_resolution: int | None = Field(None, ge=4, description=(
        "scale β as β (N_ref/N)^(5/8) with N = lbm.resolution (thesis eq. 4.3.3; N_ref = 60)"))
    direction_floor: float = Field(0.0, ge=0, le=0.5, description=(
        "recolour along ∇ψ / max(|∇ψ|, floor) instead of ∇ψ / |∇ψ| (∇ψ per lattice spacing; "
        "0: eq. 3.12.26 as it stands). The unit direction is singular where ∇ψ = 0 with both "
        "colours present (a saddle of ψ, e.g. a film between two bubbles): a node there "
        "separates the colours along a round-off direction. 0.03 keeps a mirror-symmetric start "
        "mirror-symmetric to round-off on an odd lattice, at some Laplace accuracy "
        "(benchmarks/results/recolouring-direction-floor.md)"))
    alpha_light: float = Field(0.2, gt=0, lt=1, description="rest weight of the lighter fluid")
    delta: float = Field(0.1, gt=0, lt=1, description="ψ half-width of the ω interpolation")
    rate_ratio: float = Field(0.8, gt=0, le=1.5, description="λ: s_0..6 = λ ω_eff (eq. 3.12.17)")
    galilean_correction: bool = Field(True, description=(
        "Hermite-corrected equilibrium + source term (Ba 2016, eqs. 3.12.18–3.12.20), "
        "ν_k = c_sk²(τ_k − ½); off: the Reis & Phillips equilibrium (eq. 3.12.10), ν = (τ − ½)/3 "
        "in every phase, so equal kinematic viscosities share one τ at any density ratio "
        "(cases/static-bubble-1000-1000-lbm.yaml)"))
    q_rate: Literal["magic", "lambda"] = Field("magic", description=(
        "rate of the q_x, q_y moments: 'magic' sets (1/ω − ½)(1/s_q − ½) = 3/16 so half-way "
        "bounce-back walls sit exactly half-way for any τ (Ginzburg 2008); 'lambda' is the "
        "thesis' λ ω_eff"))
    wetting: Literal["geometric", "reorientation"] = Field("geometric", description=(
        "walls with a contact angle: 'reorientation' = the thesis' neutral ψ extrapolation "
        "(eq. 3.12.27) + gradient re-orientation (Xu 2017); 'geometric' sets the wall ψ from "
        "∂_n ψ = −cot θ |∂_t ψ| on the wall line (Ding & Spelt 2007) instead, imposed on "
        "artanh ψ (exact on a flat tanh interface), on the flat faces of walls and solid boxes "
        "(their corners: the neutral extrapolation)"))
    energy_source: bool = Field(False, description=(
        "include the e-moment term C_1 of the Ba source (eq. 3.12.19); measured to destabilise "
        "density ratios ≥ 100 and to raise the Galilean error, so off by default"))
    viscosity_law: Literal["measured", "thesis_literal"] = Field("measured", description=(
        "measured: ω_k = 1/(ν_k/c_sk² + ½) (the law the equilibrium implies, spec A6); "
        "thesis_literal: ω_k = 1/(3ν_k + ½)"))


class LBM(Strict):
    resolution: int = Field(ge=4, le=65536, description="nodes across domain.size[1]")
    u_lattice: float | None = Field(None, gt=0, le=1.0)
    tau: float | None = None
    collision: Literal["bgk", "mrt"] = "mrt"
    rates: tuple[float, float, float] | None = Field(
        None, description="MRT (s_e, s_eps, s_q); shear rates follow tau")
    bounce_back: Literal["halfway", "fullway"] = "halfway"
    allow_high_mach: bool = False
    max_mach: float = Field(0.5, gt=0, le=2.0, description="instability stop threshold")
    check_interval: int = Field(500, ge=1, description="steps between stability checks")
    colour_gradient: ColourGradient = ColourGradient()

    @model_validator(mode="after")
    def _one_of(self):
        if (self.u_lattice is None) == (self.tau is None):
            raise ValueError("lbm: give exactly one of u_lattice or tau")
        if self.rates is not None:
            for name, s in zip(("s_e", "s_eps", "s_q"), self.rates, strict=True):
                if not 0 < s < 2:
                    raise ValueError(f"lbm.rates: {name} = {s} — must be in (0, 2)")
        return self


class SPH(Strict):
    """SPH numerics (spec seed-sph §1: Hu & Adams 2006 weakly compressible SPH)."""

    resolution: int = Field(ge=4, le=100000, description="particles across domain.size[1]")
    h_over_dp: float = Field(2.0, ge=1.0, le=4.0, description="smoothing length / spacing")
    kernel: Literal["wendland_c2", "cubic_spline", "quintic_spline"] = "wendland_c2"
    density: Literal["summation", "continuity"] = Field(
        "summation", description="number-density summation (eq. 2.7.3) or continuity (2.2.10)")
    gamma: float = Field(7.0, ge=1.0, le=10.0, description="Tait exponent (eq. 4.2.1)")
    density_variation: float = Field(0.01, gt=0, le=0.1, description="Δρ of eq. 4.2.2")
    sound_speed: float | None = Field(None, gt=0, description="m/s; overrides eq. 4.2.2")
    shifting: bool = Field(False, description="Mokos 2016 multiphase particle shifting")
    shifting_coefficient: float = Field(2.0, gt=0, le=10.0, description="A_s in D = A_s h|u|Δt")
    shifting_alpha_n: float = Field(0.1, ge=0, le=1.0, description=(
        "α_n: share of the normal shift kept for heavy particles at the interface"))
    transport_velocity: bool = Field(False, description=(
        "transport-velocity formulation (Adami, Hu & Adams 2013): the background pressure p0 "
        "leaves the momentum equation and moves the particles instead, x advancing with "
        "ũ = u + ½Δt a_b, a_b = −(p0/m_a)Σ_b(Θ_a⁻² + Θ_b⁻²)∇W_ab, plus the stress "
        "A = ρu⊗(ũ − u); confined scenes (walls, periodic sides), summation density, p0 > 0, "
        "no surface tension; replaces sph.shifting"))
    interface_correction: float | Literal["auto"] | None = Field(None, description=(
        "ε [Pa] of the interface (fragmentation) correction −(ε/m_a)Σ_{b∉Ω_a}(Θ_a⁻² + Θ_b⁻²)"
        "∇W (thesis eq. 2.7.21 with the spec's sign); 'auto' = L_ref/h (Szewc 2016); off if "
        "null"))
    capillary_sound_speed: Literal["with_density_variation", "thesis_literal"] = Field(
        "with_density_variation", description=(
            "σ term of eq. 4.2.2: √(σ/(ρ0 L Δρ)) keeps the Laplace pressure within Δρ of ρc² "
            "(spec §4 item 4); the printed √(σ/(ρ0 L)) lets it exceed B"))
    background_pressure: float = Field(1.0, ge=0, le=1.0,
                                       description="C in p0 = C c² ρ0 / γ (eq. 2.4.6)")
    tension_pressure_floor: float = Field(2.5, ge=0, le=10.0, description=(
        "k: with surface tension and C > 0, p0 ≥ k σ δ_flat (δ_flat = |n| of a flat interface "
        "on the initial lattice, ∝ 1/Δp), so that CSF-Π's tangential stress p − σδ/2 stays "
        "compressive as the resolution rises (tensile instability otherwise); 0 = p0 as eq. "
        "2.4.6"))
    clamp_negative_pressure: bool = Field(False, description=(
        "use max(p, 0) in the forces (free-surface flows with p0 = 0: no tensile sticking)"))
    eta: float = Field(0.01, gt=0, le=0.1, description="viscous-term η / h")
    viscous_time_stepping: Literal["explicit", "rkl2"] = Field("explicit", description=(
        "explicit: the viscous limit 0.125 h²/ν joins the time-step minimum (eq. 2.6.4); rkl2: "
        "the viscous term takes s Runge–Kutta–Legendre stages per step (Meyer et al. 2014) and "
        "Δt is the acoustic / capillary / body-force minimum (for very viscous scenes, e.g. the "
        "(1, 100) bubble, whose viscous limit is 50–120 × below the others)"))
    kernel_correction: bool = False
    artificial_viscosity: float = Field(0.0, ge=0, le=1.0, description="Monaghan α")
    density_diffusion: float = Field(0.0, ge=0, le=1.0,
                                     description="δ-SPH δ (continuity density only)")
    wall_pressure: Literal["shepard", "adami"] = "shepard"
    wall_layers: int | None = Field(None, ge=1, le=12, description="default ceil(κh/Δp)")
    settling_time: float = Field(0.0, ge=0, description=(
        "s of damped start (velocities relaxed with time constant settling_time/10), to "
        "settle an initial state before the free run; 0 = off"))
    buffer_capacity: float = Field(0.5, ge=0.05, le=4.0, description=(
        "inlet/outlet channels: spare particle slots as a share of the initial fluid count "
        "(the pool never reallocates; a run that fills it stops with a diagnosis)"))
    inlet_row_shear: bool = Field(False, description=(
        "velocity inlet: shift row j of the inlet channel's lattice by ({jG} − ½)Δp, G = "
        "(3 − √5)/2, so that the rows cross x = 0 one at a time (false: a whole column at "
        "once). Steadier band count, but a larger heavy inlet error in the §4.2 check "
        "(benchmarks/results/inlet-outlet-check-sph.md), so off by default"))
    cells_per_support: int = Field(2, ge=1, le=3, description="neighbour-grid cells per κh")
    neighbour_capacity: float = Field(
        2.0, ge=1.2, le=10.0,
        description="slots of the per-step neighbour list, in units of the start lattice's "
        "neighbour count (a run whose particles clump beyond it stops with a diagnosis)")
    reorder_interval: int = Field(25, ge=1, description="steps between memory reorders")
    check_interval: int = Field(200, ge=1, description="steps between stability checks")
    max_mach: float = Field(0.5, gt=0, le=2.0, description="instability stop: max|u|/c")
    max_density_variation: float = Field(0.2, gt=0, le=1.0,
                                         description="instability stop: max |ρ/ρ0 - 1|")

    @model_validator(mode="after")
    def _diffusion_needs_continuity(self):
        if self.density_diffusion > 0 and self.density != "continuity":
            raise ValueError("sph.density_diffusion: needs sph.density: continuity "
                             "(summation has no density equation to diffuse)")
        return self

    @model_validator(mode="after")
    def _one_particle_regulariser(self):
        if self.transport_velocity and self.shifting:
            raise ValueError("sph.transport_velocity: true and sph.shifting: true — choose one "
                             "(both move the particles off their material paths)")
        return self


class Output(Strict):
    interval: float = Field(gt=0, description="s between outputs")
    vtk: bool = True
    frames: bool = True
    movie: bool = True
    frame_quantity: Literal["speed", "density", "pressure", "vorticity", "phase"] = "speed"
    streamlines: bool = True
    fps: int = Field(12, ge=1, le=120)
    renderer: Literal["matplotlib", "ggui"] = Field(
        "matplotlib", description="frame renderer; ggui falls back to matplotlib without Vulkan")
    checkpoint_interval: float | None = Field(None, gt=0, description=(
        "s of simulated time between checkpoints (checkpoint.npz: the whole solver and run "
        "state, one file overwritten each time, also written at the end) from which "
        "`taichi-flow run --resume RUN_DIR` continues the run bit for bit; none by default"))


class Ghia(Strict):
    re: Literal[100, 400, 1000, 10000]


class DamBreak(Strict):
    """Surge front against Martin & Moyce (1952): column of width a at x = 0, height 2a."""

    column_width: float = Field(gt=0, description="a [m]")
    until: float = Field(3.0, gt=0, le=9.0, description="last T = t sqrt(2g/a) compared")


class Slugs(Strict):
    """Pipe statistics (analysis/slugs.py): holdup, regime, slugs, bubble speed, Δp."""

    slug_threshold: float = Field(0.9, gt=0.5, le=1.0, description="holdup of a slug column")
    probe: float = Field(0.5, ge=0, le=1, description="probe station x / L")
    dp_length: float = Field(1.0, gt=0, description=(
        "Δp = mean p over the first dp_length × D − mean p over the last dp_length × D"))
    sample_interval: float | None = Field(None, gt=0, description=(
        "s between holdup samples (time series, periodogram, space-time diagram); default "
        "D / (10 reference.velocity)"))
    statistics_from: float = Field(0.0, ge=0, description=(
        "s: the periodogram and the run's averages use the samples from this time on (the "
        "start-up transient left out); 0: the periodogram uses the whole run, the averages the "
        "last quarter of the outputs"))


class ContactAngle(Strict):
    """Droplet of ``fluid`` on a wall: angle from a circle fitted to its interface."""

    wall: Literal["bottom", "top", "left", "right"] = "bottom"


class CapillaryRise(Strict):
    """Meniscus heights in two vertical channels (x ranges) against Jurin's law."""

    gap: tuple[float, float] = Field(description="[x0, x1] of the narrow channel, m")
    outer: tuple[float, float] = Field(description="[x0, x1] of the other channel, m")


class Analysis(Strict):
    ghia: Ghia | None = None
    average_last: float = Field(0.0, ge=0, description=(
        "s: Ghia profiles averaged over the outputs of the last average_last seconds (SPH "
        "velocities are noisy); 0 = the final snapshot"))
    poiseuille: bool = False
    hydrostatic: bool = False
    dam_break: DamBreak | None = None
    laplace: bool = Field(False, description="static bubble: Δp against σ/R, spurious currents")
    slugs: Slugs | None = None
    contact_angle: ContactAngle | None = None
    inlet_outlet: bool = Field(False, description=(
        "velocity error per phase at the velocity side, pressure error at the pressure side"))
    capillary_rise: CapillaryRise | None = None
    rayleigh_taylor: bool = Field(False, description=(
        "bubble and spike tip heights of the fluid/second_fluid interface per output"))
    layered_poiseuille: bool = Field(False, description=(
        "two fluids in layers between walls: u_x(y) against the two-layer analytic profile"))


class Case(Strict):
    name: str = Field(min_length=1)
    description: str = ""
    method: Literal["lbm", "sph"]
    backend: Backend = Backend()
    domain: Domain
    fluid: Fluid
    second_fluid: SecondFluid | None = None
    surface_tension: float = Field(0.0, ge=0, description="N/m between fluid and second_fluid")
    solids: list[Solid] = Field(default_factory=list, description="solid boxes in the domain")
    body_force: Vector = (0.0, 0.0)
    boundaries: Boundaries
    initial_velocity: Vector = (0.0, 0.0)
    initial_profile: Literal["uniform", "parabolic"] = Field("uniform", description=(
        "parabolic: u(y) = initial_velocity · 4 y (H − y) / H² (channel Poiseuille shape)"))
    fluid_region: tuple[Vector, Vector] | None = Field(
        None, description="[[x0, y0], [x1, y1]] filled with fluid (SPH); default the domain")
    time: Time
    steady: Steady | None = None
    reference: Reference
    lbm: LBM | None = None
    sph: SPH | None = None
    output: Output
    analysis: Analysis = Analysis()

    def _sph_buffers_supported(self):
        """SPH inlet/outlet buffers (thesis §4.2): a velocity inlet on the left and a pressure
        outlet on the right of a channel between walls, flow along +x."""
        b = self.boundaries
        kinds = {side: getattr(b, side).type for side in SIDES}
        if not any(k in ("velocity", "pressure") for k in kinds.values()):
            return
        if kinds["left"] != "velocity" or kinds["right"] != "pressure":
            raise ValueError("boundaries: SPH inlet/outlet buffers need left: {type: velocity} "
                             "and right: {type: pressure} (flow along +x); got left "
                             f"'{kinds['left']}', right '{kinds['right']}'")
        for side in ("bottom", "top"):
            if kinds[side] != "wall" or getattr(b, side).velocity is not None:
                raise ValueError(f"boundaries.{side}: an SPH inlet/outlet channel needs fixed "
                                 f"walls at bottom and top; got '{kinds[side]}'")
        for key in ("velocity", "second_fluid_velocity"):
            u = getattr(b.left, key)
            if u is not None and not (u[0] > 0 and u[1] == 0):
                raise ValueError(f"boundaries.left.{key}: SPH inlets inject along +x: need "
                                 f"[u > 0, 0], got {list(u)}")
        span = b.left.second_fluid_span
        if span is not None and not 0 <= span[0] < span[1] <= self.domain.size[1]:
            raise ValueError(f"boundaries.left.second_fluid_span: {list(span)} must be an "
                             f"interval inside [0, {self.domain.size[1]}] m")
        if self.second_fluid is None and (span is not None or
                                          b.left.second_fluid_velocity is not None):
            raise ValueError("boundaries.left: second_fluid_span/velocity need a second_fluid")

    def _transport_velocity_supported(self):
        """Adami et al. 2013: confined flows, summation density (the particle volumes follow ũ),
        p0 > 0; not with CSF-Π, whose interfaces need p0 in the momentum equation
        (benchmarks/results/transport-velocity.md)."""
        s = self.sph
        if not s.transport_velocity:
            return
        if s.density != "summation":
            raise ValueError("sph.transport_velocity: needs sph.density: summation (the "
                             "continuity rate would follow u while the particles follow ũ)")
        if s.background_pressure == 0:
            raise ValueError("sph.transport_velocity: needs sph.background_pressure > 0 (p0 "
                             "drives the transport velocity; with 0 the switch does nothing)")
        if self.surface_tension > 0:
            raise ValueError("sph.transport_velocity: needs surface_tension: 0 (CSF-Π needs p0 in "
                             "the momentum equation against the tensile instability)")
        for side in SIDES:
            kind = getattr(self.boundaries, side).type
            if kind not in ("wall", "periodic"):
                raise ValueError(f"sph.transport_velocity: implemented for walls and periodic "
                                 f"sides; boundaries.{side} is '{kind}'")

    def _multiphase_sph_supported(self):
        """What multiphase SPH has so far (issue 5): fixed walls (with a contact angle: three-phase
        CSF-Π), periodic sides and inlet/outlet buffers."""
        for side in SIDES:
            bc = getattr(self.boundaries, side)
            if bc.type == "open" or (bc.type == "wall" and bc.velocity is not None):
                raise ValueError(f"boundaries.{side}: multiphase SPH supports fixed walls, "
                                 "periodic sides and velocity/pressure buffers")
        if self.analysis.ghia is not None or self.analysis.poiseuille or \
                self.analysis.hydrostatic or self.analysis.dam_break is not None:
            raise ValueError("analysis: ghia/poiseuille/hydrostatic/dam_break are single-phase "
                             "analyses; use analysis.layered_poiseuille or laplace")
        if self.sph.density != "summation":
            raise ValueError("sph.density: multiphase SPH uses the number-density summation "
                             "(Hu & Adams), 'summation'")

    @model_validator(mode="after")
    def _repeated_layout_needs_periodic_x(self):
        if self.second_fluid is not None and self.boundaries.left.type != "periodic":
            for k, region in enumerate(self.second_fluid.regions):
                if region.repeat > 1:
                    raise ValueError(f"second_fluid.regions[{k}].repeat: a layout repeated "
                                     "along x needs boundaries.left/right periodic; allowed "
                                     "with other sides: 1")
        return self

    @model_validator(mode="after")
    def _phase_frames_need_two_fluids(self):
        if self.output.frame_quantity == "phase" and self.second_fluid is None:
            raise ValueError("output.frame_quantity: 'phase' needs a second_fluid; one fluid "
                             "allows speed, density, pressure or vorticity")
        return self

    @model_validator(mode="after")
    def _method_block(self):
        if getattr(self, self.method) is None:
            raise ValueError(f"{self.method}: required for method '{self.method}'")
        other = "sph" if self.method == "lbm" else "lbm"
        if getattr(self, other) is not None:
            raise ValueError(f"{other}: not allowed with method '{self.method}' (one numerics "
                             "block per case file; run the other method with its own case)")
        if self.method == "lbm":
            for side in SIDES:
                bc = getattr(self.boundaries, side)
                if bc.type == "open" or (bc.slip and self.second_fluid is None):
                    what = "type 'open'" if bc.type == "open" else "slip: true"
                    raise ValueError(f"boundaries.{side}: {what} is implemented for method "
                                     "'sph' only" + ("" if bc.type == "open" else
                                                     " and two-phase LBM"))
            if self.initial_profile != "uniform" and self.second_fluid is None:
                raise ValueError("initial_profile: 'parabolic' is implemented for two-phase "
                                 "LBM and for SPH; single-phase LBM starts uniform")
            if self.fluid_region is not None:
                raise ValueError("fluid_region: single-phase LBM fills the whole domain; "
                                 "allowed for method 'sph' only")
            for name in ("hydrostatic", "dam_break"):
                if getattr(self.analysis, name):
                    raise ValueError(f"analysis.{name}: needs a free surface; implemented for "
                                     "method 'sph' only")
        if self.second_fluid is not None:
            for side in SIDES:  # a two-phase inlet names both or neither (both methods)
                bc = getattr(self.boundaries, side)
                if bc.type == "velocity" and (bc.second_fluid_span is None) != \
                        (bc.second_fluid_velocity is None):
                    raise ValueError(f"boundaries.{side}: give both second_fluid_span and "
                                     "second_fluid_velocity (or neither: fluid only)")
        if self.method == "sph":
            self._sph_buffers_supported()
            self._transport_velocity_supported()
        if self.second_fluid is not None and self.method == "sph":
            self._multiphase_sph_supported()
        elif self.second_fluid is not None:
            open_sides = []
            for side in SIDES:
                bc = getattr(self.boundaries, side)
                if bc.type == "wall" and bc.velocity is not None:
                    raise ValueError(f"boundaries.{side}.velocity: moving walls are not "
                                     "implemented for two fluids")
                if bc.type in ("velocity", "pressure"):
                    open_sides.append(side)
            for a, b in (("left", "bottom"), ("left", "top"), ("right", "bottom"),
                         ("right", "top")):
                if a in open_sides and b in open_sides:
                    raise ValueError(f"boundaries.{a}/{b}: two open sides meeting at a corner "
                                     "are not supported; put a wall or periodic side between")
            if self.lbm.bounce_back != "halfway":
                raise ValueError("lbm.bounce_back: two-phase LBM uses 'halfway' bounce-back")
            if self.analysis.ghia is not None or self.analysis.poiseuille:
                raise ValueError("analysis: ghia/poiseuille are single-phase analyses; use "
                                 "analysis.layered_poiseuille for two fluids")
        elif self.surface_tension > 0:
            raise ValueError("surface_tension: needs a second_fluid")
        elif any(getattr(self.boundaries, s).contact_angle is not None for s in SIDES):
            raise ValueError("boundaries: contact_angle needs a second_fluid")
        elif self.analysis.laplace or self.analysis.layered_poiseuille or self.analysis.slugs \
                or self.analysis.rayleigh_taylor or self.analysis.contact_angle:
            raise ValueError("analysis: laplace/layered_poiseuille/slugs need a second_fluid")
        if self.solids and self.method == "lbm" and self.second_fluid is None:
            raise ValueError("solids: implemented for two-phase LBM and for SPH")
        if self.method == "lbm" and any(box.slip for box in self.solids):
            raise ValueError("solids.slip: free-slip solid boxes are implemented for SPH only")
        if self.analysis.capillary_rise is not None and self.second_fluid is None:
            raise ValueError("analysis.capillary_rise: needs a second_fluid")
        if self.analysis.capillary_rise is not None and not self.solids:
            raise ValueError("analysis.capillary_rise: needs the plates as solids (none given)")
        if self.fluid_region is not None:
            (x0, y0), (x1, y1) = self.fluid_region
            lx, ly = self.domain.size
            if not (0 <= x0 < x1 <= lx and 0 <= y0 < y1 <= ly):
                raise ValueError(f"fluid_region: {[[x0, y0], [x1, y1]]} must be a non-empty box "
                                 f"inside the domain [0, {lx}] x [0, {ly}]")
        return self

    @property
    def reynolds(self) -> float:
        return self.reference.velocity * self.reference.length / self.fluid.viscosity
