"""Notebook 03's three figures: the three frames, ω_rel carried round by the turning boat,
and the propeller shaft's spin vector seen from above.

Drawing only (they need matplotlib): each function makes a new pyplot figure and returns
it, and the notebook's cell ends with ``plt.show()``. The numbers they draw are computed by
the caller, except ω_rel after dt in :func:`carried_round` (one exact rotation, the picture's
own). Their words are catalog entries (:mod:`rotkin.labels_spin`), so they speak the
language chosen with :func:`rotkin.use_language`.
"""

from __future__ import annotations

import numpy as np

from . import labels_spin  # noqa: F401  (registers the figures' words)
from ._inputs import one_vector, positive_number, refuse
from .labels import say
from .rotation import rotation_matrix

__all__ = ["three_frames", "carried_round", "spin_from_above"]


def three_frames():
    """The fixed axes, the boat (heading 20°) with its i, j, k and Ω, and the rotor on it.

    >>> import matplotlib; matplotlib.use("Agg")
    >>> import matplotlib.pyplot as plt
    >>> fig = three_frames(); len(fig.axes)
    1
    >>> plt.close(fig)
    """
    import matplotlib.pyplot as plt

    R_B = rotation_matrix([0, 0, 1], np.radians(20))  # the boat's heading in the sketch
    B0 = np.array([2.6, 1.5, 0.0])  # the boat's origin B, m
    hull = np.array(
        [[-1.3, -0.45, 0], [0.8, -0.45, 0], [1.5, 0, 0], [0.8, 0.45, 0], [-1.3, 0.45, 0]]
    )
    hull = B0 + np.vstack([hull, hull[:1]]) @ R_B.T
    hub = B0 + R_B @ [-0.6, 0.0, 0.55]  # the rotor's centre, on the boat
    ring = np.linspace(0, 2 * np.pi, 60)
    rim = hub + 0.4 * (np.outer(np.cos(ring), R_B[:, 1]) + np.outer(np.sin(ring), R_B[:, 2]))
    Omega_at = B0 + 0.6 * R_B[:, 0]  # where the sketch draws Omega (a free vector)
    fig = plt.figure(figsize=(6.4, 4.6))
    ax = fig.add_subplot(projection="3d")
    for axis, name in zip(np.eye(3), "XYZ", strict=True):
        ax.quiver(*np.zeros(3), *axis, color="0.55", arrow_length_ratio=0.12)
        ax.text(*(1.15 * axis), name, color="0.4")
    for axis, name in zip(R_B.T, ["$\\hat i$", "$\\hat j$", "$\\hat k$"], strict=True):
        ax.quiver(*B0, *(0.9 * axis), color="tab:blue", arrow_length_ratio=0.15)
        ax.text(*(B0 + axis + [0.05, 0, 0]), name, color="tab:blue")
    ax.plot(*hull.T, color="tab:blue", lw=1.5, label=say("spin.boat"))
    ax.quiver(*Omega_at, 0, 0, 1.5, color="tab:green", lw=2.5, arrow_length_ratio=0.1)
    ax.text(*(Omega_at + [0.08, 0, 1.45]), "$\\vec\\Omega$", color="tab:green", fontsize=13)
    ax.plot(*rim.T, color="tab:red", lw=2, label=say("spin.rotor"))
    for spoke in (R_B[:, 1], R_B[:, 2]):
        ax.plot(*np.array([hub - 0.4 * spoke, hub + 0.4 * spoke]).T, color="tab:red", lw=1)
    ax.quiver(*hub, *R_B[:, 0], color="tab:red", lw=2.5, arrow_length_ratio=0.14)
    label_at = hub + 1.1 * R_B[:, 0] + [0, 0, 0.3]  # above the tip, clear of j
    ax.text(*label_at, "$\\vec\\omega_{rel}$", color="tab:red", fontsize=13)
    ax.plot([], [], color="0.55", label=say("spin.fixed"))
    ax.set(xlabel="\nX (m)", ylabel="\nY (m)", zlabel="Z (m)")  # "\n": clear of the tick labels
    ax.set(xlim=(0, 4.2), ylim=(0, 3), zlim=(0, 1.6))
    ax.set_aspect("equal")
    ax.view_init(elev=22, azim=-35)
    ax.set_title(say("spin.frames title"))
    ax.legend(loc="upper left", fontsize=8)
    return fig


def _along_z(func: str, name: str, value) -> np.ndarray:
    """A 3-vector along z (the figures draw the turn about z only), or a refusal by name."""
    vector = one_vector(func, name, value)
    if vector[0] or vector[1]:
        raise refuse(func, name, f"must point along z (the figure turns about z); got {value!r}")
    return vector


def carried_round(Omega, omega_rel, dt):
    """Ω, ω_rel before and after dt (turned exactly about Ω), ω = Ω + ω_rel, and the step
    Ω × ω_rel dt between the tips; Ω along +z (rad/s), dt in s.

    >>> import matplotlib; matplotlib.use("Agg")
    >>> import matplotlib.pyplot as plt
    >>> fig = carried_round([0, 0, 1.0], [1.5, 0, 0.5], 0.5); len(fig.axes)
    1
    >>> plt.close(fig)
    """
    import matplotlib.pyplot as plt

    Omega = _along_z("carried_round", "Omega", Omega)
    omega_rel = one_vector("carried_round", "omega_rel", omega_rel)
    dt = positive_number("carried_round", "dt", dt)
    swung = rotation_matrix(Omega, np.linalg.norm(Omega) * dt) @ omega_rel
    change = np.cross(Omega, omega_rel) * dt
    fig = plt.figure(figsize=(4.8, 3.3))
    ax = fig.add_subplot(projection="3d")
    origin = np.zeros(3)
    arrows = [  # tail, vector, colour, label, where the label sits beyond the tip
        (origin, Omega, "tab:green", r"$\vec\Omega$", [0.05, 0, 0.05]),
        (origin, omega_rel, "tab:red", r"$\vec\omega_{rel}$", [0, -0.25, -0.12]),
        (origin, swung, "salmon", say("spin.after dt"), [-0.2, 0.1, 0.12]),
        (origin, Omega + omega_rel, "black", r"$\vec\omega$", [0.02, 0, 0.08]),
        (omega_rel, change, "tab:purple", r"$\vec\Omega\times\vec\omega_{rel}\,dt$",
         [0.05, 0.1, -0.25]),
    ]  # fmt: skip
    for tail, vec, color, label, nudge in arrows:
        ax.quiver(*tail, *vec, color=color, lw=2, arrow_length_ratio=0.12)
        ax.text(*(tail + vec + nudge), label, color=color, fontsize=10)
    arc = np.linspace(-0.3, 1.1, 30)  # rad: part of the circle the tip runs round Omega
    rho = np.hypot(*omega_rel[:2])
    ax.plot(rho * np.cos(arc), rho * np.sin(arc), omega_rel[2] + 0 * arc, ":", color="0.4")
    corners = np.array([Omega, Omega + omega_rel, omega_rel])
    ax.plot(*corners.T, "--", color="0.6", lw=0.8)  # the parallelogram of omega
    ax.set(xlabel="X (rad/s)", ylabel="Y (rad/s)", zlabel="Z (rad/s)")
    ax.set(xlim=(0, 1.6), ylim=(-0.4, 1.2), zlim=(0, 1.6))
    ax.set(xticks=[0, 1], yticks=[0, 1], zticks=[0, 1])
    ax.set_aspect("equal")
    ax.view_init(elev=22, azim=-40)
    ax.set_title(say("spin.carried title"), fontsize=10)
    return fig


def spin_from_above(Omega_turn, shaft_spin, alpha_shaft, seconds):
    """Top view of the shaft's spin vector at the given times (s), turned about +z by
    Omega_turn (rad/s), and its rate alpha_shaft (rad/s²) at t = 0, drawn 1 s long.

    >>> import matplotlib; matplotlib.use("Agg")
    >>> import matplotlib.pyplot as plt
    >>> fig = spin_from_above([0, 0, 0.087], [157.1, 0, 0], [0, 13.7, 0], range(7))
    >>> len(fig.axes)
    1
    >>> plt.close(fig)
    """
    import matplotlib.pyplot as plt

    Omega_turn = _along_z("spin_from_above", "Omega_turn", Omega_turn)
    shaft_spin = one_vector("spin_from_above", "shaft_spin", shaft_spin)
    alpha_shaft = one_vector("spin_from_above", "alpha_shaft", alpha_shaft)
    seconds = list(seconds)
    if not seconds:
        raise refuse("spin_from_above", "seconds", "must hold at least one time (s); got none")
    fig, ax = plt.subplots(figsize=(5.6, 3.5))
    for n, time in enumerate(seconds):
        spin_then = rotation_matrix([0, 0, 1], Omega_turn[2] * time) @ shaft_spin
        style = {"arrowstyle": "->", "color": "tab:red", "alpha": 1 if n == 0 else 0.35}
        ax.annotate("", spin_then[:2], (0, 0), arrowprops=style)
    spin = np.linalg.norm(shaft_spin)
    arc = Omega_turn[2] * np.linspace(-0.5, seconds[-1] + 0.5, 40)
    ax.plot(spin * np.cos(arc), spin * np.sin(arc), ":", color="0.4")
    style = {"arrowstyle": "-|>", "color": "tab:purple", "lw": 2}
    ax.annotate("", shaft_spin[:2] + alpha_shaft[:2], shaft_spin[:2], arrowprops=style)
    alpha_text = say("spin.alpha", alpha=np.linalg.norm(alpha_shaft))
    ax.text(*(shaft_spin[:2] + [8, 1]), alpha_text, color="tab:purple")
    ax.text(40, -14, say("spin.times", last=seconds[-1], spin=spin), color="tab:red")
    ax.text(2, 80, say("spin.Omega", deg=np.degrees(Omega_turn[2])), color="tab:green")
    ax.set(xlabel="$\\omega_X$ (rad/s)", ylabel="$\\omega_Y$ (rad/s)")
    ax.set(xlim=(-5, 215), ylim=(-22, 95))
    ax.set_aspect("equal")
    ax.set_title(say("spin.above title"), fontsize=10)
    return fig
