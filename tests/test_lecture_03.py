"""Lecture 03 (notebooks/03_angular_velocity_and_acceleration.ipynb and its Japanese twin):
each number it states, recomputed here with rotkin and by an independent route, and the
guards that left the lecture (issue "The lecture and its appendix").

The lecture keeps one check per formula; what it shows without asserting (the pitfall's table,
the spin-up time, the picture of ω_rel carried round, the columns of [Ω]×) is asserted here,
and the stored outputs of both editions are read to see that they state these numbers.
Its figures (rotkin.spinfigures) are drawn in Japanese with every glyph in the font.
"""

from __future__ import annotations

import io
import re
import warnings

import matplotlib
import nbformat
import numpy as np
import pytest
import sympy as sp

import rotkin
from notebook_tools import NOTEBOOKS

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402

from rotkin import spinfigures  # noqa: E402

LECTURES = [
    NOTEBOOKS / "03_angular_velocity_and_acceleration.ipynb",
    NOTEBOOKS / "ja" / "03_angular_velocity_and_acceleration.ipynb",
]

#: the lecture's data: the note's turn (5°/s to the left), the radar's 24 rpm about k and
#: the propeller shaft's 1500 rpm about i, every vector on the boat's axes (rad/s)
RPM = 2 * np.pi / 60
OMEGA_TURN = np.array([0, 0, np.radians(5)])
RADAR = np.array([0, 0, 24 * RPM])
SHAFT = np.array([1500 * RPM, 0, 0])
NO_RATE = np.zeros(3)


def R_shaft(time):
    """The shaft's orientation on the fixed axes at time (s): the boat's turn, then the spin."""
    turn = rotkin.rotation_matrix([0, 0, 1], OMEGA_TURN[2] * time)
    return turn @ rotkin.rotation_matrix([1, 0, 0], SHAFT[0] * time)


def omega_sampled(R_of, time, h=1e-4):
    """ω on the fixed axes from samples of R alone (central difference)."""
    W = (R_of(time + h) - R_of(time - h)) / (2 * h) @ R_of(time).T
    return rotkin.vee((W - W.T) / 2)


def stored_text(path) -> str:
    """Every stored text output of a notebook, joined."""
    nb = nbformat.read(path, as_version=4)
    parts = []
    for cell in nb.cells:
        for out in cell.get("outputs", []):
            parts.append(out.get("text", "") + out.get("data", {}).get("text/plain", ""))
    return "\n".join(parts)


# ------------------------------------------------------------ the pitfall's numbers


def test_the_shaft_has_13_7_rad_s2_along_j_and_the_antenna_none():
    alpha_shaft = rotkin.angular_acceleration(OMEGA_TURN, NO_RATE, SHAFT, NO_RATE)
    alpha_radar = rotkin.angular_acceleration(OMEGA_TURN, NO_RATE, RADAR, NO_RATE)
    # independent: |Ω||ω_rel| = (π/36 rad/s)(50π rad/s), along k × i = j
    closed_form = (np.pi / 36) * (50 * np.pi)
    assert np.allclose(alpha_shaft, [0, closed_form, 0], rtol=1e-14, atol=0)
    assert f"{closed_form:.1f}" == "13.7" and f"{closed_form:.3f}" == "13.708"
    assert not alpha_radar.any()  # the radar's spin is parallel to the turn


def test_sampled_rotations_give_the_same_omega_and_alpha():
    alpha_shaft = rotkin.angular_acceleration(OMEGA_TURN, NO_RATE, SHAFT, NO_RATE)
    h = 1e-4
    alpha_fd = (omega_sampled(R_shaft, h) - omega_sampled(R_shaft, -h)) / (2 * h)
    assert np.allclose(alpha_fd, alpha_shaft, atol=1e-3)
    assert f"{alpha_fd[1]:.3f}" == "13.707"  # the lecture's print of the sampled route
    assert np.allclose(omega_sampled(R_shaft, 0), OMEGA_TURN + SHAFT, atol=1e-2)  # ω too


def test_the_spin_up_time_is_one_over_Omega():
    alpha_shaft = rotkin.angular_acceleration(OMEGA_TURN, NO_RATE, SHAFT, NO_RATE)
    spin_up = np.linalg.norm(SHAFT) / np.linalg.norm(alpha_shaft)
    assert np.isclose(spin_up, 36 / np.pi)  # 1/|Ω| with |Ω| = π/36 rad/s, whatever the spin
    assert f"{spin_up:.1f}" == "11.5"


def test_the_spin_rates_in_the_table():
    assert f"{np.linalg.norm(RADAR):.5g}" == "2.5133"  # 24 rpm = 0.8π rad/s
    assert np.isclose(np.linalg.norm(RADAR), 0.8 * np.pi)
    assert f"{np.linalg.norm(SHAFT):.5g}" == "157.08"  # 1500 rpm = 50π rad/s
    assert np.isclose(np.linalg.norm(SHAFT), 50 * np.pi)


@pytest.mark.parametrize("path", LECTURES, ids=lambda p: str(p.relative_to(NOTEBOOKS)))
def test_the_stored_lecture_states_these_numbers(path):
    text = stored_text(path)
    for number in ["2.5133", "157.08", "13.708", "13.707", "11.5"]:
        assert re.search(rf"(?<![\d.]){re.escape(number)}(?!\d)", text), (path.name, number)


# ------------------------------------------------------------ guards that left the lecture


def test_the_picture_of_omega_rel_carried_round_is_first_order_in_dt():
    Omega, omega_rel, dt = np.array([0, 0, 1.0]), np.array([1.5, 0, 0.5]), 0.5
    swung = rotkin.rotation_matrix(Omega, np.linalg.norm(Omega) * dt) @ omega_rel
    change = np.cross(Omega, omega_rel) * dt
    assert np.linalg.norm(swung - (omega_rel + change)) < np.linalg.norm(change) ** 2
    # and the step per unit time tends to Ω × ω_rel as dt -> 0 (exact rotations only)
    for small in (1e-3, 1e-5):
        step = rotkin.rotation_matrix(Omega, small) @ omega_rel - omega_rel
        assert np.allclose(step / small, np.cross(Omega, omega_rel), atol=10 * small)


def test_the_axes_turning_rates_are_the_columns_of_the_skew_matrix():
    Omega = sp.Matrix(sp.symbols("Omega_x Omega_y Omega_z"))
    columns = sp.Matrix.hstack(*(Omega.cross(sp.eye(3)[:, n]) for n in range(3)))
    assert columns == rotkin.skew(Omega)
    omega_rel = sp.Matrix(sp.symbols("w_x w_y w_z"))
    carried = sum((omega_rel[n] * columns[:, n] for n in range(3)), sp.zeros(3, 1))
    assert (carried - Omega.cross(omega_rel)).expand() == sp.zeros(3, 1)  # linearity


def test_two_small_exact_turns_add_their_angular_velocities_to_first_order():
    """Independent of the lecture's (I + [Ω]× dt)(I + [ω_rel]× dt): exact rotations."""
    rng = np.random.default_rng(3)
    Omega, omega_rel = rng.normal(size=(2, 3))
    turn = rotkin.rotation_matrix

    def gap(dt):
        both = turn(Omega, np.linalg.norm(Omega) * dt) @ turn(
            omega_rel, np.linalg.norm(omega_rel) * dt
        )
        total = Omega + omega_rel
        return np.linalg.norm(both - turn(total, np.linalg.norm(total) * dt))

    gaps = [gap(1e-2), gap(1e-3)]
    assert 80 < gaps[0] / gaps[1] < 120  # the gap is O(dt²): ten times smaller dt, 100 times


def test_omega_adds_on_a_yawing_boat_by_sampled_rotations():
    """The lecture's history check, by finite differences of explicit ψ(t), θ(t)."""

    def psi(time):
        return 0.4 * time + 0.3 * np.sin(time)

    def theta(time):
        return 2.0 * time + 0.5 * np.sin(3 * time)

    def R_boat(time):
        return rotkin.rotation_matrix([0, 0, 1], psi(time))

    def R_rotor(time):
        return R_boat(time) @ rotkin.rotation_matrix([1, 0, 0], theta(time))

    t0, h = 0.7, 1e-5
    Omega = omega_sampled(R_boat, t0, h)
    theta_dot = (theta(t0 + h) - theta(t0 - h)) / (2 * h)
    omega_rel = R_boat(t0) @ [theta_dot, 0, 0]
    assert np.allclose(omega_sampled(R_rotor, t0, h), Omega + omega_rel, atol=1e-6)


# ------------------------------------------------------------ the figures


def test_the_three_figures_draw_in_japanese_with_every_glyph():
    """(nbval draws them in English, in the lecture.)"""
    rotkin.use_language("ja")
    try:
        alpha_shaft = rotkin.angular_acceleration(OMEGA_TURN, NO_RATE, SHAFT, NO_RATE)
        figures = [
            spinfigures.three_frames(),
            spinfigures.carried_round([0, 0, 1.0], [1.5, 0, 0.5], 0.5),
            spinfigures.spin_from_above(OMEGA_TURN, SHAFT, alpha_shaft, range(7)),
        ]
        for fig in figures:
            with warnings.catch_warnings():
                warnings.simplefilter("error")
                fig.savefig(io.BytesIO(), format="png", dpi=20)
            assert fig.axes[0].get_title()
            plt.close(fig)
        title = figures[2].axes[0].get_title()
        assert "プロペラシャフト" in title
    finally:
        rotkin.use_language("en")


def test_the_figures_refuse_bad_input_by_name():
    with pytest.raises((ValueError, TypeError), match="omega_rel"):
        spinfigures.carried_round([0, 0, 1.0], [1.5, 0], 0.5)
    with pytest.raises((ValueError, TypeError), match="dt"):
        spinfigures.carried_round([0, 0, 1.0], [1.5, 0, 0.5], -1)
    # the figures draw the turn about z: another direction would be drawn wrong, silently
    with pytest.raises(ValueError, match="carried_round: Omega must point along z"):
        spinfigures.carried_round([0, 1.0, 1.0], [1.5, 0, 0.5], 0.5)
    with pytest.raises(ValueError, match="spin_from_above: Omega_turn must point along z"):
        spinfigures.spin_from_above([0.1, 0, 0.087], [157.1, 0, 0], [0, 13.7, 0], range(7))
    with pytest.raises(ValueError, match="spin_from_above: seconds must hold at least one"):
        spinfigures.spin_from_above([0, 0, 0.087], [157.1, 0, 0], [0, 13.7, 0], [])
    plt.close("all")
