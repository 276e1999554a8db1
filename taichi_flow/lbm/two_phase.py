"""Two-phase colour-gradient LBM solver (the thesis model, Tab. 4.1; spec seed-lbm §7).

Per step (spec §7.0, A17), two parallel loops over the nodes:

1. ``moments``: pull-stream both colours (half-way bounce-back at no-slip walls and solid boxes,
   specular reflection at free-slip walls, modular wrap on periodic axes, Zou–He closure on
   velocity/pressure sides with the mass crossing them counted), ρ_r, ρ_b, u = (Σ f e + F/2)/ρ
   with F = ρ g (Guo), ψ, the correction flux Q = Σ_k (1.8 α_k − 0.8) ρ_k u; then ψ at the
   solid nodes next to fluid (eq. 3.12.27 extrapolation, or the geometric wetting value on the
   flat faces of walls and solid boxes with a contact angle), copies on periodic sides, zero
   normal gradient on open sides.
2. ``collide``: pull again, S2I4 gradients of ψ and Q, colour-blind MRT collision (rates
   λω_eff, ω_eff; eq. 3.12.17) on Σ_k m^{k,eq}, Ba source C (spec §7.5, C_7 corrected) and Guo
   force in moment space, wetting (gradient re-orientation next to solids with a contact angle
   if ``wetting`` is 'reorientation'), perturbation (surface tension), recolouring; the two
   colours are written to the other population buffer (ping-pong, no copy kernel).

The q-moment rate follows Ginzburg's "magic" Λ = 3/16 by default instead of the thesis' λω_eff:
with λω_eff the heavy layer of the ratio-100 layered Poiseuille slips at the wall (profile L2
0.076); with Λ = 3/16 it is 0.0033.

The e-moment part C_1 of the Ba source is off unless ``energy_source`` is set: measured here, it
makes the layered Poiseuille at density ratio 100 blow up after 3500 steps and the (1000, 1000)
static bubble after 100, and raises the velocity error of a translating ratio-5 bubble from
0.096 to 0.14 of the imposed speed (C_7 alone takes it from 0.97 to 0.096).

Because the relaxation matrix is shared by both colours at a node, collision of the colour-blind
sum is the thesis' per-colour collision summed (spec §7.4); recolouring needs only that sum.
Optional physics is compiled only when the case has it: gravity, surface tension, the Galilean
correction, wetting, free slip, open sides, solid boxes. Populations are SoA fields
(9, NX + 2, NY + 2) with a ghost ring.
"""


import math
import warnings

import numpy as np
import taichi as ti

from .. import backend
from ..config.cgm_params import derive_colour_gradient
from ..config.schema import SIDES
from ..controls import (
    constant_or_live,
    gravity_controls,
    inlet_scale_control,
    update_control,
)
from ..geometry.disturbance import DisturbanceSignal, load_side_ramps
from ..geometry.regions import inside_box, second_fluid_fraction
from . import colour, lattice
from .collision import guo_moments, relax_moments
from .gradient import gradient
from .host_state import lattice_host_state, restore_lattice_host_state
from .lattice import EX, EY, OPP
from .recolouring import recoloured_red_i
from .solver import padded_extents
from .surface_tension import amplitude, perturbation_i

MAGIC = 3.0 / 16.0
_NORMAL = {"left": (1, 0), "right": (-1, 0), "bottom": (0, 1), "top": (0, -1)}


def _index(e) -> int:
    """D2Q9 index of lattice vector e (evaluated while Taichi traces a kernel)."""
    return lattice.E.index(tuple(e))


warnings.filterwarnings("ignore", message=r'.*Calling non-taichi function "_index"')


def inlet_data(case, setup, units, NXP: int, NYP: int, nx: int, ny: int) -> np.ndarray:
    """(u_x, u_y, red mass fraction, u_x, u_y of the second fluid) in lattice units on the nodes
    of velocity sides; the first three follow the inlet phase map (unused on a disturbed side,
    whose phase map is evaluated in the kernel), the last two are the second fluid's velocity."""
    data = np.zeros((NXP, NYP, 5))
    for side in SIDES:
        bc = getattr(case.boundaries, side)
        if bc.type != "velocity":
            continue
        along_x = side in ("bottom", "top")
        count = nx if along_x else ny
        coord = (np.arange(count) + 0.5) * units.dx
        second = np.zeros(count, dtype=bool)
        if bc.second_fluid_span is not None:
            second = (coord >= bc.second_fluid_span[0]) & (coord <= bc.second_fluid_span[1])
        u_first = np.array([units.velocity_to_lattice(v) for v in bc.velocity])
        u_second = np.array([units.velocity_to_lattice(v) for v in
                             (bc.second_fluid_velocity or bc.velocity)])
        red = ~second if setup.red_is_fluid else second
        # a disturbed side mixes the two velocities in the kernel: u_first everywhere here
        mapped = second if bc.interface_disturbance is None else np.zeros(count, dtype=bool)
        values = np.where(mapped[:, None], u_second[None, :], u_first[None, :])
        values = np.column_stack([values, red.astype(float),
                                  np.broadcast_to(u_second, (count, 2))])
        fixed = {"left": 1, "right": nx, "bottom": 1, "top": ny}[side]
        idx = np.arange(1, count + 1)
        if along_x:
            data[idx, fixed] = values
        else:
            data[fixed, idx] = values
    return data


def side_crossing(side: str) -> tuple[list[int], list[int]]:
    """Directions entering (e·n > 0) and leaving (e·n < 0) the domain through ``side``."""
    n = _NORMAL[side]
    dot = [lattice.EX[i] * n[0] + lattice.EY[i] * n[1] for i in range(9)]
    return [i for i in range(9) if dot[i] > 0], [i for i in range(9) if dot[i] < 0]


def make_zou_he(side: str, boundaries, setup, units, nx: int, ny: int, open_data,
                hermite: bool, span=None, ramp=None):
    """(on_side(x, y), close(fr, fb, x, y)) for one velocity or pressure side.

    Zou & He on the colour-blind populations with inward normal n and tangent t (thesis eqs.
    4.1.1–4.1.6 written for any side), the Hermite correction H = (Σ_k Y_k c_sk² − ⅓) ρ u_n
    moved from the axial to the two diagonal unknowns, then all nine populations split by the
    mass fraction Y (spec A15): from the inlet phase map on a velocity side; on a pressure side
    from the known populations, with ρ_k = X_k p_out / c_sk² so that p = p_out exactly.
    A disturbed inlet (``span``: 0-d field of the second fluid's [s0, s1] in lattice units)
    takes each node's second-fluid volume fraction as the overlap of its cell with the span, and
    mixes the two phases' velocities by it. A pressure side with ``backflow: block`` closes a
    node whose normal velocity would point into the domain (u_n > 0): u_n = 0, ρ from the known
    populations (a wall for that instant; p then differs from p_out at that node).
    """
    bc = getattr(boundaries, side)
    n = _NORMAL[side]
    t = (-n[1], n[0])
    a = _index(n)
    d_plus, d_minus = _index((n[0] + t[0], n[1] + t[1])), _index((n[0] - t[0], n[1] - t[1]))
    t_plus, t_minus = _index(t), _index((-t[0], -t[1]))
    dot = [lattice.EX[i] * n[0] + lattice.EY[i] * n[1] for i in range(9)]
    along = [i for i in range(9) if dot[i] == 0]
    outgoing = [i for i in range(9) if dot[i] < 0]
    opp = lattice.OPP
    cs2_r, cs2_b = setup.cs2
    rho_r0, rho_b0 = setup.rho0
    velocity = bc.type == "velocity"
    p_out = setup.pressure0 + (0.0 if velocity else
                               bc.pressure / (units.rho0 * units.velocity_scale**2))
    fixed = {"left": 1, "right": nx, "bottom": 1, "top": ny}[side]
    axis_x = side in ("left", "right")
    disturbed = velocity and span is not None
    ramped, side_index = velocity and bc.ramp_time > 0, SIDES.index(side)
    block = bc.backflow == "block"
    red_is_fluid = setup.red_is_fluid

    @ti.func
    def second_fraction(x, y):
        """Overlap of the node's cell [s − ½, s + ½] with the second fluid's span."""
        s = ti.cast(y if ti.static(axis_x) else x, span.dtype) - 0.5
        lo, hi = span[None][0], span[None][1]
        return ti.max(ti.min(s + 0.5, hi) - ti.max(s - 0.5, lo), 0.0)

    @ti.func
    def on_side(x, y):
        return (x if ti.static(axis_x) else y) == fixed

    @ti.func
    def close(fr, fb, x, y):
        f = fr + fb
        known = 0.0
        for i in ti.static(along):
            known += f[i]
        for i in ti.static(outgoing):
            known += 2.0 * f[i]
        rho, un, ut, yr = 1.0, 0.0, 0.0, 1.0
        if ti.static(velocity):
            d = open_data[x, y]
            ux, uy, yr = d[0], d[1], d[2]
            if ti.static(disturbed):
                c = second_fraction(x, y)
                ux, uy = (1.0 - c) * d[0] + c * d[3], (1.0 - c) * d[1] + c * d[4]
                xr = 1.0 - c if ti.static(red_is_fluid) else c
                yr = xr * rho_r0 / (xr * rho_r0 + (1.0 - xr) * rho_b0)
            if ti.static(ramped):  # the soft start: a factor per side
                ux, uy = ux * ramp[side_index], uy * ramp[side_index]
            un = ux * n[0] + uy * n[1]
            ut = ux * t[0] + uy * t[1]
            rho = known / (1.0 - un)
        else:
            kr, kt = 0.0, 0.0
            for i in ti.static(along + outgoing):
                kr += fr[i]
                kt += f[i]
            y_known = kr / kt
            ar, ab = y_known / rho_r0, (1.0 - y_known) / rho_b0
            xr = ar / (ar + ab)
            rr, rb = xr * p_out / cs2_r, (1.0 - xr) * p_out / cs2_b
            rho = rr + rb
            yr = rr / rho
            un = 1.0 - known / rho
            if ti.static(block):  # u_n along the inward normal: > 0 is inflow
                if un > 0.0:
                    un, rho = 0.0, known
        h = 0.0
        if ti.static(hermite):
            h = (yr * cs2_r + (1.0 - yr) * cs2_b - 1.0 / 3.0) * rho * un
        shear = 0.5 * (f[t_plus] - f[t_minus])
        f[a] = f[opp[a]] + (2.0 / 3.0) * rho * un - h
        f[d_plus] = f[opp[d_plus]] - shear + rho * un / 6.0 + 0.5 * rho * ut + 0.5 * h
        f[d_minus] = f[opp[d_minus]] + shear + rho * un / 6.0 - 0.5 * rho * ut + 0.5 * h
        red = yr * f
        return red, f - red

    return on_side, close


NORMAL_CODES = ((0, 1), (0, -1), (1, 0), (-1, 0))  # code k + 1: inward normal of a flat face


def geometric_faces(mask: np.ndarray, angle: np.ndarray, red_is_fluid: bool, nx: int, ny: int,
                    periodic: tuple[bool, bool]):
    """Solid nodes with a contact angle on a flat face — exactly one of their four axis
    neighbours is an interior fluid node (periodic sides wrapped) — : code of the inward normal
    (1-4, see ``NORMAL_CODES``; 0 elsewhere, corners included) and cot θ_red. Walls and solid
    boxes alike."""
    NXP, NYP = mask.shape
    fluid = ~_wrapped(mask != 0, nx, ny, periodic)
    fluid[nx + 2:, :] = fluid[:, ny + 2:] = False  # alignment padding beyond the ghost ring
    if not periodic[0]:  # ghost columns of open sides are copies written with the wall values
        fluid[0, :] = fluid[nx + 1, :] = False
    if not periodic[1]:
        fluid[:, 0] = fluid[:, ny + 1] = False
    fluid = np.pad(fluid, 1, constant_values=False)  # outside the padded lattice: no fluid
    count = np.zeros(mask.shape, dtype=np.int8)
    direction = np.zeros(mask.shape, dtype=np.int8)
    for code, (ex, ey) in enumerate(NORMAL_CODES, start=1):
        neighbour = fluid[1 + ex:1 + ex + NXP, 1 + ey:1 + ey + NYP]
        count += neighbour
        direction = np.where(neighbour, code, direction)
    direction = np.where((mask != 0) & np.isfinite(angle) & (count == 1), direction, 0)
    theta_red = np.radians(angle if red_is_fluid else 180.0 - angle)
    with np.errstate(invalid="ignore", divide="ignore"):
        cot = np.where(direction != 0, 1.0 / np.tan(theta_red), 0.0)
    return direction.astype(np.int8), cot


def solid_mask(case, nx: int, ny: int, NXP: int, NYP: int, dx: float):
    """Solid codes on the padded lattice (1 no-slip, 2/3 free-slip horizontal/vertical wall) and
    the contact angle of each solid node (NaN: neutral). Wall sides fill the ghost ring; solid
    boxes fill the interior nodes whose centres they contain."""
    NX, NY = nx + 2, ny + 2
    mask = np.zeros((NXP, NYP), dtype=np.int8)
    angle = np.full((NXP, NYP), np.nan)
    for side, sl in (("left", np.s_[0, :NY]), ("right", np.s_[NX - 1, :NY]),
                     ("bottom", np.s_[:NX, 0]), ("top", np.s_[:NX, NY - 1])):
        bc = getattr(case.boundaries, side)
        if bc.type == "wall":
            mask[sl] = (3 if side in ("left", "right") else 2) if bc.slip else 1
            if bc.contact_angle is not None:
                angle[sl] = bc.contact_angle
    xc = (np.arange(nx) + 0.5) * dx
    yc = (np.arange(ny) + 0.5) * dx
    X, Y = np.meshgrid(xc, yc, indexing="ij")
    for box in case.solids:
        inside = inside_box(box.lower, box.upper, X, Y)
        mask[1:nx + 1, 1:ny + 1][inside] = 1
        if box.contact_angle is not None:
            angle[1:nx + 1, 1:ny + 1][inside] = box.contact_angle
    return mask, angle


def _wrapped(a: np.ndarray, nx: int, ny: int, periodic: tuple[bool, bool]) -> np.ndarray:
    """Copy of a padded array whose periodic ghost columns/rows hold the opposite interior."""
    a = a.copy()
    if periodic[0]:
        a[0, :ny + 2], a[nx + 1, :ny + 2] = a[nx, :ny + 2], a[1, :ny + 2]
    if periodic[1]:
        a[:nx + 2, 0], a[:nx + 2, ny + 1] = a[:nx + 2, ny], a[:nx + 2, 1]
    return a


def solid_nodes_next_to_fluid(mask: np.ndarray, nx: int, ny: int) -> np.ndarray:
    """(k, 2) padded indices of interior solid nodes with at least one fluid neighbour."""
    inner = np.s_[1:nx + 1, 1:ny + 1]
    solid = mask != 0
    touching = np.zeros_like(solid)
    for i in range(1, 9):
        neighbour_fluid = ~np.roll(solid, shift=(-lattice.EX[i], -lattice.EY[i]), axis=(0, 1))
        touching |= neighbour_fluid
    keep = np.zeros_like(solid)
    keep[inner] = solid[inner] & touching[inner]
    return np.argwhere(keep).astype(np.int32)


def wetting_targets(mask: np.ndarray, angle: np.ndarray, red_is_fluid: bool, nx: int, ny: int,
                    periodic: tuple[bool, bool] = (False, False)):
    """Per fluid node next to a solid with a contact angle: flag and the two candidate colour-
    gradient directions n1, n2 (thesis eqs. 3.12.28-3.12.31; spec §7.9, A13).

    The solid normal n^s = −Σ_{solid i} w_i e_i / |…| points from the solid into the fluid; θ is
    the mean angle of the neighbouring solids that have one. The thesis' θ is measured through the
    blue (ψ = −1) phase; case angles are through ``fluid``, so θ_blue = 180° − θ when ``fluid``
    is red.
    """
    solid = mask != 0
    wrapped_solid = _wrapped(solid, nx, ny, periodic)
    wrapped_angle = _wrapped(angle, nx, ny, periodic)

    def shift(a, i):  # a(x + e_i)
        return np.roll(a, shift=(-lattice.EX[i], -lattice.EY[i]), axis=(0, 1))

    ns = np.zeros(mask.shape + (2,))
    theta_sum, count = np.zeros(mask.shape), np.zeros(mask.shape)
    for i in range(1, 9):
        nb = shift(wrapped_solid, i)
        ns -= lattice.W[i] * nb[..., None] * np.array([lattice.EX[i], lattice.EY[i]])
        a = shift(wrapped_angle, i)
        has = nb & np.isfinite(a)
        theta_sum += np.where(has, a, 0.0)
        count += has
    norm = np.linalg.norm(ns, axis=-1)
    interior = np.zeros_like(solid)
    interior[1:nx + 1, 1:ny + 1] = True
    flag = (interior & ~solid & (count > 0) & (norm > 0)).astype(np.int8)
    theta = np.radians(np.where(count > 0, theta_sum / np.maximum(count, 1), 90.0))
    if red_is_fluid:
        theta = np.pi - theta
    n = ns / np.maximum(norm, 1e-30)[..., None]
    c, s = np.cos(theta), np.sin(theta)
    targets = np.stack([n[..., 0] * c - n[..., 1] * s, n[..., 1] * c + n[..., 0] * s,
                        n[..., 0] * c + n[..., 1] * s, n[..., 1] * c - n[..., 0] * s], axis=-1)
    targets[flag == 0] = 0.0
    return flag, targets


class ColourGradientSolver:
    """D2Q9 MRT colour-gradient solver for one two-phase :class:`Case` (backend.init first)."""

    def __init__(self, case, live: bool = False):
        self.case = case
        cg = case.lbm.colour_gradient
        setup = self.setup = derive_colour_gradient(case)
        self.units, self.nx, self.ny = setup.units, setup.nx, setup.ny
        self.dt = self.units.dt
        self.total_steps = setup.steps
        self.check_interval = case.lbm.check_interval
        self.mach_prescribed = setup.mach
        self.time, self.steps = 0.0, 0
        real = backend.real()
        self.np_real = backend.numpy_real()
        nx, ny = self.nx, self.ny
        NX, NY = nx + 2, ny + 2
        NXP, NYP = padded_extents(NX, NY, np.dtype(self.np_real).itemsize)
        periodic_x = case.boundaries.left.type == "periodic"
        periodic_y = case.boundaries.bottom.type == "periodic"
        self.periodic = (periodic_x, periodic_y)

        rho_r0, rho_b0 = setup.rho0
        alpha_r, alpha_b = setup.alpha
        phi_r, phi_b = colour.rest_weights_phi(alpha_r), colour.rest_weights_phi(alpha_b)
        omega_r, omega_b = setup.omega
        delta, lam = cg.delta, cg.rate_ratio
        hermite = cg.galilean_correction
        energy_source = hermite and cg.energy_source
        magic_q = cg.q_rate == "magic"
        source_moments = ((1,) if energy_source else ()) + ((7,) if hermite else ())
        q_r, q_b = colour.correction_flux_factor(alpha_r), colour.correction_flux_factor(alpha_b)
        gx, gy = setup.gravity
        has_gravity = gx != 0.0 or gy != 0.0
        has_inlet = any(getattr(case.boundaries, side).type == "velocity" for side in SIDES)
        self.controls = {c.name: c for c in gravity_controls(case.body_force)
                         + inlet_scale_control(has_inlet)} if live else {}
        live_gravity = "gravity_x" in self.controls
        self._live_gravity = ti.Vector.field(2, real, shape=()) if live_gravity else None
        if live_gravity:
            self._live_gravity[None] = (gx, gy)
        acceleration = constant_or_live((gx, gy), self._live_gravity, real)

        sigma = setup.sigma
        has_tension = sigma > 0.0
        beta = setup.beta
        direction_floor = cg.direction_floor

        self.f = [[ti.field(real, shape=(9, NXP, NYP)) for _ in range(2)] for _ in range(2)]
        self._cur = 0
        names = ("rho_r", "rho_b", "ux", "uy", "psi") + (("qx", "qy") if hermite else ())
        self.fields = {n: ti.field(real, shape=(NXP, NYP)) for n in names}
        self.solid = ti.field(ti.i8, shape=(NXP, NYP))
        mask, angle_map = solid_mask(case, nx, ny, NXP, NYP, self.units.dx)
        self.interior_solid = mask[1:nx + 1, 1:ny + 1] != 0
        has_interior = bool(self.interior_solid.any())
        # interior solid nodes next to fluid: ψ is extrapolated there every step (eq. 3.12.27)
        boundary_solids_f, n_boundary_solids = None, 0  # allocated only with solid boxes
        if has_interior:
            nodes = solid_nodes_next_to_fluid(mask, nx, ny)
            n_boundary_solids = len(nodes)
            boundary_solids_f = ti.Vector.field(2, ti.i32, shape=n_boundary_solids)
            boundary_solids_f.from_numpy(nodes)
        # 'geometric': the flat faces of walls and solid boxes with an angle get the Ding &
        # Spelt value, their corners the neutral extrapolation; 'reorientation': gradient
        # re-orientation next to every solid with an angle
        has_angle = bool(np.isfinite(angle_map).any())
        geometric = cg.wetting == "geometric" and has_angle
        has_reorientation = cg.wetting == "reorientation" and has_angle
        if has_reorientation:  # gradient re-orientation targets n1, n2 at solid-adjacent nodes
            self.wet_flag = ti.field(ti.i8, shape=(NXP, NYP))
            self.wet_n = ti.Vector.field(4, real, shape=(NXP, NYP))
        if geometric:
            self.wall_dir = ti.field(ti.i8, shape=(NXP, NYP))
            self.wall_cot = ti.field(real, shape=(NXP, NYP))
        wet_flag = self.wet_flag if has_reorientation else None
        wet_n = self.wet_n if has_reorientation else None
        wall_dir = self.wall_dir if geometric else None
        wall_cot = self.wall_cot if geometric else None
        rho_r_f, rho_b_f, ux_f, uy_f, psi_f = (self.fields[n] for n in names[:5])
        qx_f, qy_f = (self.fields["qx"], self.fields["qy"]) if hermite else (None, None)
        solid = self.solid
        serial = backend.serial_loops()  # one CPU thread: no thread-pool hand-off per loop
        has_slip = any(getattr(case.boundaries, side).slip for side in SIDES)

        @ti.func
        def wrap(x, y):
            if ti.static(periodic_x):
                x = (x - 1 + nx) % nx + 1
            if ti.static(periodic_y):
                y = (y - 1 + ny) % ny + 1
            return x, y

        @ti.func
        def source_slot(i: ti.template(), x, y):
            """The stored slot (direction, node) that ``pull`` reads for population i of fluid
            node (x, y); each slot feeds at most one population. ``pull`` inlines the same rule
            with static directions (3 % faster than loading through this slot, measured on the
            546 × 91 pipe); test_moments_at_t0_are_the_imposed_state holds the two together."""
            j = i
            sx, sy = wrap(x - EX[i], y - EY[i])
            if ti.static(i != 0):
                kind = solid[sx, sy]
                if kind != 0:
                    j, sx, sy = OPP[i], x, y
                    if ti.static(has_slip and EX[i] != 0 and EY[i] != 0):
                        if kind == 2:  # mirror the normal (y) component
                            ax, ay = wrap(x - EX[i], y)
                            if solid[ax, ay] == 0:
                                j, sx, sy = _index((EX[i], -EY[i])), ax, ay
                        elif kind == 3:  # mirror the normal (x) component
                            ax, ay = wrap(x, y - EY[i])
                            if solid[ax, ay] == 0:
                                j, sx, sy = _index((-EX[i], EY[i])), ax, ay
            return j, sx, sy

        @ti.func
        def pull(src: ti.template(), x, y):
            """Post-streaming populations of fluid node (x, y): half-way bounce-back at no-slip
            walls, specular reflection at free-slip walls (mask 2: horizontal, 3: vertical)."""
            f = ti.Vector([0.0] * 9, dt=real)
            for i in ti.static(range(9)):
                sx, sy = wrap(x - EX[i], y - EY[i])
                f[i] = src[i, sx, sy]
                if ti.static(i != 0):
                    kind = solid[sx, sy]
                    if kind != 0:
                        f[i] = src[OPP[i], x, y]
                        if ti.static(has_slip and EX[i] != 0 and EY[i] != 0):
                            if kind == 2:  # mirror the normal (y) component
                                ax, ay = wrap(x - EX[i], y)
                                if solid[ax, ay] == 0:
                                    f[i] = src[_index((EX[i], -EY[i])), ax, ay]
                            elif kind == 3:  # mirror the normal (x) component
                                ax, ay = wrap(x, y - EY[i])
                                if solid[ax, ay] == 0:
                                    f[i] = src[_index((-EX[i], EY[i])), ax, ay]
            return f

        open_sides = self.open_sides = [
            side for side in SIDES
            if getattr(case.boundaries, side).type in ("velocity", "pressure")]
        # disturbed inlets: side -> (0-d field of the span in lattice units, its signal)
        self._disturbed = {
            side: (ti.Vector.field(2, real, shape=()),
                   DisturbanceSignal(bc.interface_disturbance, bc.second_fluid_span,
                                        case.domain.size[1 if side in ("left", "right") else 0]))
            for side in SIDES for bc in [getattr(case.boundaries, side)]
            if bc.type == "velocity" and bc.interface_disturbance is not None}
        # per open node: u, Y and (a disturbed inlet only) the second fluid's u
        self._open_width = 5 if self._disturbed else 3
        if open_sides:
            self.open_data = ti.Vector.field(self._open_width, real, shape=(NXP, NYP))
            # mass carried across each open side since the start: [in, out] (lattice units)
            self.open_flux = backend.f64_field((len(open_sides), 2))
        open_flux = self.open_flux if open_sides else None
        crossing = [side_crossing(side) for side in open_sides]
        open_data = self.open_data if open_sides else None
        ramps = any(getattr(case.boundaries, side).type == "velocity"
                    and getattr(case.boundaries, side).ramp_time > 0 for side in open_sides)
        self._inlet_ramp = ti.field(real, shape=len(SIDES)) if ramps else None
        self._ramping = False  # a velocity side still ramping up: factors set every step
        closures = [make_zou_he(side, case.boundaries, setup, self.units, nx, ny, open_data,
                                hermite, self._disturbed.get(side, (None,))[0],
                                self._inlet_ramp)
                    for side in open_sides]

        @ti.func
        def closed(fr, fb, x, y):
            """Zou–He closure of the unknown populations on open sides (spec §8.5, A15)."""
            for k in ti.static(range(len(closures))):
                if closures[k][0](x, y):
                    fr, fb = closures[k][1](fr, fb, x, y)
            return fr, fb

        @ti.func
        def pulled(src_r: ti.template(), src_b: ti.template(), x, y):
            fr, fb = pull(src_r, x, y), pull(src_b, x, y)
            if ti.static(len(closures) > 0):
                fr, fb = closed(fr, fb, x, y)
            return fr, fb

        @ti.func
        def macroscopic(fr, fb):
            rr, rb = fr.sum(), fb.sum()
            f = fr + fb
            rho = rr + rb
            jx = f[1] - f[3] + f[5] - f[6] - f[7] + f[8]
            jy = f[2] - f[4] + f[5] + f[6] - f[7] - f[8]
            if ti.static(has_gravity):
                g = acceleration()
                jx += 0.5 * rho * g[0]
                jy += 0.5 * rho * g[1]
            return rr, rb, jx / rho, jy / rho

        @ti.func
        def extrapolate_psi(x, y):
            """Eq. 3.12.27: w-weighted mean of ψ over the fluid neighbours (neutral wetting)."""
            num, den = 0.0, 0.0
            for i in ti.static(range(1, 9)):
                ax, ay = x + EX[i], y + EY[i]
                if 0 <= ax < NX and 0 <= ay < NY:
                    sx, sy = wrap(ax, ay)
                    if solid[sx, sy] == 0 and 1 <= sx <= nx and 1 <= sy <= ny:
                        num += lattice.W[i] * psi_f[sx, sy]
                        den += lattice.W[i]
            return ti.select(den > 0, num / ti.max(den, 1e-30), 0.0)

        @ti.func
        def fluid_psi(x, y, fallback):
            """ψ at (x, y) wrapped; ``fallback`` where that node is solid."""
            sx, sy = wrap(x, y)
            return ti.select(solid[sx, sy] != 0, fallback, psi_f[sx, sy])

        @ti.func
        def linear_colour(psi):
            """artanh ψ, ψ kept within ±(1 − 1e-4): the colour field's tanh profile made linear
            in the distance to the interface."""
            v = ti.min(ti.max(psi, -1.0 + 1e-4), 1.0 - 1e-4)
            return 0.5 * ti.log((1.0 + v) / (1.0 - v))

        @ti.func
        def geometric_ghost(x, y, d):
            """Ding & Spelt (2007) value at the solid node (x, y) of a flat face with inward
            normal code d: ∂_n ψ = −cot θ_r |∂_t ψ| (θ_r through red), imposed on artanh ψ."""
            nx_, ny_ = 0, 0
            for k in ti.static(range(4)):
                if d == k + 1:
                    nx_, ny_ = NORMAL_CODES[k]
            fx, fy = wrap(x + nx_, y + ny_)  # first fluid node
            centre = psi_f[fx, fy]
            tx, ty = ny_ * ny_, nx_ * nx_  # tangent
            plus = linear_colour(fluid_psi(fx + tx, fy + ty, centre))
            minus = linear_colour(fluid_psi(fx - tx, fy - ty, centre))
            # imposed on the wall line, half-way between solid and first fluid node:
            # (φ_1 − φ_solid)/Δx = cot θ_r |φ_{+t} − φ_{−t}|/(2Δx) with φ = artanh ψ, which is
            # linear across a flat tanh interface, so that both differences are exact there
            # (on ψ itself the wider tangential difference under-reads the slope: 61.6° for 60°)
            # tanh(artanh ψ_1 + δ) by the addition formula: ψ_1 itself where δ = 0 (θ = 90°)
            t = ti.tanh(0.5 * wall_cot[x, y] * ti.abs(plus - minus))
            t = ti.min(ti.max(t, -1.0 + 1e-6), 1.0 - 1e-6)
            return (centre + t) / (1.0 + centre * t)

        @ti.func
        def solid_psi(x, y):
            """ψ of a solid node next to fluid: the wall value on a wetting face, else eq.
            3.12.27."""
            value = 0.0
            if ti.static(geometric):
                d = wall_dir[x, y]
                if d != 0:
                    value = geometric_ghost(x, y, d)
                else:
                    value = extrapolate_psi(x, y)
            else:
                value = extrapolate_psi(x, y)
            return value

        @ti.kernel
        def moments(src_r: ti.template(), src_b: ti.template()):
            ti.loop_config(serialize=serial)
            for x in range(1, nx + 1):  # parallel x, serial y: no index division (12 %)
                for y in range(1, ny + 1):
                    if ti.static(has_interior):
                        if solid[x, y] != 0:
                            continue
                    fr_in, fb_in = pulled(src_r, src_b, x, y)
                    if ti.static(len(closures) > 0):  # mass bookkeeping of the open sides
                        for k in ti.static(range(len(closures))):
                            if closures[k][0](x, y):
                                inflow, outflow = 0.0, 0.0
                                for i in ti.static(crossing[k][0]):
                                    inflow += fr_in[i] + fb_in[i]
                                for i in ti.static(crossing[k][1]):
                                    outflow += src_r[i, x, y] + src_b[i, x, y]
                                ti.atomic_add(open_flux[k, 0], ti.cast(inflow, ti.f64))
                                ti.atomic_add(open_flux[k, 1], ti.cast(outflow, ti.f64))
                    rr, rb, ux, uy = macroscopic(fr_in, fb_in)
                    rho_r_f[x, y] = rr
                    rho_b_f[x, y] = rb
                    ux_f[x, y] = ux
                    uy_f[x, y] = uy
                    psi_f[x, y] = colour.colour_field(rr, rb, rho_r0, rho_b0)
                    if ti.static(hermite):
                        qf = q_r * rr + q_b * rb
                        qx_f[x, y] = qf * ux
                        qy_f[x, y] = qf * uy
            if ti.static(has_interior):  # before the ring, whose periodic copies read them
                ti.loop_config(serialize=serial)
                for k in range(n_boundary_solids):
                    p = boundary_solids_f[k]
                    psi_f[p[0], p[1]] = solid_psi(p[0], p[1])
                    if ti.static(hermite):
                        qx_f[p[0], p[1]] = 0.0
                        qy_f[p[0], p[1]] = 0.0
            ti.loop_config(serialize=serial)
            for k in range(2 * (NX + NY)):  # ghost ring
                x, y = 0, 0
                if k < NX:
                    x, y = k, 0
                elif k < 2 * NX:
                    x, y = k - NX, NY - 1
                elif k < 2 * NX + NY:
                    x, y = 0, k - 2 * NX
                else:
                    x, y = NX - 1, k - 2 * NX - NY
                if solid[x, y] != 0:
                    psi_f[x, y] = solid_psi(x, y)
                    if ti.static(hermite):
                        qx_f[x, y] = 0.0
                        qy_f[x, y] = 0.0
                else:
                    sx, sy = wrap(x, y)  # periodic copy, or zero normal gradient (open side)
                    sx, sy = ti.min(ti.max(sx, 1), nx), ti.min(ti.max(sy, 1), ny)
                    psi_f[x, y] = psi_f[sx, sy]
                    if ti.static(hermite):
                        qx_f[x, y] = qx_f[sx, sy]
                        qy_f[x, y] = qy_f[sx, sy]

        @ti.kernel
        def collide(src_r: ti.template(), src_b: ti.template(), dst_r: ti.template(),
                    dst_b: ti.template()):
            ti.loop_config(serialize=serial)
            for x in range(1, nx + 1):
                for y in range(1, ny + 1):
                    if ti.static(has_interior):
                        if solid[x, y] != 0:
                            continue
                    fr_in, fb_in = pulled(src_r, src_b, x, y)
                    f = fr_in + fb_in
                    rr, rb = rho_r_f[x, y], rho_b_f[x, y]
                    ux, uy = ux_f[x, y], uy_f[x, y]
                    rho = rr + rb
                    psi = psi_f[x, y]
                    omega = colour.interface_omega(psi, omega_r, omega_b, delta, ti.select)
                    s_kin = lam * omega
                    s_q = s_kin
                    if ti.static(magic_q):  # Λ = (1/ω − ½)(1/s_q − ½) = 3/16
                        s_q = 1.0 / (0.5 + MAGIC / (1.0 / omega - 0.5))
                    s = (1.0, s_kin, s_kin, 1.0, s_q, 1.0, s_q, omega, omega)
                    mr = colour.equilibrium_moments(rr, alpha_r, ux, uy, hermite)
                    mb = colour.equilibrium_moments(rb, alpha_b, ux, uy, hermite)
                    source = [0.0] * 9
                    if ti.static(hermite):
                        dqx, _ = gradient(qx_f, x, y)
                        _, dqy = gradient(qy_f, x, y)
                        if ti.static(energy_source):
                            source[1] = 3.0 * (1.0 - 0.5 * s_kin) * (dqx + dqy)
                        source[7] = (1.0 - 0.5 * omega) * (dqx - dqy)
                    g = acceleration()
                    f = relax_moments(f, s, [mr[k] + mb[k] for k in ti.static(range(9))],
                                      has_gravity, guo_moments(rho * g[0], rho * g[1], ux, uy),
                                      source, source_moments)
                    cx, cy = gradient(psi_f, x, y)
                    cn = ti.sqrt(cx * cx + cy * cy)
                    if ti.static(has_reorientation):  # Xu 2017 / thesis eq. 3.12.28-3.12.32
                        if wet_flag[x, y] != 0 and cn > 1e-12:
                            t = wet_n[x, y]
                            d1 = (cx / cn - t[0]) ** 2 + (cy / cn - t[1]) ** 2
                            d2 = (cx / cn - t[2]) ** 2 + (cy / cn - t[3]) ** 2
                            first = d1 <= d2
                            cx = cn * ti.select(first, t[0], t[2])
                            cy = cn * ti.select(first, t[1], t[3])
                    if ti.static(has_tension):
                        a = amplitude(sigma, omega)
                        for i in ti.static(range(9)):
                            f[i] += perturbation_i(i, cx, cy, cn, a)
                    for i in ti.static(range(9)):
                        red = recoloured_red_i(i, f[i], rr, rb, cx, cy, cn, beta, phi_r, phi_b,
                                               direction_floor)
                        dst_r[i, x, y] = red
                        dst_b[i, x, y] = f[i] - red

        @ti.kernel
        def initialise(dst_r: ti.template(), dst_b: ti.template(), rr: ti.types.ndarray(),
                       rb: ti.types.ndarray(), ux: ti.types.ndarray(), uy: ti.types.ndarray()):
            """Stored populations whose streaming gives every fluid node the equilibrium of its
            initial ρ_r, ρ_b and u (each ``source_slot`` holds the population it streams into,
            at u − g/2 so that the Guo-shifted moments are u), so that the t = 0 moments and the
            first collision see the imposed state; slots no node reads keep their node's own."""
            for x, y in ti.ndrange(nx, ny):
                for i in ti.static(range(9)):
                    dst_r[i, x + 1, y + 1] = colour.equilibrium_i(i, rr[x, y], alpha_r, ux[x, y],
                                                                  uy[x, y], hermite)
                    dst_b[i, x + 1, y + 1] = colour.equilibrium_i(i, rb[x, y], alpha_b, ux[x, y],
                                                                  uy[x, y], hermite)
            for x, y in ti.ndrange((1, nx + 1), (1, ny + 1)):
                if solid[x, y] == 0:
                    u, v = ux[x - 1, y - 1], uy[x - 1, y - 1]
                    if ti.static(has_gravity):
                        g = acceleration()
                        u, v = u - 0.5 * g[0], v - 0.5 * g[1]
                    for i in ti.static(range(9)):
                        j, sx, sy = source_slot(i, x, y)
                        dst_r[j, sx, sy] = colour.equilibrium_i(i, rr[x - 1, y - 1], alpha_r, u,
                                                                v, hermite)
                        dst_b[j, sx, sy] = colour.equilibrium_i(i, rb[x - 1, y - 1], alpha_b, u,
                                                                v, hermite)

        self._moments, self._collide = moments, collide
        self.solid.from_numpy(mask)
        if open_sides:
            data = inlet_data(case, setup, self.units, NXP, NYP, nx, ny)
            self.open_data.from_numpy(data[..., :self._open_width].astype(self.np_real))
        if has_reorientation:
            flag, targets = wetting_targets(mask, angle_map, setup.red_is_fluid, nx, ny,
                                            self.periodic)
            self.wet_flag.from_numpy(flag)
            self.wet_n.from_numpy(targets.astype(self.np_real))
        if geometric:
            direction, cot = geometric_faces(mask, angle_map, setup.red_is_fluid, nx, ny,
                                             self.periodic)
            self.wall_dir.from_numpy(direction)
            self.wall_cot.from_numpy(cot.astype(self.np_real))
        self._initialise, self._rho0, self._padded = initialise, (rho_r0, rho_b0), (NXP, NYP)
        self.reset()

    def reset(self) -> None:
        """Back to the initial phases and velocity at t = 0 (kernels kept, controls kept)."""
        case, setup, nx, ny = self.case, self.setup, self.nx, self.ny
        x_second = second_fluid_fraction(case, nx, ny, self.units.dx)
        x_red = 1.0 - x_second if setup.red_is_fluid else x_second
        shape = np.ones((nx, ny))
        if case.initial_profile == "parabolic":
            eta = (np.arange(ny) + 0.5) / ny
            shape = shape * (4.0 * eta * (1.0 - eta))[None, :]
        ux0, uy0 = (self.units.velocity_to_lattice(v) * shape for v in case.initial_velocity)
        as_real = lambda a: np.ascontiguousarray(a, dtype=self.np_real)  # noqa: E731
        rho_r0, rho_b0 = self._rho0
        self._initialise(self.f[0][self._cur], self.f[1][self._cur], as_real(x_red * rho_r0),
                         as_real((1.0 - x_red) * rho_b0), as_real(ux0), as_real(uy0))
        self.steps, self.time = 0, 0.0
        self._set_ramp(0.0)
        self._move_inlet_spans()
        self._update_moments()
        self._fields_cache = None

    host_state = lattice_host_state  # checkpoint counters (taichi_flow.checkpoint)
    restore_host_state = restore_lattice_host_state

    def _write_inlet_data(self) -> None:
        """open_data: the inlet velocities times the live inlet_scale (phase map kept)."""
        data = inlet_data(self.case, self.setup, self.units, *self._padded, self.nx, self.ny)
        control = self.controls.get("inlet_scale")
        if control is not None:
            data[..., (0, 1, 3, 4)] *= control.value
        self.open_data.from_numpy(data[..., :self._open_width].astype(self.np_real))

    def _set_ramp(self, t: float) -> None:
        """The velocity sides' ramp factors at time t; ``_ramping`` while any is below 1."""
        if self._inlet_ramp is not None:
            self._ramping = load_side_ramps(self._inlet_ramp, self.case.boundaries, t, self.np_real)

    def set_control(self, name: str, value: float) -> None:
        """Change a live control (see taichi_flow.controls); the next step uses it."""
        update_control(self.controls, name, value)
        if name.startswith("gravity_"):
            acc = [self.controls[f"gravity_{a}"].value for a in "xy"]
            self._live_gravity[None] = [self.units.acceleration_to_lattice(a) for a in acc]
        else:  # inlet_scale: both phases' inlet velocities, the inlet phase map kept
            self._write_inlet_data()

    def _pair(self, which: int):
        return self.f[0][which], self.f[1][which]

    def _update_moments(self) -> None:
        """Macroscopic fields of the current populations (no time step: fluxes not counted)."""
        self._moments(*self._pair(self._cur))
        if self.open_sides:
            self.open_flux.fill(0.0)

    # -- stepping ------------------------------------------------------------------------
    def step(self, n: int = 1) -> None:
        """Advance n steps; macroscopic fields match the populations and every launch has finished
        on return (so that a GPU run's timings include its kernels)."""
        for _ in range(n):
            if self._ramping:  # the ramp factors of this step's inflow
                self._set_ramp((self.steps + 1) * self.dt)
            self._collide(*self._pair(self._cur), *self._pair(1 - self._cur))
            self._cur = 1 - self._cur
            self.steps += 1
            self._move_inlet_spans()
            self._moments(*self._pair(self._cur))
        self.time = self.steps * self.dt
        backend.synchronize()

    def _move_inlet_spans(self) -> None:
        """Disturbed inlets: the span at t = steps Δt, used by the closures of the moments
        (with the inflow bookkeeping) and of the next collision, which pull the same step."""
        for span, signal in self._disturbed.values():
            span[None] = [s / self.units.dx for s in signal.span_at(self.steps * self.dt)]

    def populations(self) -> tuple[np.ndarray, np.ndarray]:
        """Post-collision (red, blue) populations of the fluid nodes, shape (9, nx, ny)."""
        crop = np.s_[:, 1:self.nx + 1, 1:self.ny + 1]
        return tuple(f.to_numpy()[crop].astype(np.float64) for f in self._pair(self._cur))

    def set_populations(self, fr: np.ndarray, fb: np.ndarray) -> None:
        for field, arr in zip(self._pair(self._cur), (fr, fb), strict=True):
            full = field.to_numpy()
            full[:, 1:self.nx + 1, 1:self.ny + 1] = arr
            field.from_numpy(full.astype(self.np_real))
        self._update_moments()
        self._fields_cache = None

    # -- outputs -------------------------------------------------------------------------
    def lattice_fields(self) -> dict:
        """ρ_r, ρ_b, ρ, u, ψ and p (lattice units) on the fluid nodes, float64, cached per step."""
        if self._fields_cache is None or self._fields_cache[0] != self.steps:
            crop = np.s_[1:self.nx + 1, 1:self.ny + 1]
            out = {n: self.fields[n].to_numpy()[crop].astype(np.float64)
                   for n in ("rho_r", "rho_b", "ux", "uy", "psi")}
            for n in out:  # solid nodes hold no fluid
                out[n][self.interior_solid] = 0.0
            out["rho"] = out["rho_r"] + out["rho_b"]
            cs2r, cs2b = self.setup.cs2
            out["p"] = out["rho_r"] * cs2r + out["rho_b"] * cs2b
            self._fields_cache = (self.steps, out)
        return self._fields_cache[1]

    def steady_fields(self) -> dict:
        lf = self.lattice_fields()
        return {"rho": lf["rho"], "ux": lf["ux"], "uy": lf["uy"]}

    @property
    def work_per_step(self) -> int:
        return self.nx * self.ny

    # Least traffic of a node update (a fused step): both colours' 9 populations read and
    # written, the colour field written and read back once (2 x 2 x 9 + 2); two colours x two
    # (pull) slots.
    values_per_node = 38
    population_sets = 4

    @property
    def values_moved_per_node(self) -> int:
        """What this two-kernel step moves: collide pulls 18, reads the moment fields (ρ_r, ρ_b,
        u, ψ; + q with the Hermite correction) and writes 18; moments pulls the 18 again and
        writes the moment fields: 64 (68)."""
        moment_fields = len(self.fields)
        return 3 * 18 + 2 * moment_fields

    @property
    def population_shape(self) -> tuple[int, int, int]:
        return self.f[0][0].shape

    def fluid_fraction(self) -> np.ndarray:
        """Volume fraction of the case's ``fluid`` per node (1 there, 0 in ``second_fluid``)."""
        lf = self.lattice_fields()
        r0, b0 = self.setup.rho0
        a, b = lf["rho_r"] / r0, lf["rho_b"] / b0
        with np.errstate(invalid="ignore"):
            red = np.where(self.interior_solid, np.nan, a / (a + b))
        return red if self.setup.red_is_fluid else 1.0 - red

    @property
    def pressure_scale(self) -> float:
        """Pa per lattice pressure unit (ρ0 (Δx/Δt)²)."""
        return self.units.rho0 * self.units.velocity_scale**2

    def snapshot(self) -> dict:
        """Grid snapshot in SI units: ρ, gauge p, u and ``phase`` = volume fraction of fluid."""
        lf = self.lattice_fields()
        u, scale = self.units, self.pressure_scale
        vel = np.stack([lf["ux"], lf["uy"]], axis=-1) * u.velocity_scale
        return {"kind": "grid", "time": self.time, "step": self.steps,
                "origin": (0.5 * u.dx, 0.5 * u.dx), "spacing": (u.dx, u.dx),
                "reference_pressure": self.setup.pressure0 * scale,
                "walls": {side: getattr(self.case.boundaries, side).type == "wall"
                          for side in SIDES},
                "fields": {"rho": lf["rho"] * u.rho0,
                           "p": (lf["p"] - self.setup.pressure0) * scale, "u": vel,
                           "phase": self.fluid_fraction(),
                           **({"solid": self.interior_solid} if self.interior_solid.any()
                              else {})}}

    def diagnostics(self) -> dict:
        lf = self.lattice_fields()
        u = self.units
        speed2 = lf["ux"] ** 2 + lf["uy"] ** 2
        finite = bool(np.isfinite(lf["rho"]).all() and np.isfinite(speed2).all())
        umax = float(np.sqrt(speed2.max())) if finite else math.inf
        mass_r, mass_b = float(lf["rho_r"].sum()), float(lf["rho_b"].sum())
        mass_fluid, mass_second = (mass_r, mass_b) if self.setup.red_is_fluid else \
            (mass_b, mass_r)
        flux = {}
        if self.open_sides:
            f = self.open_flux.to_numpy()
            net = f[:, 0] - f[:, 1]
            kinds = [getattr(self.case.boundaries, s).type for s in self.open_sides]
            flux = {"mass_in": float(sum(v for v, k in zip(net, kinds, strict=True)
                                         if k == "velocity")),
                    "mass_out": float(-sum(v for v, k in zip(net, kinds, strict=True)
                                           if k == "pressure"))}
        return {"time": self.time, "step": self.steps, "mass": mass_r + mass_b,
                "mass_fluid": mass_fluid, "mass_second_fluid": mass_second, **flux,
                "kinetic_energy": float(0.5 * u.rho0 * (lf["rho"] * speed2).sum()
                                        * u.velocity_scale**2 * u.dx**2),
                "max_speed": umax * u.velocity_scale,
                "mach": float(self.local_mach().max()) if finite else math.inf,
                "min_density": float(min(lf["rho_r"][~self.interior_solid].min(),
                                         lf["rho_b"][~self.interior_solid].min()))
                if finite else math.nan, "finite": finite}

    def stability_problem(self) -> str | None:
        lf = self.lattice_fields()
        where = f"step {self.steps} (t = {self.time:.6g} s)"
        tau = self.setup.tau
        knobs = (f"τ_heavy = {tau[0]:.4g}, τ_light = {tau[1]:.4g}; raise lbm.resolution, lower "
                 "lbm.u_lattice or the density/viscosity ratio")
        dx = self.units.dx
        for name in ("rho_r", "rho_b", "ux", "uy"):
            bad = ~np.isfinite(lf[name])
            if bad.any():
                i, j = np.argwhere(bad)[0]
                return (f"{name} is NaN/Inf at {where}, first at node ({i}, {j}) (x = "
                        f"{(i + 0.5) * dx:.4g} m, y = {(j + 0.5) * dx:.4g} m); {knobs}")
        rho = np.where(self.interior_solid, np.inf, lf["rho"])
        rho_min = rho.min()
        if rho_min <= 0:
            i, j = np.unravel_index(np.argmin(rho), rho.shape)
            return f"negative density {rho_min:.4g} at node ({i}, {j}) at {where}; {knobs}"
        mach = self.local_mach()
        if mach.max() > self.case.lbm.max_mach:
            i, j = np.unravel_index(np.argmax(mach), mach.shape)
            return (f"Mach {mach.max():.3f} (local sound speed √(p/ρ)) > lbm.max_mach = "
                    f"{self.case.lbm.max_mach} at node ({i}, {j}) at {where}; {knobs}")
        return None

    def local_mach(self) -> np.ndarray:
        """|u| over the local sound speed √(p/ρ) = √(Σ_k ρ_k c_sk² / ρ) of the mixture."""
        lf = self.lattice_fields()
        fluid = ~self.interior_solid
        mach = np.zeros_like(lf["rho"])
        mach[fluid] = np.hypot(lf["ux"][fluid], lf["uy"][fluid]) / np.sqrt(
            lf["p"][fluid] / lf["rho"][fluid])
        return mach

    def describe(self) -> dict:
        s = self.setup
        # the case's colour_gradient keys first: derived values (the scaled β) override them
        return {**self.case.lbm.colour_gradient.model_dump(),
                "model": "colour_gradient", "nx": self.nx, "ny": self.ny, "dx": self.units.dx,
                "dt": self.units.dt, "density_ratio": s.rho0[0] / s.rho0[1],
                "heavy": "fluid" if s.red_is_fluid else "second_fluid",
                "alpha": list(s.alpha), "cs2": list(s.cs2), "tau": list(s.tau),
                "sigma_lattice": s.sigma, "beta": s.beta,
                "p0": s.pressure0 * self.pressure_scale,
                "gravity_lattice": list(s.gravity),
                "periodic": list(self.periodic),
                "walls": [side for side in SIDES
                          if getattr(self.case.boundaries, side).type == "wall"]}
