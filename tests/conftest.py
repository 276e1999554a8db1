"""Shared helpers: small case dictionaries and a Taichi backend initialised per test."""

import copy
from pathlib import Path

import pytest

from taichi_flow import backend
from taichi_flow.config import case_from_dict, load_case

CASES = Path(__file__).resolve().parents[1] / "cases"

CAVITY = {
    "name": "cavity-test", "method": "lbm",
    "domain": {"size": [1.0, 1.0]},
    "fluid": {"density": 1000.0, "viscosity": 0.01},
    "boundaries": {"left": {"type": "wall"}, "right": {"type": "wall"},
                   "bottom": {"type": "wall"}, "top": {"type": "wall", "velocity": [1.0, 0.0]}},
    "time": {"t_end": 1.0},
    "reference": {"velocity": 1.0, "length": 1.0},
    "lbm": {"resolution": 16, "u_lattice": 0.1, "collision": "mrt"},
    "output": {"interval": 0.5},
}


def cavity_dict(**sections):
    """The test cavity with whole sections or keys replaced: cavity_dict(lbm={...})."""
    data = copy.deepcopy(CAVITY)
    for key, value in sections.items():
        if isinstance(value, dict) and isinstance(data.get(key), dict):
            data[key].update(value)
        else:
            data[key] = value
    return data


BUBBLE = {
    "name": "bubble-test", "method": "lbm",
    "domain": {"size": [1.0, 1.0]},
    "fluid": {"density": 5.0, "viscosity": 0.09095},
    "second_fluid": {"density": 1.0, "viscosity": 0.2274,
                     "regions": [{"shape": "circle", "centre": [0.5, 0.5], "radius": 0.25}]},
    "surface_tension": 1.88,
    "boundaries": {s: {"type": "periodic"} for s in ("left", "right", "bottom", "top")},
    "time": {"t_end": 0.01},
    "reference": {"velocity": 0.01, "length": 0.33},
    "lbm": {"resolution": 32, "tau": 1.5},
    "output": {"interval": 0.01},
}


def bubble_case(*overrides, **sections):
    """The test bubble (density ratio 5, periodic box), sections replaced, --set overrides."""
    data = {**BUBBLE, **sections}
    return case_from_dict(data, list(overrides))


def make_case(data, *overrides):
    return case_from_dict(data, list(overrides))


@pytest.fixture
def f64():
    backend.init(arch="cpu", precision="f64")


@pytest.fixture
def f32():
    backend.init(arch="cpu", precision="f32")


# the same cavity for SPH: shorter run, the sph block instead of lbm
SPH_CAVITY = {**{k: v for k, v in copy.deepcopy(CAVITY).items() if k != "lbm"},
              "name": "sph-test", "method": "sph", "time": {"t_end": 0.05},
              "sph": {"resolution": 20}, "output": {"interval": 0.025}}


def sph_case(*overrides, **sections):
    """The SPH test cavity with whole sections replaced and --set style overrides."""
    data = {k: (dict(v) if isinstance(v, dict) else v) for k, v in SPH_CAVITY.items()}
    data.update(sections)
    return case_from_dict(data, list(overrides))


def sph_solver(name, sets=()):
    """An SPHSolver (f64, CPU) of cases/<name> with --set style overrides."""
    from taichi_flow.sph.solver import SPHSolver

    case = load_case(CASES / name, list(sets))
    backend.init(arch="cpu", precision="f64")
    return SPHSolver(case)
