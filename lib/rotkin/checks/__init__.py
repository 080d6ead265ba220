"""Self-checks for the exercises of notebook 06: is this answer right, and if not, why not?

``checks.exercise_N(answer)`` (or ``checks.check(N, answer)``) compares a student's answer
with the expected one **and** with the answers that the usual mistakes produce (the Coriolis
term without its factor 2, a cross product in the wrong order, degrees taken for radians, a
forgotten a_B or α × r, km for m, rpm or deg/s for rad/s, a wrong sign...). All of them are
computed from the exercise's data and the rotkin functions. The check returns a
:class:`CheckResult` whose printed form is the verdict:

* ``unanswered``: the answer is still ``None`` (or ``...``);
* ``correct``;
* ``incorrect``: "not yet", with a hint named by ``hint_name`` when the answer matches a
  known mistake (the hint says what went wrong and names the notebook to revisit, never
  the expected value);
* ``malformed``: the answer cannot be read as what the exercise asks for (a string, the
  wrong length, NaN, a sympy expression with symbols where a number is asked...);
* ``error``: the check itself failed, a fault of the check and never of the answer.

How answers are compared:

* **numbers, vectors, matrices**, component by component: a number typed with k ≥ 3
  significant figures is correct when it is the answer rounded to k figures, or cut off to
  k figures (``MIN_FIGURES`` = 3), each component on its own figures. A component whose
  answer is zero or tiny (below 10⁻³ of the largest) is judged at the place of the last
  figure of the largest one; a computed one (15 figures or more) must agree to ``RTOL`` =
  1e-6 of the vector's size; an int, a ``Fraction`` or a sympy ``Rational`` is an exact
  value, correct when it is the answer or its rounding at some k ≥ 3. A float keeps no
  trailing zero (0.0180 is 0.018): a component that is the answer's rounding at more
  figures than it shows counts so ("correct ✓, to 3 figures"). The right answer at the
  figures typed wins: fewer than 3 figures get the ``rounded`` hint ("give at least 3");
  a named mistake is recognised only when the answer is that mistake by the same rule
  (the nearest, if several); "close" (the ``rounded`` hint) is each component within a
  few units of its last figure, and names the one component that misses, if one does.
* **expressions**: symbols are matched by name (``phi``, ``omega_x``, the functions
  ``theta(t)`` and ``Omega(t)``), then the difference from the target is expanded; if that
  is not already 0, it is evaluated at 6 random rational points (a fixed seed), and the
  verdict says so (and, for an answer that holds floats, that it is 0 only to 1e-9). An
  answer to exercise 2 that still holds C_x, C_y, C_z is first reduced with
  C_x^2 + C_y^2 + C_z^2 = 1 (:func:`rotkin.reduce_trig`).
* **term sets** (exercise 16): one collection of term names per situation (any case, spaces
  around allowed; "centrifugal", "a_B", "transport", "tangential" get a "did you mean"),
  compared as sets. The hint names one situation only, the first not yet right, and in it
  one term listed wrongly, or says that a term that vanishes is missing, never which.

Every verdict, hint and reason is an entry of :mod:`rotkin.text`'s catalog (:mod:`.messages`
and each exercise module register theirs): after ``rotkin.use_language("ja")`` they come out
in Japanese, in the note's terms ("演習問題 12：正解 ✓（入力した有効数字 4 桁まで一致）。"),
from the same judgement.

Strings are never evaluated. The layout: :mod:`.reading` reads answers, :mod:`.engine`
compares them and writes verdicts; the exercises' data and the one ``slip`` helper every
mistake is built with are in :mod:`.data`, and each exercise is one builder in
:mod:`.rotations`, :mod:`.antenna`, :mod:`.moving`, :mod:`.boats` or :mod:`.concepts`.

>>> from rotkin import checks
>>> checks.exercise_1(None)
Exercise 1: not answered yet.
Replace None in answer_1 with your answer, run that cell, then run this one.
>>> checks.exercise_1("[[0, 0, 1], [1, 0, 0], [0, 1, 0]]").status
'malformed'
"""

from __future__ import annotations

from . import antenna, boats, concepts, moving, rotations  # noqa: F401 - they register
from .engine import (
    EXERCISES,
    MIN_FIGURES,
    ROUGH_RTOL,
    RTOL,
    STATUSES,
    WIDTH,
    CheckResult,
    check,
    reraising,
)


def _check_function(number: int):
    def check_exercise(answer) -> CheckResult:
        return check(number, answer)

    check_exercise.__name__ = check_exercise.__qualname__ = f"exercise_{number}"
    check_exercise.__doc__ = EXERCISES[number].__doc__
    return check_exercise


for _number in EXERCISES:
    globals()[f"exercise_{_number}"] = _check_function(_number)
del _number

__all__ = [
    "CheckResult",
    "EXERCISES",
    "MIN_FIGURES",
    "RTOL",
    "ROUGH_RTOL",
    "STATUSES",
    "WIDTH",
    "check",
    "reraising",
    *(f"exercise_{n}" for n in EXERCISES),
]
