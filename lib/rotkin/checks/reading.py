"""Reading a student's answer into what the engine compares, or a :class:`Malformed` saying why
it cannot be read.

* **numbers, vectors, matrices** (:class:`Numbers`): floats, ints, ``Decimal``, ``Fraction``,
  ``mpmath.mpf``, numpy and sympy numbers (exact ones such as ``sp.pi / 3`` are evaluated),
  in a list or tuple (nested, or a column ``[[a], [b], [c]]``), a numpy array of any int or
  float dtype, an ``np.matrix``, a sympy ``Matrix`` (row or column) or ``Array``. Each number
  also says how many significant figures it was typed with (:func:`typed_figures`).
* **expressions**: sympy expressions whose symbols are matched by name (``phi``,
  ``omega_x``, the functions ``theta(t)`` and ``Omega(t)`` and their derivatives); vectors of
  them in the same containers.
* **term sets**: one collection of term names (:data:`rotkin.TERM_NAMES`) per situation, in a
  list or tuple, or a dict keyed by the situations' labels.

Strings are never evaluated.
"""

from __future__ import annotations

import functools
import numbers
import re
from dataclasses import dataclass
from decimal import Decimal, localcontext
from fractions import Fraction

import mpmath
import numpy as np
import sympy as sp
from sympy.core.function import AppliedUndef
from sympy.tensor.array import NDimArray

from .. import _inputs
from ..motion import TERM_NAMES
from .messages import refusal, say

KINDS = ("number", "vector", "matrix", "expression", "expression vector", "term sets")
SHAPES = {"number": (), "vector": (3,), "matrix": (3, 3)}
#: a float shown with this many significant figures or more was computed, not typed
FULL_PRECISION = 15


class Malformed(Exception):
    """An answer that cannot be read as what the exercise asks for; the text says why."""


@dataclass(frozen=True)
class Numbers:
    """A numeric answer: its values (shape (), (3,) or (3, 3)) and, component by component,
    the decimal number the student typed (``typed``, an object array of ``Decimal``, or
    ``None`` for a component computed to full precision, or an exact irrational number).

    A float is read as its shortest decimal (``repr``), the way it was typed; an int, a
    ``Fraction`` or a sympy ``Rational`` with a finite decimal as that decimal, exactly.
    """

    values: np.ndarray
    typed: np.ndarray


def figures_of(typed: Decimal | None) -> int | None:
    """The significant figures of a typed decimal (``None`` stays ``None``, 0 for zero).

    >>> [figures_of(Decimal(t)) for t in ("0.01798", "2.50", "1E+2", "0")]
    [4, 3, 1, 0]
    """
    if typed is None:
        return None
    if typed == 0:
        return 0
    return len("".join(map(str, typed.as_tuple().digits)).lstrip("0"))


def read(ex, answer):
    """The answer to exercise ``ex`` in the form the engine compares, or :class:`Malformed`."""
    if ex.kind == "term sets":
        return _read_choices(ex, answer)
    if ex.symbolic:
        return _read_symbolic(ex, answer)
    return read_numbers(ex.kind, answer)


def wanted(ex) -> str:
    """What the exercise asks for, as the malformed verdict's second line says it."""
    if ex.kind == "term sets":
        return say(f"wanted {ex.kind}", names=", ".join(TERM_NAMES), labels=", ".join(ex.labels))
    if ex.symbolic:
        return say(f"wanted {ex.kind}", names=allowed(ex))
    return say(f"wanted {ex.kind}")


def _describe(value) -> str:
    if isinstance(value, str):
        return say("the string", text=repr(value))
    name = type(value).__name__
    return say("an type" if name[0].lower() in "aeiou" else "a type", name=name)


# ----------------------------------------------------------------------------- numbers


def typed_figures(text: str) -> int:
    """The significant figures of a number written in decimal, e.g. ``repr`` of a float.

    Leading zeros do not count; trailing zeros of the mantissa do not either (a float keeps
    none: 0.0180 and 0.018 are the same float).

    >>> [typed_figures(t) for t in ("0.01798", "-1.633e-05", "100.0", "2.5", "7.292e-05")]
    [4, 4, 1, 2, 4]
    """
    mantissa = text.lower().lstrip("+-").split("e")[0].replace(".", "")
    return max(len(mantissa.strip("0")), 1)


def _typed_float(value: float, text: str, full: int = FULL_PRECISION) -> Decimal | None:
    """A float as the decimal it was typed as (``text``, its shortest form), trailing zeros
    dropped; ``None`` if it shows ``full`` significant figures or more (computed)."""
    if typed_figures(text) >= full and value != 0:
        return None
    return Decimal(text).normalize()


def _exact_decimal(value: Fraction) -> Decimal | None:
    """An exact fraction as its decimal, if that is finite and shorter than FULL_PRECISION
    figures; ``None`` otherwise (1/3, or a float's exact binary value: computed)."""
    with localcontext() as context:
        context.prec = 60
        decimal = Decimal(value.numerator) / Decimal(value.denominator)
    if Fraction(decimal) != value:
        return None
    decimal = decimal.normalize()
    return decimal if (figures_of(decimal) or 0) < FULL_PRECISION else None


def _translate(err: _inputs.BadInput, entry: bool = True) -> Malformed:
    """A refusal of :mod:`rotkin._inputs` reworded for a student: "it holds ..." (or "it is
    ..." for the whole answer) instead of "checks: answer holds ..."."""
    return Malformed(refusal(err.problem, entry))


def _entry(value) -> tuple[float, Decimal | None]:
    """One component as a float and the decimal it was typed as (:class:`Numbers`)."""
    if isinstance(value, (bool, np.bool_)):
        pass  # refused by _inputs below (a bool is an Integral)
    elif isinstance(value, (numbers.Integral, Fraction)):
        try:
            number = _finite(float(value))
        except OverflowError:
            raise Malformed(say("too large")) from None
        return number, _exact_decimal(
            Fraction(int(value)) if isinstance(value, numbers.Integral) else value
        )
    elif isinstance(value, Decimal):
        if not value.is_finite():
            raise Malformed(say("nan"))
        typed = value if (figures_of(value) or 0) < FULL_PRECISION else None
        return float(value), typed
    elif isinstance(value, np.floating):
        number = _finite(float(value))
        full = min(FULL_PRECISION, np.finfo(value.dtype).precision)  # float32: 6
        return number, _typed_float(number, np.format_float_positional(value, unique=True), full)
    elif isinstance(value, float):
        return _finite(value), _typed_float(value, repr(value))
    elif isinstance(value, mpmath.mpf):
        return _entry(float(value))
    elif isinstance(value, mpmath.mpc):
        raise Malformed(say("complex"))
    elif isinstance(value, sp.Float):  # typed as sp.Float(0.018), or computed with evalf
        return _entry(float(value))
    elif isinstance(value, sp.Rational):  # an exact integer or fraction
        return _entry(Fraction(int(value.p), int(value.q)))
    elif isinstance(value, numbers.Real) and not isinstance(value, sp.Basic):
        return _entry(float(value))
    try:  # exact sympy numbers (pi / 3: computed to full precision), and every refusal
        return _inputs.real_number("checks", "answer", value), None
    except _inputs.BadInput as err:
        raise _translate(err) from None


def _finite(number: float) -> float:
    if not np.isfinite(number):
        raise Malformed(say("nan division"))
    return number


def _nested(value):
    """Containers down to (float, typed decimal) pairs, with the same nesting."""
    if isinstance(value, np.ma.MaskedArray):
        if np.ma.is_masked(value):
            raise Malformed(say("masked"))
        value = np.asarray(value)
    if isinstance(value, np.matrix):
        value = np.asarray(value)
    if isinstance(value, np.ndarray):
        if value.size > 9:
            shape = "x".join(map(str, value.shape))
            raise Malformed(say("is shape", what=container(value), shape=shape))
        kind = value.dtype.kind
        if kind == "b":
            raise Malformed(say("truth values"))
        if kind == "c":
            raise Malformed(say("complex array"))
        if kind in "USV":
            raise Malformed(say("string array"))
        if value.ndim == 0:
            return _entry(value[()])
        return [_nested(v) for v in value]
    if isinstance(value, (sp.MatrixBase, NDimArray)):
        return _nested(value.tolist())
    if isinstance(value, (list, tuple)):
        return [_nested(v) for v in value]
    if isinstance(value, dict):
        raise Malformed(say("a dict"))
    if isinstance(value, (set, frozenset)):
        raise Malformed(say("a set"))
    if _is_number_like(value):
        return _entry(value)
    raise Malformed(say("is what", what=_describe(value), containers=say("containers")))


def container(value) -> str:
    """The container a student used, as a message names it: "a list", "a numpy array"..."""
    if isinstance(value, np.matrix):
        return say("an np.matrix")
    if isinstance(value, np.ndarray):
        return say("a numpy array")
    if isinstance(value, sp.MatrixBase):
        return say("a sympy Matrix")
    if isinstance(value, NDimArray):
        return say("a sympy Array")
    if type(value) in (list, tuple):
        return say(f"a {type(value).__name__}")
    return _describe(value)


def _is_number_like(value) -> bool:
    return (
        value is None
        or value is Ellipsis
        or isinstance(
            value, (str, numbers.Number, Decimal, mpmath.mpf, mpmath.mpc, sp.Basic, np.generic)
        )
    )


def read_numbers(kind: str, answer) -> Numbers:
    """A numeric answer of ``kind`` ("number", "vector", "matrix") as :class:`Numbers`."""
    if isinstance(answer, str):
        raise Malformed(say("a string answer", text=repr(answer)))
    nested = _nested(answer)
    try:
        array = np.array(_strip(nested, 0), dtype=float)
        typed = np.empty(array.shape, dtype=object)
        if array.ndim:
            typed[...] = _strip(nested, 1)
        else:
            typed[()] = _strip(nested, 1)
    except ValueError:
        raise Malformed(say("uneven")) from None
    want = SHAPES[kind]
    if array.shape != want:
        squeezed = [n for n in array.shape if n != 1]
        if kind != "matrix" and tuple(squeezed) == want:
            array, typed = array.reshape(want), typed.reshape(want)  # a column, a row
        elif array.ndim == 0:
            raise Malformed(say("a single number"))
        elif array.ndim == 1:
            raise Malformed(say("is components", what=container(answer), count=array.size))
        else:
            shape = "x".join(map(str, array.shape))
            raise Malformed(say("is shape", what=container(answer), shape=shape))
    try:
        array = _inputs.number_array("checks", "answer", array, want)  # the package's checks
    except _inputs.BadInput as err:
        raise _translate(err, entry=False) from None
    return Numbers(array, typed)


def _strip(nested, index: int):
    if isinstance(nested, tuple):
        return nested[index]
    return [_strip(v, index) for v in nested]


# ----------------------------------------------------------------------------- expressions


@functools.cache
def canonical_symbol(name: str) -> sp.Symbol:
    """The symbol the checks use for a name; the student's may carry other assumptions."""
    return sp.Symbol(name, real=True)


def derivative_symbol(function: str, order: int) -> sp.Symbol:
    """The symbol that stands for the ``order``-th time derivative of ``function(t)``."""
    return canonical_symbol(f"{function}" + "'" * order)


def allowed(ex) -> str:
    """The names an expression answer may use, as a student types them."""
    return ", ".join([*ex.symbols, *(f"{f}(t)" for f in ex.functions)])


def _read_expression(ex, value) -> sp.Expr:
    if value is None or value is Ellipsis:
        raise Malformed(say("empty entry"))
    if isinstance(value, str):
        raise Malformed(say("string expression", text=repr(value)))
    if isinstance(value, (list, tuple, np.ndarray, sp.MatrixBase, NDimArray)):
        raise Malformed(say("list in entry"))
    if isinstance(value, sp.Basic) and not isinstance(value, sp.Expr):
        raise Malformed(say("relation", value=value))
    if isinstance(value, mpmath.mpf):
        value = sp.Float(value)
    try:  # a number or a sympy expression, finite and not known to be complex
        expr = _inputs.symbolic_scalar("checks", "answer", value)
    except _inputs.BadInput as err:
        raise _translate(err) from None
    return _canonical(ex, expr)


def _canonical(ex, expr: sp.Expr) -> sp.Expr:
    """Rename the student's symbols, functions of t and their derivatives to the checks' own."""
    names_allowed = allowed(ex)
    replace = {}
    for d in sorted(expr.atoms(sp.Derivative), key=sp.default_sort_key):  # the first, always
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
            raise Malformed(say("plain symbol rate", derivative=d, name=f, quoted=repr(f.name)))
        if not ok:
            raise Malformed(say("unused derivative", derivative=d))
        replace[d] = derivative_symbol(f.func.__name__, d.derivative_count)
    canonical = set(replace.values())  # a third derivative is allowed, just not expected
    expr = expr.xreplace(replace)
    replace = {}
    for f in sorted(expr.atoms(AppliedUndef), key=sp.default_sort_key):
        name = f.func.__name__
        if name not in ex.functions or len(f.args) != 1 or str(f.args[0]) != "t":
            raise Malformed(say("unused function", function=f, names=names_allowed))
        replace[f] = derivative_symbol(name, 0)
    expr = expr.xreplace(replace)
    names = (*ex.symbols, *ex.axis_symbols)
    canonical |= {canonical_symbol(n) for n in names} | set(replace.values())
    replace = {}
    for symbol in sorted(expr.free_symbols, key=sp.default_sort_key):
        if symbol in canonical:
            continue
        if symbol.name in names:
            replace[symbol] = canonical_symbol(symbol.name)
        elif symbol.name in ex.functions:  # a constant where a function of t is expected
            replace[symbol] = derivative_symbol(symbol.name, 0)
        else:
            hint = say("derivatives as", f=ex.functions[0]) if ex.functions else ""
            raise Malformed(
                say("unused symbol", symbol=symbol, names=names_allowed, derivatives=hint)
            )
    expr = expr.xreplace(replace)
    if expr.is_real is False:
        raise Malformed(say("not real"))
    return expr


def _entries(answer) -> list:
    """A 3-vector's entries from any container a student would use, or Malformed."""
    received = container(answer)
    if isinstance(answer, np.matrix):
        answer = np.asarray(answer)
    if isinstance(answer, (sp.MatrixBase, NDimArray)):
        shape = tuple(answer.shape)
        answer = answer.tolist()
    elif isinstance(answer, np.ndarray):
        shape = answer.shape
        answer = answer.tolist()
    elif isinstance(answer, (list, tuple)):
        rows = [len(v) if isinstance(v, (list, tuple)) else None for v in answer]
        if all(r is None for r in rows):
            shape = (len(answer),)
        elif all(r is not None for r in rows) and len(set(rows)) == 1:
            shape = (len(answer), rows[0])
        else:
            raise Malformed(say("uneven entries"))
    else:
        what = _describe(answer)
        raise Malformed(say("is what components", what=what, containers=say("containers")))
    if len(shape) == 2 and 1 in shape:  # a column [[a], [b], [c]] or a row [[a, b, c]]
        answer = [v for row in answer for v in row]
        shape = (len(answer),)
    if len(shape) != 1:
        shape = "x".join(map(str, shape))
        raise Malformed(say("is shape components", what=received, shape=shape))
    if shape[0] != 3:
        raise Malformed(say("is components", what=received, count=shape[0]))
    return list(answer)


def _read_symbolic(ex, answer):
    if ex.kind == "expression" or isinstance(answer, str):
        return _read_expression(ex, answer)  # a string gets the same friendly message
    return [_read_expression(ex, e) for e in _entries(answer)]


# ----------------------------------------------------------------------------- term sets


def _read_choices(ex, answer) -> tuple[frozenset, ...]:
    labels = ex.labels
    if isinstance(answer, dict):
        unknown = [k for k in answer if k not in labels]
        if unknown:
            raise Malformed(say("unknown key", given=repr(unknown[0]), labels=", ".join(labels)))
        missing = [k for k in labels if k not in answer]
        if missing:
            raise Malformed(say("missing key", label=missing[0]))
        parts = [answer[k] for k in labels]
    elif isinstance(answer, (list, tuple)):
        if len(answer) != len(labels):
            raise Malformed(say("entry count", count=len(answer), wanted=len(labels)))
        parts = list(answer)
    else:
        raise Malformed(say("is what situations", what=_describe(answer)))
    return tuple(_read_names(label, part) for label, part in zip(labels, parts, strict=True))


#: words a student may use for a term, and the name they mean ("did you mean ...?")
MEANT = {
    "centrifugal": "centripetal",
    "a_b": "origin",
    "transport": "origin",
    "tangential": "euler",
    "a_rel": "relative",
}


def _term_name(text: str) -> str:
    """A term name as typed, in any case and with spaces around it, as rotkin names it."""
    return text.strip().lower()


def _suggested(text: str) -> str:
    """The list to suggest for a string typed where a list of names belongs: its words, if
    each is a term name, else an example."""
    words = [_term_name(w) for w in re.split(r"[\s,;]+", text.strip()) if w.strip()]
    if words and all(w in TERM_NAMES for w in words):
        return repr(words)
    return repr(["origin", "euler"])


def _read_names(label: str, part) -> frozenset:
    if part is None or part is Ellipsis:
        raise Malformed(say("empty situation", label=label))
    if isinstance(part, str):
        raise Malformed(
            say("string situation", label=label, text=repr(part), suggested=_suggested(part))
        )
    if not isinstance(part, (list, tuple, set, frozenset)):
        raise Malformed(say("is what situation", label=label, what=_describe(part)))
    names = []
    listed = ", ".join(map(repr, TERM_NAMES))
    for name in part:
        key = _term_name(name) if isinstance(name, str) else name
        if isinstance(key, str) and key in MEANT:
            raise Malformed(say("meant name", label=label, name=repr(name), meant=repr(MEANT[key])))
        try:
            names.append(_inputs.choice("checks", "answer", key, TERM_NAMES))
        except _inputs.BadInput as err:
            if err.problem == f"must be one of {listed}; got {key!r}":
                raise Malformed(
                    say("unknown name", label=label, names=listed, name=repr(name))
                ) from None
            raise Malformed(say("unknown name other", label=label, problem=err.problem)) from None
    return frozenset(names)
