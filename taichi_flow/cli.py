"""Command line: ``taichi-flow run``, ``view``, ``compare RUN_A RUN_B`` and ``info``.

Exit codes: 0 success, 2 bad case file or arguments (one clear message, no traceback),
3 run went unstable (diagnosis printed, outputs kept), 4 output directory not empty.
"""

from __future__ import annotations

import argparse
import json
import signal
import sys
import threading
import time
from pathlib import Path

from . import __version__
from .config.loading import CaseError, load_case


def _load(args):
    """The case of ``args.case`` with ``--set`` applied, or None after printing the error."""
    try:
        return load_case(args.case, args.set or ())
    except CaseError as err:
        print(f"error: {err}", file=sys.stderr)
        return None


def _run(args) -> int:
    if args.resume:  # the run directory's case.yaml, with --set applied
        if args.case or args.out:
            print("error: --resume RUN_DIR takes neither a case file nor --out: the run goes on "
                  "in RUN_DIR with its case.yaml (change t_end etc. with --set)", file=sys.stderr)
            return 2
        args.case = str(Path(args.resume) / "case.yaml")
    elif not args.case:
        print("error: taichi-flow run needs a case file (or --resume RUN_DIR)", file=sys.stderr)
        return 2
    case = _load(args)
    if case is None:
        return 2
    from .simulation import InstabilityError, RunDirectoryError, run

    out = Path(args.resume or args.out or Path("runs") / (
        f"{case.name}-{time.strftime('%Y%m%d-%H%M%S')}"))
    replay = None
    if args.replay:
        from .controls import read_log

        try:
            replay = read_log(args.replay)
        except (OSError, KeyError, ValueError) as err:
            print(f"error: --replay {args.replay}: {err}", file=sys.stderr)
            return 2
    main_thread = threading.current_thread() is threading.main_thread()
    on_term = signal.signal(signal.SIGTERM, signal.default_int_handler) if main_thread else None
    try:  # with SIGTERM as Ctrl-C, `kill` stops a run as an interrupt: summary kept
        result = run(case, out, overwrite=args.overwrite, arch=args.arch,
                     progress=not args.quiet, replay=replay, resume=bool(args.resume))
    except ValueError as err:  # checkpoint.CheckpointError included
        print(f"error: {err}", file=sys.stderr)
        return 2
    except RunDirectoryError as err:
        print(f"error: {err}", file=sys.stderr)
        return 4
    except InstabilityError as err:
        print(f"unstable: {err}", file=sys.stderr)
        return 3
    finally:
        if main_thread:
            signal.signal(signal.SIGTERM, on_term)
    s = result.summary
    metrics = ", ".join(f"{k} = {v:.4g}" for k, v in s["metrics"].items()
                        if isinstance(v, int | float))
    print(f"{case.name}: {s['status']} after {s['steps']} steps (t = {s['simulated_time_s']:.4g} s)"
          f" in {s['wall_time_s']:.1f} s wall, {_speed(s)} on {s['arch']} "
          f"{s['precision']}" + (f"; {metrics}" if metrics else ""))
    if s["diagnosis"]:
        print(s["diagnosis"])
    print(f"outputs in {result.directory}")
    return 130 if s["status"] == "interrupted" else 0


def _speed(summary: dict) -> str:
    """MLUPS or particle-steps/s, with what it is measured against (analysis.compare)."""
    from .analysis.compare import speed_context

    rate = summary.get("mlups", summary.get("particle_steps_per_s"))
    if not rate:
        return "no timed steps"
    figure = f"{rate:.1f} MLUPS" if "mlups" in summary else f"{rate:.3g} particle-steps/s"
    context = speed_context(summary)
    return figure + (f" ({context})" if context != "—" else "")


def _view(args) -> int:
    case = _load(args)
    if case is None:
        return 2
    from .output.ggui import ggui_available
    from .simulation import RunDirectoryError
    from .viewer import Viewer

    if not ggui_available():
        print("error: taichi-flow view needs Taichi GGUI with a Vulkan driver; none is usable "
              "here (on Debian/Ubuntu: apt-get install mesa-vulkan-drivers)", file=sys.stderr)
        return 2
    out = Path(args.out) if args.out else Path("runs") / (
        f"{case.name}-view-{time.strftime('%Y%m%d-%H%M%S')}")
    try:
        viewer = Viewer(case, out, show_window=not args.headless,
                        steps_per_frame=args.steps_per_frame, quantity=args.field,
                        overwrite=args.overwrite, arch=args.arch)
    except RunDirectoryError as err:
        print(f"error: {err}", file=sys.stderr)
        return 4
    except ValueError as err:
        print(f"error: {err}", file=sys.stderr)
        return 2
    frames = args.frames if args.frames is not None else (50 if args.headless else None)
    s = viewer.run(max_frames=frames)
    print(f"{case.name}: {s['frames']} frames, {s['steps']} steps ({s['steps_per_frame']} per "
          f"frame), {s['steps_per_s']:.0f} steps/s, {s['frames_per_s']:.1f} frames/s; "
          f"status {s['status']}")
    print(f"outputs in {out}")
    return 3 if s["status"].startswith("unstable") else 0


def _compare(args) -> int:
    from .analysis.compare import compare

    out = Path(args.out) if args.out else Path(args.run_b) / "compare"
    try:
        md = compare(Path(args.run_a), Path(args.run_b), out)
    except (FileNotFoundError, json.JSONDecodeError) as err:
        print(f"error: {err}", file=sys.stderr)
        return 2
    print(md.read_text())
    print(f"wrote {md} and {md.with_suffix('.png')}")
    return 0


def _info(_args) -> int:
    from . import backend

    facts = backend.describe()
    b = backend.init(arch="auto", precision="f32")
    facts.update({"taichi_flow": __version__, "arch_found": b.arch, "gpu": b.on_gpu})
    print(json.dumps(facts, indent=2))
    return 0


def build_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="taichi-flow", description=__doc__.splitlines()[0])
    p.add_argument("--version", action="version", version=__version__)
    sub = p.add_subparsers(dest="command", required=True)
    r = sub.add_parser("run", help="run a case file")
    r.add_argument("case", nargs="?", help="YAML case file")
    r.add_argument("--out", help="output directory (default runs/<case>-<timestamp>)")
    r.add_argument("--resume", metavar="RUN_DIR",
                   help="continue the run in RUN_DIR from its checkpoint.npz (written with "
                        "output.checkpoint_interval); --set may change time.t_end, backend.* "
                        "and output.*")
    r.add_argument("--set", action="append", metavar="KEY.PATH=VALUE",
                   help="override a case key (repeatable), e.g. --set lbm.resolution=100")
    r.add_argument("--arch", choices=("auto", "cpu", "gpu"), help="override backend.arch")
    r.add_argument("--overwrite", action="store_true", help="allow a non-empty --out directory")
    r.add_argument("--quiet", action="store_true", help="no progress output")
    r.add_argument("--replay", metavar="CONTROLS.csv",
                   help="apply a viewer session's control changes at the same steps")
    r.set_defaults(func=_run)
    v = sub.add_parser("view", help="run a case live in a GGUI window (or offscreen)")
    v.add_argument("case", help="YAML case file")
    v.add_argument("--set", action="append", metavar="KEY.PATH=VALUE",
                   help="override a case key (repeatable)")
    v.add_argument("--out", help="session directory (default runs/<case>-view-<timestamp>)")
    v.add_argument("--headless", action="store_true",
                   help="no window: draw offscreen and save every frame under OUT/frames")
    v.add_argument("--frames", type=int, help="stop after this many frames (headless: 50)")
    v.add_argument("--steps-per-frame", type=int, help="solver steps between frames")
    v.add_argument("--field", choices=("phase", "speed", "pressure", "density", "vorticity"),
                   help="field shown first")
    v.add_argument("--arch", choices=("auto", "cpu", "gpu"), help="override backend.arch")
    v.add_argument("--overwrite", action="store_true", help="allow a non-empty --out directory")
    v.set_defaults(func=_view)
    c = sub.add_parser("compare", help="two run directories side by side (table + plots)")
    c.add_argument("run_a")
    c.add_argument("run_b")
    c.add_argument("--out", help="output directory (default RUN_B/compare)")
    c.set_defaults(func=_compare)
    i = sub.add_parser("info", help="Taichi version, architecture found, cores")
    i.set_defaults(func=_info)
    return p


def main(argv=None) -> int:
    args = build_parser().parse_args(argv)
    return args.func(args)


if __name__ == "__main__":
    sys.exit(main())
