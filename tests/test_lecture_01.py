"""What lecture 01 (notebooks/01_rotation_matrix.ipynb and its ja twin) states, recomputed.

The lecture keeps one check per idea on the page; the guards that left it live here. Each
number it states is recomputed with rotkin and with a route that could disagree: the note's
entries typed again, and the turn about z seen from axes along ê, P R_z(φ) Pᵀ, which uses
neither the note's entries nor Rodrigues' formula. The deliberate slips the lecture's
checks catch (a wrong sign in one entry) are caught here too. Fast: well under a second.
"""

from __future__ import annotations

import numpy as np
import pytest
import sympy as sp

import rotkin


def note_R(e, phi):
    """The note's R(ê, φ), entry by entry as it prints it (V_φ = 1 − cos φ), in numbers."""
    C_x, C_y, C_z = e
    c, s, V = np.cos(phi), np.sin(phi), 1 - np.cos(phi)
    return np.array(
        [
            [c + C_x**2 * V, -C_z * s + C_y * C_x * V, C_y * s + C_x * C_z * V],
            [C_z * s + C_x * C_y * V, c + C_y**2 * V, -C_x * s + C_y * C_z * V],
            [-C_y * s + C_x * C_z * V, C_x * s + C_y * C_z * V, c + C_z**2 * V],
        ]
    )


def turn_seen_along(e, phi):
    """P R_z(φ) Pᵀ with P = [u, ê × u, ê]: the plane turn about the third of axes along ê."""
    e = np.asarray(e, dtype=float)
    helper = np.eye(3)[np.argmin(np.abs(e))]  # the fixed axis least along ê
    u = np.cross(e, helper)
    u /= np.linalg.norm(u)
    P = np.column_stack([u, np.cross(e, u), e])
    c, s = np.cos(phi), np.sin(phi)
    return P @ np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]]) @ P.T


E_EXAMPLE = np.array([1.0, 2.0, 2.0]) / 3.0  # the lecture's ê


def random_axes(n=20, seed=1):
    rng = np.random.default_rng(seed)
    axes = rng.normal(size=(n, 3))
    return axes / np.linalg.norm(axes, axis=1, keepdims=True), rng.uniform(-7, 7, n)


def test_the_note_rotkin_and_the_turn_seen_along_e_agree_at_random_axes():
    for e, phi in zip(*random_axes(), strict=True):
        independent = turn_seen_along(e, phi)
        assert np.allclose(note_R(e, phi), independent, atol=1e-12)
        assert np.allclose(rotkin.rotation_matrix(e, phi), independent, atol=1e-12)


def test_the_lectures_figure_r_along_stays_and_r_across_turns():
    # part 1's picture: ê up, r = (0.9, 0, 0.8), φ = 110°, where cos φ < 0
    e_up, r, phi = np.array([0.0, 0.0, 1.0]), np.array([0.9, 0.0, 0.8]), np.deg2rad(110.0)
    r_along = (e_up @ r) * e_up
    r_across = r - r_along
    rodrigues = r_along + np.cos(phi) * r_across + np.sin(phi) * np.cross(e_up, r_across)
    assert np.allclose(rotkin.rotation_matrix(e_up, phi) @ r, rodrigues)
    assert np.allclose(turn_seen_along(e_up, phi) @ r, rodrigues)
    assert np.cos(phi) < 0
    # the same split at a tilted axis, where ê is not a fixed axis
    for e, phi in zip(*random_axes(5, seed=2), strict=True):
        r_along = (e @ r) * e
        r_across = r - r_along
        split = r_along + np.cos(phi) * r_across + np.sin(phi) * np.cross(e, r_across)
        assert np.allclose(turn_seen_along(e, phi) @ r, split)


def test_the_quarter_turn_about_z_is_the_drawing():
    by_eye = np.array([[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]])  # i → j, j → −i
    assert np.allclose(note_R([0, 0, 1], np.pi / 2), by_eye)
    assert np.allclose(rotkin.rotation_matrix([0.0, 0.0, 1.0], np.pi / 2), by_eye)


def test_the_tips_heights_are_es_components_over_the_whole_turn():
    phis = np.linspace(0.0, 2 * np.pi, 73)
    R_path = rotkin.rotation_matrix(E_EXAMPLE, phis)
    heights = E_EXAMPLE @ R_path
    # independently: height of tip n = cosine of the angle between ê and axis n = ê's n-th
    # component, since the turn keeps ê (P R_z Pᵀ leaves P's third column alone)
    assert np.allclose(heights, [1 / 3, 2 / 3, 2 / 3])
    assert np.allclose(np.linalg.norm(R_path, axis=1), 1)
    for phi in phis[::9]:
        assert np.allclose(E_EXAMPLE @ turn_seen_along(E_EXAMPLE, phi), [1 / 3, 2 / 3, 2 / 3])


def test_special_turns_about_z_half_and_full():
    # moved from the lecture's unseen cell: what the explorer's three things to try show
    R_about_z = rotkin.rotation_matrix([0.0, 0.0, 1.0], np.deg2rad(np.arange(0.0, 361.0, 5.0)))
    assert np.allclose(R_about_z[:, :, 2], [0.0, 0.0, 1.0])  # k stays
    assert np.allclose(R_about_z[:, 2, :2], 0)  # i and j stay in the x-y plane
    half = 2 * np.outer(E_EXAMPLE, E_EXAMPLE) - np.eye(3)  # reflect the across part
    assert np.allclose(rotkin.rotation_matrix(E_EXAMPLE, np.pi), half)
    assert np.allclose(turn_seen_along(E_EXAMPLE, np.pi), half)
    assert np.allclose(rotkin.rotation_matrix(E_EXAMPLE, 2 * np.pi), np.eye(3))


def test_R_at_60_degrees_is_the_notes_entries():
    at_60 = rotkin.rotation_matrix(E_EXAMPLE, np.deg2rad(60.0))
    assert np.allclose(at_60, note_R(E_EXAMPLE, np.pi / 3))
    assert np.allclose(at_60, turn_seen_along(E_EXAMPLE, np.pi / 3))


# ------------------------------------------- the lecture's symbolic checks, and their slips

C_x, C_y, C_z, phi = sp.symbols("C_x C_y C_z phi", real=True)
E = sp.Matrix([C_x, C_y, C_z])


def symbolic_note_R():
    c, s, V = sp.cos(phi), sp.sin(phi), 1 - sp.cos(phi)
    return sp.Matrix(
        [
            [c + C_x**2 * V, -C_z * s + C_y * C_x * V, C_y * s + C_x * C_z * V],
            [C_z * s + C_x * C_y * V, c + C_y**2 * V, -C_x * s + C_y * C_z * V],
            [-C_y * s + C_x * C_z * V, C_x * s + C_y * C_z * V, c + C_z**2 * V],
        ]
    )


def split_route():
    """The lecture's derivation: the Jacobian of r∥ + cos φ r⊥ + sin φ ê × r⊥."""
    r = sp.Matrix(sp.symbols("x y z", real=True))
    r_par = E.dot(r) * E
    r_perp = r - r_par
    return (r_par + sp.cos(phi) * r_perp + sp.sin(phi) * E.cross(r_perp)).jacobian(r)


def test_the_split_route_and_rotkin_give_the_notes_R():
    R = symbolic_note_R()
    assert (split_route() - R).expand() == sp.zeros(3, 3)
    assert (rotkin.rotation_matrix(E, phi) - R).expand() == sp.zeros(3, 3)


@pytest.mark.parametrize("entry", [(0, 1), (1, 2), (2, 0), (2, 2)])
def test_a_slip_in_one_entry_is_caught_by_both_routes(entry):
    slipped = symbolic_note_R()
    slipped[entry] = slipped[entry].subs(sp.sin(phi), -sp.sin(phi)).subs(sp.cos(phi), 1)
    assert (split_route() - slipped).expand() != sp.zeros(3, 3)
    numbers = sp.lambdify((C_x, C_y, C_z, phi), slipped, "numpy")
    assert not np.allclose(numbers(*E_EXAMPLE, 1.0), turn_seen_along(E_EXAMPLE, 1.0))


def test_the_transposed_dcm_is_caught():
    # B.dcm(N) in place of N.dcm(B): the transpose, which is R(−φ), not R(φ)
    assert not np.allclose(note_R(E_EXAMPLE, 1.0).T, turn_seen_along(E_EXAMPLE, 1.0))


def test_the_appendixs_properties_hold_in_numbers_at_random_axes():
    # the appendix proves them exactly with reduce_trig; here a second route, in numbers
    axes, angles = random_axes(10, seed=3)
    for e, phi_1, phi_2 in zip(axes, angles, angles[::-1], strict=True):
        R = note_R(e, phi_1)
        assert np.allclose(R.T @ R, np.eye(3)) and np.isclose(np.linalg.det(R), 1)
        assert np.allclose(np.cross(R[:, 0], R[:, 1]), R[:, 2]) and np.allclose(R @ e, e)
        assert np.allclose(note_R(e, phi_1) @ note_R(e, phi_2), turn_seen_along(e, phi_1 + phi_2))
        assert np.allclose(note_R(e, -phi_1), R.T)
