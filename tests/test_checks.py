"""rotkin.checks: each exercise check accepts the right answer, names each listed mistake,
and meets every malformed answer with a message instead of a traceback.

The right and the mistaken answers here are typed from the statements by hand (the formula
written out component by component), not taken from checks.py, so that a slip in the
module's own arithmetic would show.
"""

from __future__ import annotations

import math
import re

import nbformat
import numpy as np
import pytest
import sympy as sp

from notebook_tools import NOTEBOOKS
from rotkin import checks, rotation_matrix

EXERCISE_NB = NOTEBOOKS / "06_exercises.ipynb"
SOLUTIONS_NB = NOTEBOOKS / "solutions" / "06_exercises_solutions.ipynb"

deg = math.pi / 180
rpm = 2 * math.pi / 60

# ----------------------------------------------------------------------------- right answers

# 1: 120° about the diagonal takes i to j, j to k, k to i
R_1 = np.array([[0.0, 0, 1], [1, 0, 0], [0, 1, 0]])

# 4: the largest entry of R(dt) - (I + [w]x dt) about z is 1 - cos(w dt)
w_4 = 5 * deg
dt_4 = math.acos(1 - 1e-6) / w_4

# 5, 6: boat turn 5°/s about +z, antenna 24 rpm about the mast raked 15° aft (x forward)
W_5, s_5 = 5 * deg, 24 * rpm
b_5 = 15 * deg
omega_5 = [-s_5 * math.sin(b_5), 0, W_5 + s_5 * math.cos(b_5)]
alpha_6 = [0, -W_5 * s_5 * math.sin(b_5), 0]

# 7: merry-go-round 6 rpm, alpha 0.05, r = 2.5 i, v_rel = 1.2 i
w_7 = 6 * rpm
a_7 = [-(w_7**2) * 2.5, 0.05 * 2.5 + 2 * w_7 * 1.2, 0]

# 8: train north at 50 m/s, latitude 35°, axes (east, north, up)
E_8, lat = 7.292e-5, 35 * deg
cor_8 = [-2 * E_8 * 50 * math.sin(lat), 0, 0]

# 10, 11: boat 12 m/s turning to starboard at 4°/s, tightening at 0.5°/s² (omega along -z)
w_b, al_b = 4 * deg, 0.5 * deg
r_b, v_b, a_b = (300, 150, 180), (-40, 10, -3), (1.2, -6, 0.5)
v_10 = [12 - 40 + w_b * 150, 10 - w_b * 300, -3]
aB_11 = [0, -12 * w_b, 0]
euler_11 = [al_b * 150, -al_b * 300, 0]
cor_11 = [2 * w_b * 10, 2 * w_b * 40, 0]
cen_11 = [-(w_b**2) * 300, -(w_b**2) * 150, 0]
a_11 = np.add.reduce([aB_11, a_b, euler_11, cor_11, cen_11])

# 12: dropped from 100 m at 35° N: d = Omega g t^3 cos(lat) / 3, t = sqrt(2h/g)
t_12 = math.sqrt(2 * 100 / 9.81)
d_12 = E_8 * 9.81 * t_12**3 * math.cos(lat) / 3

# symbolic exercises: the student's symbols, with assumptions other than the module's
phi = sp.Symbol("phi")
Cx, Cy, Cz = sp.symbols("C_x C_y C_z")
wx, wy, wz = sp.symbols("omega_x omega_y omega_z")
t = sp.Symbol("t")
rho = sp.Symbol("rho")
th, Om = sp.Function("theta")(t), sp.Function("Omega")(t)
th1, th2, Omd = th.diff(t), th.diff(t, 2), Om.diff(t)
sin, cos = sp.sin(th), sp.cos(th)
# 9: the bead at rho (sin, 0, -cos) on a hoop spinning about k at Omega(t)
ax_9 = rho * (th2 * cos - th1**2 * sin) - Om**2 * rho * sin
ay_9 = 2 * Om * rho * th1 * cos + Omd * rho * sin
az_9 = rho * (th2 * sin + th1**2 * cos)
a_9 = [ax_9, ay_9, az_9]


def rodrigues(C, angle):
    C = np.asarray(C, dtype=float)
    K = np.array([[0, -C[2], C[1]], [C[2], 0, -C[0]], [-C[1], C[0], 0]])
    return (
        math.cos(angle) * np.eye(3) + math.sin(angle) * K + (1 - math.cos(angle)) * np.outer(C, C)
    )


RIGHT = {
    1: [
        R_1,
        R_1.tolist(),
        rotation_matrix(sp.Matrix([1, 1, 1]) / sp.sqrt(3), 2 * sp.pi / 3),
        rodrigues(np.ones(3) / math.sqrt(3), 120 * deg),
    ],
    2: [
        1 + 2 * sp.cos(phi),
        3 - 4 * sp.sin(phi / 2) ** 2,
        1 + 2 * sp.cos(sp.Symbol("phi", real=True)),
    ],
    3: [[wy, -wx, 0], sp.Matrix([wy, -wx, 0]), sp.Matrix([[wy, -wx, 0]])],
    4: [dt_4, math.sqrt(2e-6) / w_4, np.float32(dt_4) * 1.0, [dt_4]],
    5: [omega_5, np.array(omega_5)[:, None]],
    6: [alpha_6, tuple(alpha_6)],
    7: [a_7, np.array(a_7)],
    8: [cor_8],
    9: [
        a_9,
        sp.Matrix(a_9),
        [ax_9, 2.0 * Om * rho * th1 * cos + Omd * rho * sin, az_9],
        [
            sp.expand(ax_9),
            ay_9,
            rho * sp.sqrt(th2**2 + th1**4) * sp.sin(th + sp.atan2(th1**2, th2)),
        ],
    ],
    10: [v_10],
    11: [a_11, a_11.tolist()],
    12: [d_12, sp.Float(d_12)],
}


@pytest.mark.parametrize(
    "number, answer",
    [(n, a) for n, answers in RIGHT.items() for a in answers],
    ids=[f"ex{n}-{i}" for n, answers in RIGHT.items() for i in range(len(answers))],
)
def test_each_check_accepts_the_right_answer(number, answer):
    result = checks.check(number, answer)
    assert result.status == "correct", result.message
    assert result.correct and result.hint_name is None
    assert "correct ✓" in repr(result) and str(result) == repr(result)


# ----------------------------------------------------------------------------- the mistakes


def with_(vector, index, value):
    out = list(map(float, vector))
    out[index] = value
    return out


MISTAKES = [
    # 1
    (1, rodrigues(np.ones(3) / math.sqrt(3), 120), "degrees"),
    (1, R_1.T, "transpose"),
    (1, rodrigues(np.ones(3), 120 * deg), "axis_not_unit"),
    # 2
    (2, 3 * sp.cos(phi), "forgot_V"),
    (2, 1 + 4 * sp.cos(phi), "sign"),
    (2, 3, "constant"),
    (2, sp.Integer(1), "constant"),
    # the trace as it comes, still in C_x, C_y, C_z: right on a unit axis, not yet reduced
    (2, 3 * sp.cos(phi) + (Cx**2 + Cy**2 + Cz**2) * (1 - sp.cos(phi)), "not_reduced"),
    (2, sp.cos(phi) * (3 - Cx**2 - Cy**2 - Cz**2) + Cx**2 + Cy**2 + Cz**2, "not_reduced"),
    (2, 3 * sp.cos(phi) + (Cx**2 + Cy**2) * (1 - sp.cos(phi)), "axis_dependent"),
    # a mistaken trace still in C_x, C_y, C_z gets the mistake's own hint
    (2, 3 * sp.cos(phi) * (Cx**2 + Cy**2 + Cz**2), "forgot_V"),
    # 3
    (3, [-wy, wx, 0], "order"),
    (3, [0, wz, -wy], "wrong_vector"),
    (3, [-wz, 0, wx], "wrong_vector"),
    # 4
    (4, math.acos(1 - 1e-6) / 5, "units"),
    (4, 1000 * dt_4, "units"),
    (4, 1e-6 / w_4, "error_order"),
    (4, math.sqrt(1e-6) / w_4, "half"),
    (4, (6e-6) ** (1 / 3) / w_4, "wrong_entry"),
    (4, round(dt_4, 4), "rounded"),
    # 5
    (5, [-s_5 * math.sin(b_5), 0, 5 + s_5 * math.cos(b_5)], "units"),
    (5, [-24 * math.sin(b_5), 0, W_5 + 24 * math.cos(b_5)], "units"),
    (5, [-0.4 * math.sin(b_5), 0, W_5 + 0.4 * math.cos(b_5)], "units"),
    (5, [-s_5 * math.sin(15), 0, W_5 + s_5 * math.cos(15)], "degrees"),
    (5, [s_5 * math.sin(b_5), 0, W_5 + s_5 * math.cos(b_5)], "sign"),
    (5, [-s_5 * math.sin(b_5), 0, s_5 * math.cos(b_5)], "forgot_Omega"),
    (5, [-s_5 * math.cos(b_5), 0, W_5 + s_5 * math.sin(b_5)], "rake_angle"),
    (5, [-s_5 * math.sin(b_5), 0, -W_5 + s_5 * math.cos(b_5)], "sign"),
    (5, [s_5 * math.sin(b_5), 0, W_5 - s_5 * math.cos(b_5)], "sign"),
    # 6
    (6, [0, W_5 * s_5 * math.sin(b_5), 0], "order"),
    (6, [0, 0, 0], "forgot_Omega_x_omega_rel"),
    (6, [0, -5 * s_5 * math.sin(b_5), 0], "units"),
    (6, [0, -W_5 * 24 * math.sin(b_5), 0], "units"),
    (6, [0, -W_5 * 0.4 * math.sin(b_5), 0], "units"),
    (6, [0, -W_5 * s_5 * math.sin(15), 0], "degrees"),
    (6, [0, -W_5 * s_5 * math.cos(b_5), 0], "rake_angle"),
    # 7
    (7, with_(a_7, 1, 0.125 + w_7 * 1.2), "factor_2"),
    (7, with_(a_7, 1, 0.125 - 2 * w_7 * 1.2), "order"),
    (7, with_(a_7, 1, -0.125 + 2 * w_7 * 1.2), "order"),
    (7, with_(a_7, 1, -0.125 - 2 * w_7 * 1.2), "order"),
    (7, with_(a_7, 0, w_7**2 * 2.5), "sign"),
    (7, with_(a_7, 1, 2 * w_7 * 1.2), "forgot_euler"),
    (7, with_(a_7, 1, 0.125), "forgot_coriolis"),
    (7, with_(a_7, 0, 0), "forgot_centripetal"),
    (7, [-36 * 2.5, 0.125 + 2 * 6 * 1.2, 0], "units"),
    (7, [-0.01 * 2.5, 0.125 + 2 * 0.1 * 1.2, 0], "units"),
    (7, [-0.987, 1.633, 0], "rounded"),
    # 8
    (8, [-E_8 * 50 * math.sin(lat), 0, 0], "factor_2"),
    (8, [2 * E_8 * 50 * math.sin(lat), 0, 0], "order"),
    (8, [-2 * E_8 * 50 * math.sin(35), 0, 0], "degrees"),
    (8, [-2 * E_8 * 180 * math.sin(lat), 0, 0], "units"),
    (8, [-2 * E_8 * 50 * math.cos(lat), 0, 0], "latitude"),
    (8, [-2 * (2 * math.pi / 86400) * 50 * math.sin(lat), 0, 0], "solar_day"),
    (8, [float(f"{cor_8[0]:.3g}"), 0, 0], "rounded"),
    (8, [-2 * E_8 * 50, 0, 0], "vertical"),
    (8, [0, 0, 0], "equator"),
    (8, [-2 * E_8 * 180 * 3.6 * math.sin(lat), 0, 0], "units"),
    # 9
    (9, [ax_9, Om * rho * th1 * cos + Omd * rho * sin, az_9], "factor_2"),
    (9, [ax_9, -2 * Om * rho * th1 * cos + Omd * rho * sin, az_9], "order"),
    (9, [ax_9, 2 * Om * rho * th1 * cos - Omd * rho * sin, az_9], "order"),
    (9, [ax_9 + 2 * Om**2 * rho * sin, ay_9, az_9], "sign"),
    (9, [-(Om**2) * rho * sin, ay_9, 0], "forgot_a_rel"),
    (9, [rho * th2 * cos - Om**2 * rho * sin, ay_9, rho * th2 * sin], "a_rel"),
    (9, [ax_9, 2 * Om * rho * th1 * cos, az_9], "forgot_euler"),
    (9, [ax_9, Omd * rho * sin, az_9], "forgot_coriolis"),
    (9, [ax_9 + Om**2 * rho * sin, ay_9, az_9], "forgot_centripetal"),
    # a constant Omega symbol stands for Omega(t): its rate is then zero
    (9, [ax_9, ay_9 - Omd * rho * sin, az_9], "forgot_euler"),
    # theta a plain symbol: r.diff(t) is zero, as if the bead sat still
    (9, [-(Om**2) * rho * sin, Omd * rho * sin, 0], "bead_still"),
    (9, [-(sp.Symbol("Omega") ** 2) * rho * sp.sin(sp.Symbol("theta")), 0, 0], "bead_still"),
    # 10
    (10, [-40 + w_b * 150, 10 - w_b * 300, -3], "forgot_v_B"),
    (10, [12 - 40 - w_b * 150, 10 + w_b * 300, -3], "order"),
    (10, [12 - 40 + w_b * 0.15, 10 - w_b * 0.30, -3], "units"),
    (10, [12 - 40 + 4 * 150, 10 - 4 * 300, -3], "degrees"),
    (10, [12 - 40, 10, -3], "forgot_omega_x_r"),
    (10, [12 + w_b * 150, -w_b * 300, 0], "forgot_v_rel"),
    # 11
    (11, a_11 - aB_11, "forgot_a_B"),
    (11, a_11 - 2 * np.array(aB_11), "sign"),
    (
        11,
        np.add.reduce([[0, 12 * w_b, 0], a_b, np.negative(euler_11), np.negative(cor_11), cen_11]),
        "sign",
    ),
    (11, a_11 - euler_11, "forgot_euler"),
    (11, a_11 - np.array(cor_11) / 2, "factor_2"),
    (11, a_11 - 2 * np.array(cor_11), "order"),
    (11, a_11 - 2 * np.array(euler_11), "order"),
    (11, a_11 - 2 * np.array(euler_11) - 2 * np.array(cor_11), "order"),
    (11, a_11 - (1 - 1e-3) * np.array(euler_11) - (1 - 1e-3) * np.array(cen_11), "units"),
    (11, a_11 - cen_11, "forgot_centripetal"),
    (11, np.round(a_11, 3), "rounded"),
    (11, np.round(a_11, 1), "rounded"),
    (11, a_11 - 2 * np.array(cor_11) - 2 * np.array(aB_11), "sign"),
    (11, a_11 - a_b, "forgot_a_rel"),
    (11, a_11 + [0, -12 * al_b, 0], "a_B"),
    # 12
    (12, E_8 * 9.81 * t_12**3 * math.sin(lat) / 3, "latitude"),
    (12, d_12 / 2, "factor_2"),
    (12, E_8 * 9.81 * t_12**3 * math.cos(35) / 3, "degrees"),
    (12, -d_12, "sign"),
    (12, 3 * d_12, "integration"),
    (12, 100 * d_12, "units"),
    (12, (2 * math.pi / 86400) * 9.81 * t_12**3 * math.cos(lat) / 3, "solar_day"),
    (12, 1000 * d_12, "units"),
    (12, d_12 / 1000, "units"),
    (12, float(f"{d_12 / 1000:.3g}"), "units"),  # rounded, relative to its own size
    (12, round(d_12, 3), "rounded"),
]


def boat_in_degrees():
    w, al = np.array([0, 0, -4.0]), np.array([0, 0, -0.5])
    r = np.array(r_b, dtype=float)
    return np.add.reduce(
        [
            np.cross(w, [12, 0, 0]),
            a_b,
            np.cross(al, r),
            2 * np.cross(w, v_b),
            np.cross(w, np.cross(w, r)),
        ]
    )


MISTAKES.append((11, boat_in_degrees(), "degrees"))


@pytest.mark.parametrize(
    "number, answer, hint_name",
    MISTAKES,
    ids=[f"ex{n}-{h}-{i}" for i, (n, _, h) in enumerate(MISTAKES)],
)
def test_each_listed_mistake_gets_its_named_hint(number, answer, hint_name):
    result = checks.check(number, answer)
    assert result.status == "incorrect", result.message
    assert not result.correct
    assert result.hint_name == hint_name, result.message
    assert "not yet ✗" in result.message and "Hint:" in result.message


def test_every_mistake_the_module_knows_is_exercised_here():
    """Each mistaken answer the module computes, not just each hint name, is met above."""
    heard = {}
    for number, answer, _ in MISTAKES:
        heard.setdefault(number, []).append(checks.check(number, answer).message)
    for number, build in checks.EXERCISES.items():
        for mistake in build().mistakes:
            assert any(mistake.hint in m for m in heard[number]), (number, mistake.hint_name)


def test_mistakes_are_told_apart_from_the_answer_and_each_other():
    """Otherwise a right answer could draw a hint, or a hint name the wrong mistake."""
    for number, build in checks.EXERCISES.items():
        ex = build()
        if ex.symbolic:
            for m in ex.mistakes:
                assert not checks._equal_symbolic(ex, m.value, ex.expected), (number, m.hint_name)
            continue
        scale = np.linalg.norm(ex.expected)
        values = [ex.expected] + [m.value for m in ex.mistakes]
        for i, a in enumerate(values):
            for b in values[i + 1 :]:
                assert np.linalg.norm(np.subtract(a, b)) > 100 * checks.RTOL * scale, number


def test_an_unknown_wrong_answer_gets_the_general_hint_and_what_already_agrees():
    result = checks.exercise_7([-0.5, 1.0, 0.0])
    assert result.status == "incorrect" and result.hint_name is None
    assert "notebook 04" in result.message and "z component already agrees" in result.message
    result = checks.exercise_9([ax_9, 3 * Om * rho * th1 * cos, az_9])
    assert result.hint_name is None and "x and z components already agree" in result.message
    assert "None of the columns" in checks.exercise_1(np.eye(3) * 2).message


# the notebook each exercise practises, as 06's table lists it
PRACTISED_IN = {1: "01", 2: "01", 3: "02", 4: "02", 5: "03", 6: "03"}
PRACTISED_IN |= {7: "04", 8: "04", 9: "04", 10: "05", 11: "05", 12: "04-05"}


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


@pytest.mark.parametrize(
    "answer, parts",
    [
        (round(d_12, 3), 1000),  # 0.018 for 0.01798...: off by 1.1e-3, not "1 part in 100"
        (d_12 * (1 + 5e-3), 100),
        (d_12 * (1 + 3e-4), 10000),
        (d_12 * (1 + 2e-6), 100000),  # never "1 part in 10^6": it missed 1e-6
    ],
)
def test_a_close_answer_is_told_how_closely_it_agrees(answer, parts):
    result = checks.exercise_12(answer)
    assert result.hint_name == "rounded", result.message
    assert f"agrees to about 1 part in {parts}, but not to 1e-06" in result.message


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
}
SYMBOLIC_MALFORMED = {
    "sympy nan": sp.nan,
    "an unknown symbol": sp.Symbol("x"),
    "a relation": sp.Eq(sp.Symbol("phi"), 1),
    "a matrix": sp.eye(3),
    "a numpy bool": np.bool_(True),
}


def malformed_cases():
    for number, build in checks.EXERCISES.items():
        kind = build().kind
        cases = dict(COMMON_MALFORMED)
        cases["the wrong length"] = WRONG_SHAPE[kind]
        if kind.startswith("expression"):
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
    assert "2 components" in checks.exercise_7([1, 2]).message
    assert "NaN or infinity" in checks.exercise_4(float("nan")).message
    assert "symbol(s) x" in checks.exercise_12(sp.Symbol("x")).message
    assert "do not line up" in checks.exercise_1([[1, 2, 3], [4, 5], [6]]).message
    assert "2x3 array" in checks.exercise_11([[1, 2, 3], [4, 5, 6]]).message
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
    assert result.status == "incorrect" and "y and z components already agree" in result.message
    # a shape message says what the answer is, and then once what the exercise asks for
    message = checks.exercise_1(np.eye(2)).message
    assert "it is a 2x2 array." in message and message.count("asks for") == 1


def test_exact_sympy_numbers_count_as_numbers():
    assert checks.exercise_4(sp.acos(1 - sp.Rational(1, 10**6)) / (5 * sp.pi / 180)).correct
    assert checks.exercise_1(sp.Matrix(R_1.astype(int).tolist())).correct


def test_a_check_never_raises_on_odd_input():
    odd = [
        object(),
        np.zeros((0, 3)),
        np.zeros((3, 3, 3)),
        [[[]]],
        1e308,
        -0.0,
        b"1",
        sp.zoo,
        1 / sp.Symbol("phi"),
        sp.Matrix([sp.Symbol("t")]),
        range(3),
        [[1, 2, 3]],
    ]
    for number in checks.EXERCISES:
        for value in odd:
            result = checks.check(number, value)
            assert result.status in checks.STATUSES


def test_check_refuses_an_unknown_exercise_number():
    with pytest.raises(ValueError, match="check: number must be one of 1 to 12"):
        checks.check(13, 1.0)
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


# ----------------------------------------------------------------------------- no give-away


def expected_numbers(number):
    ex = checks.EXERCISES[number]()
    if ex.symbolic:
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


# ----------------------------------------------------------------------------- the notebooks


def cells(path):
    return nbformat.read(path, as_version=4).cells


def tagged(path, prefix):
    return [c.source for c in cells(path) if c.source.startswith(prefix)]


def test_both_notebooks_state_the_same_exercises_with_the_same_givens():
    for prefix in ("## Exercise", "# givens"):
        assert tagged(EXERCISE_NB, prefix) == tagged(SOLUTIONS_NB, prefix), prefix
    titles = tagged(EXERCISE_NB, "## Exercise")
    assert [int(re.match(r"## Exercise (\d+)", t).group(1)) for t in titles] == list(
        checks.EXERCISES
    )


def check_outputs(path):
    found = {}
    for cell in cells(path):
        m = re.fullmatch(r"checks\.exercise_(\d+)\(answer_\1\)", cell.source.strip())
        if m:
            found[int(m.group(1))] = "".join(
                o.get("data", {}).get("text/plain", "") for o in cell.outputs
            )
    return found


def test_the_exercise_notebook_ships_blank_and_reveals_nothing():
    answers = [c.source for c in cells(EXERCISE_NB) if c.source.startswith("answer_")]
    assert answers == [f"answer_{n} = None  # your answer here" for n in checks.EXERCISES]
    outputs = check_outputs(EXERCISE_NB)
    assert sorted(outputs) == list(checks.EXERCISES)
    for number, text in outputs.items():
        assert text.startswith(f"Exercise {number}: not answered yet."), text


def test_the_solutions_notebook_gets_every_check_correct():
    outputs = check_outputs(SOLUTIONS_NB)
    assert sorted(outputs) == list(checks.EXERCISES)
    for number, text in outputs.items():
        assert text.startswith(f"Exercise {number}: correct ✓"), text
