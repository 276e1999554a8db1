"""Periodic slug pipe (thesis §4.4.1): is annular flow a state the methods keep, and at which Re?

The thesis's Re 500 pipe ended annular (light core, liquid on both walls); from the bubbly start
this project's LBM ends in slug flow at every Re (slug-periodic-lbm-thesis-size.md). This script
starts cases/slug-periodic-re<Re>-<method>.yaml from a light core instead of the bubbles, with the
same 27.25 % gas, perturbed three ways, and tabulates what the analysis detects over time:

* varicose: a flat core 0.257 D thick with three R = 0.2 D bulges (the pipe's length / 3 apart);
* sinuous: a chain of 60 circles along y = D/2 + 0.12 D sin(2π x / (L/3)), its radius set so
  that the gas fraction is 27.25 % on the case's lattice (particle lattice for SPH);
* off-centre: a flat core 0.2725 D thick with 0.15 D of liquid under it and 0.5775 D above.

If a perturbed core breaks into bubbles the annular state is unstable at that Re; if it stays,
annular is a state the model keeps and the bubbly start's outcome is a matter of how the bubbles
coalesce. How a perturbation fares is read from the VTK snapshots: the core's centre line
y_c(x) (gas-weighted mean y of each column) and thickness, and the amplitude of their Fourier
mode of wavelength L/3 (the sinuous and varicose starts' mode), with the core's mean offset from
the axis. Reading the LBM's .vti needs the `vtk` package (pip install -e '.[bench]'); the SPH's
.vtu is read with meshio. Writes benchmarks/results/slug-periodic-annular-start<suffix>.{md,json}.

    python benchmarks/slug_periodic_annular_start.py [--method lbm] [--re 50 500]
                                                      [--starts varicose sinuous]
                                                      [--set lbm.resolution=40] [--out DIR]
                                                      [--runs RUN_DIR ...] [--suffix=-x]
"""

from __future__ import annotations

import argparse
import csv
import platform
import re
import time
import xml.etree.ElementTree as ET
from pathlib import Path

import meshio
import numpy as np
from slug_periodic import fmt, history, save

from taichi_flow.analysis.compare import load_run, speed_context
from taichi_flow.config import case_from_dict, load_case
from taichi_flow.geometry.box import FLUID
from taichi_flow.geometry.regions import second_fluid_fraction
from taichi_flow.simulation import run

ROOT = Path(__file__).resolve().parent.parent
RESULTS = ROOT / "benchmarks" / "results"
GAS = 0.2725  # thesis Fig. 4.36: light-phase fraction of the bubbly start
STARTS = ("varicose", "sinuous", "off-centre")


def core_regions(start: str, length: float, diameter: float, radius: float) -> list[dict]:
    """second_fluid.regions of a light core of the named start; radius: the sinuous chain's."""
    mid, wave = 0.5 * diameter, length / 3
    if start == "varicose":
        half = 0.1285 * diameter  # with the three bulges: 27.1 % gas on a fine grid
        return [{"shape": "box", "lower": [0.0, mid - half], "upper": [length, mid + half]}] + \
            [{"shape": "circle", "centre": [wave * (k + 0.5), mid], "radius": 0.2 * diameter}
             for k in range(3)]
    if start == "sinuous":
        xs = np.arange(60) * length / 60
        ys = mid + 0.12 * diameter * np.sin(2 * np.pi * xs / wave)
        return [{"shape": "circle", "centre": [float(x), float(y)], "radius": radius}
                for x, y in zip(xs, ys, strict=True)]
    if start == "off-centre":
        return [{"shape": "box", "lower": [0.0, 0.15 * diameter],
                 "upper": [length, (0.15 + GAS) * diameter]}]
    raise SystemExit(f"--starts: unknown start {start!r}; allowed: {', '.join(STARTS)}")


def core_case(method: str, reynolds: int, start: str, sets: list[str]):
    """The case with its bubbles replaced by the named core (gas fraction 27.25 %)."""
    data = load_case(ROOT / "cases" / f"slug-periodic-re{reynolds}-{method}.yaml",
                     sets).model_dump()
    data["name"] = f"slug-periodic-re{reynolds}-{method}-{start}-core"
    length, diameter = data["domain"]["size"]

    def case_with(radius: float):
        data["second_fluid"]["regions"] = core_regions(start, length, diameter, radius)
        return case_from_dict(data)

    if start != "sinuous":
        return case_with(0.0)
    lo, hi = 0.05 * diameter, 0.3 * diameter
    for _ in range(30):  # bisect the chain's radius for the gas fraction on the case's lattice
        mid = 0.5 * (lo + hi)
        if gas_fraction(case_with(mid), method) < GAS:
            lo = mid
        else:
            hi = mid
    return case_with(round(0.5 * (lo + hi), 7))


def gas_fraction(case, method: str) -> float:
    """Light-phase fraction of the case's start on its lattice (4 × 4 samples per node)."""
    length, diameter = case.domain.size
    ny = getattr(case, method).resolution
    dx = diameter / ny
    return float(second_fluid_fraction(case, round(length / dx), ny, dx).mean())


def run_row(directory: Path, method: str, reynolds: int, start: str) -> tuple[dict, dict]:
    """The fields every start script tabulates for a run (the analysis' final counts and their
    history from series.csv, speeds, size), and the run's summary."""
    s, series = load_run(directory)
    m = s.get("metrics", {})
    speed = s.get("mlups") or (s.get("particle_steps_per_s") or 0) / 1e6
    return {"method": method, "re": reynolds, "start": start, "t": s["simulated_time_s"],
            "status": s["status"],
            "regime": m.get("regime"), "light_regions": m.get("n_light_regions"),
            "taylor_bubbles": m.get("n_taylor_bubbles"), "counts": history(series),
            "regimes": regime_history(directory),
            "gas_over_liquid_speed": m.get("gas_over_liquid_speed"),
            "wall_s": s["wall_time_s"], "speed": speed, "speed_context": speed_context(s),
            "size": s["lbm"]["nx"] * s["lbm"]["ny"] if "lbm" in s else s["sph"]["fluid_particles"]
            }, s


def table_row(directory: Path, case, method: str, reynolds: int, start: str) -> dict:
    """A run's row: run_row's fields and the core's shape over the VTK snapshots."""
    row, s = run_row(directory, method, reynolds, start)
    row["shape"] = core_shape(directory, *case.domain.size, s.get("sph", {}).get("dp"))
    return row


def lattice_gas(path: Path):
    """Node centres x, y, the light-phase fraction gas[x, y] and the node spacing in y of an LBM
    .vti snapshot."""
    try:
        import vtk
        from vtk.util.numpy_support import vtk_to_numpy
    except ImportError:
        raise SystemExit("reading the LBM's .vti snapshots needs vtk: "
                         "pip install -e '.[bench]'") from None
    reader = vtk.vtkXMLImageDataReader()
    reader.SetFileName(str(path))
    reader.Update()
    image = reader.GetOutput()
    nx, ny = (n - 1 for n in image.GetDimensions()[:2])
    (x0, y0, _), (dx, dy, _) = image.GetOrigin(), image.GetSpacing()
    phase = vtk_to_numpy(image.GetCellData().GetArray("phase")).reshape(ny, nx).T
    gas = np.clip(1.0 - phase, 0.0, 1.0)  # phase 1 = the case's fluid (liquid)
    return x0 + (np.arange(nx) + 0.5) * dx, y0 + (np.arange(ny) + 0.5) * dy, gas, dy


def gas_columns(path: Path, length: float, columns: int, dp: float | None):
    """Column centres x, gas-weighted mean y and gas thickness of each column of a snapshot
    (.vti: lattice columns; .vtu: ``columns`` bins of particles of spacing ``dp``). A column
    without gas reads centre 0: the measure is meant for a core that spans the pipe (annular)."""
    if path.suffix == ".vti":
        x, y, gas, dy = lattice_gas(path)
        thickness = gas.sum(axis=1) * dy
        centre = (gas * y).sum(axis=1) / np.maximum(gas.sum(axis=1), 1e-300)
        return x, centre, thickness
    mesh = meshio.read(path)
    fluid = mesh.point_data["kind"] == FLUID
    gas = fluid & (mesh.point_data["phase"] < 0.5)
    xs, ys = mesh.points[gas, 0] % length, mesh.points[gas, 1]
    bins = np.linspace(0.0, length, columns + 1)
    count = np.histogram(xs, bins)[0]
    centre = np.histogram(xs, bins, weights=ys)[0] / np.maximum(count, 1)
    thickness = count * dp * dp / (length / columns)
    return 0.5 * (bins[1:] + bins[:-1]), centre, thickness


def core_shape(directory: Path, length: float, diameter: float, dp: float | None) -> list[dict]:
    """Per snapshot: time, mode-L/3 amplitudes of the core's centre line and of its half
    thickness [m], and the centre line's mean offset from the axis [m]."""
    pvd = directory / "vtk" / "fields.pvd"
    rows = []
    for item in ET.parse(pvd).getroot().iter("DataSet"):
        x, centre, thickness = gas_columns(pvd.parent / item.get("file"), length, 60, dp)
        wave = np.exp(-2j * np.pi * 3 * x / length)
        rows.append({"t": float(item.get("timestep")),
                     "sinuous": float(2 * abs(np.mean(centre * wave))),
                     "varicose": float(abs(np.mean(thickness * wave))),
                     "offset": float(np.mean(centre) - 0.5 * diameter)})
    return rows


def shape_text(shape: list[dict]) -> str:
    """Start / 1 s / end of the core's mode amplitudes and offset, in mm."""
    picks = [shape[0], min(shape, key=lambda r: abs(r["t"] - 1.0)), shape[-1]]
    return "; ".join(f"{r['t']:.3g} s: {1e3 * r['sinuous']:.2f} / {1e3 * r['varicose']:.2f} / "
                     f"{1e3 * r['offset']:+.2f}" for r in picks)


def decay_time(shape: list[dict]) -> float | None:
    """e-folding time [s] of the start's larger mode amplitude: −1 / slope of a least-squares
    fit of its log over the outputs where it is above 1 % of its start (None: no such mode)."""
    mode = max(("sinuous", "varicose"), key=lambda k: shape[0][k])
    start = shape[0][mode]
    kept = [(r["t"], np.log(r[mode])) for r in shape if r[mode] > 0.01 * start > 1e-6]
    if len(kept) < 3:
        return None if start <= 1e-4 else float("nan")
    slope = np.polyfit(*zip(*kept, strict=True), 1)[0]
    return float(-1.0 / slope)


def regime_history(directory: Path) -> str:
    """When the detected regime changes: "t: regime" at the first output of each new one (the
    text column that load_run leaves out)."""
    changes, last = [], None
    with (directory / "series.csv").open(newline="", encoding="utf-8") as fh:
        for r in csv.DictReader(fh):
            if r.get("regime") and r["regime"] != last:
                changes.append(f"{float(r['time']):.3g}: {r['regime']}")
                last = r["regime"]
    return ", ".join(changes) or "—"


def main() -> None:
    rows, args = sweep_starts(__doc__, STARTS, "slug-periodic-annular-start", "core", core_case,
                              table_row)
    write(rows, args)


def sweep_starts(doc: str, starts: tuple, out: str, tag: str, build_case, row_of):
    """The command line and run loop shared by the start scripts: runs
    ``build_case(method, Re, start, sets)`` for each Re × start into --out/re<Re>-<method>-<start>
    (or reads finished runs, case names …-re<Re>-<method>-<start>-<tag>, with --runs) and
    returns the rows ``row_of(directory, case, method, Re, start)`` and the arguments."""
    p = argparse.ArgumentParser(description=doc.splitlines()[0])
    p.add_argument("--method", choices=("lbm", "sph"), default="lbm")
    p.add_argument("--re", type=int, nargs="+", default=[50, 500])
    p.add_argument("--starts", nargs="+", default=list(starts), choices=starts)
    p.add_argument("--set", action="append", default=[])
    p.add_argument("--out", type=Path, default=ROOT / "runs" / out)
    p.add_argument("--runs", type=Path, nargs="+",
                   help=f"finished runs (case names …-re<Re>-<method>-<start>-{tag})")
    p.add_argument("--suffix", default="")
    args = p.parse_args()
    rows = []
    if args.runs:
        for d in args.runs:
            case = load_case(d / "case.yaml")
            found = re.search(rf"-re(\d+)-(lbm|sph)-(.+)-{tag}$", case.name)
            if found is None:
                raise SystemExit(f"{d}: case name {case.name!r} is not "
                                 f"…-re<Re>-<method>-<start>-{tag}")
            rows.append(row_of(d, case, found[2], int(found[1]), found[3]))
        return rows, args
    for reynolds in args.re:
        for start in args.starts:
            out = args.out / f"re{reynolds}-{args.method}-{start}"
            case = build_case(args.method, reynolds, start, args.set)
            run(case, out, overwrite=True, progress=False)
            rows.append(row_of(out, case, args.method, reynolds, start))
            r = rows[-1]
            print(f"{args.method} Re {reynolds} {start}: {r['regime']}, "
                  f"{r['light_regions']} light regions, counts {r['counts']}, "
                  f"{r['wall_s']:.0f} s", flush=True)
    return rows, args


def write(rows: list[dict], args) -> None:
    command = ("--runs " + " ".join(str(d) for d in args.runs)) if args.runs else \
        (f"--method {args.method} --re {' '.join(map(str, args.re))} "
         f"--starts {' '.join(args.starts)}"
         f"{''.join(' --set ' + s for s in args.set)}")
    lines = ["# Periodic slug pipe started from a light core: does it stay annular?\n",
             f"- date {time.strftime('%Y-%m-%d %H:%M')}, {platform.machine()}, 2 cores, command "
             f"`python benchmarks/slug_periodic_annular_start.py {command}"
             f"{' --suffix=' + args.suffix if args.suffix else ''}`",
             "- each row: cases/slug-periodic-re<Re>-<method>.yaml with the bubbles replaced by a "
             f"perturbed light core of the same {GAS:.2%} gas (starts in the script's "
             "docstring); regime and counts as the analysis detects them (analysis/slugs.py: "
             "annular = one light region spanning the pipe, liquid on both walls everywhere); "
             "core: the mode-L/3 amplitudes of the core's centre line (sinuous) and half "
             "thickness (varicose) and the centre line's mean offset from the axis, at the "
             "start, at 1 s and at the end (VTK snapshots); e-folding time of the start's "
             "larger mode (fit over the outputs above 1 % of its start; nan: fewer than 3 "
             "such outputs, i.e. gone within two outputs).",
             "", "| method | Re | start | t [s] | status | regime | light regions | Taylor bubbles "
             "| regime over time | counts over time (t: regions/Taylor) | core: sinuous / varicose "
             "amplitude / offset [mm] | e-folding time [s] | U_gas/U_liq | nodes / particles "
             "| wall [s] | MLUPS or 1e6 particle-steps/s |", "|" + "---|" * 17]

    for r in rows:
        lines.append(f"| {r['method']} | {r['re']} | {r['start']} | {r['t']:.3g} | {r['status']} | "
                     f"{r['regime']} | {r['light_regions']} | {r['taylor_bubbles']} | "
                     f"{r['regimes']} | {r['counts']} | {shape_text(r['shape'])} | "
                     f"{fmt(decay_time(r['shape']), '.3g')} | "
                     f"{fmt(r['gas_over_liquid_speed'])} | "
                     f"{r['size']} | {r['wall_s']:.0f} | {r['speed']:.3g} ({r['speed_context']}) |")
    save(RESULTS / f"slug-periodic-annular-start{args.suffix}", lines, rows)
    print("\n".join(lines))


if __name__ == "__main__":
    main()
