"""rotkin.checks: each exercise check accepts the right answer in every form a student would
type it (rounded to 3 figures or more included), names each listed mistake (rounded too), and
refuses an answer off by 3 %.

The right and the mistaken answers are typed from the statements by hand, in
tests/checks_answers.py. tests/test_checks_reading.py has the answers a check cannot read;
tests/test_checks_notebooks.py the two notebooks.
"""

from __future__ import annotations

import ast
import math
import re
from decimal import ROUND_DOWN, ROUND_HALF_EVEN, ROUND_HALF_UP, Decimal
from fractions import Fraction

import mpmath
import numpy as np
import pytest
import sympy as sp

import rotkin
from checks_answers import (
    MISTAKES,
    R_1,
    R_17,
    VANISH_16,
    Om,
    Omd,
    a_7,
    a_9,
    a_11,
    a_13,
    a_15,
    alpha_6,
    alpha_14,
    ax_9,
    ay_9,
    az_9,
    cor_8,
    cos,
    d_12,
    deg,
    dt_4,
    each_mistake,
    np_matrix,
    omega_5,
    omega_rel_5,
    phi,
    rho,
    rodrigues,
    sin,
    th,
    th1,
    th2,
    tip,
    v_10,
    w_4,
    wx,
    wy,
)
from rotkin import checks, rotation_matrix


@pytest.fixture(autouse=True)
def raising():
    """A check's own crash fails the test instead of becoming an "error" verdict."""
    with checks.reraising():
        yield


def vector_forms(v):
    """The containers a student would put a 3-vector in."""
    v = [float(x) for x in v]
    return {
        "list": v,
        "tuple": tuple(v),
        "array": np.array(v),
        "matrix": np_matrix(v),
        "column array": np.array(v)[:, None],
        "sympy column": sp.Matrix(v),
        "sympy row": sp.Matrix([v]),
        "sympy Array": sp.Array(v),
        "column list": [[x] for x in v],
        "Decimal": [Decimal(repr(x)) for x in v],
        "Fraction": [Fraction(x) for x in v],
        "mpf": [mpmath.mpf(x) for x in v],
        "sympy Float": [sp.Float(x) for x in v],
        "float32 array": np.array(v, dtype=np.float32) * 1.0,
    }


def number_forms(x):
    x = float(x)
    return {
        "float": x,
        "numpy": np.float64(x),
        "Decimal": Decimal(repr(x)),
        "Fraction": Fraction(x),
        "mpf": mpmath.mpf(x),
        "sympy Float": sp.Float(x),
        "a list of one": [x],
        "0-d array": np.array(x),
        "1x1 Matrix": sp.Matrix([x]),
    }


def matrix_forms(R):
    R = np.asarray(R, dtype=float)
    return {
        "array": R,
        "rows": R.tolist(),
        "int array": R.astype(int) if np.all(R == np.round(R)) else R,
        "np.matrix": np_matrix(R),
        "sympy Matrix": sp.Matrix(R.tolist()),
        "sympy Array": sp.Array(R.tolist()),
        "Fractions": [[Fraction(x) for x in row] for row in R],
    }


RIGHT = {
    1: {
        **matrix_forms(R_1),
        "exact": rotation_matrix(sp.Matrix([1, 1, 1]) / sp.sqrt(3), 2 * sp.pi / 3),
        "Rodrigues": rodrigues(np.ones(3) / math.sqrt(3), 120 * deg),
    },
    2: {
        "1 + 2 cos": 1 + 2 * sp.cos(phi),
        "half angle": 3 - 4 * sp.sin(phi / 2) ** 2,
        "real phi": 1 + 2 * sp.cos(sp.Symbol("phi", real=True)),
    },
    3: {
        "list": [wy, -wx, 0],
        "column": sp.Matrix([wy, -wx, 0]),
        "row": sp.Matrix([[wy, -wx, 0]]),
        "Array": sp.Array([wy, -wx, 0]),
        "column list": sp.Matrix([wy, -wx, 0]).tolist(),
        "object array": np.array([wy, -wx, 0], dtype=object),
    },
    4: {**number_forms(dt_4), "estimate": math.sqrt(2e-6) / w_4, "float32": np.float32(dt_4)},
    5: vector_forms(omega_5),
    6: vector_forms(alpha_6),
    7: vector_forms(a_7),
    8: vector_forms(cor_8),
    9: {
        "list": a_9,
        "column": sp.Matrix(a_9),
        "Array": sp.Array(a_9),
        "column list": sp.Matrix(a_9).tolist(),
        "a float 2.0": [ax_9, 2.0 * Om * rho * th1 * cos + Omd * rho * sin, az_9],
        "rewritten": [
            sp.expand(ax_9),
            ay_9,
            rho * sp.sqrt(th2**2 + th1**4) * sp.sin(th + sp.atan2(th1**2, th2)),
        ],
    },
    10: vector_forms(v_10),
    11: vector_forms(a_11),
    12: {**number_forms(d_12), "exact sympy": sp.Float(d_12, 30)},
    13: vector_forms(a_13),
    14: vector_forms(alpha_14),
    15: vector_forms(a_15),
    16: {
        "lists": [VANISH_16[k] for k in "abcde"],
        "sets": [set(VANISH_16[k]) for k in "abcde"],
        "dict": {k: tuple(reversed(v)) for k, v in VANISH_16.items()},
    },
    17: {
        **matrix_forms(R_17),
        "composed": rotation_matrix([0, 0, 1], math.pi / 2)
        @ rotation_matrix([1, 0, 0], math.pi / 2),
    },
}
RIGHT[4]["exact sympy"] = sp.acos(1 - sp.Rational(1, 10**6)) / (5 * sp.pi / 180)
RIGHT[1]["exact sympy Matrix"] = sp.Matrix(R_1.astype(int).tolist())


@pytest.mark.parametrize(
    "number, answer",
    [
        pytest.param(n, a, id=f"ex{n}-{form}")
        for n, forms in RIGHT.items()
        for form, a in forms.items()
    ],
)
def test_each_check_accepts_the_right_answer_in_every_form(number, answer):
    result = checks.check(number, answer)
    assert result.status == "correct", result.message
    assert result.correct and result.hint_name is None
    assert "correct ✓" in repr(result) and str(result) == repr(result)


def test_every_exercise_has_its_right_answers_here():
    assert sorted(RIGHT) == list(checks.EXERCISES)


# ----------------------------------------------------------------------------- rounding
# The rule: each component on its own typed figures k >= 3, correct when it is the answer
# rounded to k figures or cut off to k figures (worked out here with Decimal, not with the
# package's code); a tiny component at the largest one's place.

NUMERIC = {n: forms[next(iter(forms))] for n, forms in RIGHT.items() if n not in (2, 3, 9, 16)}


def rounded(value, figures):
    """``value`` rounded to ``figures`` significant figures counted on its largest entry."""
    value = np.asarray(value, dtype=float)
    largest = np.max(np.abs(value))
    decimals = figures - 1 - math.floor(math.log10(largest))
    return np.round(value, decimals).tolist()


def to_figures(x, figures, how=ROUND_HALF_UP):
    """``x`` rounded (or cut off: ROUND_DOWN) to ``figures`` significant figures, as the
    Decimal a student would type; 0 stays 0."""
    x = Decimal(repr(float(x)))
    if x == 0:
        return x
    return x.quantize(Decimal(1).scaleb(x.adjusted() - figures + 1), rounding=how)


def tiny(values):
    """Which components are tiny: below 1e-3 of the largest (judged at its place)."""
    values = np.abs(np.asarray(values, dtype=float).ravel())
    return values < 1e-3 * values.max()


def each_component(value, figures, how=ROUND_HALF_UP):
    """Each component of ``value`` to its own number of figures (``figures[i]``), as floats,
    in the answer's shape; tiny components to 0."""
    value = np.asarray(value, dtype=float)
    flat = [
        0.0 if small else float(to_figures(x, k, how))
        for x, k, small in zip(value.ravel(), figures, tiny(value), strict=True)
    ]
    return np.array(flat).reshape(value.shape).tolist()


MIXES = [(3, 4, 5), (5, 3, 4), (4, 5, 3)]


@pytest.mark.parametrize("how", [ROUND_HALF_UP, ROUND_DOWN], ids=["rounded", "cut off"])
@pytest.mark.parametrize("mix", MIXES, ids=["345", "534", "453"])
@pytest.mark.parametrize("number", list(NUMERIC))
def test_each_component_rounded_or_cut_off_to_its_own_figures_is_correct(number, mix, how):
    value = NUMERIC[number]
    size = np.asarray(value, dtype=float).size
    answer = each_component(value, [mix[i % 3] for i in range(size)], how)
    result = checks.check(number, answer)
    assert result.status == "correct" and result.hint_name is None, (answer, result.message)


@pytest.mark.parametrize("figures", [3, 4, 5])
@pytest.mark.parametrize("number", list(NUMERIC))
def test_the_right_answer_to_3_figures_or_more_never_gets_a_named_mistakes_hint(number, figures):
    value = NUMERIC[number]
    size = np.asarray(value, dtype=float).size
    for how in (ROUND_HALF_UP, ROUND_DOWN):
        result = checks.check(number, each_component(value, [figures] * size, how))
        assert result.correct and result.hint_name is None, result.message


def one_unit_off(x, figures):
    """``x`` to ``figures`` figures moved by one unit of its last figure, to a value that is
    neither its rounding nor its cut-off."""
    up, down = to_figures(x, figures), to_figures(x, figures, ROUND_DOWN)
    unit = Decimal(1).scaleb(up.adjusted() - figures + 1)
    moved = up + unit if up == down else up - 2 * unit if up - unit == down else up - unit
    assert moved not in (up, down, to_figures(x, figures, ROUND_HALF_EVEN))
    return float(moved)


OFF_BY_ONE = [
    (n, i, figures)
    for n in NUMERIC
    for i in np.flatnonzero(~tiny(NUMERIC[n]))
    for figures in (3, 4)
    # the right answer's exact components (an int 3, a 1 of a rotation matrix) are not typed
    if np.asarray(NUMERIC[n], dtype=float).ravel()[i]
    != float(to_figures(np.asarray(NUMERIC[n], dtype=float).ravel()[i], 2))
]


@pytest.mark.parametrize(
    "number, index, figures", OFF_BY_ONE, ids=[f"ex{n}-{i}-{f}" for n, i, f in OFF_BY_ONE]
)
def test_a_component_one_unit_off_in_its_last_figure_is_not_yet_right(number, index, figures):
    value = np.asarray(NUMERIC[number], dtype=float)
    answer = np.array(each_component(value, [figures] * value.size)).ravel()
    answer[index] = one_unit_off(value.ravel()[index], figures)
    result = checks.check(number, answer.reshape(value.shape).tolist())
    assert result.status == "incorrect", result.message
    if result.hint_name == "solar_day":  # 0.27 % off: one unit of the 3rd figure, or less
        assert number in (8, 12) and figures == 3
        return
    assert result.hint_name == "rounded", result.message  # close: a few units off
    if value.ndim == 1:  # the one component that misses is named
        assert f"the {'xyz'[index]} component is a few units off" in result.message


def test_the_verdict_says_how_many_figures_agree():
    assert str(checks.exercise_12(0.01798)) == "Exercise 12: correct ✓, to the 4 figures you gave."
    assert "to the 6 figures you gave" in checks.exercise_12(0.0179804).message
    assert "to the 3 figures you gave" in checks.exercise_4(Decimal("0.0162")).message
    assert "relative tolerance of 1e-06" in checks.exercise_12(d_12).message  # computed
    assert "to the 5 to 6 figures you gave" in checks.exercise_7([-0.98696, 1.63296, 0]).message
    assert "to the 5 figures you gave" in checks.exercise_4(0.016206).message
    # a computed matrix whose large entries happen to be 1.0 is still computed, not "1 figure"
    turned = rotation_matrix([1, 0, 0], math.pi / 2) @ rotation_matrix([0, 0, 1], math.pi / 2)
    assert "relative tolerance of 1e-06" in checks.exercise_17(turned).message


@pytest.mark.parametrize("number", list(NUMERIC))
@pytest.mark.parametrize("figures", [None, 4])
def test_an_answer_off_by_3_percent_is_not_correct(number, figures):
    off = np.asarray(NUMERIC[number], dtype=float) * 1.03 + (number in (1, 17)) * 0.03
    answer = off.tolist() if figures is None else rounded(off, figures)
    assert checks.check(number, answer).status == "incorrect"


def test_fewer_than_3_figures_get_the_rounded_hint():
    for answer in (0.017, 0.02, [0.017]):
        result = checks.exercise_12(answer)
        assert result.hint_name == "rounded" and "at least 3 significant figures" in result.message
    result = checks.exercise_11(np.round(a_11, 1))
    assert result.hint_name == "rounded" and "only 2 figures" in result.message
    # exact, however short: 0.5 typed for 0.5 is right
    assert checks.exercise_14([3, 2 * math.pi, 0.2]).correct


# "close, but you gave only 1 figure" only for an answer that agrees to the figures it has:
# one unit of a 1-figure answer is coarse (np.eye(3) is within 1 of every rotation matrix)


@pytest.mark.parametrize(
    "answer", [np.eye(3), rotation_matrix([1, 0, 0], math.pi / 2).round(12)], ids=["eye", "x turn"]
)
def test_a_short_answer_that_does_not_agree_is_not_called_close(answer):
    result = checks.exercise_17(answer)
    assert result.status == "incorrect" and result.hint_name is None, result.message
    assert "close" not in result.message and "at least 3 significant" not in result.message
    assert checks.EXERCISES[17]().generic_hint in result.message


@pytest.mark.parametrize("number", list(NUMERIC))
def test_a_short_answer_is_close_only_if_it_agrees_to_its_figures(number):
    expected = np.asarray(NUMERIC[number], dtype=float)
    for figures in (1, 2):  # each component rounded short: right (if exact) or "too few"
        result = checks.check(number, each_component(expected, [figures] * expected.size))
        assert result.correct or (
            result.hint_name == "rounded" and "at least 3 significant figures" in result.message
        ), result.message
    far = checks.check(number, each_component(expected * 3, [1] * expected.size))
    assert far.status == "incorrect" and far.hint_name != "rounded", far.message
    assert "close" not in far.message


def test_a_short_answer_that_agrees_with_a_mistake_gets_its_hint():
    # -0.0179804 (the latitude taken in degrees) to 1 figure: not the right answer's rounding
    result = checks.exercise_12(-0.02)
    assert result.hint_name == "degrees" and "compared to the 1 figure you gave" in result.message
    # but near the right answer, a short answer cannot tell it from a mistake: more figures
    result = checks.exercise_12(0.017)
    assert result.hint_name == "rounded" and "only 2 figures" in result.message


# ----------------------------------------------------------------------------- lost zeros
# A float keeps no trailing zero: 0.0180 typed is 0.018, [1.50, 3.00] is [1.5, 3.0]. When
# what is left is a target correctly rounded to 3 figures or more, the zeros were the
# float's loss, not the student's: counted back, never blamed.


def test_a_number_whose_trailing_zero_the_float_lost_is_correct():
    result = checks.exercise_12(0.0180)  # 0.0179804 rounded to 3 figures
    assert result.correct and str(result) == "Exercise 12: correct ✓, to 3 figures."
    for form in (np.float64(0.018), [0.018], sp.Float(0.018)):
        assert checks.exercise_12(form).message == result.message
    # a real 2-figure answer (cut off, not the 3-figure rounding) keeps the rounded hint
    result = checks.exercise_12(0.017)
    assert result.hint_name == "rounded" and "only 2 figures" in result.message
    # 3 % off is still wrong, zeros or not
    assert checks.exercise_12(0.0185).status == "incorrect"
    assert checks.exercise_12(0.0190).status == "incorrect"  # 2 figures, 6 % off


def test_a_mistake_whose_trailing_zero_the_float_lost_is_still_named():
    result = checks.exercise_12(-0.0180)  # the sign slip, rounded to 3 figures
    assert result.hint_name == "sign", result.message
    assert "not yet ✗ (compared to 3 figures)" in result.message


def lossy(expected, mistakes=()):
    """A vector exercise whose right answer and mistakes round to trailing zeros."""
    targets = tuple(
        checks.engine.Target(name, np.array(v, dtype=float), f"hint {name}") for name, v in mistakes
    )
    return checks.engine.Exercise(
        99, "vector", np.array(expected, dtype=float), targets, "general", "notebook 00"
    )


def judge(ex, answer):
    return checks.engine._judge(ex, checks.reading.read(ex, answer))


def test_a_vector_whose_components_lost_their_zeros_is_correct():
    ex = lossy([1.50002, -0.200049, 3.00061], [("sign", [-1.50002, 0.200049, -3.00061])])
    result = judge(ex, [1.5, -0.2, 3.0])  # typed [1.50, -0.200, 3.00]: 2 figures as floats
    assert result.correct and result.message == "Exercise 99: correct ✓, to 3 figures."
    assert judge(ex, np.array([1.5, -0.2, 3.0])).correct
    mistake = judge(ex, [-1.5, 0.2, -3.0])
    assert mistake.hint_name == "sign" and "compared to 3 figures" in mistake.message
    # four figures kept by the zeros, [1.500, -0.2000, 3.000], are also three: [1.50, ...]
    four = lossy([1.50021, -0.200004, 3.00041])
    assert judge(four, [1.5, -0.2, 3.0]).message == "Exercise 99: correct ✓, to 3 figures."
    # 1.6 is not 1.50002 rounded (nor cut off): not "close", just not yet right
    result = judge(ex, [1.6, -0.2, 3.0])
    assert result.hint_name is None and "close" not in result.message
    assert "the x component does not yet." in result.message
    # a real 2-figure rounding (no zero lost): the rounded hint
    result = judge(lossy([1.5402, -0.2049, 3.0061]), [1.5, -0.2, 3.0])
    assert result.hint_name == "rounded" and "only 1 figure:" in result.message
    assert judge(ex, [1.545, -0.206, 3.09]).status == "incorrect"  # 3 % off


@pytest.mark.parametrize(
    "answer, parts",
    [
        (d_12 * (1 + 5e-3), 100),
        (d_12 * (1 + 3e-4), 10000),
        (d_12 * (1 + 2e-6), 100000),  # never "1 part in 10^6": it missed 1e-6
    ],
)
def test_a_close_answer_is_told_how_closely_it_agrees(answer, parts):
    result = checks.exercise_12(answer)
    assert result.hint_name == "rounded", result.message
    assert f"agrees to about 1 part in {parts}, but not to 1e-06" in result.message


def test_a_close_typed_answer_is_told_it_misses_its_own_figures():
    result = checks.exercise_12(0.01796)  # 4 figures, 2 units off
    assert result.hint_name == "rounded", result.message
    assert "rounded or cut off to the figures you gave (4 figures)" in result.message


@each_mistake(MISTAKES)
def test_each_listed_mistake_gets_its_named_hint(number, answer, hint_name):
    result = checks.check(number, answer)
    assert result.status == "incorrect", result.message
    assert not result.correct
    assert result.hint_name == hint_name, result.message
    assert "Hint:" in result.message
    first = result.message.split("\n")[0]
    if hint_name == "not_reduced":  # true, but not finished
        assert "true, now use |ê| = 1" in first
    else:
        assert "not yet ✗" in first


NUMERIC_MISTAKES = [
    (n, a, h)
    for n, a, h in MISTAKES
    if n in NUMERIC and h != "rounded" and np.max(np.abs(np.asarray(a, dtype=float))) > 0
]


@each_mistake(NUMERIC_MISTAKES)
def test_a_mistake_is_still_recognised_when_rounded_to_4_figures(number, answer, hint_name):
    result = checks.check(number, rounded(answer, 4))
    assert result.hint_name == hint_name, result.message


def test_of_the_mistakes_an_answer_matches_the_nearest_wins():
    """[2.00, 1.00, 1.00] is both mistakes rounded to 3 figures; the nearer is named."""
    ex = lossy([1, 2, 3], [("far", [2.0046, 1, 1]), ("near", [2.0004, 1, 1])])
    assert judge(ex, [2.0, 1.0, 1.0]).hint_name == "near"
    # typed between the right answer and a mistake, matching neither: no mistake named
    slip = tip(omega_5, [0, 0, 0])
    between = [round(0.45 * a + 0.55 * m, 2) for a, m in zip(a_13, slip, strict=True)]
    assert checks.exercise_13(between).hint_name in (None, "rounded")


@pytest.mark.parametrize("label", list(VANISH_16))
@pytest.mark.parametrize("term", rotkin.TERM_NAMES)
def test_each_wrong_choice_of_exercise_16_gets_a_hint_that_gives_nothing_away(label, term):
    answer = {k: set(v) for k, v in VANISH_16.items()}
    answer[label] ^= {term}
    result = checks.exercise_16(answer)
    assert result.status == "incorrect", result.message
    assert "4 of the 5 situations right" in result.message
    assert "Revisit notebooks 04-05." in result.message
    hint = result.message.split("Hint: ")[1]
    assert f"In ({label})" in hint and not re.search(rf"\((?!{label}\))[a-e]\)", hint)
    if term in VANISH_16[label]:  # a missing term that vanishes: never named
        assert result.hint_name == f"{label}:missing", result.message
        assert checks.concepts.TERM_TEXT[term] not in hint, hint
    else:  # a term listed as vanishing that does not: named, with why
        assert result.hint_name == f"{label}:{term}", result.message
        assert "does not vanish" in hint


def test_an_empty_answer_to_exercise_16_is_not_told_the_key():
    result = checks.exercise_16([[], [], [], [], []])
    assert result.hint_name == "a:missing", result.message
    assert "none of the 5 situations right yet" in result.message
    hint = result.message.split("Hint: ")[1]
    assert "(b)" not in hint and "vanishes:" not in hint
    assert not any(text in hint for text in checks.concepts.TERM_TEXT.values()), hint


def test_every_mistake_the_package_knows_is_exercised_here():
    """Each mistaken answer the package computes, not just each hint name, is met above."""
    heard = {}
    for number, answer, _ in MISTAKES:
        heard.setdefault(number, []).append(checks.check(number, answer).message)
    for number, build in checks.EXERCISES.items():
        for mistake in build().mistakes:
            assert any(mistake.hint in m for m in heard[number]), (number, mistake.hint_name)


def test_mistakes_are_told_apart_from_the_answer_and_each_other():
    """Otherwise a right answer could draw a hint, or a hint name the wrong mistake: 1e-4 of
    the answer's size apart at least. (Some are close: the solar day is 0.27 % off the
    sidereal one; an answer typed between two targets goes to the nearer.)"""
    for number, build in checks.EXERCISES.items():
        ex = build()
        if ex.symbolic:
            for m in ex.mistakes:
                assert not checks.engine.equal_symbolic(ex, m.value, ex.expected), number
            continue
        if not ex.mistakes:
            continue
        scale = np.linalg.norm(ex.expected)
        values = [ex.expected] + [m.value for m in ex.mistakes]
        for i, a in enumerate(values):
            for b in values[i + 1 :]:
                assert np.linalg.norm(np.subtract(a, b)) > 1e-4 * scale, (number, i)


def test_an_unknown_wrong_answer_gets_the_general_hint_and_what_already_agrees():
    result = checks.exercise_7([-0.5, 1.0, 0.0])
    assert result.status == "incorrect" and result.hint_name is None
    assert "notebook 04" in result.message and "z component already agrees" in result.message
    result = checks.exercise_9([ax_9, 3 * Om * rho * th1 * cos, az_9])
    assert result.hint_name is None and "the y component does not yet" in result.message
    assert "None of the columns" in checks.exercise_1(np.eye(3) * 2).message


# the notebook each exercise practises, as 06's table lists it
PRACTISED_IN = {1: "01", 2: "01", 3: "02", 4: "02", 5: "03", 6: "03"}
PRACTISED_IN |= {7: "04", 8: "04", 9: "04", 10: "05", 11: "05", 12: "04-05"}
PRACTISED_IN |= {13: "03", 14: "03", 15: "05", 16: "04-05", 17: "01"}


def test_every_hint_about_the_working_names_the_notebook_to_revisit():
    """06 says "the hint names the notebook to revisit": so does each, but the typing one."""
    for number, answer, hint_name in MISTAKES:
        hint = checks.check(number, answer).message.split("Hint: ", 1)[1]
        if hint_name == "rounded":
            assert "notebook" not in hint, hint
        else:
            assert f"notebook {PRACTISED_IN[number]}" in hint or (
                f"notebooks {PRACTISED_IN[number]}" in hint
            ), (number, hint)
    assert "Revisit notebook 01." in checks.exercise_2(3).message  # a constant


def test_a_chained_mistake_names_the_earlier_exercise():
    for answer, step in ((tip(omega_rel_5, alpha_6), 5), (tip(omega_5, [0, 0, 0]), 6)):
        assert f"Revisit exercise {step} (notebook 03)" in checks.exercise_13(answer).message


def test_a_wrong_expression_that_is_no_named_mistake_is_not_yet_not_the_checkers_fault():
    """A single expression has no components to compare one by one (a reviewer found the
    check failing with TypeError on it, and blaming itself)."""
    for answer in (5 * sp.cos(phi) + phi, sp.sin(phi), phi**2):
        result = checks.exercise_2(answer)
        assert result.status == "incorrect", (answer, result.message)


def test_a_symbolic_verdict_says_how_it_was_compared():
    exact = checks.exercise_2(1 + 2 * sp.cos(phi)).message
    assert "exactly: the difference from the expected answer expands to 0" in exact
    sampled = checks.exercise_2(3 - 4 * sp.sin(phi / 2) ** 2).message
    assert "checked at 6 random points" in sampled


# ----------------------------------------------------------------------------- issue 21's cases
# Each typed answer of the issue, with the verdict it must get: its status and the named
# mistake (the hint key); ``said`` and ``unsaid`` pin what the verdict must (not) say.


def near_zero_trace():
    """The trace with a float 1e-12 left in: right, but not "0 at each random point"."""
    return 1 + 2 * sp.cos(phi) + sp.Float(1e-12)


CASES = [
    # (id, exercise, answer, status, hint key, said, unsaid)
    ("rounded each to 3", 7, [-0.987, 1.63, 0], "correct", None, ["3 figures"], ["4 figures"]),
    ("cut off each", 7, [-0.986, 1.632, 0], "correct", None, ["3 to 4 figures"], []),
    ("5 never typed", 5, [-0.6505, 0, 2.51], "correct", None, ["3 to 4"], ["5 figures"]),
    ("numpy's 1.11e-16", 13, [-7.857, 1.11e-16, -1.962], "correct", None, [], ["19 figures"]),
    ("6.29 for 6.283", 14, [3, 6.29, 0.2], "incorrect", "rounded", ["y component"], ["✓"]),
    ("0.0163 for 0.016206", 4, 0.0163, "incorrect", "rounded", ["3 figures"], ["✓"]),
    ("[2.0, 6.0, 0.0]", 14, [2.0, 6.0, 0.0], "incorrect", None, ["None of the"], ["close"]),
    ("cut off, not sidereal", 12, 0.0179, "correct", None, ["3 figures"], ["sidereal"]),
    ("z 25 % off", 14, [3, 6.28, 0.15], "incorrect", None, ["the z component does"], ["close"]),
    ("x, y right", 15, [0.431, 0.419, -0.0219], "incorrect", None, ["the z component"], []),
    ("ints", 10, [-18, -11, -3], "incorrect", "rounded", ["only 2 figures"], ["1e-06"]),
    ("floats", 10, [-18.0, -11.0, -3.0], "incorrect", "rounded", ["only 2 figures"], []),
    ("Fraction", 4, Fraction(162, 10000), "correct", None, ["3 figures"], []),
    ("Rational", 4, sp.Rational(162, 10000), "correct", None, ["3 figures"], []),
    ("exact 1/3 is computed", 4, Fraction(1, 3), "incorrect", None, ["1e-06"], []),
    ("eye is not degrees", 1, np.eye(3), "incorrect", None, ["None of the columns"], ["radians;"]),
    ("20 digits", 12, Decimal(repr(d_12)) + Decimal("0E-20"), "correct", None, ["1e-06"], ["16"]),
    ("float noise", 2, near_zero_trace(), "correct", None, ["below 1e-9"], ["is 0 at each"]),
    ("empty 16", 16, [[], [], [], [], []], "incorrect", "a:missing", ["In (a)"], ["(b)", "a_B"]),
    (
        "a wrong term",
        16,
        [["origin", "relative", "euler", "coriolis", "centripetal"]] * 5,
        "incorrect",
        "a:centripetal",
        ["In (a)", "does not vanish"],
        ["(b)"],
    ),
    (
        "any case",
        16,
        [[t.upper() + " " for t in VANISH_16[k]] for k in "abcde"],
        "correct",
        None,
        [],
        [],
    ),
    (
        "Coriolis",
        16,
        [[t.capitalize() for t in VANISH_16[k]] for k in "abcde"],
        "correct",
        None,
        [],
        [],
    ),
    (
        "centrifugal",
        16,
        [["centrifugal"], [], [], [], []],
        "malformed",
        None,
        ["did you mean 'centripetal'"],
        [],
    ),
    ("a_B", 16, [["a_B"], [], [], [], []], "malformed", None, ["did you mean 'origin'"], []),
    ("transport", 16, [["transport"], [], [], [], []], "malformed", None, ["'origin'"], []),
    ("tangential", 16, [["tangential"], [], [], [], []], "malformed", None, ["'euler'"], []),
    (
        "masked",
        7,
        np.ma.array([1.0, 2, 3], mask=[0, 1, 0]),
        "malformed",
        None,
        ["masked"],
        ["shape ()"],
    ),
    ("unmasked", 7, np.ma.array([-0.987, 1.63, 0]), "correct", None, [], []),
]


@pytest.mark.parametrize(
    "number, answer, status, hint_name, said, unsaid",
    [pytest.param(*case[1:], id=case[0]) for case in CASES],
)
def test_each_case_of_the_issue_gets_the_verdict_the_rule_says(
    number, answer, status, hint_name, said, unsaid
):
    result = checks.check(number, answer)
    assert (result.status, result.hint_name) == (status, hint_name), result.message
    for text in said:
        assert text in result.message, (text, result.message)
    for text in unsaid:
        assert text not in result.message, (text, result.message)


def test_the_string_hint_of_exercise_16_suggests_an_answer_that_is_read():
    """'origin relative euler coriolis' typed as one string: the list suggested is accepted."""
    result = checks.exercise_16(["origin relative euler coriolis", [], [], [], []])
    assert result.status == "malformed"
    suggested = re.search(r"e\.g\. (\[.*?\])", result.message.replace("\n", " ")).group(1)
    answer = [ast.literal_eval(suggested), *(VANISH_16[k] for k in "bcde")]
    assert checks.exercise_16(answer).correct, suggested


def test_the_readme_and_06_state_the_rule_the_code_applies():
    """The one-sentence rule, in both languages, says what the engine does."""
    root = __import__("pathlib").Path(__file__).resolve().parents[1]
    readme = " ".join((root / "README.md").read_text(encoding="utf-8").split())
    rule = readme[readme.index("The grading rule:") :]
    rule = rule[: rule.index("(the verdict says which).")]
    for said in (
        "each component of a vector or matrix on its own",
        "rounded or cut off",
        "at least 3",
        "10⁻³ of the largest",
        "relative 10⁻⁶",
        "exact value",
    ):
        assert said in rule, said
    ja = readme[readme.index("数値の答えは") :]
    ja = ja[: ja.index("。")]
    for said in ("成分ごとに", "四捨五入", "切り捨て", "3 桁以上", "10⁻³", "10⁻⁶"):
        assert said in ja, said
    assert (checks.MIN_FIGURES, checks.RTOL, checks.engine.TINY) == (3, 1e-6, 1e-3)
    for path, words in (
        (root / "notebooks" / "06_exercises.ipynb", ("rounded or cut off", "10⁻³", "10⁻⁶")),
        (root / "notebooks" / "ja" / "06_exercises.ipynb", ("四捨五入", "切り捨て", "10⁻³")),
    ):
        text = path.read_text(encoding="utf-8")
        assert all(w in text for w in words), path.name


def test_no_hint_of_exercise_16_names_more_than_one_situation_or_a_missing_term():
    """Whatever the answer, the hint names one situation, the first not yet right, and never
    the name of a term missing from it (the key is not given away)."""
    import itertools

    names = list(rotkin.TERM_NAMES)
    for picks in itertools.islice(
        itertools.product([(), ("origin",), ("euler", "coriolis")], repeat=5), 0, None, 7
    ):
        answer = [list(p) for p in picks]
        result = checks.exercise_16(answer)
        if result.correct:
            continue
        hint = result.message.split("Hint: ")[1]
        labels = re.findall(r"\(([a-e])\)", hint)
        assert len(set(labels)) == 1, hint
        label = labels[0]
        wrong = [k for k, p in zip("abcde", picks, strict=True) if set(p) != set(VANISH_16[k])]
        assert label == wrong[0], (label, wrong)
        missing = set(VANISH_16[label]) - set(picks["abcde".index(label)])
        for term in missing:
            assert checks.concepts.TERM_TEXT[term] not in hint, (term, hint)
        assert result.hint_name.split(":")[1] in [*names, "missing"]


def test_the_statements_say_what_the_checks_assume():
    """α's direction (10, 11), no sideslip (11, 15), the accepted names (16), g₀ and the
    plumb-line g (12): in both editions, in the exercises and the solutions alike."""
    import nbformat

    root = __import__("pathlib").Path(__file__).resolve().parents[1] / "notebooks"
    wanted = {
        "en": {
            10: ["−z"],
            11: ["sideslip", "−z"],
            15: ["sideslip"],
            12: ["g₀"],
            16: ['"euler"', '"relative"', "any case"],
        },
        "ja": {
            10: ["−z"],
            11: ["横すべり", "−z"],
            15: ["横すべり"],
            12: ["g_0"],
            16: ['"euler"', '"relative"', "大文字・小文字"],
        },
    }
    for lang, prefix in (("en", "## Exercise "), ("ja", "## 演習問題 ")):
        folder = root if lang == "en" else root / "ja"
        for path in (
            folder / "06_exercises.ipynb",
            folder / "solutions" / "06_exercises_solutions.ipynb",
        ):
            cells = [c.source for c in nbformat.read(path, 4).cells]
            for number, words in wanted[lang].items():
                statement = next(c for c in cells if c.startswith(f"{prefix}{number} "))
                for word in words:
                    assert word in statement, (path.name, number, word)
