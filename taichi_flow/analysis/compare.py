"""Side-by-side comparison of two runs (thesis §4.4 compares LBM and SPH this way).

Reads each run directory's ``summary.json`` and ``series.csv`` and writes a markdown table of the
scalar metrics and run figures (``compare.md``) and overlays of the time series both runs have
(``compare.png``: holdup, phase velocities, kinetic energy, ...). Knows nothing about methods.
"""

from __future__ import annotations

import csv
import json
from pathlib import Path

import numpy as np

PLOTTED = ("holdup_probe", "holdup_mean", "u_gas", "u_liquid", "u_mixture", "n_light_regions",
           "dp", "kinetic_energy", "max_speed", "front_x", "bubble_tip", "spike_tip")
RUN_KEYS = ("case", "method", "status", "precision", "threads", "steps", "simulated_time_s",
            "wall_time_s", "mlups", "particle_steps_per_s")
ROOFLINE_KEYS = ("share", "roofline_mlups", "copy_bandwidth_gb_s", "share_of_moved")


def load_run(directory: Path) -> tuple[dict, dict[str, np.ndarray]]:
    directory = Path(directory)
    summary_path = directory / "summary.json"
    if not summary_path.is_file():
        raise FileNotFoundError(f"{directory}: no summary.json (not a finished run directory)")
    summary = json.loads(summary_path.read_text())
    series: dict[str, np.ndarray] = {}
    path = directory / "series.csv"
    if path.is_file():
        with path.open(newline="", encoding="utf-8") as fh:
            rows = list(csv.DictReader(fh))
        for key in rows[0].keys() if rows else ():
            try:
                series[key] = np.array([float(r[key]) if r[key] not in ("", "None") else np.nan
                                        for r in rows])
            except ValueError:
                continue  # text columns (regime)
    return summary, series


def speed_context(summary: dict) -> str:
    """What a run's speed figure is measured against: the share of its copy-bandwidth roofline
    (lattice runs, summary ``roofline``) or the mean neighbour count (particle runs)."""
    roof = summary.get("roofline")
    if roof and roof.get("share") is not None:
        return (f"{100 * roof['share']:.0f} % of the {roof['roofline_mlups']:.0f} MLUPS roofline"
                f" ({roof['copy_bandwidth_gb_s']:.1f} GB/s copy)")
    neighbours = (summary.get("metrics") or {}).get("mean_neighbours")
    return f"{neighbours:.1f} neighbours" if neighbours is not None else "—"


def _fmt(v) -> str:
    if isinstance(v, float):
        return f"{v:.4g}"
    return "—" if v is None else str(v)


def compare(run_a: Path, run_b: Path, out: Path) -> Path:
    """Write compare.md and compare.png for two run directories into ``out``; return the md."""
    (sa, ta), (sb, tb) = load_run(run_a), load_run(run_b)
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    label_a = f"{sa.get('case')} ({sa.get('method')})"
    label_b = f"{sb.get('case')} ({sb.get('method')})"
    lines = [f"# {label_a} vs {label_b}\n", f"- A: `{run_a}`", f"- B: `{run_b}`", "",
             "| quantity | A | B |", "|---|---|---|"]
    for key in RUN_KEYS:
        if key in sa or key in sb:
            lines.append(f"| {key} | {_fmt(sa.get(key))} | {_fmt(sb.get(key))} |")
    for key in ROOFLINE_KEYS:  # lattice runs: MLUPS against their own copy-bandwidth ceiling
        a, b = ((s.get("roofline") or {}).get(key) for s in (sa, sb))
        if a is not None or b is not None:
            lines.append(f"| roofline.{key} | {_fmt(a)} | {_fmt(b)} |")
    ma, mb = sa.get("metrics") or {}, sb.get("metrics") or {}
    for key in sorted(set(ma) | set(mb)):
        va, vb = ma.get(key), mb.get(key)
        if isinstance(va, list | dict) or isinstance(vb, list | dict):
            continue
        lines.append(f"| metrics.{key} | {_fmt(va)} | {_fmt(vb)} |")
    md = out / "compare.md"
    md.write_text("\n".join(lines) + "\n")
    common = [k for k in PLOTTED if k in ta and k in tb and "time" in ta and "time" in tb]
    if common:
        from matplotlib.backends.backend_agg import FigureCanvasAgg
        from matplotlib.figure import Figure

        cols = min(3, len(common))
        rows = -(-len(common) // cols)
        fig = Figure(figsize=(4.2 * cols, 3.2 * rows), layout="constrained")
        FigureCanvasAgg(fig)
        for k, key in enumerate(common):
            ax = fig.add_subplot(rows, cols, k + 1)
            ax.plot(ta["time"], ta[key], lw=1.1, label="A: " + label_a)
            ax.plot(tb["time"], tb[key], lw=1.1, ls="--", label="B: " + label_b)
            ax.set_xlabel("t [s]")
            ax.set_ylabel(key)
            ax.grid(alpha=0.3)
            if k == 0:
                ax.legend(fontsize=7)
        fig.savefig(out / "compare.png", dpi=100)
    return md
