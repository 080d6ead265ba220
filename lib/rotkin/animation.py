"""Animations: a matplotlib figure redrawn frame by frame, stored as one animated GIF.

Moving pictures are plain animated images, not JavaScript widgets, so they play in
JupyterLab, in the RISE slideshow and in any static viewer of a notebook (widget-based
scenes break in static pages and in the slideshow). Each frame is drawn with matplotlib's
Agg renderer and encoded by Pillow with one palette shared by all frames and no dithering,
so the same figure and frames give the same bytes every time (nbval compares them, and
regenerating a notebook stays byte-identical).

Drawing only; the numbers come from the layers below (:mod:`rotkin.rotation`,
:mod:`rotkin.motion`, :mod:`rotkin.boat`). Needs matplotlib and Pillow.
"""

from __future__ import annotations

import base64
import io
from collections.abc import Callable, Iterable

import numpy as np
from PIL import Image

from ._inputs import instance_of, positive_number, refuse

__all__ = ["AnimatedImage", "animate", "gif_frame_count"]

#: colours in the shared palette; 8-bit GIF allows at most 256
PALETTE_COLORS = 128


class AnimatedImage:
    """An animated GIF that a notebook displays as an image (MIME type ``image/gif``).

    Attributes
    ----------
    data : bytes
        The GIF file.
    frames : int
        How many frames it holds (Pillow merges a frame identical to the previous one).
    size : tuple of int
        Width and height in pixels.

    Its text form, which nbval compares like any other output, says how many frames, how
    large and how many kB, so a stored notebook shows that the animation is there.
    """

    def __init__(self, data: bytes, frames: int, size: tuple[int, int]):
        self.data = data
        self.frames = frames
        self.size = size

    def __repr__(self) -> str:
        width, height = self.size
        kb = len(self.data) / 1000
        return f"<animation: {self.frames} frames, {width}x{height} px, {kb:.0f} kB GIF>"

    def _repr_mimebundle_(self, include=None, exclude=None):
        return {"image/gif": base64.b64encode(self.data).decode("ascii"), "text/plain": repr(self)}

    def save(self, path) -> None:
        """Write the GIF to ``path`` (a str or path-like)."""
        with open(path, "wb") as file:
            file.write(self.data)


def _agg_canvas(fig):
    """The figure's canvas, given Agg's pixel buffer if it has none (a bare ``Figure()``)."""
    if not hasattr(fig.canvas, "buffer_rgba"):
        from matplotlib.backends.backend_agg import FigureCanvasAgg

        FigureCanvasAgg(fig)
    return fig.canvas


def animate(
    fig,
    draw: Callable,
    frames: Iterable,
    *,
    fps: float = 8,
    moving: Iterable | None = None,
    close: bool = True,
):
    """Render ``fig`` once per frame and return the frames as one looping animated GIF.

    Parameters
    ----------
    fig : matplotlib.figure.Figure
        The figure to film. Its size and dpi set the frame size: keep it small (about
        4 x 4 inches at 80 dpi) so that the animation renders in well under a second.
    draw : callable
        ``draw(value)`` updates the figure's artists for one frame (move existing artists
        rather than drawing new ones; that is what keeps it fast).
    frames : iterable
        The values handed to ``draw``, in order (e.g. ``np.linspace(0, 2*np.pi, 24)``).
    fps : float, optional
        Frames per second when played (default 8).
    moving : iterable of matplotlib Artist, optional
        The artists that ``draw`` changes. Given, the rest of the figure (axes, ticks,
        labels: most of the drawing time) is drawn once and only these are drawn again for
        each frame, on a copy of that background (blitting). Then ``draw`` must change
        nothing else, and the axes limits and view must stay put. Not given, the whole
        figure is drawn for every frame.
    close : bool, optional
        Close ``fig`` afterwards (default), so that the inline backend does not also show
        its last frame as a still picture.

    Returns
    -------
    AnimatedImage
        The GIF; as a cell's last expression (or through ``display``), it plays in the
        notebook and in the slideshow.

    Raises
    ------
    TypeError
        If ``fig`` is not a matplotlib Figure or ``draw`` is not callable.
    ValueError
        If there are fewer than two frames or ``fps`` is not a positive number.

    Examples
    --------
    >>> from matplotlib.figure import Figure
    >>> fig = Figure(figsize=(1, 1), dpi=40)
    >>> ax = fig.add_subplot(xlim=(-1, 2))
    >>> dot, = ax.plot([0], [0], "o")
    >>> movie = animate(fig, lambda x: dot.set_xdata([x]), [0.0, 0.5, 1.0])
    >>> movie.frames, movie.size
    (3, (40, 40))
    >>> gif_frame_count(movie.data)
    3
    """
    from matplotlib.artist import Artist
    from matplotlib.figure import Figure

    instance_of("animate", "fig", fig, Figure, "a matplotlib Figure (plt.figure(...))")
    instance_of("animate", "draw", draw, Callable, "a function of one frame value")
    fps = positive_number("animate", "fps", fps)
    instance_of("animate", "frames", frames, Iterable, "a list or array of frame values")
    values = list(frames)
    if len(values) < 2:
        raise refuse("animate", "frames", f"must hold at least 2 values; got {len(values)}")
    artists = []
    if moving is not None:
        instance_of("animate", "moving", moving, Iterable, "a list of the artists draw changes")
        artists = [
            instance_of("animate", "moving", a, Artist, "a list of matplotlib artists")
            for a in moving
        ]
    canvas = _agg_canvas(fig)
    was_animated = [artist.get_animated() for artist in artists]  # handed back as they were
    if artists:
        for artist in artists:
            artist.set_animated(True)  # left out of the full draw: the background alone
        canvas.draw()
        background = canvas.copy_from_bbox(fig.bbox)
    pictures = []
    for value in values:
        draw(value)
        if artists:
            canvas.restore_region(background)
            for artist in artists:
                fig.draw_artist(artist)
        else:
            canvas.draw()
        pictures.append(np.asarray(canvas.buffer_rgba())[..., :3].copy())
    for artist, animated in zip(artists, was_animated, strict=True):
        artist.set_animated(animated)
    if close:
        import matplotlib.pyplot as plt

        plt.close(fig)
    height, width = pictures[0].shape[:2]
    # One palette for all frames, taken from all of them, so colours do not flicker and
    # the encoding depends on nothing but the pixels; every other pixel is enough to choose
    # it (and four times faster than all of them).
    strip = Image.fromarray(np.concatenate(pictures, axis=0)[::2, ::2])
    palette = strip.quantize(
        PALETTE_COLORS, method=Image.Quantize.MEDIANCUT, dither=Image.Dither.NONE
    )
    images = [
        Image.fromarray(p).quantize(palette=palette, dither=Image.Dither.NONE) for p in pictures
    ]
    buffer = io.BytesIO()
    images[0].save(
        buffer,
        format="GIF",
        save_all=True,
        append_images=images[1:],
        duration=round(1000 / fps),
        loop=0,
        optimize=False,
        disposal=1,
    )
    data = buffer.getvalue()
    # Pillow merges a frame identical to the one before it into it (a longer pause)
    return AnimatedImage(data, gif_frame_count(data), (width, height))


def gif_frame_count(data: bytes) -> int:
    """How many frames the GIF ``data`` (bytes) holds; used by the tests and the hygiene check.

    >>> from PIL import Image as PILImage
    >>> buffer = io.BytesIO()
    >>> PILImage.new("P", (2, 2)).save(buffer, format="GIF")
    >>> gif_frame_count(buffer.getvalue())
    1
    """
    instance_of("gif_frame_count", "data", data, (bytes, bytearray), "the bytes of a GIF")
    with Image.open(io.BytesIO(data)) as image:
        return getattr(image, "n_frames", 1)
