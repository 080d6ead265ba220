"""Shared fixtures and data of the unit tests.

``VALID`` (a valid call of each public vector function, by argument name) is shared by
tests/test_inputs.py, which spoils each argument in turn, and tests/test_reliability.py,
which feeds hypothesis' garbage in its place; ``BOAT_NOTE`` (the note's boat and radar data)
by the tests of rotkin.boat, rotkin.termcharts and rotkin.topview, with the fixtures
``scene`` (that boat at t = 0) and ``ax`` (a fresh Axes).

The ``nb`` fixture gives each stored notebook of the set in turn, for the tests that read
notebooks without running them (hygiene, slides).

The environment, hypothesis' profile and nbval's comparison are set in the root conftest.py.
"""

import math

import nbformat
import numpy as np
import pytest

from notebook_tools import NOTEBOOKS, notebook_paths

V = [1.0, 2.0, 3.0]
ZERO = [0.0, 0.0, 0.0]

# function -> its valid arguments by name (positional order); each is then spoilt in turn
VALID = {
    "skew": {"w": V},
    "vee": {"W": np.array([[0.0, -3.0, 2.0], [3.0, 0.0, -1.0], [-2.0, 1.0, 0.0]])},  # skew(V)
    "rotation_matrix": {"axis": V, "angle": 0.5},
    "cross": {"a": V, "b": [0.0, 1.0, 0.0]},
    "angular_acceleration": {
        "Omega": V,
        "Omega_dot": ZERO,
        "omega_rel": [0.0, 0.0, 1.0],
        "omega_rel_dot": ZERO,
    },
    "absolute_velocity": {"r": V, "v_rel": ZERO, "omega": [0, 0, 1.0], "v_origin": ZERO},
    "absolute_acceleration": {
        "r": V,
        "v_rel": ZERO,
        "a_rel": ZERO,
        "omega": [0, 0, 1.0],
        "alpha": ZERO,
        "a_origin": ZERO,
    },
}
VALID["acceleration_terms"] = VALID["absolute_acceleration"]  # the same arguments


#: the note's worked example (section 6): the boat's speed (m/s) and turn rate (rad/s), and
#: the radar's data for the helicopter on the boat's axes (m, m/s, m/s^2)
BOAT_NOTE = {
    "speed": 15.0,
    "turn_rate": 5 * math.pi / 180,
    "r_AB": [420.0, -212.0, 236.2],
    "v_rel": [-53.5, -6.6, 2.0],
    "a_rel": [0.4, 13.0, -0.2],
}


@pytest.fixture
def scene():
    """The note's boat and helicopter at t = 0 (rotkin.boat.boat_scene of BOAT_NOTE)."""
    from rotkin.boat import boat_scene

    return boat_scene(**BOAT_NOTE)


@pytest.fixture
def ax():
    """A fresh 2D matplotlib Axes outside pyplot (nothing to close)."""
    from matplotlib.figure import Figure

    return Figure().subplots()


NOTEBOOK_PATHS = notebook_paths()


@pytest.fixture(params=NOTEBOOK_PATHS, ids=[str(p.relative_to(NOTEBOOKS)) for p in NOTEBOOK_PATHS])
def nb(request):
    """One stored notebook of the set, as read from disk (outputs included)."""
    return nbformat.read(request.param, as_version=4)
