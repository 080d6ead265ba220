"""The grading engine: compare a read answer with the expected one and its named mistakes.

Nothing here knows an exercise. An exercise is an :class:`Exercise` (its kind, expected
answer, named mistakes and hints) that a builder in one of the exercise modules returns and
registers with :func:`exercise`; :func:`check` reads the answer (:mod:`.reading`), judges it
here and returns a :class:`CheckResult`, whose printed form is the verdict.

The grading rule for numbers, vectors and matrices, component by component: a number typed
with k >= 3 significant figures is correct when it is the answer rounded, or cut off, to k
figures; a tiny component at the place of the largest one; a computed one within ``RTOL`` of
the vector's size; an exact value (int, Fraction, Rational) when it is the answer or its
rounding at some k >= 3. The right answer at the figures typed wins over any named mistake,
which is recognised by the same rule (see the "numbers" part below).
"""

from __future__ import annotations

import contextlib
import functools
import math
import numbers
import random
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from decimal import ROUND_DOWN, ROUND_HALF_EVEN, ROUND_HALF_UP, Decimal, localcontext
from types import MappingProxyType
from typing import Any

import numpy as np
import sympy as sp

from .._inputs import refuse
from ..exact import reduce_trig
from ..text import language
from . import reading
from .messages import say, wrap
from .reading import Malformed, canonical_symbol, figures_of

#: relative tolerance for an answer computed to full precision (of the expected answer's size)
RTOL = 1e-6
#: an answer typed to fewer significant figures than this is never called correct
MIN_FIGURES = 3
#: a computed answer within this of the expected one (component by component), but not to
#: RTOL: the "rounded" hint, which says how closely it agrees ("1 part in 10^k")
ROUGH_RTOL = 1e-2
#: the random rational points at which expressions are compared, when expanding is not enough
SEED = 20060318
N_POINTS = 6

STATUSES = ("unanswered", "correct", "incorrect", "malformed", "error")
#: a verdict is printed in lines of at most this many characters
WIDTH = 88


# ----------------------------------------------------------------------------- the verdict


@dataclass(frozen=True, repr=False)
class CheckResult:
    """The verdict on one answer; printing it (or showing it in a cell) shows ``message``.

    ``message`` is the verdict in full, one line for the verdict and one for the hint or the
    reason; printed, its lines are wrapped at ``WIDTH`` characters.
    ``status`` is one of ``"unanswered"``, ``"correct"``, ``"incorrect"``, ``"malformed"``
    and ``"error"`` (the check itself failed: a fault of the check, never of the answer);
    ``hint_name`` names the mistake the answer matched (``"factor_2"``, ``"order"``,
    ``"degrees"``, ``"units"``, ``"sign"``, ``"rounded"``...) or is ``None``.

    >>> from rotkin import checks
    >>> result = checks.exercise_7([0, 0, 0])
    >>> result.correct, result.status, result.hint_name
    (False, 'incorrect', None)
    """

    exercise: int
    status: str
    message: str
    hint_name: str | None = None

    def __post_init__(self):
        if self.status not in STATUSES:
            raise refuse("CheckResult", "status", f"must be one of {STATUSES}; got {self.status!r}")

    @property
    def correct(self) -> bool:
        """Whether the answer is right."""
        return self.status == "correct"

    def __str__(self) -> str:
        """``message``, wrapped at word boundaries (a notebook's output breaks mid-word);
        Japanese between characters, at ``WIDTH`` columns (a wide character takes two)."""
        return "\n".join(wrap(line, WIDTH) for line in self.message.split("\n"))

    __repr__ = __str__


@dataclass(frozen=True)
class Target:
    """A named mistake: the answer it produces, and the hint that says what went wrong.

    ``verdict`` replaces "not yet ✗" on the verdict's first line (a true but unfinished
    answer, say).
    """

    hint_name: str
    value: Any
    hint: str
    verdict: str | None = None


@dataclass(frozen=True)
class Exercise:
    """What a check needs to know of one exercise.

    ``kind`` is one of :data:`reading.KINDS`; ``expected`` the right answer in the form the
    reader gives (a float array, a sympy expression or list of them, a tuple of frozensets
    of term names); ``mistakes`` the named mistakes; ``generic_hint`` the hint for any other
    wrong answer; ``practises`` the notebook a hint about the working names. ``symbols``,
    ``functions`` and ``axis_symbols`` are the names an expression may use (see
    :mod:`.reading`); ``labels`` and ``choice_hints`` belong to the "term sets" kind: the
    situations' labels, and ``(label, term) -> sentence`` for each wrong choice.
    """

    number: int
    kind: str
    expected: Any
    mistakes: tuple[Target, ...]
    generic_hint: str
    practises: str
    symbols: tuple[str, ...] = ()
    functions: tuple[str, ...] = ()
    axis_symbols: tuple[str, ...] = ()
    labels: tuple[str, ...] = ()
    choice_hints: Mapping[tuple[str, str], str] = field(default_factory=dict)

    @property
    def symbolic(self) -> bool:
        return self.kind.startswith("expression")


# ----------------------------------------------------------------------------- the registry

_BUILDERS: dict[int, Callable[[], Exercise]] = {}
#: exercise number -> the (cached) builder of its Exercise, in number order
EXERCISES = MappingProxyType(_BUILDERS)


def exercise(number: int):
    """Register a builder as exercise ``number``'s (a decorator); the builder is cached.

    Adding an exercise is writing its data and one builder under ``@exercise(N)``; the
    builder's docstring becomes ``checks.exercise_N``'s.
    """

    def register(build: Callable[[], Exercise]):
        if number in _BUILDERS:
            raise refuse("exercise", "number", f"{number} is registered twice")
        # once per language: the hints are the catalog's words in the language in use
        built = functools.cache(lambda lang: build())

        @functools.wraps(build)
        def cached() -> Exercise:
            return built(language())

        entries = {**_BUILDERS, number: cached}
        _BUILDERS.clear()
        _BUILDERS.update(sorted(entries.items()))
        return cached

    return register


# ----------------------------------------------------------------------------- the checks

_RAISING = False


@contextlib.contextmanager
def reraising():
    """Inside this block a check re-raises its own internal errors (for the tests).

    Outside it, an internal error becomes a verdict with status ``"error"`` that says the
    fault is the check's, never the answer's.
    """
    global _RAISING
    before, _RAISING = _RAISING, True
    try:
        yield
    finally:
        _RAISING = before


def check(number: int, answer) -> CheckResult:
    """Check ``answer`` to exercise ``number``; the same as ``checks.exercise_<number>``.

    >>> from rotkin import checks
    >>> checks.check(3, None).status
    'unanswered'
    """
    if isinstance(number, bool) or not isinstance(number, numbers.Integral):
        raise refuse(
            "check", "number", f"must be an exercise number (an int); got {number!r}", TypeError
        )
    if number not in EXERCISES:
        raise refuse("check", "number", f"must be one of 1 to {len(EXERCISES)}; got {number}")
    if answer is None or answer is Ellipsis:
        return CheckResult(number, "unanswered", say("unanswered", n=number))
    try:
        ex = EXERCISES[number]()
        try:
            value = reading.read(ex, answer)
        except Malformed as why:
            wanted = reading.wanted(ex)
            return CheckResult(
                number, "malformed", say("malformed", n=number, why=why, wanted=wanted)
            )
        with np.errstate(over="ignore", invalid="ignore"):  # a huge answer is just wrong
            return _judge(ex, value)
    except Exception as err:
        if _RAISING:
            raise
        return CheckResult(number, "error", say("error", n=number, error=type(err).__name__))


def _judge(ex: Exercise, value) -> CheckResult:
    if ex.kind == "term sets":
        return _judge_choices(ex, value)
    if ex.symbolic:
        return _judge_symbolic(ex, value)
    return _judge_numeric(ex, value)


def _incorrect(ex: Exercise, compare: str, mistake: Target) -> CheckResult:
    """The verdict for a named mistake; its hint ends by naming the notebook to revisit
    (all but the "rounded" one, which is about typing, not about the working)."""
    hint = mistake.hint
    if mistake.hint_name != "rounded" and say("notebook word") not in hint:
        hint = say("revisit", hint=hint, where=ex.practises)
    verdict = mistake.verdict or say("not yet", compare=compare)
    return CheckResult(
        ex.number,
        "incorrect",
        say("line with hint", n=ex.number, verdict=verdict, hint=hint),
        mistake.hint_name,
    )


def _generic(ex: Exercise, compare: str, extra: str = "") -> CheckResult:
    verdict = say("not yet", compare=compare)
    hint = f"{ex.generic_hint}{extra}"
    return CheckResult(
        ex.number, "incorrect", say("line with hint", n=ex.number, verdict=verdict, hint=hint)
    )


# ----------------------------------------------------------------------------- numbers
# The rule: a component typed with k >= 3 significant figures agrees when it is the answer's
# component rounded to k figures or cut off to k figures (a float keeps no trailing zero,
# so 0.018 is also 0.0180: any k at least its own figures will do). A component whose answer
# is tiny (below TINY of the largest) agrees within the absolute place of the answer's
# largest component; a computed one (FULL_PRECISION figures) within RTOL of the vector's
# size; an int, a Fraction or a Rational is an exact value, which agrees when it is the
# answer or its rounding (or cut-off) at some k >= 3.

#: a component below this fraction of the vector's largest is judged at the place of the
#: largest component's last figure
TINY = 1e-3
#: "close": each component within this many units of its last typed figure
FEW_UNITS = 3
#: the answer is rounded for comparison from this many figures (its float noise removed)
CLEAN_FIGURES = 14
_MODES = (ROUND_HALF_UP, ROUND_HALF_EVEN, ROUND_DOWN)  # rounded (either way), or cut off


@dataclass(frozen=True)
class _Match:
    """How one component agrees with a target's: "exact", "computed" (within RTOL), "tiny"
    (within the largest's place) or "figures" (its rounding or cut-off to ``figures``)."""

    how: str
    figures: int = 0


def _clean(t: float) -> Decimal:
    """The target component as a decimal of CLEAN_FIGURES figures (no float noise: the cut-off
    of 0.1 computed as 0.09999999999999999 is 0.100, not 0.0999)."""
    with localcontext() as context:
        context.prec = CLEAN_FIGURES
        return +Decimal(t)


def _to_figures(t: Decimal, figures: int, mode: str) -> Decimal:
    """``t`` rounded (or cut off, ROUND_DOWN) to ``figures`` significant figures.

    >>> [str(_to_figures(Decimal("0.0179804"), 3, m)) for m in _MODES]
    ['0.0180', '0.0180', '0.0179']
    """
    return t.quantize(Decimal(1).scaleb(t.adjusted() - figures + 1), rounding=mode)


def _unit(typed: Decimal, figures: int) -> float:
    """One unit of the last of ``figures`` significant figures of ``typed``."""
    return 10.0 ** (typed.adjusted() - figures + 1)


def _component(a: float, typed, t: float, least: int, place: float, tol: float, tmax: float):
    """How the component ``a`` (typed as the decimal ``typed``, ``None`` if computed) agrees
    with the target's ``t``, to ``least`` figures at least; ``None`` if it does not.

    >>> _component(0.0179, Decimal("0.0179"), 0.0179804, 3, 0.0, 0.0, 0.0179804).figures
    3
    >>> _component(0.0163, Decimal("0.0163"), 0.0162057, 3, 0.0, 0.0, 0.0162057) is None
    True
    """
    if typed is None:  # computed to full precision
        return _Match("computed") if abs(a - t) <= tol else None
    if t == 0 or abs(t) < TINY * tmax:  # judged at the place of the largest component
        gap = abs(a - t)
        cut_off = gap < place and abs(a) <= abs(t) and a * t >= 0
        return _Match("tiny") if gap <= 0.5 * place or cut_off or gap <= tol else None
    if abs(a - t) <= 1e-12 * abs(t):
        return _Match("exact")
    own = figures_of(typed)
    if not own:
        return None  # a zero, for a component that is not
    target = _clean(t)
    for figures in range(max(least, own), CLEAN_FIGURES + 1):
        if any(typed == _to_figures(target, figures, mode) for mode in _MODES):
            return _Match("figures", figures)
    if own >= CLEAN_FIGURES - 1 and abs(a - t) <= _unit(typed, own):
        return _Match("figures", own)  # as fine as the float noise itself
    return None


def _components(answer: reading.Numbers) -> list[tuple[float, Any]]:
    return list(zip(answer.values.ravel().tolist(), answer.typed.ravel(), strict=True))


def _place(comps, tol: float) -> float:
    """One unit of the last figure of the answer's largest component (at least the
    MIN_FIGURES-th), where a tiny component is judged; ``tol`` if it was computed."""
    a, typed = max(comps, key=lambda c: abs(c[0]))
    if typed is None:
        return tol
    if a == 0:
        return 0.0
    return _unit(typed, max(figures_of(typed), MIN_FIGURES))


def _agree(comps, target, least: int, size: float) -> list:
    """Component by component, how the answer agrees with ``target`` (a :class:`_Match`, or
    ``None`` where it does not), to ``least`` significant figures at least."""
    target = np.asarray(target, dtype=float).ravel()
    tmax = float(np.max(np.abs(target)))
    tol = RTOL * (float(np.linalg.norm(target)) or size)
    place = _place(comps, tol)
    return [
        _component(a, typed, t, least, place, tol, tmax)
        for (a, typed), t in zip(comps, target.tolist(), strict=True)
    ]


def _judge_numeric(ex: Exercise, answer: reading.Numbers) -> CheckResult:
    comps = _components(answer)
    expected = np.asarray(ex.expected, dtype=float)
    size = float(np.linalg.norm(expected))
    right = _agree(comps, expected, MIN_FIGURES, size)
    if all(right):
        return CheckResult(ex.number, "correct", _correct_numeric(ex.number, comps, right))
    own = _agree(comps, expected, 1, size)  # at the figures typed, however few
    if all(own):  # right to the figures it has, but some have fewer than MIN_FIGURES
        short = [_own_figures(c) for c, m in zip(comps, right, strict=True) if m is None]
        return _incorrect(ex, _compare(comps, own), _too_few(min(short)))
    # the right answer at the student's figures has won; now a named mistake, matched by
    # the same rule at the figures typed (the nearest of those that match)
    matched = []
    for mistake in ex.mistakes:
        agreement = _agree(comps, mistake.value, MIN_FIGURES, size)
        if not all(agreement):  # 0.018 is -0.0180 with its zero lost, or -0.018 itself
            agreement = _agree(comps, mistake.value, 1, size)
        if all(agreement):
            gap = float(np.linalg.norm(answer.values - np.asarray(mistake.value, dtype=float)))
            matched.append((gap, len(matched), mistake, agreement))
    if matched:
        _, _, mistake, agreement = min(matched, key=lambda m: m[:2])
        return _incorrect(ex, _compare(comps, agreement), mistake)
    close = _close(comps, expected, own)
    if close is not None:
        return _incorrect(ex, _compare(comps, own), _rounded(ex, comps, own, close))
    return _generic(ex, _compare(comps, own), _agreeing_parts(ex, [m is not None for m in right]))


def _own_figures(comp) -> int:
    return figures_of(comp[1]) or 0


def _summary(figures: list[int]) -> str:
    """ "3 figures", "1 figure", "3 to 5 figures" (in the catalog's words)."""
    lo, hi = min(figures), max(figures)
    return _figures(lo) if lo == hi else say("figures range", lo=lo, hi=hi)


def _compare(comps, agreement) -> str:
    """How the answer was compared, for a "not yet" verdict: to the figures typed on the
    components that do not simply equal the target (an exact 0 or -3 says nothing), or to
    RTOL if they were computed."""
    figures = [
        _own_figures(c)
        for c, m in zip(comps, agreement, strict=True)
        if c[1] is not None and _own_figures(c) and (m is None or m.how == "figures")
    ]
    if not figures:
        return say("compare rtol", rtol=f"{RTOL:g}")
    restored = [
        m.figures
        for c, m in zip(comps, agreement, strict=True)
        if m is not None and m.how == "figures" and m.figures > _own_figures(c)
    ]
    if restored:  # a rounding whose trailing zeros the float dropped
        matched = [m.figures for m in agreement if m is not None and m.how == "figures"]
        return say("compare restored", figures=_summary(matched))
    return say("compare typed", figures=_summary(figures))


def _correct_numeric(n: int, comps, right) -> str:
    matched = [m.figures for m in right if m.how == "figures"]
    if not matched:  # exact, or computed: nothing was rounded
        return say("line", n=n, verdict=say("correct rtol", rtol=f"{RTOL:g}"))
    restored = any(
        m.how == "figures" and m.figures > _own_figures(c)
        for c, m in zip(comps, right, strict=True)
    )
    key = "correct restored" if restored else "correct typed"
    return say("line", n=n, verdict=say(key, figures=_summary(matched)))


def _close(comps, expected, own) -> list[int] | None:
    """The indices of the components that miss, if each of them is close: a typed one
    within FEW_UNITS units of its last figure (and typed to MIN_FIGURES at least), a computed
    one within ROUGH_RTOL of its size; ``None`` if one of them is not close."""
    target = np.asarray(expected, dtype=float).ravel()
    tmax = float(np.max(np.abs(target)))
    off = []
    for i, ((a, typed), t, m) in enumerate(zip(comps, target.tolist(), own, strict=True)):
        if m is not None:
            continue
        if typed is None:
            near = abs(a - t) <= ROUGH_RTOL * max(abs(t), TINY * tmax)
        else:
            k = figures_of(typed)
            near = bool(k) and k >= MIN_FIGURES and abs(a - t) <= FEW_UNITS * _unit(typed, k)
        if not near:
            return None
        off.append(i)
    return off


#: the names of a vector's components and a matrix's columns, as hints say them
_PARTS = {"vector": ("components", ("x", "y", "z")), "matrix": ("columns", ("1st", "2nd", "3rd"))}
_PARTS["expression vector"] = _PARTS["vector"]


def _rounded(ex: Exercise, comps, own, off: list[int]) -> Target:
    """The "rounded" hint for a close answer: for a typed one, which component misses its
    last figures (when one does); for a computed one, how closely it agrees."""
    typed_off = [i for i in off if comps[i][1] is not None]
    if not typed_off:
        target = np.asarray(ex.expected, dtype=float).ravel()
        tmax = float(np.max(np.abs(target)))
        gap = max(abs(comps[i][0] - target[i]) / max(abs(target[i]), TINY * tmax) for i in off)
        missed = say("rounded rtol", rtol=f"{RTOL:g}")
        return Target("rounded", None, say("rounded", parts=_agreement(gap), missed=missed))
    which = ""
    if ex.kind in _PARTS and len(off) == 1:
        parts, names = _PARTS[ex.kind]
        index = off[0] if ex.kind == "vector" else off[0] % 3  # a matrix: its column
        which = say(f"close which {parts}", name=say(f"part {names[index]}"))
    figures = _summary([figures_of(comps[i][1]) for i in typed_off])
    each = say("close each number" if ex.kind == "number" else "close each component")
    return Target("rounded", None, say("close typed", which=which, each=each, figures=figures))


def _agreement(gap: float) -> int:
    """How closely an answer agrees, as 10^k in "1 part in 10^k", for a relative gap.

    k is -log10(gap) rounded, so 1.1e-3 is "1 part in 1000"; it stays below the k of RTOL.

    >>> [_agreement(g) for g in (1.1e-3, 4e-3, 9e-3, 2e-6)]
    [1000, 100, 100, 100000]
    """
    k = round(-math.log10(gap))
    return 10 ** min(max(k, 1), round(-math.log10(RTOL)) - 1)


def _too_few(figures: int) -> Target:
    return Target("rounded", None, say("too few", figures=_figures(figures), least=MIN_FIGURES))


def _figures(n: int) -> str:
    return say("figure" if n == 1 else "figures", n=n)


def _agreeing_parts(ex: Exercise, same: list[bool]) -> str:
    """A sentence saying which component (or column) of a wrong answer is the odd one: the
    one that does not agree when the others do, the one that does when the others do not,
    or none; at most one is named."""
    if ex.kind not in _PARTS:
        return ""
    parts, names = _PARTS[ex.kind]
    if ex.kind == "matrix":
        same = [all(same[3 * row + k] for row in range(3)) for k in range(3)]
    good = [n for n, s in zip(names, same, strict=True) if s]
    bad = [n for n, s in zip(names, same, strict=True) if not s]
    if not bad:
        return ""
    if len(bad) == 1:
        return say(f"disagree one {parts}", names=say(f"part {bad[0]}"))
    if len(good) == 1:
        return say(f"agree one {parts}", names=say(f"part {good[0]}"))
    return say(f"agree none {parts}")


# ----------------------------------------------------------------------------- expressions


def _is_zero(difference: sp.Expr, target: sp.Expr) -> str:
    """ "exact" if the difference expands to 0, "points" if it is 0 at N_POINTS random
    rational points (exactly where the value is rational, to 30 digits otherwise), "near" if
    it holds floats and is below 1e-9 of the answer's size there, "" if it is not zero."""
    difference = sp.expand(difference)
    if difference == 0:
        return "exact"
    symbols = sorted(difference.free_symbols | target.free_symbols, key=str)
    floats = bool(difference.atoms(sp.Float))
    rng = random.Random(SEED)
    how = "points"
    for _ in range(N_POINTS):
        point = {s: sp.Rational(rng.randint(-40, 40), rng.randint(1, 9)) for s in symbols}
        value = difference.xreplace(point)
        if value == 0:
            continue
        if value.has(sp.nan, sp.zoo, sp.oo, -sp.oo):
            return ""
        if value.is_Rational and not floats:
            return ""
        size = abs(complex(value.evalf(30)))
        scale = abs(complex(target.xreplace(point).evalf(30)))
        if size > (1e-9 * (1 + scale) if floats else 1e-20 * (1 + scale)):
            return ""
        if floats and size > 1e-20 * (1 + scale):
            how = "near"  # not 0: below the tolerance only
    return how


def equal_symbolic(ex: Exercise, answer, target) -> str:
    """How an expression answer (or list of them) equals ``target``: "exact", "points",
    "near" or ""."""
    if ex.kind == "expression":
        return _is_zero(answer - target, target)
    ways = [_is_zero(a - t, t) for a, t in zip(answer, target, strict=True)]
    if not all(ways):
        return ""
    return next((how for how in ("near", "points") if how in ways), "exact")


def _symbolic_correct(how: str) -> str:
    """The verdict on a right expression: "exact" (it expands to 0), "points" or "near"."""
    if how == "exact":
        return say("correct exact")
    return say(f"correct {how}", count=N_POINTS)


def _judge_symbolic(ex: Exercise, answer) -> CheckResult:
    n = ex.number
    compare = say("compare symbolic")
    if ex.axis_symbols:
        answer, verdict = _reduce_on_unit_axis(ex, answer)
        if verdict is not None:
            return _incorrect(ex, compare, verdict)
    if ex.kind == "expression" and not answer.free_symbols and ex.expected.free_symbols:
        hint = say("constant", names=", ".join([*ex.symbols, *ex.functions]))
        return _incorrect(ex, compare, Target("constant", None, hint))
    how = equal_symbolic(ex, answer, ex.expected)
    if how:
        return CheckResult(n, "correct", say("line", n=n, verdict=_symbolic_correct(how)))
    for mistake in ex.mistakes:
        if equal_symbolic(ex, answer, mistake.value):
            return _incorrect(ex, compare, mistake)
    same = (
        [bool(_is_zero(a - e, e)) for a, e in zip(answer, ex.expected, strict=True)]
        if ex.kind == "expression vector"
        else []  # one expression: no parts to agree or not
    )
    return _generic(ex, compare, _agreeing_parts(ex, same))


def _reduce_on_unit_axis(ex: Exercise, answer):
    """An answer that still holds C_x, C_y, C_z, reduced with |ê| = 1; and a verdict if due."""
    axis = tuple(canonical_symbol(name) for name in ex.axis_symbols)
    entries = answer if isinstance(answer, list) else [answer]
    if not any(e.free_symbols & set(axis) for e in entries):
        return answer, None
    names = ", ".join(ex.axis_symbols)
    unit_sum = " + ".join(f"{c}²" for c in ex.axis_symbols)
    reduced = [reduce_trig(e, unit_axis=axis) for e in entries]
    left = set().union(*(e.free_symbols & set(axis) for e in reduced))
    if left:
        held = ", ".join(c for c in ex.axis_symbols if canonical_symbol(c) in left)
        hint = say("axis dependent", held=held, unit_sum=unit_sum)
        return answer, Target("axis_dependent", None, hint)
    reduced = reduced if isinstance(answer, list) else reduced[0]
    if equal_symbolic(ex, reduced, ex.expected):
        hint = say("not reduced", unit_sum=unit_sum, names=names)
        verdict = say("not reduced verdict", names=names)
        return answer, Target("not_reduced", None, hint, verdict)
    return reduced, None


# ----------------------------------------------------------------------------- term sets


def _judge_choices(ex: Exercise, answer: tuple[frozenset, ...]) -> CheckResult:
    """Right or not, situation by situation. The hint names one situation only, the first
    not yet right, and in it one term the answer lists wrongly as vanishing (with why it
    does not), or else says that a term that vanishes is missing, never which: the key is
    not given away."""
    n, count = ex.number, len(ex.labels)
    wrong = [
        (label, given, right)
        for label, given, right in zip(ex.labels, answer, ex.expected, strict=True)
        if given != right
    ]
    if not wrong:
        verdict = say("correct situations", count=count)
        return CheckResult(n, "correct", say("line", n=n, verdict=verdict))
    label, given, right = wrong[0]
    extra = sorted(given - right)
    if extra:
        hint, name = ex.choice_hints[label, extra[0]], f"{label}:{extra[0]}"
    else:
        hint, name = say("ex16 missing", label=label, generic=ex.generic_hint), f"{label}:missing"
    good = count - len(wrong)
    verdict = say("situations right" if good else "situations none right", right=good, count=count)
    hint = say("revisit", hint=hint, where=ex.practises)
    return CheckResult(n, "incorrect", say("line with hint", n=n, verdict=verdict, hint=hint), name)
