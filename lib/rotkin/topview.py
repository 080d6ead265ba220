"""The boat of the worked example (section 6 of the note) seen from above.

Notebook 05 and the explorer (:mod:`rotkin.explorer`) draw with these. The physics drawn
is :mod:`rotkin.boat`; the five-term arrows are :mod:`rotkin.termcharts`. The words are in the
language of :func:`rotkin.use_language` when a figure is made (:mod:`rotkin.labels`).

Frames and units. The fixed frame is the one that coincides with the boat's axes at t = 0:
x forward, y to port (left), z up; the boat's origin B is at the fixed origin at t = 0. A
*top view* is the xy plane seen from above (z out of the page); heights are not drawn.
Positions in m, velocities in m/s, accelerations in m/s^2, times in s, the turn rate in
rad/s (positive turns left, about +z). Vectors drawn as arrows on a map in metres are
scaled (a velocity by ``v_scale`` s, an acceleration by ``a_scale`` s^2); the legend says so.

* :func:`sketch_boat_axes`: the boat's axes (x forward, y to port, z up) and its turn;
* :class:`TopView`: the turning circle, both paths, the boat's axes, the v and a arrows and
  (optionally) the five term arrows, on a matplotlib ``Axes``; its ``update(scene)`` only
  moves the artists, so an interactive figure redraws fast;
* :class:`TwoViews`: the same motion in two frames side by side, the ground's and the
  radar's (the boat's turning axes), at any time t, with v and a in each; it draws the
  numbers of :func:`rotkin.boat.moment`.

(The five-term charts of :mod:`rotkin.termcharts` and ``moment`` are importable from here
too, as the notebooks have used them.)
"""

from __future__ import annotations

import numpy as np
from matplotlib.axes import Axes
from matplotlib.lines import Line2D
from matplotlib.patches import Circle

from ._inputs import choice, instance_of, numeric_array, positive_number
from .boat import HELD, BoatScene, boat_motion, helicopter_path, moment
from .labels import say  # rotkin.text's say, with the drawing code's entries registered
from .rotation import rotation_matrix
from .termcharts import (
    TERM_COLORS,
    TERM_LABELS,
    TermArrows,
    TermBars,
    TermMagnitudes,
    _arrow,
    _check_axes,
    _place,
)
from .text import register

__all__ = [
    "TERM_COLORS",
    "TERM_LABELS",
    "sketch_boat_axes",
    "TopView",
    "TwoViews",
    "moment",
    "TermArrows",
    "TermBars",
    "TermMagnitudes",
]

_HELI_COLOR = "tab:brown"
_BOAT_COLOR = "0.3"
_V_COLOR = "tab:cyan"


# --------------------------------------------------------------------------- drawing


def _check_scene(func: str, scene) -> BoatScene:
    return instance_of(func, "scene", scene, BoatScene, "a BoatScene (from rotkin.boat.boat_scene)")


def _paths(t, s: BoatScene, held: str):
    """The boat's and the helicopter's paths on the fixed axes, and the helicopter's as the
    radar sees it (on the boat's axes of each time), over the times ``t``: the motion of
    :func:`rotkin.boat.moment` with this ``held``."""
    r_B, theta = boat_motion(t, s.speed, s.turn_rate)
    tt = t[:, None]
    if held == "ground":  # the scene's own v and a (its a_B too), carried on over the ground
        r_A = s.r_AB + s.velocity * tt + 0.5 * s.acceleration * tt**2
        R = rotation_matrix([0.0, 0.0, 1.0], theta)
        r_rel = np.einsum("nji,nj->ni", R, r_A - r_B)  # R^T (r_A - r_B)
    else:
        r_A = helicopter_path(t, s.speed, s.turn_rate, s.r_AB, s.v_rel, s.a_rel)
        r_rel = s.r_AB + s.v_rel * tt + 0.5 * s.a_rel * tt**2
    return r_B, r_A, r_rel


def sketch_boat_axes(ax, r_AB=None) -> None:
    """Sketch the boat from above with its axes and its turn, not to scale.

    Draws x forward, y to port, z up (out of the page), the left turn about +z and the
    turn's centre along +y. The boat is drawn 2 units long; the axes frame is switched off.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
        A 2D Axes to draw on.
    r_AB : array_like of shape (3,), optional
        The helicopter's position from the boat (m, on the boat's axes at t = 0); if given,
        a dashed arrow shows its direction (its length is not to scale).

    Returns
    -------
    None

    Raises
    ------
    TypeError
        If ``ax`` is not a matplotlib Axes, or ``r_AB`` is not numbers.
    ValueError
        If ``r_AB`` is not a 3-vector or holds NaN or infinity.

    Examples
    --------
    >>> from matplotlib.figure import Figure
    >>> ax = Figure().subplots()
    >>> sketch_boat_axes(ax, r_AB=[420, -212, 236.2])
    >>> ax.get_aspect()
    1.0
    """
    _check_axes("sketch_boat_axes", ax)
    hull = np.array([[1.0, 0.0], [0.55, 0.3], [-1.0, 0.3], [-1.0, -0.3], [0.55, -0.3]])
    ax.fill(hull[:, 0], hull[:, 1], color="0.85", ec="0.3", lw=1.2, zorder=1)
    arrow = {"arrowstyle": "-|>", "color": "black", "lw": 1.6, "mutation_scale": 16}
    ax.annotate("", xy=(1.9, 0), xytext=(0, 0), arrowprops=arrow, zorder=3)
    ax.annotate("", xy=(0, 1.9), xytext=(0, 0), arrowprops=arrow, zorder=3)
    ax.text(1.95, 0.05, say("sketch.x"), fontsize=10, va="bottom")
    ax.text(0.08, 1.95, say("sketch.y"), fontsize=10, va="bottom")
    ax.plot([0], [0], "o", ms=11, mfc="white", mec="black", zorder=4)
    ax.plot([0], [0], ".", ms=5, color="black", zorder=5)
    ax.text(-0.15, -0.55, say("sketch.z"), fontsize=10, ha="right")
    turn = {**arrow, "color": "tab:red", "connectionstyle": "arc3,rad=0.45"}
    ax.annotate("", xy=(0.9, 1.2), xytext=(1.5, -0.2), arrowprops=turn, zorder=2)
    ax.text(1.55, 0.85, say("sketch.turn"), color="tab:red", fontsize=10)
    ax.plot([0], [2.6], "+", ms=10, color="0.4")
    ax.text(0.12, 2.6, say("sketch.centre"), fontsize=9, color="0.35", va="center")
    if r_AB is not None:
        r = numeric_array("sketch_boat_axes", "r_AB", r_AB, (3,)).reshape(3)
        direction = r[:2] / max(float(np.hypot(*r[:2])), 1e-12)
        end = 2.2 * direction
        ax.annotate(
            "",
            xy=tuple(end),
            xytext=(0, 0),
            arrowprops={**arrow, "color": _HELI_COLOR, "ls": "--", "lw": 1.3},
            zorder=2,
        )
        label = say("sketch.radar")
        ax.text(*(end - [0, 0.15]), label, fontsize=9, color=_HELI_COLOR, va="top", ha="center")
    ax.set_xlim(-2.4, 3.6)
    ax.set_ylim(-1.6, 3.0)
    ax.set_aspect("equal")
    ax.axis("off")


class TopView:
    """The boat's turning circle and both paths seen from above, with arrows at t = 0.

    Draws, in metres on the fixed axes (x the boat's heading at t = 0, y to port, z up out
    of the page): the turning circle and its centre (dashed), the boat's path and the
    helicopter's absolute path over ``-window <= t <= window`` (dots every second, heights
    not shown), the boat's x and y axes at t = 0, and at t = 0 the velocities and
    accelerations of the boat and the helicopter. The view's limits are fixed by the first
    scene (or given) and kept by :meth:`update`, so a changing scene is seen against a
    still map.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
        The Axes to draw on (equal aspect is set).
    scene : BoatScene
        The instant to draw, from :func:`rotkin.boat.boat_scene`.
    window : float, default 5
        Half the time span of the paths (s).
    v_scale, a_scale : float, default 4 and 25
        Velocities (m/s) are drawn as ``v_scale`` s of travel (m), accelerations (m/s^2)
        as ``a_scale`` (s^2) times themselves (m).
    terms : bool, default False
        Draw the helicopter's acceleration as its five terms tip to tail
        (:class:`TermArrows`) instead of one arrow.
    xlim, ylim : pair of float, optional
        Fixed limits (m); by default they hold both paths, the arrows and a near circle.
    legend : bool, default True
        Draw a legend at ``legend_loc`` (a fixed place redraws faster than "best").
    held : {"radar", "ground"}, default "radar"
        What the helicopter holds after t = 0 (:func:`rotkin.boat.helicopter_path`).

    Raises
    ------
    TypeError
        If ``ax`` is not an Axes or ``scene`` is not a BoatScene.
    ValueError
        If ``window``, ``v_scale`` or ``a_scale`` is not positive.

    Examples
    --------
    >>> from matplotlib.figure import Figure
    >>> from rotkin import boat
    >>> hovering = boat.boat_scene(12, 0.1, [100, 50, 80], [0, 0, 0], [0, 0, 0])
    >>> TopView(Figure().subplots(), hovering).circle.get_radius()  # v_B / omega (m)
    120.0
    """

    def __init__(
        self,
        ax,
        scene,
        *,
        window=5.0,
        v_scale=4.0,
        a_scale=25.0,
        terms=False,
        xlim=None,
        ylim=None,
        legend=True,
        legend_loc="best",
        held="radar",
    ):
        func = "TopView"
        self.ax = _check_axes(func, ax)
        _check_scene(func, scene)
        self.held = choice(func, "held", held, HELD)
        self.window = positive_number(func, "window", window)
        self.v_scale = positive_number(func, "v_scale", v_scale)
        self.a_scale = positive_number(func, "a_scale", a_scale)
        self.t = np.linspace(-self.window, self.window, 161)
        self.t_dots = np.arange(-np.floor(self.window), np.floor(self.window) + 1)

        self.circle = Circle((0, 0), 1.0, fill=False, ls="--", lw=1, color="0.55", zorder=1)
        ax.add_patch(self.circle)
        (self.centre,) = ax.plot([], [], "+", color="0.45", ms=9, zorder=1)
        (self.boat_line,) = ax.plot([], [], "-", color=_BOAT_COLOR, lw=2, zorder=2)
        (self.boat_dots,) = ax.plot([], [], ".", color=_BOAT_COLOR, ms=4, zorder=2)
        (self.heli_line,) = ax.plot([], [], "-", color=_HELI_COLOR, lw=2, zorder=2)
        (self.heli_dots,) = ax.plot([], [], ".", color=_HELI_COLOR, ms=4, zorder=2)
        (self.boat_now,) = ax.plot([0], [0], marker=">", color=_BOAT_COLOR, ms=9, zorder=6)
        (self.heli_now,) = ax.plot([], [], "o", color=_HELI_COLOR, ms=8, zorder=6)

        self.v_B_arrow = _arrow(ax, _V_COLOR, lw=2.2)
        self.v_arrow = _arrow(ax, _V_COLOR, lw=2.2)
        self.a_B_arrow = _arrow(ax, TERM_COLORS["origin"], lw=2.2)
        self.terms = None
        self.a_arrow = None
        if terms:
            self.terms = TermArrows(ax, scene, scale=self.a_scale, fit=False)
        else:
            self.a_arrow = _arrow(ax, TERM_COLORS["total"], lw=2.2)

        self._draw_boat_axes(scene)
        self.update(scene)
        if xlim is None or ylim is None:
            auto_x, auto_y = self._limits()
        ax.set_xlim(auto_x if xlim is None else xlim)
        ax.set_ylim(auto_y if ylim is None else ylim)
        ax.set_aspect("equal", adjustable="box")
        ax.set_xlabel(say("topview.x"))
        ax.set_ylabel(say("topview.y"))
        ax.grid(True, lw=0.4, alpha=0.5)
        if legend:
            ax.legend(handles=self.handles(), loc=legend_loc, fontsize=8, framealpha=0.9)

    def _draw_boat_axes(self, scene) -> None:
        length = 0.2 * max(float(np.hypot(*scene.r_AB[:2])), 100.0)
        for end, text in (((length, 0), "x"), ((0, length), "y")):
            self.ax.annotate(
                "",
                xy=end,
                xytext=(0, 0),
                arrowprops={"arrowstyle": "-|>", "color": "black", "lw": 1.2},
                zorder=5,
            )
            self.ax.annotate(
                text, end, textcoords="offset points", xytext=(4, 4), fontsize=9, zorder=5
            )
        self.ax.annotate(
            "z ⊙", (0, 0), textcoords="offset points", xytext=(-22, -14), fontsize=9, zorder=5
        )

    def handles(self) -> list[Line2D]:
        """Legend handles for what the view draws."""
        a, v = f"× {self.a_scale:g} s²", self.v_scale
        handles = [
            Line2D([], [], color=_BOAT_COLOR, marker=">", lw=2, label=say("topview.boat")),
            Line2D([], [], color=_HELI_COLOR, marker="o", lw=2, label=say("topview.helicopter")),
            Line2D([], [], color="0.55", ls="--", label=say("topview.circle")),
            Line2D([], [], color=_V_COLOR, lw=2.2, label=say("topview.velocities", v_scale=v)),
            Line2D([], [], color=TERM_COLORS["origin"], lw=2.2, label=say("topview.a_B", a=a)),
        ]
        if self.terms is None:
            label = say("topview.a", a=a)
            handles.append(Line2D([], [], color=TERM_COLORS["total"], lw=2.2, label=label))
        else:
            label = say("topview.terms", a=a)
            handles.append(Line2D([], [], color=TERM_COLORS["total"], lw=1.8, ls="--", label=label))
        return handles

    def artists(self) -> list:
        """The artists :meth:`update` moves (for blitting: draw them over a still background).

        Everything else (axes, boat axes, legend) stays as it is.
        """
        moving = [
            self.circle,
            self.centre,
            self.boat_line,
            self.boat_dots,
            self.heli_line,
            self.heli_dots,
            self.v_B_arrow,
            self.a_B_arrow,
            self.v_arrow,
        ]
        moving += self.terms.artists() if self.terms is not None else [self.a_arrow]
        return [*moving, self.boat_now, self.heli_now]

    def update(self, scene) -> None:
        """Redraw for another scene, moving the existing artists (the view stays put)."""
        _check_scene("TopView.update", scene)
        s = scene
        if s.turn_rate != 0.0:
            radius = s.speed / s.turn_rate
            self.circle.set_center((0.0, radius))
            self.circle.set_radius(abs(radius))
            self.circle.set_visible(True)
            self.centre.set_data([0.0], [radius])
        else:  # a straight course has no circle
            self.circle.set_visible(False)
            self.centre.set_data([], [])
        r_B, r_A, _ = _paths(self.t, s, self.held)
        dots_B, dots_A, _ = _paths(self.t_dots, s, self.held)
        self.boat_line.set_data(r_B[:, 0], r_B[:, 1])
        self.boat_dots.set_data(dots_B[:, 0], dots_B[:, 1])
        self.heli_line.set_data(r_A[:, 0], r_A[:, 1])
        self.heli_dots.set_data(dots_A[:, 0], dots_A[:, 1])
        here = s.r_AB[:2]
        self.heli_now.set_data([here[0]], [here[1]])
        tiny = 1e-6
        zero = np.zeros(2)
        _place(self.v_B_arrow, zero, self.v_scale * s.v_B[:2], tiny)
        _place(self.a_B_arrow, zero, self.a_scale * s.a_B[:2], tiny)
        _place(self.v_arrow, here, here + self.v_scale * s.velocity[:2], tiny)
        if self.terms is not None:
            self.terms.update(s, origin=here)
        else:
            _place(self.a_arrow, here, here + self.a_scale * s.acceleration[:2], tiny)

    def _limits(self):
        """Limits that hold both paths, the arrows at t = 0, and the turning circle if near."""
        pts = [self.boat_line.get_xydata(), self.heli_line.get_xydata()]
        for arrow in (self.v_B_arrow, self.a_B_arrow, self.v_arrow, self.a_arrow):
            if arrow is not None:
                pts.append(np.array(arrow.ends))
        if self.terms is not None:
            pts += [np.array(a.ends) for a in self.terms.arrows.values()]
        if self.circle.get_visible() and self.circle.get_radius() < 2000:
            cx, cy = self.circle.get_center()
            r = self.circle.get_radius()
            pts.append(np.array([[cx - r, cy - r], [cx + r, cy + r]]))
        pts = np.vstack(pts)
        lo, hi = pts.min(axis=0), pts.max(axis=0)
        pad = 0.08 * (hi - lo).max()
        return (lo[0] - pad, hi[0] + pad), (lo[1] - pad, hi[1] + pad)


# ------------------------------------------------------------- two frames, one motion

# TwoViews' words (rotkin.text's catalog): {a} is "× 25 s²", {t} the time (s)
# fmt: off
register({
    "twoviews.ground_x": {"en": "x (m), fixed", "ja": "x (m)（静止座標系）"},
    "twoviews.ground_y": {"en": "y (m), fixed", "ja": "y (m)（静止座標系）"},
    "twoviews.radar_x": {"en": "x (m): the boat's heading", "ja": "x (m)：船首方向"},
    "twoviews.radar_y": {"en": "y (m): to port", "ja": "y (m)：左舷方向"},
    "twoviews.boat": {"en": "boat B", "ja": "船 B"},
    "twoviews.helicopter": {"en": "helicopter A", "ja": "ヘリコプター A"},
    "twoviews.velocities": {"en": "velocities × {v_scale:g} s", "ja": "速度 × {v_scale:g} s"},
    "twoviews.a_B": {"en": "boat's $a_B$ {a}", "ja": "船の $a_B$ {a}"},
    "twoviews.a": {"en": "ground: $a$ {a}", "ja": "地上：$a$ {a}"},
    "twoviews.a_rel": {"en": "radar: $a_{{rel}}$ {a}", "ja": "レーダ：$a_{{rel}}$ {a}"},
    "twoviews.ground_now": {"en": "t = {t:+.1f} s: |a| = {size:.1f} m/s²",
                            "ja": "t = {t:+.1f} s: |a| = {size:.1f} m/s²"},
    "twoviews.radar_now": {"en": "t = {t:+.1f} s: |a_rel| = {size:.1f} m/s²",
                           "ja": "t = {t:+.1f} s: |a_rel| = {size:.1f} m/s²"},
})
# fmt: on


class TwoViews:
    """The same motion seen in two frames, side by side: the ground's and the radar's.

    On ``ax_ground`` (fixed axes, from above): the boat's and the helicopter's paths over
    ``-window <= t <= window`` (thin), where both are at time ``time``, the boat's turning
    axes there, and the velocity and acceleration of each, in the ground's components. On
    ``ax_radar`` (the boat's axes at that time, the boat at the origin heading along +x): the
    helicopter's path as the radar sees it, where it is, and its v_rel and a_rel. The same
    helicopter, two frames, two different accelerations. Both views' limits are fixed from
    the whole window (or given), so that a moving time is seen against still maps.

    Parameters
    ----------
    ax_ground, ax_radar : matplotlib.axes.Axes
        The two Axes (equal aspect is set on both).
    scene : BoatScene
        The instant t = 0, from :func:`rotkin.boat.boat_scene`.
    time : float, default 0
        The time drawn (s).
    window : float, default 10
        Half the time span of the paths (s).
    v_scale, a_scale : float, default 4 and 25
        Velocities (m/s) are drawn as ``v_scale`` s of travel (m), accelerations (m/s^2)
        as ``a_scale`` (s^2) times themselves (m).
    ground_lim, radar_lim : pair of pairs of float, optional
        Fixed ``(xlim, ylim)`` of each view (m); by default they hold the paths and arrows
        of the whole window for ``scene``.
    held : {"radar", "ground"}, default "radar"
        What the helicopter holds after t = 0 (:func:`rotkin.boat.moment`): the radar's
        a_rel, or its acceleration over the ground (then the radar's a_rel changes).
    fontsize : float, default 9
        The size (points) of the two read-outs in the views' corners.

    Raises
    ------
    TypeError
        If an Axes or the scene is of the wrong type.
    ValueError
        If ``window``, ``v_scale`` or ``a_scale`` is not positive.

    Examples
    --------
    >>> import matplotlib; matplotlib.use("Agg")
    >>> import matplotlib.pyplot as plt
    >>> import numpy as np
    >>> from rotkin.boat import boat_scene
    >>> fig, (ax_g, ax_r) = plt.subplots(1, 2)
    >>> s = boat_scene(15, np.radians(5), [420, -212, 236.2], [-53.5, -6.6, 2], [0.4, 13, -0.2])
    >>> views = TwoViews(ax_g, ax_r, s)
    >>> views.update(time=2.0)
    >>> [round(float(x), 1) for x in views.now["a_A"][:2]]  # the ground's a at t = 2 s
    [-6.4, 5.6]
    >>> plt.close(fig)
    """

    def __init__(
        self,
        ax_ground,
        ax_radar,
        scene,
        *,
        time=0.0,
        window=10.0,
        v_scale=4.0,
        a_scale=25.0,
        ground_lim=None,
        radar_lim=None,
        held="radar",
        fontsize=9,
    ):
        func = "TwoViews"
        what = "a matplotlib Axes (from plt.subplots)"
        self.ax_ground = instance_of(func, "ax_ground", ax_ground, Axes, what)
        self.ax_radar = instance_of(func, "ax_radar", ax_radar, Axes, what)
        _check_scene(func, scene)
        self.window = positive_number(func, "window", window)
        self.v_scale = positive_number(func, "v_scale", v_scale)
        self.a_scale = positive_number(func, "a_scale", a_scale)
        self.held = choice(func, "held", held, HELD)
        fontsize = positive_number(func, "fontsize", fontsize)
        self.t = np.linspace(-self.window, self.window, 121)
        self.time = float(numeric_array(func, "time", time, ()))

        g, r = ax_ground, ax_radar
        (self.boat_path,) = g.plot([], [], "-", color=_BOAT_COLOR, lw=1.2, zorder=2)
        (self.heli_path,) = g.plot([], [], "-", color=_HELI_COLOR, lw=1.2, zorder=2)
        (self.boat_now,) = g.plot([], [], "s", color=_BOAT_COLOR, ms=6, zorder=6)
        (self.heli_now,) = g.plot([], [], "o", color=_HELI_COLOR, ms=7, zorder=6)
        self.boat_x = _arrow(g, "black", lw=1.2, zorder=5)
        self.boat_y = _arrow(g, "black", lw=1.2, zorder=5)
        self.v_B_arrow = _arrow(g, _V_COLOR, lw=2.0)
        self.a_B_arrow = _arrow(g, TERM_COLORS["origin"], lw=2.0)
        self.v_arrow = _arrow(g, _V_COLOR, lw=2.0)
        self.a_arrow = _arrow(g, TERM_COLORS["total"], lw=2.0)
        (self.rel_path,) = r.plot([], [], "-", color=_HELI_COLOR, lw=1.2, zorder=2)
        (self.rel_now,) = r.plot([], [], "o", color=_HELI_COLOR, ms=7, zorder=6)
        r.plot([0], [0], "s", color=_BOAT_COLOR, ms=6, zorder=6)  # the boat stays put
        length = 0.2 * max(float(np.hypot(*scene.r_AB[:2])), 100.0)
        for end in ((length, 0.0), (0.0, length)):
            _place(_arrow(r, "black", lw=1.2, zorder=5), (0.0, 0.0), end, 0.0)
        self.v_rel_arrow = _arrow(r, _V_COLOR, lw=2.0)
        self.a_rel_arrow = _arrow(r, TERM_COLORS["relative"], lw=2.0)
        box = {"boxstyle": "round", "fc": "white", "ec": "0.7", "alpha": 0.9}
        self.ground_text, self.radar_text = (
            ax.text(
                0.03,
                0.96,
                "",
                transform=ax.transAxes,
                va="top",
                fontsize=fontsize,
                bbox=box,
                zorder=7,
            )
            for ax in (g, r)
        )

        self.update(scene, time=self.time)
        for ax, lim, limits in ((g, ground_lim, self._ground_limits), (r, radar_lim, None)):
            if lim is None:
                lim = limits() if limits is not None else self._radar_limits()
            ax.set_xlim(lim[0])
            ax.set_ylim(lim[1])
            ax.set_aspect("equal", adjustable="box")
            ax.grid(True, lw=0.4, alpha=0.5)
        g.set(xlabel=say("twoviews.ground_x"), ylabel=say("twoviews.ground_y"))
        r.set(xlabel=say("twoviews.radar_x"), ylabel=say("twoviews.radar_y"))

    def handles(self) -> list[Line2D]:
        """Legend handles for what the two views draw."""
        a = f"× {self.a_scale:g} s²"
        return [
            Line2D([], [], color=_BOAT_COLOR, marker="s", lw=1.2, label=say("twoviews.boat")),
            Line2D([], [], color=_HELI_COLOR, marker="o", lw=1.2, label=say("twoviews.helicopter")),
            Line2D(
                [], [], color=_V_COLOR, lw=2, label=say("twoviews.velocities", v_scale=self.v_scale)
            ),
            Line2D([], [], color=TERM_COLORS["origin"], lw=2, label=say("twoviews.a_B", a=a)),
            Line2D([], [], color=TERM_COLORS["total"], lw=2, label=say("twoviews.a", a=a)),
            Line2D([], [], color=TERM_COLORS["relative"], lw=2, label=say("twoviews.a_rel", a=a)),
        ]

    def artists(self) -> list:
        """The artists :meth:`update` moves (for blitting over a still background)."""
        return [
            self.ground_text,
            self.radar_text,
            self.boat_path,
            self.heli_path,
            self.rel_path,
            self.boat_x,
            self.boat_y,
            self.v_B_arrow,
            self.a_B_arrow,
            self.v_arrow,
            self.a_arrow,
            self.v_rel_arrow,
            self.a_rel_arrow,
            self.boat_now,
            self.heli_now,
            self.rel_now,
        ]

    def update(self, scene=None, *, time=None) -> None:
        """Redraw for another scene and/or time (s), moving the existing artists."""
        if scene is not None:
            s = _check_scene("TwoViews.update", scene)
            r_B, r_A, r_rel = _paths(self.t, s, self.held)
            self.boat_path.set_data(r_B[:, 0], r_B[:, 1])
            self.heli_path.set_data(r_A[:, 0], r_A[:, 1])
            self.rel_path.set_data(r_rel[:, 0], r_rel[:, 1])
            self.scene = s
        if time is not None:
            self.time = float(numeric_array("TwoViews.update", "time", time, ()))
        m = self.now = moment(self.scene, self.time, held=self.held)
        tiny = 1e-6
        b, a = m["r_B"][:2], m["r_A"][:2]
        self.boat_now.set_data([b[0]], [b[1]])
        self.heli_now.set_data([a[0]], [a[1]])
        axis = 0.2 * max(float(np.hypot(*self.scene.r_AB[:2])), 100.0)
        _place(self.boat_x, b, b + axis * m["R"][:2, 0], tiny)
        _place(self.boat_y, b, b + axis * m["R"][:2, 1], tiny)
        _place(self.v_B_arrow, b, b + self.v_scale * m["v_B"][:2], tiny)
        _place(self.a_B_arrow, b, b + self.a_scale * m["a_B"][:2], tiny)
        _place(self.v_arrow, a, a + self.v_scale * m["v_A"][:2], tiny)
        _place(self.a_arrow, a, a + self.a_scale * m["a_A"][:2], tiny)
        radar = m["radar"]
        here = radar.r_AB[:2]
        self.rel_now.set_data([here[0]], [here[1]])
        _place(self.v_rel_arrow, here, here + self.v_scale * radar.v_rel[:2], tiny)
        _place(self.a_rel_arrow, here, here + self.a_scale * radar.a_rel[:2], tiny)
        t, size_a, size_a_rel = self.time, np.linalg.norm(m["a_A"]), np.linalg.norm(radar.a_rel)
        self.ground_text.set_text(say("twoviews.ground_now", t=t, size=size_a))
        self.radar_text.set_text(say("twoviews.radar_now", t=t, size=size_a_rel))

    def _extent(self, points) -> tuple:
        pts = np.vstack(points)
        lo, hi = pts.min(axis=0), pts.max(axis=0)
        pad = 0.06 * float((hi - lo).max())
        return (lo[0] - pad, hi[0] + pad), (lo[1] - pad, hi[1] + pad)

    def _sweep(self, keys) -> list:
        """Where the moving arrows reach over the window (heads and tails), for the limits."""
        points = []
        for t in np.linspace(-self.window, self.window, 9):
            m = moment(self.scene, t, held=self.held)
            for start, vector, scale in keys(m):
                points.append([start[:2], start[:2] + scale * vector[:2]])
        return points

    def _ground_limits(self):
        def keys(m):
            return [
                (m["r_B"], m["v_B"], self.v_scale),
                (m["r_B"], m["a_B"], self.a_scale),
                (m["r_A"], m["v_A"], self.v_scale),
                (m["r_A"], m["a_A"], self.a_scale),
            ]

        paths = [self.boat_path.get_xydata(), self.heli_path.get_xydata()]
        return self._extent(paths + self._sweep(keys))

    def _radar_limits(self):
        def keys(m):
            radar = m["radar"]
            return [
                (radar.r_AB, radar.v_rel, self.v_scale),
                (radar.r_AB, radar.a_rel, self.a_scale),
            ]

        return self._extent([self.rel_path.get_xydata(), np.zeros((1, 2)), *self._sweep(keys)])
