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
        "of_page": "of “{title}”",
        "part": "in the part “{heading}”",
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
        "of_page": "（「{title}」）",
        "part": "：項「{heading}」",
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
    words = WORDS[edition]
    cells = nb.get("cells", [])
    title = ""
    heading = ""
    figure = 0
    for cell in cells:
        if cell.get("cell_type") == "markdown":
            if is_speaker_note(cell):
                fold_note(cell, words)
                continue
            for line in _source(cell).splitlines():
                found = re.match(r"^(#{1,3})\s+(.*)$", line)
                if found:
                    heading = latex_to_plain(found.group(2))
                    if not title and found.group(1) == "#":
                        title = heading
            continue
        for output in cell.get("outputs", []):
            data = output.get("data", {})
            mimes = [m for m in ("image/gif", "image/png", "image/jpeg") if m in data]
            if not mimes:
                continue
            figure += 1
            kind = words["animation"] if mimes[0] == "image/gif" else words["figure"]
            alt = f"{kind} {figure} " + words["of_page"].format(title=title)
            if heading and heading != title:
                alt += " " + words["part"].format(heading=heading)
            if edition == "ja":
                alt = alt.replace(" （", "（").replace(" ：", "：")
            metadata = output.setdefault("metadata", {})
            for mime in mimes:
                entry = metadata.setdefault(mime, {})
                entry.setdefault("alt", alt)
    if cells and command:
        name = docname.rsplit("/", 1)[-1] + ".ipynb"
        cells.insert(1, run_cell(name, command.format(path=docname + ".ipynb"), words))
    return nb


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
    app.connect("html-page-context", _on_page_context)
    return {"parallel_read_safe": True, "parallel_write_safe": True, "version": "1"}
