"""rotkin: the helper package of the rotation-kinematics notebooks.

Small on purpose: what more than one notebook or exercise needs, nothing else.

Handed on here (``import rotkin`` needs neither matplotlib nor ipywidgets):

* :mod:`rotkin.rotation`: :func:`skew`, :func:`vee`, :func:`rotation_matrix`,
  :func:`angular_velocity`
* :mod:`rotkin.exact`: :func:`reduce_trig` (sin^2 + cos^2 = 1 and |e| = 1, exact and fast)
  and :func:`exact_instant` (random exact instants for checking general cases)
* :mod:`rotkin.motion`: :func:`cross`, :func:`angular_acceleration`,
  :func:`absolute_velocity`, :func:`absolute_acceleration`, :func:`acceleration_terms`,
  :data:`TERM_NAMES`

Imported on request (``from rotkin import checks``):

* :mod:`rotkin.figures`: a frame's axes drawn in 3D
* :mod:`rotkin.topview`: the boat-and-helicopter example seen from above, and the five
  acceleration terms drawn
* :mod:`rotkin.explorer`: the sliders of notebook 05 (needs ipywidgets)
* :mod:`rotkin.checks`: the self-checks of the exercises in notebook 06

(:mod:`rotkin._inputs` is the input checking they all share.)

The vector functions take numpy input (float arrays, batches broadcast) or sympy input
(exact results); :func:`angular_velocity`, :func:`reduce_trig` and :func:`exact_instant`
are symbolic only. Every function refuses bad input with a ``ValueError`` or ``TypeError``
naming the argument.
"""

from .exact import exact_instant, reduce_trig
from .motion import (
    TERM_NAMES,
    absolute_acceleration,
    absolute_velocity,
    acceleration_terms,
    angular_acceleration,
    cross,
)
from .rotation import angular_velocity, rotation_matrix, skew, vee

__all__ = [
    "skew",
    "vee",
    "rotation_matrix",
    "angular_velocity",
    "reduce_trig",
    "exact_instant",
    "cross",
    "angular_acceleration",
    "absolute_velocity",
    "absolute_acceleration",
    "acceleration_terms",
    "TERM_NAMES",
]
__version__ = "0.1.0"
