"""rotkin.labels: the older drawing code (draw_frame, the term charts, the boat's top view and
sketch, the boat explorer) writes Japanese after use_language("ja"), looked up when it draws,
with every glyph in the font, and English again after use_language("en")."""

from __future__ import annotations

import io
import warnings

import numpy as np
import pytest
from matplotlib.figure import Figure
from matplotlib.text import Text

import rotkin
from rotkin import explorer, figures, labels, termcharts, topview

TERMS_JA = [
    "原点の加速度\n$a_B$",
    "相対加速度\n$a_{rel}$",
    "接線加速度（オイラーの加速度とも）\n$\\alpha \\times r_{A/B}$",
    "コリオリの加速度\n$2\\omega \\times v_{rel}$",
    "求心加速度\n$\\omega \\times (\\omega \\times r_{A/B})$",
    "和 $a$",
]


@pytest.fixture
def japanese():
    rotkin.use_language("ja")
    yield
    rotkin.use_language("en")


def every_glyph_drawn(fig) -> None:
    """Draw the figure; a missing glyph ("Glyph ... missing from font(s)") fails the test."""
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        fig.savefig(io.BytesIO(), format="png", dpi=40)


def legend_texts(ax) -> list[str]:
    return [t.get_text() for t in ax.get_legend().get_texts()]


def test_draw_frame_in_japanese_then_english_again(japanese):
    R = rotkin.rotation_matrix([0, 0, 1], np.pi / 2)
    ax = figures.draw_frame(Figure().add_subplot(projection="3d"), R, axis=[0, 0, 1])
    assert legend_texts(ax) == [
        "静止座標系の x, y, z",
        "回転させた座標軸 i = R[:, 0]",
        "回転させた座標軸 j = R[:, 1]",
        "回転させた座標軸 k = R[:, 2]",
        "回転軸 ê",
    ]
    assert [ax.get_xlabel(), ax.get_zlabel()] == [
        "x（静止座標系、単位長さ）",
        "z（静止座標系、単位長さ）",
    ]
    assert [t.get_text() for t in ax.texts] == ["x", "y", "z", "i", "j", "k", "ê"]  # symbols stay
    every_glyph_drawn(ax.figure)
    rotkin.use_language("en")  # the same call, now in English: looked up when drawn
    ax = figures.draw_frame(Figure().add_subplot(projection="3d"), R, axis=[0, 0, 1])
    assert legend_texts(ax)[1] == "rotated i = R[:, 0]"
    assert ax.get_xlabel() == "x (fixed, unit lengths)"


def test_term_charts_in_japanese(japanese, scene):
    fig = Figure(figsize=(9, 3))
    ax_arrows, ax_bars, ax_sizes = fig.subplots(1, 3)
    arrows = termcharts.TermArrows(ax_arrows, scene)
    assert [h.get_label() for h in arrows.handles()] == TERMS_JA
    assert list(termcharts.TERM_LABELS.values()) == TERMS_JA  # a live view of the catalog
    termcharts.TermBars(ax_bars, scene)
    assert [t.get_text() for t in ax_bars.get_xticklabels()] == [
        "x（前方）",
        "y（左舷）",
        "z（上）",
    ]
    assert ax_bars.get_ylabel() == "成分 (m/s²)"
    termcharts.TermMagnitudes(ax_sizes, scene)
    ticks = [t.get_text() for t in ax_sizes.get_yticklabels()]
    assert ticks[2:4] == [  # beside the explorer's radar view: a short name, a long one broken
        "接線加速度\n$\\alpha \\times r_{A/B}$",
        "コリオリの\n加速度\n$2\\omega \\times v_{rel}$",
    ]
    assert ticks[:2] + ticks[4:] == TERMS_JA[:2] + TERMS_JA[4:]
    assert ax_sizes.get_xlabel() == "大きさ (m/s²)"
    every_glyph_drawn(fig)


def test_term_charts_in_english(scene):
    rotkin.use_language("en")
    ax = Figure().subplots()
    labels_en = [h.get_label() for h in termcharts.TermArrows(ax, scene).handles()]
    assert labels_en == [
        "$a_B$",
        "$a_{rel}$",
        "$\\alpha \\times r_{A/B}$",
        "$2\\omega \\times v_{rel}$",
        "$\\omega \\times (\\omega \\times r_{A/B})$",
        "$a$ (sum)",
    ]
    termcharts.TermMagnitudes(ax, scene)  # the ticks: the same labels on one line each
    assert [t.get_text() for t in ax.get_yticklabels()] == labels_en


def test_top_view_and_sketch_in_japanese(japanese, scene):
    fig = Figure(figsize=(8, 3))
    ax_map, ax_sketch = fig.subplots(1, 2)
    view = topview.TopView(ax_map, scene, terms=True)
    assert [ax_map.get_xlabel(), ax_map.get_ylabel()] == [
        "x (m)：t = 0 での船の進行方向",
        "y (m)：左舷方向",
    ]
    assert legend_texts(ax_map) == [
        "船 B（印は t = 0 の位置）",
        "ヘリコプター A（t = 0）",
        "旋回円",
        "速度 × 4 s",
        "船の $a_B$ × 25 s²",
        "ヘリコプターの五つの項（順につなぐ）× 25 s²、\n破線：その和 $a$",
    ]
    assert view.handles()[-1].get_label() == legend_texts(ax_map)[-1]
    topview.sketch_boat_axes(ax_sketch, r_AB=scene.r_AB)
    assert [t.get_text() for t in ax_sketch.texts if t.get_text()] == [
        "x：前方",
        "y：左舷方向（左）",
        "z：上（紙面の手前向き）",
        "左へ旋回：\nω は +z 方向",
        "旋回の中心（+y 方向）",
        "レーダ：ヘリコプター\n（r_A/B の方向）",
    ]
    every_glyph_drawn(fig)
    rotkin.use_language("en")
    single = topview.TopView(Figure().subplots(), scene)  # one arrow for a, in English
    assert single.handles()[-1].get_label() == "helicopter's $a$ × 25 s²"


def test_the_explorer_in_japanese(japanese):
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # it draws its first frame when made
        ex = explorer.Explorer()
    try:
        assert [s.description for s in ex.sliders.values()] == [
            "船の角速度 ω (°/s)",
            "船の速さ v_B (m/s)",
            "レーダの v_rel の倍率",
            "時刻 t (s)",
        ]
        titles = [ax.get_title() for ax in ex.figure.axes]
        assert titles == ["地上から見た運動", "レーダから見た運動", "時刻 t での五つの項"]
        suptitle = ex.figure.get_suptitle()
        assert suptitle.startswith("コリオリの加速度 $2\\omega \\times v_{rel}$ は")
        assert "（レーダが見る |a_rel| = 13.01 m/s²）" in ex.readout.value
        assert ex._repr_mimebundle_()["text/plain"].startswith("探索ツール：")
        # the Japanese tick labels stay clear of the radar's view beside them
        renderer = ex.figure.canvas.get_renderer()
        radar_right = ex.figure.axes[1].get_window_extent(renderer).x1
        ticks = ex.figure.axes[2].get_yticklabels()
        assert min(t.get_window_extent(renderer).x0 for t in ticks) > radar_right - 8
        inside = ex.figure.bbox.padded(1)  # and no Japanese text runs off the figure
        for t in ex.figure.findobj(Text):
            if t.get_visible() and t.get_text().strip():
                box = t.get_window_extent(renderer)
                assert inside.contains(*box.p0) and inside.contains(*box.p1), t.get_text()
        every_glyph_drawn(ex.figure)
    finally:
        ex.close()


def test_the_explorer_in_english_is_as_before():
    rotkin.use_language("en")
    ex = explorer.Explorer()
    try:
        assert [s.description for s in ex.sliders.values()] == [
            spec[0] for spec in explorer.SLIDERS.values()
        ]
        assert [ax.get_title() for ax in ex.figure.axes][0] == "the ground's view"
        assert ex.readout.value.endswith("(the radar's |a_rel| = 13.01 m/s²)")
    finally:
        ex.close()


def test_catalog_labels_read_the_language_in_use(japanese):
    view = labels.CatalogLabels({"total": "term.total"})
    assert dict(view) == {"total": "和 $a$"} and len(view) == 1
    rotkin.use_language("en")
    assert dict(view) == {"total": "$a$ (sum)"} and "'en'" in repr(view)


def test_no_bold_ipaex_message_reaches_a_notebook():
    """IPAex Gothic has no bold: matplotlib's 'now using 400' note for it would be stored as a
    stderr output under a Japanese draw_frame cell; that note alone is dropped."""
    import logging

    from rotkin import text

    text.use_language("ja")  # the filter comes with the Japanese font
    text.use_language("en")
    fonts_log = logging.getLogger("matplotlib.font_manager")

    def record(message: str) -> logging.LogRecord:
        return fonts_log.makeRecord(fonts_log.name, logging.WARNING, __file__, 0, message, (), None)

    note = "findfont: Failed to find font weight bold for IPAexGothic, now using 400."
    assert not fonts_log.filter(record(note))
    assert fonts_log.filter(record("findfont: Font family 'Nope' not found."))
    assert fonts_log.filter(record("findfont: Failed to find font weight bold for Other, ..."))
