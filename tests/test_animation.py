"""rotkin.animation: frames filmed from a matplotlib figure into one animated GIF."""

import numpy as np
import pytest
from matplotlib.figure import Figure

from rotkin.animation import AnimatedImage, animate, gif_frame_count


def film(n=6, **kwargs) -> AnimatedImage:
    fig = Figure(figsize=(2, 2), dpi=40)
    ax = fig.add_subplot(xlim=(-1.2, 1.2), ylim=(-1.2, 1.2))
    (dot,) = ax.plot([1], [0], "o")

    def draw(angle):
        dot.set_data([np.cos(angle)], [np.sin(angle)])

    return animate(fig, draw, np.linspace(0, 2 * np.pi, n, endpoint=False), **kwargs)


def test_one_frame_per_value_in_a_gif():
    movie = film(6)
    assert movie.data[:6] == b"GIF89a"
    assert movie.frames == gif_frame_count(movie.data) == 6
    assert movie.size == (80, 80)
    bundle = movie._repr_mimebundle_()
    assert set(bundle) == {"image/gif", "text/plain"}
    assert bundle["text/plain"] == repr(movie)
    assert repr(movie).startswith("<animation: 6 frames, 80x80 px, ")


def test_the_same_frames_give_the_same_bytes():
    assert film(5).data == film(5).data


def test_fps_sets_the_frame_duration():
    from io import BytesIO

    from PIL import Image

    with Image.open(BytesIO(film(4, fps=4).data)) as gif:
        assert gif.info["duration"] == 250
        assert gif.info["loop"] == 0


def test_save_writes_the_gif(tmp_path):
    movie = film(3)
    movie.save(tmp_path / "m.gif")
    assert (tmp_path / "m.gif").read_bytes() == movie.data


@pytest.mark.parametrize(
    ("kwargs", "error", "match"),
    [
        ({"fig": "fig"}, TypeError, "animate: fig must be a matplotlib Figure"),
        ({"draw": 3}, TypeError, "animate: draw must be a function"),
        ({"frames": [0.0]}, ValueError, "animate: frames must hold at least 2 values; got 1"),
        ({"frames": 5}, TypeError, "animate: frames must be a list or array"),
        ({"fps": 0}, ValueError, "animate: fps must be positive"),
        ({"fps": "8"}, TypeError, "animate: fps"),
    ],
)
def test_bad_arguments_are_refused_by_name(kwargs, error, match):
    fig = Figure(figsize=(1, 1), dpi=20)
    arguments = {"fig": fig, "draw": lambda value: None, "frames": [0, 1], **kwargs}
    with pytest.raises(error, match=match):
        animate(**arguments)


def test_gif_frame_count_wants_bytes():
    with pytest.raises(TypeError, match="gif_frame_count: data must be the bytes of a GIF"):
        gif_frame_count("GIF89a")


def test_blitting_gives_the_frames_a_full_redraw_gives():
    """With ``moving``, only the dot is drawn again on a copy of the background: the same
    pictures as drawing the whole figure every frame."""
    from io import BytesIO

    from PIL import Image, ImageSequence

    def pixels(movie):
        with Image.open(BytesIO(movie.data)) as gif:
            return [np.asarray(f.convert("RGB"), dtype=int) for f in ImageSequence.Iterator(gif)]

    def film_with(blit: bool) -> AnimatedImage:
        fig = Figure(figsize=(2, 2), dpi=40)
        ax = fig.add_subplot(xlim=(-1.2, 1.2), ylim=(-1.2, 1.2), title="a dot goes round")
        (dot,) = ax.plot([1], [0], "o")
        angles = np.linspace(0, 2 * np.pi, 5, endpoint=False)
        return animate(
            fig,
            lambda a: dot.set_data([np.cos(a)], [np.sin(a)]),
            angles,
            moving=[dot] if blit else None,
        )

    full, blitted = pixels(film_with(False)), pixels(film_with(True))
    assert len(full) == len(blitted) == 5
    for a, b in zip(full, blitted, strict=True):
        assert np.abs(a - b).max() <= 8  # palette rounding at most


def test_moving_artists_are_handed_back_as_they_came():
    """animate blits the artists it is given and then restores their animated flag, so an
    explorer that blits them itself (Explorer.film) keeps doing so."""
    fig = Figure(figsize=(2, 2), dpi=40)
    ax = fig.add_subplot()
    (still,) = ax.plot([0], [0], "o")
    (blitted,) = ax.plot([1], [0], "o")
    blitted.set_animated(True)
    animate(fig, lambda x: still.set_data([x], [0]), [0.0, 0.5], moving=[still, blitted])
    assert (still.get_animated(), blitted.get_animated()) == (False, True)


def test_moving_must_hold_artists():
    fig = Figure(figsize=(1, 1), dpi=20)
    with pytest.raises(TypeError, match="animate: moving must be a list of matplotlib artists"):
        animate(fig, lambda v: None, [0, 1], moving=["dot"])
