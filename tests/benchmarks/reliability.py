"""Reliability: the notebooks give the same bytes every time, nbval passes run after run,
and the tests leave the checkout as they found it.

    .venv/bin/python tests/benchmarks/reliability.py             # all four parts below
    .venv/bin/python tests/benchmarks/reliability.py --runs 3 --loaded-runs 5
    .venv/bin/python tests/benchmarks/reliability.py --only-loaded   # the flake check alone

1. Determinism: every notebook is executed twice from a copy in a temporary directory (as
   tests/regenerate_notebooks.py does it); the two results must be the same bytes, and equal
   to the stored notebook (else its stored outputs are stale: regenerate it).
2. Stability: nbval over the whole set (`pytest notebooks`), --runs times in a row.
3. Nothing lost: `git status --porcelain` before and after those runs and one full
   `pytest -m "not browser"` must be the same. In a checkout that others edit at the same
   time, a difference may be theirs: run this where nobody else is working.
4. Under load (the flake check): the whole suite, browser test aside, --loaded-runs times
   while a CPU-burning process per core runs beside it, as on a busy laptop or CI runner.
   Each burner stops by itself after a bounded time and is also stopped by its process id
   when the runs end. The target is 0 failures in 5 loaded runs.

Exit status 0 when all hold. Writes nothing that git tracks.
"""

from __future__ import annotations

import argparse
import difflib
import hashlib
import os
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

from notebook_tools import KERNEL_ENV, NOTEBOOKS, ROOT, execute, notebook_paths, to_text  # noqa: E402


def git(*args: str) -> str:
    return subprocess.run(
        ["git", *args], cwd=ROOT, capture_output=True, text=True, check=True
    ).stdout


def git_state() -> str:
    """`git status --porcelain`, and a digest of the uncommitted changes' contents (a file
    already modified could be modified further and stay " M")."""
    digest = hashlib.sha256(git("diff", "HEAD", "--binary").encode()).hexdigest()[:16]
    return git("status", "--porcelain") + f"(uncommitted changes, digest {digest})\n"


def first_difference(a: str, b: str, names: tuple[str, str]) -> str:
    diff = difflib.unified_diff(a.splitlines(), b.splitlines(), *names, lineterm="", n=0)
    return "\n".join(f"      {line[:120]}" for line in list(diff)[:8])


def determinism() -> bool:
    print("## Determinism: each notebook executed twice from a temporary copy\n")
    print("| notebook | same bytes twice | equals the stored notebook |\n| --- | --- | --- |")
    ok, details = True, []
    with tempfile.TemporaryDirectory() as tmp:
        copy = Path(tmp) / "notebooks"
        shutil.copytree(NOTEBOOKS, copy, ignore=shutil.ignore_patterns(".ipynb_checkpoints"))
        for original in notebook_paths():
            name = str(original.relative_to(NOTEBOOKS))
            stored = (copy / name).read_text(encoding="utf-8")
            try:
                first, second = (to_text(execute(copy / name)) for _ in range(2))
            except Exception as err:  # a broken notebook: report it and go on
                print(f"| `{name}` | fails: {getattr(err, 'ename', type(err).__name__)} | |")
                ok = False
                continue
            same, fresh = first == second, first == stored
            print(f"| `{name}` | {yes(same)} | {yes(fresh, 'STALE')} |")
            if not same:
                details += [f"{name}:", first_difference(first, second, ("run 1", "run 2"))]
            if not fresh:
                details += [f"{name}:", first_difference(stored, first, ("stored", "fresh"))]
            ok = ok and same and fresh
    if details:
        print("\nFirst differences:\n" + "\n".join(details))
    return ok


def yes(ok: bool, no: str = "no", yes: str = "yes") -> str:
    return yes if ok else f"**{no}**"


def pytest(*args: str) -> tuple[bool, float, str]:
    """Run pytest (browser test aside); (passed?, seconds, summary line and failures)."""
    start = time.perf_counter()
    result = subprocess.run(
        [sys.executable, "-m", "pytest", "-q", "-m", "not browser", *args],
        cwd=ROOT,
        capture_output=True,
        text=True,
    )
    lines = result.stdout.strip().splitlines() or ["no output"]
    failed = [line for line in lines if line.startswith(("FAILED", "ERROR"))][:5]
    summary = "; ".join([lines[-1].strip("= "), *failed])
    return result.returncode == 0, time.perf_counter() - start, summary


def stability(runs: int) -> bool:
    print(f"\n## Stability: nbval over the whole set, {runs} runs in a row\n")
    passes = 0
    for run in range(1, runs + 1):
        ok, seconds, last = pytest("notebooks")
        passes += ok
        print(f"- run {run}: {yes(ok, 'FAIL', 'pass')} in {seconds:.0f} s ({last})")
    print(f"\n{passes}/{runs} runs passed.")
    return passes == runs


#: what each burner runs: a busy loop that ends by itself after its argument's seconds
BURN = (
    "import sys, time\n"
    "end = time.monotonic() + float(sys.argv[1])\n"
    "while time.monotonic() < end: pass"
)


def loaded(runs: int, max_seconds: float = 1800) -> bool:
    """The suite (browser aside) ``runs`` times beside one CPU burner per core."""
    print(f"\n## Under load: the suite {runs} times beside {os.cpu_count()} CPU burners\n")
    burners = [
        subprocess.Popen([sys.executable, "-c", BURN, str(max_seconds)])
        for _ in range(os.cpu_count() or 1)
    ]
    failures = 0
    try:
        for run in range(1, runs + 1):
            ok, seconds, last = pytest()
            failures += not ok
            print(f"- run {run}: {yes(ok, 'FAIL', 'pass')} in {seconds:.0f} s ({last})")
    finally:
        for burner in burners:  # stopped by id, whether or not its time has run out
            burner.terminate()
            burner.wait(timeout=10)
    print(f"\n{failures} failures in {runs} loaded runs (target: 0).")
    return failures == 0


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--runs", type=int, default=10, help="nbval runs in a row (default 10)")
    parser.add_argument("--loaded-runs", type=int, default=5, help="suite runs under load")
    parser.add_argument("--only-loaded", action="store_true", help="the flake check alone")
    args = parser.parse_args(argv)
    os.environ.update(KERNEL_ENV)
    if args.only_loaded:
        return 0 if loaded(args.loaded_runs) else 1

    before = git_state()
    deterministic = determinism()
    stable = stability(args.runs)
    ok, seconds, last = pytest()
    print("\n## Nothing lost\n")
    print(f'full `pytest -m "not browser"`: {yes(ok, "FAIL", "pass")} in {seconds:.0f} s ({last})')
    after = git_state()
    clean = before == after
    if clean:
        print("`git status --porcelain` is the same before and after the runs.")
    else:
        print("`git status --porcelain` CHANGED during the runs (the tests, or someone else):")
        print(first_difference(before, after, ("before", "after")))
    unflaky = loaded(args.loaded_runs)
    print(
        f"\nDeterministic: {deterministic}. Stable: {stable}. Full pytest: {ok}. "
        f"Clean: {clean}. No failure under load: {unflaky}."
    )
    return 0 if deterministic and stable and ok and clean and unflaky else 1


if __name__ == "__main__":
    sys.exit(main())
