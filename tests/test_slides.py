"""Every notebook is also a slideshow (RISE, the presenter's mode): the title and each `## `
section start a slide, and nothing else does, so an instructor steps through one idea per
slide. These tests read the cells' `metadata.slideshow.slide_type`; the slideshow itself is
tested in a real browser in tests/test_browser.py.
"""

from __future__ import annotations

#: what RISE understands; "-" (or no marker) continues the current slide
SLIDE_TYPES = {"slide", "subslide", "fragment", "skip", "notes", "-"}


def slide_type(cell) -> str | None:
    return cell.metadata.get("slideshow", {}).get("slide_type")


def is_section(cell) -> bool:
    return cell.cell_type == "markdown" and cell.source.startswith("## ")


def test_title_cell_is_a_slide(nb):
    assert slide_type(nb.cells[0]) == "slide", "the title cell must open the first slide"


def test_each_section_is_a_slide(nb):
    sections = [(i, c) for i, c in enumerate(nb.cells) if is_section(c)]
    assert sections, "no `## ` section: the notebook would be a single slide"
    for i, cell in sections:
        heading = cell.source.splitlines()[0]
        assert slide_type(cell) == "slide", f"cell {i} {heading!r} has no slide metadata"


def test_only_titles_and_sections_start_slides(nb):
    for i, cell in enumerate(nb.cells[1:], start=1):
        if slide_type(cell) == "slide":
            assert is_section(cell), f"cell {i} starts a slide but is not a `## ` section"


def test_headings_open_their_cells(nb):
    """A `#`/`##` heading in the middle of a cell would not start a slide of its own."""
    for i, cell in enumerate(nb.cells):
        if cell.cell_type != "markdown":
            continue
        fenced = False
        for line in cell.source.splitlines()[1:]:
            fenced ^= line.lstrip().startswith("```")  # a code block's comments are no headings
            if not fenced:
                assert not line.startswith(("# ", "## ")), f"cell {i}: heading {line!r} mid-cell"


def test_slide_types_are_known(nb):
    for i, cell in enumerate(nb.cells):
        kind = slide_type(cell)
        assert kind is None or kind in SLIDE_TYPES, f"cell {i}: unknown slide_type {kind!r}"


def test_what_to_remember_is_the_last_section(nb):
    sections = [c.source.splitlines()[0] for c in nb.cells if is_section(c)]
    assert sections and sections[-1] == "## What to remember", f"last section: {sections[-1:]}"
