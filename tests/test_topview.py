"""rotkin.topview: the boat's map seen from above, checked for what it draws and for moving
its artists on update rather than adding new ones (the explorer depends on that)."""

from __future__ import annotations

import math

import numpy as np
import pytest
from matplotlib.figure import Figure

from conftest import BOAT_NOTE as NOTE
from rotkin import boat, topview


def test_top_view_draws_the_note(ax, scene):
    view = topview.TopView(ax, scene)
    assert math.isclose(view.circle.get_radius(), 15.0 / NOTE["turn_rate"])
    assert view.circle.get_center() == (0.0, view.circle.get_radius())
    np.testing.assert_allclose(view.heli_now.get_xydata(), [NOTE["r_AB"][:2]])
    v_start, v_end = view.v_arrow.ends
    np.testing.assert_allclose(np.subtract(v_end, v_start), view.v_scale * scene.velocity[:2])
    a_start, a_end = view.a_arrow.ends
    np.testing.assert_allclose(np.subtract(a_end, a_start), view.a_scale * scene.acceleration[:2])
    assert ax.get_aspect() == 1.0 and ax.get_xlabel() and ax.get_ylabel()
    assert ax.get_legend() is not None
    x0, x1 = ax.get_xlim()
    y0, y1 = ax.get_ylim()
    path = view.heli_line.get_xydata()
    assert x0 < path[:, 0].min() and path[:, 0].max() < x1
    assert y0 < path[:, 1].min() and path[:, 1].max() < y1


def test_top_view_update_moves_artists_and_keeps_the_view(ax, scene):
    view = topview.TopView(ax, scene, terms=True, xlim=(-500, 1000), ylim=(-700, 600))
    counts = len(ax.lines), len(ax.patches), len(ax.texts)
    before = view.heli_line.get_xydata().copy()
    other = boat.boat_scene(**{**NOTE, "turn_rate": 0.0, "speed": 20.0})
    view.update(other)
    assert (len(ax.lines), len(ax.patches), len(ax.texts)) == counts
    assert not np.allclose(view.heli_line.get_xydata(), before)
    assert not view.circle.get_visible()  # a straight course has no circle
    assert ax.get_xlim() == (-500, 1000) and ax.get_ylim() == (-700, 600)
    np.testing.assert_allclose(
        view.terms.tip, other.r_AB[:2] + view.a_scale * other.acceleration[:2]
    )
    moving = view.artists()
    assert view.heli_line in moving and all(a in moving for a in view.terms.artists())


def test_sketch_boat_axes(ax):
    topview.sketch_boat_axes(ax, r_AB=NOTE["r_AB"])
    assert not ax.axison and ax.get_aspect() == 1.0
    texts = " ".join(t.get_text() for t in ax.texts)
    assert "x: forward" in texts and "y: to port" in texts and "z: up" in texts
    with pytest.raises(ValueError, match="r_AB"):
        topview.sketch_boat_axes(Figure().subplots(), r_AB=[1, 2])


@pytest.mark.parametrize(
    ("make", "error", "words"),
    [
        (lambda ax, s: topview.TopView("ax", s), TypeError, "ax"),
        (lambda ax, s: topview.TopView(ax, NOTE), TypeError, "scene"),
        (lambda ax, s: topview.TopView(ax, s, window=-1), ValueError, "window"),
        (lambda ax, s: topview.TopView(ax, s, v_scale=0), ValueError, "v_scale"),
        (lambda ax, s: topview.TermArrows(ax, s, scale="2"), TypeError, "scale"),
        (lambda ax, s: topview.TermArrows(ax, s, origin=(1, 2, 3)), ValueError, "origin"),
        (lambda ax, s: topview.TermBars(None, s), TypeError, "ax"),
        (lambda ax, s: topview.TermMagnitudes(ax, s, xmax=-1), ValueError, "xmax"),
        (
            lambda ax, s: topview.TermMagnitudes(ax, s).update(None),
            TypeError,
            "^TermMagnitudes.update: terms must be the mapping",
        ),
    ],
)
def test_drawing_refuses_bad_input(ax, scene, make, error, words):
    with pytest.raises(error, match=words):
        make(ax, scene)


# ------------------------------------------------------------- two frames, one motion


def two_views(scene, **options):
    fig = Figure(figsize=(6, 3), dpi=50)
    from matplotlib.backends.backend_agg import FigureCanvasAgg

    FigureCanvasAgg(fig)
    return fig, topview.TwoViews(*fig.subplots(1, 2), scene, **options)


def test_two_views_draw_the_two_frames(scene):
    fig, views = two_views(scene, time=3.0)
    m = topview.moment(scene, 3.0)
    assert views.heli_now.get_xydata()[0] == pytest.approx(m["r_A"][:2])
    assert views.rel_now.get_xydata()[0] == pytest.approx(m["radar"].r_AB[:2])
    start, end = views.a_arrow.ends
    np.testing.assert_allclose(np.subtract(end, start), views.a_scale * m["a_A"][:2])
    start, end = views.a_rel_arrow.ends
    np.testing.assert_allclose(np.subtract(end, start), views.a_scale * scene.a_rel[:2])
    size_a, size_a_rel = np.linalg.norm(m["a_A"]), np.linalg.norm(scene.a_rel)
    assert abs(size_a - size_a_rel) > 1  # the same motion, a different a in each frame
    assert f"|a| = {size_a:.1f} m/s²" in views.ground_text.get_text()
    assert f"|a_rel| = {size_a_rel:.1f} m/s²" in views.radar_text.get_text()
    # the views hold the paths of the whole window
    for ax, line in ((views.ax_ground, views.heli_path), (views.ax_radar, views.rel_path)):
        (x0, x1), (y0, y1) = ax.get_xlim(), ax.get_ylim()
        xy = line.get_xydata()
        assert x0 < xy[:, 0].min() and xy[:, 0].max() < x1
        assert y0 < xy[:, 1].min() and xy[:, 1].max() < y1


def test_two_views_time_moves_only_the_moving_artists(scene):
    fig, views = two_views(scene)
    limits = [(ax.get_xlim(), ax.get_ylim()) for ax in fig.axes]
    before = views.heli_now.get_xydata().copy()
    path = views.heli_path.get_xydata().copy()
    views.update(time=-6.0)
    assert not np.allclose(views.heli_now.get_xydata(), before)
    np.testing.assert_array_equal(views.heli_path.get_xydata(), path)  # a path stays
    assert [(ax.get_xlim(), ax.get_ylim()) for ax in fig.axes] == limits
    other = boat.boat_scene(**{**NOTE, "v_rel": [0.0, 0.0, 0.0]})
    views.update(other)
    assert not np.allclose(views.heli_path.get_xydata(), path)  # a new scene: new paths


@pytest.mark.parametrize(
    ("make", "error", "words"),
    [
        (lambda s: topview.moment(s, "1"), TypeError, "time"),
        (lambda s: topview.moment(None, 0.0), TypeError, "scene"),
        (lambda s: topview.TwoViews(None, Figure().subplots(), s), TypeError, "ax_ground"),
        (lambda s: topview.TwoViews(*Figure().subplots(1, 2), s, window=0), ValueError, "window"),
        (
            lambda s: topview.TwoViews(*Figure().subplots(1, 2), s, time=float("nan")),
            ValueError,
            "time",
        ),
    ],
)
def test_two_views_refuse_bad_input(scene, make, error, words):
    with pytest.raises(error, match=words):
        make(scene)


def test_two_views_speak_the_language_in_use(scene):
    import rotkin

    rotkin.use_language("ja")
    try:
        fig, views = two_views(scene)
        labels = [h.get_label() for h in views.handles()]
        assert labels[0] == "船 B" and "左舷" in views.ax_radar.get_ylabel()
    finally:
        rotkin.use_language("en")
    fig, views = two_views(scene)
    assert views.handles()[0].get_label() == "boat B"
    assert views.ax_radar.get_ylabel() == "y (m): to port"


def test_two_views_with_the_ground_s_a_held(scene):
    """held="ground" (notebook 05): the ground's a arrow stays, the radar's a_rel turns."""
    fig, views = two_views(scene, held="ground", window=5.0, fontsize=12)
    arrows = []
    for t in (-4.0, 4.0):
        views.update(time=t)
        m = topview.moment(scene, t, held="ground")
        start, end = views.a_arrow.ends
        np.testing.assert_allclose(np.subtract(end, start), views.a_scale * scene.acceleration[:2])
        start, end = views.a_rel_arrow.ends
        arrows.append(np.subtract(end, start))
        np.testing.assert_allclose(arrows[-1], views.a_scale * m["radar"].a_rel[:2])
        assert views.rel_now.get_xydata()[0] == pytest.approx(m["radar"].r_AB[:2])
    assert not np.allclose(*arrows) and views.ground_text.get_fontsize() == 12
    for ax, line in ((views.ax_ground, views.heli_path), (views.ax_radar, views.rel_path)):
        (x0, x1), (y0, y1) = ax.get_xlim(), ax.get_ylim()
        xy = line.get_xydata()
        assert x0 < xy[:, 0].min() and xy[:, 0].max() < x1
        assert y0 < xy[:, 1].min() and xy[:, 1].max() < y1
    with pytest.raises(ValueError, match="held"):
        two_views(scene, held="sea")
