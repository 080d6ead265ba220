"""rotkin.explorer: the sliders redraw the figure, fast and deterministically, and the
notebook stores a stable output for it (tests/notebook_tools.drop_live_widgets)."""

from __future__ import annotations

import base64
import io
import math

import nbformat
import numpy as np
import pytest
from matplotlib.figure import Figure
from matplotlib.text import Text
from PIL import Image

import rotkin
from notebook_tools import WIDGET_VIEW, drop_live_widgets
from rotkin import explorer, topview


@pytest.fixture
def ex():
    """A fresh explorer, for tests that move it."""
    made = explorer.Explorer()
    yield made
    made.close()


@pytest.fixture(scope="module")
def still():
    """One explorer for the tests that only look (making one takes a few tenths of a second)."""
    made = explorer.Explorer()
    yield made
    made.close()


def test_first_frame_is_the_note_with_the_exact_a_B(still):
    s = still.scene
    np.testing.assert_allclose(s.r_AB, explorer.NOTE_R_AB, atol=1e-8)
    np.testing.assert_allclose(s.v_rel, explorer.NOTE_V_REL, atol=1e-8)
    assert math.isclose(s.turn_rate, 5 * math.pi / 180)
    assert math.isclose(s.a_B[1], 15 * 5 * math.pi / 180)
    expected = rotkin.acceleration_terms(s.r_AB, s.v_rel, s.a_rel, [0, 0, s.turn_rate], None, s.a_B)
    assert all(np.array_equal(still.scene.terms[n], expected[n]) for n in rotkin.TERM_NAMES)
    assert {name: slider.value for name, slider in still.sliders.items()} == {
        name: spec[4] for name, spec in explorer.SLIDERS.items()
    }


def test_first_frame_is_readable_when_projected(still):
    """The stored frame is what a projected notebook or RISE slide shows: it must fit a
    notebook's output area (about 1000 pixels) without being scaled down, and its smallest
    text must stay at least 13 pixels high (9 points at 110 dpi), like the notebook's own."""
    with Image.open(io.BytesIO(still.frame_png())) as frame:
        width, height = frame.size
    assert (width, height) == (946, 506)
    still.figure.canvas.draw()  # lay the texts out, as the first frame did
    texts = [
        t
        for t in still.figure.findobj(Text)
        if t.get_visible() and t.get_text().strip() and t.get_window_extent().width > 0
    ]
    smallest = min(t.get_fontsize() for t in texts) * still.figure.dpi / 72
    assert smallest >= 13, f"the smallest text is {smallest:.1f} pixels high"
    inside = still.figure.bbox.padded(1)
    outside = [t.get_text() for t in texts if not inside.contains(*t.get_window_extent().p0)]
    outside += [t.get_text() for t in texts if not inside.contains(*t.get_window_extent().p1)]
    assert not outside, f"text cut off at the figure's edge: {outside}"


def test_a_slider_change_redraws(ex):
    png, readout = ex.frame_png(), ex.readout.value
    coriolis = ex.scene.terms["coriolis"].copy()
    ex.sliders["v_rel_scale"].value = 2.0
    assert ex.frame_png() != png and ex.frame_png()[:4] == b"\x89PNG"
    assert ex.image.value == ex.frame_png()  # the Image widget shows the new frame
    assert ex.readout.value != readout and "18.82" in ex.readout.value
    np.testing.assert_allclose(
        ex.scene.terms["coriolis"], 2 * coriolis, atol=1e-8
    )  # Coriolis grows with v_rel


def test_each_slider_moves_its_own_quantity(ex):
    base = ex.scene
    ex.sliders["speed"].value = 30.0  # the boat's speed: v_B and a_B only
    np.testing.assert_allclose(ex.scene.a_B, 2 * base.a_B, atol=1e-8)
    assert np.array_equal(ex.scene.terms["coriolis"], base.terms["coriolis"])
    ex.sliders["turn_rate_deg"].value = -5.0  # turning right flips the Coriolis term
    np.testing.assert_allclose(ex.scene.terms["coriolis"], -base.terms["coriolis"], atol=1e-8)
    ex.sliders["turn_rate_deg"].value = 0.0
    for name in ("origin", "coriolis", "centripetal"):
        assert not ex.scene.terms[name].any()
    np.testing.assert_allclose(ex.view.boat_path.get_xydata()[:, 1], 0.0, atol=1e-9)  # straight


def test_frames_are_deterministic_and_blitting_is_faithful(ex):
    first = ex.frame_png()
    twin = explorer.Explorer()
    assert twin.frame_png() == first  # the same values give the same bytes
    twin.close()
    ex.update(v_rel_scale=1.2, turn_rate_deg=6.0)  # within the bars' first scale
    assert ex.frame_png() != first
    ex.update(v_rel_scale=1.0, turn_rate_deg=5.0)
    assert ex.frame_png() == first  # the restored background leaves no trace


def test_a_change_redraws_only_the_moving_artists(ex, monkeypatch):
    full_draws = []
    canvas = ex.figure.canvas
    original = canvas.draw
    monkeypatch.setattr(canvas, "draw", lambda: full_draws.append(1) or original())
    counts = [len(ax.get_children()) for ax in ex.figure.axes]
    for value in np.linspace(0.2, 1.3, 12):
        ex.sliders["v_rel_scale"].value = float(value)
    # blitting: no full redraw while the bars' scale holds (its speed is measured in
    # tests/benchmarks/run.py, not here: a loaded machine must not turn a timing red)
    assert full_draws == []
    assert [len(ax.get_children()) for ax in ex.figure.axes] == counts  # no new artists
    ex.update(v_rel_scale=2.0, turn_rate_deg=10.0)  # the bars outgrow their scale
    assert full_draws == [1]


def test_update_sets_the_sliders_and_redraws_once(ex):
    calls = []
    ex.image.observe(lambda change: calls.append(change["new"]), names="value")
    ex.update(turn_rate_deg=2.5, speed=10.0, v_rel_scale=0.5)
    assert calls == [ex.frame_png()]  # one new frame shown, not one per slider
    assert [ex.sliders[n].value for n in ("turn_rate_deg", "speed", "v_rel_scale")] == [
        2.5,
        10.0,
        0.5,
    ]
    assert math.isclose(ex.scene.turn_rate, math.radians(2.5))


@pytest.mark.parametrize(
    ("values", "error", "words"),
    [
        ({"omega": 3.0}, TypeError, "omega"),
        ({"speed": "fast"}, TypeError, "speed"),
        ({"speed": True}, TypeError, "speed"),
        ({"turn_rate_deg": float("nan")}, ValueError, "turn_rate_deg"),
        ({"turn_rate_deg": 45.0}, ValueError, "from -10 to 10"),
        ({"v_rel_scale": -1.0}, ValueError, "v_rel_scale"),
        ({"time": 30.0}, ValueError, "time"),
    ],
)
def test_bad_values_are_refused(still, values, error, words):
    with pytest.raises(error, match=words):
        still.update(**values)
    if "omega" not in values:
        with pytest.raises(error, match=words):
            explorer.Explorer(**values)


def test_bad_dpi_is_refused():
    with pytest.raises(ValueError, match="dpi"):
        explorer.Explorer(dpi=0)


def test_dom_classes_for_the_browser_test(still):
    assert "rotkin-explorer" in still.widget._dom_classes
    assert "rotkin-explorer-figure" in still.image._dom_classes
    assert "rotkin-explorer-readout" in still.readout._dom_classes
    for name, spec in explorer.SLIDERS.items():
        assert spec[5] in still.sliders[name]._dom_classes
    assert list(still.widget.children) == [*still.sliders.values(), still.readout, still.image]


def test_display_bundle_is_stable(still):
    bundle = still._repr_mimebundle_()
    assert bundle[WIDGET_VIEW]["model_id"] == still.widget.model_id
    assert base64.b64decode(bundle["image/png"]) == still.frame_png()
    assert bundle["text/plain"].startswith("Explorer:") and "0x" not in bundle["text/plain"]
    twin = explorer.Explorer()
    assert twin._repr_mimebundle_()["text/plain"] == bundle["text/plain"]
    assert twin._repr_mimebundle_()["image/png"] == bundle["image/png"]
    twin.close()


def test_drop_live_widgets_keeps_the_still_frame():
    nb = nbformat.v4.new_notebook()
    cell = nbformat.v4.new_code_cell("explorer.Explorer()")
    cell.outputs = [
        nbformat.v4.new_output(
            "execute_result",
            data={
                "text/plain": "Explorer: ...",
                "image/png": "iVBORw0KGgo=",
                WIDGET_VIEW: {"version_major": 2, "version_minor": 0, "model_id": "1f2e"},
            },
            execution_count=1,
        )
    ]
    nb.cells.append(cell)
    nb.metadata["widgets"] = {"application/vnd.jupyter.widget-state+json": {"state": {}}}
    drop_live_widgets(nb)
    assert "widgets" not in nb.metadata
    assert set(nb.cells[0].outputs[0].data) == {"text/plain", "image/png"}


def test_the_time_slider_moves_the_two_views(ex):
    png, heli, rel = ex.frame_png(), ex.view.heli_now.get_xydata(), ex.view.rel_now.get_xydata()
    terms = {name: term.copy() for name, term in ex.now["radar"].terms.items()}
    ex.sliders["time"].value = 4.0
    assert ex.frame_png() != png and "t = 4.0 s" in ex.readout.value
    m = topview.moment(ex.scene, 4.0)  # the ground's and the radar's view of t = 4 s
    np.testing.assert_allclose(ex.view.heli_now.get_xydata()[0], m["r_A"][:2])
    np.testing.assert_allclose(ex.view.rel_now.get_xydata()[0], m["radar"].r_AB[:2])
    assert not np.allclose(ex.view.heli_now.get_xydata(), heli)
    assert not np.allclose(ex.view.rel_now.get_xydata(), rel)
    # the bars give the terms at t: v_rel(t) moves the Coriolis term, a_rel stays
    assert not np.allclose(ex.now["radar"].terms["coriolis"], terms["coriolis"])
    np.testing.assert_array_equal(ex.now["radar"].terms["relative"], terms["relative"])
    width = ex.bars.bars["coriolis"].get_width()
    assert width == pytest.approx(np.linalg.norm(m["radar"].terms["coriolis"]))
    assert ex.scene.r_AB.tolist() == list(explorer.NOTE_R_AB)  # the data of t = 0 stay


def test_each_slider_changes_the_picture(ex):
    for name, slider in ex.sliders.items():
        before = ex.frame_png()
        slider.value = slider.min + 0.8 * (slider.max - slider.min)
        assert ex.frame_png() != before, f"moving {name} did not change the picture"


def test_the_animation_takes_the_still_frame_s_place():
    from rotkin.animation import animate

    fig = Figure(figsize=(1, 1), dpi=20)
    (dot,) = fig.add_subplot(xlim=(0, 1)).plot([0], [0], "o")
    movie = animate(fig, lambda x: dot.set_xdata([x]), [0.0, 0.5, 1.0])
    with_movie = explorer.Explorer(animation=movie)
    bundle = with_movie._repr_mimebundle_()
    # a viewer without widgets picks the richest image it finds: only the GIF is offered
    assert base64.b64decode(bundle["image/gif"]) == movie.data and "image/png" not in bundle
    assert WIDGET_VIEW in bundle
    with_movie.close()
    with pytest.raises(TypeError, match="animation"):
        explorer.Explorer(animation=b"GIF89a")


def test_film_makes_the_explorer_s_own_stand_in():
    """Explorer.film: the explorer's own figure as one slider runs, shown where there are no
    widgets (notebook 05 stores it in place of another cell's animation); the slider goes back."""
    ex = explorer.Explorer(held="ground")
    movie = ex.film("v_rel_scale", [0.0, 1.0, 2.0])
    assert movie.frames == 3 and movie.size == tuple(ex.figure.canvas.get_width_height())
    bundle = ex._repr_mimebundle_()
    assert base64.b64decode(bundle["image/gif"]) == movie.data and "image/png" not in bundle
    assert ex.sliders["v_rel_scale"].value == 1.0 and ex._values["v_rel_scale"] == 1.0
    before = ex.frame_png()
    ex.update(time=3.0)  # the explorer still redraws after filming
    assert ex.frame_png() != before
    np.testing.assert_allclose(ex.now["a_A"], ex.scene.acceleration)  # held="ground": a stays
    with pytest.raises(TypeError, match="film"):
        ex.film("colour", [0.0, 1.0])
    with pytest.raises(ValueError, match="v_rel_scale"):
        ex.film("v_rel_scale", [0.0, 5.0])
    ex.close()
