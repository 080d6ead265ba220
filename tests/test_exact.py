"""rotkin.exact: the exact trigonometric reduction and random exact instants."""

import random

import pytest
import sympy as sp

from rotkin import exact_instant, reduce_trig, rotation_matrix

t = sp.Symbol("t")
C = sp.symbols("C_x C_y C_z", real=True)


def test_unit_axis_reduction_proves_orthogonality_for_any_unit_axis():
    phi = sp.Symbol("phi")
    R = rotation_matrix(sp.Matrix(C), phi)
    assert reduce_trig(R.T * R - sp.eye(3), unit_axis=C) == sp.zeros(3)
    assert reduce_trig(R.det() - 1, unit_axis=C) == 0
    # without |e| = 1 it is not an identity, and the reduction says so
    assert reduce_trig(R.T * R - sp.eye(3)) != sp.zeros(3)


def test_unit_axis_must_be_symbols():
    with pytest.raises(TypeError, match="reduce_trig: unit_axis must be three sympy symbols"):
        reduce_trig(C[0], unit_axis=(1, 2, 3))


def test_an_instant_is_exact_and_keeps_the_unit_circle():
    a, x = sp.Function("a")(t), sp.Function("x")(t)
    at = exact_instant(t, functions=[x], angles=[a], rng=random.Random(3))
    expr = x.diff(t, 2) * sp.cos(a) ** 2 + x * sp.sin(a) ** 2 + a.diff(t)
    value = expr.xreplace(at)
    assert value.is_Rational
    assert (sp.sin(a) ** 2 + sp.cos(a) ** 2).xreplace(at) == 1
    again = exact_instant(t, functions=[x], angles=[a], rng=random.Random(3))
    assert again == at  # a fixed seed gives the same instant


def test_an_instant_checks_what_reduction_would_prove():
    a = sp.Function("a")(t)
    rng = random.Random(1)
    identity = (sp.sin(a) ** 2 + sp.cos(a) ** 2) * a.diff(t) - a.diff(t)
    assert all(identity.xreplace(exact_instant(t, angles=[a], rng=rng)) == 0 for _ in range(5))
    wrong = sp.sin(a) * a.diff(t) - sp.cos(a) * a.diff(t)
    values = [wrong.xreplace(exact_instant(t, angles=[a], rng=rng)) for _ in range(5)]
    assert any(v != 0 for v in values)


@pytest.mark.parametrize(
    ("kwargs", "words"),
    [
        ({"t": "t", "rng": random.Random(0)}, "t must be a sympy Symbol"),
        ({"t": t, "rng": 0}, "rng must be a random.Random"),
        ({"t": t, "rng": random.Random(0), "order": -1}, "order must be a whole number"),
        ({"t": t, "rng": random.Random(0), "order": True}, "order must be a whole number"),
        (
            {"t": t, "rng": random.Random(0), "functions": [sp.Symbol("x")]},
            "functions must be functions of t",
        ),
        ({"t": t, "rng": random.Random(0), "angles": ["a"]}, "angles must be functions of t"),
    ],
)
def test_bad_input_to_exact_instant(kwargs, words):
    with pytest.raises((TypeError, ValueError), match=f"^exact_instant: {words}"):
        exact_instant(**kwargs)


def test_a_huge_order_is_refused_rather_than_run_for_ever():
    with pytest.raises(ValueError, match="order must be a whole number 0 to 10"):
        exact_instant(t, angles=[sp.Function("a")(t)], rng=random.Random(0), order=10**9)
