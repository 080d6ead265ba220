"""The book's own Sphinx extension: what the stored notebooks need to read well as web pages.

Nothing here changes a notebook on disk (the page's download offers the file as stored): the
``source-read`` hook edits the copy that myst-nb parses.

- Speaker notes (RISE "notes" cells starting ``**Instructor ·`` or ``**講師用 ·``, with or
  without a leading ``> ``) are folded into a ``<details>`` box under their slide.
- After the title, a short box names the README's command that opens this notebook, and
  links the notebook for download.
- Each image output gets alt text in the edition's language: which figure or animation of
  the page it is, and the heading of the part that shows it.
- The browser's tab title is plain text (``R(ê, φ)``, not ``\\(R(\\hat e, \\phi)\\)``).
"""

from __future__ import annotations

import json
import re
import unicodedata

NOTE_PREFIXES = ("**Instructor ·", "**講師用 ·")

WORDS = {
    "en": {
        "notes": "Instructor's notes",
        "run_title": "Run this notebook",
        "run": (
            "Download it ({download}`{name} <{name}>`), or, in a clone of the repository, "
            "the README's command sets up Python and opens it in JupyterLab:"
        ),
        "figure": "Figure",
        "animation": "Animation",
        "alt": "{kind} {number} of “{title}”",
        "alt_part": ", in the part “{part}”",
    },
    "ja": {
        "notes": "講師用メモ",
        "run_title": "このノートブックを実行する",
        "run": (
            "ダウンロード（{download}`{name} <{name}>`）するか、リポジトリを clone した"
            "ところで README のコマンドを実行すると、Python の環境を用意して JupyterLab で"
            "このノートブックを開く："
        ),
        "figure": "図",
        "animation": "アニメーション",
        "alt": "{kind} {number}（「{title}」）",
        "alt_part": "：項「{part}」",
    },
}

# ----------------------------------------------------------------- LaTeX to plain text

_SYMBOLS = {
    "alpha": "α",
    "beta": "β",
    "gamma": "γ",
    "delta": "δ",
    "epsilon": "ε",
    "theta": "θ",
    "lambda": "λ",
    "mu": "μ",
    "pi": "π",
    "rho": "ρ",
    "sigma": "σ",
    "tau": "τ",
    "phi": "φ",
    "varphi": "φ",
    "psi": "ψ",
    "omega": "ω",
    "Omega": "Ω",
    "Phi": "Φ",
    "Delta": "Δ",
    "times": "×",
    "cdot": "·",
    "approx": "≈",
    "to": "→",
    "rightarrow": "→",
    "infty": "∞",
    "partial": "∂",
    "le": "≤",
    "ge": "≥",
    "ne": "≠",
    "pm": "±",
    "quad": " ",
    ",": " ",
    ";": " ",
    "!": "",
    "left": "",
    "right": "",
    "mathrm": "",
    "mathbf": "",
    "text": "",
    "operatorname": "",
}
_ACCENTS = {"hat": "\u0302", "dot": "\u0307", "ddot": "\u0308", "vec": "", "bar": "\u0304"}


def latex_to_plain(text: str) -> str:
    """A heading's LaTeX as plain text, for the tab title and alt text.

    >>> latex_to_plain(r"01 · 座標変換マトリクス $R(\\hat e, \\phi)$")
    '01 · 座標変換マトリクス R(ê, φ)'
    >>> latex_to_plain(r"02 · 微小角の極限：$dR/dt = [\\vec\\omega]_\\times$")
    '02 · 微小角の極限：dR/dt = [ω]×'
    >>> latex_to_plain(r"\\(\\dot{\\vec\\Omega} + \\omega_{rel}\\)")
    'Ω̇ + ω_rel'
    """
    text = re.sub(r"\\[()\[\]]|\$", "", text)

    def accent(match: re.Match) -> str:
        mark = _ACCENTS[match.group(1)]
        body = match.group(2) or match.group(3)
        body = latex_to_plain(body)
        return body + mark if mark and len(body) == 1 else body

    previous = None
    while previous != text:
        previous = text
        text = re.sub(
            r"\\(hat|dot|ddot|vec|bar)\s*(?:\{([^{}]*)\}|(\\?[A-Za-z]+|.))",
            lambda m: accent(m) if not (m.group(3) or "").startswith("\\") else m.group(0),
            text,
        )
        # an accent on a command: resolve the command first
        text = re.sub(
            r"\\([A-Za-z]+|[,;!])",
            lambda m: _SYMBOLS.get(m.group(1), m.group(0) if m.group(1) in _ACCENTS else ""),
            text,
        )
    text = re.sub(r"_\{([^{}]*)\}", r"_\1", text)
    text = text.replace("_×", "×").replace("{", "").replace("}", "")
    return unicodedata.normalize("NFC", re.sub(r"\s+", " ", text).strip())


# ----------------------------------------------------------------- the notebook's copy


def _source(cell: dict) -> str:
    source = cell.get("source", "")
    return "".join(source) if isinstance(source, list) else source


def is_speaker_note(cell: dict) -> bool:
    """A RISE notes cell that starts with an instructor's mark (en or ja)."""
    if cell.get("cell_type") != "markdown":
        return False
    if cell.get("metadata", {}).get("slideshow", {}).get("slide_type") != "notes":
        return False
    text = _source(cell).lstrip()
    text = text[1:].lstrip() if text.startswith(">") else text
    return text.startswith(NOTE_PREFIXES)


def fold_note(cell: dict, words: dict) -> None:
    """Wrap the note in <details>: CommonMark ends the HTML block at the blank line, so the
    note's own Markdown (math included) is still parsed between the two tags."""
    text = _source(cell).strip("\n")
    cell["source"] = (
        f'<details class="speaker-notes"><summary>{words["notes"]}</summary>\n\n'
        f"{text}\n\n</details>\n"
    )


def run_cell(name: str, command: str, words: dict) -> dict:
    text = words["run"].format(download="{download}", name=name)
    return {
        "cell_type": "markdown",
        "id": "rotkin-book-run-it",
        "metadata": {},
        "source": (
            f"```{{admonition}} {words['run_title']}\n:class: tip run-it\n"
            f"{text}\n\n    {command}\n```\n"
        ),
    }


def transform_notebook(nb: dict, *, docname: str, edition: str, command: str) -> dict:
    """Fold the speaker notes and add the box that names the command (on the parsed copy)."""
    words = WORDS[edition]
    cells = nb.get("cells", [])
    for cell in cells:
        if is_speaker_note(cell):
            fold_note(cell, words)
    if cells and command:
        name = docname.rsplit("/", 1)[-1] + ".ipynb"
        cells.insert(1, run_cell(name, command.format(path=docname + ".ipynb"), words))
    return nb


def image_alt(kind: str, number: int, title: str, part: str, edition: str) -> str:
    """Alt text for an image output that has none.

    >>> image_alt("figure", 2, "04 · Moving frames", "The five terms, by name", "en")
    'Figure 2 of “04 · Moving frames”, in the part “The five terms, by name”'
    >>> image_alt("animation", 1, "01 · 座標変換マトリクス R(ê, φ)", "図", "ja")
    'アニメーション 1（「01 · 座標変換マトリクス R(ê, φ)」）：項「図」'
    """
    words = WORDS[edition]
    alt = words["alt"].format(kind=words[kind], number=number, title=title)
    if part and part != title:
        alt += words["alt_part"].format(part=part)
    return alt


# ----------------------------------------------------------------- Sphinx hooks


def _on_source_read(app, docname: str, source: list[str]) -> None:
    if not app.env.doc2path(docname).name.endswith(".ipynb"):
        return
    nb = json.loads(source[0])
    transform_notebook(
        nb,
        docname=docname,
        edition=app.config.language if app.config.language in WORDS else "en",
        command=app.config.rotkin_run_command,
    )
    source[0] = json.dumps(nb, ensure_ascii=False)


def _on_doctree_read(app, doctree) -> None:
    """Give every image without alt text one: which figure or animation of the page it is,
    and the heading of the part that shows it, in the edition's language."""
    from docutils import nodes

    edition = app.config.language if app.config.language in WORDS else "en"
    sections = list(doctree.findall(nodes.section))
    title = latex_to_plain(sections[0][0].astext()) if sections else ""
    number = 0
    for image in doctree.findall(nodes.image):
        if image.get("alt"):
            continue
        number += 1
        kind = "animation" if str(image.get("uri", "")).endswith(".gif") else "figure"
        section = image.parent
        while section is not None and not isinstance(section, nodes.section):
            section = section.parent
        part = latex_to_plain(section[0].astext()) if section is not None else ""
        image["alt"] = image_alt(kind, number, title, part, edition)


def _on_page_context(app, pagename, templatename, context, doctree) -> None:
    title = context.get("title")
    if title:
        plain = latex_to_plain(re.sub(r"<[^>]+>", "", title))
        context["title"] = plain
        context["pagetitle"] = plain


def setup(app):
    # the README's command that opens a notebook, with {path} for the notebook's path
    app.add_config_value("rotkin_run_command", "", "env")
    app.connect("source-read", _on_source_read)
    app.connect("doctree-read", _on_doctree_read)
    app.connect("html-page-context", _on_page_context)
    return {"parallel_read_safe": True, "parallel_write_safe": True, "version": "1"}
