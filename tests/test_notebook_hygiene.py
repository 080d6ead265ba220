"""Stored notebook outputs are what nbval compares against, so they must be honest and
deterministic. These tests fail when a notebook would pass nbval vacuously or hides a problem.
"""

from __future__ import annotations

import ast
import base64
import re
import subprocess

from notebook_tools import ROOT, notebook_paths

NOTEBOOKS = notebook_paths()

FORBIDDEN_IN_OUTPUT = {
    "a memory address": re.compile(r"\b0x[0-9a-fA-F]{6,}\b"),
    "a kernel temp path": re.compile(r"/tmp/ipykernel_\d+"),
    "an absolute path": re.compile(r"(?:^|[\s'\"(=])/(?:[\w.-]+/){2,}[\w.-]+"),
    "a timing": re.compile(r"(CPU times|Wall time):"),
    "a printed set": re.compile(r"^\{[^:{}]*\}$", re.MULTILINE),
}


def code_cells(nb):
    return [c for c in nb.cells if c.cell_type == "code" and c.source.strip()]


def output_text(output) -> str:
    parts = [output.get("text", "")]
    parts += [v for k, v in output.get("data", {}).items() if k.startswith("text/")]
    return "".join("".join(p) if isinstance(p, list) else str(p) for p in parts)


def test_there_are_notebooks():
    assert (ROOT / "notebooks" / "00_start_here.ipynb") in NOTEBOOKS


def test_kernel_is_python3(nb):
    assert nb.metadata.get("kernelspec", {}).get("name") == "python3"


def test_opens_with_a_title(nb):
    first = nb.cells[0]
    assert first.cell_type == "markdown" and first.source.lstrip().startswith("# ")


def test_run_top_to_bottom(nb):
    counts = [c.execution_count for c in code_cells(nb)]
    assert counts, "a notebook without code cells would pass nbval vacuously"
    assert counts == list(range(1, len(counts) + 1)), f"execution counts {counts}"


def test_has_outputs_to_compare(nb):
    assert any(c.outputs for c in code_cells(nb)), "no stored output: nbval would compare nothing"


def test_no_stored_errors(nb):
    for i, cell in enumerate(code_cells(nb)):
        for out in cell.outputs:
            assert out.output_type != "error", f"code cell {i}: stored {out.get('ename')}"
            if out.output_type == "stream":
                assert out.name != "stderr", f"code cell {i}: stored stderr {out.text[:200]!r}"


def test_streams_are_stored_whole(nb):
    """Prints split into pieces at random points would make regeneration non-deterministic."""
    for i, cell in enumerate(code_cells(nb)):
        kinds = [out.output_type for out in cell.outputs]
        for a, b in zip(cell.outputs, cell.outputs[1:], strict=False):
            split = a.output_type == b.output_type == "stream" and a.name == b.name
            assert not split, f"code cell {i}: a {a.name} stream stored in pieces {kinds}"


def test_no_timing_metadata(nb):
    for i, cell in enumerate(code_cells(nb)):
        assert "execution" not in cell.metadata, f"code cell {i}: timing metadata stored"


def test_outputs_are_deterministic_text(nb):
    for i, cell in enumerate(code_cells(nb)):
        for out in cell.outputs:
            text = output_text(out)
            for what, pattern in FORBIDDEN_IN_OUTPUT.items():
                assert not pattern.search(text), f"code cell {i}: output holds {what}"


def gifs_in(cell) -> list[bytes]:
    return [
        base64.b64decode(out["data"]["image/gif"])
        for out in cell.outputs
        if "image/gif" in out.get("data", {})
    ]


def run_now(source: str) -> str:
    """The statements a cell runs when it runs: a function or class it only defines draws
    nothing yet (its call, in a later cell, is what must end in plt.show())."""
    tree = ast.parse(source)
    tree.body = [n for n in tree.body if not isinstance(n, ast.FunctionDef | ast.ClassDef)]
    return ast.unparse(tree)


def test_plot_cells_end_with_show(nb):
    """A figure is stored as PNG and the cell ends in plt.show(), not a bare `;` or call;
    a cell that films its figure stores an animated GIF instead (rotkin.animation)."""
    for i, cell in enumerate(code_cells(nb)):
        src = cell.source.rstrip()
        draws = re.search(r"\bplt\.(subplots|figure)\(|\.plot\(|\.quiver\(", run_now(src))
        if not draws or gifs_in(cell):
            continue
        assert src.endswith("plt.show()"), f"code cell {i} draws but does not end in plt.show()"
        kinds = {k for out in cell.outputs for k in out.get("data", {})}
        assert "image/png" in kinds, f"code cell {i}: no PNG figure stored"


#: an animation stays small enough to store, to diff and to load on a slide
MAX_GIF_BYTES = 1_000_000


def test_animations_move_and_stay_small(nb):
    from rotkin.animation import gif_frame_count

    for i, cell in enumerate(code_cells(nb)):
        for data in gifs_in(cell):
            assert gif_frame_count(data) > 1, f"code cell {i}: a GIF of one frame stands still"
            assert len(data) <= MAX_GIF_BYTES, f"code cell {i}: a GIF of {len(data)} bytes"


#: the whole notebooks/ folder, as a clone holds it
MAX_NOTEBOOKS_BYTES = 15_000_000


#: inline math, $…$, which may run over a line break but not a blank line (display math and
#: code spans are taken out first)
INLINE_MATH = re.compile(r"(?<!\$)\$(?!\$)((?:[^$\n]|\n(?![ \t]*\n))+?)\$(?!\$)")


def test_inline_math_has_no_space_inside_its_dollars(nb):
    """`$\\hat k = $` is not math to pandoc (a space before the closing $): the LaTeX and
    PDF routes print it raw."""
    for i, cell in enumerate(nb.cells):
        if cell.cell_type != "markdown":
            continue
        text = re.sub(r"\$\$.*?\$\$|`[^`\n]*`", "", cell.source, flags=re.S)
        for found in INLINE_MATH.finditer(text):
            body = found.group(1)
            assert body == body.strip(), f"cell {i}: {found.group(0)!r}"


def test_the_notebooks_folder_stays_small():
    size = sum(p.stat().st_size for p in (ROOT / "notebooks").rglob("*.ipynb"))
    assert size < MAX_NOTEBOOKS_BYTES, f"notebooks/ holds {size / 1e6:.1f} MB"


def test_no_tracked_checkpoints():
    tracked = subprocess.run(
        ["git", "ls-files"], cwd=ROOT, capture_output=True, text=True, check=False
    ).stdout.splitlines()
    generated = [p for p in tracked if re.search(r"(^|/)(\.ipynb_checkpoints|__pycache__)/", p)]
    assert not generated
