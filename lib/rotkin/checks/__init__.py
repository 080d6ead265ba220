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

* **numbers, vectors, matrices**: correct when the answer agrees with the expected one to
  the precision it was typed with (one unit of the last significant figure of its largest
  component), if that is at least 3 significant figures; an exact answer, or one computed
  to full precision, must agree to ``RTOL`` = 1e-6 relative. The verdict says how many
  figures agree. A named mistake is recognised when rounded too; of the targets an answer
  agrees with, the nearest wins. A float keeps no trailing zero (0.0180 is 0.018): an
  answer with fewer than 3 figures that is a target correctly rounded to 3 figures or more
  counts as that many ("correct ✓, to 3 figures"). Other answers with fewer than 3 figures,
  or close but not to their own precision: the ``rounded`` hint.
* **expressions**: symbols are matched by name (``phi``, ``omega_x``, the functions
  ``theta(t)`` and ``Omega(t)``), then the difference from the target is expanded; if that
  is not already 0, it is evaluated at 6 random rational points (a fixed seed), and the
  verdict says so. An answer to exercise 2 that still holds C_x, C_y, C_z is first reduced
  with C_x^2 + C_y^2 + C_z^2 = 1 (:func:`rotkin.reduce_trig`).
* **term sets** (exercise 16): one collection of term names per situation, compared as sets,
  with a hint for each wrong choice.

Every verdict, hint and reason is an entry of :mod:`rotkin.text`'s catalog (:mod:`.messages`
and each exercise module register theirs): after ``rotkin.use_language("ja")`` they come out
in Japanese, in the note's terms ("演習問題 12: 正解 ✓（入力した有効数字 4 桁まで一致）。"),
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
