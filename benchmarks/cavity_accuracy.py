"""Lid-driven cavity: error against Ghia (1982) vs resolution and run time (thesis §4.3.1).

Runs the shipped cavity cases of one method (LBM: MRT, U_lid = 0.1 l.u.; SPH: Hu & Adams WCSPH,
h/Δp = 2) at 50², 100², 200², prints the relative L2 errors of u on x = 0.5 and v on y = 0.5, their
observed convergence orders and the wall time of each run, writes the run-time-vs-error table to
benchmarks/results/cavity-<method>-time-vs-error.md and the centreline profiles against Ghia to
benchmarks/results/cavity-ghia-<method>.png. With three resolutions it also extrapolates the two
finest grids' profiles to N → ∞ (Richardson, observed order), reports that limit's error against
Ghia and writes it to cavity-<method>-limit.json; --against such a file adds each run's error
against that converged profile (e.g. SPH against the LBM's limit).

    python benchmarks/cavity_accuracy.py [--method lbm|sph] [--re 100 1000]
                                         [--resolutions 50 100 200] [--set key=value ...]
                                         [--suffix=-re1000] [--against LIMIT.json]
"""

from __future__ import annotations

import argparse
import json
import platform
import time
from pathlib import Path

import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure
from slug_periodic import save

from taichi_flow.analysis.cavity import run_cavity
from taichi_flow.analysis.metrics import (
    centreline,
    convergence_order,
    ghia_errors,
    ghia_profiles,
    profile_errors,
    richardson_profiles,
    self_convergence_order,
)
from taichi_flow.analysis.references import ghia_u, ghia_v

RESULTS = Path(__file__).parent / "results"
UNITS = {"lbm": ("MLUPS", "τ"), "sph": ("M particle-steps/s", "Δt [s]")}
TITLES = {"lbm": "LBM, MRT, U_lid = 0.1 l.u.",
          "sph": "SPH, Hu & Adams WCSPH, h/Δp = 2, Wendland C2, kernel-gradient correction"}
THESIS = {"lbm": "thesis: LBM L2 ≤ 0.025 at Re 100 and ≈ 0.07 at Re 1000 (200²); Re 1000 "
                 "unstable at 50².",
          "sph": "thesis: SPH L2 ≲ 0.06 at Re 100 and ≈ 0.16 at Re 1000 (200²); issue 3 targets "
                 "≤ 0.03 and ≤ 0.08."}


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--method", choices=("lbm", "sph"), default="lbm")
    p.add_argument("--re", type=int, nargs="+", default=[100, 1000])
    p.add_argument("--resolutions", type=int, nargs="+", default=[50, 100, 200])
    p.add_argument("--set", action="append", default=[], help="extra case overrides")
    p.add_argument("--suffix", default="", help="appended to the result file names")
    p.add_argument("--against", type=Path, help=(
        "a *-limit.json of an earlier run (e.g. the LBM's Richardson limit): each run's L2 "
        "against that converged profile is added to the table"))
    args = p.parse_args()
    RESULTS.mkdir(exist_ok=True)
    rows, profiles, limits = [], {}, {}
    against = json.loads(args.against.read_text()) if args.against else {}
    for re in args.re:
        errs_u, errs_v = [], []
        for n in args.resolutions:
            s = run_cavity(re, n, args.set, method=args.method)
            m = s["metrics"]
            errs_u.append(m["ghia_l2_u"])
            errs_v.append(m["ghia_l2_v"])
            profiles[(re, n)] = s["snapshot"]
            speed, extra = (s["mlups"], s["lbm"]["tau"]) if args.method == "lbm" else \
                (s["particle_steps_per_s"] / 1e6, s["sph"]["dt"])
            rows.append((re, n, s["status"], s["steps"], s["simulated_time_s"], s["wall_time_s"],
                         speed, m["ghia_l2_u"], m["ghia_l2_v"],
                         m["ghia_l2_u_without_doubtful"], m["ghia_l2_v_without_doubtful"],
                         extra))
            print(f"Re {re:5d}  {n:4d}²  {s['status']:9s} steps {s['steps']:7d}  "
                  f"wall {s['wall_time_s']:7.1f} s  {speed:6.2f} {UNITS[args.method][0]}  "
                  f"L2 u {m['ghia_l2_u']:.4f}  v {m['ghia_l2_v']:.4f}  "
                  f"{UNITS[args.method][1]} {extra:.4g}", flush=True)
            if str(re) in against:
                rows.append(against_row(re, n, s["snapshot"], against[str(re)], args.against))
        if len(args.resolutions) > 1:
            ou = convergence_order(args.resolutions, errs_u)
            ov = convergence_order(args.resolutions, errs_v)
            print(f"Re {re}: observed order vs Ghia u {ou:.2f}, v {ov:.2f} over "
                  f"{args.resolutions}")
            rows.append((re, "order vs Ghia", "", "", "", "", "", ou, ov, "", "", ""))
        if len(args.resolutions) == 3:
            su, sv = self_convergence_order([profiles[(re, n)] for n in args.resolutions],
                                            args.resolutions, re)
            print(f"Re {re}: self-convergence order (successive-grid differences at the Ghia "
                  f"points) u {su:.2f}, v {sv:.2f}")
            rows.append((re, "self-convergence order", "", "", "", "", "", su, sv, "", "", ""))
            extra_rows, limit = extrapolated_rows(
                re, args.resolutions[1:], [profiles[(re, n)] for n in args.resolutions[1:]],
                {"u": su, "v": sv}, args.method)
            rows += extra_rows
            if limit:
                limits[str(re)] = limit
    write_table(rows, args)
    if limits:
        path = RESULTS / f"cavity-{args.method}{args.suffix}-limit.json"
        path.write_text(json.dumps(limits))
        print(f"wrote {path}")
    plot(profiles, args)


def against_row(re, n, snapshot, limit, path) -> tuple:
    """Row: L2 of one run's profiles at the Ghia points against another run's N → ∞ limit."""
    err = profile_errors(ghia_profiles(snapshot, re, 1.0, 1.0), limit)
    print(f"Re {re} {n}² vs {path.name} (limit of {limit['method']} "
          f"{'²/'.join(map(str, limit['resolutions']))}²): L2 u {err['u']:.4f}, v {err['v']:.4f}")
    return (re, f"{n}² vs {limit['method'].upper()} N→∞", "", "", "", "", "", err["u"],
            err["v"], "", "", "")


def extrapolated_rows(re, resolutions, snapshots, orders, method
                      ) -> tuple[list[tuple], dict]:
    """Rows for the Richardson limit N → ∞ of the two finest grids (observed orders): its L2
    against Ghia, i.e. how far a converged solution of this method lies from Ghia's table, and
    the finest grid's estimated discretisation error (its L2 against that limit); and the limit
    (profiles at the interior Ghia points, for --against)."""
    if not all(q > 0.0 for q in orders.values()):
        print(f"Re {re}: no Richardson limit (observed orders {orders} not all positive)")
        return [], {}
    coarse, fine = (ghia_profiles(s, re, 1.0, 1.0) for s in snapshots)
    limit = richardson_profiles(coarse, fine, resolutions[1] / resolutions[0], orders)
    vs_ghia = ghia_errors(None, re, 1.0, 1.0, profiles=limit)
    finest = profile_errors(fine, limit)
    print(f"Re {re}: Richardson limit of {resolutions[0]}²/{resolutions[1]}² vs Ghia: L2 u "
          f"{vs_ghia['ghia_l2_u']:.4f}, v {vs_ghia['ghia_l2_v']:.4f}; {resolutions[1]}² vs "
          f"that limit: u {finest['u']:.4f}, v {finest['v']:.4f}")
    rows = [(re, f"N→∞ (Richardson {resolutions[0]}²/{resolutions[1]}²) vs Ghia", "", "", "",
             "", "", vs_ghia["ghia_l2_u"], vs_ghia["ghia_l2_v"],
             vs_ghia["ghia_l2_u_without_doubtful"], vs_ghia["ghia_l2_v_without_doubtful"], ""),
            (re, f"{resolutions[1]}² vs N→∞", "", "", "", "", "", finest["u"], finest["v"],
             "", "", "")]
    return rows, {"method": method, "resolutions": list(resolutions), "orders": orders,
                  **{k: limit[k].tolist() for k in ("u", "v")}}


def write_table(rows, args) -> None:
    speed, extra = UNITS[args.method]
    head = (f"| Re | N | status | steps | t [s] | wall [s] | {speed} | L2 u | L2 v "
            f"| L2 u (no †) | L2 v (no †) | {extra} |\n|" + "---|" * 12)
    lines = [f"# Lid-driven cavity ({TITLES[args.method]}): run time vs error\n",
             f"- date {time.strftime('%Y-%m-%d %H:%M')}, "
             f"{platform.processor() or platform.machine()}, command "
             f"`python benchmarks/cavity_accuracy.py {' '.join(sys_args(args))}`",
             "- L2 = relative discrete L2 at the interior Ghia points (project definition, "
             "spec seed-cases §3.5); † = Ghia's two doubtful table entries left out; order = "
             "least-squares slope of log L2 vs log N; N→∞ = Richardson limit of the two finest "
             "grids' profiles at the Ghia points with the observed self-convergence order (its "
             "L2 vs Ghia is what a converged solution of this method scores; the next row is "
             "the finest grid's estimated discretisation error).",
             f"- {THESIS[args.method]}", "", head]
    for r in rows:
        lines.append("| " + " | ".join(fmt(v) for v in r) + " |")
    stem = RESULTS / f"cavity-{args.method}{args.suffix}-time-vs-error"
    save(stem, lines, rows)


def sys_args(args):
    out = ["--method", args.method, "--re", *map(str, args.re),
           "--resolutions", *map(str, args.resolutions)]
    for s in args.set:
        out += ["--set", s]
    out += [f"--suffix={args.suffix}"] if args.suffix else []
    return out + (["--against", str(args.against)] if args.against else [])


def fmt(v):
    if isinstance(v, float):
        return f"{v:.4g}"
    return str(v)


def plot(profiles, args) -> None:
    fig = Figure(figsize=(6 * len(args.re), 5.5))
    FigureCanvasAgg(fig)
    for k, re in enumerate(args.re):
        ax = fig.add_subplot(1, len(args.re), k + 1)
        yg, ug, _ = ghia_u(re)
        xg, vg, _ = ghia_v(re)
        for n in args.resolutions:
            snap = profiles[(re, n)]
            line_pts = np.linspace(0.0, 1.0, 201)[1:-1]
            y, u = line_pts, centreline(snap, 0, "x", 0.5, line_pts, (0.0, 1.0))
            x, v = line_pts, centreline(snap, 1, "y", 0.5, line_pts)
            (line,) = ax.plot(u, y, lw=1.2, label=f"u(x=0.5), {n}²")
            ax.plot(x, v, lw=1.2, ls="--", color=line.get_color(), label=f"v(y=0.5), {n}²")
        ax.plot(ug, yg, "ko", ms=4, mfc="none", label="Ghia u")
        ax.plot(xg, vg, "ks", ms=4, label="Ghia v")
        ax.set_title(f"{args.method.upper()}, Re = {re}: centreline profiles vs Ghia (1982)")
        ax.set_xlabel("u/U (solid: vs y) · x/L (dashed: v/U)")
        ax.set_ylabel("y/L · v/U")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7, loc="upper left")
    fig.tight_layout()
    path = RESULTS / f"cavity-ghia-{args.method}{args.suffix}.png"
    fig.savefig(path, dpi=110)
    print(f"wrote {path}")


if __name__ == "__main__":
    main()
