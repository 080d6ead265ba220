"""rotkin.checks in Japanese: after ``rotkin.use_language("ja")`` every verdict, hint and reason
comes from the catalog in Japanese (the ja edition's notebook 06), with the same judgement as
in English; ``use_language("en")`` gives the English words back, unchanged.

Each test leaves the language English, whatever happens in it.
"""

from __future__ import annotations

import re
import string

import numpy as np
import pytest
import sympy as sp

import rotkin
from checks_answers import MISTAKES, each_mistake
from rotkin import _inputs, checks
from rotkin.checks import messages
from test_checks import CASES, RIGHT
from test_checks_reading import malformed_cases

pytestmark = pytest.mark.filterwarnings("ignore:the matrix subclass:PendingDeprecationWarning")

JAPANESE = re.compile(r"[\u3040-\u30ff\u4e00-\u9fff]")  # kana or kanji
#: keys whose Japanese is rightly the same as the English (a symbol, nothing to translate)
SAME_IN_BOTH = {"order vector coriolis", "order vector euler"}


@pytest.fixture(autouse=True)
def english_after():
    """(No checks.reraising() here: a check's own crash is an "error" verdict, which fails
    every assertion on the status below, and the fault test needs it.)"""
    try:
        yield
    finally:
        rotkin.use_language("en")


def test_the_japanese_words_follow_the_edition():
    """The reviewer's terms: レーダ (the note's spelling), the answer is 入力した答え or この答え
    (never あなた), a full-width colon after Japanese text, notebooks 04・05 (not 04-05)."""
    for key in sorted(messages.KEYS):
        ja = rotkin.text.entries()[key]["ja"]
        assert "レーダー" not in ja and "あなた" not in ja, (key, ja)
        assert not re.search(r"[\u3040-\u30ff\u4e00-\u9fff）]:", ja), (key, ja)
        assert not re.search(r"ノートブック \d+-", ja), (key, ja)
    assert messages.HINT_LABELS["ja"] == "ヒント："
    rotkin.use_language("ja")
    assert messages.notebook("04-05") == "ノートブック 04・05"
    rpm = next(m for m in checks.EXERCISES[7]().mistakes if "rpm" in m.hint)
    hint = checks.exercise_7(rpm.value).message  # 6 rpm taken as 6 rad/s
    rotkin.use_language("en")
    assert messages.notebook("04-05") == "notebooks 04-05"
    assert "ヒント：6 rpm の 6 をそのまま rad/s として使っている。" in hint, hint


def fields(text: str) -> set[str]:
    return {name for _, name, _, _ in string.Formatter().parse(text) if name is not None}


def test_every_message_has_both_languages_with_the_same_fields():
    assert len(messages.KEYS) > 150  # the engine's, the reader's and every exercise's
    for key in sorted(messages.KEYS):
        placeholders = {name: f"<{name}>" for name in fields(rotkin.text.entries()[key]["en"])}
        en = messages.say(key, **placeholders)
        rotkin.use_language("ja")
        ja = messages.say(key, **placeholders)  # every field filled: none unknown
        rotkin.use_language("en")
        assert fields(rotkin.text.entries()[key]["ja"]) == set(placeholders), key
        assert fields(en) == fields(ja), key
        if key in SAME_IN_BOTH or key == "sentence gap":
            continue
        assert ja != en and JAPANESE.search(ja), (key, ja)


def first_form(number):
    forms = RIGHT[number]
    return forms[next(iter(forms))]


def one_mistake_each():
    seen = {}
    for number, answer, hint_name in MISTAKES:
        if hint_name != "rounded":
            seen.setdefault(number, (answer, hint_name))
    return seen


@pytest.mark.parametrize("number", list(checks.EXERCISES))
def test_each_exercise_gives_its_verdicts_in_japanese_then_english_again(number):
    right = first_form(number)
    mistakes = one_mistake_each()
    rotkin.use_language("ja")
    result = checks.check(number, right)
    assert result.correct and result.message.startswith(f"演習問題 {number}：正解 ✓"), result
    blank = checks.check(number, None)
    assert blank.message.startswith(f"演習問題 {number}：まだ答えが入力されていない。")
    if number in mistakes:
        answer, hint_name = mistakes[number]
        result = checks.check(number, answer)
        assert result.hint_name == hint_name, result.message
        first, hint = result.message.split("\n", 1)
        verdict = "式は正しい" if hint_name == "not_reduced" else "まだ正解ではない ✗"
        assert first.startswith(f"演習問題 {number}：{verdict}"), first
        assert hint.startswith("ヒント：") and "ノートブック 0" in hint, hint
        assert not re.search(r"\b(the|is|your|Revisit|notebook)\b", result.message), result
    rotkin.use_language("en")
    assert checks.check(number, right).message.startswith(f"Exercise {number}: correct ✓")
    assert checks.check(number, None).message.startswith(f"Exercise {number}: not answered yet.")


@each_mistake(MISTAKES)
def test_every_mistake_is_judged_alike_in_both_languages(number, answer, hint_name):
    english = checks.check(number, answer)
    rotkin.use_language("ja")
    japanese = checks.check(number, answer)
    assert (japanese.status, japanese.hint_name) == (english.status, english.hint_name)
    assert japanese.message != english.message and JAPANESE.search(japanese.message)
    printed = str(japanese)
    # wrapped at WIDTH columns (a wide character takes two), nothing lost or added
    assert all(messages.columns(line) <= checks.WIDTH for line in printed.split("\n")), printed
    assert "".join(printed.split()) == "".join(japanese.message.split())
    hint = printed.split("ヒント：", 1)[1].split("\n")[1:]
    assert all(line.startswith(" " * messages.columns("ヒント：")) for line in hint), printed
    assert not any(line.startswith(("。", "、", "）")) for line in printed.split("\n"))


def test_the_fault_of_the_check_is_said_in_japanese_too(monkeypatch):
    def broken():
        raise ZeroDivisionError("inside the check")

    monkeypatch.setitem(checks.engine._BUILDERS, 7, broken)
    rotkin.use_language("ja")
    result = checks.exercise_7([1.0, 2.0, 3.0])
    assert result.status == "error"
    assert result.message.startswith(
        "演習問題 7：確認の処理そのものが失敗した（ZeroDivisionError）"
    )
    assert "入力した答えの誤りではない" in result.message


@pytest.mark.parametrize("number, answer", list(malformed_cases()))
def test_every_unreadable_answer_is_told_why_in_japanese(number, answer):
    rotkin.use_language("ja")
    result = checks.check(number, answer)
    assert result.status == "malformed"
    assert result.message.startswith(f"演習問題 {number}：この答えはまだ確認できない。")
    assert "この問題で求める答え：" in result.message
    # every refusal met here has its own Japanese words (none left to the catch-all)
    assert "答えを読み取れない" not in result.message, result.message
    assert not re.search(r"\bit (is|holds|has)\b", result.message), result.message


@pytest.mark.parametrize(
    "value", [None, ..., "3", True, sp.Symbol("x") + 1, sp.oo, 1j, sp.I, object(), sp.true]
)
def test_each_refusal_of_inputs_keeps_its_english_and_has_japanese(value):
    """English gives rotkin._inputs' own words back ("it holds ..."); Japanese has its own."""
    readers = [_inputs.real_number]
    if not isinstance(value, str) and value not in (None, ...):
        readers.append(_inputs.symbolic_scalar)  # the reader refuses those itself first
    for read in readers:
        try:
            read("checks", "answer", value)
        except _inputs.BadInput as err:
            problem = err.problem
            held = "holds " + problem[3:] if problem.startswith("is ") else problem
            assert messages.refusal(problem) == f"it {held}"
            rotkin.use_language("ja")
            assert not messages.refusal(problem).startswith("答えを読み取れない"), problem
            rotkin.use_language("en")


def test_an_exercise_is_built_once_per_language():
    english = checks.EXERCISES[7]()
    assert checks.EXERCISES[7]() is english  # cached
    rotkin.use_language("ja")
    japanese = checks.EXERCISES[7]()
    assert japanese is not english and japanese.generic_hint != english.generic_hint
    assert (japanese.expected == english.expected).all()
    assert japanese.practises == "ノートブック 04" and english.practises == "notebook 04"


def test_the_statuses_read_naturally():
    rotkin.use_language("ja")
    assert (
        str(checks.exercise_12(0.01798)) == "演習問題 12：正解 ✓（入力した有効数字 4 桁まで一致）。"
    )
    assert str(checks.exercise_12(0.0180)) == "演習問題 12：正解 ✓（有効数字 3 桁で一致）。"
    assert "相対誤差 1e-06 以内で一致" in checks.exercise_12(float(RIGHT[12]["float"])).message
    assert (
        "無作為に選んだ 6 点で確認"
        in checks.exercise_2(3 - 4 * sp.sin(sp.Symbol("phi") / 2) ** 2).message
    )
    result = checks.exercise_16([[], [], [], [], []])
    assert "5 つの状況のどれもまだ正しくない" in result.message and "0 つ" not in result.message
    assert "(a) では、0 になる項がリストに足りない。" in result.message
    assert "a_B" not in result.message  # the key is not given away
    result = checks.exercise_16([["origin", "centripetal"], [], [], [], []])
    assert "5 つの状況のうち 0 つ" not in result.message
    assert "(a) では ω × (ω × r) は 0 にならない。" in result.message


def test_a_short_answer_that_does_not_agree_is_not_called_close_in_japanese():
    rotkin.use_language("ja")
    result = checks.exercise_17(np.eye(3))
    assert result.hint_name is None and "惜しい" not in result.message, result.message
    assert checks.EXERCISES[17]().generic_hint in result.message
    assert "惜しいが" in checks.exercise_12(0.02).message  # 0.0179804 to 1 figure


def test_a_japanese_verdict_printed_after_the_switch_back_keeps_its_wrapping():
    rotkin.use_language("ja")
    result = checks.exercise_7([0.0, 0.0, 0.0])
    printed = str(result)
    rotkin.use_language("en")
    assert str(result) == printed
    assert all(messages.columns(line) <= checks.WIDTH for line in printed.split("\n"))


@pytest.mark.parametrize("number", list(checks.EXERCISES))
def test_the_unanswered_verdict_keeps_each_sentence_on_one_line(number):
    """The first verdict every student sees: no line ends mid-sentence ("…するこ" / "と。")."""
    rotkin.use_language("ja")
    printed = str(checks.check(number, None)).split("\n")
    assert printed == checks.check(number, None).message.split("\n")
    assert all(line.endswith("。") for line in printed), printed


@pytest.mark.parametrize(
    "number, answer, status, hint_name",
    [pytest.param(*case[1:5], id=case[0]) for case in CASES],
)
def test_each_case_of_the_issue_gets_the_same_verdict_in_japanese(
    number, answer, status, hint_name
):
    rotkin.use_language("ja")
    result = checks.check(number, answer)
    assert (result.status, result.hint_name) == (status, hint_name), result.message
    assert JAPANESE.search(result.message) and "0 つ" not in result.message


def breaks(printed: str, message: str) -> list[tuple[str, str]]:
    """Where ``printed`` breaks a line of ``message``: (the text before, the text after)."""
    lines = printed.split("\n")
    return [(a.rstrip(), b.lstrip()) for a, b in zip(lines, lines[1:], strict=False)]


def is_wide(c: str) -> bool:
    return messages.columns(c) == 2


@each_mistake(MISTAKES)
def test_japanese_lines_break_only_after_a_comma_or_stop_or_at_a_space(number, answer, hint_name):
    """Never inside a word (ノート⏎ブック) or a formula (α ×⏎ r): a break comes after 、 or
    。 (and the closing marks after them), or where a space stood beside Japanese text."""
    rotkin.use_language("ja")
    result = checks.check(number, answer)
    flat = " ".join(result.message.split("\n"))
    for before, after in breaks(str(result), result.message):
        if not before or not after:
            continue
        if before[-1] in "、。）」" or before.endswith("ヒント："):
            continue
        assert before[-8:] + " " + after[:8] in flat, (before, after)  # a space stood there
        assert is_wide(before[-1]) or is_wide(after[0]), (before, after)  # not mid-formula
    printed = str(result).split("\n")
    for word in ("ノートブック", "α × r", "数値", "2 ω × v_rel", "コリオリの加速度"):
        assert flat.count(word) == sum(line.count(word) for line in printed), (word, printed)
