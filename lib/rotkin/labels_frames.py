"""The words of notebook 01's moving pictures, in English and Japanese (catalog entries).

:class:`rotkin.figures.TurningFrame` (the frame turned by R(ê, φ)) and
:class:`rotkin.explorer.FrameExplorer` (its sliders for ê and φ) look these up with
:func:`rotkin.text.say` when they draw, so after ``rotkin.use_language("ja")`` their legend,
title, slider labels, read-out and still text are Japanese. They sit here, not beside their
code, so that ``explorer.py`` stays under 600 lines.

The Japanese follows the note's terms: 回転させた座標軸 (the turned i, j, k), 静止座標系,
回転軸 ê, 回転角 φ. Keys start with ``turning.`` (TurningFrame) or ``frame_explorer.``
(FrameExplorer). The texts are :meth:`str.format` templates: a brace that must reach the
caller (the title's ``{phi_deg:3.0f}``, filled in at every frame) is written doubled.
"""

from __future__ import annotations

from .text import register, say

__all__ = ["say"]

# fmt: off
register({
    # TurningFrame's legend (its fixed axes reuse draw_frame's "frame.fixed")
    "turning.axis": {"en": "axis ê", "ja": "回転軸 ê"},
    "turning.circle": {"en": "each tip's circle about ê", "ja": "各先端が ê のまわりに描く円"},
    "turning.turned": {"en": "turned {labels}", "ja": "回転させた座標軸 {labels}"},
    # FrameExplorer: sliders, figure title, read-out, what a viewer without widgets reads
    "frame_explorer.azimuth_deg": {"en": "ê: azimuth (°)", "ja": "ê の方位角 (°)"},
    "frame_explorer.elevation_deg": {"en": "ê: elevation (°)", "ja": "ê の仰角 (°)"},
    "frame_explorer.phi_deg": {"en": "angle φ (°)", "ja": "回転角 φ (°)"},
    "frame_explorer.title": {"en": "Turn ê and φ: R(ê, φ), φ = {{phi_deg:3.0f}}°",
                             "ja": "ê と φ を変える：R(ê, φ)、φ = {{phi_deg:3.0f}}°"},
    "frame_explorer.readout": {
        "en": "ê = ({e[0]:.3f}, {e[1]:.3f}, {e[2]:.3f}), φ = {phi_deg:.0f}° &nbsp;→&nbsp; "
              "turned i = ({i[0]:.3f}, {i[1]:.3f}, {i[2]:.3f})",
        "ja": "ê = ({e[0]:.3f}, {e[1]:.3f}, {e[2]:.3f}), φ = {phi_deg:.0f}° &nbsp;→&nbsp; "
              "回転させた i = ({i[0]:.3f}, {i[1]:.3f}, {i[2]:.3f})"},
    "frame_explorer.text": {
        "en": "Explorer: the frame turned by R(ê, φ); sliders for the direction of the axis ê"
              " (azimuth and elevation) and the angle φ (run the cell in JupyterLab to move"
              " them)",
        "ja": "探索ツール：R(ê, φ) で回転させた座標軸。スライダで回転軸 ê の向き（方位角と"
              "仰角）と回転角 φ を変えられる（JupyterLab でセルを実行すると動かせる）"},
})
# fmt: on

# fmt: off
register({
    # notebook 01: the picture of Rodrigues' formula (drawn in the notebook itself): the part
    # of r along ê stays, the part across ê turns by φ in the plane across ê
    "rodrigues.cone_title": {"en": "r turned about ê by φ = {phi_deg:.0f}°: r sweeps a cone",
                             "ja": "ê のまわりに φ = {phi_deg:.0f}° 回した r：r は円錐を描く"},
    "rodrigues.plane_title": {"en": "the plane across ê, seen from ê's tip",
                              "ja": "ê に垂直な平面（ê の先から見る）"},
    "rodrigues.r": {"en": "r", "ja": "r"},
    "rodrigues.turned": {"en": "R r (rotkin.rotation_matrix)",
                         "ja": "R r（rotkin.rotation_matrix）"},
    "rodrigues.parallel": {"en": "r∥ = (ê · r) ê: stays", "ja": "r∥ = (ê · r) ê：変わらない"},
    "rodrigues.perpendicular": {"en": "r⊥ = r − r∥", "ja": "r⊥ = r − r∥"},
    "rodrigues.quarter": {"en": "ê × r⊥: r⊥ turned 90°", "ja": "ê × r⊥：r⊥ を 90° 回したもの"},
    "rodrigues.perpendicular_turned": {"en": "cos φ r⊥ + sin φ ê × r⊥",
                                       "ja": "cos φ r⊥ + sin φ ê × r⊥"},
    "rodrigues.circle": {"en": "circle of r's tip about ê", "ja": "r の先端が ê のまわりに描く円"},
    "rodrigues.cos_part": {"en": "cos φ r⊥", "ja": "cos φ r⊥"},
    "rodrigues.sin_part": {"en": "sin φ ê × r⊥", "ja": "sin φ ê × r⊥"},
})
# fmt: on
