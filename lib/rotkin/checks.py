"""Self-checks for the exercises of notebook 06: is this answer right, and if not, why not?

``exercise_N(answer)`` compares a student's answer with the expected one **and** with the
answers that the common mistakes produce (the Coriolis term without its factor 2, a cross
product in the wrong order, degrees taken for radians, a forgotten a_B or alpha x r, km for
m, rpm or deg/s for rad/s, a wrong sign...). All of them are computed here, from the
exercise's data (the ``*_DATA`` mappings below, the numbers the statements give) and the
rotkin functions. The check returns a :class:`CheckResult` whose printed form is the
verdict:

* ``unanswered``: the answer is still ``None`` (or ``...``);
* ``correct``;
* ``incorrect``: "not yet", with a hint named by ``hint_name`` when the answer matches a
  known mistake (the hint says what went wrong and names the notebook to revisit, never
  the expected value);
* ``malformed``: the answer cannot be read as what the exercise asks for (a string, the
  wrong length, NaN, a sympy expression with symbols where a number is asked...).

How answers are compared:

* **numbers, vectors, matrices**: a target matches when |answer - target| <= 1e-6 |expected|
  (the Euclidean norm for vectors and matrices, relative to the size of the expected
  answer). An answer within 1e-3 (then 1e-2) of the expected one but not 1e-6 gets the
  ``rounded`` hint; one within 1e-3 (then 1e-2) of a mistaken answer, relative to that
  answer's own size, is taken for that mistake, rounded. Exact sympy numbers
  (``sp.pi / 3``, ``sp.sqrt(2)``) are evaluated first.
* **expressions**: symbols are matched by name (``phi``, ``omega_x``, the functions
  ``theta(t)`` and ``Omega(t)``), then the difference from the target is expanded; if that
  is not already 0, it is evaluated at 6 random rational points (a fixed seed), exactly
  where the value is rational and to 30 digits otherwise (to 1e-9 relative if the answer
  holds floats). An answer to exercise 2 that still holds C_x, C_y, C_z is first reduced
  with C_x^2 + C_y^2 + C_z^2 = 1 (:func:`rotkin.reduce_trig`).

Strings are never evaluated, and a check never raises: whatever it is given, it answers.

>>> exercise_1(None)
Exercise 1: not answered yet.
Replace None in answer_1 with your answer, run that cell, then run this one.
>>> exercise_1("[[0, 0, 1], [1, 0, 0], [0, 1, 0]]").status
'malformed'
"""

from __future__ import annotations

import functools
import math
import numbers
import random
import textwrap
from dataclasses import dataclass
from types import MappingProxyType
from typing import Any

import numpy as np
import sympy as sp
from sympy.core.function import AppliedUndef

from .exact import reduce_trig
from .motion import absolute_acceleration, absolute_velocity, angular_acceleration, cross
from .rotation import rotation_matrix, skew

__all__ = [
    "CheckResult",
    "EXERCISES",
    "RTOL",
    "ROUNDED_RTOL",
    "ROUGH_RTOL",
    "check",
    *(f"exercise_{n}" for n in range(1, 13)),
]

#: relative tolerance of every numeric comparison (of the expected answer's size)
RTOL = 1e-6
#: within this (but not RTOL) of the expected answer: the "rounded" hint; within ROUGH_RTOL,
#: the same hint (an answer typed to two or three figures); the hint says how closely the
#: answer agrees, "1 part in 10^k" with k = -log10(relative error) rounded
ROUNDED_RTOL = 1e-3
ROUGH_RTOL = 1e-2
#: the random rational points at which expressions are compared
SEED = 20060318
N_POINTS = 6

STATUSES = ("unanswered", "correct", "incorrect", "malformed")
#: a verdict is printed in lines of at most this many characters
WIDTH = 88


# ----------------------------------------------------------------------------- the data
# The numbers the exercise statements give, in the units they give them.

DIAGONAL_DATA = MappingProxyType({"axis": (1, 1, 1), "phi_deg": 120})
FIRST_ORDER_DATA = MappingProxyType({"omega_deg_s": 5.0, "epsilon": 1e-6})
ANTENNA_DATA = MappingProxyType({"Omega_deg_s": 5.0, "spin_rpm": 24.0, "rake_deg": 15.0})
MERRY_GO_ROUND_DATA = MappingProxyType(
    {"rate_rpm": 6.0, "alpha": 0.05, "radius": 2.5, "walk_speed": 1.2}
)
EARTH_DATA = MappingProxyType({"Omega": 7.292e-5, "latitude_deg": 35.0, "g": 9.81})
TRAIN_DATA = MappingProxyType({"speed_kmh": 180.0})
DROP_DATA = MappingProxyType({"height": 100.0})
BOAT_DATA = MappingProxyType(
    {
        "speed": 12.0,  # m/s, forward (+x)
        "turn_deg_s": 4.0,  # to starboard (right)
        "turn_deg_s2": 0.5,  # the turn tightening
        "r_AB_km": (0.30, 0.15, 0.18),
        "v_rel": (-40.0, 10.0, -3.0),
        "a_rel": (1.2, -6.0, 0.5),
    }
)


# ----------------------------------------------------------------------------- the verdict


@dataclass(frozen=True, repr=False)
class CheckResult:
    """The verdict on one answer; printing it (or showing it in a cell) shows ``message``.

    ``message`` is the verdict in full, one line for the verdict and one for the hint or the
    reason; printed, its lines are wrapped at ``WIDTH`` characters.
    ``status`` is one of ``"unanswered"``, ``"correct"``, ``"incorrect"``, ``"malformed"``;
    ``hint_name`` names the mistake the answer matched (``"factor_2"``, ``"order"``,
    ``"degrees"``, ``"units"``, ``"sign"``, ``"rounded"``...) or is ``None``.

    >>> result = exercise_7([0, 0, 0])
    >>> result.correct, result.status, result.hint_name
    (False, 'incorrect', None)
    """

    exercise: int
    status: str
    message: str
    hint_name: str | None = None

    def __post_init__(self):
        if self.status not in STATUSES:
            raise ValueError(f"CheckResult: status must be one of {STATUSES}; got {self.status!r}")

    @property
    def correct(self) -> bool:
        """Whether the answer is right."""
        return self.status == "correct"

    def __str__(self) -> str:
        """``message``, wrapped at word boundaries (a notebook's output breaks mid-word)."""
        lines = []
        for line in self.message.split("\n"):
            indent = " " * len("Hint: ") if line.startswith("Hint: ") else ""
            lines.append(
                textwrap.fill(
                    line,
                    WIDTH,
                    subsequent_indent=indent,
                    break_long_words=False,
                    break_on_hyphens=False,
                )
            )
        return "\n".join(lines)

    __repr__ = __str__


class _Malformed(Exception):
    """An answer that cannot be read as what the exercise asks for; the text says why."""


@dataclass(frozen=True)
class _Target:
    hint_name: str
    value: Any
    hint: str


@dataclass(frozen=True)
class _Exercise:
    number: int
    kind: str  # "number", "vector", "matrix", "expression", "expression vector"
    expected: Any
    mistakes: tuple[_Target, ...]
    generic_hint: str
    symbols: tuple[str, ...] = ()  # the symbol names an expression may use
    functions: tuple[str, ...] = ()  # the functions of t it may use (and their derivatives)
    # (C_x, C_y, C_z) of a unit axis that a right answer no longer holds: an answer that still
    # does is reduced with C_x^2 + C_y^2 + C_z^2 = 1 (rotkin.reduce_trig) before it is judged
    axis_symbols: tuple[str, ...] = ()

    @property
    def symbolic(self) -> bool:
        return self.kind.startswith("expression")


KIND_WANTED = {
    "number": "a single number (a float such as 0.25, or an exact sympy number)",
    "vector": "a 3-vector: three numbers, e.g. [1.0, -2.0, 0.5] or np.array([...])",
    "matrix": "a 3x3 matrix: a numpy array, or a list of three rows of three numbers",
    "expression": "a single sympy expression in {names}",
    "expression vector": "a 3-vector of sympy expressions in {names}, e.g. sp.Matrix([a, b, c])",
}


# ----------------------------------------------------------------------------- reading


def _describe(value) -> str:
    if isinstance(value, str):
        return f"the string {value!r}"
    return f"a {type(value).__name__}"


def _entry_float(value) -> float:
    """One component as a float, or _Malformed saying what it is instead."""
    if value is None or value is Ellipsis:
        raise _Malformed("one of its entries is still empty (None or ...)")
    if isinstance(value, str):
        raise _Malformed(
            f"it holds the string {value!r}; type the number itself, without quotes "
            "(strings are never evaluated)"
        )
    if isinstance(value, (bool, np.bool_)):
        raise _Malformed(f"it holds the truth value {value}, not a number")
    if isinstance(value, sp.Basic):
        if not isinstance(value, sp.Expr):
            raise _Malformed(f"it holds {value}, which is not a number")
        if value.free_symbols:
            names = ", ".join(sorted(map(str, value.free_symbols)))
            raise _Malformed(
                f"it still holds the symbol(s) {names}; this exercise asks for a number: "
                "substitute the values (expr.subs(...)) or compute it with numpy"
            )
        if value.has(sp.nan, sp.zoo, sp.oo, -sp.oo):
            raise _Malformed("it holds NaN or infinity")
        number = complex(value.evalf())
        if number.imag != 0:
            raise _Malformed("it holds a complex number; the answer is real")
        return number.real
    if isinstance(value, numbers.Real):
        return float(value)
    if isinstance(value, numbers.Complex):
        raise _Malformed("it holds a complex number; the answer is real")
    raise _Malformed(f"it holds {_describe(value)}, which is not a number")


def _nested_floats(value):
    """Lists, tuples, arrays and sympy matrices, down to floats (same nesting)."""
    if isinstance(value, sp.MatrixBase):
        return [[_entry_float(v) for v in row] for row in value.tolist()]
    if isinstance(value, np.ndarray):
        if value.dtype.kind in "iuf":
            return value.astype(float).tolist()
        if value.dtype.kind == "b":
            raise _Malformed("it holds truth values (True/False), not numbers")
        if value.dtype.kind == "c":
            raise _Malformed("it holds complex numbers; the answer is real")
        if value.ndim == 0:
            return _entry_float(value.item())
        return [_nested_floats(v) for v in value]
    if isinstance(value, (list, tuple)):
        return [_nested_floats(v) for v in value]
    if isinstance(value, dict):
        raise _Malformed("it is a dict; give the numbers themselves, in order")
    return _entry_float(value)


def _read_numeric(kind: str, answer) -> np.ndarray:
    if isinstance(answer, str):
        raise _Malformed(
            f"it is the string {answer!r}; type the number(s) without quotes, or compute them "
            "in Python (strings are never evaluated)"
        )
    if isinstance(answer, (set, frozenset)):
        raise _Malformed("it is a set, which has no order; use a list or an array")
    nested = _nested_floats(answer)
    try:
        array = np.array(nested, dtype=float)
    except ValueError:
        raise _Malformed(
            "its rows or components do not line up (a nested list of uneven lengths)"
        ) from None
    want = {"number": (), "vector": (3,), "matrix": (3, 3)}[kind]
    if array.shape != want:
        squeezed = array.reshape([n for n in array.shape if n != 1])
        if kind != "matrix" and squeezed.shape == want:
            array = squeezed  # a 3x1 column, a 1x3 row, a 1-element list
        elif array.ndim == 0:
            raise _Malformed("it is a single number")
        elif array.ndim == 1:
            raise _Malformed(f"it has {array.size} components")
        else:
            raise _Malformed(f"it is a {'x'.join(map(str, array.shape))} array")
    if not np.all(np.isfinite(array)):
        raise _Malformed("it holds NaN or infinity (did a division by zero happen?)")
    return array


@functools.cache
def _canonical_symbol(name: str) -> sp.Symbol:
    """The symbol the checks use for a name; the student's may carry other assumptions."""
    return sp.Symbol(name, real=True)


def _derivative_symbol(function: str, order: int) -> sp.Symbol:
    return _canonical_symbol(f"{function}" + "'" * order)


def _read_expression(ex: _Exercise, value) -> sp.Expr:
    if value is None or value is Ellipsis:
        raise _Malformed("one of its entries is still empty (None or ...)")
    if isinstance(value, str):
        raise _Malformed(
            f"it holds the string {value!r}; build the expression from the sympy symbols "
            "defined in the givens cell, without quotes (strings are never evaluated)"
        )
    if isinstance(value, (bool, np.bool_)):
        raise _Malformed(f"it holds the truth value {value}, not an expression")
    if isinstance(value, np.generic):
        value = value.item()
    if isinstance(value, (list, tuple, np.ndarray, sp.MatrixBase)):
        raise _Malformed("it holds a list or matrix where a single expression belongs")
    if isinstance(value, numbers.Real):
        expr = sp.sympify(value)
    elif isinstance(value, sp.Basic):
        if not isinstance(value, sp.Expr):
            raise _Malformed(f"it holds {value}, which is not an expression (an equation?)")
        expr = value
    else:
        raise _Malformed(f"it holds {_describe(value)}, which is not a sympy expression")
    if expr.has(sp.nan, sp.zoo, sp.oo, -sp.oo):
        raise _Malformed("it holds NaN or infinity")
    return _canonical(ex, expr)


def _allowed(ex: _Exercise) -> str:
    """The names an expression answer may use, as a student types them."""
    return ", ".join([*ex.symbols, *(f"{f}(t)" for f in ex.functions)])


def _canonical(ex: _Exercise, expr: sp.Expr) -> sp.Expr:
    """Rename the student's symbols, functions of t and their derivatives to the checks' own."""
    allowed = _allowed(ex)
    replace = {}
    for d in expr.atoms(sp.Derivative):
        f = d.expr
        ok = (
            isinstance(f, AppliedUndef)
            and f.func.__name__ in ex.functions
            and len(f.args) == 1
            and isinstance(f.args[0], sp.Symbol)
            and f.args[0].name == "t"
            and all(v == f.args[0] for v in d.variables)
        )
        if not ok and isinstance(f, sp.Symbol) and f.name in ex.functions:
            raise _Malformed(
                f"it holds {d}, a rate of the plain symbol {f}, which does not change with t: "
                f"use the givens cell's {f} = sp.Function({f.name!r})(t)"
            )
        if not ok:
            raise _Malformed(f"it holds the derivative {d}, which this exercise does not use")
        replace[d] = _derivative_symbol(f.func.__name__, d.derivative_count)
    canonical = set(replace.values())  # a third derivative is allowed, just not expected
    expr = expr.xreplace(replace)
    replace = {}
    for f in expr.atoms(AppliedUndef):
        name = f.func.__name__
        if name not in ex.functions or len(f.args) != 1 or str(f.args[0]) != "t":
            raise _Malformed(f"it holds {f}; this exercise's answer uses only {allowed}")
        replace[f] = _derivative_symbol(name, 0)
    expr = expr.xreplace(replace)
    names = (*ex.symbols, *ex.axis_symbols)
    canonical |= {_canonical_symbol(n) for n in names} | set(replace.values())
    replace = {}
    for symbol in expr.free_symbols:
        if symbol in canonical:
            continue
        if symbol.name in names:
            replace[symbol] = _canonical_symbol(symbol.name)
        elif symbol.name in ex.functions:  # a constant where a function of t is expected
            replace[symbol] = _derivative_symbol(symbol.name, 0)
        else:
            hint = ""
            if ex.functions:
                f = ex.functions[0]
                hint = f" (write derivatives as {f}.diff(t), {f}.diff(t, 2))"
            raise _Malformed(
                f"it holds the symbol {symbol}, which this exercise's answer does not use: "
                f"write it in {allowed} only{hint}"
            )
    expr = expr.xreplace(replace)
    if expr.is_real is False:
        raise _Malformed("it is not real")
    return expr


def _read_symbolic(ex: _Exercise, answer):
    if ex.kind == "expression":
        return _read_expression(ex, answer)
    if isinstance(answer, str):
        return _read_expression(ex, answer)  # the same friendly message
    if isinstance(answer, sp.MatrixBase):
        if answer.shape not in ((3, 1), (1, 3)):
            shape = "x".join(map(str, answer.shape))
            raise _Malformed(f"it is a {shape} matrix")
        entries = list(answer)
    elif isinstance(answer, (list, tuple, np.ndarray)):
        entries = list(np.ravel(np.array(answer, dtype=object))) if _is_flat(answer) else None
        if entries is None:
            raise _Malformed("it is a nested list; give the three components in one list")
        if len(entries) != 3:
            raise _Malformed(f"it has {len(entries)} components")
    else:
        raise _Malformed(f"it is {_describe(answer)}")
    return [_read_expression(ex, e) for e in entries]


def _is_flat(value) -> bool:
    if isinstance(value, np.ndarray):
        return value.ndim <= 1 or (value.ndim == 2 and 1 in value.shape)
    return not any(isinstance(v, (list, tuple, np.ndarray, sp.MatrixBase)) for v in value)


# ----------------------------------------------------------------------------- comparing


def _close(answer: np.ndarray, target, scale: float, rtol: float) -> bool:
    return float(np.linalg.norm(answer - np.asarray(target, dtype=float))) <= rtol * scale


def _is_zero(difference: sp.Expr, target: sp.Expr) -> bool:
    """Whether an expression is identically zero (expand, then random rational points)."""
    difference = sp.expand(difference)
    if difference == 0:
        return True
    symbols = sorted(difference.free_symbols | target.free_symbols, key=str)
    floats = bool(difference.atoms(sp.Float))
    rng = random.Random(SEED)
    for _ in range(N_POINTS):
        point = {s: sp.Rational(rng.randint(-40, 40), rng.randint(1, 9)) for s in symbols}
        value = difference.xreplace(point)
        if value == 0:
            continue
        if value.has(sp.nan, sp.zoo, sp.oo, -sp.oo):
            return False
        if value.is_Rational and not floats:
            return False
        size = abs(complex(value.evalf(30)))
        scale = abs(complex(target.xreplace(point).evalf(30)))
        if size > (1e-9 * (1 + scale) if floats else 1e-20 * (1 + scale)):
            return False
    return True


def _equal_symbolic(ex: _Exercise, answer, target) -> bool:
    if ex.kind == "expression":
        return _is_zero(answer - target, target)
    return all(_is_zero(a - t, t) for a, t in zip(answer, target, strict=True))


def _agreeing_parts(ex: _Exercise, answer, scale: float) -> str:
    """A sentence naming the components (or columns) that already agree, if any."""
    if ex.kind == "vector":
        same = [abs(a - e) <= RTOL * scale for a, e in zip(answer, ex.expected, strict=True)]
        parts = "components"
    elif ex.kind == "expression vector":
        same = [_is_zero(a - e, e) for a, e in zip(answer, ex.expected, strict=True)]
        parts = "components"
    elif ex.kind == "matrix":
        same = [
            bool(np.linalg.norm(answer[:, k] - ex.expected[:, k]) <= RTOL * scale) for k in range(3)
        ]
        parts = "columns"
    else:
        return ""
    names = ("x", "y", "z") if parts == "components" else ("1st", "2nd", "3rd")
    good = [n for n, s in zip(names, same, strict=True) if s]
    if not good:
        return f" None of the {parts} agrees yet."
    if len(good) == 3:
        return ""
    if len(good) == 1:
        return f" The {good[0]} {parts[:-1]} already agrees."
    return f" The {' and '.join(good)} {parts} already agree."


def _judge(ex: _Exercise, answer) -> CheckResult:
    with np.errstate(over="ignore", invalid="ignore"):  # a huge answer is just wrong
        return _judge_quietly(ex, answer)


def _judge_quietly(ex: _Exercise, answer) -> CheckResult:
    n = ex.number
    if ex.symbolic:
        compare = "compared exactly: by the difference of the expressions"
        if ex.axis_symbols:
            answer, verdict = _reduce_on_unit_axis(ex, answer)
            if verdict is not None:
                return _incorrect(n, compare, verdict)
        if ex.kind == "expression" and not answer.free_symbols and ex.expected.free_symbols:
            hint = (
                "your answer is a constant, but the answer depends on "
                f"{', '.join([*ex.symbols, *ex.functions])}."
            )
            return _incorrect(n, compare, _Target("constant", None, hint))
        if _equal_symbolic(ex, answer, ex.expected):
            return CheckResult(n, "correct", f"Exercise {n}: correct ✓ ({compare}).")
        for mistake in ex.mistakes:
            if _equal_symbolic(ex, answer, mistake.value):
                return _incorrect(n, compare, mistake)
        extra = _agreeing_parts(ex, answer, 0.0)
        return CheckResult(
            n, "incorrect", f"Exercise {n}: not yet ✗ ({compare}).\nHint: {ex.generic_hint}{extra}"
        )
    compare = f"compared to a relative tolerance of {RTOL:g}"
    scale = float(np.linalg.norm(ex.expected))
    if _close(answer, ex.expected, scale, RTOL):
        return CheckResult(n, "correct", f"Exercise {n}: correct ✓ ({compare}).")
    for mistake in ex.mistakes:
        if _close(answer, mistake.value, scale, RTOL):
            return _incorrect(n, compare, mistake)
    for rtol in (ROUNDED_RTOL, ROUGH_RTOL):
        if _close(answer, ex.expected, scale, rtol):
            return _incorrect(n, compare, _rounded(_relative_gap(answer, ex.expected, scale)))
        # a rounded mistaken answer is still that mistake: the nearest one, relative to its
        # own size (a mistake in the units can be 1000 times smaller than the answer)
        gaps = [_relative_gap(answer, m.value, scale) for m in ex.mistakes]
        if gaps and min(gaps) <= rtol:
            return _incorrect(n, compare, ex.mistakes[int(np.argmin(gaps))])
    extra = _agreeing_parts(ex, answer, scale)
    return CheckResult(
        n, "incorrect", f"Exercise {n}: not yet ✗ ({compare}).\nHint: {ex.generic_hint}{extra}"
    )


def _relative_gap(answer: np.ndarray, target, scale: float) -> float:
    """|answer - target| relative to the target's size (the answer's scale if it is zero)."""
    target = np.asarray(target, dtype=float)
    size = float(np.linalg.norm(target)) or scale
    return float(np.linalg.norm(answer - target)) / size


def _agreement(gap: float) -> int:
    """How closely an answer agrees, as 10^k in "1 part in 10^k", for a relative gap.

    k is -log10(gap) rounded, so 1.1e-3 is "1 part in 1000"; it stays below the k of RTOL,
    which the answer missed.

    >>> [_agreement(g) for g in (1.1e-3, 4e-3, 9e-3, 2e-6)]
    [1000, 100, 100, 100000]
    """
    k = round(-math.log10(gap))
    return 10 ** min(max(k, 1), round(-math.log10(RTOL)) - 1)


def _rounded(gap: float) -> _Target:
    """The "rounded" hint for an answer off by ``gap``, relative to the expected size."""
    return _Target(
        "rounded",
        None,
        f"close: your answer agrees to about 1 part in {_agreement(gap)}, but not to {RTOL:g}. "
        "Did you type a rounded number, or use a constant other than the one the statement "
        "gives? Compute it in Python and assign the result itself.",
    )


def _reduce_on_unit_axis(ex: _Exercise, answer):
    """An answer that still holds C_x, C_y, C_z, reduced with |ê| = 1; and a verdict if due."""
    axis = tuple(_canonical_symbol(name) for name in ex.axis_symbols)
    entries = answer if isinstance(answer, list) else [answer]
    if not any(e.free_symbols & set(axis) for e in entries):
        return answer, None
    names = ", ".join(ex.axis_symbols)
    reduced = [reduce_trig(e, unit_axis=axis) for e in entries]
    left = set().union(*(e.free_symbols & set(axis) for e in reduced))
    if left:
        held = ", ".join(c for c in ex.axis_symbols if _canonical_symbol(c) in left)
        hint = (
            f"your answer depends on the axis: it still holds {held} after using "
            f"{' + '.join(f'{c}²' for c in ex.axis_symbols)} = 1, so it is not the same for "
            "every unit axis. Check each term against the note's formula."
        )
        return answer, _Target("axis_dependent", None, hint)
    reduced = reduced if isinstance(answer, list) else reduced[0]
    if _equal_symbolic(ex, reduced, ex.expected):
        hint = (
            f"right for a unit axis, but not yet written without {names}: use "
            f"{' + '.join(f'{c}²' for c in ex.axis_symbols)} = 1 to remove them "
            f"(rotkin.reduce_trig(expr, unit_axis=({names})) does it), then give the result."
        )
        return answer, _Target("not_reduced", None, hint)
    return reduced, None


#: exercise number -> the notebook it practises, which a hint about the working names
PRACTISES = MappingProxyType(
    {
        **dict.fromkeys((1, 2), "notebook 01"),
        **dict.fromkeys((3, 4), "notebook 02"),
        **dict.fromkeys((5, 6), "notebook 03"),
        **dict.fromkeys((7, 8, 9), "notebook 04"),
        **dict.fromkeys((10, 11), "notebook 05"),
        12: "notebooks 04-05",
    }
)


def _incorrect(n: int, compare: str, mistake: _Target) -> CheckResult:
    """The verdict for a named mistake; its hint ends by naming the notebook to revisit
    (all but the "rounded" one, which is about typing, not about the working)."""
    hint = mistake.hint
    if mistake.hint_name != "rounded" and "notebook" not in hint:
        hint = f"{hint} Revisit {PRACTISES[n]}."
    return CheckResult(
        n,
        "incorrect",
        f"Exercise {n}: not yet ✗ ({compare}).\nHint: {hint}",
        mistake.hint_name,
    )


def check(number: int, answer) -> CheckResult:
    """Check ``answer`` to exercise ``number`` (1 to 12); the same as ``exercise_<number>``.

    >>> check(3, None).status
    'unanswered'
    """
    if isinstance(number, bool) or not isinstance(number, numbers.Integral):
        raise TypeError(f"check: number must be an exercise number (an int); got {number!r}")
    if number not in EXERCISES:
        raise ValueError(f"check: number must be one of 1 to {len(EXERCISES)}; got {number}")
    if answer is None or answer is Ellipsis:
        return CheckResult(
            number,
            "unanswered",
            f"Exercise {number}: not answered yet.\nReplace None in answer_{number} with your "
            "answer, run that cell, then run this one.",
        )
    ex = EXERCISES[number]()
    try:
        value = _read_symbolic(ex, answer) if ex.symbolic else _read_numeric(ex.kind, answer)
        return _judge(ex, value)
    except _Malformed as why:
        reason = str(why)
    except Exception as err:  # noqa: BLE001 - the last line of defence: never a traceback
        reason = f"reading it failed ({type(err).__name__})"
    wanted = KIND_WANTED[ex.kind].format(names=_allowed(ex))
    return CheckResult(
        number,
        "malformed",
        f"Exercise {number}: cannot check this answer yet: {reason}.\n"
        f"This exercise asks for {wanted}.",
    )


# ----------------------------------------------------------------------------- the exercises
# Each builder computes the expected answer and every named mistaken answer from the data.

DEGREES_HINT = (
    "np.sin, np.cos (and rotkin) take radians; the angle {what} was used as if it were in "
    "radians. Convert with np.radians(...) first."
)


@functools.cache
def _exercise_1() -> _Exercise:
    axis = np.array(DIAGONAL_DATA["axis"], dtype=float)
    phi = math.radians(DIAGONAL_DATA["phi_deg"])
    R = rotation_matrix(axis, phi)
    C = axis  # not divided by its length
    c, s = math.cos(phi), math.sin(phi)
    unnormalised = c * np.eye(3) + s * skew(C) + (1 - c) * np.outer(C, C)
    return _Exercise(
        1,
        "matrix",
        R,
        (
            _Target(
                "degrees",
                rotation_matrix(axis, DIAGONAL_DATA["phi_deg"]),
                DEGREES_HINT.format(what="120°"),
            ),
            _Target(
                "transpose",
                R.T,
                "your matrix is the transpose of R, that is R(ê, -φ): it takes fixed "
                "coordinates to the rotated axes (or φ has the wrong sign). R's columns are "
                "where the rotated i, j, k point, in fixed coordinates.",
            ),
            _Target(
                "axis_not_unit",
                unnormalised,
                "the note's formula needs a unit axis: (C_x, C_y, C_z) = (1, 1, 1) / √3, "
                "not (1, 1, 1). Divide the axis by its length first.",
            ),
        ),
        "use the note's R(ê, φ) with ê = (1, 1, 1)/√3 and φ in radians "
        "(rotkin.rotation_matrix, notebook 01). A check on your matrix: R ê = ê.",
    )


@functools.cache
def _exercise_2() -> _Exercise:
    phi = _canonical_symbol("phi")
    return _Exercise(
        2,
        "expression",
        1 + 2 * sp.cos(phi),
        (
            _Target(
                "forgot_V",
                3 * sp.cos(phi),
                "the diagonal entries are cos φ + C_x² V_φ and so on: the V_φ terms add up "
                "to (C_x² + C_y² + C_z²) V_φ, which is not zero (ê is a unit vector).",
            ),
            _Target(
                "sign",
                1 + 4 * sp.cos(phi),
                "check the sign in V_φ: the note has V_φ = 1 - cos φ.",
            ),
        ),
        "add the three diagonal entries of the note's R(ê, φ) (notebook 01) and use "
        "C_x² + C_y² + C_z² = 1.",
        symbols=("phi",),
        axis_symbols=("C_x", "C_y", "C_z"),
    )


@functools.cache
def _exercise_3() -> _Exercise:
    w = sp.Matrix([_canonical_symbol(f"omega_{a}") for a in "xyz"])
    i, j, k = (sp.eye(3).col(n) for n in range(3))
    return _Exercise(
        3,
        "expression vector",
        list(cross(w, k)),
        (
            _Target(
                "order",
                list(cross(k, w)),
                "your vector has the opposite sign: that is k × ω (the cross product in the "
                "wrong order), or a row of [ω]× read instead of a column. dk/dt = [ω]× k.",
            ),
            _Target(
                "wrong_vector",
                list(cross(w, i)),
                "that is di/dt, the rate of the rotated i. This exercise asks for k.",
            ),
            _Target(
                "wrong_vector",
                list(cross(w, j)),
                "that is dj/dt, the rate of the rotated j. This exercise asks for k.",
            ),
        ),
        "dk/dt = [ω]× k = ω × k (notebook 02); k is the third column of the identity.",
        symbols=("omega_x", "omega_y", "omega_z"),
    )


@functools.cache
def _exercise_4() -> _Exercise:
    eps = FIRST_ORDER_DATA["epsilon"]
    omega = math.radians(FIRST_ORDER_DATA["omega_deg_s"])
    dt = math.acos(1 - eps) / omega  # the largest error entry is 1 - cos(omega dt)
    return _Exercise(
        4,
        "number",
        np.float64(dt),
        (
            _Target(
                "units",
                np.float64(math.acos(1 - eps) / FIRST_ORDER_DATA["omega_deg_s"]),
                "the turn rate 5°/s was used as if it were 5 rad/s; convert it to rad/s first.",
            ),
            _Target(
                "units",
                np.float64(1000 * dt),
                "the answer is asked in seconds; yours looks like milliseconds.",
            ),
            _Target(
                "error_order",
                np.float64(eps / omega),
                "you set ω dt = ε, but the first-order matrix already has the first-order "
                "terms right: its error is of second order in ω dt.",
            ),
            _Target(
                "half",
                np.float64(math.sqrt(eps) / omega),
                "the largest error is 1 - cos(ω dt) ≈ (ω dt)²/2: the 1/2 is missing.",
            ),
            _Target(
                "wrong_entry",
                np.float64((6 * eps) ** (1 / 3) / omega),
                "that is the error of the off-diagonal entries, φ - sin φ ≈ φ³/6; the "
                "diagonal ones miss by 1 - cos φ ≈ φ²/2, which is far bigger. Take the "
                "largest entry.",
            ),
        ),
        "write R(dt) - (I + [ω]× dt) entry by entry for a rotation about z (notebook 02), "
        "find its largest entry and solve for dt.",
    )


def _antenna(Omega_deg_s, spin_rad_s, sin_rake, cos_rake):
    """Omega (the boat's turn, about +z) and omega_rel (the spin, up the mast raked aft)."""
    Omega = np.array([0.0, 0.0, math.radians(Omega_deg_s)])
    omega_rel = spin_rad_s * np.array([-sin_rake, 0.0, cos_rake])
    return Omega, omega_rel


def _antenna_variants():
    """The right (Omega, omega_rel), and a dict of them as each mistaken reading gives them."""
    d = ANTENNA_DATA
    rake = math.radians(d["rake_deg"])
    spin = d["spin_rpm"] * 2 * math.pi / 60
    s, c = math.sin(rake), math.cos(rake)
    right = _antenna(d["Omega_deg_s"], spin, s, c)
    Omega_deg = np.array([0.0, 0.0, d["Omega_deg_s"]])
    return right, {
        "Omega_units": (Omega_deg, right[1]),
        "rpm_units": (right[0], _antenna(d["Omega_deg_s"], d["spin_rpm"], s, c)[1]),
        "rev_s": (right[0], _antenna(d["Omega_deg_s"], d["spin_rpm"] / 60, s, c)[1]),
        "degrees": (
            right[0],
            _antenna(d["Omega_deg_s"], spin, math.sin(d["rake_deg"]), math.cos(d["rake_deg"]))[1],
        ),
        "forward": (right[0], _antenna(d["Omega_deg_s"], spin, -s, c)[1]),
        "rake_angle": (right[0], _antenna(d["Omega_deg_s"], spin, c, s)[1]),
        "Omega_sign": (-right[0], right[1]),
        "spin_sign": (right[0], -right[1]),
    }


ANTENNA_HINTS = {
    "Omega_units": ("units", "the boat's turn rate 5°/s was used as if it were rad/s."),
    "rpm_units": ("units", "24 rpm was used as if it were rad/s: 1 rpm = 2π/60 rad/s."),
    "rev_s": ("units", "24 rpm is 0.4 revolutions per second; in rad/s there is a factor 2π."),
    "degrees": ("degrees", DEGREES_HINT.format(what="of the rake, 15°,")),
    "forward": ("sign", "the mast is raked aft: with x forward, its top leans toward -x."),
    "rake_angle": (
        "rake_angle",
        "sin and cos of the rake are swapped: the 15° are measured from the vertical, so the "
        "mast is nearly upright, not nearly flat on the deck.",
    ),
    "Omega_sign": (
        "sign",
        "the boat's Ω points the wrong way: a turn to port (left) with z up is "
        "counterclockwise seen from above, so Ω is along +z.",
    ),
    "spin_sign": (
        "sign",
        "ω_rel points the wrong way: the spin is right-handed about the mast's upward "
        "direction, so ω_rel points up the mast.",
    ),
}


@functools.cache
def _exercise_5() -> _Exercise:
    (Omega, omega_rel), variants = _antenna_variants()
    mistakes = [
        _Target(ANTENNA_HINTS[key][0], W + w, ANTENNA_HINTS[key][1])
        for key, (W, w) in variants.items()
    ]
    mistakes.append(
        _Target(
            "forgot_Omega",
            omega_rel,
            "that is the antenna's spin relative to the boat only: the boat's own turn Ω "
            "adds to it (ω = Ω + ω_rel).",
        )
    )
    return _Exercise(
        5,
        "vector",
        Omega + omega_rel,
        tuple(mistakes),
        "ω = Ω + ω_rel (notebook 03), both in rad/s on the boat's axes; ω_rel is along the "
        "raked mast.",
    )


@functools.cache
def _exercise_6() -> _Exercise:
    zero = np.zeros(3)
    (Omega, omega_rel), variants = _antenna_variants()
    alpha = angular_acceleration(Omega, zero, omega_rel, zero)
    mistakes = [
        _Target(
            "order",
            angular_acceleration(omega_rel, zero, Omega, zero),
            "your α has the opposite sign: ω_rel × Ω instead of Ω × ω_rel (the cross product "
            "in the wrong order), or one of the two pointing the wrong way: Ω along +z for a "
            "turn to port, ω_rel up the mast, the mast raked aft.",
        ),
        _Target(
            "forgot_Omega_x_omega_rel",
            zero,
            "both rates are constant, yet α is not zero: angular accelerations do not simply "
            "add. The boat carries the spin axis round, which gives the term Ω × ω_rel.",
        ),
    ]
    for key in ("Omega_units", "rpm_units", "rev_s", "degrees", "rake_angle"):
        W, w = variants[key]
        name, hint = ANTENNA_HINTS[key]
        mistakes.append(_Target(name, angular_acceleration(W, zero, w, zero), hint))
    return _Exercise(
        6,
        "vector",
        alpha,
        tuple(mistakes),
        "α = dΩ/dt + dω_rel/dt + Ω × ω_rel (notebook 03); which of the three terms survive here?",
    )


def _merry_go_round(rate, alpha_z, factor=2, order_coriolis=False, order_euler=False):
    d = MERRY_GO_ROUND_DATA
    r = np.array([d["radius"], 0.0, 0.0])
    v_rel = np.array([d["walk_speed"], 0.0, 0.0])
    omega = np.array([0.0, 0.0, rate])
    alpha = np.array([0.0, 0.0, alpha_z])
    euler = cross(r, alpha) if order_euler else cross(alpha, r)
    coriolis = cross(v_rel, omega) if order_coriolis else cross(omega, v_rel)
    return euler + factor * coriolis + cross(omega, cross(omega, r))


@functools.cache
def _exercise_7() -> _Exercise:
    d = MERRY_GO_ROUND_DATA
    r = np.array([d["radius"], 0.0, 0.0])
    v_rel = np.array([d["walk_speed"], 0.0, 0.0])
    rate = d["rate_rpm"] * 2 * math.pi / 60
    omega, alpha = np.array([0.0, 0.0, rate]), np.array([0.0, 0.0, d["alpha"]])
    a = absolute_acceleration(r, v_rel, np.zeros(3), omega, alpha)
    order_hint = (
        "{term} has the wrong sign: {which} (the order sets the sign), or {vector} pointing "
        "down. The platform turns counterclockwise seen from above and speeds up, so ω and α "
        "are along +k; the formula sheet has α × r and 2 ω × v_rel."
    )
    centripetal = cross(omega, cross(omega, r))
    return _Exercise(
        7,
        "vector",
        a,
        (
            _Target(
                "factor_2",
                _merry_go_round(rate, d["alpha"], factor=1),
                "the Coriolis term is 2 ω × v_rel: the factor 2 is missing.",
            ),
            _Target(
                "order",
                _merry_go_round(rate, d["alpha"], order_coriolis=True),
                order_hint.format(term="the Coriolis term", which="v_rel × ω", vector="ω"),
            ),
            _Target(
                "order",
                _merry_go_round(rate, d["alpha"], order_euler=True),
                order_hint.format(term="the α × r term", which="r × α", vector="α"),
            ),
            _Target(
                "order",
                _merry_go_round(rate, d["alpha"], order_coriolis=True, order_euler=True),
                order_hint.format(
                    term="the Coriolis and α × r terms",
                    which="v_rel × ω and r × α",
                    vector="ω and α",
                ),
            ),
            _Target(
                "sign",
                a - 2 * centripetal,
                "the centripetal term ω × (ω × r) points toward the axis; yours points away.",
            ),
            _Target(
                "forgot_euler",
                a - cross(alpha, r),
                "the platform is speeding up: the term α × r is missing.",
            ),
            _Target(
                "forgot_coriolis",
                a - 2 * cross(omega, v_rel),
                "the person walks on the platform: the Coriolis term 2 ω × v_rel is missing.",
            ),
            _Target(
                "forgot_centripetal",
                a - centripetal,
                "the centripetal term ω × (ω × r) is missing.",
            ),
            _Target(
                "units",
                _merry_go_round(d["rate_rpm"], d["alpha"]),
                "6 rpm was used as if it were rad/s: 1 rpm = 2π/60 rad/s.",
            ),
            _Target(
                "units",
                _merry_go_round(d["rate_rpm"] / 60, d["alpha"]),
                "6 rpm is 0.1 revolutions per second; in rad/s there is a factor 2π.",
            ),
        ),
        "a = a_rel + α × r + 2 ω × v_rel + ω × (ω × r) (notebook 04), with ω in rad/s.",
    )


SOLAR_DAY_OMEGA = 2 * math.pi / 86400
SOLAR_DAY_HINT = (
    "Earth turns once in a sidereal day (86164 s), not in 24 h (that is the solar day, "
    "the turn seen from the Sun): use the Ω the statement gives."
)


def _earth_omega(latitude_rad, Omega=None):
    """Earth's angular velocity on local (east, north, up) axes."""
    Omega = EARTH_DATA["Omega"] if Omega is None else Omega
    return Omega * np.array([0.0, math.cos(latitude_rad), math.sin(latitude_rad)])


@functools.cache
def _exercise_8() -> _Exercise:
    lat = math.radians(EARTH_DATA["latitude_deg"])
    speed = TRAIN_DATA["speed_kmh"] / 3.6
    v_rel = np.array([0.0, speed, 0.0])
    omega = _earth_omega(lat)
    term = 2 * cross(omega, v_rel)
    colat = EARTH_DATA["Omega"] * np.array([0.0, math.sin(lat), math.cos(lat)])
    return _Exercise(
        8,
        "vector",
        term,
        (
            _Target(
                "factor_2", term / 2, "the Coriolis term is 2 ω × v_rel: the factor 2 is missing."
            ),
            _Target(
                "order",
                -term,
                "your vector has the opposite sign: v_rel × ω (the cross product in the wrong "
                "order), or the apparent 'Coriolis acceleration' -2 ω × v_rel. The formula "
                "sheet's term is +2 ω × v_rel.",
            ),
            _Target(
                "degrees",
                2 * cross(_earth_omega(EARTH_DATA["latitude_deg"]), v_rel),
                DEGREES_HINT.format(what="of latitude, 35°,"),
            ),
            _Target(
                "units",
                2 * cross(omega, np.array([0.0, TRAIN_DATA["speed_kmh"], 0.0])),
                "180 km/h was used as if it were m/s: divide by 3.6.",
            ),
            _Target(
                "solar_day", 2 * cross(_earth_omega(lat, SOLAR_DAY_OMEGA), v_rel), SOLAR_DAY_HINT
            ),
            _Target(
                "latitude",
                2 * cross(colat, v_rel),
                "sin and cos of the latitude are swapped: at latitude λ, Earth's ω has "
                "ω cos λ along north and ω sin λ up (at the pole, λ = 90°, it is all up).",
            ),
            _Target(
                "vertical",
                2 * cross(np.array([0.0, 0.0, EARTH_DATA["Omega"]]), v_rel),
                "Earth's ω is not along the local up (it is only at the pole): it is parallel "
                "to Earth's axis, which at latitude λ lies in the north–up plane, λ above the "
                "northern horizon.",
            ),
            _Target(
                "equator",
                np.zeros(3),
                "the term is not zero here. It would be on the equator, where Earth's ω "
                "points due north, along the train's velocity; at 35° N, ω also has a part "
                "straight up.",
            ),
            _Target(
                "units",
                2 * cross(omega, np.array([0.0, TRAIN_DATA["speed_kmh"] * 3.6, 0.0])),
                "km/h to m/s is a division by 3.6, not a multiplication (1 km/h = 1000 m / "
                "3600 s).",
            ),
        ),
        "write Earth's ω on the local (east, north, up) axes at latitude 35°, then take "
        "2 ω × v_rel (notebook 04).",
    )


@functools.cache
def _exercise_9() -> _Exercise:
    rho = _canonical_symbol("rho")
    th, th1, th2 = (_derivative_symbol("theta", k) for k in range(3))
    W, W1 = _derivative_symbol("Omega", 0), _derivative_symbol("Omega", 1)
    # on the hoop's axes: r = rho (sin theta, 0, -cos theta), differentiated by the chain rule
    along = sp.Matrix([sp.cos(th), 0, sp.sin(th)])  # d/dtheta of r / rho, along the hoop
    inward = sp.Matrix([-sp.sin(th), 0, sp.cos(th)])  # toward the hoop's centre
    r = rho * sp.Matrix([sp.sin(th), 0, -sp.cos(th)])
    v_rel = rho * th1 * along
    a_rel_along = rho * th2 * along
    a_rel = a_rel_along + rho * th1**2 * inward
    omega, alpha = sp.Matrix([0, 0, W]), sp.Matrix([0, 0, W1])
    terms = {
        "relative": a_rel,
        "euler": alpha.cross(r),
        "coriolis": 2 * omega.cross(v_rel),
        "centripetal": omega.cross(omega.cross(r)),
    }
    a = absolute_acceleration(r, v_rel, a_rel, omega, alpha)

    def without(name, replacement=None):
        rest = sum((v for k, v in terms.items() if k != name), sp.zeros(3, 1))
        return list(rest if replacement is None else rest + replacement)

    still = (
        "your answer has no dθ/dt or d²θ/dt², as if the bead sat still on the hoop. Is theta a "
        'function of time, theta = sp.Function("theta")(t) as in the givens cell? Then '
        "r.diff(t) sees the bead move."
    )

    return _Exercise(
        9,
        "expression vector",
        list(a),
        (
            _Target(
                "factor_2",
                without("coriolis", omega.cross(v_rel)),
                "the Coriolis term is 2 ω × v_rel: the factor 2 is missing.",
            ),
            _Target(
                "order",
                without("coriolis", -terms["coriolis"]),
                "the Coriolis term has the wrong sign: v_rel × ω instead of ω × v_rel.",
            ),
            _Target(
                "order",
                without("euler", -terms["euler"]),
                "the α × r term has the wrong sign: r × α instead of α × r.",
            ),
            _Target(
                "sign",
                without("centripetal", -terms["centripetal"]),
                "the centripetal term ω × (ω × r) points toward the spin axis; yours points "
                "away from it.",
            ),
            _Target(
                "forgot_a_rel",
                without("relative"),
                "the bead's own acceleration around the hoop, a_rel, is missing.",
            ),
            _Target(
                "a_rel",
                without("relative", a_rel_along),
                "a_rel is incomplete: the bead goes round the hoop, so besides ρ d²θ/dt² along "
                "the hoop, a_rel has a part ρ (dθ/dt)² toward the hoop's centre. Differentiate r's "
                "components twice.",
            ),
            _Target(
                "forgot_euler",
                without("euler"),
                "Ω may change with time: the term α × r, with α = (dΩ/dt) k, is missing.",
            ),
            _Target(
                "forgot_coriolis",
                without("coriolis"),
                "the Coriolis term 2 ω × v_rel is missing (the bead moves on the hoop).",
            ),
            _Target(
                "forgot_centripetal",
                without("centripetal"),
                "the centripetal term ω × (ω × r) is missing.",
            ),
            _Target("bead_still", list(terms["euler"] + terms["centripetal"]), still),
            _Target("bead_still", list(terms["centripetal"]), still),
        ),
        "on the hoop's axes v_rel and a_rel are the first and second derivatives of r's "
        "components; ω = Ω k, α = (dΩ/dt) k; put them in the formula sheet's a (notebook 04).",
        symbols=("rho",),
        functions=("theta", "Omega"),
    )


def _boat(turn_sign=-1, deg=False, km=False, a_B_sign=None):
    """omega, alpha, r_AB and a_B for the boat variant, right or read with one slip."""
    d = BOAT_DATA
    to_rad = 1.0 if deg else math.pi / 180
    omega = np.array([0.0, 0.0, turn_sign * d["turn_deg_s"] * to_rad])
    alpha = np.array([0.0, 0.0, turn_sign * d["turn_deg_s2"] * to_rad])
    r_AB = np.array(d["r_AB_km"]) * (1.0 if km else 1000.0)
    v_B = np.array([d["speed"], 0.0, 0.0])
    a_B = cross(omega, v_B)  # constant speed: only the direction of v_B turns
    if a_B_sign is not None:
        a_B = a_B_sign * np.abs(a_B)
    return omega, alpha, r_AB, v_B, a_B


@functools.cache
def _exercise_10() -> _Exercise:
    d = BOAT_DATA
    v_rel = np.array(d["v_rel"])

    def v(**slip):
        omega, _, r_AB, v_B, _ = _boat(**slip)
        return absolute_velocity(r_AB, v_rel, omega, v_B)

    omega, _, r_AB, v_B, _ = _boat()
    return _Exercise(
        10,
        "vector",
        v(),
        (
            _Target(
                "forgot_v_B",
                v() - v_B,
                "the radar's axes ride on the moving boat: the boat's velocity v_B is missing.",
            ),
            _Target(
                "order",
                v(turn_sign=+1),
                "the term ω × r_A/B has the wrong sign: either r_A/B × ω (the cross product in "
                "the wrong order), or ω pointing up. A turn to starboard (right) with z up has "
                "ω along -z.",
            ),
            _Target(
                "units",
                v(km=True),
                "the radar gives r_A/B in km; the formula wants metres (v_rel is in m/s).",
            ),
            _Target("degrees", v(deg=True), "4°/s was used as if it were rad/s; convert it first."),
            _Target(
                "forgot_omega_x_r",
                v() - cross(omega, r_AB),
                "the axes turn with the boat: the term ω × r_A/B is missing.",
            ),
            _Target(
                "forgot_v_rel",
                v() - v_rel,
                "the helicopter's own velocity seen from the boat, v_rel, is missing.",
            ),
        ),
        "v = v_B + v_rel + ω × r_A/B (notebook 05), in m/s with r_A/B in m and ω in rad/s.",
    )


@functools.cache
def _exercise_11() -> _Exercise:
    d = BOAT_DATA
    v_rel, a_rel = np.array(d["v_rel"]), np.array(d["a_rel"])

    def a(**slip):
        omega, alpha, r_AB, _, a_B = _boat(**slip)
        return absolute_acceleration(r_AB, v_rel, a_rel, omega, alpha, a_B)

    omega, alpha, r_AB, v_B, a_B = _boat()
    euler = cross(alpha, r_AB)
    coriolis = 2 * cross(omega, v_rel)
    order_hint = (
        "{term} the wrong sign: {which} (the order sets the sign), or {vector} taken along "
        "+z there. The formula sheet has α × r_A/B and 2 ω × v_rel, and a turn to starboard "
        "that tightens has ω and α along -z."
    )
    return _Exercise(
        11,
        "vector",
        a(),
        (
            _Target(
                "forgot_a_B",
                a() - a_B,
                "the boat's own acceleration a_B is missing: at constant speed it still "
                "accelerates toward the centre of its turn, a_B = ω × v_B.",
            ),
            _Target(
                "sign",
                a(a_B_sign=+1),
                "a_B points the wrong way: the centre of a turn to starboard (right) is on the "
                "starboard side, -y.",
            ),
            _Target(
                "sign",
                a(turn_sign=+1),
                "the turn is to starboard (right): with z up, ω and α point along -z and a_B "
                "toward starboard, -y. Yours is the answer for a turn to port.",
            ),
            _Target(
                "forgot_euler",
                a() - euler,
                "the turn is tightening: the term α × r_A/B is missing.",
            ),
            _Target(
                "factor_2",
                a() - coriolis / 2,
                "the Coriolis term is 2 ω × v_rel: the factor 2 is missing.",
            ),
            _Target(
                "order",
                a() - 2 * coriolis,
                order_hint.format(term="the Coriolis term has", which="v_rel × ω", vector="ω"),
            ),
            _Target(
                "order",
                a() - 2 * euler,
                order_hint.format(term="the α × r_A/B term has", which="r_A/B × α", vector="α"),
            ),
            _Target(
                "order",
                a() - 2 * euler - 2 * coriolis,
                order_hint.format(
                    term="the α × r_A/B and Coriolis terms have",
                    which="r_A/B × α and v_rel × ω",
                    vector="α and ω",
                ),
            ),
            _Target(
                "sign",
                a() - 2 * coriolis - 2 * a_B,
                "ω points the wrong way: a turn to starboard (right) with z up is clockwise "
                "seen from above, so ω is along -z (your α is right).",
            ),
            _Target(
                "forgot_a_rel",
                a() - a_rel,
                "the helicopter's own acceleration seen from the boat, a_rel, is missing.",
            ),
            _Target(
                "a_B",
                a() + cross(alpha, v_B),
                "a_B is ω × v_B alone. At constant speed v_B = 12 i, and i turns at ω × i "
                "whatever α is: α changes how fast the turn grows, not v_B at this instant.",
            ),
            _Target(
                "units",
                a(km=True),
                "the radar gives r_A/B in km; the formula wants metres.",
            ),
            _Target(
                "degrees",
                a(deg=True),
                "4°/s and 0.5°/s² were used as if they were rad/s and rad/s²; convert first.",
            ),
            _Target(
                "forgot_centripetal",
                a() - cross(omega, cross(omega, r_AB)),
                "the centripetal term ω × (ω × r_A/B) is missing.",
            ),
        ),
        "a = a_B + a_rel + α × r_A/B + 2 ω × v_rel + ω × (ω × r_A/B) (notebook 05); "
        "a_B = ω × v_B for a boat turning at constant speed.",
    )


def _drop_deflection(Omega, g, height, cos_lat):
    """Eastward deflection of a body dropped from rest, to first order in Omega."""
    fall_time = math.sqrt(2 * height / g)
    return Omega * g * fall_time**3 * cos_lat / 3


@functools.cache
def _exercise_12() -> _Exercise:
    W, g, h = EARTH_DATA["Omega"], EARTH_DATA["g"], DROP_DATA["height"]
    lat = math.radians(EARTH_DATA["latitude_deg"])
    d = _drop_deflection(W, g, h, math.cos(lat))

    def number(x):
        return np.float64(x)

    return _Exercise(
        12,
        "number",
        number(d),
        (
            _Target(
                "latitude",
                number(_drop_deflection(W, g, h, math.sin(lat))),
                "sin and cos of the latitude are swapped: the part of Earth's ω that turns "
                "a vertical velocity sideways is the horizontal one, ω cos λ.",
            ),
            _Target(
                "factor_2",
                number(d / 2),
                "the Coriolis term is 2 ω × v_rel: the factor 2 is missing.",
            ),
            _Target(
                "degrees",
                number(_drop_deflection(W, g, h, math.cos(EARTH_DATA["latitude_deg"]))),
                DEGREES_HINT.format(what="of latitude, 35°,"),
            ),
            _Target(
                "sign",
                number(-d),
                "the body lands to the east (take east as positive): it starts with more "
                "eastward speed than the ground below it has.",
            ),
            _Target(
                "integration",
                number(3 * d),
                "the Coriolis acceleration grows with the falling speed, 2 ω g t cos λ; it is "
                "not constant at its final value. Integrate it twice over the fall.",
            ),
            _Target(
                "solar_day",
                number(_drop_deflection(SOLAR_DAY_OMEGA, g, h, math.cos(lat))),
                SOLAR_DAY_HINT,
            ),
            _Target(
                "units", number(100 * d), "the answer is asked in metres; yours looks like cm."
            ),
            _Target(
                "units", number(1000 * d), "the answer is asked in metres; yours looks like mm."
            ),
            _Target(
                "units", number(d / 1000), "the answer is asked in metres; yours looks like km."
            ),
        ),
        "to first order in ω, the falling speed is g t downward; the east component of "
        "-2 ω × v_rel is then your sideways acceleration: integrate it twice (notebooks 04-05).",
    )


#: exercise number -> the builder of its expected answer and mistakes
EXERCISES = MappingProxyType(
    {
        1: _exercise_1,
        2: _exercise_2,
        3: _exercise_3,
        4: _exercise_4,
        5: _exercise_5,
        6: _exercise_6,
        7: _exercise_7,
        8: _exercise_8,
        9: _exercise_9,
        10: _exercise_10,
        11: _exercise_11,
        12: _exercise_12,
    }
)


# ----------------------------------------------------------------------------- the checks
# One public function per exercise, so that a notebook cell reads checks.exercise_7(answer_7).


def exercise_1(answer) -> CheckResult:
    """Exercise 1 (notebook 01): R(ê, φ) for ê along (1, 1, 1), φ = 120°; a 3x3 matrix.

    >>> exercise_1(np.eye(3)).status
    'incorrect'
    """
    return check(1, answer)


def exercise_2(answer) -> CheckResult:
    """Exercise 2 (notebook 01): the trace of R(ê, φ), an expression in ``phi``.

    >>> exercise_2(3).hint_name
    'constant'
    """
    return check(2, answer)


def exercise_3(answer) -> CheckResult:
    """Exercise 3 (notebook 02): dk/dt in ``omega_x, omega_y, omega_z``; a 3-vector.

    >>> exercise_3([1, 2]).status
    'malformed'
    """
    return check(3, answer)


def exercise_4(answer) -> CheckResult:
    """Exercise 4 (notebook 02): the largest dt (s) for the first-order matrix; a number.

    >>> exercise_4(float("nan")).status
    'malformed'
    """
    return check(4, answer)


def exercise_5(answer) -> CheckResult:
    """Exercise 5 (notebook 03): the radar antenna's angular velocity ω (rad/s); a 3-vector.

    >>> exercise_5(...).status
    'unanswered'
    """
    return check(5, answer)


def exercise_6(answer) -> CheckResult:
    """Exercise 6 (notebook 03): the radar antenna's angular acceleration α; a 3-vector.

    >>> exercise_6([0, 0, 0]).hint_name
    'forgot_Omega_x_omega_rel'
    """
    return check(6, answer)


def exercise_7(answer) -> CheckResult:
    """Exercise 7 (notebook 04): the walker's absolute acceleration (m/s²); a 3-vector.

    >>> exercise_7(["a", "b", "c"]).status
    'malformed'
    """
    return check(7, answer)


def exercise_8(answer) -> CheckResult:
    """Exercise 8 (notebook 04): the Coriolis term 2 ω × v_rel of the train; a 3-vector.

    >>> exercise_8(None).correct
    False
    """
    return check(8, answer)


def exercise_9(answer) -> CheckResult:
    """Exercise 9 (notebook 04): the absolute acceleration of a bead on a spinning hoop.

    The answer is a 3-vector of expressions in ``rho``, ``theta(t)``, ``Omega(t)`` and their
    derivatives.

    >>> import sympy as sp
    >>> t, rho = sp.symbols("t rho")
    >>> theta, Omega = sp.Function("theta")(t), sp.Function("Omega")(t)
    >>> exercise_9([rho * theta.diff(t, 2), Omega, 0]).status
    'incorrect'
    >>> exercise_9([rho * sp.Symbol("x"), 0, 0]).status
    'malformed'
    """
    return check(9, answer)


def exercise_10(answer) -> CheckResult:
    """Exercise 10 (notebook 05): the helicopter's absolute velocity (m/s); a 3-vector.

    >>> exercise_10(sp.Matrix([1, 2, sp.Symbol("x")])).status
    'malformed'
    """
    return check(10, answer)


def exercise_11(answer) -> CheckResult:
    """Exercise 11 (notebook 05): the helicopter's absolute acceleration (m/s²); a 3-vector.

    >>> exercise_11([[1, 2], [3]]).status
    'malformed'
    """
    return check(11, answer)


def exercise_12(answer) -> CheckResult:
    """Exercise 12 (notebooks 04-05): the eastward deflection (m) of a dropped body; a number.

    >>> exercise_12(-1.0).status
    'incorrect'
    """
    return check(12, answer)
