"""The one place that talks to ``ti.init``: architecture, precision, offline cache, threads.

Everything else imports ``taichi`` only for ``ti.kernel``/``ti.func``/``ti.field``; a fork such as
gstaichi can replace Taichi by changing this module alone.
"""

from __future__ import annotations

import os
import subprocess
import sys
from dataclasses import dataclass

import taichi as ti

ARCHS = ("auto", "cpu", "gpu")
PRECISIONS = ("f32", "f64")


@dataclass(frozen=True)
class BackendInfo:
    arch: str  # the architecture Taichi actually runs on ("x64", "arm64", "cuda", "vulkan", ...)
    requested: str
    precision: str
    threads: int | None

    @property
    def on_gpu(self) -> bool:
        return self.arch not in ("x64", "arm64")


_info: BackendInfo | None = None


def init(arch: str = "auto", precision: str = "f64", threads: int | None = None,
         debug: bool = False, random_seed: int = 0, quiet: bool = True) -> BackendInfo:
    """Initialise Taichi once per solver build (re-initialising drops every field and kernel)."""
    global _info
    if arch not in ARCHS:
        raise ValueError(f"arch must be one of {ARCHS}, got {arch!r}")
    if precision not in PRECISIONS:
        raise ValueError(f"precision must be one of {PRECISIONS}, got {precision!r}")
    fp = ti.f64 if precision == "f64" else ti.f32
    kwargs = dict(default_fp=fp, default_ip=ti.i32, offline_cache=True, debug=debug,
                  random_seed=random_seed, log_level=ti.WARN if quiet else ti.INFO)
    if threads:
        kwargs["cpu_max_num_threads"] = int(threads)
    # Not ti.gpu: its OpenGL probe segfaults on GPU-less machines (taichi 1.7.4). "auto" takes
    # CUDA only, since Vulkan may be a software rasteriser (mesa lavapipe) slower than the CPU.
    target = {"auto": [ti.cuda], "gpu": [ti.cuda, ti.vulkan], "cpu": ti.cpu}[arch]
    ti.init(arch=target, **kwargs)
    actual = ti.lang.impl.current_cfg().arch.name
    _info = BackendInfo(arch=actual, requested=arch, precision=precision, threads=threads)
    if arch == "gpu" and not _info.on_gpu:
        raise ValueError("backend.arch = 'gpu' but Taichi found no GPU backend (CUDA or Vulkan); "
                         "use backend.arch=cpu or auto")
    if actual == "vulkan" and precision == "f64":
        raise ValueError(
            "backend.precision = 'f64' is not supported on Vulkan: Taichi 1.7.4 packs its "
            "fields without alignment there, so an f64 field after an odd number of 4-byte "
            "elements overwrites the last element of a neighbouring field (taichi-dev/taichi "
            "#8803); use backend.precision=f32 (allowed: f32 on Vulkan, f32 or f64 on the CPU "
            "and CUDA)")
    if arch == "auto" and not quiet:
        print(f"taichi_flow: running on {actual}", flush=True)
    return _info


def info() -> BackendInfo:
    if _info is None:
        raise RuntimeError("taichi_flow.backend.init() has not been called")
    return _info


def serial_loops() -> bool:
    """True on a one-thread CPU run: kernels then run their loops on the calling thread
    (``ti.loop_config(serialize=True)``) rather than through Taichi's thread pool, whose
    hand-off costs 50-75 µs per parallel loop on this project's 2-core hosts even with one
    worker (measured, 2026-12-24) — a third of a 240 × 40 two-phase LBM step."""
    return _info is not None and not _info.on_gpu and _info.threads == 1


def synchronize() -> None:
    """Wait for every launched kernel (GPU launches are asynchronous): timings read after it."""
    ti.sync()


def f64_field(shape):
    """An f64 field (accumulators that keep f64 in f32 runs) in an SNode tree of its own, so that it
    is 8-byte aligned on every backend: Vulkan packs the root tree's fields without alignment
    (taichi-dev/taichi #8803), and a root f64 field after an odd number of 4-byte elements
    overwrites the last element of a neighbouring field."""
    shape = (shape,) if isinstance(shape, int) else tuple(shape)
    field, builder = ti.field(ti.f64), ti.FieldsBuilder()
    builder.dense(ti.axes(*range(len(shape))), shape).place(field)
    builder.finalize()
    return field


def real():
    """The Taichi float type of the current precision."""
    return ti.f64 if info().precision == "f64" else ti.f32


def numpy_real():
    import numpy as np

    return np.float64 if info().precision == "f64" else np.float32


def probe(code: str, timeout: float = 120.0) -> str | None:
    """The last line ``code`` prints, run in a fresh Python (a missing or broken GPU driver can
    abort the process instead of raising); None if it fails or prints nothing."""
    try:
        result = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                                timeout=timeout)
    except (OSError, subprocess.TimeoutExpired):
        return None
    lines = result.stdout.split()
    return lines[-1] if result.returncode == 0 and lines else None


def describe() -> dict:
    """Facts for `taichi-flow info` (no ti.init needed)."""
    return {"taichi": ".".join(map(str, ti.__version__)), "cores": os.cpu_count()}


def field_array_shape(field) -> tuple:
    """The shape of ``field.to_numpy()`` without copying the field."""
    if isinstance(field, ti.MatrixField):
        return tuple(field.shape) + ((field.n,) if field.ndim == 1 else (field.n, field.m))
    return tuple(field.shape)


def device_fields(root) -> dict:
    """Every Taichi field reachable from ``root`` through attributes, lists, tuples and dicts of
    taichi_flow objects, by dotted path (``state.x``, ``f.0.1``): the device state a checkpoint
    saves. A field reached twice is listed once, under its first path."""
    found, seen = {}, set()

    def walk(obj, path):
        if id(obj) in seen:
            return
        if isinstance(obj, ti.Field):
            seen.add(id(obj))
            found[path] = obj
            return
        if isinstance(obj, list | tuple):
            items = enumerate(obj)
        elif isinstance(obj, dict):
            items = obj.items()
        elif type(obj).__module__.startswith("taichi_flow.") and hasattr(obj, "__dict__"):
            seen.add(id(obj))
            items = vars(obj).items()
        else:
            return
        for key, value in items:
            walk(value, f"{path}.{key}" if path else str(key))

    walk(root, "")
    return found
