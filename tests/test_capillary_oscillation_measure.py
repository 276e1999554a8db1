"""The square-drop benchmark's measures (benchmarks/capillary_oscillation.py): the n = 4 shape
mode of a square is −3/7 (∫(x⁴ − 6x²y² + y⁴) / ∫(x² + y²)² over a square), 0 for a disc, the
same from particles and from a node field; the period and damping of a damped cosine come
back."""

import importlib.util
from pathlib import Path

import numpy as np
import pytest

SCRIPT = Path(__file__).resolve().parent.parent / "benchmarks" / "capillary_oscillation.py"


@pytest.fixture(scope="module")
def bench():
    spec = importlib.util.spec_from_file_location("capillary_oscillation", SCRIPT)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def _lattice(n=200, length=0.1):
    dx = length / n
    x = (np.arange(n) + 0.5) * dx
    gx, gy = np.meshgrid(x, x, indexing="ij")
    return gx, gy, dx


def _particles(inside):
    gx, gy, dx = _lattice()
    fluid_phase = np.where(inside(gx, gy), 0.0, 1.0)  # snapshot phase: 1 = fluid, 0 = second
    return {"kind": "particles", "positions": np.stack([gx.ravel(), gy.ravel()], axis=1),
            "fields": {"phase": fluid_phase.ravel(), "kind": np.zeros(gx.size, dtype=int)}}


def _grid(inside):
    gx, gy, dx = _lattice()
    return {"kind": "grid", "origin": (0.5 * dx, 0.5 * dx), "spacing": (dx, dx),
            "fields": {"phase": np.where(inside(gx, gy), 0.0, 1.0)}}


def square(x, y):
    return (np.abs(x - 0.05) < 0.02) & (np.abs(y - 0.05) < 0.02)


def disc(x, y):
    return (x - 0.05) ** 2 + (y - 0.05) ** 2 < 0.0226**2


def test_square_mode_is_minus_three_sevenths(bench):
    for snapshot in (_particles(square), _grid(square)):
        assert bench.mode_amplitude(snapshot) == pytest.approx(-3.0 / 7.0, abs=2e-3)


def test_disc_has_no_square_mode(bench):
    for snapshot in (_particles(disc), _grid(disc)):
        assert abs(bench.mode_amplitude(snapshot)) < 0.01


@pytest.mark.parametrize("gamma", [3.0, 6.0, 10.0])
def test_period_and_damping_of_a_damped_cosine(bench, gamma):
    """On the benchmark's record (0.2 s sampled every 0.5 ms) γ comes out 0.23–0.31 1/s low,
    the bias its docstring states (the late mean is not the offset)."""
    t = np.arange(1, 401) * 5e-4
    period = 0.045
    signal = 0.4 * np.exp(-gamma * t) * np.cos(2 * np.pi * t / period) + 0.01
    measured_period, measured_gamma = bench.period_and_damping(t, signal)
    assert measured_period == pytest.approx(period, rel=0.01)
    assert -0.35 < measured_gamma - gamma < -0.15
