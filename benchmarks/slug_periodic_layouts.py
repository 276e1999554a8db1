"""Periodic slug pipe (thesis §4.4.1): how the final state depends on the bubbly start's layout.

The thesis's Fig. 4.36 layout is lost; its LBM ended with three *identical* Taylor bubbles at
Re 10–100, which a layout drawn at random over the pipe cannot give, but a layout repeated three
times along it does (12 large and 9 small bubbles = 3 × (4 + 3)): the LBM keeps a repeated
state repeated (tests/test_colour_gradient.py). Such a pipe is, node for node, ``cells`` copies
of a pipe ``cells`` times shorter, so this script runs that short pipe (cases/slug-periodic-
re<Re>-lbm.yaml with length / cells, bubble counts / cells, bubble seeds (s, s + 1)) for each
seed and tabulates what the analysis detects at the end: light regions and Taylor bubbles per
cell (× cells for the whole pipe), regime, speed ratio. Writes
benchmarks/results/slug-periodic-layouts<suffix>.{md,json}.

    python benchmarks/slug_periodic_layouts.py [--re 50 100] [--seeds 1 3 5 7 9] [--cells 3]
                                               [--set time.t_end=10] [--out DIR]
                                               [--runs RUN_DIR ...] [--suffix=-x]
"""

from __future__ import annotations

import argparse
import csv
import json
import platform
import re
import time
from pathlib import Path

from slug_periodic import save

from taichi_flow.config import case_from_dict, load_case
from taichi_flow.simulation import run

ROOT = Path(__file__).resolve().parent.parent
RESULTS = ROOT / "benchmarks" / "results"


def cell_case(reynolds: int, seed: int, cells: int, sets: list[str]):
    """The thesis-size case's pipe, cells times shorter, with its bubbles drawn from seed."""
    data = load_case(ROOT / "cases" / f"slug-periodic-re{reynolds}-lbm.yaml", sets).model_dump()
    data["name"] = f"slug-periodic-re{reynolds}-lbm-cell{cells}-seed{seed}"
    length, diameter = data["domain"]["size"]
    data["domain"]["size"] = [round(length / cells, 12), diameter]
    for k, region in enumerate(data["second_fluid"]["regions"]):
        if region["shape"] != "bubbles" or region["count"] % cells:
            raise SystemExit(f"regions[{k}]: need bubbles with a count divisible by {cells}")
        region.update(count=region["count"] // cells, seed=seed + k, repeat=1)
    return case_from_dict(data)


def table_row(directory: Path, reynolds: int, seed: int, cells: int) -> dict:
    """A run's row from its summary.json (written also by a run stopped with Ctrl-C / kill,
    status interrupted) and the last row of its series.csv."""
    s = json.loads((directory / "summary.json").read_text())
    with (directory / "series.csv").open(newline="", encoding="utf-8") as fh:
        last = list(csv.DictReader(fh))[-1]
    return {"re": reynolds, "seed": seed, "t": s["simulated_time_s"], "status": s["status"],
            "regime": last["regime"], "light_regions": int(last["n_light_regions"]),
            "taylor_bubbles": int(last["n_taylor_bubbles"]),
            "bubble_speed_ratio": s["metrics"].get("bubble_speed_ratio"),
            "wall_s": s["wall_time_s"], "mlups": s.get("mlups"), "cells": cells,
            "nodes": s["lbm"]["nx"] * s["lbm"]["ny"]}


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--re", type=int, nargs="+", default=[50, 100])
    p.add_argument("--seeds", type=int, nargs="+", default=[1, 3, 5, 7, 9])
    p.add_argument("--cells", type=int, default=3)
    p.add_argument("--set", action="append", default=[])
    p.add_argument("--out", type=Path, default=ROOT / "runs" / "slug-periodic-layouts")
    p.add_argument("--runs", type=Path, nargs="+",
                   help="finished runs of such short pipes (case name with -re<Re>) to tabulate")
    p.add_argument("--suffix", default="")
    args = p.parse_args()
    rows = []
    if args.runs:
        for d in args.runs:
            case = load_case(d / "case.yaml")
            found = re.search(r"-re(\d+)", case.name)
            if found is None:
                raise SystemExit(f"{d}: case name {case.name!r} has no -re<Re> in it")
            reynolds = int(found[1])
            full = load_case(ROOT / "cases" / f"slug-periodic-re{reynolds}-lbm.yaml")
            cells = round(full.domain.size[0] / case.domain.size[0])
            rows.append(table_row(d, reynolds, case.second_fluid.regions[0].seed, cells))
    else:
        for reynolds in args.re:
            for seed in args.seeds:
                out = args.out / f"re{reynolds}-seed{seed}"
                run(cell_case(reynolds, seed, args.cells, args.set), out, overwrite=True,
                    progress=False)
                rows.append(table_row(out, reynolds, seed, args.cells))
                r = rows[-1]
                print(f"Re {reynolds} seed {seed}: {r['regime']}, {r['light_regions']} light "
                      f"regions, {r['taylor_bubbles']} Taylor bubbles per cell, "
                      f"{r['wall_s']:.0f} s", flush=True)
    write(rows, args)


def write(rows: list[dict], args) -> None:
    command = ("--runs " + " ".join(str(d) for d in args.runs)) if args.runs else \
        (f"--re {' '.join(map(str, args.re))} --seeds {' '.join(map(str, args.seeds))} "
         f"--cells {args.cells}{''.join(' --set ' + s for s in args.set)}")
    lines = ["# Periodic slug pipe (LBM): final state against the layout of the bubbly start\n",
             f"- date {time.strftime('%Y-%m-%d %H:%M')}, {platform.machine()}, 2 cores, command "
             f"`python benchmarks/slug_periodic_layouts.py {command}"
             f"{' --suffix=' + args.suffix if args.suffix else ''}`",
             "- each row: the pipe one cell long (the thesis-size pipe's length / cells, its "
             "bubble counts / cells, seeds (s, s + 1)); the whole pipe started from that layout "
             "repeated holds cells × these regions. Taylor bubble: a light region ≥ D long or "
             "of area-equivalent diameter ≥ 0.6 D (analysis/slugs.py), at the last output.", "",
             "| Re | seeds | t [s] | status | regime | light regions / cell "
             "| Taylor bubbles / cell | U_gas/U_mix | nodes | wall [s] | MLUPS |",
             "|" + "---|" * 11]

    def fmt(v, spec=".4g"):
        return "—" if v is None else (format(v, spec) if isinstance(v, float) else str(v))

    for r in rows:
        lines.append(f"| {r['re']} | {r['seed']}, {r['seed'] + 1} | {r['t']:.3g} | "
                     f"{r['status']} | {r['regime']} | {r['light_regions']} | "
                     f"{r['taylor_bubbles']} | {fmt(r['bubble_speed_ratio'])} | {r['nodes']} | "
                     f"{r['wall_s']:.0f} | {fmt(r['mlups'], '.3g')} |")
    lines.append("")
    for reynolds in sorted({r["re"] for r in rows}):
        mine = [r for r in rows if r["re"] == reynolds]
        one = sum(r["light_regions"] == 1 and r["taylor_bubbles"] == 1 for r in mine)
        with_small = sum(r["taylor_bubbles"] == 1 for r in mine) - one
        thesis = "annular" if reynolds >= 500 else "3 identical Taylor bubbles"
        lines.append(f"- Re {reynolds}: {one} of {len(mine)} layouts end as one Taylor bubble "
                     f"per cell, i.e. {mine[0]['cells']} identical Taylor bubbles in the whole "
                     f"pipe, {with_small} as one Taylor bubble per cell with smaller bubbles "
                     f"beside it (thesis: {thesis})")
    RESULTS.mkdir(exist_ok=True)
    stem = RESULTS / f"slug-periodic-layouts{args.suffix}"
    save(stem, lines, rows)
    print("\n".join(lines))


if __name__ == "__main__":
    main()
