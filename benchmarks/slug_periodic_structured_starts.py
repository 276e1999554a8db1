"""Periodic slug pipe (thesis §4.4.1): the bubbly start's bubbles in structured layouts.

The thesis's Fig. 4.36 layout is lost; its LBM ended with three identical Taylor bubbles at
Re 10–100 and a perfectly symmetric annular core at Re 500. This script starts
cases/slug-periodic-re<Re>-<method>.yaml from the Fig. 4.36 bubbles (12 of R = 0.2 D, 9 of R/3)
placed in layouts repeated three times along the pipe (4 large + 3 small per third, so the
LBM keeps them repeated) and mirror-symmetric about the axis, and tabulates what the analysis
detects over time:

* pairs: per third two mirror pairs of large bubbles (x = L/12, L/4; y = D/2 ± 0.24 D), small
  ones on the axis at x = L/6 and as a mirror pair at x = 0, y = D/2 ± 0.3 D;
* train: the large bubbles in one row on the axis, L/12 apart (a film of 0.1 D between
  neighbours for the case's sizes), small ones as a mirror pair at x = L/6, y = D/2 ± 0.35 D
  (two per third instead of three, radius × √1.5 for the same gas);
* diamond: a mirror pair of large bubbles at x = L/12 (y = D/2 ± 0.22 D), two large on the
  axis at x = 0.575 L/3 and 0.825 L/3, small ones on the axis and as a mirror pair at x = 0;
* chain: all 21 bubbles touching in one row on the axis, L S L S L S L per third — for the
  case's sizes 12 · 2R + 9 · 2R/3 = 30 R = L exactly, so the Fig. 4.36 bubbles fill the pipe's
  length in a single row;
* chain-film: the chain with every radius less half a lattice spacing (a liquid film of one
  lattice spacing between neighbours; the gas fraction drops, column ``gas``).

Writes benchmarks/results/slug-periodic-structured-starts<suffix>.{md,json}.

    python benchmarks/slug_periodic_structured_starts.py [--method lbm] [--re 50 500]
                                                         [--starts pairs chain]
                                                         [--set lbm.resolution=40] [--out DIR]
                                                         [--runs RUN_DIR ...] [--suffix=-x]
"""

from __future__ import annotations

import platform
import time
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
from slug_periodic import fmt, save
from slug_periodic_annular_start import gas_fraction, lattice_gas, run_row, sweep_starts

from taichi_flow.config import case_from_dict, load_case

ROOT = Path(__file__).resolve().parent.parent
RESULTS = ROOT / "benchmarks" / "results"
STARTS = ("pairs", "train", "diamond", "chain", "chain-film")


def third_circles(start: str, third: float, diameter: float, spacing: float):
    """(x, y, r) of one third's bubbles; spacing: the case's lattice spacing (chain-film)."""
    big, mid = 0.2 * diameter, 0.5 * diameter
    small = big / 3
    if start == "pairs":
        return [(third * a, mid + s * 0.24 * diameter, big)
                for a in (0.25, 0.75) for s in (-1, 1)] + [(0.5 * third, mid, small)] + \
            [(0.0, mid + s * 0.3 * diameter, small) for s in (-1, 1)]
    if start == "train":
        return [(third * (k + 0.5) / 4, mid, big) for k in range(4)] + \
            [(0.5 * third, mid + s * 0.35 * diameter, small * 1.5 ** 0.5) for s in (-1, 1)]
    if start == "diamond":
        return [(0.25 * third, mid + s * 0.22 * diameter, big) for s in (-1, 1)] + \
            [(0.575 * third, mid, big), (0.825 * third, mid, big)] + \
            [(0.0, mid, small)] + [(0.0, mid + s * 0.3 * diameter, small) for s in (-1, 1)]
    if start in ("chain", "chain-film"):
        big = third / 10  # 4 large + 3 small diameters fill the third: 8 R + 2 R
        shrink = 0.5 * spacing if start == "chain-film" else 0.0
        circles, x = [], 0.0
        for radius in (big, big / 3) * 3 + (big,):
            circles.append((x + radius, mid, radius - shrink))
            x += 2 * radius
        return circles
    raise SystemExit(f"--starts: unknown start {start!r}; allowed: {', '.join(STARTS)}")


def structured_case(method: str, reynolds: int, start: str, sets: list[str]):
    """The case with its random bubbles replaced by the named layout, repeated three times."""
    data = load_case(ROOT / "cases" / f"slug-periodic-re{reynolds}-{method}.yaml",
                     sets).model_dump()
    data["name"] = f"slug-periodic-re{reynolds}-{method}-{start}-start"
    length, diameter = data["domain"]["size"]
    third = length / 3
    circles = third_circles(start, third, diameter, diameter / data[method]["resolution"])
    data["second_fluid"]["regions"] = [
        {"shape": "circle", "centre": [round((x + j * third) % length, 9), round(y, 9)],
         "radius": round(r, 9)} for j in range(3) for x, y, r in circles]
    return case_from_dict(data)


def asymmetry(directory: Path) -> tuple[float, float] | None:
    """Largest |gas(x, y) − gas(x, D − y)| and |gas(x, y) − gas(x + L/3, y)| over the last LBM
    snapshot: how far the end state is from mirror-symmetric and from three identical thirds
    (None for SPH's particles)."""
    pvd = directory / "vtk" / "fields.pvd"
    last = list(ET.parse(pvd).getroot().iter("DataSet"))[-1].get("file")
    if not last.endswith(".vti"):
        return None
    gas = lattice_gas(pvd.parent / last)[2]
    third = gas.shape[0] // 3
    return (float(np.abs(gas - gas[:, ::-1]).max()),
            float(np.abs(gas - np.roll(gas, third, axis=0)).max()) if 3 * third == gas.shape[0]
            else float("nan"))


def table_row(directory: Path, case, method: str, reynolds: int, start: str) -> dict:
    """A run's row: the start scripts' run_row, the start's gas fraction and the end state's
    asymmetry."""
    row, summary = run_row(directory, method, reynolds, start)
    return {**row, "gas": gas_fraction(case, method), "asymmetry": asymmetry(directory),
            "bubble_speed_ratio": summary.get("metrics", {}).get("bubble_speed_ratio")}


def asymmetry_text(pair) -> str:
    return "—" if pair is None else f"{pair[0]:.1e} / {pair[1]:.1e}"


def main() -> None:
    rows, args = sweep_starts(__doc__, STARTS, "slug-periodic-structured-starts", "start",
                              structured_case, table_row)
    write(rows, args)


def write(rows: list[dict], args) -> None:
    command = ("--runs " + " ".join(str(d) for d in args.runs)) if args.runs else \
        (f"--method {args.method} --re {' '.join(map(str, args.re))} "
         f"--starts {' '.join(args.starts)}"
         f"{''.join(' --set ' + s for s in args.set)}")
    lines = ["# Periodic slug pipe started from structured bubbly layouts\n",
             f"- date {time.strftime('%Y-%m-%d %H:%M')}, {platform.machine()}, 2 cores, command "
             f"`python benchmarks/slug_periodic_structured_starts.py {command}"
             f"{' --suffix=' + args.suffix if args.suffix else ''}`",
             "- each row: cases/slug-periodic-re<Re>-<method>.yaml with the random bubbles "
             "replaced by the named layout (the script's docstring), repeated three times along "
             "the pipe and mirror-symmetric about its axis; gas: the start's light-phase "
             "fraction on the run's lattice (thesis 27.25 %); regime and counts as the analysis "
             "detects them (analysis/slugs.py: annular = one light region spanning the pipe, "
             "liquid on both walls everywhere); asymmetry (LBM): the largest |Δ gas fraction| "
             "at a node between the last snapshot and its mirror image about the axis / its "
             "copy shifted by a third of the pipe (0: perfectly symmetric / three identical "
             "thirds).",
             "", "| method | Re | start | gas | t [s] | status | regime | light regions "
             "| Taylor bubbles | regime over time | counts over time (t: regions/Taylor) "
             "| asymmetry mirror / third | bubble / mixture speed | U_gas/U_liq "
             "| nodes / particles | wall [s] | MLUPS or 1e6 particle-steps/s |", "|" + "---|" * 17]
    for r in rows:
        lines.append(f"| {r['method']} | {r['re']} | {r['start']} | {r['gas']:.2%} | {r['t']:.3g} "
                     f"| {r['status']} | {r['regime']} | {r['light_regions']} "
                     f"| {r['taylor_bubbles']} | {r['regimes']} | {r['counts']} "
                     f"| {asymmetry_text(r['asymmetry'])} "
                     f"| {fmt(r['bubble_speed_ratio'])} | {fmt(r['gas_over_liquid_speed'])} "
                     f"| {r['size']} | {r['wall_s']:.0f} "
                     f"| {r['speed']:.3g} ({r['speed_context']}) |")
    save(RESULTS / f"slug-periodic-structured-starts{args.suffix}", lines, rows)
    print("\n".join(lines))


if __name__ == "__main__":
    main()
