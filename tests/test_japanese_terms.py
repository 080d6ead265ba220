"""The Japanese edition says one thing one way (issue 23, "日本語版, a native pass").

ja/00 has a glossary (its slide 「用語集」): each term of the set is spelt one way. This file
checks that the variants issue 23 lists, and the other spellings of the glossary's terms, are
absent from every notebook under notebooks/ja (lectures, appendices, 06 and the solutions;
markdown cells and the string literals of code cells) and from every Japanese text of
rotkin's catalog (figure labels, widget texts, verdicts). It reads whatever notebooks exist,
so a new appendix is covered the day it appears.

Quotations of the note (inside 「…」) keep the note's own words: 「一定割合」 stays. Code
comments are not read: they are the code's, not the lesson's.

    python tests/test_japanese_terms.py      # print every hit, notebook by notebook
"""

from __future__ import annotations

import importlib
import io
import pkgutil
import re
import sys
import tokenize
from pathlib import Path

import nbformat
import pytest

sys.path.insert(0, str(Path(__file__).resolve().parent))

from notebook_tools import NOTEBOOKS, ROOT  # noqa: E402

JA_NOTEBOOKS = sorted((NOTEBOOKS / "ja").rglob("*.ipynb"))
GLOSSARY_NOTEBOOK = NOTEBOOKS / "ja" / "00_start_here.ipynb"

#: a Japanese character (kana, kanji, the full-width forms and punctuation)
JA = r"[\u3001-\u303f\u3040-\u30ff\u3400-\u9fff\uff01-\uff60]"

#: the spellings to avoid, each with what to write instead (issue 23's items in brackets)
VARIANTS: list[tuple[str, str, str]] = [
    # (name, regular expression, what to write instead)
    ("旋回率", r"旋回率", "角速度 [9]"),
    ("「回転の割合」", r"(?:回転|旋回)の\*?割合", "角速度、角加速度 [9]"),
    (
        "割合 for a rate",
        r"(?<!した)(?<!に対する)(?<!回転の)(?<!旋回の)割合",
        "角速度、角加速度; 「一定割合」 only in a quotation [9]",
    ),
    (
        "輸送定理",
        r"輸送定理",
        "回転座標系でのベクトルの時間微分の公式（英語では transport theorem） [3]",
    ),
    ("_{moving}, _{fixed}", r"_\{(?:\\text\{)?(?:moving|fixed|rotating)", "_{回転}, _{静止} [2]"),
    ("車輪", r"車輪", "回転体、ロータ [6]"),
    ("bare [\\omega]_\\times", r"\[\\omega\]_\\times", "the 略記 $[\\vec\\omega]_\\times$ [1]"),
    (
        "見出し for a notebook's part",
        r"見出し ?[0-9０-９]|(?<!ノート)(?<!ノート自身)の見出し",
        "項 [8]",
    ),
    (
        "第 N 節 for a notebook's part",
        r"ノートブック ?\d* ?の第 ?\d+ ?節|(?:この|本|下の|上の|次の|前の|その)第 ?\d+ ?節|第 ?(?:[7-9]|\d\d) ?節",
        "項; 第 1〜6 節 are the note's parts [8]",
    ),
    ("オイラーの加速度 alone", r"オイラーの?加速度", "接線加速度（オイラーの加速度とも） [4]"),
    ("clipped コリオリ", r"コリオリ(?!の\s*加速度|の項|の力|力)", "コリオリの加速度 [11]"),
    # one spelling for each of the glossary's terms
    ("another 静止座標系", r"固定座標|静止系", "静止座標系"),
    ("another 回転座標", r"動座標|移動座標|(?<!の)回転系", "回転座標"),
    (
        "another 座標変換マトリクス",
        r"座標変換行列|変換行列|回転行列|回転マトリクス",
        "座標変換マトリクス",
    ),
    ("another 角速度", r"回転率", "角速度"),
    ("another 相対速度/相対加速度", r"相対的な(?:速度|加速度)", "相対速度、相対加速度"),
    ("another 牽連加速度", r"(?:運搬|輸送|牽引)加速度", "牽連加速度"),
    ("another 求心加速度", r"向心加速度", "求心加速度"),
    ("another 接線加速度", r"接線方向加速度", "接線加速度"),
    ("another ロドリゲスの公式", r"ロドリゲス(?:の回転)?公式|ロドリーグ", "ロドリゲスの公式"),
    # word-for-word translation, mistranslation and imprecision that issue 23 names
    (
        "直訳調",
        r"食い違うこともありえた|食い違いうる|静止座標系の軸の上の|回し上げ|物理としては ?14 ?桁|から「まとめ」へ進めば",
        "issue 23's rewording [7]",
    ),
    ("引き返して", r"引き返して", "左舷正横より後方へ向かう針路で船の横を通り過ぎ [5]"),
    (
        "オイラーの加速度 as a common name",
        r"ふつうに使われる",
        "接線加速度（オイラーの加速度とも） [4]",
    ),
    (
        "g alone",
        r"実際の加速度はまっすぐ下向きの ?g ?だけ",
        "g₀ and the plumb-line g = g₀ − ω × (ω × r) [10]",
    ),
    (
        "00's old promises",
        r"英語版はこれを|ノートは二つの語を使い分けている",
        "[ω]× as a 略記; a reading of the note [1, 14]",
    ),
]

#: the one way each glossary term is spelt, and that spelling's own pattern (so that an
#: allowed form is not counted as a variant of itself)
ALLOWED = [r"接線加速度（オイラーの加速度とも）"]

#: a half-width colon right after Japanese text (in the catalog; ： is the Japanese one) [11]
HALF_WIDTH_COLON = re.compile(JA + r" ?(?:\{\w*\}|\d+)? ?:(?!\S*\})")

GLOSSARY_TERMS = [
    "静止座標系",
    "回転座標",
    "座標変換マトリクス",
    "角速度",
    "角加速度",
    "相対速度",
    "相対加速度",
    "牽連加速度",
    "コリオリの加速度",
    "求心加速度",
    "接線加速度（オイラーの加速度とも）",
    "回転座標系でのベクトルの時間微分の公式（英語では transport theorem）",
    "ロドリゲスの公式",
    r"略記 $[\vec\omega]_\times$",
]


def _unquoted(text: str) -> str:
    """The text with the note's quotations (「…」, not nested across lines) and the allowed
    spellings blanked out, so that only this set's own wording is judged."""
    text = re.sub(r"「[^「」\n]*」", "「」", text)
    for allowed in ALLOWED:
        text = re.sub(allowed, "", text)
    return text


def _strings(source: str) -> list[str]:
    """The string literals of a code cell (comments are left out)."""
    try:
        tokens = list(tokenize.generate_tokens(io.StringIO(source).readline))
    except (tokenize.TokenError, IndentationError, SyntaxError):
        return re.findall(r"\"[^\"\n]*\"|'[^'\n]*'", source)
    return [t.string for t in tokens if t.type == tokenize.STRING]


def prose_of(path: Path) -> list[tuple[str, str]]:
    """(where, text) for each markdown cell and each code cell's string literals."""
    nb = nbformat.read(path, as_version=4)
    found = []
    for n, cell in enumerate(nb.cells):
        if cell.cell_type == "markdown":
            found.append((f"cell {n}", cell.source))
        elif cell.cell_type == "code":
            found += [(f"cell {n} (code)", s) for s in _strings(cell.source)]
    return found


def hits(text: str) -> list[tuple[str, str, str]]:
    """(rule, the words around the hit, what to write instead) for each variant in text."""
    plain = _unquoted(text)
    found = []
    for name, pattern, instead in VARIANTS:
        for m in re.finditer(pattern, plain):
            around = plain[max(0, m.start() - 12) : m.end() + 12].replace("\n", " ")
            found.append((name, around, instead))
    return found


def notebook_hits(path: Path) -> list[str]:
    lines = []
    for where, text in prose_of(path):
        for name, around, instead in hits(text):
            lines.append(f"{where}: {name}: …{around}… → {instead}")
    return lines


def _catalog():
    """Every catalog entry, once every rotkin module that registers entries is imported."""
    import rotkin
    from rotkin import text

    for info in pkgutil.walk_packages(rotkin.__path__, "rotkin."):
        importlib.import_module(info.name)
    return text.entries()


def catalog_hits() -> list[str]:
    lines = []
    for key, texts in sorted(_catalog().items()):
        ja = texts["ja"]
        for name, around, instead in hits(ja):
            lines.append(f"{key!r}: {name}: …{around}… → {instead}")
        for m in HALF_WIDTH_COLON.finditer(ja):
            around = ja[max(0, m.start() - 12) : m.end() + 12].replace("\n", " ")
            lines.append(f"{key!r}: half-width ':' after Japanese: …{around}… → ：")
    return lines


@pytest.mark.parametrize("path", JA_NOTEBOOKS, ids=lambda p: str(p.relative_to(NOTEBOOKS)))
def test_a_japanese_notebook_uses_the_glossarys_spellings(path):
    found = notebook_hits(path)
    assert not found, f"{path.relative_to(ROOT)}:\n" + "\n".join(found)


def test_the_japanese_catalog_uses_the_glossarys_spellings():
    found = catalog_hits()
    assert not found, "rotkin's catalog:\n" + "\n".join(found)


def test_the_glossary_lists_the_terms_this_file_checks():
    """ja/00's glossary table and GLOSSARY_TERMS are the same list, in the same order."""
    nb = nbformat.read(GLOSSARY_NOTEBOOK, as_version=4)
    cell = next(c for c in nb.cells if c.source.startswith("### 用語集"))
    rows = [line for line in cell.source.splitlines() if line.startswith("| ")][1:]
    terms = [row.split(" | ")[0].removeprefix("| ") for row in rows if not row.startswith("| ---")]
    assert terms == GLOSSARY_TERMS


def test_the_rules_catch_what_they_name_and_spare_the_allowed_forms():
    def caught(text):
        return {name for name, _, _ in hits(text)}

    assert caught("旋回率 ω を変える") == {"旋回率"}
    assert caught("回転の割合が一定") >= {"「回転の割合」"}
    assert not caught("船は「左へ一定割合 5°/s で向きをかえつつある」")  # the note, quoted
    assert not caught("上にプリントした割合、a_rel に対する割合")  # a share, not a rate
    assert caught("ノートブック 04 の輸送定理") == {"輸送定理"}
    assert caught(r"$(d\vec q/dt)_{moving}$ と $\vec\omega_{fixed}$") == {"_{moving}, _{fixed}"}
    assert not caught(r"$\vec r_{\text{静止}} = R\,\vec r_{\text{回転}}$")
    assert caught(r"$[\omega]_\times$ をかける") == {r"bare [\omega]_\times"}
    assert not caught(r"略記 $[\vec\omega]_\times$ をかける")
    assert caught("見出し 1〜3 のあとに") == {"見出し for a notebook's part"}
    assert caught("「発展」の見出しで止めてよい") == {"見出し for a notebook's part"}
    assert not caught("ノート自身の見出しで示す。ノートの見出し・書き出し。見出しなし")
    assert caught("ノートブック 02 の第 4 節で測る") == {"第 N 節 for a notebook's part"}
    assert caught("その第 7 節「どの軸の成分か」") == {"第 N 節 for a notebook's part"}
    assert not caught("ノートの第 2 節と第 5 節")
    assert caught("オイラーの加速度 $\\vec\\alpha \\times \\vec r$") == {"オイラーの加速度 alone"}
    assert not caught("接線加速度（オイラーの加速度とも）$\\vec\\alpha \\times \\vec r$")
    assert caught("y ではコリオリが a_rel の大半を打ち消す") == {"clipped コリオリ"}
    assert not caught("コリオリの加速度とコリオリ力")
    assert caught("車輪（プロペラ）") == {"車輪"}
    assert not HALF_WIDTH_COLON.search("t = {t:+.1f} s: |a| = {size:.1f}")
    assert HALF_WIDTH_COLON.search("左へ旋回:") and HALF_WIDTH_COLON.search("レーダ: ヘリコプター")
    assert not HALF_WIDTH_COLON.search("左へ旋回：ω は +z 方向")
    assert HALF_WIDTH_COLON.search("演習問題 5: 正解") and HALF_WIDTH_COLON.search(
        "演習問題 {n}: 正解"
    )
    assert not HALF_WIDTH_COLON.search("時刻 {t:+.1f} s")


def test_every_catalog_key_rotkin_asks_for_has_both_languages():
    """Each say("key") in rotkin's code names a registered entry with an English and a
    Japanese text; a key built at run time (say(f"explorer.{name}")) by its fixed start."""
    from rotkin import text

    entries = _catalog()
    asked = set()
    for path in sorted((ROOT / "lib" / "rotkin").rglob("*.py")):
        for f, key in re.findall(r"\bsay\(\s*(f?)\"([^\"]+)\"", path.read_text(encoding="utf-8")):
            asked.add((path.name, key.split("{", 1)[0] if f else key, bool(f)))
    assert len(asked) > 50
    for name, key, built in sorted(asked):
        if name == "text.py" and key == "example":  # register's docstring example
            continue
        matches = [k for k in entries if (k.startswith(key) if built else k == key)]
        assert matches, f"{name}: say({key!r}) has no catalog entry"
        for k in matches:
            texts = entries[k]
            assert set(texts) == set(text.LANGUAGES) and texts["en"], k
            assert texts["ja"].strip() or texts["en"].isspace(), k  # a separator may be ""


if __name__ == "__main__":
    for path in JA_NOTEBOOKS:
        found = notebook_hits(path)
        print(f"{path.relative_to(ROOT)}: {len(found)}")
        for line in found:
            print("   ", line)
    found = catalog_hits()
    print(f"rotkin's catalog: {len(found)}")
    for line in found:
        print("   ", line)
