"""Shared test set-up.

nbval starts each notebook's kernel from this process's environment, so fixing the hash
seed here makes set iteration (and anything that depends on it) the same in every run, and
matplotlib is told to draw without a screen.

The ``nb`` fixture gives each stored notebook of the set in turn, for the tests that read
notebooks without running them (hygiene, slides).
"""

import os

import nbformat
import pytest

from notebook_tools import NOTEBOOKS, notebook_paths

os.environ["PYTHONHASHSEED"] = "0"
os.environ.setdefault("MPLBACKEND", "module://matplotlib_inline.backend_inline")

NOTEBOOK_PATHS = notebook_paths()


@pytest.fixture(params=NOTEBOOK_PATHS, ids=[str(p.relative_to(NOTEBOOKS)) for p in NOTEBOOK_PATHS])
def nb(request):
    """One stored notebook of the set, as read from disk (outputs included)."""
    return nbformat.read(request.param, as_version=4)
