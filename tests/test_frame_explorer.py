"""Notebook 01's moving pictures: rotkin.figures.TurningFrame (the turned frame, drawn with
artists that move) and rotkin.explorer.FrameExplorer (sliders for ê and φ). What is drawn
must be R(ê, φ), the sliders must change the picture, the animation must come out the same
bytes twice, and bad input is refused by name."""

from __future__ import annotations

import base64
import io
import math
import warnings

import nbformat
import numpy as np
import pytest
from matplotlib import font_manager
from matplotlib.figure import Figure
from PIL import Image

import rotkin
from notebook_tools import WIDGET_VIEW, drop_live_widgets
from rotkin import explorer, figures
from rotkin._inputs import BadType, BadValue
from rotkin.animation import animate, gif_frame_count

AXES = [(1.0, 2.0, 2.0), (0.0, 0.0, 1.0), (-3.0, 0.5, -1.0), (0.2, -1.0, 0.0)]
ANGLES = [0.0, 0.7, math.pi, 5.5]


def axes3d(**kw):
    return Figure(figsize=(3, 3), dpi=40).add_subplot(projection="3d", **kw)


def drawn(line) -> np.ndarray:
    """A Line3D's points, one row each."""
    return np.array(line.get_data_3d()).T


@pytest.mark.parametrize("axis", AXES)
@pytest.mark.parametrize("phi", ANGLES)
def test_the_arrows_are_the_columns_of_R(axis, phi):
    frame = figures.TurningFrame(axes3d(), axis, phi)
    R = rotkin.rotation_matrix(axis, phi)
    assert np.allclose(frame.R, R)
    e = np.asarray(axis) / np.linalg.norm(axis)
    assert np.allclose(frame.axis, e) and frame.phi == phi
    for n in range(3):
        path = drawn(frame.arrows[n])
        assert np.allclose(path[0], 0) and np.allclose(path[1], R[:, n])  # shaft to the tip
        assert np.allclose(path[3], R[:, n])  # the head's strokes meet at the tip
        assert np.allclose(frame.tip_labels[n].get_position_3d(), 1.14 * R[:, n])
    line = drawn(frame.axis_line)
    assert np.allclose(np.cross(line[1] - line[0], e), 0)  # the black line lies along ê


@pytest.mark.parametrize("axis", AXES)
def test_each_tip_runs_on_its_circle_about_e(axis):
    phi = 2.0
    frame = figures.TurningFrame(axes3d(), axis, phi)
    e = frame.axis
    for n in range(3):
        circle, swept = drawn(frame.circles[n]), drawn(frame.tips[n])
        height = e @ np.eye(3)[n]  # ê · (the unit vector n at φ = 0)
        for points in (circle, swept):
            assert np.allclose(points @ e, height)  # one height along ê
            assert np.allclose(np.linalg.norm(points, axis=1), 1)  # on the unit sphere
        assert np.allclose(circle[0], circle[-1])  # the circle closes
        assert np.allclose(swept[0], np.eye(3)[n]) and np.allclose(swept[-1], frame.R[:, n])


def test_update_moves_the_same_artists():
    ax = axes3d()
    frame = figures.TurningFrame(ax, [0, 0, 1], 0.0, title="φ = {phi_deg:.0f}°")
    count, artists = len(ax.get_children()), frame.artists()
    frame.update(phi=math.pi / 2)
    assert np.allclose(drawn(frame.arrows[0])[1], [0, 1, 0])  # i a quarter turn about z
    assert ax.get_title() == "φ = 90°"
    frame.update(axis=[1, 0, 0])  # φ kept, ê now x: j goes to z
    assert np.allclose(drawn(frame.arrows[1])[1], [0, 0, 1]) and frame.phi == math.pi / 2
    assert np.allclose(drawn(frame.circles[0]), [1, 0, 0])  # i lies on x: its circle is a point
    assert len(ax.get_children()) == count and frame.artists() == artists  # nothing new
    assert ax.title in artists


def test_a_refused_update_changes_nothing():
    frame = figures.TurningFrame(axes3d(), [1, 2, 2], 1.0)
    R, e = frame.R.copy(), frame.axis
    with pytest.raises(BadValue, match=r"^TurningFrame.update: phi "):
        frame.update(axis=[0, 0, 1], phi=math.nan)
    with pytest.raises(BadValue, match=r"^TurningFrame.update: axis .*zero vector"):
        frame.update(axis=[0, 0, 0], phi=2.0)
    assert np.array_equal(frame.R, R) and np.array_equal(frame.axis, e) and frame.phi == 1.0


@pytest.mark.parametrize(
    ("kwargs", "kind", "words"),
    [
        ({"ax": "2d"}, BadType, r"^TurningFrame: ax must be a 3D Axes"),
        ({"axis": [0, 0, 0]}, BadValue, r"^TurningFrame: axis is the zero vector"),
        ({"axis": [1, 2]}, BadValue, r"^TurningFrame: axis "),
        ({"axis": "x"}, BadType, r"^TurningFrame: axis "),
        ({"phi": math.inf}, BadValue, r"^TurningFrame: phi "),
        ({"phi": "1"}, BadType, r"^TurningFrame: phi "),
        ({"labels": ("i", "j")}, BadValue, r"^TurningFrame: labels "),
        ({"title": 3}, BadType, r"^TurningFrame: title "),
        ({"title": "φ = {angle}"}, BadValue, r"^TurningFrame: title may name only \{phi_deg\}"),
    ],
)
def test_bad_input_is_refused_by_name(kwargs, kind, words):
    args = {"ax": axes3d(), "axis": [1, 2, 2], "phi": 0.5, **kwargs}
    if args["ax"] == "2d":
        args["ax"] = Figure().add_subplot()
    with pytest.raises(kind, match=words):
        figures.TurningFrame(**args)


def film(axis=(1.0, 2.0, 2.0)):
    fig = Figure(figsize=(2, 2), dpi=40)
    frame = figures.TurningFrame(fig.add_subplot(projection="3d"), axis, legend=False)
    return animate(fig, lambda phi: frame.update(phi=phi), np.deg2rad(np.arange(0, 360, 45)))


def test_the_sweep_films_the_same_bytes_twice():
    first, second = film(), film()
    assert first.data == second.data and first.data[:6] == b"GIF89a"
    assert gif_frame_count(first.data) == 8 and first.size == (80, 80)
    assert film(axis=(0.0, 0.0, 1.0)).data != first.data  # another axis, another film


# ------------------------------------------------------------------ the explorer


@pytest.fixture
def ex():
    made = explorer.FrameExplorer()
    yield made
    made.close()


def test_axis_angles_go_both_ways():
    for axis in AXES:
        e = np.asarray(axis) / np.linalg.norm(axis)
        assert np.allclose(explorer.axis_from_angles(*explorer.axis_angles(axis)), e)
    assert np.allclose(explorer.axis_from_angles(0, 90), [0, 0, 1])
    assert explorer.axis_angles([0, -1, 0]) == pytest.approx((-90.0, 0.0))
    with pytest.raises(BadValue, match=r"^axis_angles: axis is the zero vector"):
        explorer.axis_angles([0, 0, 0])
    with pytest.raises(BadType, match=r"^axis_from_angles: elevation_deg "):
        explorer.axis_from_angles(0, "north")


def test_it_starts_at_the_given_axis_and_angle(ex):
    assert np.allclose(ex.frame.axis, np.array([1, 2, 2]) / 3)
    assert np.allclose(ex.frame.R, rotkin.rotation_matrix([1, 2, 2], math.radians(60)))
    assert ex.sliders["phi_deg"].value == 60.0
    assert "ê = (0.333, 0.667, 0.667), φ = 60°" in ex.readout.value


@pytest.mark.parametrize(
    ("name", "value"), [("azimuth_deg", 10.0), ("elevation_deg", -30.0), ("phi_deg", 200.0)]
)
def test_each_slider_changes_the_picture(ex, name, value):
    png, readout = ex.frame_png(), ex.readout.value
    ex.sliders[name].value = value
    assert ex.frame_png() != png and ex.frame_png()[:4] == b"\x89PNG"
    assert ex.readout.value != readout
    assert ex.image.value == ex.frame_png()  # the Image widget shows the new frame
    v = {n: s.value for n, s in ex.sliders.items()}
    e = explorer.axis_from_angles(v["azimuth_deg"], v["elevation_deg"])
    assert np.allclose(ex.frame.R, rotkin.rotation_matrix(e, math.radians(v["phi_deg"])))


def test_the_same_values_give_the_same_picture(ex):
    first = ex.frame_png()
    ex.update(phi_deg=100.0, azimuth_deg=-20.0)
    assert ex.frame_png() != first
    ex.update(phi_deg=60.0, azimuth_deg=explorer.axis_angles([1, 2, 2])[0])
    assert ex.frame_png() == first  # blitting leaves nothing of the frame before


def test_the_picture_is_a_whole_frame(ex):
    with Image.open(io.BytesIO(ex.frame_png())) as image:
        assert image.size == (432, 432)  # 4.8 inches at 90 dpi
        pixels = np.asarray(image.convert("RGB"))
    colours = {tuple(c) for c in pixels.reshape(-1, 3)[::97]}
    assert len(colours) > 20  # arrows, circles, text: not a blank picture


def test_update_refuses_before_changing_anything(ex):
    png = ex.frame_png()
    with pytest.raises(BadValue, match=r"^FrameExplorer.update: elevation_deg .*-90 to 90"):
        ex.update(phi_deg=10.0, elevation_deg=91.0)
    with pytest.raises(TypeError, match=r"^FrameExplorer.update: .*tilt"):
        ex.update(tilt=3.0)
    assert ex.frame_png() == png and ex.sliders["phi_deg"].value == 60.0


@pytest.mark.parametrize(
    ("kwargs", "kind", "words"),
    [
        ({"axis": [0, 0, 0]}, BadValue, r"^FrameExplorer: axis is the zero vector"),
        ({"phi_deg": 400}, BadValue, r"^FrameExplorer: phi_deg .*0 to 360"),
        ({"phi_deg": True}, BadType, r"^FrameExplorer: phi_deg "),
        ({"animation": b"GIF89a"}, BadType, r"^FrameExplorer: animation "),
        ({"dpi": 5}, BadValue, r"^FrameExplorer: dpi "),
        ({"figsize": math.nan}, BadValue, r"^FrameExplorer: figsize "),
    ],
)
def test_bad_start_values_are_refused_by_name(kwargs, kind, words):
    with pytest.raises(kind, match=words):
        explorer.FrameExplorer(**kwargs)


def test_without_widgets_it_shows_the_animation():
    """The stored notebook and the RISE slideshow (no ipywidgets) show the animation."""
    movie = film()
    made = explorer.FrameExplorer(animation=movie)
    try:
        bundle = made._repr_mimebundle_()
    finally:
        made.close()
    assert WIDGET_VIEW in bundle and "image/png" not in bundle
    assert base64.b64decode(bundle["image/gif"]) == movie.data
    nb = nbformat.v4.new_notebook()
    nb.cells.append(nbformat.v4.new_code_cell(outputs=[
        nbformat.v4.new_output("execute_result", data=bundle, execution_count=1)
    ]))  # fmt: skip
    (stored,) = drop_live_widgets(nb).cells[0].outputs
    assert set(stored["data"]) == {"image/gif", "text/plain"}
    assert "sliders" in stored["data"]["text/plain"]


def test_without_an_animation_it_shows_its_frame(ex):
    bundle = ex._repr_mimebundle_()
    assert base64.b64decode(bundle["image/png"]) == ex.frame_png() and "image/gif" not in bundle


# ------------------------------------------------------------------ in Japanese


@pytest.fixture
def japanese():
    rotkin.use_language("ja")
    yield
    rotkin.use_language("en")


def legend_texts(ax) -> list[str]:
    return [t.get_text() for t in ax.get_legend().get_texts()]


def test_the_turning_frame_in_japanese_then_english_again(japanese):
    ax = axes3d()
    frame = figures.TurningFrame(ax, [1, 2, 2], 1.0)
    assert legend_texts(ax) == [
        "静止座標系の x, y, z",
        "回転軸 ê",
        "各先端が ê のまわりに描く円",
        "回転させた座標軸 i, j, k",
    ]
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # a glyph missing from the fonts fails here
        ax.figure.savefig(io.BytesIO(), format="png")
    # the names at the tips stay bold: IPAex Gothic has no bold face, DejaVu Sans has
    tip = frame.tip_labels[0]
    assert tip.get_fontfamily() == ["DejaVu Sans"] and tip.get_fontweight() == "bold"
    assert "DejaVuSans-Bold" in font_manager.findfont(tip.get_fontproperties())
    rotkin.use_language("en")
    ax = axes3d()
    figures.TurningFrame(ax, [1, 2, 2], 1.0)
    assert legend_texts(ax) == [
        "fixed x, y, z",
        "axis ê",
        "each tip's circle about ê",
        "turned i, j, k",
    ]


def test_the_frame_explorer_in_japanese(japanese):
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        made = explorer.FrameExplorer()  # draws its first frame: every glyph must be there
    try:
        assert [s.description for s in made.sliders.values()] == [
            "ê の方位角 (°)",
            "ê の仰角 (°)",
            "回転角 φ (°)",
        ]
        assert made.frame.ax.get_title() == "ê と φ を変える：R(ê, φ)、φ =  60°"
        assert made.readout.value == (
            "ê = (0.333, 0.667, 0.667), φ = 60° &nbsp;→&nbsp; 回転させた i = (0.556, 0.688, -0.466)"
        )
        assert made._repr_mimebundle_()["text/plain"].startswith("探索ツール：R(ê, φ) で")
    finally:
        made.close()


def test_the_frame_explorer_in_english_is_unchanged(ex):
    assert [s.description for s in ex.sliders.values()] == [
        "ê: azimuth (°)",
        "ê: elevation (°)",
        "angle φ (°)",
    ]
    assert ex.frame.ax.get_title() == "Turn ê and φ: R(ê, φ), φ =  60°"
    assert ex.readout.value == (
        "ê = (0.333, 0.667, 0.667), φ = 60° &nbsp;→&nbsp; turned i = (0.556, 0.688, -0.466)"
    )
    assert ex._repr_mimebundle_()["text/plain"] == (
        "Explorer: the frame turned by R(ê, φ); sliders for the direction of the axis ê "
        "(azimuth and elevation) and the angle φ (run the cell in JupyterLab to move them)"
    )
