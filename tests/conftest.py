"""Shared test set-up.

nbval starts each notebook's kernel from this process's environment, so fixing the hash
seed here makes set iteration (and anything that depends on it) the same in every run, and
matplotlib is told to draw without a screen.
"""

import os

os.environ["PYTHONHASHSEED"] = "0"
os.environ.setdefault("MPLBACKEND", "module://matplotlib_inline.backend_inline")
