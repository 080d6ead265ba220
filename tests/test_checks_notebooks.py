"""The exercises in their two notebooks: the same statements and givens in both, every check
"not answered yet" in the blank copy (which reveals no answer), "correct" in the solutions,
and no verdict anywhere in the set that blames the answer for a fault of the check."""

from __future__ import annotations

import re

import nbformat
import pytest

from notebook_tools import NOTEBOOKS, notebook_paths
from rotkin import checks

EXERCISE_NB = NOTEBOOKS / "06_exercises.ipynb"
SOLUTIONS_NB = NOTEBOOKS / "solutions" / "06_exercises_solutions.ipynb"
JA_EXERCISE_NB = NOTEBOOKS / "ja" / "06_exercises.ipynb"
JA_SOLUTIONS_NB = NOTEBOOKS / "ja" / "solutions" / "06_exercises_solutions.ipynb"


def cells(path):
    return nbformat.read(path, as_version=4).cells


def tagged(path, prefix):
    return [c.source for c in cells(path) if c.source.startswith(prefix)]


def test_both_notebooks_state_the_same_exercises_with_the_same_givens():
    for prefix in ("## Exercise", "# givens"):
        assert tagged(EXERCISE_NB, prefix) == tagged(SOLUTIONS_NB, prefix), prefix
    titles = tagged(EXERCISE_NB, "## Exercise")
    assert [int(re.match(r"## Exercise (\d+)", t).group(1)) for t in titles] == list(
        checks.EXERCISES
    )


def check_outputs(path):
    found = {}
    for cell in cells(path):
        m = re.fullmatch(r"checks\.exercise_(\d+)\(answer_\1\)", cell.source.strip())
        if m:
            found[int(m.group(1))] = "".join(
                o.get("data", {}).get("text/plain", "") for o in cell.outputs
            )
    return found


def test_the_exercise_notebook_ships_blank_and_reveals_nothing():
    answers = [c.source for c in cells(EXERCISE_NB) if c.source.startswith("answer_")]
    assert answers == [f"answer_{n} = None  # your answer here" for n in checks.EXERCISES]
    outputs = check_outputs(EXERCISE_NB)
    assert sorted(outputs) == list(checks.EXERCISES)
    for number, text in outputs.items():
        assert text.startswith(f"Exercise {number}: not answered yet."), text


def test_the_solutions_notebook_gets_every_check_correct():
    outputs = check_outputs(SOLUTIONS_NB)
    assert sorted(outputs) == list(checks.EXERCISES)
    for number, text in outputs.items():
        assert text.startswith(f"Exercise {number}: correct ✓"), text


@pytest.mark.parametrize(
    "path, start",
    [(JA_EXERCISE_NB, "まだ答えが入力されていない。"), (JA_SOLUTIONS_NB, "正解 ✓")],
    ids=["ja exercises", "ja solutions"],
)
def test_the_japanese_twins_give_japanese_verdicts(path, start):
    """The ja edition's 06 (made by its translator): every stored verdict in Japanese."""
    if not path.exists():
        pytest.skip(f"{path.name} of the ja edition is not made yet")
    outputs = check_outputs(path)
    assert sorted(outputs) == list(checks.EXERCISES)
    for number, text in outputs.items():
        assert text.startswith(f"演習問題 {number}：{start}"), text


def test_no_stored_verdict_anywhere_says_the_check_failed_to_read():
    """The old catch-all said "reading it failed" for its own crashes; none may be left."""
    for path in notebook_paths():
        for cell in nbformat.read(path, as_version=4).cells:
            for output in cell.get("outputs", []):
                text = output.get("text", "") + output.get("data", {}).get("text/plain", "")
                assert "reading it failed" not in text, path.name
                assert "the check itself failed" not in text, path.name
                assert "確認の処理そのものが失敗した" not in text, path.name
