"""The notebooks in the real interface: JupyterLab, driven in Debian's Chromium by Playwright.

nbval proves each notebook computes what it stores; this proves a class sees it: in
JupyterLab, "Run All Cells" leaves no error on screen, the math is typeset by MathJax (no
raw `$`), the figures are drawn, the explorer's sliders redraw its figure, and the
presenter's mode (RISE) shows the slides with their math. All offline: the browser may reach
only the loopback server, and every outside request it attempts is reported.

The browser is the system's Chromium (`/usr/bin/chromium`), never a downloaded one. Where it
is absent the test skips and says how to install it; with the environment variable CI set
it fails instead, so that CI cannot pass by skipping.
"""

from __future__ import annotations

import base64
import contextlib
import os
import re
import shutil
import time
from pathlib import Path

import nbformat
import pytest

from browser.lab import (
    CHROMIUM,
    CHROMIUM_ARGS,
    JAPANESE_INTERFACE,
    Lab,
    clear_all_outputs,
    descendants,
    open_notebook,
    page_report,
    run_all_cells,
    stop_processes,
    wait_for_math,
    wait_idle,
)
from browser.slides import SCREEN, open_slideshow, step_through
from notebook_tools import NOTEBOOKS, notebook_paths
from rotkin.animation import gif_frame_count

pytestmark = pytest.mark.browser

START = "00_start_here.ipynb"
BOAT = "05_boat_and_helicopter.ipynb"
#: every notebook of the set, by its path under notebooks/
ALL = [p.relative_to(NOTEBOOKS).as_posix() for p in notebook_paths()]
#: a code cell that builds an explorer (rotkin.explorer wraps ipywidgets)
EXPLORER = re.compile(r"\bipywidgets\b|\bexplorer\.\w*Explorer\(")
#: the notebooks that hold an explorer
EXPLORING = [
    name
    for name in ALL
    if any(
        EXPLORER.search(c.source)
        for c in nbformat.read(NOTEBOOKS / name, as_version=4).cells
        if c.cell_type == "code"
    )
]

#: the animated GIFs shown in a part of the page, as data: URLs (JavaScript, given a selector)
GIF_SOURCES = """(scope) => [...document.querySelectorAll(scope + ' img')]
  .filter(i => i.src.startsWith('data:image/gif;base64,') && i.complete && i.naturalWidth > 0)
  .map(i => i.src)"""

#: outside addresses a page may try (and fail) to reach: the RISE slide theme's web fonts,
#: for which the browser falls back to its own fonts
ALLOWED_OUTSIDE = re.compile(r"^https://fonts\.googleapis\.com/")

INSTALL_HINT = (
    "Debian's Chromium is not installed at /usr/bin/chromium; install it with "
    "`apt-get install chromium` (as root) and run the tests again"
)


def unavailable(reason: str) -> None:
    if os.environ.get("CI"):
        pytest.fail(f"{reason} (CI is set: the browser test must run here, not skip)")
    pytest.skip(reason)


def stored(name: str) -> nbformat.NotebookNode:
    path = NOTEBOOKS / name
    if not path.exists():
        pytest.skip(f"notebooks/{name} does not exist yet")
    return nbformat.read(path, as_version=4)


def math_in(nb: nbformat.NotebookNode) -> int:
    """How many `$…$` and `$$…$$` formulas the notebook's markdown holds (code excluded)."""
    count = 0
    for cell in nb.cells:
        if cell.cell_type != "markdown":
            continue
        text = re.sub(r"```.*?```|`[^`\n]*`", "", cell.source, flags=re.DOTALL)
        count += len(re.findall(r"\$\$.+?\$\$", text, flags=re.DOTALL))
        text = re.sub(r"\$\$.+?\$\$", "", text, flags=re.DOTALL)
        count += len(re.findall(r"(?<!\\)\$[^$\n]+?(?<!\\)\$", text))
    return count


def stored_outputs(nb: nbformat.NotebookNode, mime: str) -> int:
    """How many of the notebook's stored outputs carry this MIME type."""
    return sum(
        mime in out.get("data", {})
        for cell in nb.cells
        if cell.cell_type == "code"
        for out in cell.outputs
    )


def gifs_in(nb: nbformat.NotebookNode) -> int:
    return stored_outputs(nb, "image/gif")


def moving(sources: list[str]) -> list[int]:
    """The frame count of each GIF shown, decoded from its data: URL."""
    return [gif_frame_count(base64.b64decode(src.split(",", 1)[1])) for src in sources]


def pngs_in(nb: nbformat.NotebookNode) -> int:
    return stored_outputs(nb, "image/png")


@contextlib.contextmanager
def serving(workdir: Path, settings: dict[str, str] | None = None):
    """A JupyterLab on a copy of the notebooks, stopped (every process of it) afterwards."""
    if not CHROMIUM.exists():
        unavailable(INSTALL_HINT)
    server = Lab(NOTEBOOKS, workdir) if settings is None else Lab(NOTEBOOKS, workdir, settings)
    try:
        server.start()
        yield server
    finally:
        stuck = server.stop()
        assert not stuck, f"JupyterLab processes would not stop: {stuck}"


@pytest.fixture(scope="module")
def lab(tmp_path_factory):
    with serving(tmp_path_factory.mktemp("browser")) as server:
        yield server


@pytest.fixture(scope="module")
def screenshots(lab) -> Path:
    path = lab.workdir / "screenshots"
    path.mkdir()
    return path


@pytest.fixture(scope="module")
def browser(lab):
    try:
        from playwright.sync_api import sync_playwright
    except ImportError:
        unavailable("Playwright is not installed: pip install -r environment.txt")
    before = set(descendants(os.getpid()))
    playwright = sync_playwright().start()
    ours: dict[int, str] = {}
    try:
        chromium = playwright.chromium.launch(
            executable_path=str(CHROMIUM), args=CHROMIUM_ARGS, env=lab.env(), headless=True
        )
        yield chromium
    finally:
        # Playwright's driver and Chromium's processes: everything below this process that
        # the browser fixture started, apart from JupyterLab's tree
        server = {lab.proc.pid, *descendants(lab.proc.pid)} if lab.proc else set()
        ours = {p: s for p, s in descendants(os.getpid()).items() if p not in before | server}
        try:
            if "chromium" in locals():
                chromium.close()
        finally:
            playwright.stop()
            stuck = stop_processes(ours)
        assert not stuck, f"browser processes would not stop: {stuck}"


class Session:
    """One browser context on the test server, its pages, and the outside requests tried."""

    def __init__(self, context, lab: Lab):
        self.context, self.lab = context, lab
        self.outside: list[str] = []
        self.pages: dict[str, object] = {}
        self.console_errors: dict[str, list[str]] = {}
        context.on("request", self._note)

    def _note(self, request) -> None:
        if not request.url.startswith((self.lab.url, "data:", "blob:", "about:")):
            self.outside.append(request.url)

    def new_page(self, name: str):
        page = self.context.new_page()
        errors = self.console_errors.setdefault(name, [])
        page.on("console", lambda m: errors.append(m.text[:300]) if m.type == "error" else None)
        page.on("pageerror", lambda e: errors.append(str(e)[:300]))
        return page

    def forbidden_outside(self) -> list[str]:
        return [u for u in self.outside if not ALLOWED_OUTSIDE.match(u)]

    def ran(self, name: str):
        """The notebook opened in JupyterLab with all its cells run (once per module)."""
        if name not in self.pages:
            stored(name)
            page = self.new_page(name)
            open_notebook(page, self.lab, name)
            clear_all_outputs(page)
            run_all_cells(page)
            self.pages[name] = page
        return self.pages[name]


@pytest.fixture(scope="module")
def session(browser, lab):
    context = browser.new_context(viewport={"width": 1400, "height": 1000})
    try:
        yield Session(context, lab)
    finally:
        context.close()


@pytest.mark.parametrize("name", [START, BOAT])
def test_run_all_cells_in_jupyterlab(session, screenshots, name):
    nb = stored(name)
    page = session.ran(name)
    formulas = math_in(nb)
    wait_for_math(page, formulas)
    shot = screenshots / f"{Path(name).stem}.png"
    page.screenshot(path=shot, full_page=True)
    seen = page_report(page)
    where = f"(see {shot})"

    code = [c for c in nb.cells if c.cell_type == "code" and c.source.strip()]
    # a folded cell (hide-input: it only draws or formats) shows no prompt; its output shows
    # that it ran (the figures are counted below)
    shown = [
        n for n, c in enumerate(code, 1) if not c.metadata.get("jupyter", {}).get("source_hidden")
    ]
    assert not seen["errors"], f"a cell shows an error or stderr {where}: {seen['errors']}"
    assert not seen["widgetErrors"], f"a widget did not display {where}: {seen['widgetErrors']}"
    assert not seen["dialogs"], f"a dialog is open {where}: {seen['dialogs']}"
    ran = seen["prompts"] == [f"[{n}]:" for n in shown]
    assert ran, f"not every code cell ran, in order {where}: {seen['prompts']}"

    assert not seen["mathErrors"], f"MathJax could not typeset a formula {where}"
    assert formulas > 0 and seen["mathjax"] >= formulas, (
        f"{seen['mathjax']} typeset formulas for {formulas} in the markdown {where}"
    )
    raw = [t.strip()[:200] for t in seen["markdownText"] if "$" in t]
    assert not raw, f"raw math left in rendered markdown {where}: {raw}"

    figures = pngs_in(nb)
    assert figures > 0 or name == START, f"notebooks/{name} stores no figure"
    assert seen["pngs"] >= figures, f"{seen['pngs']} figures drawn for {figures} stored {where}"
    assert not session.console_errors[name], f"the page logged errors: {session.console_errors}"
    assert not session.forbidden_outside(), f"requests left the machine: {session.outside}"


@pytest.mark.parametrize("name", EXPLORING)
def test_explorer_sliders_redraw(session, screenshots, name):
    """Each slider of the notebook's explorer, moved one step, redraws the explorer's figure."""
    page = session.ran(name)
    sliders = page.locator(".jp-Notebook .widget-slider")
    assert sliders.count() >= 1, "the explorer shows no slider"
    for i in range(sliders.count()):
        slider = sliders.nth(i)
        slider.scroll_into_view_if_needed()
        label = (slider.locator(".widget-label").first.text_content() or f"slider {i}").strip()
        cell = slider.locator("xpath=ancestor::div[contains(@class, 'jp-CodeCell')]")
        figure = cell.locator(".jupyter-widgets img")
        before = figure.first.get_attribute("src")
        readout = slider.locator(".widget-readout")
        value = readout.text_content()
        slider.locator(".noUi-handle").first.focus()
        for key in ("ArrowRight", "ArrowLeft"):  # one step up, or down if at its maximum
            page.keyboard.press(key)
            if poll(page, 2, lambda r=readout, v=value: r.text_content() != v):
                break
        assert readout.text_content() != value, f"{label}: the slider did not move"
        redrawn = poll(page, 20, lambda f=figure, b=before: new_png(f, b))
        page.screenshot(path=screenshots / f"explorer_{Path(name).stem}_{i}.png")
        assert redrawn, f"{label}: moving it from {value} did not redraw the figure"
        wait_idle(page, 30_000)
    seen = page_report(page)
    assert not seen["errors"], f"the explorer shows an error: {seen['errors']}"
    assert not session.console_errors[name], f"the page logged errors: {session.console_errors}"


def new_png(figure, before: str | None) -> bool:
    """Whether the figure now shows a PNG other than ``before``."""
    if not figure.count():  # between clearing the output and drawing again
        return False
    src = figure.first.get_attribute("src") or ""
    return src != before and src.startswith(("data:image/png;base64,", "blob:"))


def poll(page, seconds: float, condition) -> bool:
    """Whether ``condition()`` comes true within ``seconds``."""
    deadline = time.monotonic() + seconds
    while not condition():
        if time.monotonic() > deadline:
            return False
        page.wait_for_timeout(100)
    return True


@pytest.mark.parametrize("name", [START, BOAT])
def test_presenter_mode_shows_slides_with_math(session, screenshots, name):
    """RISE's slideshow view, as stored (nothing run): one slide per slide cell, the math
    typeset, the stored figures shown, the next slide on a key press, nothing fetched from
    outside. (The explorer's sliders need the JupyterLab view: RISE 0.43.1 does not load
    the widget manager, jupyterlab-contrib/rise#119; in its place each explorer shows its
    animation.)"""
    nb = stored(name)
    slide_cells = sum(
        c.metadata.get("slideshow", {}).get("slide_type") == "slide" for c in nb.cells
    )
    stem = Path(name).stem
    page = session.new_page(f"rise {name}")
    try:
        page.goto(f"{session.lab.url}/rise/{name}?token={session.lab.token}")
        page.locator(".reveal .slides > section.present").wait_for(timeout=60_000)
        formulas = math_in(nb)
        page.wait_for_function(
            "(n) => document.querySelectorAll('.reveal .slides mjx-container').length >= n",
            arg=formulas,
            timeout=30_000,
        )
        page.screenshot(path=screenshots / f"rise_{stem}_1.png")
        shown = page.locator(".reveal .slides > section").count()
        assert shown == slide_cells, f"{shown} slides shown for {slide_cells} slide cells"
        bad_math = '.reveal mjx-merror, .reveal mjx-mtext[style*="color: red"]'
        assert page.locator(bad_math).count() == 0, "MathJax could not typeset a formula"
        pictures = page.evaluate(
            "() => [...document.querySelectorAll('.reveal .slides img')].filter(i =>"
            " i.src.startsWith('data:image/png;base64,') && i.complete && i.naturalWidth > 0)"
            ".length"
        )
        assert pictures >= pngs_in(nb), f"{pictures} figures shown for {pngs_in(nb)} stored"
        page.keyboard.press("ArrowRight")
        page.wait_for_function(
            "() => [...document.querySelectorAll('.reveal .slides > section')]"
            ".findIndex(s => s.classList.contains('present')) === 1"
        )
        page.wait_for_timeout(1000)  # let the slide transition finish before the picture
        page.screenshot(path=screenshots / f"rise_{stem}_2.png")
        assert not session.forbidden_outside(), f"requests left the machine: {session.outside}"
    finally:
        page.close()


@pytest.mark.parametrize("name", ALL)
def test_every_slide_fits_the_screen(session, screenshots, name):
    """RISE at 1280x720, a common projector: stepping through every slide and fragment, no
    slide is taller than the screen (the presenter never scrolls), and every animation the
    notebook stores plays on its slide (a GIF of more than one frame)."""
    nb = stored(name)
    page = session.new_page(f"slides {name}")
    try:
        page.set_viewport_size(SCREEN)
        open_slideshow(page, f"{session.lab.url}/rise/{name}?token={session.lab.token}")
        slides = step_through(page, pause_ms=150)
        too_tall = [f"{s.heading!r} ({s.height:.0f} px)" for s in slides if not s.fits]
        if too_tall:
            page.screenshot(path=screenshots / f"too_tall_{Path(name).stem}.png")
        assert not too_tall, f"{name}: slides taller than {SCREEN['height']} px: {too_tall}"
        poll(page, 30, lambda: len(page.evaluate(GIF_SOURCES, ".reveal .slides")) >= gifs_in(nb))
        frames = moving(page.evaluate(GIF_SOURCES, ".reveal .slides"))
        assert len(frames) >= gifs_in(nb), f"{len(frames)} animations shown, {gifs_in(nb)} stored"
        assert all(n > 1 for n in frames), f"an animation stands still on a slide: {frames}"
        assert not session.forbidden_outside(), f"requests left the machine: {session.outside}"
    finally:
        page.close()


@pytest.mark.parametrize("name", [n for n in ALL if gifs_in(nbformat.read(NOTEBOOKS / n, 4))])
def test_animations_play_in_the_notebook_view(session, name):
    """Opened in JupyterLab as stored (nothing run), each stored animation is shown, moving."""
    nb = stored(name)
    # a copy of its own: another test may have run (and JupyterLab kept) the served one
    copy = Path("as-stored") / name
    (session.lab.root / copy).parent.mkdir(parents=True, exist_ok=True)
    shutil.copyfile(NOTEBOOKS / name, session.lab.root / copy)
    page = session.new_page(f"view {name}")
    try:
        open_notebook(page, session.lab, copy.as_posix())
        # the images are decoded asynchronously: wait (a while, on a loaded machine) for all
        poll(page, 30, lambda: len(page.evaluate(GIF_SOURCES, ".jp-Notebook")) >= gifs_in(nb))
        frames = moving(page.evaluate(GIF_SOURCES, ".jp-Notebook"))
        assert len(frames) >= gifs_in(nb), f"{len(frames)} animations shown, {gifs_in(nb)} stored"
        assert all(n > 1 for n in frames), f"an animation stands still: {frames}"
    finally:
        page.close()


def note_words(note: str) -> list[str]:
    """The words of a speaker note as either view shows them, markup aside."""
    return [w for w in note.replace("**", "").replace("`", "").split() if w != ">"]


def test_speaker_view_shows_the_notes(session):
    """The presenter presses S: reveal.js's speaker view opens in a second window with the
    current slide's whole speaker note (a RISE notes cell) and the clock."""
    nb = stored(START)
    first_note = next(
        c.source for c in nb.cells if c.metadata.get("slideshow", {}).get("slide_type") == "notes"
    )
    page = session.new_page("speaker view")
    try:
        page.set_viewport_size(SCREEN)
        open_slideshow(page, f"{session.lab.url}/rise/{START}?token={session.lab.token}")
        # RISE moves each notes cell into its slide's <aside class="notes"> as it builds the
        # deck; the speaker view copies that aside when it opens, so it must be there first
        # (on a loaded machine it comes a few seconds after the first slide)
        page.wait_for_function(
            "() => [...document.querySelectorAll('aside.notes')].some(a => a.innerText.trim())",
            timeout=60_000,
        )
        with session.context.expect_page(timeout=30_000) as opened:
            page.keyboard.press("s")
        speaker = opened.value
        words = note_words(first_note)
        speaker.wait_for_function(
            "(words) => words.every(w => document.body.innerText.includes(w))",
            arg=words,
            timeout=60_000,
        )
        assert "TIME" in speaker.evaluate("() => document.body.innerText").upper()
        speaker.close()
    finally:
        page.close()


def test_notebook_view_sets_the_speaker_notes_apart(session):
    """In the notebook view each speaker note is a quoted paragraph (bar and indent), so a
    student reading alone sees at once what is addressed to the instructor."""
    nb = stored(START)
    notes = [
        c.source for c in nb.cells if c.metadata.get("slideshow", {}).get("slide_type") == "notes"
    ]
    page = session.new_page("notes in the notebook view")
    try:
        open_notebook(page, session.lab, START)
        first = " ".join(note_words(notes[0])[:6])
        quoted = page.locator(".jp-MarkdownOutput blockquote", has_text=first.split(" · ")[0])
        quoted.first.wait_for(timeout=60_000)
        style = quoted.first.evaluate(
            "(q) => { const s = getComputedStyle(q); return [s.borderLeftWidth, s.paddingLeft]; }"
        )
        assert float(style[0].rstrip("px")) > 0, f"the note has no bar: {style}"
        lectures = page.locator(".jp-MarkdownOutput:not(:has(blockquote))", has_text="Instructor ·")
        assert lectures.count() == 0, "a note outside a quote"
    finally:
        page.close()


# ------------------------------------------------------- the Japanese edition, in Japanese

JA_BOAT = "ja/05_boat_and_helicopter.ipynb"
#: Japanese script (kana, kanji, their punctuation)
JAPANESE = re.compile(r"[\u3040-\u30ff\u4e00-\u9fff]")
#: typed into a new cell of the Japanese notebook: a figure drawn by rotkin in that kernel
#: (which the notebook's first cell switched to Japanese), its texts read back as text
FIGURE_TEXTS = (
    "import matplotlib.pyplot as plt; from matplotlib.text import Text; "
    "from rotkin import termcharts; fig, ax = plt.subplots(); "
    "termcharts.TermBars(ax, rotkin.acceleration_terms(r=[1, 2, 3], v_rel=[0, 1, 0], "
    "a_rel=[0, 0, 0], omega=[0, 0, 1], alpha=[0, 0, 0], a_origin=[0, 0, 0])); "
    "fig.canvas.draw(); "  # tick labels get their texts when drawn
    "print('|'.join(t.get_text() for t in fig.findobj(Text) if t.get_text())); plt.close(fig)"
)


@pytest.fixture(scope="module")
def lab_ja(tmp_path_factory):
    """A second JupyterLab whose interface is Japanese (the pinned language pack)."""
    with serving(tmp_path_factory.mktemp("browser-ja"), JAPANESE_INTERFACE) as server:
        yield server


def test_japanese_edition_in_the_japanese_interface(browser, lab_ja, tmp_path):
    """ja/05 in JupyterLab switched to 日本語: the menus are Japanese, Run All leaves no error,
    the math is typeset, the figures are drawn, and a figure rotkin draws in that kernel
    carries Japanese text (read back as text: CI's Chromium may lack CJK fonts for the page,
    so pixels would prove nothing)."""
    nb = stored(JA_BOAT)
    context = browser.new_context(viewport={"width": 1400, "height": 1000})
    try:
        page = context.new_page()
        open_notebook(page, lab_ja, JA_BOAT)
        menus = page.locator(".lm-MenuBar-itemLabel").all_text_contents()
        assert {"ファイル", "編集", "実行"} <= set(menus), f"the menus are not Japanese: {menus}"
        clear_all_outputs(page, interface="ja")
        run_all_cells(page, interface="ja")
        formulas = math_in(nb)
        wait_for_math(page, formulas)
        seen = page_report(page)
        page.screenshot(path=tmp_path / "ja_05.png")
        assert not seen["errors"], f"a cell shows an error: {seen['errors']}"
        assert not seen["mathErrors"], "MathJax could not typeset a formula"
        assert seen["mathjax"] >= formulas > 0, f"{seen['mathjax']} typeset of {formulas}"
        assert seen["pngs"] >= pngs_in(nb), f"{seen['pngs']} figures drawn of {pngs_in(nb)}"
        assert any(JAPANESE.search(t) for t in seen["markdownText"]), "no Japanese prose"

        cells = page.locator(".jp-Notebook .jp-Cell")
        typed = cells.count()  # the index the new cell gets
        cells.last.click()
        page.keyboard.press("Escape")
        page.keyboard.press("b")  # a new code cell below, in command mode
        page.keyboard.press("Enter")
        page.keyboard.insert_text(FIGURE_TEXTS)  # as pasted: no brackets closed for us
        page.keyboard.press("Shift+Enter")
        output = cells.nth(typed).locator(".jp-OutputArea-output")
        try:
            output.first.wait_for(timeout=60_000)
        finally:
            page.screenshot(path=tmp_path / "ja_05_typed.png", full_page=False)
        texts = output.first.text_content() or ""
        assert JAPANESE.search(texts), f"the figure's texts are not Japanese: {texts[:300]}"
    finally:
        context.close()
