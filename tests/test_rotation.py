"""rotkin.rotation: skew, vee, rotation_matrix, angular_velocity."""

import math

import numpy as np
import pytest
import sympy as sp
from hypothesis import given, settings
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays

from rotkin import angular_velocity, reduce_trig, rotation_matrix, skew, vee

finite = st.floats(-1e3, 1e3, allow_nan=False, allow_infinity=False)
vectors = arrays(float, 3, elements=finite)
angles = st.floats(-10.0, 10.0, allow_nan=False)
axes = vectors.filter(lambda v: np.linalg.norm(v) > 1e-3)

C_x, C_y, C_z, phi = sp.symbols("C_x C_y C_z phi", real=True)


# ----------------------------------------------------------------------------- skew / vee


@given(vectors, vectors)
def test_skew_is_the_cross_product(w, x):
    np.testing.assert_allclose(skew(w) @ x, np.cross(w, x), atol=1e-9 * (1 + np.abs(w).max() ** 2))


@given(vectors)
def test_vee_inverts_skew(w):
    assert np.array_equal(vee(skew(w)), w)
    assert np.array_equal(skew(w), -skew(w).T)


def test_skew_and_vee_broadcast_over_batches():
    w = np.arange(24.0).reshape(2, 4, 3)
    W = skew(w)
    assert W.shape == (2, 4, 3, 3)
    assert np.array_equal(W[1, 2], skew(w[1, 2]))
    assert np.array_equal(vee(W), w)


def test_skew_symbolic_is_exact():
    w = sp.Matrix(sp.symbols("w_x w_y w_z"))
    x = sp.Matrix(sp.symbols("x y z"))
    assert (skew(w) * x - w.cross(x)).expand() == sp.zeros(3, 1)
    assert vee(skew(w)) == w
    assert skew([1, sp.Rational(1, 2), 3]) == sp.Matrix(
        [[0, -3, sp.Rational(1, 2)], [3, 0, -1], [-sp.Rational(1, 2), 1, 0]]
    )


def test_vee_refuses_a_matrix_that_is_not_skew():
    with pytest.raises(ValueError, match=r"vee: W is not skew-symmetric"):
        vee(np.eye(3))
    with pytest.raises(ValueError, match=r"vee: W is not skew-symmetric: W\[0,1\]"):
        vee(sp.Matrix([[0, 1, 0], [1, 0, 0], [0, 0, 0]]))
    with pytest.raises(ValueError, match="not skew-symmetric"):
        vee(np.stack([skew([1, 2, 3]), np.ones((3, 3))]))


def test_vee_accepts_rounding_but_not_more():
    W = skew([1.0, 2.0, 3.0])
    W[0, 1] += 1e-13
    np.testing.assert_allclose(vee(W), [1, 2, 3], atol=1e-8)
    with pytest.raises(ValueError, match="atol"):
        vee(W, atol=-1)


@pytest.mark.parametrize("atol", [-(2**63) - 1, 10**400, float("inf"), float("nan"), True])
def test_vee_refuses_a_tolerance_out_of_range_by_name(atol):
    """Ints past int64 and float64 (found by hypothesis in test_reliability) are refused by
    name like any other bad tolerance, not by numpy's own TypeError."""
    with pytest.raises(ValueError, match="vee: atol must be a non-negative finite number"):
        vee(skew([1.0, 2.0, 3.0]), atol=atol)
    np.testing.assert_allclose(vee(skew([1.0, 2.0, 3.0]), atol=2**63 + 1), [1, 2, 3])


def test_vee_symbolic_sees_through_trigonometry():
    t = sp.symbols("t")
    W = sp.Matrix([[0, -(sp.sin(t) ** 2 + sp.cos(t) ** 2), 0], [1, 0, 0], [0, 0, 0]])
    assert vee(W) == sp.Matrix([0, 0, 1])


# ----------------------------------------------------------------------------- rotation_matrix


def test_the_note_matrix_entry_by_entry():
    V = 1 - sp.cos(phi)
    s, c = sp.sin(phi), sp.cos(phi)
    note = sp.Matrix(
        [
            [c + C_x**2 * V, -C_z * s + C_y * C_x * V, C_y * s + C_x * C_z * V],
            [C_z * s + C_x * C_y * V, c + C_y**2 * V, -C_x * s + C_y * C_z * V],
            [-C_y * s + C_x * C_z * V, C_x * s + C_y * C_z * V, c + C_z**2 * V],
        ]
    )
    assert rotation_matrix(sp.Matrix([C_x, C_y, C_z]), phi) == note


@settings(max_examples=200)
@given(axes, angles)
def test_rotation_properties(axis, angle):
    R = rotation_matrix(axis, angle)
    e = axis / np.linalg.norm(axis)
    np.testing.assert_allclose(R.T @ R, np.eye(3), atol=1e-12)
    assert math.isclose(np.linalg.det(R), 1.0, abs_tol=1e-12)
    np.testing.assert_allclose(R @ e, e, atol=1e-12)
    np.testing.assert_allclose(rotation_matrix(axis, -angle), R.T, atol=1e-12)


@given(axes, angles, angles)
def test_rotations_about_one_axis_compose(axis, a, b):
    R = rotation_matrix(axis, a) @ rotation_matrix(axis, b)
    np.testing.assert_allclose(R, rotation_matrix(axis, a + b), atol=1e-11)


@given(axes, angles)
def test_numeric_matches_symbolic(axis, angle):
    e = axis / np.linalg.norm(axis)
    exact = rotation_matrix(sp.Matrix(e.tolist()), sp.Float(angle, 30))
    np.testing.assert_allclose(
        np.array(exact, dtype=float), rotation_matrix(axis, angle), atol=1e-12
    )


def test_axis_length_does_not_matter_numerically():
    np.testing.assert_allclose(
        rotation_matrix([0, 0, 5], 0.3), rotation_matrix([0, 0, 1], 0.3), atol=1e-8
    )


def test_columns_are_where_i_j_k_go():
    R = rotation_matrix([0, 0, 1], np.pi / 2)
    np.testing.assert_allclose(R[:, 0], [0, 1, 0], atol=1e-8)
    np.testing.assert_allclose(R[:, 1], [-1, 0, 0], atol=1e-8)


def test_rotation_batches_broadcast():
    rng = np.random.default_rng(0)
    axis = rng.normal(size=(5, 1, 3))
    angle = rng.normal(size=(4,))
    R = rotation_matrix(axis, angle)
    assert R.shape == (5, 4, 3, 3)
    np.testing.assert_allclose(R[3, 2], rotation_matrix(axis[3, 0], angle[2]), atol=1e-8)


def test_symbolic_rotation_is_exact():
    R = rotation_matrix([0, 0, 1], sp.pi / 3)
    assert R[0, 1] == -sp.sqrt(3) / 2 and not R.atoms(sp.Float)
    e = sp.Matrix([1, 1, 1]) / sp.sqrt(3)
    R = rotation_matrix(e, 2 * sp.pi / 3)  # the cyclic permutation x -> y -> z
    assert sp.simplify(R - sp.Matrix([[0, 0, 1], [1, 0, 0], [0, 1, 0]])) == sp.zeros(3)


def test_symbolic_axis_must_be_unit_when_it_is_numbers():
    with pytest.raises(ValueError, match="unit vector; this one has length sqrt"):
        rotation_matrix(sp.Matrix([1, 1, 0]), phi)
    with pytest.raises(ValueError, match="zero vector"):
        rotation_matrix(sp.Matrix([0, 0, 0]), phi)
    rotation_matrix(sp.Matrix([0.6, 0.8, 0]), phi)  # floats: unit to rounding, accepted


def test_zero_axis_is_refused():
    with pytest.raises(ValueError, match="rotation_matrix: axis is the zero vector"):
        rotation_matrix([0, 0, 0], 1.0)
    with pytest.raises(ValueError, match="zero vector"):
        rotation_matrix([[1, 0, 0], [0, 0, 0]], 1.0)


# ----------------------------------------------------------------------------- angular_velocity


def test_angular_velocity_about_a_fixed_axis():
    t = sp.symbols("t")
    theta = sp.Function("theta")(t)
    e = sp.Matrix([2, -1, 2]) / 3
    omega = angular_velocity(rotation_matrix(e, theta), t)
    assert (omega - e * theta.diff(t)).applyfunc(sp.simplify) == sp.zeros(3, 1)


def test_angular_velocity_of_a_product_is_on_fixed_axes():
    t = sp.symbols("t")
    a, b = sp.Function("a")(t), sp.Function("b")(t)
    R = rotation_matrix([0, 0, 1], a) * rotation_matrix([1, 0, 0], b)
    omega = angular_velocity(R, t)
    expected = sp.Matrix([sp.cos(a) * b.diff(t), sp.sin(a) * b.diff(t), a.diff(t)])
    assert (omega - expected).applyfunc(sp.simplify) == sp.zeros(3, 1)


def test_angular_velocity_needs_symbolic_input():
    t = sp.symbols("t")
    with pytest.raises(TypeError, match="angular_velocity: R must be a sympy Matrix"):
        angular_velocity(np.eye(3), t)
    with pytest.raises(TypeError, match="t must be a sympy Symbol"):
        angular_velocity(sp.eye(3), "t")
    with pytest.raises(ValueError, match="must be 3x3"):
        angular_velocity(sp.eye(2), t)


# ----------------------------------------------------------------------------- reduce_trig


def test_reduce_trig_is_an_exact_zero_test_for_rotation_algebra():
    a, b, c = sp.symbols("a b c")
    R = rotation_matrix([0, 0, 1], a) * rotation_matrix([1, 0, 0], b)
    R = R * rotation_matrix([0, 0, 1], c)
    assert reduce_trig(R.T * R - sp.eye(3)) == sp.zeros(3)
    assert reduce_trig(R.det()) == 1
    assert reduce_trig(sp.sin(a) ** 2) == 1 - sp.cos(a) ** 2


def test_reduce_trig_leaves_what_is_not_polynomial():
    a = sp.Symbol("a")
    expr = 1 / sp.sin(a) + sp.sqrt(sp.cos(a))
    assert reduce_trig(expr) == expr
    with pytest.raises(TypeError, match="reduce_trig: expr must be a sympy expression"):
        reduce_trig("sin(a)**2")


def test_vee_of_float_matrices_allows_rounding_only():
    W = sp.Matrix([[0, -0.1 - 0.2, 0], [0.3, 0, 0], [0, 0, 0]])
    assert vee(W) == sp.Matrix([0, 0, 0.3])
    with pytest.raises(ValueError, match="not skew-symmetric"):
        vee(sp.Matrix([[0, -0.3, 0], [0.4, 0, 0], [0, 0, 0]]))
    for atol in ("1e-9", -1):  # refused by name, as for numeric W
        with pytest.raises(ValueError, match="^vee: atol must be a non-negative"):
            vee(W, atol=atol)


def test_angular_velocity_of_three_rotations_is_reduced():
    t = sp.symbols("t")
    a, b, c = (sp.Function(n)(t) for n in "abc")
    R = rotation_matrix([0, 0, 1], a) * rotation_matrix([1, 0, 0], b)
    R = R * rotation_matrix([0, 0, 1], c)
    omega = angular_velocity(R, t)
    ad, bd, cd = (f.diff(t) for f in (a, b, c))
    expected = sp.Matrix(
        [
            sp.cos(a) * bd + sp.sin(a) * sp.sin(b) * cd,
            sp.sin(a) * bd - sp.cos(a) * sp.sin(b) * cd,
            ad + sp.cos(b) * cd,
        ]
    )
    assert sp.expand(omega - expected) == sp.zeros(3, 1)


def test_vee_atol_must_be_a_number_not_a_truth_value():
    with pytest.raises(ValueError, match="vee: atol must be a non-negative finite number"):
        vee(skew([1.0, 2.0, 3.0]), atol=True)
