"""What the notebook tests and the regeneration script share: where the notebooks are, and
how to execute one exactly as the stored outputs were made."""

from __future__ import annotations

import os
import subprocess
from pathlib import Path

import nbformat

ROOT = Path(__file__).resolve().parent.parent
NOTEBOOKS = ROOT / "notebooks"

#: the environment every notebook kernel runs with, in the tests and when regenerating
KERNEL_ENV = {"PYTHONHASHSEED": "0", "MPLBACKEND": "module://matplotlib_inline.backend_inline"}


def notebook_paths() -> list[Path]:
    """Every notebook of the set, in order (solutions included, checkpoints excluded)."""
    return sorted(p for p in NOTEBOOKS.rglob("*.ipynb") if ".ipynb_checkpoints" not in p.parts)


def execute(path: Path, timeout: int = 600) -> nbformat.NotebookNode:
    """Run a notebook top to bottom in a fresh python3 kernel and return it with outputs.

    No timing metadata is recorded, so running twice gives the same bytes.
    """
    from nbclient import NotebookClient

    nb = nbformat.read(path, as_version=4)
    for name, value in KERNEL_ENV.items():
        os.environ[name] = value
    client = NotebookClient(
        nb,
        timeout=timeout,
        kernel_name="python3",
        record_timing=False,
        # a cell's prints can reach the client in pieces split at random points; merged,
        # the stored text is the same in every run
        coalesce_streams=True,
        resources={"metadata": {"path": str(path.parent)}},
    )
    # the kernel process's own stderr carries only start-up noise (ipykernel warns that it runs
    # over TCP); what cells write to stderr comes back through the client and is stored
    client.execute(stderr=subprocess.DEVNULL)
    drop_live_widgets(nb)
    nb.metadata["kernelspec"] = {
        "display_name": "Python 3 (ipykernel)",
        "language": "python",
        "name": "python3",
    }
    return nb


def to_text(nb: nbformat.NotebookNode) -> str:
    """The notebook as the bytes it is stored with (nbformat's own layout, final newline)."""
    return nbformat.writes(nb) + "\n"


#: the MIME type of a live ipywidgets view; its model_id is a fresh random UUID each run
WIDGET_VIEW = "application/vnd.jupyter.widget-view+json"


def drop_live_widgets(nb: nbformat.NotebookNode) -> nbformat.NotebookNode:
    """Remove what only a running kernel can use, so that two runs give the same bytes.

    A displayed widget stores a view whose ``model_id`` is random, and the client saves
    every widget model's state (random ids again) in ``metadata.widgets``. Neither can
    work without the kernel that made them: opened later, JupyterLab would show "Error
    displaying widget: model not found". So the view is dropped from each output and the
    saved state from the metadata; what the output also carries stays (the explorer of
    notebook 05 puts a PNG of its first frame and a fixed text beside its view), which is
    what a reader sees before running the cell, and what nbval compares (nbval ignores
    widget views anyway). Running the cell brings the live widget back.
    """
    nb.metadata.pop("widgets", None)
    for cell in nb.cells:
        for output in cell.get("outputs", []):
            output.get("data", {}).pop(WIDGET_VIEW, None)
    return nb
