"""SPH smoothing kernels in 2D (thesis Table 2.2): W(r, h) and F(r) = W'(r) / r.

With F, the kernel gradient is ∇_a W_ab = F(r_ab) x_ab, which points from a towards b (W' < 0)
and has no 1/r singularity. Each kernel is W = α_2 f(R) with R = r/h and support κh; the same
closed forms serve the Taichi functions and the numpy references used by tests and analysis.
"""

import math
import warnings
from dataclasses import dataclass

import numpy as np
import taichi as ti


@dataclass(frozen=True)
class KernelSpec:
    name: str
    support: float  # κ: W = 0 for r >= κh
    alpha: float  # 2D normalisation times h²


KERNELS = {
    "wendland_c2": KernelSpec("wendland_c2", 2.0, 7.0 / (4.0 * math.pi)),
    "cubic_spline": KernelSpec("cubic_spline", 2.0, 10.0 / (7.0 * math.pi)),
    "quintic_spline": KernelSpec("quintic_spline", 3.0, 7.0 / (478.0 * math.pi)),
}


def spec(name: str) -> KernelSpec:
    if name not in KERNELS:
        raise ValueError(f"unknown kernel {name!r}; allowed: {', '.join(KERNELS)}")
    return KERNELS[name]


def _shape(name, q, xp):
    """f(R) and f'(R)/R for R = q >= 0 (array module xp: numpy or ti.math via wrappers)."""
    if name == "wendland_c2":
        t = xp.maximum(1.0 - 0.5 * q, 0.0)
        t3 = t * t * t
        return t3 * t * (1.0 + 2.0 * q), -5.0 * t3
    if name == "cubic_spline":
        a = xp.maximum(2.0 - q, 0.0)
        b = xp.maximum(1.0 - q, 0.0)
        f = 0.25 * a * a * a - b * b * b
        # f'(R) = -3/4 (2-R)^2 + 3 (1-R)_+^2; divided by R in a form without 0/0 for R < 1
        inner = -3.0 + 2.25 * q
        outer = -0.75 * a * a / xp.maximum(q, 1.0)
        return f, xp.where(q < 1.0, inner, outer)
    a = xp.maximum(3.0 - q, 0.0)
    b = xp.maximum(2.0 - q, 0.0)
    c = xp.maximum(1.0 - q, 0.0)
    a2, b2, c2 = a * a, b * b, c * c
    f = a2 * a2 * a - 6.0 * b2 * b2 * b + 15.0 * c2 * c2 * c
    df = -5.0 * a2 * a2 + 30.0 * b2 * b2 - 75.0 * c2 * c2
    return f, df / xp.maximum(q, 1e-12)


def kernel_value(name: str, r, h: float):
    """W(r, h) in 2D (numpy)."""
    k = spec(name)
    f, _ = _shape(name, np.asarray(r, dtype=np.float64) / h, np)
    return k.alpha / h**2 * f


def kernel_gradient_factor(name: str, r, h: float):
    """F(r) = W'(r)/r in 2D (numpy); ∇_a W_ab = F x_ab."""
    k = spec(name)
    _, g = _shape(name, np.asarray(r, dtype=np.float64) / h, np)
    return k.alpha / h**4 * g


def _lattice_reach(name: str, h_over_dp: float) -> int:
    """Lattice sites (in Δp) beyond which the kernel support κh holds no neighbour."""
    return int(math.ceil(spec(name).support * h_over_dp)) + 1


def lattice_number_density(name: str, h_over_dp: float) -> float:
    """Σ_b W_ab Δp² on an infinite square lattice (self term included): Θ_lattice Δp²."""
    reach = _lattice_reach(name, h_over_dp)
    i, j = np.meshgrid(np.arange(-reach, reach + 1), np.arange(-reach, reach + 1))
    return float(kernel_value(name, np.hypot(i, j), h_over_dp).sum())


def lattice_neighbours(support_over_dp: float) -> int:
    """Sites of an infinite square lattice within κh of one of them, itself and those at exactly
    κh included (49 for κh = 4Δp): the neighbour count of a particle on the start lattice."""
    reach = int(math.ceil(support_over_dp))
    i, j = np.meshgrid(np.arange(-reach, reach + 1), np.arange(-reach, reach + 1))
    return int(np.count_nonzero(i * i + j * j <= support_over_dp**2 * (1 + 1e-9)))


def lattice_interface_delta(name: str, h_over_dp: float) -> float:
    """|n| Δp of the HA colour normal (sph/surface_tension.py) at a particle next to a flat
    interface between two rows of an infinite square lattice: Σ_{b beyond} F(r_ab) y_ab / Θ Δp²,
    the largest δ an interface on the initial lattice has (0.3403 for Wendland C2, h/Δp = 2)."""
    reach = _lattice_reach(name, h_over_dp)
    i, j = np.meshgrid(np.arange(-reach, reach + 1), np.arange(1, reach + 2))
    ring = kernel_gradient_factor(name, np.hypot(i, j), h_over_dp) * j
    return float(abs(ring.sum()) / lattice_number_density(name, h_over_dp))


# _shape is plain Python on purpose: Taichi traces it into the kernel like an inlined function, so
# numpy and Taichi share one copy of each formula. Taichi warns about every such call.
warnings.filterwarnings("ignore", message=r'.*Calling non-taichi function "_shape"')


class _TiMath:
    """The three array operations _shape needs, as Taichi expressions."""

    maximum = staticmethod(ti.max)

    @staticmethod
    def where(cond, a, b):
        return ti.select(cond, a, b)


def make_kernel(name: str, h: float):
    """Taichi functions (W(r), F(r)) for smoothing length h, constants folded at compile time."""
    k = spec(name)
    w_scale, f_scale, inv_h = k.alpha / h**2, k.alpha / h**4, 1.0 / h

    @ti.func
    def W(r):
        f, _ = _shape(name, r * inv_h, _TiMath)
        return w_scale * f

    @ti.func
    def F(r):
        _, g = _shape(name, r * inv_h, _TiMath)
        return f_scale * g

    return W, F
