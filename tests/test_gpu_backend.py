"""The GPU backend gives the CPU's numbers: the same short runs (a two-phase LBM pipe with its slug
analysis, a multiphase SPH bubble with RKL2 viscous stages, an SPH inlet/outlet pipe with its
particle pool) on ``backend.arch: gpu`` and on the CPU, in f64 on CUDA and in f32 on Vulkan (Mesa's
software driver where the machine has no GPU; f64 is refused there, taichi-dev/taichi #8803).
Skipped where Taichi finds no GPU backend."""

from pathlib import Path

import pytest

from taichi_flow import backend
from taichi_flow.config.loading import load_case
from taichi_flow.simulation import run

CASES = Path(__file__).resolve().parents[1] / "cases"
_PROBE = "from taichi_flow import backend; print(backend.init(arch='gpu', precision='f32').arch)"


GPU_ARCH = backend.probe(_PROBE)  # in a subprocess: a broken driver can abort it
PRECISION = "f32" if GPU_ARCH == "vulkan" else "f64"
# relative and absolute tolerance of a metric. Measured on Mesa's Vulkan in f32 (2026-12-21): at
# most 3.5e-5 relative (the bubble's Laplace error) or 2.5e-7 absolute (the pipe's Δp/p0 of
# -0.0021, 1.2e-4 relative); f64 (CUDA, not yet run) is held to 1e-9 / 1e-12
TOLERANCE, FLOOR = (1e-4, 1e-6) if PRECISION == "f32" else (1e-9, 1e-12)
pytestmark = pytest.mark.skipif(GPU_ARCH is None, reason="Taichi found no GPU backend (CUDA or "
                                "Vulkan; apt-get install mesa-vulkan-drivers gives a software one)")


def _summary_on(arch: str, case_file: str, overrides: list[str], out: Path) -> dict:
    case = load_case(CASES / case_file, [f"backend.arch={arch}", f"backend.precision={PRECISION}",
                                         "output.frames=false", "output.vtk=false", *overrides])
    summary = run(case, out / arch, overwrite=True, progress=False).summary
    assert summary["status"] == "completed"
    return summary


def test_vulkan_refuses_f64(tmp_path):
    """f64 fields are misaligned on Taichi 1.7.4's Vulkan backend: a clear error, not bad data."""
    if GPU_ARCH != "vulkan":
        pytest.skip("the GPU backend here is not Vulkan")
    case = load_case(CASES / "static-bubble-1-1-sph.yaml", ["backend.arch=gpu",
                                                             "backend.precision=f64"])
    with pytest.raises(ValueError, match="backend.precision.*Vulkan.*8803"):
        run(case, tmp_path / "f64", progress=False)


@pytest.mark.parametrize("case_file, overrides", [
    ("slug-periodic-re50-quick-lbm.yaml", ["lbm.resolution=16", "time.t_end=0.1",
                                           "output.interval=0.05"]),
    ("static-bubble-1-100-sph.yaml", ["sph.resolution=16", "time.t_end=0.02"]),
    ("slug-inlet-outlet-re125-sph.yaml", ["sph.resolution=8", "time.t_end=0.01"]),
], ids=["lbm-two-phase-pipe", "sph-bubble-rkl2", "sph-inlet-outlet-pipe"])
def test_gpu_backend_reproduces_the_cpu_run(case_file, overrides, tmp_path):
    gpu = _summary_on("gpu", case_file, overrides, tmp_path)
    cpu = _summary_on("cpu", case_file, overrides, tmp_path)
    assert gpu["arch"] == GPU_ARCH and cpu["arch"] in ("x64", "arm64")
    assert gpu["steps"] == cpu["steps"] > 0
    compared = 0
    for name, value in cpu["metrics"].items():
        if isinstance(value, float) and not name.endswith("_per_s") and name != "mlups":
            # a lattice pair exactly κh apart (W = 0 there) counts as a neighbour on one backend
            # and not on the other: 46.3156 against 46.3125 in the inlet/outlet pipe
            floor = 0.01 if name == "mean_neighbours" else FLOOR
            assert gpu["metrics"][name] == pytest.approx(value, rel=TOLERANCE, abs=floor), name
            compared += 1
    assert compared >= 5
    for name in ("kinetic_energy", "max_speed"):
        assert gpu["diagnostics"][name] == pytest.approx(cpu["diagnostics"][name], rel=TOLERANCE)
