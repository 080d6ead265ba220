"""Lecture 02's numbers and the guards that left it (issue "The lecture and its appendix").

The lecture (notebooks/02_small_angle_limit.ipynb and its Japanese twin) keeps one check per
formula. What it states beyond those checks is recomputed here, each time with rotkin and with
a route that could disagree:

* the finite-difference table: rotkin's sampled rotations against a point turned by
  quaternions (q r q*, which never builds Rodrigues' matrix), and the predicted gap
  (h/2)|ω × (ω × r_0)| against a second difference of the samples;
* the film of one step: every frame's two tips (the guard the lecture used to print);
* the wheel on a turntable: ω on the fixed and on the moving axes from finite differences of
  sampled rotations, and from sympy.physics.vector (a consistency check: it implements the
  same definitions);
* the restatement the lecture names as such: differentiating R(ê, ω t) r_0 at t = 0.

Fast: well under a few seconds.
"""

from __future__ import annotations

import base64

import nbformat
import numpy as np
import pytest
import sympy as sp

import rotkin
from notebook_tools import NOTEBOOKS

LECTURES = [
    NOTEBOOKS / "02_small_angle_limit.ipynb",
    NOTEBOOKS / "ja" / "02_small_angle_limit.ipynb",
]

#: the lecture's givens: axis, |ω| (rad/s), the point on the rotating axes (m), the steps (s)
E_HAT = np.array([2.0, 3.0, 6.0]) / 7.0
RATE = 1.5
R_POINT = np.array([1.0, 2.0, 0.5])
STEPS = np.logspace(-4, -1, 7)
OMEGA = RATE * E_HAT


def turned_by_rotkin(angle: float) -> np.ndarray:
    return rotkin.rotation_matrix(E_HAT, angle) @ R_POINT


def turned_by_quaternion(angle: float) -> np.ndarray:
    """R_POINT turned by ``angle`` about E_HAT as q r q*, q = (cos φ/2, sin φ/2 ê)."""
    w, u = np.cos(angle / 2), np.sin(angle / 2) * E_HAT
    return R_POINT + 2 * w * np.cross(u, R_POINT) + 2 * np.cross(u, np.cross(u, R_POINT))


def gaps(turn) -> tuple[np.ndarray, np.ndarray]:
    """The lecture's two gaps (m/s) for each step: the note's quotient and the central one."""
    v = np.cross(OMEGA, R_POINT)
    note, central = [], []
    for h in STEPS:
        ahead, now, behind = (turn(RATE * s) for s in (h, 0.0, -h))
        note.append(np.linalg.norm((ahead - now) / h - v))
        central.append(np.linalg.norm((ahead - behind) / (2 * h) - v))
    return np.array(note), np.array(central)


def stored_table(path) -> list[list[float]]:
    """The numbers of the finite-difference table as the lecture stores it (text twin)."""
    nb = nbformat.read(path, as_version=4)
    for cell in nb.cells:
        for output in cell.get("outputs", []):
            text = output.get("data", {}).get("text/plain", "")
            if text.startswith("h (s)"):
                return [[float(v) for v in line.split("|")] for line in text.splitlines()[2:]]
    raise AssertionError(f"{path.name}: no stored table under 'h (s)'")


def test_two_ways_of_turning_the_point_agree():
    for angle in (-0.3, 1e-4, 0.7, 2.5):
        assert np.allclose(turned_by_rotkin(angle), turned_by_quaternion(angle), atol=1e-14)


def test_the_gaps_close_like_h_and_h_squared_by_either_route():
    by_rotkin, by_quaternion = gaps(turned_by_rotkin), gaps(turned_by_quaternion)
    for a, b in zip(by_rotkin, by_quaternion, strict=True):
        assert np.allclose(a, b, rtol=1e-5, atol=1e-11)
    slopes = [np.polyfit(np.log10(STEPS), np.log10(g), 1)[0] for g in by_quaternion]
    assert abs(slopes[0] - 1) < 0.02 and abs(slopes[1] - 2) < 0.05, slopes


def test_the_predicted_gap_is_half_a_step_of_centripetal_acceleration():
    """(h/2)|ω × (ω × r_0)|, against the samples' own second difference (no formula for it)."""
    h = 1e-3
    second = (turned_by_quaternion(RATE * h) - 2 * R_POINT + turned_by_quaternion(-RATE * h)) / h**2
    centripetal = np.cross(OMEGA, np.cross(OMEGA, R_POINT))
    assert np.allclose(second, centripetal, rtol=1e-5)
    note, _ = gaps(turned_by_quaternion)
    assert np.allclose(note / (np.linalg.norm(second) / 2 * STEPS), 1, rtol=0.1)


@pytest.mark.parametrize("path", LECTURES, ids=lambda p: str(p.relative_to(NOTEBOOKS)))
def test_the_lecture_states_these_numbers(path):
    rows = stored_table(path)
    note, central = gaps(turned_by_quaternion)
    corner = np.linalg.norm(np.cross(OMEGA, np.cross(OMEGA, R_POINT))) / 2
    expected = [[h, g, corner * h, c] for h, g, c in zip(STEPS, note, central, strict=True)][::-2]
    assert len(rows) == len(expected)
    for row, want in zip(rows, expected, strict=True):
        assert np.allclose(row, want, rtol=6e-3), (row, want)  # printed to 3 figures


def test_every_frame_of_the_film_keeps_one_tip_on_the_circle():
    """The guard the lecture's film cell used to print: |R(dt) i| = 1, |(I + [ω]× dt) i| =
    √(1 + φ²), in every one of its 24 frames."""
    from matplotlib.figure import Figure

    from rotkin.figures import small_step_scene

    draw = small_step_scene(Figure(figsize=(2, 2), dpi=40).add_subplot(), max_angle=1.0)
    angles = np.linspace(0.0, 1.0, 24)
    tips = np.array([draw(angle) for angle in angles])
    assert np.allclose(np.linalg.norm(tips[:, 0], axis=1), 1)
    assert np.allclose(np.linalg.norm(tips[:, 1], axis=1), np.sqrt(1 + angles**2))


@pytest.mark.parametrize("path", LECTURES, ids=lambda p: str(p.relative_to(NOTEBOOKS)))
def test_the_stored_film_has_its_24_frames_and_stays_small(path):
    from rotkin.animation import gif_frame_count

    nb = nbformat.read(path, as_version=4)
    gifs = [
        base64.b64decode(o["data"]["image/gif"])
        for c in nb.cells
        for o in c.get("outputs", [])
        if "image/gif" in o.get("data", {})
    ]
    assert len(gifs) == 1 and gif_frame_count(gifs[0]) == 24 and len(gifs[0]) < 300_000


def test_differentiating_the_trajectory_restates_the_limit():
    """The lecture calls this a restatement, not a second route: a consistency check."""
    C = sp.symbols("C_x C_y C_z", real=True)
    w, t = sp.symbols("omega_norm t", positive=True)
    e, r_0 = sp.Matrix(C), sp.Matrix(sp.symbols("x y z", real=True))
    rate = (rotkin.rotation_matrix(e, w * t) * r_0).diff(t).subs(t, 0)
    assert (rate - (w * e).cross(r_0)).expand() == sp.zeros(3, 1)


#: the wheel of the lecture's last slide, in numbers: rad/s, rad/s, s
A, B, T = 0.4, 1.3, 0.7


def wheel(time: float) -> np.ndarray:
    return rotkin.rotation_matrix([0, 0, 1], A * time) @ rotkin.rotation_matrix([1, 0, 0], B * time)


def test_the_wheels_omega_on_both_axes_by_finite_differences():
    """The lecture's displayed columns, (b cos at, b sin at, a) on the fixed axes and
    (b, a sin bt, a cos bt) on the wheel's, against sampled rotations; at t = 0 both (b, 0, a)."""
    for time in (0.0, T):
        now = wheel(time)
        worst = []
        for h in (1e-2, 1e-3):
            rate = (wheel(time + h) - wheel(time - h)) / (2 * h)
            on_fixed = rotkin.vee(rate @ now.T, atol=1e-4)
            on_moving = rotkin.vee(now.T @ rate, atol=1e-4)
            fixed = [B * np.cos(A * time), B * np.sin(A * time), A]
            moving = [B, A * np.sin(B * time), A * np.cos(B * time)]
            worst.append(max(np.abs(on_fixed - fixed).max(), np.abs(on_moving - moving).max()))
        assert worst[1] < 1e-6 and (worst[0] < 1e-12 or 80 < worst[0] / worst[1] < 120), worst
    assert not np.allclose([B * np.cos(A * T), B * np.sin(A * T)], [B, A * np.sin(B * T)])


def test_the_wheels_omega_agrees_with_sympy_physics_vector():
    from sympy.physics.vector import ReferenceFrame, dynamicsymbols

    a, b = sp.symbols("a b", positive=True)
    t = dynamicsymbols._t  # the time sympy.physics.vector differentiates by
    N = ReferenceFrame("N")
    carrier = N.orientnew("carrier", "Axis", [a * t, N.z])
    spinning = carrier.orientnew("spinning", "Axis", [b * t, carrier.x])
    omega = spinning.ang_vel_in(N)
    fixed = sp.Matrix([b * sp.cos(a * t), b * sp.sin(a * t), a])
    moving = sp.Matrix([b, a * sp.sin(b * t), a * sp.cos(b * t)])
    assert (omega.to_matrix(N) - fixed).applyfunc(rotkin.reduce_trig) == sp.zeros(3, 1)
    assert (omega.to_matrix(spinning) - moving).applyfunc(rotkin.reduce_trig) == sp.zeros(3, 1)
