"""rotkin.boat: the boat-and-helicopter physics, without any drawing library.

The motion is checked against the note's formula sheet and an exact sympy construction, the
scene's kinematics against rotkin.motion, and bad input against _inputs' refusals.
"""

from __future__ import annotations

import subprocess
import sys

import numpy as np
import pytest
import sympy as sp

import rotkin
from conftest import BOAT_NOTE as NOTE
from rotkin import boat


def test_import_rotkin_boat_does_not_import_matplotlib():
    code = (
        "import sys, rotkin.boat\n"
        "bad = sorted(m for m in sys.modules if m.split('.')[0] in {'matplotlib', 'ipywidgets'})\n"
        "print(bad)\n"
    )
    out = subprocess.run(
        [sys.executable, "-c", code], capture_output=True, text=True, check=True
    ).stdout.strip()
    assert out == "[]", f"import rotkin.boat pulled in: {out}"


def motion_args(**changes):
    args = {k: NOTE[k] for k in ("speed", "turn_rate", "r_AB", "v_rel", "a_rel")}
    args.update(changes)
    return args


# --------------------------------------------------------------------------- the motion


def test_boat_motion_runs_its_circle():
    t = np.linspace(-10, 10, 41)
    r_B, theta = boat.boat_motion(t, 15.0, 0.1)
    radius = 150.0
    np.testing.assert_allclose(np.hypot(r_B[:, 0], r_B[:, 1] - radius), radius)
    np.testing.assert_allclose(theta, 0.1 * t)
    assert np.all(r_B[:, 2] == 0)


def test_boat_motion_starts_at_the_origin_with_v_B_and_a_B():
    h = 1e-3
    (r_m, r_0, r_p), _ = boat.boat_motion(np.array([-h, 0.0, h]), 15.0, 0.2)
    assert np.array_equal(r_0, [0.0, 0.0, 0.0])
    np.testing.assert_allclose((r_p - r_m) / (2 * h), [15.0, 0.0, 0.0], atol=1e-6)
    np.testing.assert_allclose((r_p - 2 * r_0 + r_m) / h**2, [0.0, 15.0 * 0.2, 0.0], atol=1e-4)


def test_boat_motion_straight_and_right_turns():
    t = np.array([0.0, 1.0, 2.0])
    r_B, theta = boat.boat_motion(t, 10.0, 0.0)
    assert np.array_equal(r_B, [[0, 0, 0], [10, 0, 0], [20, 0, 0]]) and np.all(theta == 0)
    left, _ = boat.boat_motion(t, 10.0, 0.3)
    right, _ = boat.boat_motion(t, 10.0, -0.3)
    np.testing.assert_allclose(right[:, 1], -left[:, 1])
    np.testing.assert_allclose(right[:, 0], left[:, 0])
    tiny, _ = boat.boat_motion(t, 10.0, 1e-12)  # no 0/0 near a straight course
    np.testing.assert_allclose(tiny, r_B, atol=1e-9)


def test_helicopter_path_matches_the_exact_construction():
    t = sp.symbols("t", real=True)
    w = sp.pi / 36
    theta = w * t
    r_B = (15 / w) * sp.Matrix([sp.sin(theta), 1 - sp.cos(theta), 0])
    r_rel = (
        sp.Matrix([420, -212, sp.Rational("236.2")])
        + sp.Matrix([sp.Rational("-53.5"), sp.Rational("-6.6"), 2]) * t
        + sp.Matrix([sp.Rational("0.4"), 13, sp.Rational("-0.2")]) * t**2 / 2
    )
    r_A = r_B + rotkin.rotation_matrix(sp.Matrix([0, 0, 1]), theta) * r_rel
    times = np.array([-3.0, -0.5, 0.0, 1.25, 4.0])
    ours = boat.helicopter_path(times, **motion_args())
    exact = np.array([[float(c) for c in r_A.subs(t, s)] for s in times])
    assert ours.shape == (5, 3) and np.allclose(ours, exact, rtol=0, atol=1e-9)


def test_helicopter_path_derivatives_are_the_formula_sheet(scene):
    h = 1e-3
    r_m, r_0, r_p = boat.helicopter_path(np.array([-h, 0.0, h]), **motion_args())
    np.testing.assert_allclose(r_0, NOTE["r_AB"])
    np.testing.assert_allclose((r_p - r_m) / (2 * h), scene.velocity, atol=1e-5)
    np.testing.assert_allclose((r_p - 2 * r_0 + r_m) / h**2, scene.acceleration, atol=1e-4)


# --------------------------------------------------------------------------- the scene


def test_scene_kinematics_are_rotkins(scene):
    omega = [0.0, 0.0, NOTE["turn_rate"]]
    a_B = [0.0, 15.0 * NOTE["turn_rate"], 0.0]
    assert np.array_equal(scene.omega, omega) and np.array_equal(scene.v_B, [15.0, 0, 0])
    np.testing.assert_allclose(scene.a_B, a_B)
    assert np.array_equal(
        scene.velocity,
        rotkin.absolute_velocity(NOTE["r_AB"], NOTE["v_rel"], omega, [15.0, 0, 0]),
    )
    expected = rotkin.absolute_acceleration(
        NOTE["r_AB"], NOTE["v_rel"], NOTE["a_rel"], omega, None, a_B
    )
    assert np.array_equal(scene.acceleration, expected)
    assert list(scene.terms) == list(rotkin.TERM_NAMES)
    np.testing.assert_allclose(sum(scene.terms.values()), scene.acceleration)


def test_scene_reproduces_the_program_with_its_rounded_a_B():
    s = boat.boat_scene(**NOTE, a_B=[0, 1.309, 0])
    assert f"{s.acceleration[1]:.15g}" == "6.58596082669989"
    assert f"{s.velocity[0]:.15g}" == "-19.9995099288601"


@pytest.mark.parametrize(
    ("changes", "error", "words"),
    [
        ({"speed": "15"}, TypeError, "speed"),
        ({"speed": True}, TypeError, "speed"),
        ({"turn_rate": float("nan")}, ValueError, "turn_rate"),
        ({"turn_rate": [0.1]}, TypeError, "turn_rate"),
        ({"r_AB": [1, 2]}, ValueError, "r_AB"),
        ({"r_AB": [[1, 2, 3], [4, 5, 6]]}, ValueError, "r_AB"),
        ({"v_rel": [1, None, 3]}, TypeError, "v_rel"),
        ({"a_rel": [1, np.inf, 3]}, ValueError, "a_rel"),
        ({"a_B": [0, 1]}, ValueError, "a_B"),
        ({"a_B": [[0, 1, 0]] * 2}, ValueError, "a_B"),
    ],
)
def test_scene_refuses_bad_input(changes, error, words):
    with pytest.raises(error, match=words):
        boat.boat_scene(**{**NOTE, **changes})


@pytest.mark.parametrize(
    ("func", "args", "error", "words"),
    [
        (boat.boat_motion, ("1", 15, 0.1), TypeError, "^boat_motion: t "),
        (boat.boat_motion, (1.0, None, 0.1), TypeError, "speed"),
        (
            boat.helicopter_path,
            (1.0, 15, 0.1, [1, 2, 3], [1, 2], [0, 0, 0]),
            ValueError,
            "v_rel",
        ),
        (
            boat.helicopter_path,
            (1.0, None, 0.1, [1, 2, 3], [0, 0, 0], [0, 0, 0]),
            TypeError,
            "^helicopter_path: speed ",
        ),
        (
            boat.helicopter_path,
            ([0.0, 1.0], 15, 0.1, [[1, 2, 3]] * 3, [0, 0, 0], [0, 0, 0]),
            ValueError,
            "^helicopter_path: r_AB must be one 3-vector",
        ),
    ],
)
def test_motion_refuses_bad_input(func, args, error, words):
    with pytest.raises(error, match=words):
        func(*args)


# --------------------------------------------------------------------------- any time t


def sampled_motion(scene, t, h=1e-3):
    """The helicopter's fixed-frame position, velocity and acceleration at t, from central
    differences of rotkin.boat.helicopter_path (no formula sheet involved)."""
    s = scene

    def path(tt):
        return boat.helicopter_path(tt, s.speed, s.turn_rate, s.r_AB, s.v_rel, s.a_rel)

    v = (path(t + h) - path(t - h)) / (2 * h)
    a = (path(t + h) - 2 * path(t) + path(t - h)) / h**2
    return path(t), v, a


@pytest.mark.parametrize("t", [-10.0, -3.5, 0.0, 2.0, 10.0])
def test_moment_is_the_motion_differentiated(scene, t):
    m = boat.moment(scene, t)
    r, v, a = sampled_motion(scene, t)
    np.testing.assert_allclose(m["r_A"], r, atol=1e-9)
    np.testing.assert_allclose(m["v_A"], v, atol=1e-5)
    np.testing.assert_allclose(m["a_A"], a, atol=1e-4)
    r_B, theta = boat.boat_motion(t, scene.speed, scene.turn_rate)
    np.testing.assert_allclose(m["r_B"], r_B)
    assert m["theta"] == pytest.approx(theta)
    speed_B = np.linalg.norm(m["v_B"])
    assert speed_B == pytest.approx(scene.speed) and np.dot(m["v_B"], m["a_B"]) == pytest.approx(0)
    # the radar's view at t: what the boat's turned axes see
    np.testing.assert_allclose(m["R"] @ m["radar"].r_AB, m["r_A"] - m["r_B"], atol=1e-9)
    np.testing.assert_allclose(m["radar"].v_rel, scene.v_rel + scene.a_rel * t)


def test_moment_at_zero_is_the_scene(scene):
    m = boat.moment(scene, 0.0)
    np.testing.assert_allclose(m["R"], np.eye(3), atol=1e-15)
    np.testing.assert_allclose(m["v_A"], scene.velocity)
    np.testing.assert_allclose(m["a_A"], scene.acceleration)


def test_moment_refuses_what_is_not_a_scene():
    with pytest.raises(TypeError, match="^moment: scene must be a BoatScene"):
        boat.moment(NOTE, 1.0)


# ------------------------------------------------- a simple path over the ground (05)


@pytest.mark.parametrize("t", [-5.0, -1.5, 0.0, 2.0, 5.0])
def test_held_ground_is_a_parabola_over_the_ground(scene, t):
    """held="ground": the ground's a stays that of t = 0; what the radar sees at t is the
    helicopter's motion seen from the boat's turned axes (differences of its r_rel(t))."""
    m = boat.moment(scene, t, held="ground")
    np.testing.assert_allclose(m["a_A"], scene.acceleration, atol=1e-12)
    np.testing.assert_allclose(m["v_A"], scene.velocity + scene.acceleration * t, atol=1e-12)
    path = boat.helicopter_path(t, scene.speed, scene.turn_rate, scene.r_AB, scene.v_rel,
                                scene.a_rel, held="ground")  # fmt: skip
    np.testing.assert_allclose(m["r_A"], path, atol=1e-9)
    h = 1e-3

    def seen(tt):
        return boat.moment(scene, tt, held="ground")["radar"].r_AB

    np.testing.assert_allclose((seen(t + h) - seen(t - h)) / (2 * h), m["radar"].v_rel, atol=1e-5)
    a_rel = (seen(t + h) - 2 * seen(t) + seen(t - h)) / h**2
    np.testing.assert_allclose(a_rel, m["radar"].a_rel, atol=1e-3)
    np.testing.assert_allclose(m["R"] @ m["radar"].r_AB, m["r_A"] - m["r_B"], atol=1e-9)


def test_held_ground_moves_the_radar_s_a_rel_and_refuses_other_words(scene):
    a_rel = [boat.moment(scene, t, held="ground")["radar"].a_rel for t in (-5.0, 0.0, 5.0)]
    np.testing.assert_allclose(a_rel[1], scene.a_rel, atol=1e-12)
    assert np.linalg.norm(a_rel[0] - a_rel[1]) > 1 and np.linalg.norm(a_rel[2] - a_rel[1]) > 1
    with pytest.raises(ValueError, match="^moment: held must be one of 'radar', 'ground'"):
        boat.moment(scene, 1.0, held="boat")
    with pytest.raises(ValueError, match="^helicopter_path: held must be one of"):
        boat.helicopter_path(0.0, 15, 0.1, [1, 0, 0], [0, 0, 0], [0, 0, 0], held=None)
