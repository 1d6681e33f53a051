"""The tutorial notebook (docs/tutorial.ipynb) runs from top to bottom and is stored with current outputs.

Issue 16 made the suite run the notebook's code cells in order; issue 38 stores it executed, so a reader on the
web sees its numbers and figure, and this suite runs it again with scripts/execute_tutorial.py (one namespace,
docs/ as the working folder, without the Jupyter stack) and compares every printed number with the stored one.
So neither the code nor the stored outputs can fall behind: after a change that moves a number, store the
outputs again with ``.venv/bin/python scripts/execute_tutorial.py``.
"""

from __future__ import annotations

import base64
import copy
import importlib.util
import os
import sys
from pathlib import Path
from types import ModuleType

import pytest

ROOT = Path(__file__).resolve().parents[1]
NOTEBOOK = ROOT / "docs" / "tutorial.ipynb"
RESTORE = "run `.venv/bin/python scripts/execute_tutorial.py` to store the outputs again"


@pytest.fixture(scope="module")
def ex() -> ModuleType:
    """scripts/execute_tutorial.py as a module."""
    spec = importlib.util.spec_from_file_location("execute_tutorial", ROOT / "scripts" / "execute_tutorial.py")
    assert spec is not None and spec.loader is not None
    mod = importlib.util.module_from_spec(spec)
    sys.modules[spec.name] = mod
    spec.loader.exec_module(mod)
    return mod


def test_tutorial_is_stored_executed(ex) -> None:
    """Every code cell carries its outputs (text and at least one figure, small PNGs), counted in order."""
    nb = ex.load(NOTEBOOK)
    assert nb["nbformat"] == 4
    code = [c for c in nb["cells"] if c["cell_type"] == "code"]
    assert len(code) >= 5
    assert [c["execution_count"] for c in code] == list(range(1, len(code) + 1)), RESTORE
    for c in code:
        assert c["outputs"], f"a code cell has no output: {RESTORE}"
        for o in c["outputs"]:
            assert not (o["output_type"] == "stream" and "Traceback" in "".join(o["text"]))
    pngs = [base64.b64decode(o["data"]["image/png"]) for c in code for o in c["outputs"]
            if "image/png" in o.get("data", {})]
    assert pngs and all(p.startswith(b"\x89PNG\r\n\x1a\n") for p in pngs)
    assert NOTEBOOK.stat().st_size < 1_000_000
    assert ex.dumps(nb) == NOTEBOOK.read_text(encoding="utf-8")  # as the script writes it


def test_tutorial_runs_and_its_stored_outputs_are_current(ex) -> None:
    """A fresh run prints the stored text and numbers (within tolerance) and draws as many figures."""
    cwd = os.getcwd()
    stored = ex.load(NOTEBOOK)
    fresh, ns = ex.execute(stored)
    assert os.getcwd() == cwd
    problems = ex.compare(stored, fresh)
    assert not problems, "the stored tutorial outputs are stale:\n" + "\n".join(problems) + f"\n{RESTORE}"
    assert ns["design"].verdict in ("PASS", "FAIL")
    assert abs(ns["shell"].forces.vertex_z / ns["fem"].forces.vertex_z - 1.0) < 0.01


def _nb(*texts: str, figures: int = 0) -> dict:
    """A notebook of one markdown cell and a code cell per text (its stdout), the last with ``figures`` PNGs."""
    cells: list[dict] = [{"cell_type": "markdown", "metadata": {}, "source": ["# t"]}]
    for t in texts:
        cells.append({"cell_type": "code", "metadata": {}, "source": [], "execution_count": 1,
                      "outputs": [{"output_type": "stream", "name": "stdout", "text": [t]}]})
    cells[-1]["outputs"] += [{"output_type": "display_data", "metadata": {}, "data": {"image/png": "x"}}] * figures
    return {"cells": cells, "nbformat": 4}


def test_compare_catches_stale_numbers_and_ignores_timings(ex) -> None:
    stored = _nb("Base-X (kN)   -1,181.73\nmax |Mv| 11.312\n", "brick 1,352, 0.35 s\nθ1* = 68.18°", figures=1)
    assert ex.compare(stored, copy.deepcopy(stored)) == []
    same = _nb("Base-X (kN) -1,181.73\n max |Mv|    11.312\n", "brick 1,352, 12.7 s\nθ1* = 68.18°", figures=1)
    assert ex.compare(stored, same) == []  # alignment and the timing are not compared
    flip = _nb("Base-X (kN)   −1,181.74\nmax |Mv| 11.311\n", "brick 1,352, 0.35 s\nθ1* = 68.18°", figures=1)
    assert ex.compare(stored, flip) == []  # one unit of the last digit: a rounding flip
    stale = _nb("Base-X (kN)   -1,181.73\nmax |Mv| 11.94\n", "brick 1,352, 0.35 s\nθ1* = 68.20°", figures=1)
    problems = ex.compare(stored, stale)
    assert len(problems) == 2 and "11.94, stored 11.312" in problems[0] and "68.20, stored 68.18" in problems[1]
    assert ex.compare(stored, _nb("Base-X (kN)   -1,181.73\nmax |Mu| 11.312\n", "brick 1,352, 0.35 s\nθ1* = 68.18°",
                                  figures=1))[0].startswith("cell 1: the text differs")
    assert "0 figure(s), stored 1" in ex.compare(stored, _nb("Base-X (kN)   -1,181.73\nmax |Mv| 11.312\n",
                                                             "brick 1,352, 0.35 s\nθ1* = 68.18°"))[0]
    assert ex.numbers("P1 |u| (mm) 8.314, −2,148.77 kN, 1e-3, in 0.35 s") == (
        "P1 |u| (mm) <n>, <n> kN, <n>, in <time>", ["8.314", "−2,148.77", "1e-3"])
