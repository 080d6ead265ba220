"""The worked example of section 6 of the note, as physics: the boat and the helicopter.

Pure numpy (and :mod:`rotkin.motion`): ``import rotkin.boat`` needs no matplotlib. The
drawings of these data live in :mod:`rotkin.topview`; the sliders in
:mod:`rotkin.explorer`.

Frames and units. The fixed frame is the one that coincides with the boat's axes at t = 0:
x forward, y to port (left), z up; the boat's origin B is at the fixed origin at t = 0.
Positions in m, velocities in m/s, accelerations in m/s^2, times in s, the turn rate in
rad/s (positive turns left, about +z).

* :func:`boat_scene` -> :class:`BoatScene`: the data of one instant and its kinematics
  (v_B, a_B, omega, the absolute v and a, the five terms, through :mod:`rotkin.motion`);
* :func:`boat_motion` and :func:`helicopter_path`: the absolute motion, sampled in time;
* :func:`moment`: both bodies at any time t, on the boat's axes and on the ground's.

Either flight carries the radar's data of t = 0 on in time (``held``): "radar" holds a_rel
on the boat's turning axes, which is a model for a few seconds only (it makes the ground's
acceleration grow: 20.6 m/s^2 at t = 10 s for the note's data); "ground" lets the
helicopter fly a simple path over the ground, its absolute acceleration held, and then the
radar's a_rel changes with time.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ._inputs import choice, instance_of, numeric_array, one_vector, real_number
from .motion import absolute_acceleration, absolute_velocity, acceleration_terms
from .rotation import rotation_matrix

__all__ = ["BoatScene", "boat_scene", "boat_motion", "helicopter_path", "moment", "HELD"]

#: what the helicopter holds after t = 0 (see :func:`helicopter_path`):
#: "radar", its acceleration seen on the boat's axes, a_rel; "ground", its acceleration over
#: the ground, a (a parabola over the ground, so that the radar's a_rel changes)
HELD = ("radar", "ground")


@dataclass(frozen=True)
class BoatScene:
    """One instant of the boat-and-helicopter problem, and its kinematics.

    Built by :func:`boat_scene`. Vectors are float arrays of shape (3,), on the boat's axes
    at t = 0 (which are also the fixed axes then). The kinematics (``omega``, ``v_B``,
    ``velocity``, ``acceleration``, ``terms``) are computed by :mod:`rotkin.motion`.

    Examples
    --------
    >>> s = boat_scene(15, 0.1, [100, 0, 0], [0, 0, 0], [0, 0, 0])
    >>> s.terms["centripetal"].round(6).tolist()  # omega x (omega x r): towards the axis
    [-1.0, 0.0, 0.0]
    """

    speed: float  #: v_B, the boat's speed along its x axis (m/s)
    turn_rate: float  #: omega, the boat's turn rate about +z (rad/s, positive = left)
    r_AB: np.ndarray  #: the helicopter's position from the boat, r_A/B (m)
    v_rel: np.ndarray  #: its velocity seen on the boat's axes (m/s)
    a_rel: np.ndarray  #: its acceleration seen on the boat's axes (m/s^2)
    a_B: np.ndarray  #: the boat's acceleration (m/s^2)

    @property
    def omega(self) -> np.ndarray:
        """The boat's angular velocity (rad/s): (0, 0, turn_rate)."""
        return np.array([0.0, 0.0, self.turn_rate])

    @property
    def v_B(self) -> np.ndarray:
        """The boat's velocity (m/s): (speed, 0, 0)."""
        return np.array([self.speed, 0.0, 0.0])

    @property
    def velocity(self) -> np.ndarray:
        """The helicopter's absolute velocity v = v_B + v_rel + omega x r_A/B (m/s)."""
        return absolute_velocity(self.r_AB, self.v_rel, self.omega, self.v_B)

    @property
    def acceleration(self) -> np.ndarray:
        """The helicopter's absolute acceleration, the sum of the five terms (m/s^2)."""
        return absolute_acceleration(self.r_AB, self.v_rel, self.a_rel, self.omega, None, self.a_B)

    @property
    def terms(self) -> dict[str, np.ndarray]:
        """The five acceleration terms by name (:data:`rotkin.TERM_NAMES`), in m/s^2."""
        return acceleration_terms(self.r_AB, self.v_rel, self.a_rel, self.omega, None, self.a_B)


def boat_scene(speed, turn_rate, r_AB, v_rel, a_rel, a_B=None) -> BoatScene:
    """The boat-and-helicopter data of one instant, checked, with its kinematics.

    The boat turns at a constant rate (alpha = 0); the radar's data are on the boat's axes
    at t = 0, which are also the fixed axes then.

    Parameters
    ----------
    speed : float
        v_B, the boat's speed along its x axis (m/s).
    turn_rate : float
        omega, the boat's turn rate about +z (rad/s, positive = turning left).
    r_AB, v_rel, a_rel : array_like of shape (3,)
        The helicopter's position from the boat (m), its velocity (m/s) and acceleration
        (m/s^2) seen on the boat's axes.
    a_B : array_like of shape (3,), optional
        The boat's acceleration (m/s^2); by default its exact centripetal acceleration
        (0, speed * turn_rate, 0). Pass another value to reproduce a rounded one, as the
        note's program does with 1.309.

    Returns
    -------
    BoatScene
        The checked data (float arrays of shape (3,)) and their kinematics.

    Raises
    ------
    TypeError
        If a number is not a real number, or a vector holds non-numbers.
    ValueError
        If a vector is not one 3-vector, or a value is NaN or infinite.

    Examples
    --------
    >>> import numpy as np
    >>> s = boat_scene(15, np.radians(5), [420, -212, 236.2], [-53.5, -6.6, 2], [0.4, 13, -0.2])
    >>> s.a_B.round(4).tolist(), s.velocity.round(4).tolist()
    ([0.0, 1.309, 0.0], [-19.9995, 30.0519, 2.0])
    """
    func = "boat_scene"
    speed = real_number(func, "speed", speed)
    turn_rate = real_number(func, "turn_rate", turn_rate)
    r_AB = one_vector(func, "r_AB", r_AB)
    v_rel = one_vector(func, "v_rel", v_rel)
    a_rel = one_vector(func, "a_rel", a_rel)
    if a_B is None:
        a_B = np.array([0.0, speed * turn_rate, 0.0])
    else:
        a_B = one_vector(func, "a_B", a_B)
    return BoatScene(speed, turn_rate, r_AB, v_rel, a_rel, a_B)


def boat_motion(t, speed, turn_rate):
    """The boat's position r_B(t) (m) and heading theta(t) (rad) on the fixed axes.

    The boat is at the origin heading along +x at t = 0 and keeps a constant speed and turn
    rate: it runs on a circle of radius |speed / turn_rate| about the centre
    (0, speed / turn_rate, 0), or on the x axis when the turn rate is zero.

    Parameters
    ----------
    t : float or array_like
        Times (s).
    speed : float
        The boat's speed (m/s).
    turn_rate : float
        Its turn rate about +z (rad/s, positive = left).

    Returns
    -------
    r_B : numpy.ndarray of shape ``t.shape + (3,)``
        The boat's position (m), on the fixed axes.
    theta : numpy.ndarray of shape ``t.shape``
        Its heading, turn_rate * t (rad), from the fixed x axis.

    Raises
    ------
    TypeError
        If ``t`` holds non-numbers, or ``speed`` or ``turn_rate`` is not a real number.
    ValueError
        If a value is NaN or infinite.

    Examples
    --------
    >>> import numpy as np
    >>> r_B, theta = boat_motion(np.pi / 2, 1.0, 1.0)  # a quarter circle of radius 1
    >>> np.round(r_B, 12) + 0.0, float(theta)
    (array([1., 1., 0.]), 1.5707963267948966)
    """
    func = "boat_motion"
    t = numeric_array(func, "t", t, ())
    speed = real_number(func, "speed", speed)
    turn_rate = real_number(func, "turn_rate", turn_rate)
    theta = turn_rate * t
    # sin(theta)/omega and (1 - cos theta)/omega written with sinc, so omega = 0 is the
    # straight line and there is no 0/0: 1 - cos theta = 2 sin^2(theta/2)
    x = speed * t * np.sinc(theta / np.pi)
    y = speed * t * (theta / 2) * np.sinc(theta / (2 * np.pi)) ** 2
    return np.stack([x, y, np.zeros_like(x)], axis=-1), theta


def helicopter_path(t, speed, turn_rate, r_AB, v_rel, a_rel, *, held="radar"):
    """The helicopter's absolute position r_A(t) (m) on the fixed axes.

    r_A(t) = r_B(t) + R_z(theta(t)) r_rel(t), where the boat moves as in
    :func:`boat_motion` and the radar sees the helicopter at
    r_rel(t) = r_AB + v_rel t + a_rel t^2 / 2 on the boat's axes (the data of t = 0 carried
    on with constant a_rel: a model for a window of a few seconds around t = 0). With
    ``held="ground"`` the helicopter instead keeps the absolute acceleration a of t = 0 on
    the fixed axes, r_A(t) = r_AB + v t + a t^2 / 2 with v and a the formula sheet's at
    t = 0 (exact a_B = speed * turn_rate): a simple path over the ground, along which the
    radar's a_rel changes.

    Parameters
    ----------
    t : float or array_like
        Times (s).
    speed, turn_rate : float
        The boat's speed (m/s) and turn rate (rad/s, positive = left).
    r_AB, v_rel, a_rel : array_like of shape (3,)
        The radar's data at t = 0 on the boat's axes (m, m/s, m/s^2).
    held : {"radar", "ground"}, default "radar"
        What stays constant after t = 0: the radar's a_rel (on the boat's axes) or the
        helicopter's acceleration over the ground.

    Returns
    -------
    r_A : numpy.ndarray of shape ``t.shape + (3,)``
        The helicopter's position (m), on the fixed axes.

    Raises
    ------
    TypeError
        If an argument holds non-numbers.
    ValueError
        If a vector is not one 3-vector, or a value is NaN or infinite.

    Examples
    --------
    >>> import numpy as np
    >>> helicopter_path(0.0, 15, 0.1, [420, -212, 236.2], [0, 0, 0], [0, 0, 0]).tolist()
    [420.0, -212.0, 236.2]
    >>> helicopter_path(2.0, 15, 0.1, [0, 0, 0], [0, 0, 0], [0, 0, 0], held="ground").tolist()
    [30.0, 3.0, 0.0]
    """
    func = "helicopter_path"
    t = numeric_array(func, "t", t, ())
    # checked here, so that an error names this function, not boat_motion
    speed = real_number(func, "speed", speed)
    turn_rate = real_number(func, "turn_rate", turn_rate)
    r0 = one_vector(func, "r_AB", r_AB)
    v0 = one_vector(func, "v_rel", v_rel)
    a0 = one_vector(func, "a_rel", a_rel)
    held = choice(func, "held", held, HELD)
    tt = t[..., None]
    if held == "ground":
        s = boat_scene(speed, turn_rate, r0, v0, a0)
        return r0 + s.velocity * tt + 0.5 * s.acceleration * tt**2
    r_B, theta = boat_motion(t, speed, turn_rate)
    r_rel = r0 + v0 * tt + 0.5 * a0 * tt**2
    R = rotation_matrix([0.0, 0.0, 1.0], theta)
    return r_B + np.einsum("...ij,...j->...i", R, r_rel)


def moment(scene, time, *, held="radar"):
    """The boat and the helicopter at time ``time`` (s), on the boat's axes and on the ground's.

    The motion is that of :func:`rotkin.boat.helicopter_path`: a steady turn, and the radar's
    data of t = 0 carried on, r_rel(t) = r_AB + v_rel t + a_rel t^2 / 2 and
    v_rel(t) = v_rel + a_rel t on the boat's axes. At time t the boat's axes are the fixed
    ones turned by theta = omega t about z, so the formula sheet applied to the radar's data
    of time t (``radar``, a :class:`rotkin.boat.BoatScene`, on the boat's axes then) gives
    the absolute v and a, which R_z(theta) turns into the ground's components.

    With ``held="ground"`` the helicopter flies the simple path over the ground of
    :func:`helicopter_path` (its absolute v and a of t = 0 carried on, a held), and the
    radar's data of time t are what the boat's turned axes then see:
    r_rel = R^T (r_A - r_B), v_rel = R^T (v_A - v_B) - omega x r_rel and
    a_rel = R^T a_A - a_B - 2 omega x v_rel - omega x (omega x r_rel).

    Parameters
    ----------
    scene : BoatScene
        The instant t = 0 (its a_B is kept, on the boat's axes).
    time : float
        The time (s).
    held : {"radar", "ground"}, default "radar"
        What stays constant after t = 0, as in :func:`helicopter_path`.

    Returns
    -------
    dict
        ``theta`` (rad), ``R`` (3 x 3: boat's axes to ground's), ``radar`` (BoatScene at t,
        boat's axes), and on the ground's axes (m, m/s, m/s^2): ``r_B``, ``v_B``, ``a_B``,
        ``r_A``, ``v_A``, ``a_A``.

    Examples
    --------
    >>> s = boat_scene(15, 0.1, [100, 0, 0], [0, 0, 0], [0, 0, 0])
    >>> m = moment(s, 0.0)
    >>> m["v_A"].round(6).tolist()  # the boat's point 100 m ahead: v_B + omega x r
    [15.0, 10.0, 0.0]
    >>> flying = boat_scene(15, 0.1, [100, 0, 0], [0, 0, 0], [1, 0, 0])
    >>> moment(flying, 3.0, held="ground")["a_A"].round(12).tolist()  # a is held over the ground
    [0.0, 1.5, 0.0]
    """
    func = "moment"
    instance_of(func, "scene", scene, BoatScene, "a BoatScene (from boat_scene)")
    t = float(numeric_array(func, "time", time, ()))
    held = choice(func, "held", held, HELD)
    s = scene
    r_B, theta = boat_motion(t, s.speed, s.turn_rate)
    R = rotation_matrix([0.0, 0.0, 1.0], float(theta))
    if held == "ground":
        a_A = s.acceleration
        v_A = s.velocity + a_A * t
        r_rel = R.T @ (s.r_AB + s.velocity * t + 0.5 * a_A * t**2 - r_B)
        v_B = np.array([s.speed, 0.0, 0.0])
        w = s.omega
        v_rel = R.T @ v_A - v_B - np.cross(w, r_rel)
        a_rel = R.T @ a_A - s.a_B - 2 * np.cross(w, v_rel) - np.cross(w, np.cross(w, r_rel))
    else:
        r_rel = s.r_AB + s.v_rel * t + 0.5 * s.a_rel * t**2
        v_rel, a_rel = s.v_rel + s.a_rel * t, s.a_rel
    radar = boat_scene(s.speed, s.turn_rate, r_rel, v_rel, a_rel, a_B=s.a_B)
    return {
        "theta": float(theta),
        "R": R,
        "radar": radar,
        "r_B": r_B,
        "v_B": R @ radar.v_B,
        "a_B": R @ radar.a_B,
        "r_A": r_B + R @ r_rel,
        "v_A": R @ radar.velocity,
        "a_A": R @ radar.acceleration,
    }
