"""Frame rate of ``taichi-flow view``: solver steps/s and frames/s, cavity LBM 200² and SPH 10⁴.

Each case runs in its own process (one GGUI window per process), first offscreen (every frame
saved as PNG, as ``view --headless`` does), then in a real window when ``$DISPLAY`` is set (e.g.
under Xvfb with Mesa's software Vulkan). The first frame (kernel compilation) is not timed;
frames/s is the median frame time's inverse, steps/s the stepping time only. The solver's own
rate without the viewer (``solver.step`` alone, live controls compiled in) is printed next to it.

    python benchmarks/viewer_rate.py [--frames 30] [--out benchmarks/results/viewer-rate.md]
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
CASES = [  # (label, case file, overrides, steps per frame)
    ("cavity LBM 200² (Re 100, f32)", "cavity-re100-lbm.yaml",
     ["lbm.resolution=200", "backend.precision=f32"], 100),
    ("cavity SPH 100² = 10⁴ fluid particles (Re 100)", "cavity-re100-sph.yaml",
     ["sph.resolution=100"], 10),
]

CHILD = r"""
import json, sys, time
from taichi_flow.config.loading import load_case
from taichi_flow.viewer import Viewer
case_file, sets, spf, frames, out, show = json.loads(sys.argv[1])
case = load_case(case_file, sets)
v = Viewer(case, out, show_window=show, steps_per_frame=spf, overwrite=True)
v.run(max_frames=frames)
r = v.rates()
solver = v.solver
t0 = time.perf_counter(); solver.step(spf * 5); bare = spf * 5 / (time.perf_counter() - t0)
r.update(bare_steps_per_s=bare, work_per_step=solver.work_per_step,
         mean_neighbours=solver.diagnostics().get("mean_neighbours"))
print("RESULT " + json.dumps(r))
"""


def measure(case_file: str, sets: list[str], spf: int, frames: int, show: bool) -> dict:
    with tempfile.TemporaryDirectory() as tmp:
        args = json.dumps([str(ROOT / "cases" / case_file), sets, spf, frames,
                           str(Path(tmp) / "view"), show])
        env = dict(os.environ, PYTHONPATH=str(ROOT))
        proc = subprocess.run([sys.executable, "-c", CHILD, args], capture_output=True,
                              text=True, env=env, timeout=1800)
    line = [ln for ln in proc.stdout.splitlines() if ln.startswith("RESULT ")]
    if proc.returncode != 0 or not line:
        raise RuntimeError(f"{case_file}: viewer run failed:\n{proc.stderr[-2000:]}")
    return json.loads(line[0][7:])


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--frames", type=int, default=30)
    p.add_argument("--out", default=str(ROOT / "benchmarks" / "results" / "viewer-rate.md"))
    args = p.parse_args()
    modes = [("offscreen (PNG per frame)", False)]
    if os.environ.get("DISPLAY"):
        modes.append((f"window (DISPLAY={os.environ['DISPLAY']})", True))
    rows = []
    for label, case_file, sets, spf in CASES:
        for mode, show in modes:
            r = measure(case_file, sets, spf, args.frames, show)
            rows.append((label, mode, spf, r))
            unit = "MLUPS" if "LBM" in label else "particle-steps/s"
            scale = 1e-6 if "LBM" in label else 1.0
            print(f"{label:48s} {mode:28s} {spf:4d} steps/frame  "
                  f"{r['steps_per_s']:8.0f} steps/s "
                  f"({r['steps_per_s'] * r['work_per_step'] * scale:.3g} {unit})  "
                  f"{r['frames_per_s']:5.2f} frames/s  draw {r['draw_ms']:.0f} ms  "
                  f"bare solver {r['bare_steps_per_s']:.0f} steps/s"
                  + (f"  mean neighbours {r['mean_neighbours']:.1f}" if r["mean_neighbours"]
                     else ""), flush=True)
    lines = [f"# `taichi-flow view` frame rate ({time.strftime('%Y-%m-%d')}, this machine: "
             f"{os.cpu_count()} cores, CPU backend, Mesa llvmpipe Vulkan)", "",
             f"`python benchmarks/viewer_rate.py --frames {args.frames}`; first frame "
             "(compilation) not timed; frames/s = 1 / median frame time; draw = frame time "
             "minus stepping (snapshot copy, diagnostics, colour mapping, GGUI render, PNG save "
             "offscreen); bare solver = `solver.step` alone on the same live-built solver.", "",
             "| case | mode | steps/frame | steps/s | frames/s | draw [ms] | bare solver "
             "steps/s | mean neighbours |", "|---|---|---|---|---|---|---|---|"]
    for label, mode, spf, r in rows:
        lines.append(f"| {label} | {mode} | {spf} | {r['steps_per_s']:.0f} | "
                     f"{r['frames_per_s']:.2f} | {r['draw_ms']:.0f} | "
                     f"{r['bare_steps_per_s']:.0f} | "
                     f"{r['mean_neighbours'] or '–'} |")
    Path(args.out).write_text("\n".join(lines) + "\n")
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
