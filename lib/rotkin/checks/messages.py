"""The words of the verdicts, in English and in Japanese (:mod:`rotkin.text`'s catalog).

Every verdict, hint and reason that :mod:`rotkin.checks` writes is a catalog entry: the engine's
and the reader's are here, each exercise's hints next to its builder. :func:`entries`
registers a table and remembers its keys (:data:`KEYS`, for the tests); :func:`say` is
:func:`rotkin.text.say`. ``rotkin.use_language("ja")`` switches every verdict to Japanese,
written in the note's terms (静止座標系, 回転座標, 角速度, コリオリの加速度, ...), in the plain
style of the note (である調).

The Japanese statuses: 正解 ✓ (correct), まだ正解ではない ✗ (not yet), まだ答えが入力されていない
(not answered yet), この答えはまだ確認できない (malformed), 確認プログラム自体の不具合 (error).
Significant figures are 有効数字 N 桁.
"""

from __future__ import annotations

import re
import textwrap
import unicodedata
from collections.abc import Mapping

from ..text import LANGUAGES, register, say

__all__ = ["KEYS", "columns", "entries", "notebook", "refusal", "say", "wrap"]

#: every key the checks package registered
KEYS: set[str] = set()


def entries(table: Mapping[str, Mapping[str, str]]) -> None:
    """Register ``{key: {"en": ..., "ja": ...}}`` with the catalog and remember the keys."""
    register(table)
    KEYS.update(table)


def notebook(number: str) -> str:
    """How a hint names a notebook to revisit: "notebook 03", "notebooks 04-05" (in
    Japanese ノートブック 04・05)."""
    if "-" in number:
        first, last = number.split("-")
        return say("notebooks", first=first, last=last)
    return say("notebook", number=number)


# ----------------------------------------------------------------------------- wrapping


def _is_wide(c: str) -> bool:
    return unicodedata.east_asian_width(c) in "WF"


def columns(text: str) -> int:
    """The width of ``text`` in a monospaced output: a wide (CJK) character takes two."""
    return sum(2 if _is_wide(c) else 1 for c in text)


#: a Japanese line may break after these (and the closing marks that follow them)
_BREAK_AFTER = set("、。")
#: closing marks that stay with the 、 or 。 before them
_CLOSING = set("）」』】〕〉》”’)]}")


def _chunks(line: str) -> list[str]:
    """Pieces a Japanese line may break between: it breaks only after 、 or 。 (with the
    closing marks after them) and at a space between Japanese text and a formula or word,
    never inside a word or a formula (2 ω × v_rel keeps its inner spaces).

    >>> _chunks("項 2 ω × v_rel が抜けている。ノートブック")
    ['項 ', '2 ω × v_rel ', 'が抜けている。', 'ノートブック']
    """
    out: list[str] = []
    current = ""
    for i, c in enumerate(line):
        current += c
        after = line[i + 1] if i + 1 < len(line) else ""
        if c in _BREAK_AFTER or (c in _CLOSING and current[:-1][-1:] in _BREAK_AFTER | _CLOSING):
            if after not in _CLOSING:
                out.append(current)
                current = ""
        elif c == " " and after and after != " ":
            before = line[i - 1] if i else ""
            if _is_wide(before) or _is_wide(after):  # between Japanese and a formula
                out.append(current)
                current = ""
    if current:
        out.append(current)
    return out


def _split_long(chunk: str, width: int) -> list[str]:
    """A piece wider than a whole line, cut at its spaces (a long formula), else between
    characters: the last resort, never met by the catalog's own texts."""
    pieces, current = [], ""
    for word in re.split(r"(?<= )", chunk):
        if current and columns(current + word) > width:
            pieces.append(current)
            current = ""
        current += word
    pieces.append(current)
    out = []
    for piece in pieces:
        while columns(piece) > width:
            cut = max(n for n in range(1, len(piece) + 1) if columns(piece[:n]) <= width)
            out.append(piece[:cut])
            piece = piece[cut:]
        out.append(piece)
    return out


def _wrap_wide(line: str, width: int, indent: str) -> str:
    lines, current = [], ""
    room = width - columns(indent)
    chunks = [p for chunk in _chunks(line) for p in _split_long(chunk, room)]
    for chunk in chunks:
        if current.strip() and columns((current + chunk).rstrip(" ")) > width:
            lines.append(current.rstrip(" "))
            current = indent + chunk.lstrip(" ")
        else:
            current += chunk
    lines.append(current.rstrip(" "))
    return "\n".join(lines)


def wrap(line: str, width: int) -> str:
    """One verdict line wrapped at ``width`` columns: at word boundaries in English; in
    Japanese only after 、 or 。 or at a space next to Japanese text, never inside a word or a
    formula (:func:`_chunks`); a hint's continuation lines sit under its first word. Decided
    by the line itself, not the language in use (a verdict printed after the language
    changed keeps its own)."""
    labels = [HINT_LABELS[lang] for lang in LANGUAGES]
    label = next((h for h in labels if line.startswith(h)), "")
    indent = " " * columns(label)
    if any(_is_wide(c) for c in line):
        return _wrap_wide(line, width, indent)
    return textwrap.fill(
        line, width, subsequent_indent=indent, break_long_words=False, break_on_hyphens=False
    )


# ----------------------------------------------------------------------------- refusals

#: rotkin._inputs' refusals of an entry (its problem text, "is" read as "holds") and the
#: catalog key that words each one; the named groups are the key's fields. English gives
#: back _inputs' own words ("it " + the problem); an unforeseen problem gets "refused".
REFUSALS = tuple(
    (re.compile(pattern), key)
    for pattern, key in (
        (r"holds (?P<value>None|Ellipsis), an empty place; put a number there", "refused empty"),
        (
            r"holds the string (?P<text>.*); type the number itself, without quotes "
            r"\(strings are never evaluated\)",
            "refused string",
        ),
        (r"holds the truth value (?P<value>.*), not a number", "refused truth value"),
        (r"holds a truth value \((?P<value>.*)\), not a number", "refused truth value expr"),
        (
            r"still holds symbols \((?P<names>.*)\); substitute numbers first, e\.g\. "
            r"expr\.subs\(\.\.\.\), or compute it with numpy",
            "refused symbols",
        ),
        (r"holds NaN or infinity", "nan"),
        (r"holds a complex number; it must be real", "refused complex"),
        (
            r"holds (?P<type>\w+) (?P<value>.*), which is not a number or a sympy expression",
            "refused not expression",
        ),
        (r"holds (?P<value>.*), which is not a number", "refused not number"),
        (r"holds (?P<value>.*), which is not a scalar expression", "refused not scalar"),
        (r"holds (?P<value>.*), which is not finite", "refused not finite"),
        (r"holds (?P<value>.*), which is not real", "refused not real"),
    )
)


def refusal(problem: str, entry: bool = True) -> str:
    """A refusal of :mod:`rotkin._inputs` (its ``problem``) as the reason a verdict gives:
    "it holds ..." ("it is ..." for the whole answer when ``entry`` is false)."""
    if entry and problem.startswith("is "):
        problem = "holds " + problem[3:]
    for pattern, key in REFUSALS:
        match = pattern.fullmatch(problem)
        if match:
            return say(key, **match.groupdict())
    return say("refused", problem=problem)


# ----------------------------------------------------------------------------- the engine

#: how a verdict's second line starts (wrap() knows a hint by it, in either language)
HINT_LABELS = {"en": "Hint: ", "ja": "ヒント："}

entries(
    {
        "notebook": {"en": "notebook {number}", "ja": "ノートブック {number}"},
        "notebooks": {"en": "notebooks {first}-{last}", "ja": "ノートブック {first}・{last}"},
        "notebook word": {"en": "notebook", "ja": "ノートブック"},
        "line": {"en": "Exercise {n}: {verdict}.", "ja": "演習問題 {n}：{verdict}。"},
        "line with hint": {
            "en": "Exercise {n}: {verdict}.\nHint: {hint}",
            "ja": "演習問題 {n}：{verdict}。\nヒント：{hint}",
        },
        "revisit": {"en": "{hint} Revisit {where}.", "ja": "{hint}{where} を見直すこと。"},
        "unanswered": {
            "en": "Exercise {n}: not answered yet.\nReplace None in answer_{n} with your "
            "answer, run that cell, then run this one.",
            "ja": "演習問題 {n}：まだ答えが入力されていない。\nanswer_{n} の None を自分の答えに"
            "書き換えてそのセルを実行し、次にこのセルを実行すること。",
        },
        "malformed": {
            "en": "Exercise {n}: cannot check this answer yet: {why}.\nThis exercise asks for "
            "{wanted}.",
            "ja": "演習問題 {n}：この答えはまだ確認できない。{why}。"
            "\nこの問題で求める答え：{wanted}。",
        },
        "error": {
            "en": "Exercise {n}: the check itself failed ({error}). This is a fault of the "
            "check, not of your answer.\nPlease report it, with the answer you gave; "
            "meanwhile compare with the solutions notebook.",
            "ja": "演習問題 {n}：確認の処理そのものが失敗した（{error}）。"
            "これは確認プログラムの不具合であり、入力した答えの誤りではない。"
            "\nその答えを添えて報告してほしい。それまでは解答のノートブックと見比べること。",
        },
        "not yet": {"en": "not yet ✗ ({compare})", "ja": "まだ正解ではない ✗（{compare}）"},
        # how a numeric answer was compared
        "compare rtol": {
            "en": "compared to a relative tolerance of {rtol}",
            "ja": "相対誤差 {rtol} で比較",
        },
        "compare typed": {
            "en": "compared to the {figures} you gave",
            "ja": "入力した有効数字 {figures}で比較",
        },
        "compare restored": {"en": "compared to {figures}", "ja": "有効数字 {figures}で比較"},
        "figure": {"en": "{n} figure", "ja": "{n} 桁"},
        "figures": {"en": "{n} figures", "ja": "{n} 桁"},
        "figures range": {"en": "{lo} to {hi} figures", "ja": "{lo}〜{hi} 桁"},
        # correct
        "correct rtol": {
            "en": "correct ✓ (compared to a relative tolerance of {rtol})",
            "ja": "正解 ✓（相対誤差 {rtol} 以内で一致）",
        },
        "correct restored": {
            "en": "correct ✓, to {figures}",
            "ja": "正解 ✓（有効数字 {figures}で一致）",
        },
        "correct typed": {
            "en": "correct ✓, to the {figures} you gave",
            "ja": "正解 ✓（入力した有効数字 {figures}まで一致）",
        },
        # the typing hints (they name no notebook: the working is not in question)
        "rounded": {
            "en": "close: your answer agrees to about 1 part in {parts}, but not to {missed}. "
            "Did you round a number on the way, or use a constant other than the one the "
            "statement gives? Compute it in Python and assign the result itself.",
            "ja": "惜しい。答えはおよそ {parts} 分の 1 の精度で一致するが、"
            "{missed}までは一致しない。途中で数値を丸めたり、"
            "問題文と異なる定数を使ったりしていないか。Python で計算し、"
            "その結果をそのまま代入するとよい。",
        },
        "rounded rtol": {"en": "{rtol}", "ja": "相対誤差 {rtol} の精度"},
        "close typed": {
            "en": "close: {which}{each} must be the answer rounded or cut off to the "
            "figures you gave ({figures}). Did you round a number on the way, or use a "
            "constant other than the one the statement gives? Compute it in Python and assign "
            "the result itself.",
            "ja": "惜しい。{which}{each}は、正しい答えを入力した有効数字（{figures}）に四捨五入"
            "したものか、切り捨てたものでなければならない。途中で数値を丸めたり、"
            "問題文と異なる定数を使ったりしていないか。Python で計算し、その結果をそのまま代入"
            "するとよい。",
        },
        "close each number": {"en": "a number", "ja": "数値"},
        "close each component": {"en": "each component", "ja": "各成分"},
        "close which components": {
            "en": "the {name} component is a few units off in its last figure; ",
            "ja": "{name}が最後の桁で数単位ずれている。",
        },
        "close which columns": {
            "en": "the {name} column is a few units off in its last figures; ",
            "ja": "{name}が最後の桁で数単位ずれている。",
        },
        "too few": {
            "en": "close, but you gave only {figures}: give at least {least} significant "
            "figures, or compute it in Python and assign the result itself.",
            "ja": "惜しいが、入力した有効数字は {figures}しかない。有効数字を {least} 桁以上に"
            "するか、Python で計算した結果をそのまま代入するとよい。",
        },
        # what already agrees
        "agree none components": {
            "en": " None of the components agrees yet.",
            "ja": "どの成分もまだ一致していない。",
        },
        "agree none columns": {
            "en": " None of the columns agrees yet.",
            "ja": "どの列もまだ一致していない。",
        },
        "agree one components": {
            "en": " The {names} component already agrees.",
            "ja": "{names}はすでに一致している。",
        },
        "disagree one components": {
            "en": " The other components agree; the {names} component does not yet.",
            "ja": "ほかの成分は一致しているが、{names}はまだ一致していない。",
        },
        "disagree one columns": {
            "en": " The other columns agree; the {names} column does not yet.",
            "ja": "ほかの列は一致しているが、{names}はまだ一致していない。",
        },
        "agree one columns": {
            "en": " The {names} column already agrees.",
            "ja": "{names}はすでに一致している。",
        },
        "sentence gap": {"en": " ", "ja": ""},
        "part x": {"en": "x", "ja": "x 成分"},
        "part y": {"en": "y", "ja": "y 成分"},
        "part z": {"en": "z", "ja": "z 成分"},
        "part 1st": {"en": "1st", "ja": "第 1 列"},
        "part 2nd": {"en": "2nd", "ja": "第 2 列"},
        "part 3rd": {"en": "3rd", "ja": "第 3 列"},
        # expressions
        "compare symbolic": {
            "en": "compared with the expected expression",
            "ja": "正しい答えの式と比較",
        },
        "correct exact": {
            "en": "correct ✓ (exactly: the difference from the expected answer expands to 0)",
            "ja": "正解 ✓（厳密に一致：正しい答えとの差を展開すると 0 になる）",
        },
        "correct points": {
            "en": "correct ✓ (checked at {count} random points: the difference from the "
            "expected answer is 0 at each)",
            "ja": "正解 ✓（無作為に選んだ {count} 点で確認：どの点でも正しい答えとの差が 0 "
            "になる）",
        },
        "correct near": {
            "en": "correct ✓ (checked at {count} random points: at each, the difference from "
            "the expected answer is below 1e-9 of its size, as its floats allow)",
            "ja": "正解 ✓（無作為に選んだ {count} 点で確認：どの点でも正しい答えとの差は、"
            "浮動小数点数の誤差の範囲（その大きさの 1e-9 未満）に収まる）",
        },
        "constant": {
            "en": "your answer is a constant, but the answer depends on {names}.",
            "ja": "答えが定数になっているが、正しい答えは {names} によって変わる。",
        },
        "axis dependent": {
            "en": "your answer depends on the axis: it still holds {held} after using "
            "{unit_sum} = 1, so it is not the same for every unit axis. Check each term "
            "against the note's formula.",
            "ja": "答えが回転軸によって変わる。{unit_sum} = 1 を使っても {held} が残るので、"
            "どの単位ベクトルの軸でも同じ値にはならない。各項をノートの公式と照らし合わせる"
            "こと。",
        },
        "not reduced": {
            "en": "use {unit_sum} = 1 to remove {names} "
            "(rotkin.reduce_trig(expr, unit_axis=({names})) does it), then give the result.",
            "ja": "{unit_sum} = 1 を使って {names} を消去し（rotkin.reduce_trig(expr, "
            "unit_axis=({names})) でできる）、その結果を答えること。",
        },
        "not reduced verdict": {
            "en": "true, now use |ê| = 1 (your answer is right for a unit axis, but still "
            "holds {names})",
            "ja": "式は正しい。あとは |ê| = 1 を使う（軸が単位ベクトルなら正しいが、まだ "
            "{names} を含んでいる）",
        },
        # term sets
        "correct situations": {
            "en": "correct ✓ (all {count} situations)",
            "ja": "正解 ✓（{count} つの状況すべて）",
        },
        "situations none right": {
            "en": "not yet ✗ (none of the {count} situations right yet)",
            "ja": "まだ正解ではない ✗（{count} つの状況のどれもまだ正しくない）",
        },
        "situations right": {
            "en": "not yet ✗ ({right} of the {count} situations right)",
            "ja": "まだ正解ではない ✗（{count} つの状況のうち {right} つが正しい）",
        },
    }
)


# ----------------------------------------------------------------------------- the reader

entries(
    {
        "wanted number": {
            "en": "a single number (a float such as 0.25, or an exact sympy number)",
            "ja": "1 つの数値（0.25 のような float、または sympy の厳密な数）",
        },
        "wanted vector": {
            "en": "a 3-vector: three numbers, e.g. [1.0, -2.0, 0.5] or np.array([...])",
            "ja": "3 成分のベクトル、つまり 3 つの数値（例：[1.0, -2.0, 0.5] や np.array([...])）",
        },
        "wanted matrix": {
            "en": "a 3x3 matrix: a numpy array, or a list of three rows of three numbers",
            "ja": "3x3 の行列（numpy 配列、または 3 つの数値からなる行を 3 つ並べたリスト）",
        },
        "wanted expression": {
            "en": "a single sympy expression in {names}",
            "ja": "{names} で表した 1 つの sympy の式",
        },
        "wanted expression vector": {
            "en": "a 3-vector of sympy expressions in {names}, e.g. sp.Matrix([a, b, c])",
            "ja": "{names} で表した sympy の式を成分とする 3 成分のベクトル（例：sp.Matrix([a, "
            "b, c])）",
        },
        "wanted term sets": {
            "en": 'one list of term names per situation ({labels}), e.g. [["origin"], [], '
            "...]; the names are those of rotkin.TERM_NAMES: {names}",
            "ja": '状況 ({labels}) ごとに項の名前のリストを 1 つずつ（例：[["origin"], [], ...]）'
            "。名前は rotkin.TERM_NAMES のもの：{names}",
        },
        "containers": {
            "en": "a list, a tuple, a numpy array or a sympy Matrix",
            "ja": "リスト、タプル、numpy 配列、sympy の Matrix のいずれか",
        },
        # what was received
        "the string": {"en": "the string {text}", "ja": "文字列 {text} "},  # then である
        "a type": {"en": "a {name}", "ja": "{name} 型の値"},
        "an type": {"en": "an {name}", "ja": "{name} 型の値"},
        "a list": {"en": "a list", "ja": "リスト"},
        "a tuple": {"en": "a tuple", "ja": "タプル"},
        "an np.matrix": {"en": "an np.matrix", "ja": "np.matrix 型の行列"},
        "a numpy array": {"en": "a numpy array", "ja": "numpy 配列"},
        "a sympy Matrix": {"en": "a sympy Matrix", "ja": "sympy の Matrix"},
        "a sympy Array": {"en": "a sympy Array", "ja": "sympy の Array"},
        "is shape": {"en": "it is {what} of shape {shape}", "ja": "{what}（形 {shape}）である"},
        "is components": {
            "en": "it is {what} of {count} components",
            "ja": "{what}（成分 {count} 個）である",
        },
        "is what": {
            "en": "it is {what}; give the numbers in {containers}",
            "ja": "{what}である。数値を{containers}で与えること",
        },
        "too large": {
            "en": "it holds a number too large for a float",
            "ja": "float で表せないほど大きな数が含まれている",
        },
        "nan": {"en": "it holds NaN or infinity", "ja": "NaN または無限大が含まれている"},
        "masked": {
            "en": "it is a masked array with masked (missing) entries; give every number",
            "ja": "マスクされた（欠けた）成分をもつ masked array である。すべての数値を与えること",
        },
        "nan division": {
            "en": "it holds NaN or infinity (did a division by zero happen?)",
            "ja": "NaN または無限大が含まれている（0 で割らなかったか）",
        },
        "complex": {
            "en": "it holds a complex number; the answer is real",
            "ja": "複素数が含まれているが、答えは実数である",
        },
        "complex array": {
            "en": "it holds complex numbers; the answer is real",
            "ja": "複素数が含まれているが、答えは実数である",
        },
        "truth values": {
            "en": "it holds truth values (True/False), not numbers",
            "ja": "数値ではなく真偽値 (True/False) が含まれている",
        },
        "string array": {
            "en": "it is an array of strings; type the numbers without quotes",
            "ja": "文字列の配列である。数値は引用符を付けずに入力すること",
        },
        "a dict": {
            "en": "it is a dict; give the numbers themselves, in order",
            "ja": "dict（辞書）である。数値そのものを順に並べて与えること",
        },
        "a set": {
            "en": "it is a set, which has no order; use a list or an array",
            "ja": "set（集合）であり、順序がない。リストか配列を使うこと",
        },
        "a string answer": {
            "en": "it is the string {text}; type the number(s) without quotes, or compute them "
            "in Python (strings are never evaluated)",
            "ja": "文字列 {text} になっている。引用符を付けずに数値を入力するか、Python で計算"
            "すること（文字列は評価しない）",
        },
        "a single number": {"en": "it is a single number", "ja": "1 つの数値である"},
        "uneven": {
            "en": "its rows or components do not line up (a nested list of uneven lengths)",
            "ja": "行や成分の数がそろっていない（長さの異なるリストが入れ子になっている）",
        },
        # rotkin._inputs' refusals, reworded for a student ("it holds ..."): see refusal()
        "refused": {"en": "it {problem}", "ja": "答えを読み取れない（{problem}）"},
        "refused empty": {
            "en": "it holds {value}, an empty place; put a number there",
            "ja": "空欄 ({value}) が含まれている。そこに数値を入れること",
        },
        "refused string": {
            "en": "it holds the string {text}; type the number itself, without quotes "
            "(strings are never evaluated)",
            "ja": "文字列 {text} が含まれている。引用符を付けずに数値そのものを入力すること"
            "（文字列は評価しない）",
        },
        "refused truth value": {
            "en": "it holds the truth value {value}, not a number",
            "ja": "数値ではなく真偽値 {value} が含まれている",
        },
        "refused truth value expr": {
            "en": "it holds a truth value ({value}), not a number",
            "ja": "数値ではなく真偽値 ({value}) が含まれている",
        },
        "refused not number": {
            "en": "it holds {value}, which is not a number",
            "ja": "数値ではないもの ({value}) が含まれている",
        },
        "refused symbols": {
            "en": "it still holds symbols ({names}); substitute numbers first, e.g. "
            "expr.subs(...), or compute it with numpy",
            "ja": "まだ記号 ({names}) が含まれている。先に数値を代入する（expr.subs(...) など）"
            "か、numpy で計算すること",
        },
        "refused complex": {
            "en": "it holds a complex number; it must be real",
            "ja": "複素数が含まれているが、答えは実数である",
        },
        "refused not expression": {
            "en": "it holds {type} {value}, which is not a number or a sympy expression",
            "ja": "数値でも sympy の式でもない {type} 型の値 {value} が含まれている",
        },
        "refused not scalar": {
            "en": "it holds {value}, which is not a scalar expression",
            "ja": "スカラーの式ではない {value} が含まれている",
        },
        "refused not finite": {
            "en": "it holds {value}, which is not finite",
            "ja": "有限でない {value} が含まれている",
        },
        "refused not real": {
            "en": "it holds {value}, which is not real",
            "ja": "実数でない {value} が含まれている",
        },
        # expressions
        "empty entry": {
            "en": "one of its entries is still empty (None or ...)",
            "ja": "成分の 1 つがまだ空欄（None または ...）である",
        },
        "string expression": {
            "en": "it holds the string {text}; build the expression from the sympy symbols "
            "defined in the givens cell, without quotes (strings are never evaluated)",
            "ja": "文字列 {text} が含まれている。引用符を付けず、与えられた量のセルで定義した "
            "sympy の記号から式を組み立てること（文字列は評価しない）",
        },
        "list in entry": {
            "en": "it holds a list or matrix where a single expression belongs",
            "ja": "1 つの式が入るべきところにリストか行列が入っている",
        },
        "relation": {
            "en": "it holds {value}, which is not an expression (an equation?)",
            "ja": "式ではない {value} が含まれている（等式になっていないか）",
        },
        "plain symbol rate": {
            "en": "it holds {derivative}, a rate of the plain symbol {name}, which does not "
            "change with t: use the givens cell's {name} = sp.Function({quoted})(t)",
            "ja": "{derivative} が含まれているが、{name} はただの記号なので t "
            "とともに変化しない。与えられた量のセルの {name} = sp.Function({quoted})(t) "
            "を使うこと",
        },
        "unused derivative": {
            "en": "it holds the derivative {derivative}, which this exercise does not use",
            "ja": "この問題では使わない導関数 {derivative} が含まれている",
        },
        "unused function": {
            "en": "it holds {function}; this exercise's answer uses only {names}",
            "ja": "{function} が含まれているが、この問題の答えに使うのは {names} だけである",
        },
        "derivatives as": {
            "en": " (write derivatives as {f}.diff(t), {f}.diff(t, 2))",
            "ja": "（導関数は {f}.diff(t), {f}.diff(t, 2) と書く）",
        },
        "unused symbol": {
            "en": "it holds the symbol {symbol}, which this exercise's answer does not use: "
            "write it in {names} only{derivatives}",
            "ja": "この問題の答えには使わない記号 {symbol} が含まれている。{names} だけで"
            "書くこと{derivatives}",
        },
        "not real": {"en": "it is not real", "ja": "実数ではない"},
        "uneven entries": {
            "en": "it is a nested list of uneven lengths; give the three components",
            "ja": "長さの異なるリストが入れ子になっている。3 つの成分を与えること",
        },
        "is what components": {
            "en": "it is {what}; give the three components in {containers}",
            "ja": "{what}である。3 つの成分を{containers}で与えること",
        },
        "is shape components": {
            "en": "it is {what} of shape {shape}; give the three components",
            "ja": "{what}（形 {shape}）である。3 つの成分を与えること",
        },
        # term sets
        "unknown key": {
            "en": "it has the key {given}; the situations are {labels}",
            "ja": "キー {given} があるが、状況は {labels} である",
        },
        "missing key": {
            "en": "it has no entry for situation ({label})",
            "ja": "状況 ({label}) の答えがない",
        },
        "entry count": {
            "en": "it has {count} entries, one per situation is {wanted}",
            "ja": "答えが {count} 個ある。状況ごとに 1 つずつ、{wanted} 個必要である",
        },
        "is what situations": {
            "en": "it is {what}; give a list with one entry per situation",
            "ja": "{what}である。状況ごとに 1 つずつ答えを並べたリストを与えること",
        },
        "empty situation": {
            "en": "the entry for ({label}) is still empty (None or ...); [] means none",
            "ja": "({label}) の答えがまだ空欄（None または ...）である。0 になる項がなければ "
            "[] とする",
        },
        "string situation": {
            "en": "the entry for ({label}) is the string {text}; put the names in a list, "
            "one string per name, e.g. {suggested}",
            "ja": "({label}) の答えが文字列 {text} になっている。"
            "名前は 1 つずつ文字列にしてリストに入れること（例：{suggested}）",
        },
        "meant name": {
            "en": "a name for ({label}) is {name}: did you mean {meant}? The names are those "
            "of rotkin.TERM_NAMES",
            "ja": "({label}) の名前が {name} になっている。{meant} のことか。使える名前は "
            "rotkin.TERM_NAMES のものである",
        },
        "is what situation": {
            "en": "the entry for ({label}) is {what}; give a list of names",
            "ja": "({label}) の答えが{what}になっている。名前のリストを与えること",
        },
        "unknown name": {
            "en": "a name for ({label}) must be one of {names}; got {name}",
            "ja": "({label}) の名前 {name} は使えない。使える名前は {names} である",
        },
        "unknown name other": {
            "en": "a name for ({label}) {problem}",
            "ja": "({label}) の名前を読み取れない（{problem}）",
        },
    }
)
