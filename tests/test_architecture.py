"""The package's layers (docs/architecture.md): every import points down the data flow, never up."""

from __future__ import annotations

import ast
from pathlib import Path

SRC = Path(__file__).resolve().parents[1] / "src" / "hyparshield"
#: layer of each sub-package; the top-level modules are the core (0). Equal ranks of different
#: sub-packages may not import each other (a fluid model knows nothing of the structure).
RANK = {"fluid": 1, "structure": 1, "checks": 2, "app": 3, "cli": 4}
MAX_LINES = 600


def _layer(module: str) -> str:
    parts = module.split(".")
    return parts[1] if len(parts) > 2 and parts[1] in RANK else "core"


def _imports(path: Path) -> set[str]:
    tree = ast.parse(path.read_text(encoding="utf-8"))
    out: set[str] = set()
    for node in ast.walk(tree):  # lazy imports inside functions count too
        if isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
            out.add(node.module)
            if node.module == "hyparshield":  # from hyparshield import x
                out.update(f"hyparshield.{a.name}" for a in node.names)
        elif isinstance(node, ast.Import):
            out.update(a.name for a in node.names)
    return {m for m in out if m == "hyparshield" or m.startswith("hyparshield.")}


def _modules() -> dict[str, Path]:
    return {"hyparshield." + ".".join(p.relative_to(SRC).with_suffix("").parts).removesuffix(".__init__"): p
            for p in SRC.rglob("*.py")}


def test_no_import_points_up_a_layer():
    bad = []
    for mod, path in _modules().items():
        here = _layer(mod)
        for imp in _imports(path):
            there = _layer(imp)
            if imp == "hyparshield" or there in (here, "core"):
                continue
            if RANK.get(there, 0) >= RANK.get(here, 0):
                bad.append(f"{mod} ({here}) imports {imp} ({there})")
    assert not bad, "\n".join(bad)


def test_the_layers_are_packages_and_their_modules_stay_small():
    for name in RANK:
        assert (SRC / name / "__init__.py").is_file()
    big = {m: n for m, p in _modules().items() if (n := len(p.read_text(encoding="utf-8").splitlines())) > MAX_LINES}
    assert not big, big
