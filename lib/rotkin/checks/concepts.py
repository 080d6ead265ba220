"""A conceptual exercise (notebooks 04-05): in five situations, which of the five acceleration
terms vanish (16). Each situation is given by representative vectors that fit its
description; the terms come from :func:`rotkin.acceleration_terms`, and each hint for a wrong
choice says which factor makes that term vanish, or not."""

from __future__ import annotations

from types import MappingProxyType

import numpy as np

from ..motion import TERM_NAMES, acceleration_terms, cross
from .data import vector
from .engine import Exercise, exercise
from .messages import entries, notebook, say

entries(
    {
        "ex16 choice": {
            "en": "In ({label}), {term} {verb}: {why}.",
            "ja": "({label}) では {term} は {verb}。{why}。",
        },
        "ex16 missing": {
            "en": "In ({label}), your list misses a term that vanishes; {generic}",
            "ja": "({label}) では、0 になる項がリストに足りない。{generic}",
        },
        "ex16 vanishes": {"en": "vanishes", "ja": "0 になる"},
        "ex16 stays": {"en": "does not vanish", "ja": "0 にならない"},
        "ex16 generic": {
            "en": "ask of each term which factor in it is zero, or which two vectors are parallel.",
            "ja": "各項について、どの因子が 0 か、あるいはどの 2 つのベクトルが平行かを"
            "考えること。",
        },
        "why origin still": {
            "en": "the origin B stays put (a_B = 0)",
            "ja": "原点 B は動かない（a_B = 0）",
        },
        "why origin moves": {
            "en": "the origin B accelerates (a_B ≠ 0)",
            "ja": "原点 B は加速している（a_B ≠ 0）",
        },
        "why relative still": {
            "en": "the point's velocity on the moving axes does not change (a_rel = 0)",
            "ja": "回転座標で見た点の速度は変わらない（a_rel = 0）",
        },
        "why relative changes": {
            "en": "the point's velocity on the moving axes changes (a_rel ≠ 0)",
            "ja": "回転座標で見た点の速度が変わる（a_rel ≠ 0）",
        },
        "why alpha zero": {
            "en": "the turn rate is constant at this instant (α = 0)",
            "ja": "この瞬間、角速度は変化していない（α = 0）",
        },
        "why r along alpha": {"en": "r lies along α", "ja": "r は α に平行である"},
        "why r off alpha": {
            "en": "α ≠ 0 and r is not along it",
            "ja": "α ≠ 0 で、r は α に平行でない",
        },
        "why omega zero": {"en": "ω = 0 at this instant", "ja": "この瞬間 ω = 0 である"},
        "why v_rel zero": {
            "en": "the point does not move on the moving axes (v_rel = 0)",
            "ja": "点は回転座標の上で動かない（v_rel = 0）",
        },
        "why v_rel along omega": {"en": "v_rel lies along ω", "ja": "v_rel は ω に平行である"},
        "why v_rel across omega": {
            "en": "the point moves on the axes across ω (ω ≠ 0, v_rel ≠ 0 and not along ω)",
            "ja": "点は回転座標の上で ω を横切る向きに動く（ω ≠ 0、v_rel ≠ 0 で ω に平行でない）",
        },
        "why on axis": {
            "en": "the point is on the axis of the turn (r along ω)",
            "ja": "点は回転軸の上にある（r は ω に平行）",
        },
        "why off axis": {
            "en": "ω ≠ 0 and the point is off the axis of the turn",
            "ja": "ω ≠ 0 で、点は回転軸の上にない",
        },
    }
)

#: label -> (r, v_rel, a_rel, omega, alpha, a_origin), SI, on the moving axes
SITUATIONS = MappingProxyType(
    {
        # a child standing still on a merry-go-round that turns at a constant rate
        "a": (vector(2, 0, 0), vector(0, 0, 0), vector(0, 0, 0), vector(0, 0, 1), None, None),
        # a bead sliding outward along a straight spoke at a steady speed, same platform
        "b": (vector(1, 0, 0), vector(0.5, 0, 0), vector(0, 0, 0), vector(0, 0, 1), None, None),
        # a drone keeping station above the radar of a boat turning at constant speed and rate
        "c": (
            vector(0, 0, 20),
            vector(0, 0, 0),
            vector(0, 0, 0),
            vector(0, 0, 0.05),
            None,
            cross(vector(0, 0, 0.05), vector(10, 0, 0)),
        ),
        # a point on a turntable's rim at the instant it starts from rest
        "d": (
            vector(0.15, 0, 0),
            vector(0, 0, 0),
            vector(0, 0, 0),
            vector(0, 0, 0),
            vector(0, 0, 2),
            None,
        ),
        # a lift rising at constant speed up the spin axis of a revolving tower
        "e": (vector(0, 0, 30), vector(0, 0, 2), vector(0, 0, 0), vector(0, 0, 0.01), None, None),
    }
)

TERM_TEXT = {
    "origin": "a_B",
    "relative": "a_rel",
    "euler": "α × r",
    "coriolis": "2 ω × v_rel",
    "centripetal": "ω × (ω × r)",
}


def _zero(v) -> bool:
    return v is None or not np.any(np.asarray(v))


def _parallel(a, b) -> bool:
    return not np.any(cross(a, b))


def _why(term: str, r, v_rel, a_rel, omega, alpha, a_origin) -> str:
    """Why ``term`` vanishes, or does not, in the situation given by these vectors."""
    return say(f"why {_reason(term, r, v_rel, a_rel, omega, alpha, a_origin)}")


def _reason(term: str, r, v_rel, a_rel, omega, alpha, a_origin) -> str:
    """The key (after "why ") of the reason ``term`` vanishes, or does not."""
    if term == "origin":
        return "origin still" if _zero(a_origin) else "origin moves"
    if term == "relative":
        return "relative still" if _zero(a_rel) else "relative changes"
    if term == "euler":
        if _zero(alpha):
            return "alpha zero"
        return "r along alpha" if _parallel(alpha, r) else "r off alpha"
    if term == "coriolis":
        if _zero(omega):
            return "omega zero"
        if _zero(v_rel):
            return "v_rel zero"
        return "v_rel along omega" if _parallel(omega, v_rel) else "v_rel across omega"
    if _zero(omega):
        return "omega zero"
    return "on axis" if _parallel(omega, r) else "off axis"


@exercise(16)
def exercise_16() -> Exercise:
    """Exercise 16 (notebooks 04-05): which acceleration terms vanish in five situations; one
    list of names from ``rotkin.TERM_NAMES`` per situation (a) to (e).

    >>> from rotkin import checks
    >>> checks.exercise_16(["origin"]).status
    'malformed'
    """
    expected, hints = [], {}
    for label, vectors in SITUATIONS.items():
        terms = acceleration_terms(*vectors)
        vanish = frozenset(name for name in TERM_NAMES if not np.any(terms[name]))
        expected.append(vanish)
        for name in TERM_NAMES:
            why = _why(name, *vectors)
            verb = say("ex16 vanishes" if name in vanish else "ex16 stays")
            hints[label, name] = say(
                "ex16 choice", label=label, term=TERM_TEXT[name], verb=verb, why=why
            )
    return Exercise(
        16,
        "term sets",
        tuple(expected),
        (),
        say("ex16 generic"),
        notebook("04-05"),
        labels=tuple(SITUATIONS),
        choice_hints=MappingProxyType(hints),
    )
