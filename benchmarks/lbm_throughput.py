"""D2Q9 LBM throughput (Taichi's CPU backend, or ``--arch gpu``): copy bandwidth, minimal kernels,
production solver.

One process per precision pass, one ``backend.init`` per pass; every variant at a given size is
timed interleaved with the others (repeat r of all variants, then repeat r + 1) and the median is
quoted, because memory-bound timings here vary a lot from process to process.

    python benchmarks/lbm_throughput.py --sizes 1024 4096 --precisions f32 f64 --threads 2
    python benchmarks/lbm_throughput.py --quick
    python benchmarks/lbm_throughput.py --arch gpu --sizes 1024 4096 --out FILE

Prints the tables and writes them as markdown to ``benchmarks/results/lbm_throughput.md``.
"""

import argparse
import datetime
import importlib
import platform
import statistics
import sys
import time
import traceback
import warnings
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import taichi as ti

ROOT = Path(__file__).resolve().parents[1]
if str(ROOT) not in sys.path:
    sys.path.insert(0, str(ROOT))

from taichi_flow import backend  # noqa: E402
from taichi_flow.lbm import lattice  # noqa: E402

# The collision operators are plain Python macros over Taichi expressions, expanded at compile time.
warnings.filterwarnings("ignore", message=".*Calling non-taichi function.*")

RESULTS = ROOT / "benchmarks" / "results" / "lbm_throughput.md"
CASE = ROOT / "cases" / "cavity-re1000-lbm.yaml"
MIN_SAMPLE_S = 0.3
TAU = 0.6

# D2Q9 lattice and Lallemand-Luo basis from the package; M^-1 = M^T diag(M_NORM).
E, W, M = lattice.E, lattice.W, lattice.M
M_NORM = tuple(1.0 / sum(v * v for v in row) for row in M)
S_MRT = lattice.standard_rates(TAU)
NONCONSERVED = (1, 2, 4, 6, 7, 8)  # rho, j_x, j_y (rows 0, 3, 5) have m = m_eq exactly


def lin(coeffs, values):
    """Compile-time sum(c * v) that emits nothing for c == 0 and add/sub for c == +-1."""
    total = None
    for i, c in enumerate(coeffs):
        if c == 0:
            continue
        v = values[i]
        term = v if c == 1 else (-v if c == -1 else c * v)
        total = term if total is None else total + term
    return total


# ---------------------------------------------------------------------------------------------
# Kernels (built per size so that N is a compile-time constant).
# ---------------------------------------------------------------------------------------------


def collide_bgk(f: list) -> list:
    """BGK with the second-order equilibrium (compile-time macro on 9 scalar expressions)."""
    rho = lin(M[0], f)
    inv = 1.0 / rho
    ux = lin(M[3], f) * inv
    uy = lin(M[5], f) * inv
    usq = 1.5 * (ux * ux + uy * uy)
    omega = 1.0 / TAU
    out = [f[0] - omega * (f[0] - W[0] * rho * (1.0 - usq))]
    for i in range(1, 9):
        eu = lin(E[i], (ux, uy))
        feq = W[i] * rho * (1.0 + 3.0 * eu + 4.5 * eu * eu - usq)
        out.append(f[i] - omega * (f[i] - feq))
    return out


def collide_mrt(f: list) -> list:
    """Lallemand-Luo MRT, f - M^-1 S (M f - m_eq), skipping zeros of M and the conserved rows."""
    rho = lin(M[0], f)
    jx = lin(M[3], f)
    jy = lin(M[5], f)
    inv = 1.0 / rho
    jsq = (jx * jx + jy * jy) * inv  # rho |u|^2
    meq = (rho, -2.0 * rho + 3.0 * jsq, rho - 3.0 * jsq, jx, -jx, jy, -jy,
           (jx * jx - jy * jy) * inv, jx * jy * inv)
    d = [None] * 9
    for k in NONCONSERVED:
        d[k] = (S_MRT[k] * M_NORM[k]) * (lin(M[k], f) - meq[k])
    out = []
    for j in range(9):
        col = tuple(M[k][j] if k in NONCONSERVED else 0 for k in range(9))
        out.append(f[j] - lin(col, d))
    return out


COLLIDE = {"bgk": collide_bgk, "mrt": collide_mrt}


def make_stepper(n: int, collision: str):
    """Periodic pull-stream + collide kernel; inner y loop branch-free, y = 0 and N-1 peeled."""
    collide = COLLIDE[collision]

    @ti.func
    def node(src: ti.template(), dst: ti.template(), x, xm, xp, y, ym, yp):
        # pull: f_i(x, y) = src_i(x - e_ix, y - e_iy)
        fo = collide([src[0, x, y], src[1, xm, y], src[2, x, ym], src[3, xp, y], src[4, x, yp],
                      src[5, xm, ym], src[6, xp, ym], src[7, xp, yp], src[8, xm, yp]])
        for i in ti.static(range(9)):
            dst[i, x, y] = fo[i]

    @ti.kernel
    def step(src: ti.template(), dst: ti.template()):
        for x in range(n):
            xm = ti.select(x > 0, x - 1, n - 1)
            xp = ti.select(x < n - 1, x + 1, 0)
            for y in range(1, n - 1):
                node(src, dst, x, xm, xp, y, y - 1, y + 1)
            node(src, dst, x, xm, xp, 0, n - 1, 1)
            node(src, dst, x, xm, xp, n - 1, n - 2, 0)

    return step


def padded_shape(n: int, nbytes: int) -> tuple[int, int, int]:
    """(9, N+1, N+64 B): rows and population planes land 64 B off a multiple of 4 KiB.

    With (9, N, N) and N * sizeof >= 4 KiB every row and plane of both fields starts at the same
    offset modulo 4 KiB, so the 18-36 streams of one node update fight over the same L1/L2 sets
    (and 4K-alias loads against stores); measured here that costs 5-10x.
    """
    return (9, n + 1, n + 64 // nbytes)


def make_copies(n: int):
    """Copy kernels over the first 9 x N x N entries; returns {name: kernel}."""
    total = 9 * n * n

    @ti.kernel
    def copy_1d(src: ti.template(), dst: ti.template()):
        for i in range(total):
            dst[i] = src[i]

    @ti.kernel
    def copy_qx_y(src: ti.template(), dst: ti.template()):
        for q, x in ti.ndrange(9, n):
            for y in range(n):
                dst[q, x, y] = src[q, x, y]

    @ti.kernel
    def copy_x_y_q(src: ti.template(), dst: ti.template()):
        for x in range(n):
            for y in range(n):
                for q in ti.static(range(9)):
                    dst[q, x, y] = src[q, x, y]

    @ti.kernel
    def copy_ndrange(src: ti.template(), dst: ti.template()):
        for q, x, y in ti.ndrange(9, n, n):
            dst[q, x, y] = src[q, x, y]

    return {"1d": copy_1d, "qx_y": copy_qx_y, "x_y_q": copy_x_y_q, "ndrange": copy_ndrange}


@ti.kernel
def init_shear_wave(f: ti.template(), n: int, amp: float):
    """Equilibrium at rho = 1 with u_x = amp sin(2 pi y / N) plus a small u_y(x)."""
    for x, y in ti.ndrange(n, n):
        ux = amp * ti.sin(2.0 * np.pi * y / n)
        uy = 0.1 * amp * ti.cos(2.0 * np.pi * x / n)
        usq = 1.5 * (ux * ux + uy * uy)
        for i in ti.static(range(9)):
            eu = E[i][0] * ux + E[i][1] * uy
            f[i, x, y] = W[i] * (1.0 + 3.0 * eu + 4.5 * eu * eu - usq)


@ti.kernel
def empty_kernel():
    pass


# ---------------------------------------------------------------------------------------------
# NumPy reference and correctness checks.
# ---------------------------------------------------------------------------------------------


def numpy_step(f: np.ndarray, collision: str) -> np.ndarray:
    """Reference periodic pull + BGK/MRT (full M^-1 m* form) in float64."""
    f = np.stack([np.roll(f[i], E[i], axis=(0, 1)) for i in range(9)]).astype(np.float64)
    rho = f.sum(0)
    ux = np.tensordot([e[0] for e in E], f, 1) / rho
    uy = np.tensordot([e[1] for e in E], f, 1) / rho
    if collision == "bgk":
        return f - (f - lattice.equilibrium(rho, ux, uy)) / TAU
    mat = lattice.matrix()
    m = np.tensordot(mat, f, 1)
    meq = np.tensordot(mat, lattice.equilibrium(rho, ux, uy), 1)
    mstar = m - np.array(S_MRT)[:, None, None] * (m - meq)
    return np.tensordot(lattice.inverse_matrix(), mstar, 1)


def invariants(f: np.ndarray) -> np.ndarray:
    f = f.astype(np.float64)
    return np.array([f.sum(), np.tensordot([e[0] for e in E], f, 1).sum(),
                     np.tensordot([e[1] for e in E], f, 1).sum()])


def check_kernels(precision: str) -> str:
    """One step against NumPy and 200 steps of mass/momentum conservation, N = 32."""
    n = 32
    tol_step, tol_cons = (2e-6, 2e-5) if precision == "f32" else (1e-13, 1e-11)
    rng = np.random.default_rng(1)
    f0 = (np.array(W)[:, None, None] * (1 + 0.05 * rng.standard_normal((9, n, n))))
    f0 = f0.astype(backend.numpy_real())
    shape = padded_shape(n, f0.itemsize)
    padded = np.zeros(shape, f0.dtype)
    padded[:, :n, :n] = f0
    a = ti.field(backend.real(), shape=shape)
    b = ti.field(backend.real(), shape=shape)
    lines = []
    for col in ("bgk", "mrt"):
        step = make_stepper(n, col)
        a.from_numpy(padded)
        step(a, b)
        err = np.abs(b.to_numpy()[:, :n, :n] - numpy_step(f0, col)).max()
        assert err < tol_step, f"{col} step differs from NumPy reference by {err:.2e}"
        for _ in range(100):
            step(b, a)
            step(a, b)
        fn = b.to_numpy()[:, :n, :n]
        drift = np.abs(invariants(fn) - invariants(f0)).max() / invariants(f0)[0]
        assert drift < tol_cons, f"{col}: mass/momentum drift {drift:.2e} after 201 steps"
        lines.append(f"{col}: |step - numpy| = {err:.1e}, conservation drift = {drift:.1e}")
    return "; ".join(lines)


# ---------------------------------------------------------------------------------------------
# Timing machinery.
# ---------------------------------------------------------------------------------------------


@dataclass
class Variant:
    """A timed workload: run(k) performs k units; unit_work converts units to the figure."""

    name: str
    group: str  # "copy", "minimal", "production"
    run: object
    unit_work: float  # bytes (copy) or lattice-node updates (LBM) per unit
    units: int = 1
    times: list = field(default_factory=list)
    note: str = ""

    def calibrate(self, min_s: float, even: bool) -> None:
        # compile every variant before timing (the production solver compiles a second kernel,
        # without the macroscopic write, from the first call of more than two steps on)
        for warm in ((2, 4) if even else (1,)):
            self.run(warm)
        k = 2 if even else 1
        while True:
            t = self.timed(k)
            if t >= 0.25 * min_s:
                break
            k *= 4
        k = max(1, int(np.ceil(k * 1.15 * min_s / t)))
        self.units = k + (k % 2 if even else 0)

    def timed(self, k: int) -> float:
        ti.sync()
        t0 = time.perf_counter()
        self.run(k)
        ti.sync()
        return time.perf_counter() - t0

    def sample(self) -> None:
        self.times.append(self.timed(self.units) / self.units)

    @property
    def t_med(self) -> float:
        return statistics.median(self.times)

    def rate(self, t: float) -> float:
        return self.unit_work / t  # bytes/s or node updates/s


def interleave(variants: list[Variant], repeats: int) -> None:
    for _ in range(repeats):
        for v in variants:
            v.sample()


def launch_overhead_us(count: int = 2000) -> float:
    empty_kernel()
    ti.sync()
    t0 = time.perf_counter()
    for _ in range(count):
        empty_kernel()
    ti.sync()
    return (time.perf_counter() - t0) / count * 1e6


# ---------------------------------------------------------------------------------------------
# Production solver.
# ---------------------------------------------------------------------------------------------


def load_production():
    """(load_case, LBMSolver) of the production package (written concurrently, may be absent)."""
    load_case = importlib.import_module("taichi_flow.config").load_case
    solver = importlib.import_module("taichi_flow.lbm.solver").LBMSolver
    return load_case, solver


def production_available() -> tuple[bool, str]:
    if not CASE.exists():
        return False, f"{CASE.relative_to(ROOT)} does not exist yet"
    try:
        load_production()
    except Exception as exc:  # any import failure just skips the comparison
        return False, f"cannot import the production solver ({type(exc).__name__}: {exc})"
    return True, ""


def production_variant(n: int, collision: str, precision: str) -> Variant:
    load_case, LBMSolver = load_production()
    case = load_case(str(CASE), [f"lbm.resolution={n}", f"lbm.collision={collision}",
                                 f"backend.precision={precision}"])
    solver = LBMSolver(case)
    nodes = n * n
    for attr in ("shape", "grid_shape"):
        shape = getattr(solver, attr, None)
        if isinstance(shape, tuple) and len(shape) == 2:
            nodes = shape[0] * shape[1]
            break
    v = Variant(f"production {collision.upper()} cavity", "production", solver.step, nodes)
    v.solver = solver
    return v


# ---------------------------------------------------------------------------------------------
# One precision pass.
# ---------------------------------------------------------------------------------------------


@dataclass
class SizeResult:
    precision: str
    n: int
    copies: list
    lbm: list
    best_bw: float
    arch: str
    skipped: str = ""


def regime(n: int, arch: str) -> str:
    """Where the working set lives: this CPU's cache holds 1024²; on a GPU, its memory."""
    if arch not in ("x64", "arm64"):
        return f"{arch} memory"
    return "in cache" if n <= 1024 else "DRAM"


def run_pass(precision: str, sizes: list[int], threads: int, repeats: int,
             with_production: bool, arch: str = "cpu") -> tuple[list[SizeResult], dict]:
    actual = backend.init(arch=arch, precision=precision, threads=threads).arch
    real = backend.real()
    nbytes = 4 if precision == "f32" else 8
    meta = {"launch_us": launch_overhead_us(), "check": check_kernels(precision)}
    print(f"\n[{precision}] kernel check: {meta['check']}")
    print(f"[{precision}] empty kernel launch: {meta['launch_us']:.1f} us")
    ok, why = production_available() if with_production else (False, "disabled")
    if not ok:
        print(f"[{precision}] production solver skipped: {why}")
    results = []
    for n in sizes:
        t_size = time.perf_counter()
        fb = ti.FieldsBuilder()
        fields = {}
        for key, shape in (("pow2", (9, n, n)), ("pad", padded_shape(n, nbytes)),
                           ("1d", (9 * n * n,))):
            fields[key] = (ti.field(real), ti.field(real))
            for fld in fields[key]:
                fb.dense(ti.ijk if len(shape) == 3 else ti.i, shape).place(fld)
        tree = fb.finalize()
        for key in ("pow2", "pad"):
            for fld in fields[key]:
                init_shear_wave(fld, n, 0.05)
        fields["1d"][0].fill(1.0)
        fields["1d"][1].fill(0.0)
        array_bytes = 9 * n * n * nbytes

        kernels = make_copies(n)
        copies = []
        for name, kern, key in (("1D field, for i", "1d", "1d"),
                                ("(9,N,N) for q,x | for y", "qx_y", "pow2"),
                                ("(9,N,N) ndrange(9,N,N)", "ndrange", "pow2"),
                                ("(9,N,N) for x | for y | static q", "x_y_q", "pow2"),
                                ("padded, for x | for y | static q", "x_y_q", "pad")):

            def run_copy(k, kern=kernels[kern], pair=fields[key]):
                for _ in range(k):
                    kern(*pair)

            copies.append(Variant(name, "copy", run_copy, 2 * array_bytes))
        lbm = []
        for col, key in (("bgk", "pad"), ("mrt", "pad"), ("bgk", "pow2")):
            step = make_stepper(n, col)

            def run_lbm(k, step=step, pair=fields[key]):
                f, g = pair
                for _ in range(k // 2):
                    step(f, g)
                    step(g, f)

            layout = "padded" if key == "pad" else "(9,N,N)"
            lbm.append(Variant(f"minimal {col.upper()} periodic, {layout}", "minimal", run_lbm,
                               n * n))
        skipped = why
        if ok:
            for col in ("bgk", "mrt") if n <= 1024 else ("bgk",):  # MRT at 4096² is too slow
                try:
                    lbm.append(production_variant(n, col, precision))
                except Exception:
                    skipped = f"production {col} failed at N={n}: {traceback.format_exc(limit=2)}"
                    print(skipped)
        for v in copies:
            v.calibrate(MIN_SAMPLE_S, even=False)
        for v in lbm:
            v.calibrate(MIN_SAMPLE_S, even=True)
        interleave(copies + lbm, repeats)
        for v in lbm:
            if hasattr(v, "solver"):
                v.note = _diag_note(v.solver.diagnostics())
        best = max(v.rate(v.t_med) for v in copies)
        results.append(SizeResult(precision, n, copies, lbm, best, actual, skipped))
        print_size(results[-1], nbytes)
        print(f"[{precision}] N = {n}: {time.perf_counter() - t_size:.0f} s")
        tree.destroy()
    return results, meta


def _diag_note(diag: dict) -> str:
    bad = [k for k, val in diag.items()
           if isinstance(val, float) and not np.isfinite(val)]
    return f"diagnostics non-finite: {bad}" if bad else ""


# ---------------------------------------------------------------------------------------------
# Reporting.
# ---------------------------------------------------------------------------------------------


def spread(v: Variant, scale: float) -> str:
    rates = sorted(v.rate(t) / scale for t in v.times)
    return f"{rates[0]:.0f}–{rates[-1]:.0f}"


def copy_rows(r: SizeResult) -> list[list[str]]:
    mib = 2 * r.copies[0].unit_work / 2 / 2**20
    return [[r.precision, str(r.n), f"{mib:.0f}", regime(r.n, r.arch), v.name,
             f"{v.rate(v.t_med) / 1e9:.1f}", spread(v, 1e9),
             f"{v.t_med * 1e3:.2f}"] for v in r.copies]


def lbm_rows(r: SizeResult, nbytes: int) -> list[list[str]]:
    roof = r.best_bw / (18 * nbytes) / 1e6
    rows = []
    for v in r.lbm:
        mlups = v.rate(v.t_med) / 1e6
        rows.append([r.precision, str(r.n), regime(r.n, r.arch), v.name, f"{mlups:.0f}",
                     spread(v, 1e6), f"{v.t_med * 1e3:.2f}", f"{roof:.0f}",
                     f"{mlups / roof:.2f}", str(v.units)])
    return rows


def ratio_rows(r: SizeResult, nbytes: int) -> list[list[str]]:
    by = {v.name: v for v in r.lbm}
    roof = r.best_bw / (18 * nbytes)
    rows = []
    for col in ("BGK", "MRT"):
        prod = by.get(f"production {col} cavity")
        mini = by[f"minimal {col} periodic, padded"]
        if prod is None:
            continue
        ratios = [tm / tp for tp, tm in zip(prod.times, mini.times, strict=True)]
        rows.append([r.precision, str(r.n), col, f"{statistics.median(ratios):.2f}",
                     f"{min(ratios):.2f}–{max(ratios):.2f}",
                     f"{prod.rate(prod.t_med) / roof:.2f}", prod.note or "ok"])
    return rows


COPY_HEAD = ["prec", "N", "MiB (2 arrays)", "regime", "copy kernel", "GB/s median", "GB/s range",
             "ms/copy"]
LBM_HEAD = ["prec", "N", "regime", "kernel", "MLUPS median", "MLUPS range", "ms/step",
            "roofline MLUPS", "fraction of roofline", "steps/sample"]
RATIO_HEAD = ["prec", "N", "collision", "production/minimal (median of paired repeats)",
              "range", "production fraction of roofline", "diagnostics"]


def text_table(head: list[str], rows: list[list[str]]) -> str:
    widths = [max(len(h), *(len(r[i]) for r in rows)) for i, h in enumerate(head)]
    fmt = "  ".join(f"{{:<{w}}}" for w in widths)
    return "\n".join([fmt.format(*head), fmt.format(*("-" * w for w in widths))]
                     + [fmt.format(*r) for r in rows])


def md_table(head: list[str], rows: list[list[str]]) -> str:
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    cells = [[c.replace("|", "\\|") for c in r] for r in rows]
    return "\n".join(lines + ["| " + " | ".join(r) + " |" for r in cells])


def print_size(r: SizeResult, nbytes: int) -> None:
    print(f"\n[{r.precision}] N = {r.n} ({regime(r.n, r.arch)})")
    print(text_table(COPY_HEAD, copy_rows(r)))
    print(text_table(LBM_HEAD, lbm_rows(r, nbytes)))
    rr = ratio_rows(r, nbytes)
    if rr:
        print(text_table(RATIO_HEAD, rr))


def cpu_model() -> str:
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or "unknown"


def write_markdown(results: list[SizeResult], metas: dict, args, cmd: str,
                   out: Path = RESULTS) -> str:
    copy, lbm, ratio = [], [], []
    for r in results:
        nbytes = 4 if r.precision == "f32" else 8
        copy += copy_rows(r)
        lbm += lbm_rows(r, nbytes)
        ratio += ratio_rows(r, nbytes)
    info = backend.describe()
    parts = [
        f"# D2Q9 LBM throughput (Taichi {results[0].arch} backend)",
        "",
        f"- date: {datetime.datetime.now().isoformat(timespec='seconds')}",
        f"- CPU: {cpu_model()}, {info['cores']} logical cores; Taichi threads: {args.threads}",
        f"- taichi {info['taichi']}, numpy {np.__version__}, Python {platform.python_version()}",
        f"- command: `{cmd}`",
        f"- {args.repeats} interleaved repeats per size, each sample >= {MIN_SAMPLE_S} s; "
        "figures are medians (ranges over the repeats).",
        "- Bandwidth = 2 x bytes of one array / time (read + write). Roofline = best copy "
        "bandwidth at the same working set / (2 x 9 x sizeof(real)) bytes per node update. "
        "'in cache' = the 1024² working set, 'DRAM' = larger.",
        "- Minimal kernels: periodic D2Q9 pull, SoA (9, N, N), y contiguous, fields ping-ponged "
        "as ti.template() args, outer parallel x loop, branch-free inner y loop, y = 0 and N-1 "
        f"peeled; tau = {TAU}. MRT skips the zero entries of M and the conserved rows.",
        "",
    ]
    for prec, meta in metas.items():
        parts.append(f"- {prec}: empty kernel launch {meta['launch_us']:.1f} us; "
                     f"check {meta['check']}")
        if meta.get("skipped"):
            parts.append(f"- {prec}: production solver skipped: {meta['skipped']}")
    parts += ["", "## Copy bandwidth", "", md_table(COPY_HEAD, copy), "",
              "## LBM throughput", "", md_table(LBM_HEAD, lbm), ""]
    if ratio:
        parts += ["## Production cavity solver vs minimal periodic kernel", "",
                  md_table(RATIO_HEAD, ratio), ""]
    out.parent.mkdir(parents=True, exist_ok=True)
    text = "\n".join(parts)
    out.write_text(text)
    return text


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--sizes", type=int, nargs="+", default=[1024, 4096])
    p.add_argument("--precisions", nargs="+", default=["f32", "f64"], choices=["f32", "f64"])
    p.add_argument("--threads", type=int, default=2)
    p.add_argument("--repeats", type=int, default=3)
    p.add_argument("--quick", action="store_true", help="256² and 1024², one repeat (smoke test)")
    p.add_argument("--no-production", action="store_true", help="skip the production solver")
    p.add_argument("--arch", choices=("cpu", "gpu"), default="cpu")
    p.add_argument("--out", type=Path, default=RESULTS)
    args = p.parse_args(argv)
    if args.quick:
        args.sizes, args.repeats = [256, 1024], 1
    if any(n < 8 or n & (n - 1) for n in args.sizes):
        p.error("sizes must be powers of two >= 8 (a non-power-of-two extent is not vectorised)")
    cmd = " ".join(["python", *sys.argv]) if argv is None else " ".join(argv)
    print(f"CPU: {cpu_model()}; threads: {args.threads}; taichi {backend.describe()['taichi']}")
    results, metas = [], {}
    for prec in args.precisions:
        res, meta = run_pass(prec, args.sizes, args.threads, args.repeats,
                             not args.no_production, args.arch)
        skipped = {r.skipped for r in res if r.skipped}
        meta["skipped"] = "; ".join(sorted(skipped))
        results += res
        metas[prec] = meta
    write_markdown(results, metas, args, cmd, args.out)
    print("\nSummary")
    for r in results:
        nbytes = 4 if r.precision == "f32" else 8
        for row in ratio_rows(r, nbytes):
            print(f"  {row[0]} N={row[1]} {row[2]}: production/minimal = {row[3]}, "
                  f"production roofline fraction = {row[5]}")
    print(f"wrote {args.out}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
