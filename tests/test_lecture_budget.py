"""A lecture is one class of physics on the page: each of 01-05 (both editions) stays within
the counts below, and what goes beyond the note sits in its appendix, notebooks/further/.

    python tests/test_lecture_budget.py            # print every lecture's counts

The counts (issue "The lecture and its appendix"): cells in all, code cells, non-blank code
lines, `assert` lines, output lines with a ✓, and figures or animations (image outputs).
"""

from __future__ import annotations

import re
import sys
from pathlib import Path

import nbformat
import pytest

sys.path.insert(0, str(Path(__file__).resolve().parent))

from notebook_tools import NOTEBOOKS  # noqa: E402

#: the most (or, for figures, the fewest) each lecture may have
LIMITS = {"cells": 45, "code cells": 14, "code lines": 110, "asserts": 10, "✓ lines": 10}
MIN_FIGURES = 3
LECTURES = sorted(NOTEBOOKS.glob("0[1-5]_*.ipynb")) + sorted(NOTEBOOKS.glob("ja/0[1-5]_*.ipynb"))
IMAGE_TYPES = ("image/png", "image/gif", "image/jpeg", "image/svg+xml")


def counts(nb) -> dict[str, int]:
    """The budget's counts of one notebook."""
    code = [c for c in nb.cells if c.cell_type == "code"]
    lines = [line for c in code for line in c.source.splitlines() if line.strip()]
    outputs = [o for c in code for o in c.get("outputs", [])]
    texts = []
    for o in outputs:
        if o.output_type == "stream":
            texts.append(o.text)
        elif "text/plain" in o.get("data", {}):
            texts.append(o.data["text/plain"])
    return {
        "cells": len(nb.cells),
        "code cells": len(code),
        "code lines": len(lines),
        "asserts": sum(bool(re.match(r"\s*assert\b", line)) for line in lines),
        "✓ lines": sum(line.count("✓") > 0 for t in texts for line in t.splitlines()),
        "figures": sum(any(k in o.get("data", {}) for k in IMAGE_TYPES) for o in outputs),
    }


def appendix_of(lecture: Path) -> Path:
    return lecture.parent / "further" / lecture.name


@pytest.mark.parametrize("path", LECTURES, ids=lambda p: str(p.relative_to(NOTEBOOKS)))
def test_each_lecture_stays_within_one_class(path):
    found = counts(nbformat.read(path, as_version=4))
    over = {k: f"{found[k]} > {v}" for k, v in LIMITS.items() if found[k] > v}
    assert not over, f"{path.name} is over its budget: {over}"
    assert found["figures"] >= MIN_FIGURES, f"{path.name}: {found['figures']} figures"


@pytest.mark.parametrize("path", LECTURES, ids=lambda p: str(p.relative_to(NOTEBOOKS)))
def test_each_lecture_has_its_appendix(path):
    appendix = appendix_of(path)
    assert appendix.exists(), f"{path.name} has no appendix at {appendix.relative_to(NOTEBOOKS)}"
    title = nbformat.read(appendix, as_version=4).cells[0].source
    assert path.stem[:2] in title.split("\n", 1)[0], f"{appendix.name}: title names no lecture"


def test_the_counts_are_what_they_say():
    nb = nbformat.v4.new_notebook()
    nb.cells = [
        nbformat.v4.new_markdown_cell("# t"),
        nbformat.v4.new_code_cell("x = 1\n\nassert x == 1\nprint('ok ✓')"),
    ]
    nb.cells[1].outputs = [
        nbformat.v4.new_output("stream", name="stdout", text="ok ✓\n"),
        nbformat.v4.new_output("display_data", data={"image/png": "", "text/plain": "<Figure>"}),
    ]
    assert counts(nb) == {
        "cells": 2,
        "code cells": 1,
        "code lines": 3,
        "asserts": 1,
        "✓ lines": 1,
        "figures": 1,
    }


def test_the_readme_lists_every_notebook_in_each_language():
    """The README's two notebook tables (English, and はじめに's) name every notebook of their
    edition, each lecture's appendix included."""
    readme = (NOTEBOOKS.parent / "README.md").read_text(encoding="utf-8")
    english = readme.split("## The notebooks", 1)[1].split("\n\n", 2)[1]
    japanese = readme.split("## はじめに", 1)[1].split("| ノートブック |", 1)[1].split("\n\n", 1)[0]
    for table, edition in ((english, False), (japanese, True)):
        listed = set(re.findall(r"^\| `([^`]+\.ipynb)` \|", table, re.M))
        paths = [p.relative_to(NOTEBOOKS).as_posix() for p in NOTEBOOKS.rglob("*.ipynb")]
        wanted = {p for p in paths if p.startswith("ja/") == edition}
        assert listed == wanted, (
            f"missing {sorted(wanted - listed)}, extra {sorted(listed - wanted)}"
        )


if __name__ == "__main__":
    paths = [Path(p).resolve() for p in sys.argv[1:]] or LECTURES
    print(f"{'notebook':44} " + " ".join(f"{k:>10}" for k in [*LIMITS, "figures"]))
    for p in paths:
        c = counts(nbformat.read(p, as_version=4))
        print(f"{str(p.relative_to(NOTEBOOKS)):44} " + " ".join(f"{v:>10}" for v in c.values()))
