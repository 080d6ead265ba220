"""The interactive explorer of the boat-and-helicopter example (notebook 05, classroom use).

Four sliders (the boat's turn rate, the boat's speed, a factor on the radar's relative
velocity v_rel, and the time t) redraw the same motion in two frames side by side
(:class:`rotkin.topview.TwoViews`: the ground's map and what the radar sees on the boat's
turning axes, each with its v and a) and a bar chart of the five acceleration terms'
magnitudes at that time, so that a class sees the Coriolis term 2 omega x v_rel grow with
v_rel and with the turn rate, the boat's speed move only a_B = v_B omega, and the two
frames disagree about the helicopter's acceleration at every t.

The boat's acceleration is the exact a_B = v_B omega (not the note's rounded 1.309), and the
radar's position and acceleration data stay those of the note.

How it is built, for whoever drives it (a browser test, a benchmark):

* ``Explorer().widget`` is an ``ipywidgets.VBox`` with the DOM class ``rotkin-explorer``
  holding four ``FloatSlider`` (classes ``rotkin-explorer-turn-rate``,
  ``rotkin-explorer-speed``, ``rotkin-explorer-v-rel``, ``rotkin-explorer-time``), an
  ``HTML`` read-out (class
  ``rotkin-explorer-readout``: the current values and |2 omega x v_rel|) and an ``Image``
  widget (class ``rotkin-explorer-figure``; in JupyterLab an ``<img class="widget-image">``)
  whose PNG is replaced at every change: the ``<img>`` gets a new ``src`` (a ``blob:`` URL)
  each time the figure is redrawn.
* The figure is a matplotlib ``Figure`` outside pyplot, drawn with Agg; a change moves the
  existing artists and renders one PNG (no new figure), a few tens of milliseconds.
* Displaying an ``Explorer`` gives one output holding the live widget, what a viewer without
  widgets (a stored notebook, the RISE slideshow) shows instead: the animation it was given
  (a GIF) or else a PNG of the current frame, and a fixed text.
* :meth:`Explorer.update` sets any of the four values from code and redraws once.
* Its words are in the language of :func:`rotkin.use_language` when made (rotkin.labels).
"""

from __future__ import annotations

import base64
import io
import math

import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure
from PIL import Image as PILImage

from ._inputs import describe, direction, known_keywords, number_in_range, real_number, refuse
from .boat import boat_scene
from .figures import TurningFrame
from .labels import say
from .termcharts import TermMagnitudes
from .topview import TwoViews

try:
    import ipywidgets as widgets
except ImportError as err:  # pragma: no cover - ipywidgets is pinned in environment.txt
    raise ImportError(
        "rotkin.explorer needs ipywidgets: install the pinned environment with "
        "`python -m pip install -r environment.txt` (or `pip install ipywidgets==8.1.9`)"
    ) from err

__all__ = [
    "Explorer",
    "NOTE_R_AB",
    "NOTE_V_REL",
    "NOTE_A_REL",
    "SLIDERS",
    "FrameExplorer",
    "FRAME_SLIDERS",
    "axis_angles",
    "axis_from_angles",
]

#: the radar's data in the note's worked example, on the boat's axes (m, m/s, m/s^2)
NOTE_R_AB = (420.0, -212.0, 236.2)
NOTE_V_REL = (-53.5, -6.6, 2.0)
NOTE_A_REL = (0.4, 13.0, -0.2)

#: the sliders: name -> (label, minimum, maximum, step, the note's value, DOM class)
SLIDERS = {
    "turn_rate_deg": ("turn rate ω (°/s)", -10.0, 10.0, 0.5, 5.0, "rotkin-explorer-turn-rate"),
    "speed": ("boat speed v_B (m/s)", 0.0, 30.0, 0.5, 15.0, "rotkin-explorer-speed"),
    "v_rel_scale": ("v_rel × (radar's)", 0.0, 2.0, 0.05, 1.0, "rotkin-explorer-v-rel"),
    "time": ("time t (s)", -10.0, 10.0, 0.5, 0.0, "rotkin-explorer-time"),
}


class _SliderFigure:
    """What both explorers share: sliders whose every change redraws a figure outside pyplot
    by blitting (the still parts drawn once into a background, the moving artists over a
    copy of it), shown in an ``Image`` widget, with what a viewer without widgets shows in
    its place (the animation it was given, else a PNG of the frame) and a fixed text.

    A subclass sets ``_name`` (for messages) and ``_specs`` (slider name -> (label,
    minimum, maximum, ...)), builds ``figure``, ``_moving``, ``sliders``, ``readout`` and
    ``image`` (with :meth:`_slider` and :meth:`_assemble`) and defines ``_redraw``.
    """

    _name = ""
    _specs: dict = {}

    def _start(self, animation) -> None:
        if animation is not None and not hasattr(animation, "_repr_mimebundle_"):
            raise refuse(
                self._name,
                "animation",
                f"must be an AnimatedImage or None; got {describe(animation)}",
                TypeError,
            )
        self._animation = animation
        self._hold = False
        self._background = None
        self.sliders = {}

    @classmethod
    def _value(cls, func: str, name: str, value) -> float:
        label, lo, hi, *_ = cls._specs[name]
        return number_in_range(func, name, value, lo, hi, label)

    def _slider(self, name, step, css, description, *, readout_format, label_width, width):
        _, lo, hi, *_ = self._specs[name]
        slider = widgets.FloatSlider(
            value=self._values[name],
            min=lo,
            max=hi,
            step=step,
            description=description,
            continuous_update=True,
            readout_format=readout_format,
            style={"description_width": label_width},
            layout=widgets.Layout(width=width),
        )
        slider.add_class(css)
        slider.observe(self._on_slider, names="value")
        self.sliders[name] = slider

    def _assemble(self, css: str) -> None:
        """The read-out and the figure below the sliders, in one box of DOM class ``css``."""
        self.readout = widgets.HTML()
        self.readout.add_class(f"{css}-readout")
        self.image = widgets.Image(format="png")
        self.image.add_class(f"{css}-figure")
        self.widget = widgets.VBox([*self.sliders.values(), self.readout, self.image])
        self.widget.add_class(css)
        for artist in self._moving:
            artist.set_animated(True)
        self._redraw()

    def _on_slider(self, change) -> None:
        owner = change["owner"]
        name = next(n for n, s in self.sliders.items() if s is owner)
        self._values[name] = float(change["new"])
        if not self._hold:
            self._redraw()

    def update(self, **values) -> None:
        """Set any of the sliders' values by name (the sliders move too) and redraw once.

        Raises
        ------
        TypeError
            If a name is not one of the sliders', or a value is not a real number.
        ValueError
            If a value is outside its slider's range (nothing changes then).
        """
        func = f"{self._name}.update"
        known_keywords(func, values, self._specs)
        checked = {name: self._value(func, name, value) for name, value in values.items()}
        self._hold = True
        try:
            for name, value in checked.items():
                self._values[name] = value
                self.sliders[name].value = value
        finally:
            self._hold = False
        self._redraw()

    def _blit_png(self) -> bytes:
        canvas = self.figure.canvas
        if self._background is None:
            canvas.draw()  # everything except the moving (animated) artists
            self._background = canvas.copy_from_bbox(self.figure.bbox)
        else:
            canvas.restore_region(self._background)
        renderer = canvas.get_renderer()
        for artist in self._moving:
            artist.draw(renderer)
        width, height = canvas.get_width_height()
        frame = PILImage.frombuffer("RGBA", (width, height), canvas.buffer_rgba(), "raw")
        buffer = io.BytesIO()
        # light compression: the image goes to the browser at every slider move
        frame.save(buffer, format="png", compress_level=1)
        self._png = buffer.getvalue()
        self.image.value = self._png  # sent to the browser as raw bytes, not base64 text
        return self._png

    def frame_png(self) -> bytes:
        """The figure as it is now, as PNG bytes (the same bytes for the same values)."""
        return self._png

    def film(self, name: str, values, *, fps: float = 2.0):
        """Film the figure as the slider ``name`` runs through ``values``, and show that
        animation in the explorer's place where there are no widgets (a stored notebook, the
        RISE slideshow): the explorer's own view, not another cell's. The slider goes back
        to its value afterwards.

        Returns
        -------
        rotkin.animation.AnimatedImage
            The frames, one per value (at least two).

        Raises
        ------
        TypeError
            If ``name`` is not one of the sliders'.
        ValueError
            If a value is outside the slider's range.
        """
        from .animation import animate

        func = f"{self._name}.film"
        known_keywords(func, {name: None}, self._specs)
        frames = [self._value(func, name, value) for value in values]
        start = self._values[name]
        movie = animate(
            self.figure,
            lambda value: self.update(**{name: value}),
            frames,
            fps=fps,
            moving=self._moving,
            close=False,
        )
        self._background = None
        self.update(**{name: start})
        self._animation = movie
        return movie

    def close(self) -> None:
        """Close the widgets (the figure is not managed by pyplot and needs no closing)."""
        self.widget.close()
        for child in (*self.sliders.values(), self.readout, self.image):
            child.close()

    def _repr_mimebundle_(self, include=None, exclude=None):
        data = self.widget._repr_mimebundle_()
        data["text/plain"] = self._text
        if self._animation is not None:
            data["image/gif"] = self._animation._repr_mimebundle_()["image/gif"]
        else:
            data["image/png"] = base64.b64encode(self._png).decode("ascii")
        return data


class Explorer(_SliderFigure):
    """Sliders for the boat's turn rate and speed, the radar's v_rel and the time, and the figure.

    The figure (8.6 x 4.6 inches: 946 x 506 pixels at 110 dpi, so that its smallest text is
    9 points = 13.75 pixels and stays readable when projected) shows, at time t, the ground's
    view and the radar's side by side (:class:`rotkin.topview.TwoViews`) and the five terms'
    magnitudes then (:class:`rotkin.termcharts.TermMagnitudes`), for the note's radar data at
    t = 0 carried on (a_rel held, or with ``held="ground"`` the ground's a held) with the
    exact a_B = v_B omega.

    Parameters
    ----------
    turn_rate_deg : float, default 5
        The boat's turn rate (degrees/s, positive turns left), -10 to 10.
    speed : float, default 15
        The boat's speed v_B (m/s), 0 to 30.
    v_rel_scale : float, default 1
        The radar's v_rel is multiplied by it (1 is the note's data), 0 to 2.
    time : float, default 0
        The time t (s) drawn, -10 to 10 (the radar's data are those of t = 0).
    animation : AnimatedImage, optional
        What a viewer without widgets shows in the explorer's place (a stored notebook, the
        RISE slideshow), e.g. the same two views as t runs; without it, a PNG of the frame.
    dpi : float, default 110
        The figure's resolution, 20 to 300.
    held : {"radar", "ground"}, default "radar"
        What the helicopter holds as t moves (:func:`rotkin.boat.moment`): the radar's
        a_rel, or its acceleration over the ground, along a simple path (then the radar's
        a_rel changes with t).

    Attributes
    ----------
    scene : BoatScene
        The slider values' data at t = 0 (:class:`rotkin.boat.BoatScene`).
    now : dict
        The motion at the slider's time, :func:`rotkin.topview.moment` of ``scene``.
    widget : ipywidgets.VBox
        The sliders, the read-out and the figure, to display.
    sliders : dict
        The four ``FloatSlider``, by the names above.

    Raises
    ------
    TypeError
        If a value is not a real number.
    ValueError
        If a value is outside its slider's range, or NaN.

    Examples
    --------
    >>> ex = Explorer()
    >>> round(float(ex.scene.terms["coriolis"][1]), 4)
    -9.3375
    >>> ex.update(v_rel_scale=2.0)
    >>> round(float(ex.scene.terms["coriolis"][1]), 4)  # twice v_rel, twice the Coriolis term
    -18.675
    >>> ex.frame_png()[:4]
    b'\\x89PNG'
    >>> ex.close()
    """

    _name = "Explorer"
    _specs = SLIDERS

    def __init__(
        self,
        *,
        turn_rate_deg=5.0,
        speed=15.0,
        v_rel_scale=1.0,
        time=0.0,
        animation=None,
        dpi=110,
        held="radar",
    ):
        values = {
            "turn_rate_deg": turn_rate_deg,
            "speed": speed,
            "v_rel_scale": v_rel_scale,
            "time": time,
        }
        self._values = {name: self._value("Explorer", name, v) for name, v in values.items()}
        dpi = number_in_range("Explorer", "dpi", dpi, 20, 300)
        self._start(animation)
        self.scene = self._scene()

        self.figure = Figure(figsize=(8.6, 4.6), dpi=dpi)
        FigureCanvasAgg(self.figure)
        ax_ground, ax_radar, self._ax_bars = self.figure.subplots(
            1, 3, width_ratios=[1.3, 1.3, 0.75]
        )
        # fixed maps: the note's motion over the whole time slider, with room for the others
        self.view = TwoViews(
            ax_ground,
            ax_radar,
            self.scene,
            time=self._values["time"],
            v_scale=2.0,
            ground_lim=((-450, 1250), (-850, 550)),
            radar_lim=((-350, 1150), (-400, 1000)),
            held=held,
        )
        self.now = self.view.now
        ax_ground.set_title(say("explorer.ground"), fontsize=11)
        ax_radar.set_title(say("explorer.radar"), fontsize=11)
        self.bars = TermMagnitudes(self._ax_bars, self.now["radar"], xmax=20.0)
        for text in self.bars.texts.values():  # the numbers a class reads off
            text.set_fontsize(10.5)
        self._ax_bars.set_title(say("explorer.terms"), fontsize=11)
        self.figure.suptitle(say("explorer.title"), fontsize=12)
        self._text = say("explorer.text")  # what a viewer without widgets reads
        # the legend sits below the axes, where no moving artist ever draws over it
        self.figure.legend(
            handles=self.view.handles(),
            loc="lower center",
            bbox_to_anchor=(0.5, 0.015),
            ncols=3,
            fontsize=9.5,
            frameon=False,
        )
        # fixed margins (what tight_layout finds, without its cost at every start)
        self.figure.subplots_adjust(left=0.08, right=0.975, bottom=0.22, top=0.87, wspace=0.5)
        # Blitting: the axes, ticks and legend are drawn once into a background; a change
        # redraws only the artists that move, over a copy of it.
        self._moving = [
            *sorted(self.view.artists(), key=lambda a: a.get_zorder()),
            *self.bars.artists(),
        ]
        for name, (_, _, _, step, _, css) in SLIDERS.items():
            self._slider(
                name,
                step,
                css,
                say(f"explorer.{name}"),
                readout_format=".2f" if step < 0.1 else ".1f",
                label_width="11em",
                width="32em",
            )
        self._assemble("rotkin-explorer")

    # ------------------------------------------------------------------ state

    def _scene(self):
        v = self._values
        return boat_scene(
            v["speed"],
            math.radians(v["turn_rate_deg"]),
            NOTE_R_AB,
            v["v_rel_scale"] * np.asarray(NOTE_V_REL),
            NOTE_A_REL,
        )

    # ------------------------------------------------------------------ drawing

    def _redraw(self) -> None:
        self.scene = self._scene()
        limits = self._ax_bars.get_xlim()
        self.view.update(self.scene, time=self._values["time"])
        self.now = self.view.now
        self.bars.update(self.now["radar"])  # the five terms at time t
        if self._ax_bars.get_xlim() != limits:  # the bars' scale grew: a new background
            self._background = None
        self._blit_png()
        self.readout.value = self._readout()

    def _readout(self) -> str:
        v, radar = self._values, self.now["radar"]
        coriolis = float(np.linalg.norm(radar.terms["coriolis"]))
        return say(
            "explorer.readout",
            omega=v["turn_rate_deg"],
            v_B=v["speed"],
            t=v["time"],
            v_rel=np.linalg.norm(radar.v_rel),
            coriolis=coriolis,
            a_B=radar.a_B[1],
            a=np.linalg.norm(self.now["a_A"]),
            a_rel=np.linalg.norm(radar.a_rel),
        )


# ------------------------------------------------------------ notebook 01


#: the turned frame's sliders: name -> (label, minimum, maximum, step, DOM class)
FRAME_SLIDERS = {
    "azimuth_deg": ("ê: azimuth (°)", -180.0, 180.0, 1.0, "rotkin-frame-explorer-azimuth"),
    "elevation_deg": ("ê: elevation (°)", -90.0, 90.0, 1.0, "rotkin-frame-explorer-elevation"),
    "phi_deg": ("angle φ (°)", 0.0, 360.0, 5.0, "rotkin-frame-explorer-phi"),
}

# each label above is shown through rotkin.labels_frames ("frame_explorer.<name>"), as are
# the title, the read-out and the still text, in the language in use when it is made


def axis_angles(axis) -> tuple[float, float]:
    """The azimuth and elevation of the direction ``axis`` (a nonzero 3-vector, fixed
    frame), in degrees.

    The azimuth is measured in the x-y plane from x toward y (-180° to 180°), the elevation
    from the x-y plane toward z (-90° to 90°): ê = (cos el cos az, cos el sin az, sin el).

    >>> [round(a, 4) for a in axis_angles([1, 2, 2])]
    [63.4349, 41.8103]
    """
    e = direction("axis_angles", "axis", axis)
    return math.degrees(math.atan2(e[1], e[0])), math.degrees(math.asin(np.clip(e[2], -1, 1)))


def axis_from_angles(azimuth_deg, elevation_deg) -> np.ndarray:
    """The unit vector ê with this azimuth and elevation (degrees; see :func:`axis_angles`).

    >>> np.round(axis_from_angles(90, 0), 12) + 0.0
    array([0., 1., 0.])
    """
    az = math.radians(real_number("axis_from_angles", "azimuth_deg", azimuth_deg))
    el = math.radians(real_number("axis_from_angles", "elevation_deg", elevation_deg))
    return np.array([math.cos(el) * math.cos(az), math.cos(el) * math.sin(az), math.sin(el)])


class FrameExplorer(_SliderFigure):
    """Sliders for the rotation axis ê (azimuth, elevation) and the angle φ, redrawing the
    frame turned by R(ê, φ) (notebook 01, classroom use).

    The figure is a :class:`rotkin.figures.TurningFrame` on a matplotlib ``Figure`` outside
    pyplot; a change moves its artists over a background drawn once (blitting) and renders
    one PNG. For whoever drives it (a browser test, a benchmark): :attr:`widget` has the DOM
    class ``rotkin-frame-explorer`` and holds three ``FloatSlider`` (classes in
    :data:`FRAME_SLIDERS`), an ``HTML`` read-out (``rotkin-frame-explorer-readout``: ê, φ
    and the turned i in numbers) and an ``Image`` widget (``rotkin-frame-explorer-figure``)
    whose PNG is replaced at every change.

    Displayed, it gives the live widget, a fixed text, and for a viewer without widgets (a
    stored notebook, the RISE slideshow, which does not load ipywidgets) ``animation`` if
    given, else a PNG of the starting frame.

    Parameters
    ----------
    axis : array_like of shape (3,), default (1, 2, 2)
        The starting direction of ê (fixed frame, any nonzero length); its azimuth and
        elevation (:func:`axis_angles`) start the sliders.
    phi_deg : float, default 60
        The starting angle φ (degrees, 0 to 360).
    animation : rotkin.animation.AnimatedImage, optional
        What to show in the explorer's place where widgets do not run: best, the sweep of
        φ from 0 to 2π about the same ê.
    figsize : float, default 4.8
        The figure's width and height (inches), 2 to 12.
    dpi : float, default 90
        Its resolution, 20 to 300.

    Attributes
    ----------
    frame : rotkin.figures.TurningFrame
        The drawing (``frame.R``, ``frame.axis``, ``frame.phi``: what is shown now).
    widget : ipywidgets.VBox
        The sliders, the read-out and the figure, to display.
    sliders : dict
        The three ``FloatSlider``, by the names in :data:`FRAME_SLIDERS`.

    Raises
    ------
    TypeError
        If a value is not a real number, or ``animation`` is not an animation.
    ValueError
        If ``axis`` is not one nonzero 3-vector, or a value is outside its range, or NaN.

    Examples
    --------
    >>> ex = FrameExplorer(axis=[0, 0, 1], phi_deg=90)
    >>> np.round(ex.frame.R[:, 0], 12) + 0.0  # i turned a quarter about z
    array([0., 1., 0.])
    >>> before = ex.frame_png()
    >>> ex.update(elevation_deg=0)  # ê now along x
    >>> ex.frame_png() != before, np.round(ex.frame.axis, 12) + 0.0
    (True, array([1., 0., 0.]))
    >>> ex.close()
    """

    _name = "FrameExplorer"
    _specs = FRAME_SLIDERS

    def __init__(self, *, axis=(1.0, 2.0, 2.0), phi_deg=60.0, animation=None, figsize=4.8, dpi=90):
        func = "FrameExplorer"
        azimuth, elevation = axis_angles(direction(func, "axis", axis))
        self._values = {
            "azimuth_deg": azimuth,
            "elevation_deg": elevation,
            "phi_deg": self._value(func, "phi_deg", phi_deg),
        }
        self._start(animation)
        figsize = number_in_range(func, "figsize", figsize, 2, 12)
        dpi = number_in_range(func, "dpi", dpi, 20, 300)

        self.figure = Figure(figsize=(figsize, figsize), dpi=dpi)
        FigureCanvasAgg(self.figure)
        # the same view and layout as notebook 01's animation, which stands in for it
        ax = self.figure.add_axes((0, -0.1, 1, 1.08), projection="3d", elev=22, azim=40)
        self.frame = TurningFrame(
            ax,
            self._axis(),
            math.radians(self._values["phi_deg"]),
            title=say("frame_explorer.title"),
        )
        self._text = say("frame_explorer.text")  # what a viewer without widgets reads
        self._moving = self.frame.artists()
        for name, (_, _, _, step, css) in FRAME_SLIDERS.items():
            self._slider(
                name,
                step,
                css,
                say(f"frame_explorer.{name}"),
                readout_format=".1f",
                label_width="9em",
                width="30em",
            )
        self._assemble("rotkin-frame-explorer")

    def _axis(self) -> np.ndarray:
        return axis_from_angles(self._values["azimuth_deg"], self._values["elevation_deg"])

    def _redraw(self) -> None:
        self.frame.update(axis=self._axis(), phi=math.radians(self._values["phi_deg"]))
        self._blit_png()
        self.readout.value = say(
            "frame_explorer.readout",
            e=self.frame.axis,
            phi_deg=self._values["phi_deg"],
            i=self.frame.R[:, 0],
        )


# ----------------------------------------------------- end of notebook 01
