"""The words of rotkin's older drawing code, in English and Japanese (catalog entries).

Every text that :func:`rotkin.figures.draw_frame`, the five-term charts
(:mod:`rotkin.termcharts`), the boat's top view and sketch (:mod:`rotkin.topview`) and the
boat explorer (:class:`rotkin.explorer.Explorer`) put on a figure or a widget is registered
here with :func:`rotkin.text.register` and looked up with :func:`rotkin.text.say` when the
figure is drawn, so a figure drawn after ``rotkin.use_language("ja")`` speaks Japanese. They
live together (not beside their code) so that a translator reads them in one place and the
drawing modules stay under 600 lines.

The Japanese follows the note's terms (静止座標系, 回転させた座標軸, 左舷, レーダ, 船) and, for
the terms the note does not name, the textbook ones of ja/00's glossary: 相対加速度,
接線加速度 (the α × r term, also called オイラーの加速度), コリオリの加速度, 求心加速度; 角速度
for a rate of turn. A colon after Japanese text is the full-width ：.
Keys are prefixed by what draws them (``frame.``, ``term.``, ``chart.``, ``sketch.``,
``topview.``, ``explorer.``), so they cannot collide with other modules' entries. The texts
are :meth:`str.format` templates: a literal brace (mathtext's ``v_{rel}``) is written
doubled.

:data:`TERM_LABELS` is a live mapping: ``TERM_LABELS["coriolis"]`` is the Coriolis term's
label in the language in use when it is read.
"""

from __future__ import annotations

from collections.abc import Iterator, Mapping

from .text import language, register, say

__all__ = ["TERM_LABELS", "TICK_LABELS", "CatalogLabels", "say"]


class CatalogLabels(Mapping):
    """A read-only mapping of names to catalog texts, looked up when read (not when made).

    >>> labels = CatalogLabels({"total": "term.total"})
    >>> labels["total"]
    '$a$ (sum)'
    """

    def __init__(self, keys: Mapping[str, str]):
        self._keys = dict(keys)

    def __getitem__(self, name: str) -> str:
        return say(self._keys[name])

    def __iter__(self) -> Iterator[str]:
        return iter(self._keys)

    def __len__(self) -> int:
        return len(self._keys)

    def __repr__(self) -> str:
        return f"<labels in {language()!r}: {dict(self)!r}>"


# fmt: off
register({
    # draw_frame (rotkin.figures)
    "frame.fixed": {"en": "fixed x, y, z", "ja": "静止座標系の x, y, z"},
    "frame.rotated": {"en": "rotated {label} = R[:, {n}]",
                      "ja": "回転させた座標軸 {label} = R[:, {n}]"},
    "frame.axis": {"en": "rotation axis ê", "ja": "回転軸 ê"},
    "frame.axis label": {"en": "{axis} (fixed, unit lengths)",
                         "ja": "{axis}（静止座標系、単位長さ）"},
    # the five-term charts (rotkin.termcharts); the terms' own labels are below
    "chart.x": {"en": "x (forward)", "ja": "x（前方）"},
    "chart.y": {"en": "y (port)", "ja": "y（左舷）"},
    "chart.z": {"en": "z (up)", "ja": "z（上）"},
    "chart.component": {"en": "component (m/s²)", "ja": "成分 (m/s²)"},
    "chart.magnitude": {"en": "magnitude (m/s²)", "ja": "大きさ (m/s²)"},
    # the boat's sketch (rotkin.topview.sketch_boat_axes)
    "sketch.x": {"en": "x: forward", "ja": "x：前方"},
    "sketch.y": {"en": "y: to port (left)", "ja": "y：左舷方向（左）"},
    "sketch.z": {"en": "z: up, out of the page", "ja": "z：上（紙面の手前向き）"},
    "sketch.turn": {"en": "turning left:\nω along +z", "ja": "左へ旋回：\nω は +z 方向"},
    "sketch.centre": {"en": "centre of the turn (+y)", "ja": "旋回の中心（+y 方向）"},
    "sketch.radar": {"en": "radar: helicopter\n(direction of r_A/B)",
                     "ja": "レーダ：ヘリコプター\n（r_A/B の方向）"},
    # the boat's top view (rotkin.topview.TopView); {a} is "× 25 s²"
    "topview.x": {"en": "x (m): the boat's heading at t = 0",
                  "ja": "x (m)：t = 0 での船の進行方向"},
    "topview.y": {"en": "y (m): to port", "ja": "y (m)：左舷方向"},
    "topview.boat": {"en": "boat B (marker: t = 0)", "ja": "船 B（印は t = 0 の位置）"},
    "topview.helicopter": {"en": "helicopter A (t = 0)", "ja": "ヘリコプター A（t = 0）"},
    "topview.circle": {"en": "turning circle", "ja": "旋回円"},
    "topview.velocities": {"en": "velocities × {v_scale:g} s", "ja": "速度 × {v_scale:g} s"},
    "topview.a_B": {"en": "boat's $a_B$ {a}", "ja": "船の $a_B$ {a}"},
    "topview.a": {"en": "helicopter's $a$ {a}", "ja": "ヘリコプターの $a$ {a}"},
    "topview.terms": {"en": "helicopter's 5 terms tip to tail {a},\ndashed: their sum $a$",
                      "ja": "ヘリコプターの五つの項（順につなぐ）{a}、\n破線：その和 $a$"},
    # the boat explorer (rotkin.explorer.Explorer): sliders, titles, read-out, still text
    "explorer.turn_rate_deg": {"en": "turn rate ω (°/s)", "ja": "船の角速度 ω (°/s)"},
    "explorer.speed": {"en": "boat speed v_B (m/s)", "ja": "船の速さ v_B (m/s)"},
    "explorer.v_rel_scale": {"en": "v_rel × (radar's)", "ja": "レーダの v_rel の倍率"},
    "explorer.time": {"en": "time t (s)", "ja": "時刻 t (s)"},
    "explorer.ground": {"en": "the ground's view", "ja": "地上から見た運動"},
    "explorer.radar": {"en": "what the radar sees", "ja": "レーダから見た運動"},
    "explorer.terms": {"en": "the five terms at t", "ja": "時刻 t での五つの項"},
    "explorer.title": {
        "en": r"Watch the Coriolis term $2\omega \times v_{{rel}}$ grow with $v_{{rel}}$"
              r" and with $\omega$",
        "ja": r"コリオリの加速度 $2\omega \times v_{{rel}}$ は $v_{{rel}}$ にも"
              r" $\omega$ にも比例して大きくなる"},
    "explorer.readout": {
        "en": "ω = {omega:.1f} °/s, v_B = {v_B:.1f} m/s, t = {t:.1f} s: |v_rel| = {v_rel:.1f} m/s"
              " &nbsp;→&nbsp; <b>|2ω × v_rel| = {coriolis:.2f} m/s²</b>, a_B = {a_B:.2f} m/s²,"
              " |a| = {a:.2f} m/s² (the radar's |a_rel| = {a_rel:.2f} m/s²)",
        "ja": "ω = {omega:.1f} °/s, v_B = {v_B:.1f} m/s, t = {t:.1f} s: |v_rel| = {v_rel:.1f} m/s"
              " &nbsp;→&nbsp; <b>|2ω × v_rel| = {coriolis:.2f} m/s²</b>, a_B = {a_B:.2f} m/s²,"
              " |a| = {a:.2f} m/s²（レーダが見る |a_rel| = {a_rel:.2f} m/s²）"},
    "explorer.text": {
        "en": "Explorer: the boat and the helicopter seen from the ground and by the radar,"
              " side by side, with the five acceleration terms' magnitudes; sliders for the"
              " turn rate ω, the boat speed v_B, a factor on the radar's v_rel and the time t"
              " (run the cell in JupyterLab to move them)",
        "ja": "探索ツール：地上から見た船とヘリコプター、レーダから見たヘリコプターを並べ、"
              "加速度の五つの項の大きさを示す。スライダで船の角速度 ω、船の速さ v_B、"
              "レーダの相対速度 v_rel に掛ける倍率、時刻 t を変えられる"
              "（JupyterLab でセルを実行すると動かせる）。"},
})
# fmt: on

# fmt: off
#: the five terms and their sum as the formula sheet writes them (mathtext), by name
_TERM_TEXTS = {
    "origin": {"en": r"$a_B$", "ja": "原点の加速度\n" r"$a_B$"},
    "relative": {"en": r"$a_{{rel}}$", "ja": "相対加速度\n" r"$a_{{rel}}$"},
    "euler": {"en": r"$\alpha \times r_{{A/B}}$",
              "ja": "接線加速度（オイラーの加速度とも）\n" r"$\alpha \times r_{{A/B}}$"},
    "coriolis": {"en": r"$2\omega \times v_{{rel}}$",
                 "ja": "コリオリの加速度\n" r"$2\omega \times v_{{rel}}$"},
    "centripetal": {"en": r"$\omega \times (\omega \times r_{{A/B}})$",
                    "ja": "求心加速度\n" r"$\omega \times (\omega \times r_{{A/B}})$"},
    "total": {"en": r"$a$ (sum)", "ja": r"和 $a$"},
}
# fmt: on
register({f"term.{name}": texts for name, texts in _TERM_TEXTS.items()})
# The magnitude chart's tick labels sit in a narrow gap beside the explorer's radar view:
# there the Coriolis term's Japanese name breaks after its "の" (コリオリの / 加速度), and
# the α × r term goes by its short name, 接線加速度.
_TICKS = {
    **_TERM_TEXTS,
    "euler": {**_TERM_TEXTS["euler"], "ja": "接線加速度\n" r"$\alpha \times r_{{A/B}}$"},
    "coriolis": {
        **_TERM_TEXTS["coriolis"],
        "ja": _TERM_TEXTS["coriolis"]["ja"].replace("の", "の\n", 1),
    },
}
register({f"tick.{name}": texts for name, texts in _TICKS.items()})

#: the five terms and their sum as the note writes them (matplotlib mathtext), in the
#: language in use when read; in Japanese with their names on a line above (相対加速度 ...)
TERM_LABELS = CatalogLabels({name: f"term.{name}" for name in _TERM_TEXTS})

#: the same for the magnitude chart's ticks (the longest Japanese name on two lines)
TICK_LABELS = CatalogLabels({name: f"tick.{name}" for name in _TERM_TEXTS})

# fmt: off
register({
    # notebook 04 (moving frames): the bead sliding out on a turning spoke, and a point P at
    # rest in the fixed frame seen from turning axes (their term charts are TermArrows/TermBars)
    "moving.fixed x": {"en": "x (m), fixed frame", "ja": "x (m)（静止座標系）"},
    "moving.fixed y": {"en": "y (m), fixed frame", "ja": "y (m)（静止座標系）"},
    "moving.bead path": {"en": "the bead's path, t = 0 … 2.5 s",
                         "ja": "ビーズの軌道（t = 0 … 2.5 s）"},
    "moving.bead": {"en": "the bead at t = {t:g} s", "ja": "t = {t:g} s のビーズ"},
    "moving.bead title": {
        "en": "The bead's five terms at t = {t:g} s, tip to tail\n(1 m/s² drawn as {scale:g} m)",
        "ja": "t = {t:g} s におけるビーズの加速度の五つの項（順につなぐ）\n"
              "（1 m/s² を {scale:g} m で描く）"},
    "moving.rest turning": {"en": "Seen from the turning axes: P goes round",
                            "ja": "回転座標から見ると P は回って見える"},
    "moving.rest path": {"en": "P's path seen from the turning axes",
                         "ja": "回転座標から見た P の軌道"},
    "moving.fixed axis": {"en": "the fixed x axis", "ja": "静止座標系の x 軸"},
    "moving.turning x": {"en": "x on the turning axes (m)", "ja": "回転座標の x (m)"},
    "moving.turning y": {"en": "y on the turning axes (m)", "ja": "回転座標の y (m)"},
    "moving.rest bars": {
        "en": "P's five terms at t = {t:g} s, on the turning axes:\neach component adds up to zero",
        "ja": "t = {t:g} s における P の五つの項（回転座標上の成分）：\nどの成分も和はゼロ"},
    "moving.component": {"en": "component on the turning axes (m/s²)",
                         "ja": "回転座標上の成分 (m/s²)"},
})
# fmt: on
