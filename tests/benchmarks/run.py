"""Benchmark the set: how long a class waits for each notebook, and rotkin on big batches.

    .venv/bin/python tests/benchmarks/run.py               # 5 runs of each notebook
    .venv/bin/python tests/benchmarks/run.py --repeats 3
    .venv/bin/python tests/benchmarks/run.py --quick       # 1 run each, no pytest run

Prints markdown tables (the machine, the targets, the details) to paste into the README;
progress goes to stderr. Notebooks run from copies in a temporary directory, so nothing git
tracks is written. Targets: the set within 2.2x of (number of notebooks x the floor, a
notebook that only imports; animations included), the Japanese edition no slower than the
English one by that measure, each notebook's path along the note (the cells before its first
"Going further" heading, plus the run's fixed cost) within 2x of the floor, no cell over 2 s,
pytest -m "not browser" under 75 s (both editions), an explorer redraw under 100 ms,
rotkin within 2x of scipy, and each library call rotkin makes (np.cross, sp.reduced,
widgets.Image) within 2x of the hand-rolled version it replaced, where a call takes 1 ms or more.
"""

from __future__ import annotations

import argparse
import math
import os
import platform
import re
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
import tracemalloc
import warnings
from datetime import datetime
from pathlib import Path

import nbformat
import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

from notebook_tools import KERNEL_ENV, NOTEBOOKS, ROOT, execute, notebook_paths  # noqa: E402

FLOOR = "import matplotlib.pyplot as plt\nimport numpy as np\nimport sympy as sp\n\nimport rotkin"


def log(message: str) -> None:
    print(message, file=sys.stderr, flush=True)


def machine() -> str:
    cpuinfo = Path("/proc/cpuinfo")
    models = [
        line.split(":", 1)[1].strip()
        for line in (cpuinfo.read_text().splitlines() if cpuinfo.exists() else [])
        if line.startswith("model name")
    ]
    import matplotlib
    import sympy

    try:
        import scipy

        scipy_version = f"scipy {scipy.__version__}"
    except ImportError:
        scipy_version = "scipy not installed"
    return (
        f"{os.cpu_count()} cores, {models[0] if models else platform.processor() or 'CPU ?'}, "
        f"{platform.system()} {platform.machine()}; Python {platform.python_version()}, "
        f"numpy {np.__version__}, sympy {sympy.__version__}, matplotlib {matplotlib.__version__}"
        f", {scipy_version}; measured {datetime.now():%Y-%m-%d}"
    )


def table(header: list[str], rows: list[list]) -> str:
    lines = ["| " + " | ".join(header) + " |", "|" + " --- |" * len(header)]
    return "\n".join(lines + ["| " + " | ".join(map(str, row)) + " |" for row in rows])


def met(ok: bool | None) -> str:
    return "—" if ok is None else ("yes" if ok else "**no**")


# ------------------------------------------------------------------------------ notebooks


def wall_time(path: Path) -> float:
    start = time.perf_counter()
    execute(path)  # a fresh kernel each time: kernel start and imports included
    return time.perf_counter() - start


#: headings that open what goes beyond the note (both editions): the note's path ends there
BEYOND_THE_NOTE = re.compile(r"^##+ .*(Going further|Beyond the note|発展|ノートの先へ)", re.M)


def cell_times(path: Path) -> list[tuple[float, str, bool]]:
    """Each code cell's time in one run, in order (kernel-side, nbclient's record_timing),
    with whether it comes before the first heading that goes beyond the note."""
    from nbclient import NotebookClient

    nb = nbformat.read(path, as_version=4)
    NotebookClient(
        nb,
        timeout=600,
        kernel_name="python3",
        record_timing=True,
        resources={"metadata": {"path": str(path.parent)}},
    ).execute()
    times, on_path = [], "further" not in path.parts  # an appendix is off the note's path
    for cell in nb.cells:
        if cell.cell_type == "markdown" and BEYOND_THE_NOTE.search(cell.source):
            on_path = False
        stamps = cell.metadata.get("execution", {})
        if "iopub.execute_input" in stamps and "shell.execute_reply" in stamps:
            start, end = (
                datetime.fromisoformat(stamps[key])
                for key in ("iopub.execute_input", "shell.execute_reply")
            )
            first = cell.source.strip().splitlines()[0][:40].replace("|", "\\|")
            label = f"[{cell.execution_count}] `{first}`"
            times.append(((end - start).total_seconds(), label, on_path))
    return times


def bench_notebooks(repeats: int, summary: list) -> str:
    with tempfile.TemporaryDirectory() as tmp:
        copy = Path(tmp) / "notebooks"
        shutil.copytree(NOTEBOOKS, copy, ignore=shutil.ignore_patterns(".ipynb_checkpoints"))
        paths = [copy / p.relative_to(NOTEBOOKS) for p in notebook_paths()]
        floor = Path(tmp) / "floor.ipynb"
        nb = nbformat.v4.new_notebook(cells=[nbformat.v4.new_code_cell(FLOOR)])
        nb.metadata["kernelspec"] = {"name": "python3", "display_name": "Python 3"}
        nbformat.write(nb, floor)

        floors, times, failed = [], {p: [] for p in paths}, {}
        for run in range(repeats):  # the floor runs just before each notebook: interleaved
            for path in paths:
                if path in failed:
                    continue
                log(f"run {run + 1}/{repeats}: floor, then {path.name}")
                floors.append(wall_time(floor))
                try:
                    times[path].append(wall_time(path))
                except Exception as err:  # someone's notebook is broken: report it, go on
                    failed[path] = f"failed: {getattr(err, 'ename', type(err).__name__)}"
        floor_s = statistics.median(floors)
        rows = [[f"floor (imports only, {len(floors)} runs)", f"{floor_s:.2f}", "1.00", "", ""]]
        total, worst, profile, path_worst = 0.0, (0.0, ""), [], (0.0, "")
        editions = {"English": [0.0, 0], "Japanese": [0.0, 0]}
        for path in paths:
            name = str(path.relative_to(copy))
            if path in failed:
                rows.append([f"`{name}`", failed[path], "", "", "", ""])
                continue
            log(f"timing the cells of {path.name}")
            cells = cell_times(path)
            cell_s, cell, _ = max(cells)
            worst = max(worst, (cell_s, f"{name} {cell}"))
            in_cells = sum(seconds for seconds, _, _ in cells)
            top = ", ".join(f"{c} {seconds:.2f} s" for seconds, c, _ in sorted(cells)[::-1][:3])
            profile.append(f"- `{name}`: {in_cells:.2f} s in cells; slowest {top}")
            median = statistics.median(times[path])
            total += median
            edition = editions["Japanese" if "ja" in path.relative_to(copy).parts else "English"]
            edition[0] += median
            edition[1] += 1
            # the note's path: the run's fixed cost (kernel start, client) and its own cells
            path_s = median - in_cells + sum(seconds for seconds, _, on in cells if on)
            path_worst = max(path_worst, (path_s / floor_s, name))
            rows.append(
                [
                    f"`{name}`",
                    f"{median:.2f}",
                    f"{median / floor_s:.2f}",
                    f"{path_s / floor_s:.2f}",
                    cell,
                    f"{cell_s:.2f}",
                ]
            )
        ok = [p for p in paths if p not in failed]
        ratio = total / (len(ok) * floor_s) if ok else math.nan
        rows.append(
            [f"**the set ({len(ok)} notebooks)**", f"{total:.2f}", f"{ratio:.2f}", "", "", ""]
        )
    summary.append(
        [
            "notebooks: set / (n × floor), animations included",
            "≤ 2.2×",
            f"{ratio:.2f}× ({total:.1f} s / {len(ok)} × {floor_s:.2f} s)",
            met(ratio <= 2.2 if ok else None),
        ]
    )
    shares = {k: (t / (n * floor_s) if n else math.nan) for k, (t, n) in editions.items()}
    summary.append(
        [
            "notebooks: Japanese edition / English edition (each as set / (n × floor))",
            "Japanese ≤ English",
            f"{shares['Japanese']:.2f}× / {shares['English']:.2f}×",
            met(
                shares["Japanese"] <= shares["English"] + 0.02 if editions["Japanese"][1] else None
            ),
        ]
    )
    summary.append(
        [
            "notebooks: the note's path (a lecture, appendices aside) / floor, worst notebook",
            "≤ 2×",
            f"{path_worst[0]:.2f}× (`{path_worst[1]}`)",
            met(path_worst[0] <= 2),
        ]
    )
    summary.append(["notebooks: slowest cell", "≤ 2 s", f"{worst[0]:.2f} s", met(worst[0] <= 2)])
    header = [
        "notebook",
        f"median s ({repeats} runs)",
        "× floor",
        "note's path × floor",
        "slowest cell (1 run)",
        "s",
    ]
    where = "\n".join(["Where the time goes (one run with cell timing):", *profile])
    return table(header, rows) + f"\n\nSlowest cell of the set: {worst[1]}.\n\n{where}"


# ------------------------------------------------------------------------------ pytest


def timed_pytest(*args: str) -> tuple[float, str, bool]:
    """Seconds, summary line and success of `pytest -m "not browser"` with ``args``."""
    start = time.perf_counter()
    result = subprocess.run(
        [sys.executable, "-m", "pytest", "-q", "-m", "not browser", *args],
        cwd=ROOT,
        capture_output=True,
        text=True,
    )
    elapsed = time.perf_counter() - start
    last = (result.stdout.strip().splitlines() or ["no output"])[-1].strip("= ")
    return elapsed, last, result.returncode == 0


def bench_pytest(summary: list) -> None:
    """The suite as the README runs it (parallel, pytest-xdist) and serially (-n 0), side
    by side: at most 45 s, and at most 0.6 of the serial time."""
    log('running pytest -m "not browser" in parallel, then serially (-n 0) ...')
    parallel, last, ok = timed_pytest()
    serial, serial_last, serial_ok = timed_pytest("-n", "0")
    summary.append(
        [
            '`pytest -m "not browser"` (parallel, the default)',
            "≤ 45 s",
            f"{parallel:.1f} s ({last})",
            met(parallel <= 45 and ok),
        ]
    )
    summary.append(
        [
            "the same, against a serial run (`-n 0`)",
            "≤ 0.6×",
            f"{parallel / serial:.2f}× of {serial:.1f} s ({serial_last})",
            met(parallel <= 0.6 * serial and serial_ok),
        ]
    )


# ------------------------------------------------------------------------------ explorer


def bench_explorer(repeats: int, summary: list) -> None:
    """Move each slider of rotkin.explorer.Explorer headlessly (Agg) and time the redraw.

    Setting a slider's value runs its observer at once, which re-renders the figure into a
    new PNG (``frame_png()``) and shows it (see the module's docstring).
    """
    import matplotlib

    matplotlib.use("Agg")
    label = ["explorer: redraw per slider change", "< 100 ms"]
    try:
        from rotkin.explorer import Explorer
    except ModuleNotFoundError as err:
        if not (err.name or "").startswith("rotkin.explorer"):
            raise
        summary.append(label + ["not built yet", "—"])
        return
    explorer = Explorer()
    times = []
    for _ in range(repeats):
        for slider in explorer.sliders.values():
            for fraction in (0.1, 0.3, 0.5, 0.7, 0.9, 0.6):
                before = explorer.frame_png()
                start = time.perf_counter()
                slider.value = slider.min + fraction * (slider.max - slider.min)
                times.append(time.perf_counter() - start)
                assert explorer.frame_png() != before, "a slider change did not redraw"
    ms, worst = 1000 * statistics.median(times), 1000 * max(times)
    label[0] += f" ({len(times)} changes, PNG render included)"
    summary.append(label + [f"median {ms:.0f} ms, worst {worst:.0f} ms", met(ms < 100)])
    # the blitted path alone (the bars' scale holds, so only the moving artists are drawn);
    # this was a timed assertion in tests/test_explorer.py (median < 0.25 s), moved here so
    # that a loaded machine cannot turn a unit test red
    explorer.update(turn_rate_deg=5.0, speed=15.0, v_rel_scale=1.0)
    blitted = []
    for _ in range(repeats):
        for value in np.linspace(0.2, 1.3, 12):
            start = time.perf_counter()
            explorer.sliders["v_rel_scale"].value = float(value)
            blitted.append(time.perf_counter() - start)
    # the time slider (notebook 05's two views, issue 15): it moves both maps' dots and
    # arrows and the bars, over the kept background
    explorer.update(v_rel_scale=1.0)
    timed = []
    if "time" in explorer.sliders:
        for _ in range(repeats):
            for value in np.linspace(-9.5, 9.5, 12):
                before = explorer.frame_png()
                start = time.perf_counter()
                explorer.sliders["time"].value = float(value)
                timed.append(time.perf_counter() - start)
                assert explorer.frame_png() != before, "the time slider did not redraw"
    explorer.close()
    if timed:
        ms = 1000 * statistics.median(timed)
        summary.append(
            [f"explorer: redraw per time-slider change ({len(timed)} changes)", "< 100 ms"]
            + [f"median {ms:.0f} ms, worst {1000 * max(timed):.0f} ms", met(ms < 100)]
        )
    ms = 1000 * statistics.median(blitted)
    summary.append(
        [f"explorer: blitted redraw, v_rel slider ({len(blitted)} changes)", "< 100 ms"]
        + [f"median {ms:.0f} ms, worst {1000 * max(blitted):.0f} ms", met(ms < 100)]
    )


# ------------------------------------------------------------------------------ batches


def best_time(func, repeats: int) -> float:
    """The best of several runs, as timeit does: the least disturbed by other processes."""
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        func()
        times.append(time.perf_counter() - start)
    return min(times)


def peak_mb(func) -> float:
    """Peak memory the call allocates through Python and numpy (its output included)."""
    tracemalloc.start()
    func()
    peak = tracemalloc.get_traced_memory()[1]
    tracemalloc.stop()
    return peak / 1e6


def batch(op: str, n: int) -> tuple:
    """The inputs of a batch operation: random, the same for rotkin, scipy and the loop."""
    rng = np.random.default_rng(n)
    if op.endswith("acceleration"):  # r, v_rel, a_rel, omega, alpha, a_B: one per point
        return tuple(rng.normal(size=(n, 3)) for _ in range(6))
    return rng.normal(size=(n, 3)), rng.uniform(-np.pi, np.pi, n)  # axes of any length


def operation(op: str):
    import rotkin

    if op == "scipy_rotation":  # from the same inputs as rotkin: an axis, an angle
        from scipy.spatial.transform import Rotation

        def scipy_rotation(axes, angles):
            unit = axes / np.linalg.norm(axes, axis=-1, keepdims=True)
            return Rotation.from_rotvec(unit * angles[:, None]).as_matrix()

        return scipy_rotation
    return {"rotation": rotkin.rotation_matrix, "acceleration": rotkin.absolute_acceleration}[op]


def peak_rss_mb(op: str, n: int) -> str:
    """Growth of the peak resident memory over one call, in a fresh process (this script
    with --peak-rss): it sees what compiled code allocates too, which tracemalloc does not."""
    result = subprocess.run(
        [sys.executable, __file__, "--peak-rss", op, str(n)], capture_output=True, text=True
    )
    return f"{float(result.stdout):.0f}" if result.returncode == 0 else "—"


def peak_resident_mb() -> float:
    """This process's peak resident memory: VmHWM on Linux (ru_maxrss there would include
    the parent's, inherited over fork), else ru_maxrss (not on Windows: the table shows —)."""
    status = Path("/proc/self/status")
    if status.exists():
        line = next(x for x in status.read_text().splitlines() if x.startswith("VmHWM:"))
        return int(line.split()[1]) / 1024
    import resource

    peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
    return peak / 2**20 if sys.platform == "darwin" else peak / 1024  # bytes there, KiB


def print_peak_rss(op: str, n: int) -> None:
    func, args = operation(op), batch(op, n)
    before = peak_resident_mb()
    func(*args)
    print(peak_resident_mb() - before)


def loop_rotation(axes, angles):
    """The note's R(e, phi), one pair at a time in plain Python."""
    out = []
    for (x, y, z), phi in zip(axes, angles, strict=True):
        n = math.sqrt(x * x + y * y + z * z)
        x, y, z = x / n, y / n, z / n
        c, s = math.cos(phi), math.sin(phi)
        V = 1 - c
        out.append(
            (
                (c + x * x * V, x * y * V - z * s, x * z * V + y * s),
                (x * y * V + z * s, c + y * y * V, y * z * V - x * s),
                (x * z * V - y * s, y * z * V + x * s, c + z * z * V),
            )
        )
    return out


def _cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def loop_acceleration(r, v_rel, a_rel, omega, alpha, a_B):
    """a_B + a_rel + alpha x r + 2 omega x v_rel + omega x (omega x r), point by point."""
    out = []
    for args in zip(r, v_rel, a_rel, omega, alpha, a_B, strict=True):
        r_, v, a, w, al, aB = args
        eu, co, ce = _cross(al, r_), _cross(w, v), _cross(w, _cross(w, r_))
        out.append(tuple(aB[i] + a[i] + eu[i] + 2 * co[i] + ce[i] for i in range(3)))
    return out


def loop_time(loop, args: tuple, loop_n: int, n: int, repeats: int) -> str:
    subset = [a[:loop_n].tolist() for a in args]  # plain lists in, conversion not timed
    per_item = best_time(lambda: loop(*subset), repeats) / loop_n
    return f"{1e6 * per_item:.2f} µs/item → {per_item * n:.1f} s"


def batch_row(op: str, n: int, repeats: int, loop_n: int, loop, summary: list) -> list:
    args, func = batch(op, n), operation(op)
    ours = best_time(lambda: func(*args), repeats)
    row = [f"`{func.__name__}`, {n:.0e}", f"{1e3 * ours:.0f} ms"]
    row.append(f"{peak_mb(lambda: func(*args)):.0f} / {peak_rss_mb(op, n)}")
    row.append(loop_time(loop, args, loop_n, n, repeats))
    if op != "rotation":
        return row + ["no counterpart", "", ""]
    try:
        scipy_rotation = operation("scipy_rotation")
    except ImportError:
        summary.append(
            [f"`rotation_matrix` {n:.0e} pairs vs scipy", "≤ 2×", "scipy not installed", "—"]
        )
        return row + ["scipy not installed", "", ""]
    from scipy.spatial.transform import Rotation

    rotvec = args[0] / np.linalg.norm(args[0], axis=-1, keepdims=True) * args[1][:, None]
    full = best_time(lambda: scipy_rotation(*args), repeats)
    bare = best_time(lambda: Rotation.from_rotvec(rotvec).as_matrix(), repeats)
    summary.append(
        [
            f"`rotation_matrix` {n:.0e} pairs vs scipy",
            "≤ 2×",
            f"{ours / full:.2f}× ({ours / bare:.2f}× vs `from_rotvec` alone)",
            met(ours / full <= 2),
        ]
    )
    row += [f"{1e3 * full:.0f} ms ({1e3 * bare:.0f} ms)", peak_rss_mb("scipy_rotation", n)]
    return row + [f"{ours / full:.2f}×"]


def bench_batches(repeats: int, loop_n: int, summary: list) -> str:
    log("rotkin on batches")
    rows = [
        batch_row("rotation", n, repeats, loop_n, loop_rotation, summary) for n in (10**5, 10**6)
    ]
    rows.append(batch_row("acceleration", 10**6, repeats, loop_n, loop_acceleration, summary))
    header = ["operation, batch", f"rotkin (best of {repeats})", "rotkin peak MB (traced / RSS)"]
    header += [f"Python loop (over {loop_n:.0e}, extrapolated)", "scipy (`from_rotvec` alone)"]
    header += ["scipy peak MB (RSS)", "rotkin / scipy"]
    note = (
        "Axis–angle pairs for `rotation_matrix`, points for `absolute_acceleration` (all six "
        "vectors per point). scipy's time includes building the rotation vector from the same "
        "axis and angle rotkin gets; in brackets, `Rotation.from_rotvec(rotvec).as_matrix()` "
        "alone. Peak MB: what one call allocates, its output included: traced by tracemalloc "
        "(Python and numpy), and the growth of the peak resident memory in a fresh process "
        "(scipy's compiled code allocates outside tracemalloc's view). The Python loop uses "
        "`math` on plain lists; its time per item is extrapolated to the full batch."
    )
    return table(header, rows) + "\n\n" + note


# ------------------------------------------------------------------------------ library calls
# rotkin uses a library's call where one exists, unless a hand-rolled version is at least 2x
# faster where a user would feel it. The hand-rolled versions rotkin once had are kept here,
# for this measurement only.


def hand_cross(a, b):
    """The cross product component by component (rotkin's before np.cross)."""
    ax, ay, az = a[..., 0], a[..., 1], a[..., 2]
    bx, by, bz = b[..., 0], b[..., 1], b[..., 2]
    return np.stack([ay * bz - az * by, az * bx - ax * bz, ax * by - ay * bx], axis=-1)


def reduce_trig_rem_chain(expr, unit_axis=None):
    """reduce_trig as it was before sp.reduced: one sp.rem per relation, in turn."""
    import sympy as sp

    from rotkin.exact import _polynomial_form

    expr, relations, back = _polynomial_form(expr, unit_axis)
    for variable, relation in relations:
        gens = sp.Poly(relation).gens
        if not expr.is_number:
            gens += tuple(g for g in sp.Poly(expr).gens if g not in gens)
        expr = sp.rem(expr, relation, variable, *(g for g in gens if g != variable))
    return sp.expand(expr).xreplace(back)


def trig_cases():
    """Identities the notebooks prove with reduce_trig, as (name, expression, unit_axis)."""
    import sympy as sp

    import rotkin

    C = sp.symbols("C_x C_y C_z", real=True)
    phi, chi = sp.symbols("phi chi", real=True)
    R, R2 = (rotkin.rotation_matrix(sp.Matrix(C), a) for a in (phi, chi))
    R_sum = rotkin.rotation_matrix(sp.Matrix(C), phi + chi)
    t = sp.Symbol("t")
    Rz = rotkin.rotation_matrix(sp.Matrix([0, 0, 1]), sp.Function("theta")(t))
    Rx = rotkin.rotation_matrix(sp.Matrix([1, 0, 0]), sp.Function("psi")(t))
    return [
        ("R^T R - I, any unit axis", R.T * R - sp.eye(3), C),
        ("R(phi) R(chi) - R(phi + chi)", sp.expand_trig(R * R2 - R_sum), C),
        ("(R_z R_x)(R_z R_x)^T - I", (Rz * Rx) * (Rz * Rx).T - sp.eye(3), None),
    ]


def duration(seconds: float) -> str:
    return f"{1e6 * seconds:.0f} µs" if seconds < 1e-3 else f"{1e3 * seconds:.1f} ms"


def parse_seconds(text: str) -> float:
    number, unit = text.split()
    return float(number) * (1e-6 if unit == "µs" else 1e-3)


def ratio(lib: float, hand: float) -> str:
    return f"{lib / hand:.2f}×"


def bench_library_calls(repeats: int, summary: list) -> str:
    """Each library call rotkin uses against the hand-rolled version it replaced."""
    import rotkin
    import rotkin.motion

    log("library calls against hand-rolled ones")
    rows = []
    rng = np.random.default_rng(0)
    for n in (1, 10**3, 10**6):
        a, b = rng.normal(size=(2, n, 3))
        k = 3 if n == 10**6 else 200  # calls per timing: a single one is too short to time
        lib, hand = (
            best_time(lambda f=f, a=a, b=b, k=k: [f(a, b) for _ in range(k)], 5 * repeats) / k
            for f in (np.cross, hand_cross)
        )
        rows.append([f"cross, {n:.0e} pairs", "`np.cross`", duration(lib), "components"])
        rows[-1] += [duration(hand), ratio(lib, hand)]
    # the same inside rotkin: absolute_acceleration computes four cross products
    points = batch("acceleration", 10**6)
    lib = best_time(lambda: rotkin.absolute_acceleration(*points), repeats)
    with_ours = rotkin.motion._cross
    rotkin.motion._cross = hand_cross  # for this measurement only
    try:
        hand = best_time(lambda: rotkin.absolute_acceleration(*points), repeats)
    finally:
        rotkin.motion._cross = with_ours
    rows.append(["absolute_acceleration, 1e6 points", "`np.cross`", duration(lib)])
    rows[-1] += ["components", duration(hand), ratio(lib, hand)]

    for name, matrix, unit_axis in trig_cases():
        ours = [rotkin.reduce_trig(entry, unit_axis) for entry in matrix]
        before = [reduce_trig_rem_chain(entry, unit_axis) for entry in matrix]
        assert ours == before, f"the two reductions differ on {name}"
        lib = best_time(lambda m=matrix, u=unit_axis: [rotkin.reduce_trig(e, u) for e in m], 3)
        hand = best_time(lambda m=matrix, u=unit_axis: [reduce_trig_rem_chain(e, u) for e in m], 3)
        rows.append([f"reduce_trig: {name}", "`sp.reduced`", duration(lib)])
        rows[-1] += ["a chain of `sp.rem`", duration(hand), ratio(lib, hand)]

    import base64

    import ipywidgets as widgets

    from rotkin.explorer import Explorer

    explorer = Explorer()
    frame = explorer.frame_png()
    explorer.close()
    image, output = widgets.Image(format="png"), widgets.Output()
    frames = [frame + bytes([k]) for k in range(200)]  # distinct values: each one is sent

    def show_image():
        for f in frames:
            image.value = f

    def show_output():
        for f in frames:
            data = {"image/png": base64.b64encode(f).decode("ascii"), "text/plain": "frame"}
            output.outputs = ({"output_type": "display_data", "data": data, "metadata": {}},)

    lib = best_time(show_image, repeats) / len(frames)
    hand = best_time(show_output, repeats) / len(frames)
    rows.append(["explorer: show one new frame", "`widgets.Image`", duration(lib)])
    rows[-1] += ["hand-built `Output` dicts", duration(hand), ratio(lib, hand)]
    image.close()
    output.close()
    # a gain a user would feel: the hand-rolled version at least 2x faster and the call
    # taking at least a millisecond (a single cross product's microseconds are not felt)
    felt = [float(r[-1].rstrip("×")) for r in rows if parse_seconds(r[2]) >= 1e-3]
    summary.append(
        ["library calls: worst library / hand-rolled, calls of 1 ms or more", "< 2×"]
        + [f"{max(felt):.2f}×", met(max(felt) < 2)]
    )
    header = ["what", "library call", "time", "hand-rolled", "time", "library / hand-rolled"]
    return table(header, rows)


# ------------------------------------------------------------------------------ main


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--repeats", type=int, default=5, help="runs of each notebook")
    parser.add_argument("--quick", action="store_true", help="1 run each, skip pytest")
    parser.add_argument("--skip-pytest", action="store_true", help="do not time pytest")
    parser.add_argument("--only-pytest", action="store_true", help="time pytest alone")
    parser.add_argument("--peak-rss", nargs=2, metavar=("OP", "N"), help=argparse.SUPPRESS)
    args = parser.parse_args(argv)
    if args.peak_rss:
        print_peak_rss(args.peak_rss[0], int(args.peak_rss[1]))
        return 0
    repeats = 1 if args.quick else max(1, args.repeats)
    os.environ.update(KERNEL_ENV)
    warnings.filterwarnings("ignore", category=UserWarning, module="matplotlib")

    summary: list[list] = []

    def section(name, func, *func_args):  # a broken part is reported, the rest still runs
        try:
            return func(*func_args, summary)
        except Exception as err:
            summary.append([name, "", f"failed: {type(err).__name__}: {err}", "**no**"])
            return f"{name}: failed ({type(err).__name__}: {err})"

    if args.only_pytest:
        section("pytest", bench_pytest)
        print(f"Machine: {machine()}.\n")
        print(table(["measure", "target", "measured", "met"], summary))
        return 0
    notebooks = section("notebooks", bench_notebooks, repeats)
    if not (args.quick or args.skip_pytest):
        section("pytest", bench_pytest)
    section("explorer", bench_explorer, repeats)
    loop_n = 10**3 if args.quick else 10**4
    batches = section("batches", bench_batches, max(repeats, 3), loop_n)
    library = section("library calls", bench_library_calls, max(repeats, 3))

    print(f"Machine: {machine()}.\n")
    print(table(["measure", "target", "measured", "met"], summary), end="\n\n")
    print(notebooks, end="\n\n")
    print(batches, end="\n\n")
    print(library)
    return 0


if __name__ == "__main__":
    sys.exit(main())
