"""The numbers lecture 05 (notebooks/05_boat_and_helicopter.ipynb, both editions) states,
recomputed here with rotkin and with a route that could disagree, so that the lecture keeps
one check per idea on its page (issue "The lecture and its appendix").

The lecture's stored outputs are read, not re-run: nbval checks that a fresh run prints them.
Each test below recomputes what a printed line says by another road (exact sympy, plain
component formulas, the ground's motion differentiated) and compares with the stored text.
"""

from __future__ import annotations

import base64
import functools
import io
import re
import sys
from decimal import Decimal
from pathlib import Path

import nbformat
import numpy as np
import pytest
import sympy as sp
from PIL import Image

sys.path.insert(0, str(Path(__file__).resolve().parent))

import rotkin  # noqa: E402
from notebook_tools import NOTEBOOKS  # noqa: E402
from rotkin import boat  # noqa: E402

LECTURES = [
    NOTEBOOKS / "05_boat_and_helicopter.ipynb",
    NOTEBOOKS / "ja/05_boat_and_helicopter.ipynb",
]

# the note's data (m, m/s, m/s^2 on the boat's axes; the boat: 15 m/s, 5 deg/s to the left)
R_AB = [420, -212, sp.Rational("236.2")]
V_REL = [sp.Rational("-53.5"), sp.Rational("-6.6"), 2]
A_REL = [sp.Rational("0.4"), 13, sp.Rational("-0.2")]
W = sp.pi / 36  # rad/s
#: the note's printout (プリント結果)
NOTE_PRINTOUT = [
    "-19.9995099288601",
    "30.0519142918809",
    "2",
    "-1.64656560144418",
    "6.5859608266999",
    "-.2",
]


def stored_text(nb) -> str:
    """Every stored stream and text/plain output of the notebook, joined."""
    texts = []
    for cell in nb.cells:
        for out in cell.get("outputs", []):
            if out.output_type == "stream":
                texts.append(out.text)
            elif "text/plain" in out.get("data", {}):
                texts.append(out.data["text/plain"])
    return "\n".join(texts)


@pytest.fixture(scope="module", params=LECTURES, ids=["en", "ja"])
def lecture(request):
    return nbformat.read(request.param, as_version=4)


@functools.cache
def exact_motion(a_B_y):
    """v and a of the helicopter at t = 0, by differentiating its fixed-frame position."""
    t = sp.symbols("t", real=True)
    r_B = (15 / W) * sp.Matrix([sp.sin(W * t), 1 - sp.cos(W * t), 0])
    # the turned axes written out by hand (not rotkin.rotation_matrix)
    R_z = sp.Matrix(
        [[sp.cos(W * t), -sp.sin(W * t), 0], [sp.sin(W * t), sp.cos(W * t), 0], [0, 0, 1]]
    )
    r_rel = sp.Matrix(R_AB) + sp.Matrix(V_REL) * t + sp.Matrix(A_REL) * t**2 / 2
    r_A = r_B + R_z * r_rel
    v = r_A.diff(t).subs(t, 0)
    a = r_A.diff(t, 2).subs(t, 0) + sp.Matrix([0, a_B_y - 15 * W, 0])  # the program's a_B
    return v, a


def test_the_note_s_solution(lecture):
    text = stored_text(lecture)
    R_turn, a_B = 15 / W, 15 * W  # the exact 540/π m and 5π/12 m/s²
    assert R_turn == 540 / sp.pi and a_B == R_turn * W**2 == 5 * sp.pi / 12
    assert f"ω = {float(W):.6f} rad/s" in text and f"R_turn = {float(R_turn):.2f} m" in text
    assert f"R_turn ω² = {float(a_B):.6f} m/s²" in text
    assert f"{13.09 / float(a_B):.3f}" == "10.000" and "10.000" in text  # erratum 1: ten times


def test_the_port_agrees_with_the_printout_but_for_A_y_s_last_digit(lecture):
    v, a = exact_motion(sp.Rational("1.309"))
    exact = [sp.N(x, 30) for x in [*v, *a]]
    fifteen = [format(Decimal(str(x)), ".15g") for x in exact]
    # the exact answer rounded to 15 digits: the note's printout, but for A_y one unit lower
    gaps = [Decimal(f) - Decimal(n) for f, n in zip(fifteen, NOTE_PRINTOUT, strict=True)]
    assert gaps == [0, 0, 0, 0, Decimal("-1e-14"), 0]
    text = stored_text(lecture)
    for digits in fifteen:  # the port's floats print those digits, as format(x, ".15g") does
        assert format(float(digits), ".15g") in text
    assert text.count("✓") >= 5 and (
        "✗ ours − note = -1e-14" in text or "✗ 移植版 − ノート = -1e-14" in text
    )


def test_the_terms_and_the_coriolis_share(lecture):
    w = float(W)
    r, v_rel, a_rel = (np.array([float(c) for c in x]) for x in (R_AB, V_REL, A_REL))
    coriolis = 2 * w * np.array([-v_rel[1], v_rel[0], 0.0])  # 2 (0, 0, ω) × v_rel, by hand
    centripetal = -(w**2) * np.array([r[0], r[1], 0.0])
    terms = rotkin.acceleration_terms(r, v_rel, a_rel, [0, 0, w], [0, 0, 0], [0, 1.309, 0])
    np.testing.assert_allclose(terms["coriolis"], coriolis)
    np.testing.assert_allclose(terms["centripetal"], centripetal)
    share = coriolis[1] / a_rel[1]
    assert 0.65 < -share < 0.75  # "about 70 %"
    text = stored_text(lecture)
    assert f"{share:+.0%}" in text
    for size in (np.linalg.norm(coriolis), np.linalg.norm(centripetal), np.linalg.norm(a_rel)):
        assert f"{size:.4g}" in text


def test_the_operator_s_report(lecture):
    v, a = (np.array([float(c) for c in x]) for x in exact_motion(sp.Rational("1.309")))
    r = np.array([float(c) for c in R_AB])
    v_rel, a_rel = np.array([float(c) for c in V_REL]), np.array([float(c) for c in A_REL])
    speed = np.linalg.norm(v)
    course = np.degrees(np.arctan2(v[1], v[0]))
    along = a @ v / speed
    across = np.linalg.norm(a - along * v / speed)  # another road than |a × v| / |v|
    text = stored_text(lecture)
    expected = [
        f"{speed:.1f} m/s",
        f"{3.6 * speed:.0f} km/h",
        f"{np.linalg.norm(v_rel):.1f}",
        f"{course:.0f}°",
        f"{course - 90:.0f}°",
        f"{v[2]:.1f} m/s",
        f"{r @ v_rel / np.linalg.norm(r):.1f} m/s",
        f"{np.linalg.norm(a):.2f} m/s²",
        f"{along:.2f}",
        f"{across:.2f}",
        f"{speed**2 / across:.0f} m",
        f"{a[1]:.2f}",
        f"{a_rel[1] - a[1]:.2f}",
        f"{(a_rel[1] - a[1]) / a_rel[1]:.0%}",
    ]
    missing = [e for e in expected if e not in text]
    assert not missing, missing
    assert 90 < course < 180 and speed < np.linalg.norm(v_rel) and v[2] > 0  # aft of the beam


def test_the_lecture_shows_the_note_s_listing_beside_its_port(lecture):
    listing = next(c.source for c in lecture.cells if "!Dynamics p.284 ex.6.1.1" in c.source)
    assert "!rot02.bas 06-3-18" in listing and "END" in listing
    port = next(
        c.source for c in lecture.cells if c.cell_type == "code" and "# mat wxRab=" in c.source
    )
    comments = re.findall(r"  # (.+)$", port, flags=re.M)
    statements = [part for c in comments for part in c.split(" · ") if part != "dim ..."]
    assert len(statements) == 20  # three data and mat read pairs, three let, eleven mat
    for statement in statements:
        assert statement in listing, statement


def gifs(nb) -> list[bytes]:
    return [
        base64.b64decode(out.data["image/gif"])
        for cell in nb.cells
        for out in cell.get("outputs", [])
        if "image/gif" in out.get("data", {})
    ]


def test_the_two_views_are_legible_and_the_explorer_shows_its_own_view(lecture):
    two_views, explorer_view = gifs(lecture)
    width, height = Image.open(io.BytesIO(two_views)).size
    assert width >= 1000 and height >= 350  # 11 pt at 100 dpi: 15 px text
    assert explorer_view != two_views
    assert Image.open(io.BytesIO(explorer_view)).size != (width, height)


def test_the_animation_s_flight_holds_over_its_window():
    scene = boat.boat_scene(
        15, float(W), *(np.array([float(c) for c in x]) for x in (R_AB, V_REL, A_REL))
    )
    frames = [boat.moment(scene, t, held="ground") for t in np.linspace(-5, 5, 21)]
    speeds = [np.linalg.norm(m["v_A"]) for m in frames]
    assert 10 < min(speeds) and max(speeds) < 75  # a helicopter's speeds, 36 to 270 km/h
    sizes = [np.linalg.norm(m["radar"].a_rel) for m in frames]
    assert max(sizes) - min(sizes) > 1  # the radar's a_rel varies
    radar_held = [np.linalg.norm(boat.moment(scene, t)["a_A"]) for t in (-10.0, 10.0)]
    assert max(radar_held) > 20  # what the old window did: the ground's |a| reached 20.6 m/s²


def test_the_top_view_s_title_says_what_the_numbers_say():
    """'Ahead to starboard, the helicopter heads aft, to port; its acceleration points mostly
    to port': r_A/B ahead (x > 0) and to starboard (y < 0), v aft and to port, a mostly +y."""
    v, a = (np.array([float(c) for c in x]) for x in exact_motion(15 * W))  # the exact a_B
    assert R_AB[0] > 0 > R_AB[1] and v[0] < 0 < v[1] and a[1] > abs(a[0])
