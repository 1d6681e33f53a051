"""Figure helpers shared by the plot functions: saving without leaving half-written files."""

from __future__ import annotations

from pathlib import Path
from typing import Any

from hyparshield._io import atomic_path
from hyparshield.errors import InputError

_FORMATS = {".png", ".pdf", ".svg"}


def save_figure(fig: Any, path: str | Path, dpi: int = 150) -> Path:
    """Save a matplotlib figure atomically (format from the extension: .png, .pdf, .svg) and close it."""
    import matplotlib.pyplot as plt

    path = Path(path)
    if path.suffix.lower() not in _FORMATS:
        raise InputError(f"figure file {str(path)!r}: the extension must be one of {', '.join(sorted(_FORMATS))}")
    with atomic_path(path) as tmp:
        fig.savefig(tmp, dpi=dpi, bbox_inches="tight", format=path.suffix.lower()[1:])
    plt.close(fig)
    return path


def use_headless_backend() -> None:
    """Select the Agg backend when no display is available (called by the CLI only)."""
    import os

    import matplotlib

    if not os.environ.get("DISPLAY") and matplotlib.get_backend().lower() != "agg":
        matplotlib.use("Agg")
