"""Tables for the notebooks: one rich display instead of a cell of f-string columns.

A :class:`Table` shows as a Markdown table in JupyterLab, RISE and the book (its
``_repr_markdown_``), and as aligned plain text where there is no renderer (its
``__repr__``, the ``text/plain`` twin that nbval compares). Numbers are formatted by one
rule, ``digits`` significant figures, so a notebook states no number it did not compute.
Formatting only: nothing is drawn, and no matplotlib is needed. Bad input is refused like
everywhere in rotkin, by rotkin._inputs, naming the argument.
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from numbers import Number

from ._inputs import refuse

__all__ = ["Table", "table"]


def _cell(value, digits: int) -> str:
    if isinstance(value, str):
        return value
    if isinstance(value, bool) or not isinstance(value, Number):
        return str(value)
    if isinstance(value, int):
        return str(value)
    try:
        number = float(value)
    except TypeError:  # a complex number or a sympy expression: its own text
        return str(value)
    text = f"{number:.{digits}g}"
    return "0" if text == "-0" else text


class Table:
    """A table of rows under a header, displayed as Markdown, with a plain-text twin.

    Parameters
    ----------
    header : sequence of str
        The column titles.
    rows : iterable of sequences
        One sequence per row, as long as ``header``; strings stay as they are, numbers
        are written to ``digits`` significant figures, anything else by its ``str``.
    digits : int, optional
        Significant figures of each number (default 4).
    caption : str, optional
        A line shown above the table.

    Examples
    --------
    >>> Table(["term", "|a| (m/s²)"], [["Coriolis", 6.0], ["centripetal", 18.0]])
    term        | |a| (m/s²)
    ----------- | ----------
    Coriolis    | 6
    centripetal | 18
    """

    def __init__(self, header: Sequence[str], rows: Iterable[Sequence], *, digits=4, caption=""):
        if isinstance(header, str) or not all(isinstance(h, str) for h in header):
            raise refuse("Table", "header", "must be a sequence of str", TypeError)
        if not isinstance(digits, int) or isinstance(digits, bool) or digits < 1:
            raise refuse("Table", "digits", f"must be a positive int; got {digits!r}")
        if not isinstance(caption, str):
            raise refuse("Table", "caption", f"must be a str; got {caption!r}", TypeError)
        self.header = list(header)
        self.rows = [[_cell(v, digits) for v in row] for row in rows]
        for n, row in enumerate(self.rows):
            if len(row) != len(self.header):
                raise refuse(
                    "Table",
                    "rows",
                    f"has a row {n} of {len(row)} cells; the header has {len(self.header)}",
                )
        self.caption = caption

    def _widths(self) -> list[int]:
        return [max(len(r[k]) for r in [self.header, *self.rows]) for k in range(len(self.header))]

    def __repr__(self) -> str:
        widths = self._widths()

        def line(cells):
            return " | ".join(c.ljust(w) for c, w in zip(cells, widths, strict=True)).rstrip()

        lines = [self.caption] if self.caption else []
        lines += [line(self.header), " | ".join("-" * w for w in widths)]
        lines += [line(r) for r in self.rows]
        return "\n".join(lines)

    def _repr_markdown_(self) -> str:
        def line(cells):
            return "| " + " | ".join(c.replace("|", "\\|") for c in cells) + " |"

        lines = [self.caption, ""] if self.caption else []
        lines += [line(self.header), "|" + " --- |" * len(self.header)]
        lines += [line(r) for r in self.rows]
        return "\n".join(lines)


def table(header: Sequence[str], rows: Iterable[Sequence], *, digits=4, caption="") -> Table:
    """The :class:`Table` of ``rows`` under ``header`` (see :class:`Table`).

    Examples
    --------
    >>> print(table(["t (s)", "x (m)"], [[0, 0.0], [1, 14.99]]))
    t (s) | x (m)
    ----- | -----
    0     | 0
    1     | 14.99
    """
    return Table(header, rows, digits=digits, caption=caption)
