"""Every notebook is also a slideshow (RISE, the presenter's mode): the title and each `## `
section start a slide, and nothing else does; a long section goes on in subslides, so an
instructor steps through one idea per slide. Every slide and subslide carries one speaker
note (a RISE "notes" cell, shown in the speaker view) that says how many minutes it takes,
and the title slide's note gives the total. These tests read the cells'
`metadata.slideshow.slide_type`; the slideshow itself (every slide fits a 1280x720 screen)
is tested in a real browser in tests/test_browser.py.
"""

from __future__ import annotations

import re

import nbformat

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


def japanese(nb) -> bool:
    """Whether the notebook belongs to the Japanese edition (notebooks/ja/, which marks its
    notebooks with ``"edition": "ja"`` in their metadata; tests/test_editions.py checks it)."""
    return nb.metadata.get("edition") == "ja"


#: the last section's heading in each edition
LAST_SECTION = {False: "## What to remember", True: "## まとめ"}


def test_what_to_remember_is_the_last_section(nb):
    sections = [c.source.splitlines()[0] for c in nb.cells if is_section(c)]
    last = LAST_SECTION[japanese(nb)]
    assert sections and sections[-1] == last, f"last section: {sections[-1:]}, not {last!r}"


#: the first words of a speaker note, in each edition: the title slide's, and every other's
#: A note is one blockquote paragraph ("> " opens it, the lines after it continue it), so the
#: notebook view sets it apart from the lecture with a bar and an indent while RISE's speaker
#: view shows it whole (a cell with its source hidden would show only its first line there).
TITLE_NOTE = {
    False: re.compile(r"^> \*\*Instructor · (\d+) min in all · this slide (\d+) min\.\*\* \S"),
    True: re.compile(r"^> \*\*講師用 · 全 (\d+) 分 · このスライド (\d+) 分。\*\*\s?\S"),
}
SLIDE_NOTE = {
    False: re.compile(r"^> \*\*Instructor · (\d+) min\.\*\* \S"),
    True: re.compile(r"^> \*\*講師用 · (\d+) 分。\*\*\s?\S"),
}
#: a line that would end the note's blockquote paragraph and start a block of its own
BLOCK_START = re.compile(r"^\s*([-*+]\s|>|#{1,6}\s|\||\d+[.)]\s|```)|^\s*$")


def slides_of(nb) -> list[list]:
    """The cells of each slide and subslide, in order (a "skip" cell belongs to none)."""
    groups: list[list] = []
    for cell in nb.cells:
        if slide_type(cell) in ("slide", "subslide") or not groups:
            groups.append([])
        groups[-1].append(cell)
    return groups


def heading_of(group) -> str:
    return group[0].source.splitlines()[0][:70] if group[0].source else "(empty cell)"


def test_every_slide_has_one_speaker_note(nb):
    for group in slides_of(nb):
        notes = [c for c in group if slide_type(c) == "notes"]
        assert len(notes) == 1, f"slide {heading_of(group)!r} has {len(notes)} speaker notes"
        assert notes[0].cell_type == "markdown", f"slide {heading_of(group)!r}: a code note"


def test_speaker_notes_are_set_apart_as_one_quoted_paragraph(nb):
    for group in slides_of(nb):
        for note in (c.source for c in group if slide_type(c) == "notes"):
            assert note.startswith("> "), f"slide {heading_of(group)!r}: the note is not quoted"
            breaks = [line for line in note.splitlines()[1:] if BLOCK_START.match(line)]
            assert not breaks, f"slide {heading_of(group)!r}: the quote ends at {breaks[0]!r}"


def test_speaker_notes_give_minutes_that_add_up(nb):
    groups = slides_of(nb)
    minutes = []
    for i, group in enumerate(groups):
        note = next(c for c in group if slide_type(c) == "notes").source
        pattern = (TITLE_NOTE if i == 0 else SLIDE_NOTE)[japanese(nb)]
        found = pattern.match(note)
        assert found, f"slide {heading_of(group)!r}: the note must start like {pattern.pattern!r}"
        minutes.append(int(found.group(found.lastindex)))
        if i == 0:
            total = int(found.group(1))
    assert all(m >= 1 for m in minutes), f"a slide of 0 minutes: {minutes}"
    added = sum(minutes)
    assert added == total, f"the title note says {total} min in all; the slides add {added}"


def test_the_readme_gives_each_notebooks_minutes():
    """The README's timings table (under <!-- timings -->) says what the notebooks say."""
    from notebook_tools import NOTEBOOKS, ROOT

    readme = (ROOT / "README.md").read_text(encoding="utf-8")
    table = readme.split("<!-- timings -->", 1)[1].strip().split("\n\n", 1)[0]
    rows = re.findall(r"^\| `([^`]+)` \| (\d+) \| (\d+) \|$", table, re.M)
    english = sorted(p for p in NOTEBOOKS.rglob("*.ipynb") if "ja" not in p.parts)
    expected = []
    for path in english:
        nb = nbformat.read(path, as_version=4)
        groups = slides_of(nb)
        note = next(c for c in groups[0] if slide_type(c) == "notes").source
        total = TITLE_NOTE[False].match(note).group(1)
        parts = sum(slide_type(c) in ("slide", "subslide") for c in nb.cells)
        expected.append((path.relative_to(NOTEBOOKS).as_posix(), str(parts), total))
    assert sorted(rows) == sorted(expected)
