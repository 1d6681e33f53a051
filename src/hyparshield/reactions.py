"""The support reactions of a panel: one frozen value shared by every route.

Reactions are the forces the supports exert on the whole (full-width) panel,
in N. Vertical components are positive upward; ``base_x`` is negative when
the base resists the water (which pushes toward +x). A negative ``base_z``
means the base edge must be held down: uplift (METHOD §2).

Fields may be floats (one geometry) or numpy arrays (a broadcast batch).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

_COMPONENTS = ("base_x", "base_z", "vertex_z", "half_y")
_LABELS = {
    "base_x": "Base-X",
    "base_z": "Base-Z",
    "vertex_z": "Vertex-Z",
    "half_y": "Half-Panel-Y",
}


def relative_error(value: Any, reference: Any) -> Any:
    """The relative difference value/reference − 1 (dimensionless; 0 where the reference is 0).

    The one convention of hyparshield: positive when the value is larger *in magnitude* than a reference of
    the same sign, whatever the sign of the component (Base-X is negative). So −2150 kN against −2149 kN is
    +0.047 %, the same as 2150 against 2149. Broadcasts over arrays.
    """
    v, r = np.asarray(value, float), np.asarray(reference, float)
    with np.errstate(divide="ignore", invalid="ignore"):
        out = np.where(r != 0.0, v / np.where(r != 0.0, r, 1.0) - 1.0, 0.0)
    return float(out) if out.ndim == 0 else out


def _plain(v: Any) -> Any:
    if isinstance(v, np.ndarray):
        return v.item() if v.ndim == 0 else v.tolist()
    if isinstance(v, np.generic):
        return v.item()
    return v


@dataclass(frozen=True)
class ForceSet:
    """Four reaction components (N): base_x, base_z, vertex_z (support forces), half_y (load)."""

    base_x: Any
    base_z: Any
    vertex_z: Any
    half_y: Any

    def __add__(self, other: ForceSet) -> ForceSet:
        return ForceSet(*(getattr(self, k) + getattr(other, k) for k in _COMPONENTS))

    def to_dict(self) -> dict[str, Any]:
        """Components in N (lists for batches)."""
        return {k: _plain(getattr(self, k)) for k in _COMPONENTS}

    def relative_to(self, reference: ForceSet | dict[str, Any]) -> dict[str, Any]:
        """Each component's :func:`relative_error` against ``reference`` (a ForceSet, Reactions or dict)."""
        get = reference.get if isinstance(reference, dict) else (lambda k: getattr(reference, k))
        return {k: relative_error(getattr(self, k), get(k)) for k in _COMPONENTS}


@dataclass(frozen=True)
class Reactions:
    """Support reactions of the full panel (N) with their hydrostatic and self-weight parts.

    ``method`` names the route that produced them ("analytic", "exact", "fem", ...);
    ``hw`` is the water height above the shield base (m).
    """

    base_x: Any
    base_z: Any
    vertex_z: Any
    half_y: Any
    hydrostatic: ForceSet
    self_weight: ForceSet
    hw: Any
    method: str

    @classmethod
    def from_parts(cls, hydrostatic: ForceSet, self_weight: ForceSet, hw: Any, method: str) -> Reactions:
        """Sum the two parts into the totals."""
        tot = hydrostatic + self_weight
        return cls(tot.base_x, tot.base_z, tot.vertex_z, tot.half_y, hydrostatic, self_weight, hw, method)

    @property
    def uplift(self) -> Any:
        """True where the base must be held down (fb·ẑ < 0)."""
        u = np.asarray(self.base_z) < 0.0
        return bool(u) if u.ndim == 0 else u

    @property
    def totals(self) -> ForceSet:
        """The four total components as a ForceSet."""
        return ForceSet(self.base_x, self.base_z, self.vertex_z, self.half_y)

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready dict: the totals (N), the uplift flag, the two parts, hw (m) and the method."""
        out: dict[str, Any] = {k: _plain(getattr(self, k)) for k in _COMPONENTS}
        out["uplift"] = _plain(self.uplift)
        out["hydrostatic"] = self.hydrostatic.to_dict()
        out["self_weight"] = self.self_weight.to_dict()
        out["hw"] = _plain(self.hw)
        out["method"] = self.method
        return out

    def relative_to(self, reference: ForceSet | Reactions | dict[str, Any]) -> dict[str, Any]:
        """The totals' :func:`relative_error` against ``reference``, per component."""
        return self.totals.relative_to(reference.totals if isinstance(reference, Reactions) else reference)

    def table(self) -> str:
        """A plain-text table in kN (display units)."""
        if np.ndim(self.base_x) != 0:
            return f"Reactions batch of shape {np.shape(self.base_x)} ({self.method})"
        lines = [f"Reactions ({self.method}, hw = {float(self.hw):.3f} m), kN",
                 f"{'component':<14}{'total':>12}{'water':>12}{'self-wt':>12}"]
        for k in _COMPONENTS:
            lines.append(f"{_LABELS[k]:<14}{getattr(self, k) / 1e3:>12.2f}"
                         f"{getattr(self.hydrostatic, k) / 1e3:>12.2f}{getattr(self.self_weight, k) / 1e3:>12.2f}")
        lines.append(f"uplift (Base-Z < 0): {'YES' if self.uplift else 'no'}")
        return "\n".join(lines)

    def __str__(self) -> str:
        return self.table()


COMPONENTS = _COMPONENTS
LABELS = _LABELS
__all__ = ["COMPONENTS", "LABELS", "ForceSet", "Reactions", "relative_error"]
