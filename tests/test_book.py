"""The book (book/build.py) and the handouts (book/handouts.py), built and read offline.

The tests marked ``book`` build both editions of the site into a temporary folder, serve it on
the loopback and open pages in Debian's Chromium with every request that leaves the machine
refused: the math must be typeset by the bundled MathJax, every image must load (with alt
text), an animation must keep its frames, the search must find Japanese and English words, and
nothing may be fetched from outside. They need the book's environment (book/requirements.txt
next to environment.txt) and skip without it, saying how to install it; with the environment
variable CI set they fail instead, so that CI cannot pass by skipping. The default run leaves
them out (pyproject.toml: ``-m "not book"``); .ci/run runs them with ``pytest -m book``.

The unmarked tests at the top read the build script's choices without building anything.
"""

from __future__ import annotations

import contextlib
import functools
import http.server
import importlib.util
import json
import os
import re
import shutil
import subprocess
import sys
import threading
import time
from pathlib import Path
from urllib.parse import quote, urlsplit

import pytest

ROOT = Path(__file__).resolve().parents[1]
BOOK = ROOT / "book"
NOTEBOOKS = ROOT / "notebooks"

INSTALL_HINT = (
    "the book's packages are not installed: python3 -m venv .venv-book && "
    ".venv-book/bin/python -m pip install -r environment.txt -r book/requirements.txt, "
    "then .venv-book/bin/python -m pytest -m book tests/test_book.py"
)


def _load(name: str, path: Path):
    spec = importlib.util.spec_from_file_location(name, path)
    module = importlib.util.module_from_spec(spec)
    sys.modules[name] = module
    spec.loader.exec_module(module)
    return module


build_script = _load("book_build", BOOK / "build.py")
book_ext = _load("rotkin_book", BOOK / "_ext" / "rotkin_book.py")


def unavailable(reason: str) -> None:
    if os.environ.get("CI"):
        pytest.fail(f"{reason} (CI is set: the book test must run here, not skip)")
    pytest.skip(reason)


# --------------------------------------------------------------- without building


@pytest.mark.parametrize("edition", ["en", "ja"])
def test_the_book_takes_every_notebook_in_the_set_order(edition):
    source = NOTEBOOKS / "ja" if edition == "ja" else NOTEBOOKS
    parts = build_script.notebook_order(source, student=False)
    listed = [name for part in parts.values() for name in part]
    on_disk = sorted(
        str(p.relative_to(source).with_suffix(""))
        for p in source.rglob("*.ipynb")
        if "ja" not in p.relative_to(source).parts[:1] and ".ipynb_checkpoints" not in p.parts
    )
    assert sorted(listed) == on_disk, "a notebook is missing from the book, or listed twice"
    assert parts["start"] == ["00_start_here"]
    assert all(not name.startswith(("00_", "06_")) for name in parts["lectures"])
    assert parts["lectures"] == sorted(parts["lectures"]) and parts["lectures"][0] == (
        "01_rotation_matrix"
    )
    assert all(name.startswith("further/") for name in parts["further"])
    assert parts["exercises"] == ["06_exercises"]
    assert parts["solutions"] == ["solutions/06_exercises_solutions"]
    student = build_script.notebook_order(source, student=True)
    assert student["solutions"] == [] and student["lectures"] == parts["lectures"]


def test_speaker_notes_are_recognised_in_both_editions_with_or_without_a_quote():
    marks = ["**Instructor · 2 min.** Say", "> **Instructor · 2 min.** Say", "**講師用 · 2 分。**"]
    for text in marks:
        cell = {"cell_type": "markdown", "metadata": {"slideshow": {"slide_type": "notes"}}}
        cell["source"] = text
        assert book_ext.is_speaker_note(cell), text
    slide = {"cell_type": "markdown", "metadata": {"slideshow": {"slide_type": "slide"}}}
    slide["source"] = "**Instructor · 2 min.**"
    assert not book_ext.is_speaker_note(slide)


def test_every_notebook_note_is_folded_and_every_title_is_plain_text():
    for path in sorted(NOTEBOOKS.rglob("*.ipynb")):
        nb = json.loads(path.read_text(encoding="utf-8"))
        notes = [
            c
            for c in nb["cells"]
            if c.get("metadata", {}).get("slideshow", {}).get("slide_type") == "notes"
        ]
        assert all(book_ext.is_speaker_note(c) for c in notes), f"{path.name}: a note unseen"
        title = "".join(nb["cells"][0]["source"]).splitlines()[0].removeprefix("# ")
        plain = book_ext.latex_to_plain(title)
        assert not re.search(r"[\\$^{}]", plain), f"{path.name}: {plain!r}"


def test_the_extension_s_examples_hold():
    import doctest

    assert doctest.testmod(book_ext).failed == 0


def test_the_readme_names_the_book_commands():
    readme = (ROOT / "README.md").read_text(encoding="utf-8")
    assert "python3 -m venv .venv-book && .venv-book/bin/python -m pip install -r " in readme
    assert ".venv-book/bin/python book/build.py" in readme
    assert ".venv-book/bin/python book/handouts.py" in readme


# --------------------------------------------------------------- the built site


@pytest.fixture(scope="module")
def site(tmp_path_factory):
    """Both editions, built by the README's script into a temporary folder; the build time."""
    for module in ("sphinx", "myst_nb", "sphinx_book_theme"):
        if importlib.util.find_spec(module) is None:
            unavailable(f"{module} is missing: {INSTALL_HINT}")
    out = tmp_path_factory.mktemp("book") / "html"
    start = time.perf_counter()
    subprocess.run(
        [sys.executable, str(BOOK / "build.py"), "--out", str(out)], check=True, cwd=ROOT
    )
    return out, time.perf_counter() - start


@pytest.fixture(scope="module")
def served(site):
    """The site on a free loopback port: its base URL."""
    out, _ = site

    class Quiet(http.server.SimpleHTTPRequestHandler):
        def log_message(self, *args):
            pass

    server = http.server.ThreadingHTTPServer(
        ("127.0.0.1", 0), functools.partial(Quiet, directory=str(out))
    )
    thread = threading.Thread(target=server.serve_forever, daemon=True)
    thread.start()
    yield f"http://127.0.0.1:{server.server_address[1]}"
    server.shutdown()
    server.server_close()


@pytest.fixture(scope="module")
def browser():
    """Debian's Chromium through Playwright, with the flags this machine needs."""
    sys.path.insert(0, str(ROOT / "tests"))
    from browser.lab import CHROMIUM, CHROMIUM_ARGS

    if not CHROMIUM.exists():
        unavailable("Debian's Chromium is not at /usr/bin/chromium: apt-get install chromium")
    try:
        from playwright.sync_api import sync_playwright
    except ImportError:
        unavailable(f"playwright is missing: {INSTALL_HINT}")
    with sync_playwright() as playwright:
        chromium = playwright.chromium.launch(executable_path=str(CHROMIUM), args=CHROMIUM_ARGS)
        yield chromium
        chromium.close()


@contextlib.contextmanager
def offline_page(browser):
    """A page whose every request outside the loopback is refused; yields (page, refused)."""
    context = browser.new_context(viewport={"width": 1280, "height": 900})
    refused: list[str] = []

    def guard(route):
        url = route.request.url
        parts = urlsplit(url)
        if parts.scheme in ("http", "https", "ws", "wss") and parts.hostname != "127.0.0.1":
            refused.append(url)
            route.abort()
        else:
            route.continue_()

    context.route("**/*", guard)
    page = context.new_page()
    try:
        yield page, refused
    finally:
        context.close()


MATH_TYPESET = """async () => {
  await window.MathJax.startup.promise;
  return [document.querySelectorAll('mjx-container').length,
          document.querySelectorAll('mjx-merror, .MathJax_Error').length];
}"""

IMAGES = """() => [...document.querySelectorAll('article img, .bd-article img')].map(i => ({
  src: i.getAttribute('src'), alt: i.getAttribute('alt') || '',
  loaded: i.complete && i.naturalWidth > 0}))"""


def pages_of(out: Path, edition: str) -> list[str]:
    """Three pages of the edition: the landing page, 02 (math) and 05 (its animations)."""
    html = out / edition
    found = [sorted(html.glob(f"{prefix}_*.html")) for prefix in ("02", "05")]
    assert all(found), f"{edition}: no page for lecture 02 or 05"
    return ["index.html", found[0][0].name, found[1][0].name]


@pytest.mark.book
@pytest.mark.parametrize("edition", ["en", "ja"])
def test_pages_typeset_their_math_load_their_images_and_stay_offline(
    site, served, browser, edition
):
    from rotkin.animation import gif_frame_count

    out, seconds = site
    print(f"both editions built in {seconds:.0f} s")
    for name in pages_of(out, edition):
        with offline_page(browser) as (page, refused):
            page.goto(f"{served}/{edition}/{name}", wait_until="load")
            page.wait_for_function("window.MathJax && window.MathJax.startup", timeout=30_000)
            typeset, errors = page.evaluate(MATH_TYPESET)
            assert typeset > 0 and errors == 0, f"{edition}/{name}: {typeset} typeset, {errors}"
            title = page.title()
            assert title and not re.search(r"[\\$]", title), f"{edition}/{name}: {title!r}"
            images = page.evaluate(IMAGES)
            assert all(i["loaded"] for i in images), f"{edition}/{name}: an image did not load"
            assert all(i["alt"] and not i["alt"].startswith("_images/") for i in images)
            if name.startswith("05_"):
                gifs = [i["src"] for i in images if i["src"].endswith(".gif")]
                assert gifs, f"{edition}/{name}: no animation"
                frames = gif_frame_count((out / edition / gifs[0]).read_bytes())
                assert frames > 1, f"{edition}/{name}: the animation has {frames} frame"
                # the speaker notes are folded, the drawing code too where there is some
                assert page.locator("details.speaker-notes").count() > 0
                assert page.locator("details.speaker-notes[open]").count() == 0
            if name == "index.html":
                other = page.locator("a.other-edition").get_attribute("href")
                assert (out / edition / other).resolve().exists(), other
            else:
                # the page offers its notebook, as stored, and names the command that runs it
                source = f"_sources/{name.removesuffix('.html')}.ipynb"
                assert page.locator(f'a[href$="{source}"]').count() > 0
                stored = NOTEBOOKS / ("ja" if edition == "ja" else "") / source[9:]
                assert (out / edition / source).read_bytes() == stored.read_bytes()
                command = page.locator(".run-it pre").inner_text()
                assert command.startswith("python3 -m venv .venv && ")
                assert command.rstrip().endswith(str(stored.relative_to(ROOT)))
            assert refused == [], f"{edition}/{name} tried to reach {refused}"


@pytest.mark.book
@pytest.mark.parametrize(("edition", "word"), [("ja", "座標変換"), ("en", "Coriolis")])
def test_the_search_finds_pages(site, served, browser, edition, word):
    with offline_page(browser) as (page, refused):
        page.goto(f"{served}/{edition}/search.html?q={quote(word)}", wait_until="load")
        page.wait_for_function(
            "document.querySelectorAll('#search-results li').length > 0", timeout=30_000
        )
        hits = page.locator("#search-results li").count()
        assert hits > 0, f"{edition}: nothing found for {word}"
        assert refused == []


@pytest.mark.book
def test_the_hide_input_cells_are_folded(site):
    out, _ = site
    for edition, show in (("en", "Show code cell source"), ("ja", "コードを表示")):
        html = (out / edition / "04_moving_frames.html").read_text(encoding="utf-8")
        assert html.count('<details class="admonition hide above-input"') >= 1
        assert show in html
        assert '<details class="speaker-notes" open' not in html


@pytest.mark.book
def test_the_formula_sheet_is_a_page_in_each_language(site):
    out, _ = site
    for edition, words in (("en", "Formula sheet"), ("ja", "公式集")):
        html = (out / edition / "formulas.html").read_text(encoding="utf-8")
        assert words in html
        assert html.count(r"\vec v_B") >= 1 and html.count(r"\vec a_B") >= 1


@pytest.mark.book
def test_the_student_site_has_no_solutions(tmp_path):
    if importlib.util.find_spec("sphinx") is None:
        unavailable(f"sphinx is missing: {INSTALL_HINT}")
    staging = tmp_path / "src"
    parts = build_script.stage("en", staging, student=True)
    assert parts["solutions"] == [] and not (staging / "solutions").exists()
    index = (staging / "index.md").read_text(encoding="utf-8")
    # 00's map may name the folder; no toctree entry and no link may lead there
    assert not re.search(r"^solutions/", index, re.M) and "](solutions/" not in index
    shutil.rmtree(staging)


@pytest.mark.book
def test_a_lecture_s_handout_is_a4_with_its_formulas_and_a_still_animation(tmp_path):
    """book/handouts.py prints lecture 04 (English): A4 pages, a sane count, the text of a
    formula and of the five terms, and the line that says where the animation moves; and the
    formula sheet, on one page."""
    if (
        importlib.util.find_spec("nbconvert") is None
        or importlib.util.find_spec("playwright") is None
    ):
        unavailable(f"nbconvert or playwright is missing: {INSTALL_HINT}")
    for needed, package in (
        (Path("/usr/bin/chromium"), "chromium"),
        (Path("/usr/share/javascript/mathjax/MathJax.js"), "libjs-mathjax"),
    ):
        if not needed.exists():
            unavailable(f"{needed} is missing: apt-get install {package}")
    if shutil.which("pdftotext") is None or shutil.which("pdfinfo") is None:
        unavailable("pdftotext is missing: apt-get install poppler-utils")
    start = time.perf_counter()
    subprocess.run(
        [
            sys.executable,
            str(BOOK / "handouts.py"),
            "--edition",
            "en",
            "--only",
            "04",
            "--only",
            "formulas",
            "--out",
            str(tmp_path),
        ],
        check=True,
        cwd=ROOT,
    )
    print(f"handout of 04 in {time.perf_counter() - start:.0f} s")
    pdf = tmp_path / "en" / "04_moving_frames.pdf"
    info = subprocess.run(["pdfinfo", str(pdf)], capture_output=True, text=True, check=True)
    pages = int(re.search(r"^Pages:\s+(\d+)", info.stdout, re.M).group(1))
    assert 4 <= pages <= 20, f"{pages} pages"
    assert "(A4)" in info.stdout
    text = subprocess.run(
        ["pdftotext", str(pdf), "-"], capture_output=True, text=True, check=True
    ).stdout
    # a formula's words, from a printed check, and the terms' names from the table
    assert "v = dr/dt = v_rel + ω × r" in text
    assert "Coriolis" in text and "centripetal" in text
    assert "printed here as one still frame" in text
    # no code line is cut at the page's edge: each one printed is in the text whole (wrapped
    # lines join once whitespace is dropped; pdftotext loses the ✓ glyph and what follows it)
    squashed = re.sub(r"\s+", "", text)
    nb = json.loads((NOTEBOOKS / "04_moving_frames.ipynb").read_text(encoding="utf-8"))
    printed = [
        line.split("✓")[0]
        for cell in nb["cells"]
        if cell["cell_type"] == "code" and "hide-input" not in cell["metadata"].get("tags", [])
        for line in "".join(cell["source"]).splitlines()
    ]
    assert max(map(len, printed)) > 90, "the check needs a line longer than a page's width"
    cut = [line for line in printed if re.sub(r"\s+", "", line) not in squashed]
    assert cut == [], f"code lines cut off: {cut[:3]}"
    # the speaker notes stay out of a student's handout
    assert "Instructor ·" not in text
    # and the formula sheet prints on one page
    sheet = tmp_path / "en" / "formulas.pdf"
    info = subprocess.run(["pdfinfo", str(sheet)], capture_output=True, text=True, check=True)
    assert re.search(r"^Pages:\s+1$", info.stdout, re.M), info.stdout
