"""Print one A4 PDF handout per lecture and edition, offline, with nbconvert's webpdf.

    python book/handouts.py                       # every lecture, both editions
    python book/handouts.py --edition ja --only 04
    python book/handouts.py --out /tmp/pdf

Run it with the book's environment (README, "Reading without installing: the book"); it
prints through Debian's Chromium (/usr/bin/chromium), typesets the math with Debian's MathJax
(libjs-mathjax) and sets Japanese in a Debian font (fonts-noto-cjk). The PDFs go to
book/_build/pdf/<edition>/<lecture>.pdf, and the formula sheet to formulas.pdf (one page).
No notebook is executed: a handout shows the stored outputs. For the page, each notebook copy
is changed as follows:

- the speaker notes are left out, and so is the drawing code of cells tagged ``hide-input``
  (their figures stay);
- each animation becomes one still frame, with a line saying where it moves;
- long code lines wrap (and the code font is smaller), so none is cut at the page's edge.
"""

from __future__ import annotations

import argparse
import base64
import importlib.util
import io
import re
import sys
import time
from pathlib import Path
from urllib.parse import urlsplit

BOOK = Path(__file__).resolve().parent
ROOT = BOOK.parent
CHROMIUM = Path("/usr/bin/chromium")
MATHJAX = Path("/usr/share/javascript/mathjax/MathJax.js")
CHROMIUM_ARGS = [
    "--no-sandbox",
    "--disable-gpu",
    "--disable-dev-shm-usage",
    "--disable-background-networking",
    "--disable-component-update",
    "--no-first-run",
]

WORDS = {
    "en": {
        "moves": (
            "*▶ An animation, printed here as one still frame (frame {frame} of {frames}). It "
            "moves in the book's page `{page}` and in the notebook `{notebook}`.*"
        ),
    },
    "ja": {
        "moves": (
            "*▶ アニメーション。ここでは一コマ（全 {frames} コマ中の第 {frame} コマ）だけを"
            "印刷した。動くものはブックのページ `{page}` とノートブック `{notebook}` で見られる。*"
        ),
    },
}

PRINT_CSS = """
@page { size: A4; margin: 14mm 12mm 16mm 12mm; }
body { font-family: "Noto Sans", "Noto Sans CJK JP", "DejaVu Sans", sans-serif; }
:lang(ja) body, body:lang(ja) { font-family: "Noto Sans CJK JP", "Noto Sans", sans-serif; }
/* no code line is cut at the page's edge: wrap it, in a smaller font */
.jp-InputArea-editor pre, .jp-OutputArea-output pre, .highlight pre, pre {
  white-space: pre-wrap !important; overflow-wrap: anywhere; word-break: break-word;
  font-size: 8pt !important; line-height: 1.3 !important;
}
.jp-InputArea-editor, .jp-OutputArea-output { overflow: visible !important; }
/* flex items are as wide as their longest line unless told otherwise: then nothing wraps */
.jp-Cell, .jp-Cell-inputWrapper, .jp-Cell-outputWrapper, .jp-InputArea, .jp-InputArea-editor,
.jp-OutputArea, .jp-OutputArea-child, .jp-OutputArea-output, .highlight {
  min-width: 0 !important; max-width: 100% !important;
}
img { max-width: 100% !important; height: auto; }
.jp-Cell { break-inside: auto; }
.jp-OutputArea-output img, .jp-RenderedImage { break-inside: avoid; }
table { font-size: 9pt; }
/* a formula is one piece: the browser must not break it between MathJax's boxes (in a table
   cell it would, at every operator) */
.MathJax_CHTML, .mjx-chtml { white-space: nowrap !important; }
"""


#: the formula sheet on one page of A4
ONE_PAGE = """
@page { size: A4; margin: 10mm 12mm 12mm 12mm; }
:root { --jp-content-font-size1: 10.5pt; --jp-content-line-height: 1.35; }
.jp-RenderedHTMLCommon { font-size: 10.5pt !important; }
.jp-RenderedHTMLCommon h1 { font-size: 16pt !important; margin: 0 0 6pt !important; }
.jp-RenderedHTMLCommon h2 { font-size: 12.5pt !important; margin: 10pt 0 3pt !important; }
.jp-RenderedHTMLCommon p { margin: 2pt 0 !important; }
.MathJax_Display { margin: 5pt 0 !important; }
"""


def _load_build():
    spec = importlib.util.spec_from_file_location("book_build", BOOK / "build.py")
    module = importlib.util.module_from_spec(spec)
    sys.modules.setdefault("book_build", module)
    spec.loader.exec_module(module)
    return module


def lectures(edition: str) -> list[Path]:
    """The edition's lecture notebooks, as book/build.py orders them (globbed, not listed)."""
    build = _load_build()
    source = build.EDITIONS[edition]
    return [
        source / f"{name}.ipynb" for name in build.notebook_order(source, student=True)["lectures"]
    ]


def still_frame(gif: bytes) -> tuple[bytes, int, int]:
    """The middle frame of an animated GIF as PNG bytes, its number (from 1) and the count."""
    from PIL import Image

    with Image.open(io.BytesIO(gif)) as image:
        frames = getattr(image, "n_frames", 1)
        frame = frames // 2
        image.seek(frame)
        buffer = io.BytesIO()
        image.convert("RGBA").save(buffer, format="PNG")
    return buffer.getvalue(), frame + 1, frames


def for_print(nb, *, edition: str, relative: str):
    """The handout's copy of a notebook: notes out, drawing code out, animations still."""
    import nbformat

    sys.path.insert(0, str(BOOK / "_ext"))
    from rotkin_book import is_speaker_note

    cells = []
    for cell in nb.cells:
        if is_speaker_note(cell):
            continue
        cells.append(cell)
        moved = []
        for output in cell.get("outputs", []):
            data = output.get("data", {})
            if "image/gif" not in data:
                continue
            png, frame, frames = still_frame(base64.b64decode(data.pop("image/gif")))
            data["image/png"] = base64.b64encode(png).decode("ascii")
            moved.append((frame, frames))
        for frame, frames in moved:
            page = f"book/_build/html/{edition}/{relative.removesuffix('.ipynb')}.html"
            notebook = f"notebooks/{'ja/' if edition == 'ja' else ''}{relative}"
            text = WORDS[edition]["moves"].format(
                frame=frame, frames=frames, page=page, notebook=notebook
            )
            cells.append(nbformat.v4.new_markdown_cell(text))
    nb.cells = cells
    nb.metadata["language_info"] = nb.metadata.get("language_info", {})
    return nb


def exporter_class():
    """nbconvert's webpdf exporter, printing A4 through Debian's Chromium with the outside
    refused (nbconvert itself cannot be pointed at a browser)."""
    from nbconvert.exporters.webpdf import WebPDFExporter

    class HandoutExporter(WebPDFExporter):
        def run_playwright(self, html, _postprocess=None):
            from playwright.sync_api import sync_playwright

            # the lab template links require.js (for widgets, which no lecture stores) from a
            # CDN: leave out every script that would come from outside
            html = re.sub(r'<script[^>]*\ssrc="https?://[^"]*"[^>]*>\s*</script>', "", html)
            style = PRINT_CSS + getattr(self, "extra_css", "")
            html = html.replace("</head>", f"<style>{style}</style></head>", 1)
            # MathJax's automatic line breaks measure a table cell before the table is laid
            # out, and break every formula in it apart: a formula stays on one line
            html = re.sub(r"automatic:\s*true", "automatic: false", html)
            work = Path(self.work_dir) / "page.html"
            work.write_text(html, encoding="utf-8")
            self.refused = []
            with sync_playwright() as playwright:
                browser = playwright.chromium.launch(
                    executable_path=str(CHROMIUM), args=CHROMIUM_ARGS
                )
                try:
                    page = browser.new_page()

                    def guard(route):
                        if urlsplit(route.request.url).scheme == "file":
                            route.continue_()
                        else:
                            self.refused.append(route.request.url)
                            route.abort()

                    page.route("**/*", guard)
                    page.emulate_media(media="print")
                    page.goto(work.as_uri(), wait_until="load")
                    page.wait_for_function("window.MathJax && window.MathJax.Hub", timeout=60_000)
                    page.evaluate(
                        "() => new Promise(r => MathJax.Hub.Queue(r))",
                    )
                    self.math_errors = page.evaluate(
                        "() => document.querySelectorAll('.MathJax_Error, merror').length"
                    )
                    return page.pdf(
                        format="A4",
                        print_background=True,
                        prefer_css_page_size=True,
                        display_header_footer=True,
                        header_template="<span></span>",
                        footer_template=(
                            '<div style="font-size:7pt;width:100%;text-align:center;">'
                            f"{self.footer} · "
                            '<span class="pageNumber"></span>/<span class="totalPages"></span>'
                            "</div>"
                        ),
                    )
                finally:
                    browser.close()

    return HandoutExporter


def handout(path: Path, edition: str, target: Path, work_dir: Path) -> Path:
    """Print one notebook to ``target``."""
    import nbformat

    source = ROOT / "notebooks" / ("ja" if edition == "ja" else "")
    relative = str(path.relative_to(source))
    nb = for_print(nbformat.read(path, as_version=4), edition=edition, relative=relative)
    return print_notebook(nb, edition, target, work_dir, label=str(path))


def print_notebook(
    nb, edition: str, target: Path, work_dir: Path, *, label: str, css: str = ""
) -> Path:
    """Print a (prepared) notebook to ``target`` as A4 through Debian's Chromium."""
    from traitlets.config import Config

    config = Config()
    # the drawing code of cells tagged hide-input is left out; their figures stay
    config.TagRemovePreprocessor.enabled = True
    config.TagRemovePreprocessor.remove_input_tags = {"hide-input"}
    exporter = exporter_class()(
        config=config,
        mathjax_url=MATHJAX.as_uri() + "?config=TeX-AMS_CHTML-full",
        exclude_input_prompt=True,
        language_code=edition,
        exclude_output_prompt=True,
    )
    exporter.work_dir = str(work_dir)
    exporter.extra_css = css
    title = nb.cells[0].source.splitlines()[0].removeprefix("# ")
    sys.path.insert(0, str(BOOK / "_ext"))
    from rotkin_book import latex_to_plain

    exporter.footer = latex_to_plain(title).replace("<", "&lt;")
    pdf, _ = exporter.from_notebook_node(nb, resources={"metadata": {"name": title}})
    if exporter.math_errors:
        raise SystemExit(f"handouts.py: {label}: {exporter.math_errors} formulas failed")
    if exporter.refused:
        raise SystemExit(f"handouts.py: {label} tried to reach {exporter.refused}")
    target.parent.mkdir(parents=True, exist_ok=True)
    target.write_bytes(pdf)
    return target


def formula_sheet(edition: str, target: Path, work_dir: Path) -> Path:
    """The book's formula sheet (book/pages/formulas.<edition>.md) as a one-page handout."""
    import nbformat

    text = (BOOK / "pages" / f"formulas.{edition}.md").read_text(encoding="utf-8")
    nb = nbformat.v4.new_notebook(cells=[nbformat.v4.new_markdown_cell(text)])
    return print_notebook(nb, edition, target, work_dir, label="formula sheet", css=ONE_PAGE)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument(
        "--edition",
        choices=["en", "ja"],
        action="append",
        help="print only this edition (may be given twice); default both",
    )
    parser.add_argument(
        "--only",
        action="append",
        metavar="NN",
        help="print only the lecture whose file name starts with NN",
    )
    parser.add_argument(
        "--out",
        type=Path,
        default=BOOK / "_build" / "pdf",
        help="where the PDFs go, one folder per edition (book/_build/pdf)",
    )
    args = parser.parse_args(argv)
    for needed, package in ((CHROMIUM, "chromium"), (MATHJAX, "libjs-mathjax")):
        if not needed.exists():
            raise SystemExit(f"handouts.py: {needed} is missing: apt-get install {package}")
    out = args.out.resolve()
    work = out / ".work"
    work.mkdir(parents=True, exist_ok=True)
    for edition in args.edition or ["en", "ja"]:
        for path in lectures(edition):
            if args.only and not path.name.startswith(tuple(args.only)):
                continue
            start = time.perf_counter()
            target = handout(path, edition, out / edition / f"{path.stem}.pdf", work)
            print(f"handout: {target} ({time.perf_counter() - start:.0f} s)")
        if not args.only or "formulas" in args.only:
            target = formula_sheet(edition, out / edition / "formulas.pdf", work)
            print(f"handout: {target}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
