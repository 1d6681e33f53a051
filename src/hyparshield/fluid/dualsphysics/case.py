"""Writing a DualSPHysics case of the validation tank (see the package docstring)."""


from __future__ import annotations

import json
import math
import re
import xml.etree.ElementTree as ET
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from hyparshield._io import write_text_atomic
from hyparshield._validate import check_int, check_range
from hyparshield.cells import CellGrid, cell_grid
from hyparshield.errors import InputError, InputTypeError
from hyparshield.fluid.sph.settings import SphSettings
from hyparshield.geometry import Panel, panel_points, shield_points

FLUIDCOUNT = 9  #: <mkconfig fluidcount>, DualSPHysics' default
MK_OFFSET = FLUIDCOUNT + 1  #: absolute Mk = mkbound + MK_OFFSET
MKBOUND_TANK = 0  #: mkbound of the tank walls and the seal under the shield base
MKBOUND_FIRST = 1  #: default mkbound of cell 0
MK_FIRST = MKBOUND_FIRST + MK_OFFSET  #: default absolute Mk of cell 0 (what ComputeForces -onlymk takes)
FORCE_FILE = "Cell_mk{mk:04d}"  #: ComputeForces -savecsv name per cell (".csv" is appended by ComputeForces)
_MK_IN_NAME = re.compile(r"mk[_\-]?(\d+)", re.IGNORECASE)


def cell_mk(cell_id: Any, mk_first: int = MK_FIRST) -> Any:
    """Absolute DualSPHysics Mk of cell ``cell_id`` (int or array): mk_first + cell_id."""
    return mk_first + np.asarray(cell_id) if np.ndim(cell_id) else mk_first + int(cell_id)


def _f(v: float) -> str:
    """Number format for the XML: 10 significant digits (sub-nanometre for these sizes), no "-0"."""
    t = f"{float(v):.10g}"
    return "0" if t in ("0", "-0") else t


def _xyz(parent: ET.Element, tag: str, p: Sequence[float]) -> ET.Element:
    return ET.SubElement(parent, tag, x=_f(p[0]), y=_f(p[1]), z=_f(p[2]))


# ----------------------------------------------------------------------------
# Geometry helpers
# ----------------------------------------------------------------------------
def boundary_layers(settings: SphSettings) -> int:
    """Number L of dp offsets behind a surface so that L·dp ≥ 2hs (the kernel support)."""
    return max(1, math.ceil(2.0 * settings.hs / settings.dp - 1e-9))


def _inward_normals(panel: Panel, s1: np.ndarray, s2: np.ndarray, x0: Any) -> np.ndarray:
    """Unit normals of the shield at (s1, s2) pointing into the panel (away from the water).

    Central differences over the whole-panel parametrisation (clamped at the
    edges), so that points on the spines get the mean of both sides' normals
    and neighbouring cells share their offset corners.
    """
    eps = 1e-6
    lo1, hi1 = np.clip(s1 - eps, -1, 1), np.clip(s1 + eps, -1, 1)
    lo2, hi2 = np.clip(s2 - eps, 0, 2), np.clip(s2 + eps, 0, 2)
    t1 = panel_points(panel, hi1, s2, 0.0, x0) - panel_points(panel, lo1, s2, 0.0, x0)
    t2 = panel_points(panel, s1, hi2, 0.0, x0) - panel_points(panel, s1, lo2, 0.0, x0)
    n = np.cross(t1, t2)
    n /= np.linalg.norm(n, axis=-1, keepdims=True)
    return n * np.where(n[..., 0] < 0, -1.0, 1.0)[..., None]  # the water lies at smaller x


def cell_quads(panel: Panel, grid: CellGrid, x0: Any, sub: int) -> tuple[np.ndarray, np.ndarray]:
    """Sub-quads of every cell on the shield and the inward normals at their corners.

    Returns ``(points, normals)`` of shape (E, sub², 4, 3): each cell split into
    sub × sub quads in (λ1, λ2), corners in the order of :class:`CellGrid`.
    """
    t = np.linspace(0.0, 1.0, sub + 1)
    a, b = t[:-1], t[1:]
    u0, v0 = (m.ravel() for m in np.meshgrid(a, a, indexing="ij"))
    u1, v1 = (m.ravel() for m in np.meshgrid(b, b, indexing="ij"))
    fu = np.stack([u0, u1, u1, u0], axis=1)  # (sub², 4) fractions across the cell in λ1
    fv = np.stack([v0, v0, v1, v1], axis=1)
    l1 = grid.lam1[:, :1, None] + (grid.lam1[:, 1:, None] - grid.lam1[:, :1, None]) * fu[None]
    l2 = grid.lam2[:, :1, None] + (grid.lam2[:, 1:, None] - grid.lam2[:, :1, None]) * fv[None]
    pts = np.empty((*l1.shape, 3))
    for beta in (1, 2):
        m = grid.beta == beta
        pts[m] = shield_points(panel, l1[m], l2[m], beta, grid.side[m][:, None, None], x0)
    s1 = grid.side[:, None, None] * l1
    s2 = np.where(grid.beta[:, None, None] == 2, 1.0 + l2, l2)
    return pts, _inward_normals(panel, s1, s2, x0)


# ----------------------------------------------------------------------------
# Writer
# ----------------------------------------------------------------------------
@dataclass(frozen=True)
class WrittenCase:
    """What :func:`write_case` wrote (paths) and the numbering it used."""

    xml: Path
    script: Path
    manifest: Path
    n: int
    mk_first: int  #: absolute Mk of cell 0
    mks: tuple[int, ...]  #: absolute Mk of every cell, by cell id
    layers: int  #: particle layers of each cell (the shield plus the layers behind it, dp apart)
    sub: int  #: quads per cell side
    n_quads: int  #: drawquadri commands for the shield


def _check_inputs(panel: Panel, hw: float, grid: CellGrid, s: SphSettings, box: tuple[float, float, float],
                  x0: tuple[float, float, float]) -> None:
    check_range("water.hw", float(hw), lo=0.0, lo_inclusive=False, unit="m")
    c = grid.corners
    edges = np.linalg.norm(c - np.roll(c, -1, axis=1), axis=-1)
    shortest = float(edges.min())
    if s.dp > shortest:
        raise InputError(f"[sph] dp = {s.dp:g} m is larger than the shortest cell edge {shortest:.4g} m "
                         f"at {grid.n} cells per quadrant: use a smaller dp or fewer cells")
    if abs(box[1] - 2.0 * panel.c) > 1e-9 * max(1.0, panel.c):
        raise InputError(f"[sph] box width = {box[1]:g} m must equal 2c = {2 * panel.c:g} m "
                         "(the panel spans the full tank width)")
    if x0[0] < 2.0 * s.dp:
        raise InputError(f"[sph] x0 = {x0[0]:g} m must leave water between the front wall and the shield base: "
                         f"need x0 ≥ 2 dp = {2 * s.dp:g} m")
    if float(c[..., 0].max()) + boundary_layers(s) * s.dp >= box[0]:
        raise InputError(f"[sph] box length = {box[0]:g} m is too short for the panel "
                         f"(it reaches x = {float(c[..., 0].max()):.3g} m plus its boundary layers)")
    top = float(c[..., 2].max())
    z_w = x0[2] + panel.tpe * math.cos(panel.theta_star) + hw
    if z_w >= top:
        raise InputError(f"water.hw = {hw:g} m puts the free surface at z = {z_w:.4g} m, at or above the top "
                         f"of the shield (z = {top:.4g} m): the water would spill behind the panel")
    if z_w >= box[2]:
        raise InputError(f"water.hw = {hw:g} m puts the free surface above the tank height {box[2]:g} m")


def _constants(cdef: ET.Element, s: SphSettings, rho_w: float, g: float) -> None:
    """<constantsdef>: gravity, density, equation of state and smoothing (DualSPHysics' names)."""
    k = ET.SubElement(cdef, "constantsdef")
    _xyz(k, "gravity", (0.0, 0.0, -float(g)))
    ET.SubElement(k, "rhop0", value=_f(rho_w))
    ET.SubElement(k, "rhopgradient", value="2")  # hydrostatic initial density (water column)
    ET.SubElement(k, "hswl", value="0", auto="true")
    ET.SubElement(k, "gamma", value=_f(s.gamma))
    ET.SubElement(k, "speedsystem", value="0", auto="true")  # sqrt(g·hswl)
    ET.SubElement(k, "coefsound", value=_f(s.coefsound))
    ET.SubElement(k, "speedsound", value="0", auto="true")
    ET.SubElement(k, "coefh", value=_f(s.coefh))  # hs = coefh·sqrt(3 dp²)
    ET.SubElement(k, "cflnumber", value=_f(s.cfl))


def _definition(geo: ET.Element, dp: float, box: tuple[float, float, float], t: float, z_w: float) -> None:
    """<definition>: the lattice GenCase lays every particle on, and the domain around the tank."""
    length, width, height = box
    c = width / 2.0
    d = ET.SubElement(geo, "definition", dp=_f(dp), units_comment="metres (m)")
    pad = t + 2.0 * dp
    # lattice: planes at x = 0 (front wall) and y = 0, and a z plane at z_w − dp/2 (the centre of the top fluid
    # layer, so the water fills to z_w); pointmin lies on the same lattice (GenCase 5.0 anchors it there)
    zref = z_w - 0.5 * dp - dp * math.floor((z_w - 0.5 * dp) / dp)
    # y: floor(2c/dp) lattice points centred between the side walls (faces at y = ±c), dp/2 or more from them,
    # so the water fills the panel's width (the walls' first layer lies beyond ±c)
    ylo = -c + 0.5 * (width - math.floor(width / dp + 1e-9) * dp) + 0.5 * dp
    yref = ylo - dp * math.floor(ylo / dp)
    _xyz(d, "pointref", (0.0, yref, zref))
    _xyz(d, "pointmin", (-dp * math.ceil(pad / dp - 1e-9), yref - dp * math.ceil((yref + c + pad) / dp - 1e-9),
                         zref - dp * math.ceil((zref + pad) / dp - 1e-9)))
    _xyz(d, "pointmax", (length + pad, c + pad, height + dp))


def _draw_shield(ml: ET.Element, panel: Panel, grid: CellGrid, x0: tuple[float, ...], sub: int,
                 offsets: np.ndarray, mkbound_first: int) -> int:
    """The shield's cells, one mkbound each, drawn as layers of quads into the panel; returns the quad count."""
    # the shield: one mkbound per cell, L + 1 layers of quads into the panel
    pts, nrm = cell_quads(panel, grid, x0, sub)
    n_quads = 0
    for i in range(grid.size):
        ml.append(ET.Comment(f" cell {i}: quadrant {grid.quadrant[i]} i1 {grid.i1[i]} i2 {grid.i2[i]} "
                             f"lam1 {grid.lam1[i, 0]:g}-{grid.lam1[i, 1]:g} lam2 {grid.lam2[i, 0]:g}-"
                             f"{grid.lam2[i, 1]:g}, Mk {mkbound_first + i + MK_OFFSET} "))
        ET.SubElement(ml, "setmkbound", mk=str(mkbound_first + i))
        for o in offsets:
            layer = pts[i] + o * nrm[i]
            for quad in layer:
                q = ET.SubElement(ml, "drawquadri")
                for p in quad:
                    _xyz(q, "point", p)
                n_quads += 1
    return n_quads


def _draw_tank(ml: ET.Element, box: tuple[float, float, float], t: float, L: int) -> None:
    """The tank's floor and walls: solid slabs L·dp thick outside the water region (mkbound 0)."""
    length, width, height = box
    c = width / 2.0
    # the tank: solid slabs of thickness L·dp outside the water region (mkbound 0)
    ml.append(ET.Comment(f" tank {length:g} x {width:g} x {height:g} m: solid slabs {t:g} m ({L} dp) thick, drawn "
                         "after the shield so that they overwrite any cell particle outside the tank "))
    ET.SubElement(ml, "setmkbound", mk=str(MKBOUND_TANK))
    slabs = {"floor": ((-t, -c - t, -t), (length + 2 * t, width + 2 * t, t)),
             "front wall (x = 0)": ((-t, -c - t, 0.0), (t, width + 2 * t, height)),
             "back wall": ((length, -c - t, 0.0), (t, width + 2 * t, height)),
             "side wall y < 0": ((0.0, -c - t, 0.0), (length, t, height)),
             "side wall y > 0": ((0.0, c, 0.0), (length, t, height))}
    for name, (p, size) in slabs.items():
        ml.append(ET.Comment(f" {name} "))
        db = ET.SubElement(ml, "drawbox")
        ET.SubElement(db, "boxfill").text = "solid"
        _xyz(db, "point", p)
        _xyz(db, "size", size)


def _fill_water(ml: ET.Element, box: tuple[float, float, float], x0: tuple[float, ...], z_w: float, hw: float,
                dp: float) -> None:
    """The water: a flood fill of the void between the front wall and the shield up to the free surface z_w."""
    length, width, _ = box
    c = width / 2.0
    # the water: flood fill of the void between the front wall and the shield up to the free surface
    ml.append(ET.Comment(f" water up to z = {z_w:g} m (hw = {float(hw):g} m above the shield base) "))
    ET.SubElement(ml, "setmkfluid", mk="0")
    fb = ET.SubElement(ml, "fillbox", x=_f(x0[0] / 2.0), y="0", z=_f(z_w / 2.0))  # seed inside the water
    ET.SubElement(fb, "modefill").text = "void"
    _xyz(fb, "point", (0.0, -c, 0.0))
    # the top layer at z_w − dp/2 fills its dp-cell up to z_w; the box ends between that layer and the next one
    # (GenCase 5.0 takes a lattice point when its dp-cell lies in the box, so the top must exceed z_w)
    _xyz(fb, "size", (length, width, z_w + 0.25 * dp))


def case_xml(panel: Panel, hw: float, n: int, settings: SphSettings | None = None, *, rho_w: float = 1000.0,
             g: float = 9.81, sub: int | None = None, mkbound_first: int = MKBOUND_FIRST,
             ) -> tuple[ET.ElementTree, dict[str, Any]]:
    """The GenCase XML tree of the tank with the panel, and a summary of what it holds.

    ``hw`` (m) is the water height above the shield base (as in the case file);
    ``sub`` quads per cell side (None: cells split into quads of about 4 dp).
    """
    s = settings if settings is not None else SphSettings()
    if not isinstance(s, SphSettings):
        raise InputTypeError(f"settings must be SphSettings, not {type(s).__name__}")
    check_range("water.rho", float(rho_w), lo=0.0, lo_inclusive=False, unit="kg/m³")
    check_range("water.g", float(g), lo=0.0, lo_inclusive=False, unit="m/s²")
    mkbound_first = check_int("mkbound_first", mkbound_first, lo=1, hi=60_000)
    x0 = tuple(float(v) for v in s.x0)
    box = (float(s.box[0]), 2.0 * panel.c if s.box[1] is None else float(s.box[1]), float(s.box[2]))
    grid = cell_grid(panel, n, x0)
    _check_inputs(panel, hw, grid, s, box, x0)
    dp, L = s.dp, boundary_layers(s)
    if sub is None:
        longest = float(np.linalg.norm(grid.corners - np.roll(grid.corners, -1, axis=1), axis=-1).max())
        sub = max(1, math.ceil(longest / (4.0 * dp)))
        if sub > 1000:
            raise InputError(f"[sph] dp = {dp:g} m is too fine for a GenCase case of this panel: its cells "
                             f"({longest:.3g} m) would need {sub} drawing steps a side (at most 1000, so dp ≥ "
                             f"{longest / 4000.0:.3g} m)")
    sub = check_int("sub", sub, lo=1, hi=1000)
    t = L * dp  # wall thickness (m)
    c = box[1] / 2.0
    z_base = x0[2] + panel.tpe * math.cos(panel.theta_star)
    z_w = z_base + float(hw)
    mk_last = mkbound_first + grid.size - 1

    root = ET.Element("case")
    cdef = ET.SubElement(root, "casedef")
    _constants(cdef, s, rho_w, g)
    ET.SubElement(cdef, "mkconfig", boundcount=str(max(241, mk_last + 1)), fluidcount=str(FLUIDCOUNT))
    geo = ET.SubElement(cdef, "geometry")
    _definition(geo, dp, box, t, z_w)
    ml = ET.SubElement(ET.SubElement(geo, "commands"), "mainlist")
    ET.SubElement(ml, "setshapemode").text = "actual | bound"
    ET.SubElement(ml, "setdrawmode", mode="full")

    offsets = dp * np.arange(L + 1)
    ET.SubElement(ml, "setmkbound", mk=str(MKBOUND_TANK))
    if z_base - x0[2] > 0:  # seal the gap between the floor and the shield's base edge
        ml.append(ET.Comment(" seal under the shield base edge (mkbound 0) "))
        base = np.array([[x0[0], -c, x0[2]], [x0[0], c, x0[2]], [x0[0], c, z_base], [x0[0], -c, z_base]])
        for o in offsets:
            q = ET.SubElement(ml, "drawquadri")
            for p in base + np.array([o, 0.0, 0.0]):
                _xyz(q, "point", p)

    n_quads = _draw_shield(ml, panel, grid, x0, sub, offsets, mkbound_first)
    _draw_tank(ml, box, t, L)
    _fill_water(ml, box, x0, z_w, hw, dp)

    ex = ET.SubElement(root, "execution")
    par = ET.SubElement(ex, "parameters")
    params = _parameters(s)
    for key, (value, comment) in params.items():
        ET.SubElement(par, "parameter", key=key, value=value, comment=comment)
    dom = ET.SubElement(par, "simulationdomain")
    ET.SubElement(dom, "posmin", x="default", y="default", z="default")
    ET.SubElement(dom, "posmax", x="default", y="default", z="default + 10%")
    ET.indent(root, space="    ")
    info = {"n": grid.n, "cells": grid.size, "mkbound_first": mkbound_first,
            "mk_first": mkbound_first + MK_OFFSET, "layers": L + 1, "sub": sub, "n_quads": n_quads,
            "box": list(box), "x0": list(x0), "z_free_surface": z_w, "hw": float(hw), "rho_w": float(rho_w),
            "g": float(g), "parameters": {k: v for k, (v, _) in params.items()}}
    return ET.ElementTree(root), info


def _parameters(s: SphSettings) -> dict[str, tuple[str, str]]:
    """<execution><parameters> keys (DualSPHysics names) → (value, comment)."""
    return {
        "StepAlgorithm": ("2" if s.scheme == "symplectic" else "1", "1:Verlet, 2:Symplectic"),
        "VerletSteps": (str(s.verlet_steps), "Euler step every VerletSteps steps"),
        "Kernel": ("2", "2:Wendland"),
        "Boundary": ("1", "1:DBC (dynamic boundary conditions)"),
        # hyparshield's default laminar viscosity (nu) comes on top of the artificial one; DualSPHysics has one or
        # the other (ViscoTreatment 2, laminar+SPS, replaces alpha), so the export keeps the paper's artificial
        # viscosity alone, with which DualSPHysics ran the paper's 15 s (settings.py, "Why the laminar viscosity")
        "ViscoTreatment": ("1", "1:Artificial (Monaghan)"),
        "Visco": (_f(s.alpha), "artificial viscosity alpha"),
        "ViscoBoundFactor": (_f(s.fvb), "alpha factor for fluid-boundary pairs (fvb)"),
        "DensityDT": (("2" if s.ddt == "fourtakas" else "1") if s.delta > 0 else "0",
                      "0:None, 1:Molteni, 2:Fourtakas (delta-SPH)"),
        "DensityDTvalue": (_f(s.delta if s.delta > 0 else 0.1), "delta-SPH coefficient"),
        # hyparshield's shifting scales with the case's reference speed, DualSPHysics' with each particle's
        # own (ShiftCoef): no DualSPHysics setting reproduces it, so the export leaves it off (sph/shifting.py)
        "Shifting": ("0", "0:None"),
        "CoefDtMin": ("0.05", "dtmin = CoefDtMin*h/speedsound"),
        "DtAllParticles": ("0", "dt from fluid particles only"),
        "TimeMax": (_f(s.t_end), "simulated time (s)"),
        "TimeOut": (_f(s.series_every), "interval of saved parts = force samples (s)"),
        "RhopOutMin": (_f(s.rho_min), "minimum valid density (kg/m^3)"),
        "RhopOutMax": (_f(s.rho_max), "maximum valid density (kg/m^3)"),
    }


def _script(name: str, mks: Sequence[int]) -> str:
    lo, hi = int(mks[0]), int(mks[-1])
    stem = FORCE_FILE.split("{")[0]
    return f"""#!/bin/bash
# Forces on the hyparshield shield cells from a DualSPHysics run of {name}_Def.xml.
# Written by hyparshield (hyparshield.fluid.dualsphysics). Run the simulation first, e.g.
#   GenCase {name}_Def {name}_out/{name} -save:all
#   DualSPHysics5.4_linux64 -gpu {name}_out/{name} {name}_out
# then this script:  DSPH_BIN=/path/to/dualsphysics/bin/linux ./computeforces.sh [{name}_out]
# ComputeForces sums the force over all selected particles, so it runs once per cell Mk
# (cell id i has Mk = {lo} + i; Mk = mkbound + {MK_OFFSET}) and writes {name}_out/forces/{stem}NNNN.csv.
# Then: hyparshield dualsphysics read CASE.toml {name}_out/forces --cells N --out cell_forces.csv
set -e
dirbin="${{DSPH_BIN:-.}}"
computeforces="${{COMPUTEFORCES:-${{dirbin}}/ComputeForces_linux64}}"
dirout="${{1:-{name}_out}}"
mkdir -p "${{dirout}}/forces"
for mk in $(seq {lo} {hi}); do
  "${{computeforces}}" -dirdata "${{dirout}}/data" -onlymk:${{mk}} -viscoauto \\
    -savecsv "${{dirout}}/forces/{stem}$(printf %04d ${{mk}})"
done
echo "wrote {len(mks)} force files to ${{dirout}}/forces"
"""


def write_case(panel: Panel, hw: float, n: int, settings: SphSettings | None, path: str | Path, *,
               rho_w: float = 1000.0, g: float = 9.81, sub: int | None = None,
               mkbound_first: int = MKBOUND_FIRST) -> WrittenCase:
    """Write the DualSPHysics case ``path`` (``<Name>_Def.xml``) with ``computeforces.sh`` and a manifest beside it.

    ``hw`` (m) above the shield base, ``n`` cells per side per quadrant, cell
    corners from ``cell_grid(panel, n, x0=settings.x0)``. All files atomic.
    """
    path = Path(path)
    if path.suffix.lower() != ".xml":
        raise InputError(f"case path {str(path)!r}: the extension must be .xml (GenCase reads <Name>_Def.xml)")
    tree, info = case_xml(panel, hw, n, settings, rho_w=rho_w, g=g, sub=sub, mkbound_first=mkbound_first)
    from hyparshield.fluid.gencase_model import expectations

    s0 = settings if settings is not None else SphSettings()
    expect = expectations(tree.getroot(), panel, tuple(float(v) for v in s0.x0), info["z_free_surface"],
                          info["mk_first"], info["cells"], MK_OFFSET)
    name = path.stem[:-4] if path.stem.endswith("_Def") else path.stem
    text = '<?xml version="1.0" encoding="UTF-8" ?>\n' + ET.tostring(tree.getroot(), encoding="unicode") + "\n"
    mks = tuple(int(m) for m in info["mk_first"] + np.arange(info["cells"]))
    s = settings if settings is not None else SphSettings()
    manifest = {"tool": "hyparshield.fluid.dualsphysics", "case": name, "panel": panel.to_dict(),
                "settings": s.to_dict(),
                **{k: v for k, v in info.items() if k != "parameters"}, "parameters": info["parameters"],
                "force_files": FORCE_FILE + ".csv", "mks": list(mks), "expected": expect,
                "check_after_gencase": (
                    f"GenCase writes {name}_out/{name}.xml: its <particles> counts per Mk should match "
                    "expected.counts_by_mk (a lattice model's, to a few per cent along the slanted shield), the "
                    f"fluid count expected.fluid; `hyparshield dualsphysics read … --gencase {name}_out` compares "
                    "them. A fluid count well above expected.fluid means water leaked behind the panel; the "
                    f"freeboard is only {expect['freeboard']:.3f} m ({expect['freeboard_dp']:.2f} dp), so any "
                    "splash over the crest lands behind it too.")}
    write_text_atomic(path, text)
    script = write_text_atomic(path.with_name("computeforces.sh"), _script(name, mks))
    mode = script.stat().st_mode
    script.chmod(mode | (mode & 0o444) >> 2)  # executable wherever readable
    man = write_text_atomic(path.with_name(f"{name}_hyparshield.json"), json.dumps(manifest, indent=1))
    return WrittenCase(path, script, man, info["n"], info["mk_first"], mks, info["layers"], info["sub"],
                       info["n_quads"])
