"""Checkpoints: a run's whole state in ``checkpoint.npz``, so ``taichi-flow run --resume RUN_DIR``
continues it bit for bit (same case, same backend precision; t_end may grow).

Solver state: every Taichi field reachable from the solver's attributes (backend.device_fields:
populations, particles, neighbour grid, accumulators) plus its host counters
(``solver.host_state()``); a field held only by a kernel's closure is not saved, so such fields
must be per-step scratch or fixed geometry (today: the RKL2 stage buffers, the LBM solid-node
list, the SPH neighbour list), which tests/test_checkpoint.py checks by resuming bit for bit.
Fields a solver names in ``checkpoint_optional`` may be absent (added after the checkpoint was
written, e.g. the SPH grid's run maximum of the neighbour count): they keep their start value.
Run state: what the run loop carries (diagnostics history, averaging windows, the writers' file
lists) as JSON, and its arrays. The file is written next to itself and renamed, so a run killed
while writing keeps the previous checkpoint.
"""

from __future__ import annotations

import json
import os
import zipfile
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from . import backend

FILENAME = "checkpoint.npz"
FORMAT = 1


class CheckpointError(ValueError):
    """The checkpoint is missing, unreadable or does not fit the solver of the case."""


@dataclass
class Checkpoint:
    meta: dict  # run state (JSON): step, time, solver host state, loop state
    device: dict[str, np.ndarray]  # Taichi fields by path
    arrays: dict[str, np.ndarray] = field(default_factory=dict)  # run-loop arrays by name


def capture(solver, meta: dict, arrays: dict[str, np.ndarray] | None = None) -> Checkpoint:
    """The solver's state now, with the run state ``meta`` and ``arrays``."""
    backend.synchronize()
    device = {path: f.to_numpy() for path, f in backend.device_fields(solver).items()}
    meta = {**meta, "format": FORMAT, "precision": backend.info().precision,
            "solver": solver.host_state()}
    return Checkpoint(meta=meta, device=device, arrays=dict(arrays or {}))


def write(path: Path | str, checkpoint: Checkpoint) -> Path:
    """Write ``checkpoint`` to ``path`` atomically (a temporary file renamed over it)."""
    path = Path(path)
    tmp = path.with_name(path.name + ".tmp")
    payload = {f"device/{k}": v for k, v in checkpoint.device.items()}
    payload.update({f"run/{k}": np.asarray(v) for k, v in checkpoint.arrays.items()})
    payload["meta"] = np.array(json.dumps(checkpoint.meta))
    try:
        with tmp.open("wb") as handle:
            np.savez(handle, **payload)
        os.replace(tmp, path)
    finally:
        tmp.unlink(missing_ok=True)
    return path


def read(path: Path | str) -> Checkpoint:
    path = Path(path)
    if not path.is_file():
        raise CheckpointError(f"no checkpoint at {path}: the run was made without "
                              "output.checkpoint_interval (set it to write one)")
    try:
        with np.load(path, allow_pickle=False) as data:
            meta = json.loads(str(data["meta"]))
            device = {k[7:]: data[k] for k in data.files if k.startswith("device/")}
            arrays = {k[4:]: data[k] for k in data.files if k.startswith("run/")}
    except (OSError, ValueError, KeyError, EOFError, zipfile.BadZipFile) as err:
        raise CheckpointError(f"{path} is not a readable checkpoint: {err}") from None
    if meta.get("format") != FORMAT:
        raise CheckpointError(f"{path} has checkpoint format {meta.get('format')!r}; this "
                              f"version reads format {FORMAT}")
    return Checkpoint(meta=meta, device=device, arrays=arrays)


def restore(solver, checkpoint: Checkpoint) -> None:
    """Load the checkpoint's fields and host state into ``solver`` (built from the same case)."""
    precision = backend.info().precision
    if checkpoint.meta["precision"] != precision:
        raise CheckpointError(f"the checkpoint was written with backend.precision = "
                              f"{checkpoint.meta['precision']}, this run uses {precision}")
    fields = backend.device_fields(solver)
    optional = set(getattr(solver, "checkpoint_optional", ()))  # newer than the checkpoint
    missing = sorted(set(fields) - set(checkpoint.device) - optional)
    extra = sorted(set(checkpoint.device) - set(fields))
    if missing or extra:
        raise CheckpointError("the checkpoint does not fit this case's solver: "
                              + "; ".join(f"{label}: {', '.join(names[:5])}" for label, names in
                                          (("fields it lacks", missing),
                                           ("fields the solver lacks", extra)) if names))
    for path, f in fields.items():
        if path not in checkpoint.device:  # an optional field: keeps the solver's start value
            continue
        values, shape = checkpoint.device[path], backend.field_array_shape(f)
        if values.shape != shape:
            raise CheckpointError(f"checkpoint field {path} has shape {values.shape}, the "
                                  f"solver's {shape}")
        f.from_numpy(values)
    solver.restore_host_state(checkpoint.meta["solver"])
