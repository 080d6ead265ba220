"""Build the book: one static HTML site per edition from the stored notebooks, offline.

    python book/build.py             # both editions -> book/_build/html/en, book/_build/html/ja
    python book/build.py --student   # the same without the worked solutions
    python book/build.py --edition ja --out /tmp/site

Run it with the book's environment (README, "Reading without installing: the book"). No
notebook is executed: the pages show the outputs stored in the notebooks. The notebooks are
found by globbing notebooks/ (and notebooks/ja/), so a new lecture or appendix appears by
itself, in this order: 00, the lectures, their appendices (further/), the exercises, the
solutions (solutions/), and the formula sheet.
"""

from __future__ import annotations

import argparse
import json
import os
import re
import shutil
import subprocess
import sys
import time
from pathlib import Path

BOOK = Path(__file__).resolve().parent
ROOT = BOOK.parent
EDITIONS = {"en": ROOT / "notebooks", "ja": ROOT / "notebooks" / "ja"}
OTHER = {"en": "ja", "ja": "en"}

WORDS = {
    "en": {
        "title": "Rotation kinematics, derived and checked",
        "intro": (
            "The notebooks of the set, as they are stored: every output was computed by the "
            "notebook itself and is checked by the test suite. Nothing here runs; to run a "
            "notebook, each page names the command."
        ),
        "other": (
            '日本語版はこちら：<a class="other-edition" href="../ja/index.html" lang="ja">'
            "回転のキネマティクス</a>"
        ),
        "start": "Start here",
        "lectures": "Lectures",
        "further": "Going further (appendices)",
        "exercises": "Exercises",
        "solutions": "Solutions",
        "sheet": "Formula sheet",
        "pages": "The pages",
        "student": "This is the student edition: the worked solutions are not in it.",
    },
    "ja": {
        "title": "回転のキネマティクス：導き、計算機で確かめる",
        "intro": (
            "ノートブック集を、保存されたとおりに読める形にしたもの。出力はどれもノートブック"
            "自身が計算したもので、テストが確かめている。ここでは何も実行しない。実行するための"
            "コマンドは各ページに書いてある。"
        ),
        "other": (
            'English edition: <a class="other-edition" href="../en/index.html" lang="en">'
            "Rotation kinematics</a>"
        ),
        "start": "はじめに",
        "lectures": "講義",
        "further": "発展（付録）",
        "exercises": "演習問題",
        "solutions": "解答",
        "sheet": "公式集",
        "pages": "ページ一覧",
        "student": "学生用の版：解答は含まない。",
    },
}


def notebook_order(source: Path, *, student: bool) -> dict[str, list[str]]:
    """The edition's notebooks (paths relative to ``source``, no suffix), part by part."""
    top = sorted(p for p in source.glob("[0-9][0-9]_*.ipynb"))
    parts = {
        "start": [p.stem for p in top if p.name.startswith("00_")],
        "lectures": [
            p.stem for p in top if not p.name.startswith("00_") and "exercises" not in p.stem
        ],
        "further": [f"further/{p.stem}" for p in sorted(source.glob("further/*.ipynb"))],
        "exercises": [p.stem for p in top if "exercises" in p.stem],
        "solutions": []
        if student
        else [f"solutions/{p.stem}" for p in sorted(source.glob("solutions/*.ipynb"))],
    }
    return parts


def cell_text(cell: dict) -> str:
    source = cell["source"]
    return "".join(source) if isinstance(source, list) else source


def the_map(start: Path, present: set[str]) -> str:
    """00's map: its first ``## `` slide and the ``### `` slides under it, with each
    notebook's name linked to its page when the edition has it."""
    cells = json.loads(start.read_text(encoding="utf-8"))["cells"]
    picked: list[str] = []
    for cell in cells:
        if cell["cell_type"] != "markdown":
            continue
        if cell.get("metadata", {}).get("slideshow", {}).get("slide_type") == "notes":
            continue
        text = cell_text(cell).strip()
        if text.startswith("## "):
            if picked:
                break
            picked.append(text)
        elif picked and text.startswith("### "):
            picked.append(text)

    def link(match: re.Match) -> str:
        name = match.group(1)
        return f"[`{name}`]({name}.ipynb)" if name in present else match.group(0)

    return re.sub(r"`((?:further/|solutions/)?\d\d_[a-z_]+)`", link, "\n\n".join(picked))


def index_page(edition: str, parts: dict[str, list[str]], map_text: str, student: bool) -> str:
    words = WORDS[edition]
    lines = [f"# {words['title']}", "", words["intro"], "", words["other"], ""]
    if student:
        lines += [f"*{words['student']}*", ""]
    lines += [map_text, "", f"## {words['pages']}", ""]
    for part in ("start", "lectures", "further", "exercises", "solutions"):
        if parts[part]:
            lines += [
                "```{toctree}",
                f":caption: {words[part]}",
                ":maxdepth: 1",
                "",
                *parts[part],
                "```",
                "",
            ]
    lines += ["```{toctree}", f":caption: {words['sheet']}", ":maxdepth: 1", "", "formulas", "```"]
    return "\n".join(lines) + "\n"


def run_command(edition: str) -> str:
    """The README's command that opens 00, with {path} where the notebook's path goes."""
    readme = (ROOT / "README.md").read_text(encoding="utf-8")
    found = re.search(
        r"^(python3 -m venv .*jupyter lab )notebooks/00_start_here\.ipynb$", readme, re.M
    )
    if not found:
        raise SystemExit("build.py: README.md no longer has the command that opens 00")
    folder = "notebooks/ja/" if edition == "ja" else "notebooks/"
    return found.group(1) + folder + "{path}"


def stage(edition: str, staging: Path, *, student: bool) -> dict[str, list[str]]:
    """Copy the edition's notebooks (as stored) and write its landing page and formula sheet."""
    source = EDITIONS[edition]
    parts = notebook_order(source, student=student)
    if staging.exists():
        shutil.rmtree(staging)
    staging.mkdir(parents=True)
    names = [name for part in parts.values() for name in part]
    for name in names:
        target = staging / f"{name}.ipynb"
        target.parent.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(source / f"{name}.ipynb", target)
    map_text = the_map(source / f"{parts['start'][0]}.ipynb", set(names)) if parts["start"] else ""
    (staging / "index.md").write_text(
        index_page(edition, parts, map_text, student), encoding="utf-8"
    )
    shutil.copyfile(BOOK / "pages" / f"formulas.{edition}.md", staging / "formulas.md")
    return parts


CHOOSER = """<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8">
<title>Rotation kinematics · 回転のキネマティクス</title></head>
<body><h1>Rotation kinematics · 回転のキネマティクス</h1>
<ul><li><a href="en/index.html">English</a></li><li><a href="ja/index.html">日本語</a></li></ul>
</body></html>
"""


#: the bundled MathJax's combined builds the pages never load (they load tex-chtml.js, which
#: holds the loader, TeX input and HTML output; fonts and extensions stay for it to fetch)
UNUSED_MATHJAX = [
    "latest.js",
    "mml-chtml.js",
    "mml-svg.js",
    "node-main.js",
    "tex-chtml-full-speech.js",
    "tex-chtml-full.js",
    "tex-mml-chtml.js",
    "tex-mml-svg.js",
    "tex-svg-full.js",
    "tex-svg.js",
    "output/svg",
    "output/svg.js",
]


def prune_mathjax(folder: Path) -> None:
    """Leave out the MathJax files no page loads: about 15 MB of the site's 38 MB."""
    for name in UNUSED_MATHJAX:
        path = folder / name
        if path.is_dir():
            shutil.rmtree(path)
        elif path.exists():
            path.unlink()


def build(edition: str, out: Path, *, student: bool, quiet: bool = True) -> Path:
    """Stage, build and place one edition; returns its folder, ``out/<edition>``."""
    # each edition in a work folder of its own: myst-nb writes its outputs next to the
    # Sphinx output folder, and the two editions' notebooks share their names
    work = out.parent / f".work-{out.name}" / edition
    staging = work / "src"
    stage(edition, staging, student=student)
    command = [
        sys.executable,
        "-m",
        "sphinx",
        "-b",
        "html",
        "-c",
        str(BOOK),
        "-d",
        str(work / "doctrees"),
        "-D",
        f"rotkin_run_command={run_command(edition)}",
        str(staging),
        str(work / "html"),
    ]
    if quiet:
        command.insert(3, "-q")
    env = {**os.environ, "BOOK_EDITION": edition}
    subprocess.run(command, check=True, env=env)
    prune_mathjax(work / "html" / "_static" / "mathjax")
    html = out / edition
    if html.exists():
        shutil.rmtree(html)
    shutil.move(work / "html", html)
    return html


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--student", action="store_true", help="leave out the solutions")
    parser.add_argument(
        "--edition",
        choices=sorted(EDITIONS),
        action="append",
        help="build only this edition (may be given twice); default both",
    )
    parser.add_argument(
        "--out",
        type=Path,
        default=BOOK / "_build" / "html",
        help="where the sites go, one folder per edition (book/_build/html)",
    )
    parser.add_argument("--verbose", action="store_true", help="show Sphinx's progress")
    args = parser.parse_args(argv)
    out = args.out.resolve()
    out.mkdir(parents=True, exist_ok=True)
    (out / "index.html").write_text(CHOOSER, encoding="utf-8")
    for edition in args.edition or ["en", "ja"]:
        start = time.perf_counter()
        html = build(edition, out, student=args.student, quiet=not args.verbose)
        print(f"book: {edition} -> {html}/index.html ({time.perf_counter() - start:.0f} s)")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
