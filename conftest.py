"""Set-up for every run of pytest from the repository root, whatever it collects (the whole
suite, or one notebook: `pytest -n 0 notebooks/04_moving_frames.ipynb`). Fixtures for the
unit tests live in tests/conftest.py.

* nbval starts each notebook's kernel from this process's environment: a fixed hash seed
  makes set iteration the same in every run, and matplotlib draws without a screen.
* hypothesis runs with no deadline (a slow example on a loaded 2-core machine is not a
  failure; timings live in tests/benchmarks/), and under CI derandomized, so a CI failure
  can be reproduced with ``CI=true pytest ...``.
* nbval compares every output a reader sees, PNG and JPEG images included (nbval leaves
  them out unless run with --nbdime, which does not work here). The stored outputs are
  byte-deterministic, so a changed colour, label or figure in rotkin without regenerated
  notebooks fails the cell that shows it.
"""

import os

from hypothesis import settings
from nbval.plugin import IPyNbFile

os.environ["PYTHONHASHSEED"] = "0"
os.environ.setdefault("MPLBACKEND", "module://matplotlib_inline.backend_inline")

settings.register_profile("suite", deadline=None)
settings.register_profile("ci", deadline=None, derandomize=True)
settings.load_profile("ci" if os.environ.get("CI") else "suite")

#: the MIME types nbval leaves out of its comparison by default
IMAGES = ("image/png", "image/jpeg")
_nbval_init = IPyNbFile.__init__


def _compare_images_too(self, *args, **kwargs):
    _nbval_init(self, *args, **kwargs)
    self.skip_compare = tuple(k for k in self.skip_compare if k not in IMAGES)


IPyNbFile.__init__ = _compare_images_too
