"""Figures: a frame's axes drawn in 3D, for the notebooks and the exercises.

Drawing only; the numbers come from :mod:`rotkin.rotation`. Conventions as there: ``R``
takes coordinates on the rotated axes to the fixed frame, so its columns are the rotated
unit vectors i, j, k in fixed coordinates, and that is what gets drawn.
"""

from __future__ import annotations

import numpy as np
import sympy as sp

from ._inputs import numeric_array

__all__ = ["draw_frame", "FRAME_COLORS"]

#: colours of the rotated i, j, k (the fixed x, y, z are drawn grey and dashed)
FRAME_COLORS = ("tab:red", "tab:green", "tab:blue")


def _numbers(func: str, name: str, value, trailing: tuple[int, ...]) -> np.ndarray:
    """A finite float array; a sympy Matrix of plain numbers is evaluated, symbols refused."""
    if isinstance(value, sp.MatrixBase):
        if value.free_symbols:
            names = ", ".join(sorted(map(str, value.free_symbols)))
            raise TypeError(
                f"{func}: {name} still holds symbols ({names}); "
                "substitute numbers before drawing, e.g. R.subs({phi: 1})"
            )
        value = np.array(value.evalf(), dtype=float)
        if trailing == (3,):
            value = value.ravel()
    return numeric_array(func, name, value, trailing)


def draw_frame(
    ax,
    R,
    axis=None,
    *,
    labels=("i", "j", "k"),
    colors=FRAME_COLORS,
    show_fixed=True,
):
    """Draw the fixed axes, the rotated axes (the columns of ``R``) and the rotation axis.

    ``ax`` is a 3D Axes (``plt.subplots(subplot_kw={"projection": "3d"})``). ``R`` is a 3x3
    rotation matrix (a float array or a sympy Matrix of numbers; it must satisfy R^T R = I
    and det R = 1 to 1e-9). Drawn as unit arrows from the origin: the fixed x, y, z (grey,
    dashed, unless ``show_fixed=False``), the rotated i, j, k = R's columns in ``colors``
    with ``labels``, and, if ``axis`` is given (any nonzero 3-vector, normalised here), the
    rotation axis ê as a black line through the origin. Call again with
    ``show_fixed=False`` to add a second frame to the same picture.

    The box is made cubic with equal limits (equal aspect, so right angles look right), the
    axes are labelled, and a legend says which colour is which. Returns ``ax``.

    >>> from matplotlib.figure import Figure
    >>> ax = Figure().add_subplot(projection="3d")
    >>> ax = draw_frame(ax, [[0, -1, 0], [1, 0, 0], [0, 0, 1]], axis=[0, 0, 1])
    >>> [t.get_text() for t in ax.texts]
    ['x', 'y', 'z', 'i', 'j', 'k', 'ê']
    >>> [round(float(c), 6) + 0.0 for c in ax.texts[3].get_position_3d()]  # i's tip, R[:, 0]
    [0.0, 1.1, 0.0]
    """
    func = "draw_frame"
    if getattr(ax, "name", None) != "3d":
        raise TypeError(
            f"{func}: ax must be a 3D Axes, e.g. plt.subplots(subplot_kw={{'projection': '3d'}}); "
            f"got {type(ax).__name__}"
        )
    R = _numbers(func, "R", R, (3, 3))
    if R.ndim != 2:
        raise ValueError(f"{func}: R must be one 3x3 matrix; got shape {R.shape}")
    gap = np.abs(R.T @ R - np.eye(3)).max()
    if gap > 1e-9 or abs(np.linalg.det(R) - 1.0) > 1e-9:
        raise ValueError(
            f"{func}: R is not a rotation (|R^T R - I| reaches {gap:.3g}, "
            f"det R = {np.linalg.det(R):.6g})"
        )
    if (
        not isinstance(labels, (list, tuple))
        or len(labels) != 3
        or not all(isinstance(s, str) for s in labels)
    ):
        raise ValueError(f"{func}: labels must be three strings; got {labels!r}")
    if len(colors) != 3:
        raise ValueError(f"{func}: colors must be three colours; got {colors!r}")
    e = None
    if axis is not None:
        e = _numbers(func, "axis", axis, (3,))
        if e.ndim != 1:
            raise ValueError(f"{func}: axis must be one 3-vector; got shape {e.shape}")
        norm = np.linalg.norm(e)
        if norm == 0:
            raise ValueError(f"{func}: axis is the zero vector, which has no direction")
        e = e / norm

    tip = 1.1  # labels sit just beyond the arrow heads
    if show_fixed:
        for n, name in enumerate("xyz"):
            u = np.eye(3)[n]
            ax.plot(
                *np.stack([np.zeros(3), u]).T,
                color="0.55",
                linestyle="--",
                linewidth=1.2,
                label="fixed x, y, z" if n == 0 else None,
            )
            ax.text(*(tip * u), name, color="0.4")
    for n in range(3):
        u = R[:, n]
        ax.quiver(
            0,
            0,
            0,
            *u,
            color=colors[n],
            linewidth=2,
            arrow_length_ratio=0.12,
            label=f"rotated {labels[n]} = R[:, {n}]",
        )
        ax.text(*(tip * u), labels[n], color=colors[n], fontweight="bold")
    if e is not None:
        ax.plot(
            *np.stack([-1.25 * e, 1.25 * e]).T,
            color="black",
            linewidth=1.5,
            label="rotation axis ê",
        )
        ax.text(*(1.3 * e), "ê", color="black")

    ax.set_xlim(-1.2, 1.2)
    ax.set_ylim(-1.2, 1.2)
    ax.set_zlim(-1.2, 1.2)
    ax.set_box_aspect((1, 1, 1))
    ax.set_xlabel("x (fixed, unit lengths)")
    ax.set_ylabel("y (fixed, unit lengths)")
    ax.set_zlabel("z (fixed, unit lengths)")
    ax.legend(loc="upper left", fontsize="small")
    return ax
