"""Re-execute notebooks in place and store their outputs (the maintainer's command).

    python tests/regenerate_notebooks.py                 # every notebook
    python tests/regenerate_notebooks.py notebooks/02_small_angle_limit.ipynb
    python tests/regenerate_notebooks.py --check         # change nothing; fail if stale

Each notebook runs top to bottom in a fresh kernel with PYTHONHASHSEED=0 and no timing
metadata, so running this twice gives the same bytes. A notebook with uncommitted changes
(someone's own work, perhaps a student's answers) is left alone unless --force is given.
"""

from __future__ import annotations

import argparse
import subprocess
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

from notebook_tools import ROOT, execute, notebook_paths, to_text  # noqa: E402


def has_uncommitted_changes(path: Path) -> bool:
    result = subprocess.run(
        ["git", "status", "--porcelain", "--", str(path)],
        cwd=ROOT,
        capture_output=True,
        text=True,
    )
    if result.returncode != 0:  # not a git checkout: nothing to protect against
        return False
    return bool(result.stdout.strip()) and not result.stdout.startswith("??")


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("notebooks", nargs="*", type=Path, help="default: all of them")
    parser.add_argument("--check", action="store_true", help="compare only, write nothing")
    parser.add_argument(
        "--force", action="store_true", help="overwrite notebooks with uncommitted changes"
    )
    args = parser.parse_args(argv)
    paths = [p.resolve() for p in args.notebooks] or notebook_paths()
    stale = []
    for path in paths:
        rel = path.relative_to(ROOT)
        if not args.check and not args.force and has_uncommitted_changes(path):
            print(f"skipped {rel}: it has uncommitted changes (commit them, or use --force)")
            stale.append(rel)
            continue
        text = to_text(execute(path))
        if path.read_text(encoding="utf-8") == text:
            print(f"unchanged {rel}")
            continue
        if args.check:
            print(f"STALE {rel}: its stored outputs differ from a fresh run")
            stale.append(rel)
        else:
            path.write_text(text, encoding="utf-8")
            print(f"wrote {rel}")
    return 1 if stale else 0


if __name__ == "__main__":
    sys.exit(main())
