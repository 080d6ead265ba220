"""rotkin.tables: one rule for numbers, a Markdown display with its plain-text twin, and
every bad argument refused by name."""

from fractions import Fraction

import numpy as np
import pytest

from rotkin.tables import Table, table


def test_numbers_are_written_to_their_significant_figures():
    t = table(["x"], [[1 / 3], [np.float64(-0.0)], [7], ["text"], [Fraction(1, 4)]], digits=3)
    assert [row[0] for row in t.rows] == ["0.333", "0", "7", "text", "0.25"]


def test_markdown_and_plain_text_show_the_same_table():
    t = Table(["term", "|a| (m/s²)"], [["Coriolis", 6.0]], caption="at t = 0")
    assert t._repr_markdown_().splitlines() == [
        "at t = 0",
        "",
        "| term | \\|a\\| (m/s²) |",
        "| --- | --- |",
        "| Coriolis | 6 |",
    ]
    assert repr(t).splitlines()[0] == "at t = 0" and "Coriolis | 6" in repr(t)


@pytest.mark.parametrize(
    ("kwargs", "error", "match"),
    [
        ({"header": "ab", "rows": []}, TypeError, "Table: header must be a sequence of str"),
        ({"header": ["a"], "rows": [[1, 2]]}, ValueError, "Table: rows has a row 0 of 2 cells"),
        ({"header": ["a"], "rows": [], "digits": 0}, ValueError, "Table: digits must be"),
        ({"header": ["a"], "rows": [], "digits": True}, ValueError, "Table: digits must be"),
        ({"header": ["a"], "rows": [], "caption": 3}, TypeError, "Table: caption must be a str"),
    ],
)
def test_bad_arguments_are_refused_by_name(kwargs, error, match):
    with pytest.raises(error, match=match):
        table(**kwargs)
