"""Execute the tutorial notebook and store it with its outputs, or check the stored outputs (issue 38).

    .venv/bin/python scripts/execute_tutorial.py            # run every cell, store the outputs in place
    .venv/bin/python scripts/execute_tutorial.py --check    # run, compare with the stored outputs, store nothing

The code cells run in order in one namespace with docs/ as the working folder, an 80-column terminal and
matplotlib's default style, as a Jupyter kernel runs a notebook, but without the Jupyter stack (which the project
does not otherwise need): what a cell prints becomes a stream output, the value of a last bare expression an
execute_result, and every matplotlib figure open at a cell's end a PNG display_data (at :data:`DPI`), as
IPython's inline backend shows them. A cell that raises stops the run with the cell's number and nothing is
written. The notebook's cells, ids and metadata are kept; only the outputs and execution counts are replaced.

:func:`compare` is what tests/test_tutorial.py uses: the text outputs of each cell must read the same with every
number replaced by a placeholder (white space aside: alignment, line wrapping), and the numbers must agree within
a relative tolerance (or one unit of their last printed digit, a rounding flip); numbers followed by a time unit
(s, ms, min) are timings and not compared; each cell must show as many figures.
"""

from __future__ import annotations

import argparse
import ast
import base64
import contextlib
import copy
import io
import json
import math
import os
import re
import sys
import traceback
from collections.abc import Iterator
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parents[1]
NOTEBOOK = ROOT / "docs" / "tutorial.ipynb"

#: resolution of the stored figures (dots per inch): small files, readable on the web
DPI = 100

#: a number as printed: optional sign (also U+2212), thousands commas, decimals, exponent
_NUMBER = r"[-+\u2212]?(?:\d{1,3}(?:,\d{3})+|\d+)(?:\.\d+)?(?:[eE][-+]?\d+)?"
_NUMBER_RE = re.compile(rf"(?<![\w.]){_NUMBER}")
#: a timing: a number followed by a time unit (not compared)
_TIMING_RE = re.compile(rf"(?<![\w.]){_NUMBER}\s*(?:ms|s|min)\b")


def _lines(text: str) -> list[str]:
    """Text as nbformat stores it: a list of lines, each but the last with its newline."""
    return text.splitlines(keepends=True)


def _stream(name: str, text: str) -> dict[str, Any]:
    return {"name": name, "output_type": "stream", "text": _lines(text)}


def _figures() -> list[dict[str, Any]]:
    """Every open matplotlib figure as a PNG display_data output (then closed)."""
    import matplotlib.pyplot as plt

    out = []
    for num in plt.get_fignums():
        fig = plt.figure(num)
        buf = io.BytesIO()
        fig.savefig(buf, format="png", dpi=DPI, bbox_inches="tight", metadata={"Software": None})
        w, h = fig.get_size_inches() * fig.dpi
        out.append({"data": {"image/png": base64.b64encode(buf.getvalue()).decode("ascii"),
                             "text/plain": [f"<Figure size {w:g}x{h:g} with {len(fig.axes)} Axes>"]},
                    "metadata": {}, "output_type": "display_data"})
    plt.close("all")
    return out


@contextlib.contextmanager
def _working_folder(path: Path) -> Iterator[None]:
    """Run in ``path`` with an 80-column terminal (COLUMNS, LINES), whoever runs it and wherever."""
    old, env = Path.cwd(), {k: os.environ.get(k) for k in ("COLUMNS", "LINES")}
    os.chdir(path)
    os.environ.update(COLUMNS="80", LINES="24")
    try:
        yield
    finally:
        os.chdir(old)
        for k, v in env.items():
            if v is None:
                os.environ.pop(k, None)
            else:
                os.environ[k] = v


def _run_cell(src: str, name: str, ns: dict[str, Any]) -> tuple[str, str, Any]:
    """Run one cell's source in ``ns``: (stdout, stderr, value of a last bare expression or None)."""
    tree = ast.parse(src, filename=name)
    last = tree.body.pop() if tree.body and isinstance(tree.body[-1], ast.Expr) else None
    out, err = io.StringIO(), io.StringIO()
    value = None
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        exec(compile(tree, name, "exec"), ns)
        if last is not None:
            value = eval(compile(ast.Expression(last.value), name, "eval"), ns)
    return out.getvalue(), err.getvalue(), value


def execute(nb: dict[str, Any], cwd: Path | None = None) -> tuple[dict[str, Any], dict[str, Any]]:
    """Run the notebook ``nb`` (nbformat 4, as a dict): (a copy with fresh outputs, the cells' namespace).

    ``cwd`` is the working folder of the run (default: the notebook's folder, docs/). Raises
    RuntimeError naming the cell when a cell raises.
    """
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    plt.close("all")
    nb = copy.deepcopy(nb)
    ns: dict[str, Any] = {"__name__": "__tutorial__"}
    count = 0
    with _working_folder(NOTEBOOK.parent if cwd is None else cwd), matplotlib.rc_context():
        matplotlib.rcdefaults()  # matplotlib's own style, not a matplotlibrc of whoever runs it (restored after)
        for i, cell in enumerate(nb["cells"]):
            if cell["cell_type"] != "code":
                continue
            count += 1
            try:
                stdout, stderr, value = _run_cell("".join(cell["source"]), f"{NOTEBOOK.name} cell {i}", ns)
            except Exception as exc:
                raise RuntimeError(f"tutorial cell {i} failed: {type(exc).__name__}: {exc}\n"
                                   f"{traceback.format_exc()}") from exc
            outputs: list[dict[str, Any]] = []
            if stdout:
                outputs.append(_stream("stdout", stdout))
            if stderr:
                outputs.append(_stream("stderr", stderr))
            if value is not None:
                outputs.append({"data": {"text/plain": _lines(repr(value))}, "execution_count": count,
                                "metadata": {}, "output_type": "execute_result"})
            outputs += _figures()
            cell["execution_count"] = count
            cell["outputs"] = outputs
    return nb, ns


def _text(cell: dict[str, Any]) -> str:
    """The compared text of a code cell: its stdout and execute_result text, in order."""
    parts = []
    for o in cell.get("outputs", []):
        if o["output_type"] == "stream" and o["name"] == "stdout":
            parts.append("".join(o["text"]))
        elif o["output_type"] == "execute_result":
            parts.append("".join(o["data"].get("text/plain", "")))
    return "".join(parts)


def numbers(text: str) -> tuple[str, list[str]]:
    """``text`` with timings and numbers replaced by placeholders and its white space (column alignment,
    line wrapping) made single spaces, and the numbers as printed."""
    text = _TIMING_RE.sub("<time>", text)
    return " ".join(_NUMBER_RE.sub("<n>", text).split()), _NUMBER_RE.findall(text)


def _value(s: str) -> float:
    return float(s.replace(",", "").replace("\u2212", "-"))


def _unit(s: str) -> float:
    """One unit of the last printed digit of the number ``s`` (0.01 for '3.14', 1 for '1,003')."""
    mant, _, exp = s.lower().partition("e")
    decimals = len(mant.split(".")[1]) if "." in mant else 0
    return 10.0 ** (-decimals + (int(exp) if exp else 0))


def compare(stored: dict[str, Any], fresh: dict[str, Any], rtol: float = 1e-6) -> list[str]:
    """Where the fresh run's outputs differ from the stored ones (empty: they agree).

    Per code cell: the same text with numbers and timings masked, the same count of numbers, each
    within ``rtol`` relative or one unit of the stored number's last printed digit, and as many
    figures (PNG outputs).
    """
    problems = []
    cells = [(i, c) for i, c in enumerate(stored["cells"]) if c["cell_type"] == "code"]
    new = [c for c in fresh["cells"] if c["cell_type"] == "code"]
    if len(cells) != len(new):
        return [f"{len(cells)} code cells stored, {len(new)} run"]
    for (i, a), b in zip(cells, new, strict=True):
        (ta, na), (tb, nb_) = numbers(_text(a)), numbers(_text(b))
        if ta != tb:
            problems.append(f"cell {i}: the text differs:\n--- stored\n{ta}\n--- fresh\n{tb}")
            continue
        where = [ln.strip() for ln in _TIMING_RE.sub("<time>", _text(b)).splitlines()
                 for _ in _NUMBER_RE.findall(ln)]  # the fresh line of each number
        for k, (x, y) in enumerate(zip(na, nb_, strict=True)):
            vx, vy = _value(x), _value(y)
            if not (math.isclose(vx, vy, rel_tol=rtol) or abs(vx - vy) <= _unit(x) * (1 + 1e-9)):
                problems.append(f"cell {i}: number {k + 1} is {y}, stored {x}, in: {where[k]}")
        pa = sum("image/png" in o.get("data", {}) for o in a.get("outputs", []))
        pb = sum("image/png" in o.get("data", {}) for o in b.get("outputs", []))
        if pa != pb:
            problems.append(f"cell {i}: {pb} figure(s), stored {pa}")
    return problems


def load(path: Path = NOTEBOOK) -> dict[str, Any]:
    """The notebook at ``path`` as a dict."""
    return json.loads(path.read_text(encoding="utf-8"))


def dumps(nb: dict[str, Any]) -> str:
    """The notebook as Jupyter writes it (indent 1, UTF-8 text, a final newline)."""
    return json.dumps(nb, indent=1, ensure_ascii=False) + "\n"


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description="Execute docs/tutorial.ipynb and store its outputs (or --check them).")
    ap.add_argument("notebook", nargs="?", type=Path, default=NOTEBOOK, help="the notebook (default: %(default)s)")
    ap.add_argument("--check", action="store_true", help="compare a fresh run with the stored outputs; write nothing")
    args = ap.parse_args(argv)
    stored = load(args.notebook)
    try:
        fresh, _ = execute(stored, cwd=args.notebook.resolve().parent)
    except RuntimeError as exc:
        print(f"error: {exc}\nnothing written", file=sys.stderr)
        return 1
    if args.check:
        problems = compare(stored, fresh)
        for p in problems:
            print(p, file=sys.stderr)
        print(f"{args.notebook}: " + ("the stored outputs are current" if not problems else
                                      f"{len(problems)} difference(s); run scripts/execute_tutorial.py to store"))
        return 1 if problems else 0
    tmp = args.notebook.with_name(f".{args.notebook.name}.tmp")
    tmp.write_text(dumps(fresh), encoding="utf-8")
    os.replace(tmp, args.notebook)
    size = args.notebook.stat().st_size
    figures = sum("image/png" in o.get("data", {}) for c in fresh["cells"] for o in c.get("outputs", []))
    print(f"wrote {args.notebook}: {sum(c['cell_type'] == 'code' for c in fresh['cells'])} code cells run, "
          f"{figures} figure(s), {size / 1024:.0f} kB")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
