"""Inlet interface disturbance (geometry/disturbance.py) and outlets closed to backflow, for
both methods: the signal's statistics, the phase map each method injects while the span moves,
and that a blocked outlet never lets fluid in."""

import numpy as np
import pytest

from taichi_flow import backend
from taichi_flow.config import case_from_dict
from taichi_flow.config.loading import CaseError
from taichi_flow.config.schema import InterfaceDisturbance
from taichi_flow.geometry import INLET
from taichi_flow.geometry.disturbance import DisturbanceSignal


def _channel(method="lbm", left=None, right=None, **extra):
    """A 4 x 1 m two-phase channel (heavy below 0.5 m, light above) as in the Zou–He test."""
    data = {
        "name": "open-test", "method": method, "domain": {"size": [4.0, 1.0]},
        "fluid": {"density": 5.0, "viscosity": 0.02005},
        "second_fluid": {"density": 1.0, "viscosity": 0.050125,
                         "regions": [{"shape": "layer", "level": 0.5, "above": True}]},
        "surface_tension": 9.952e-4,
        "boundaries": {"left": left or {"type": "velocity", "velocity": [0.024, 0.0],
                                        "second_fluid_velocity": [0.004, 0.0],
                                        "second_fluid_span": [0.5, 1.0]},
                       "right": right or {"type": "pressure", "pressure": 0.0},
                       "bottom": {"type": "wall"}, "top": {"type": "wall"}},
        "time": {"t_end": 1.0}, "reference": {"velocity": 0.024, "length": 1.0},
        "lbm": {"resolution": 20, "tau": 1.19444}, "output": {"interval": 1.0}}
    data.update(extra)
    return case_from_dict(data)


def test_disturbance_has_the_requested_rms_band_and_keeps_edges_on_the_side_ends():
    spec = InterfaceDisturbance(amplitude=0.05, band=(0.5, 2.0), modes=8, seed=3)
    signal = DisturbanceSignal(spec, (0.8, 1.0), 1.0)
    t = np.arange(0.0, 400.0, 0.01)
    d = np.array([signal.offset(s) for s in t])
    assert np.sqrt(np.mean(d**2)) == pytest.approx(0.05, rel=0.02)
    spectrum = np.abs(np.fft.rfft(d)) ** 2
    freq = np.fft.rfftfreq(len(d), 0.01)
    inside = (freq >= 0.5 - 0.01) & (freq <= 2.0 + 0.01)
    assert spectrum[inside].sum() > 0.999 * spectrum.sum()
    lo, hi = zip(*(signal.span_at(s) for s in t[:500]), strict=True)
    assert np.ptp(lo) > 0.05 and set(hi) == {1.0}  # the edge on the top wall stays there
    again = DisturbanceSignal(spec, (0.8, 1.0), 1.0)
    assert again.offset(1.234) == signal.offset(1.234)  # reproducible from the seed


def test_lbm_disturbed_inlet_injects_the_moving_phase_map():
    from taichi_flow.lbm.two_phase import ColourGradientSolver

    backend.init(arch="cpu", precision="f64")
    left = {"type": "velocity", "velocity": [0.024, 0.0], "second_fluid_velocity": [0.004, 0.0],
            "second_fluid_span": [0.5, 1.0],
            "interface_disturbance": {"amplitude": 0.1, "band": [0.05, 0.2], "seed": 1}}
    solver = ColourGradientSolver(_channel(left=left))
    signal = next(iter(solver._disturbed.values()))[1]
    m0 = solver.diagnostics()["mass"]
    centres = np.arange(solver.ny) + 0.5  # node centres along the inlet, lattice units
    u = solver.units
    heavy_u, light_u = u.velocity_to_lattice(0.024), u.velocity_to_lattice(0.004)
    edges = []
    for _ in range(3):
        solver.step(150)
        lo, hi = (s / u.dx for s in signal.span_at(solver.steps * solver.dt))
        light = np.clip(np.minimum(centres + 0.5, hi) - np.maximum(centres - 0.5, lo), 0, 1)
        np.testing.assert_allclose(1.0 - solver.fluid_fraction()[0], light, atol=1e-9)
        np.testing.assert_allclose(solver.lattice_fields()["ux"][0],
                                   (1 - light) * heavy_u + light * light_u, rtol=1e-9)
        edges.append(lo)
    assert np.ptp(edges) > 0.5  # the interface moved by more than half a node
    d = solver.diagnostics()
    assert d["mass"] - m0 == pytest.approx(d["mass_in"] - d["mass_out"], rel=1e-9, abs=1e-9)


@pytest.mark.parametrize("backflow", ["allow", "block"])
def test_lbm_pressure_side_closed_to_backflow(backflow):
    """Left pressure below the right's: the fluid flows in through the right side unless that
    side blocks backflow, where u_x there never points into the domain."""
    from taichi_flow.lbm.two_phase import ColourGradientSolver

    backend.init(arch="cpu", precision="f64")
    case = _channel(left={"type": "pressure", "pressure": -1e-4},
                    right={"type": "pressure", "pressure": 0.0, "backflow": backflow})
    solver = ColourGradientSolver(case)
    solver.step(300)
    outlet = solver.lattice_fields()["ux"][-1]
    if backflow == "block":
        assert outlet.min() >= -1e-14
    else:
        assert outlet.mean() < -1e-4 * solver.units.velocity_to_lattice(1.0)


@pytest.mark.parametrize("backflow", ["allow", "block"])
def test_single_phase_lbm_pressure_side_closed_to_backflow(backflow):
    from taichi_flow.lbm.solver import LBMSolver

    backend.init(arch="cpu", precision="f64")
    data = {"name": "single-open", "method": "lbm", "domain": {"size": [2.0, 0.5]},
            "fluid": {"density": 1.0, "viscosity": 0.01},
            "boundaries": {"left": {"type": "pressure", "pressure": -1e-3},
                           "right": {"type": "pressure", "pressure": 0.0, "backflow": backflow},
                           "bottom": {"type": "wall"}, "top": {"type": "wall"}},
            "time": {"t_end": 1.0}, "reference": {"velocity": 0.01, "length": 0.5},
            "lbm": {"resolution": 20, "tau": 0.8}, "output": {"interval": 1.0}}
    solver = LBMSolver(case_from_dict(data))
    solver.step(300)
    outlet = solver.snapshot()["fields"]["u"][-1, 1:-1, 0]  # the corner nodes are the walls'
    if backflow == "block":
        assert outlet.min() >= -1e-14
    else:
        assert outlet.mean() < -1e-4


def test_sph_disturbed_inlet_buffer_follows_the_moving_span_row_by_row():
    from taichi_flow.sph.solver import SPHSolver

    backend.init(arch="cpu", precision="f64")
    left = {"type": "velocity", "velocity": [1.0, 0.0], "second_fluid_velocity": [1.2, 0.0],
            "second_fluid_span": [0.1, 0.2],
            "interface_disturbance": {"amplitude": 0.03, "band": [1.0, 2.0], "seed": 2}}
    case = case_from_dict({
        "name": "plug-disturbed", "method": "sph", "domain": {"size": [1.0, 0.2]},
        "fluid": {"density": 1.0, "viscosity": 0.01},
        "second_fluid": {"density": 0.5, "viscosity": 0.02,
                         "regions": [{"shape": "layer", "level": 0.1, "above": True}]},
        "initial_velocity": [1.0, 0.0],
        "boundaries": {"left": left, "right": {"type": "pressure", "pressure": 0.0},
                       "bottom": {"type": "wall", "slip": True},
                       "top": {"type": "wall", "slip": True}},
        "time": {"t_end": 0.5}, "reference": {"velocity": 1.0, "length": 0.2},
        "sph": {"resolution": 10}, "output": {"interval": 0.1}})
    solver = SPHSolver(case)
    moved = 0
    for _ in range(4):
        solver.step(60)
        st = solver.state
        kind, phase, x, wall_u, m = (st.numpy(k) for k in ("kind", "phase", "x", "wall_u", "m"))
        inlet = kind == INLET
        # every particle carries its phase's mass; inlet particles their phase's velocity
        masses = np.asarray(solver.setup.mass_phase)
        np.testing.assert_allclose(m, masses[phase])
        np.testing.assert_allclose(wall_u[inlet, 0], np.where(phase[inlet] == 1, 1.2, 1.0))
        # the whole buffer follows the span of now, row by row
        lo, _ = solver.disturbance.span_at(solver.time)
        np.testing.assert_array_equal(phase[inlet], (x[inlet, 1] >= lo).astype(int))
        moved += int(((phase[inlet] == 1) != (x[inlet, 1] >= 0.1)).sum())
    assert moved > 0  # the map differed from the static span at some point
    d = solver.diagnostics()
    assert np.isfinite(d["mass_in"]) and d["mass_in"] > 0


@pytest.mark.parametrize("change, message", [
    ({"right": {"type": "wall", "backflow": "block"}}, "boundaries.right.backflow"),
    ({"left": {"type": "velocity", "velocity": [0.024, 0.0],
               "interface_disturbance": {"amplitude": 0.01}}},
     "boundaries.left.interface_disturbance"),
    ({"left": {"type": "velocity", "velocity": [0.024, 0.0], "second_fluid_velocity":
               [0.004, 0.0], "second_fluid_span": [0.5, 1.0],
               "interface_disturbance": {"amplitude": 0.01, "band": [2.0, 1.0]}}},
     "interface_disturbance.band"),
])
def test_open_boundary_options_are_checked_before_any_kernel(change, message):
    with pytest.raises((CaseError, ValueError), match=message):
        _channel(**{k: v for k, v in change.items() if k not in ("left", "right")},
                 left=change.get("left"), right=change.get("right"))


@pytest.mark.parametrize("disturbed", [False, True])
def test_lbm_inlet_scale_control_scales_both_phases(disturbed):
    from taichi_flow.lbm.two_phase import ColourGradientSolver

    backend.init(arch="cpu", precision="f64")
    left = {"type": "velocity", "velocity": [0.024, 0.0], "second_fluid_velocity": [0.004, 0.0],
            "second_fluid_span": [0.5, 1.0]}
    if disturbed:
        left["interface_disturbance"] = {"amplitude": 0.1, "band": [0.05, 0.2]}
    solver = ColourGradientSolver(_channel(left=left), live=True)
    solver.step(20)
    before = solver.lattice_fields()["ux"][0].copy()
    solver.set_control("inlet_scale", 0.5)
    solver.step(1)
    if disturbed:  # the span moved by one step: compare at nodes that stayed one phase
        steady = (solver.fluid_fraction()[0] % 1.0 == 0.0)
        np.testing.assert_allclose(solver.lattice_fields()["ux"][0][steady], 0.5 * before[steady],
                                   rtol=1e-9)
    else:
        np.testing.assert_allclose(solver.lattice_fields()["ux"][0], 0.5 * before, rtol=1e-9)
