"""rotkin.checks: an answer a check cannot read gets a message that says why and what the
exercise asks for, naming the container it received; a check's own crash is never blamed on
the answer; no verdict gives the expected number away."""

from __future__ import annotations

import re
from decimal import Decimal

import numpy as np
import pytest
import sympy as sp

from checks_answers import MISTAKES, R_1, Cy, Om, a_9, ax_9, ay_9, az_9, np_matrix, phi, t, th
from rotkin import checks

pytestmark = pytest.mark.filterwarnings("ignore:the matrix subclass:PendingDeprecationWarning")


@pytest.fixture(autouse=True)
def raising():
    with checks.reraising():
        yield


# ----------------------------------------------------------------------------- unanswered


@pytest.mark.parametrize("number", list(checks.EXERCISES))
@pytest.mark.parametrize("blank", [None, ...], ids=["None", "Ellipsis"])
def test_a_blank_answer_is_not_answered_yet(number, blank):
    result = checks.check(number, blank)
    assert result.status == "unanswered" and not result.correct and result.hint_name is None
    assert result.message.startswith(f"Exercise {number}: not answered yet.")


# ----------------------------------------------------------------------------- malformed


class Weird:
    pass


COMMON_MALFORMED = {
    "a string": "3.5",
    "a list of strings": ["1", "2", "3"],
    "a dict": {"x": 1},
    "a set": {1.0, 2.0, 3.0},
    "a bool": True,
    "an object": Weird(),
    "a function": len,
    "nested wrong shapes": [[1, 2], [3]],
    "a list holding None": [1, None, 3],
    "an empty array": np.array([]),
}
NUMERIC_MALFORMED = {
    "NaN": float("nan"),
    "inf": float("inf"),
    "sympy with symbols": sp.Symbol("x") + 1,
    "sympy infinity": sp.oo,
    "complex": 1 + 2j,
    "sympy imaginary": sp.I,
    "a relation": sp.Eq(sp.Symbol("x"), 1),
}
WRONG_SHAPE = {
    "number": [1.0, 2.0, 3.0],
    "vector": [1.0, 2.0],
    "matrix": [1.0, 2.0, 3.0],
    "expression": [phi, phi],
    "expression vector": [1, 2],
    "term sets": [[], []],
}
SYMBOLIC_MALFORMED = {
    "sympy nan": sp.nan,
    "an unknown symbol": sp.Symbol("x"),
    "a relation": sp.Eq(sp.Symbol("phi"), 1),
    "a matrix": sp.eye(3),
    "a numpy bool": np.bool_(True),
}


CHOICES_MALFORMED = {
    "an unknown name": [["coriolis_term"], [], [], [], []],
    "a bare string": ["origin", [], [], [], []],
    "a number inside": [[1], [], [], [], []],
    "None inside": [None, [], [], [], []],
    "an unknown key": {"f": []},
    "a missing key": {"a": [], "b": []},
}


def malformed_cases():
    for number, build in checks.EXERCISES.items():
        kind = build().kind
        cases = dict(COMMON_MALFORMED)
        cases["the wrong length"] = WRONG_SHAPE[kind]
        if kind == "term sets":
            cases.update(CHOICES_MALFORMED)
        elif kind.startswith("expression"):
            cases.update(SYMBOLIC_MALFORMED)
            if kind == "expression vector":
                cases.update({f"{k} inside": [v, 0, 0] for k, v in SYMBOLIC_MALFORMED.items()})
                cases["a matrix"] = sp.eye(3)
        else:
            cases.update(NUMERIC_MALFORMED)
            if kind != "number":
                cases.update({f"{k} inside": [v] * 3 for k, v in NUMERIC_MALFORMED.items()})
        for what, value in cases.items():
            yield pytest.param(number, value, id=f"ex{number}-{what}")


@pytest.mark.parametrize("number, answer", list(malformed_cases()))
def test_a_malformed_answer_gets_a_friendly_message(number, answer):
    result = checks.check(number, answer)
    assert result.status == "malformed", result.message
    assert not result.correct and result.hint_name is None
    assert result.message.startswith(f"Exercise {number}: cannot check this answer yet: ")
    assert "This exercise asks for " in result.message
    assert "Traceback" not in result.message


def test_malformed_messages_say_what_is_wrong():
    assert "strings are never evaluated" in checks.exercise_7("1, 2, 3").message
    assert "it is a list of 2 components" in checks.exercise_7([1, 2]).message
    assert "it is a tuple of 4 components" in checks.exercise_7((1, 2, 3, 4)).message
    assert "NaN or infinity" in checks.exercise_4(float("nan")).message
    assert "symbols (x)" in checks.exercise_12(sp.Symbol("x")).message
    assert "do not line up" in checks.exercise_1([[1, 2, 3], [4, 5], [6]]).message
    assert "it is a list of shape 2x3" in checks.exercise_11([[1, 2, 3], [4, 5, 6]]).message
    assert "in phi" in checks.exercise_2(sp.Symbol("x")).message
    assert "theta.diff(t)" in checks.exercise_9([sp.Symbol("theta_ddot"), 0, 0]).message
    constant_Omega = [e.subs(Om, sp.Symbol("Omega")).doit() for e in a_9]
    assert checks.exercise_9(constant_Omega).hint_name == "forgot_euler"
    # an axis-dependent trace names the C's it still holds, and only those
    message = checks.exercise_2(3 * sp.cos(phi) + Cy**2 * (1 - sp.cos(phi))).message
    assert "still holds C_y after" in message
    plain_theta = [e.subs(th, sp.Symbol("theta")) for e in a_9]  # unevaluated rates of it
    message = checks.exercise_9(plain_theta).message
    assert "plain symbol theta" in message and 'sp.Function("theta")(t)' not in message
    assert "sp.Function('theta')(t)" in message
    # a third derivative is read (it is wrong, not unreadable)
    result = checks.exercise_9([ax_9 + th.diff(t, 3), ay_9, az_9])
    assert result.status == "incorrect" and "the x component does not yet" in result.message
    # a shape message says what the answer is, and then once what the exercise asks for
    message = checks.exercise_1(np.eye(2)).message
    assert "it is a numpy array of shape 2x2." in message and message.count("asks for") == 1


def test_exact_sympy_numbers_count_as_numbers():
    assert checks.exercise_4(sp.acos(1 - sp.Rational(1, 10**6)) / (5 * sp.pi / 180)).correct
    assert checks.exercise_1(sp.Matrix(R_1.astype(int).tolist())).correct


def test_check_refuses_an_unknown_exercise_number():
    with pytest.raises(ValueError, match="check: number must be one of 1 to 17"):
        checks.check(18, 1.0)
    with pytest.raises(TypeError, match="check: number must be an exercise number"):
        checks.check("7", 1.0)


def test_a_printed_verdict_is_wrapped_at_word_boundaries():
    """A notebook's output area breaks long lines mid-word; the printed verdict does not."""
    for number, answer, _ in MISTAKES + [(5, "24 rpm", None), (9, [sp.Symbol("x"), 0, 0], None)]:
        result = checks.check(number, answer)
        printed = str(result)
        assert all(len(line) <= checks.WIDTH for line in printed.split("\n")), printed
        assert printed.split() == result.message.split()  # the same words, only re-wrapped
        if "Hint: " in printed:  # the hint's own lines are indented under its first word
            continuation = printed.split("Hint: ", 1)[1].split("\n")[1:]
            assert all(line.startswith(" " * len("Hint: ")) for line in continuation), printed


def test_check_result_is_its_verdict():
    result = checks.CheckResult(1, "incorrect", "Exercise 1: not yet", "order")
    assert repr(result) == str(result) == "Exercise 1: not yet"
    assert not result.correct and checks.CheckResult(1, "correct", "ok").correct
    with pytest.raises(ValueError, match="status must be one of"):
        checks.CheckResult(1, "maybe", "?")


@pytest.mark.parametrize(
    "answer, received",
    [
        (range(3), "it is a range"),
        (iter([1, 2, 3]), "it is a list_iterator"),
        ({"x": 1}, "it is a dict"),
        ({1.0, 2.0, 3.0}, "it is a set"),
        (np.array(["1", "2", "3"]), "array of strings"),
        (np.zeros((4, 4)), "it is a numpy array of shape 4x4"),
        (np_matrix([[1, 2], [3, 4]]), "it is an np.matrix of shape 2x2"),
        (sp.Array([[1, 2], [3, 4]]), "it is a sympy Array of shape 2x2"),
        (sp.Matrix([[1, 2], [3, 4]]), "it is a sympy Matrix of shape 2x2"),
        ((1.0, 2.0), "it is a tuple of 2 components"),
    ],
)
def test_a_refused_container_is_named(answer, received):
    result = checks.exercise_7(answer)
    assert result.status == "malformed" and received in result.message, result.message


def test_a_symbolic_exercise_names_what_it_received_too():
    assert "it is a int" not in checks.exercise_3(3).message
    assert "it is an int; give the three components" in checks.exercise_3(3).message
    assert "it is a sympy Array of 2 components" in checks.exercise_9(sp.Array([1, 2])).message
    assert "it is a sympy Matrix of shape 3x3" in checks.exercise_9(sp.eye(3)).message


def test_a_sympy_array_in_a_numeric_exercise_is_read_not_misnamed():
    result = checks.exercise_7(sp.Array([1, 2, 3]))
    assert result.status == "incorrect" and "which is not a number" not in result.message


def test_decimal_keeps_its_trailing_zeros():
    assert "to the 3 figures you gave" in checks.exercise_12(Decimal("0.0180")).message
    # the float 0.018 has lost the zero, but it is 0.0179804 rounded to 3 figures
    assert str(checks.exercise_12(0.0180)) == "Exercise 12: correct ✓, to 3 figures."


def test_a_fault_of_the_check_is_never_blamed_on_the_answer(monkeypatch):
    """A crash inside the check says so; with checks.reraising() (the tests) it re-raises."""

    def broken():
        raise ZeroDivisionError("inside the check")

    monkeypatch.setitem(checks.engine._BUILDERS, 7, broken)
    with pytest.raises(ZeroDivisionError):
        checks.exercise_7([1.0, 2.0, 3.0])
    monkeypatch.setattr(checks.engine, "_RAISING", False)
    result = checks.exercise_7([1.0, 2.0, 3.0])
    assert result.status == "error" and not result.correct
    assert "fault of the check, not of your answer" in result.message
    assert "ZeroDivisionError" in result.message and "reading it failed" not in result.message


# ----------------------------------------------------------------------------- no give-away


def expected_numbers(number):
    ex = checks.EXERCISES[number]()
    if ex.symbolic or ex.kind == "term sets":
        return []
    values = np.ravel(ex.expected)
    return [v for v in values if abs(v) > 1e-9 and abs(v - round(v)) > 1e-9]


@pytest.mark.parametrize("number", list(checks.EXERCISES))
def test_no_verdict_gives_the_expected_number_away(number):
    answers = [None, "x", [1.0, 2.0]] + [a for n, a, _ in MISTAKES if n == number]
    for answer in answers:
        message = checks.check(number, answer).message
        for value in expected_numbers(number):
            for text in {f"{value:.3g}", f"{value:.2f}", f"{abs(value):.3g}"}:
                if re.search(r"\d", text) and len(text.strip("-0.")) >= 2:
                    assert text not in message, (answer, text)
