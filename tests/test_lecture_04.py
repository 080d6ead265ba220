"""What lecture 04 (notebooks/04_moving_frames.ipynb and its Japanese twin) states, recomputed
with rotkin and with a route that could disagree, and the guards that left the lecture for it.

The lecture keeps one check per formula; the numbers its prose and figures rely on are
recomputed here: the bead on the turning spoke at t = 1.5 s (against the exact second
derivative of its path, by sympy), the signs and sizes its figure reading states, the point
at rest seen from turning axes (its terms at t = 1.5 s add up to zero, it goes round
clockwise), and the formula sheet at the note's instant component by component. The
general-instant proofs live in the appendix, notebooks/further/04_moving_frames.ipynb.
"""

from __future__ import annotations

import random

import numpy as np
import pytest
import sympy as sp

import rotkin

T_STAR = 1.5  # s, the instant the lecture draws
THETA = sp.Rational(2, 5) * sp.Symbol("t") + sp.Rational(3, 20) * sp.Symbol("t") ** 2
RADIUS = sp.Rational(3, 10) + sp.Rational(1, 4) * sp.Symbol("t") ** 2


def bead_terms(time: float) -> dict[str, np.ndarray]:
    """The lecture's bead: θ = 0.4 t + 0.15 t² rad, r = 0.3 + 0.25 t² m, terms on the spoke."""
    return rotkin.acceleration_terms(
        [0.3 + 0.25 * time**2, 0, 0], [0.5 * time, 0, 0], [0.5, 0, 0],
        [0, 0, 0.4 + 0.3 * time], [0, 0, 0.3],
    )  # fmt: skip


def test_the_bead_sum_is_the_exact_second_derivative_of_its_path():
    t = sp.Symbol("t")
    path = RADIUS * sp.Matrix([sp.cos(THETA), sp.sin(THETA), 0])
    exact = np.array(path.diff(t, 2).subs(t, sp.Rational(3, 2)).evalf(30), dtype=float).ravel()
    theta = float(THETA.subs(t, sp.Rational(3, 2)))
    on_fixed = rotkin.rotation_matrix([0, 0, 1], theta) @ sum(bead_terms(T_STAR).values())
    assert np.allclose(on_fixed, exact, rtol=1e-12, atol=1e-14)
    # the lecture prints it to four decimals
    assert np.round(on_fixed, 4).tolist() == [-1.3092, 0.8084, 0.0]


def test_the_bead_terms_are_the_polar_formulas():
    """Radial r̈ − r θ̇², transverse r θ̈ + 2 ṙ θ̇ (an independent textbook route)."""
    total = sum(bead_terms(T_STAR).values())
    r, r_dot, r_ddot = 0.3 + 0.25 * T_STAR**2, 0.5 * T_STAR, 0.5
    w, al = 0.4 + 0.3 * T_STAR, 0.3
    assert np.allclose(total, [r_ddot - r * w**2, r * al + 2 * r_dot * w, 0.0])


def test_the_bead_figure_reading():
    """Along the spoke relative out and centripetal in; across it Euler and Coriolis both the
    way the spoke turns; no origin term; the Coriolis term is the largest of all."""
    terms = bead_terms(T_STAR)
    assert terms["relative"][0] > 0 > terms["centripetal"][0]
    assert terms["euler"][1] > 0 and terms["coriolis"][1] > 0
    assert not terms["origin"].any()
    sizes = {name: np.linalg.norm(term) for name, term in terms.items()}
    assert max(sizes, key=sizes.get) == "coriolis"


def test_the_bead_arrows_end_at_the_absolute_acceleration():
    matplotlib = pytest.importorskip("matplotlib")
    matplotlib.use("Agg")
    from matplotlib.figure import Figure

    from rotkin import termcharts

    theta = 0.4 * T_STAR + 0.15 * T_STAR**2
    turn = rotkin.rotation_matrix([0, 0, 1], theta)
    here = turn @ [0.3 + 0.25 * T_STAR**2, 0, 0]
    on_fixed = {name: turn @ term for name, term in bead_terms(T_STAR).items()}
    chart = termcharts.TermArrows(Figure().subplots(), on_fixed, origin=here[:2], scale=0.5)
    assert np.allclose(chart.tip, here[:2] + 0.5 * sum(on_fixed.values())[:2])


def rest_terms(time: float, p=(1.0, 0.4, 0.0)) -> tuple[np.ndarray, dict[str, np.ndarray]]:
    """P at rest at p, axes turned by θ = 0.5 t + 0.15 t²: P on the axes and its five terms,
    from the rotation matrix's own derivatives (not from the lecture's symbolic terms)."""
    theta, w, al = 0.5 * time + 0.15 * time**2, 0.5 + 0.3 * time, 0.3
    c, s = np.cos(theta), np.sin(theta)
    Rt = np.array([[c, s, 0], [-s, c, 0], [0, 0, 1]])  # R(θ)ᵀ
    dRt = np.array([[-s, c, 0], [-c, -s, 0], [0, 0, 0]])  # d(R(θ)ᵀ)/dθ
    ddRt = np.array([[-c, -s, 0], [s, -c, 0], [0, 0, 0]])
    on_axes = Rt @ p
    v_rel = w * dRt @ p
    a_rel = al * dRt @ p + w**2 * ddRt @ p
    return on_axes, rotkin.acceleration_terms(on_axes, v_rel, a_rel, [0, 0, w], [0, 0, al])


def test_the_point_at_rest_has_terms_that_cancel_component_by_component():
    for time in (0.0, 1.5, 4.0):
        _, terms = rest_terms(time)
        assert np.allclose(sum(terms.values()), 0.0, atol=1e-12)
    _, terms = rest_terms(1.5)
    # the lecture's reading: Euler cancels the θ̈ part of a_rel; Coriolis = −2 × centripetal
    assert np.allclose(terms["coriolis"], -2 * terms["centripetal"])
    assert np.allclose(terms["relative"] + terms["euler"], terms["centripetal"])


def test_the_point_at_rest_goes_round_clockwise_seen_from_the_axes():
    angles = [np.arctan2(*rest_terms(s)[0][1::-1]) for s in np.linspace(0, 4, 25)]
    assert all(np.diff(np.unwrap(angles)) < 0)
    # and the lecture's drawing by complex numbers is the same point
    turn = 0.5 * 1.5 + 0.15 * 1.5**2
    drawn = (1.0 + 0.4j) * np.exp(-1j * turn)
    assert np.allclose([drawn.real, drawn.imag], rest_terms(1.5)[0][:2])


def test_the_sheet_holds_component_by_component_at_the_notes_instant():
    """At R = I the sheet with the bare coordinates is the direct second derivative
    (the lecture's independent route, here for the velocity too, at other random instants)."""
    t = sp.Symbol("t")
    angles = [sp.Function(f"theta_{n}")(t) for n in (1, 2, 3)]
    coords = sp.Matrix([sp.Function(n)(t) for n in "xyz"])
    r_B = sp.Matrix([sp.Function(f"{n}_B")(t) for n in "XYZ"])
    axes = ([0, 0, 1], [0, 1, 0], [1, 0, 0])  # R = R_z(θ1) R_y(θ2) R_x(θ3), exact entries
    R = sp.prod([rotkin.rotation_matrix(e, th) for e, th in zip(axes, angles, strict=True)])
    r_A = r_B + R * coords
    rng = random.Random(22)
    coincide = {f(th): n for th in angles for f, n in ((sp.cos, 1), (sp.sin, 0))}
    for _ in range(2):
        at = rotkin.exact_instant(t, functions=[*r_B, *coords], angles=angles, rng=rng) | coincide
        R_dot, R_ddot = R.diff(t).xreplace(at), R.diff(t, 2).xreplace(at)
        omega, alpha = rotkin.vee(R_dot), rotkin.vee(R_ddot + R_dot * R_dot.T)
        rel = [coords.diff(t, n).xreplace(at) for n in range(3)]
        v = rotkin.absolute_velocity(rel[0], rel[1], omega, v_origin=r_B.diff(t).xreplace(at))
        a = rotkin.absolute_acceleration(*rel, omega, alpha, a_origin=r_B.diff(t, 2).xreplace(at))
        assert r_A.diff(t).xreplace(at) == v
        assert r_A.diff(t, 2).xreplace(at) == a
