"""The optional ``[fem]`` section of a case file.

Keys (all optional): ``cells`` (per side per quadrant, default 6), ``layers``
(bricks through the thickness, default 1), ``base`` ("plate" | "hinge" | "pin" | "all",
default "all", the paper's; "hinge" needs an even layer count), ``vertex``
("point" | "head", default "point", the paper's), ``column`` (true: a vertex
spring for the column, default false), ``column_size`` (side of the square
column and of its head in m, default 0.5), ``base_zone`` and ``vertex_zone``
(m: the support zones left out of the peak moments; both absent: only the
stacks touching the vertex node). ``model`` ("brick" | "shell", default
"brick").
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from hyparshield._validate import check_int, check_range
from hyparshield.errors import InputError
from hyparshield.structure.fem.supports import BASES, VERTICES, ColumnSpring
from hyparshield.structure.fem.zones import SupportZones

#: the structural models: the SSPbrick solid (METHOD §4.4) or the shell of the mid-surface (the independent check)
MODELS = ("brick", "shell")


@dataclass(frozen=True)
class FemSettings:
    """Validated ``[fem]`` settings (lengths in m)."""

    cells: int = 6
    layers: int = 1
    base: str = "all"
    vertex: str = "point"
    column: bool = False
    column_size: float = 0.5
    base_zone: float | None = None
    vertex_zone: float | None = None
    model: str = "brick"

    def __post_init__(self) -> None:
        check_int("[fem] cells", self.cells, lo=1, hi=100)
        check_int("[fem] layers", self.layers, lo=1, hi=100)
        if self.base not in BASES:
            raise InputError(f"[fem] base = {self.base!r}: allowed values are {', '.join(BASES)}")
        if self.vertex not in VERTICES:
            raise InputError(f"[fem] vertex = {self.vertex!r}: allowed values are {', '.join(VERTICES)}")
        if self.model not in MODELS:
            raise InputError(f"[fem] model = {self.model!r}: allowed values are {', '.join(MODELS)}")
        check_range("[fem] column_size", self.column_size, lo=0.0, lo_inclusive=False, hi=10.0, unit="m")
        for key in ("base_zone", "vertex_zone"):
            v = getattr(self, key)
            if v is not None:
                check_range(f"[fem] {key}", v, lo=0.0, hi=10.0, unit="m")

    def zones(self) -> SupportZones | None:
        """The support zones (m), or None when neither size is given."""
        if self.base_zone is None and self.vertex_zone is None:
            return None
        return SupportZones(base=self.base_zone or 0.0, vertex=self.vertex_zone or 0.0)

    def column_spring(self, E: float) -> ColumnSpring | None:
        """The vertex spring for modulus E (Pa), or None when ``column`` is false."""
        return ColumnSpring.default(E, self.column_size) if self.column else None




def parse_fem_section(raw: dict[str, Any], section: str = "fem") -> FemSettings:
    """Parse the ``[fem]`` table of a case file (registered in ``config.SECTION_PARSERS``)."""
    from hyparshield.config import spec_of, take

    return FemSettings(**take(section, raw, spec_of(FemSettings)))  # keys, types and defaults: the fields
