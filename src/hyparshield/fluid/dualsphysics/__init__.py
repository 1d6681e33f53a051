"""DualSPHysics interop: write a GenCase case of the validation tank, read ComputeForces output (METHOD §4.1–4.3).

For users who already run DualSPHysics (https://dual.sphysics.org). Formats as
documented in DualSPHysics' own sources (``doc/xml_format/GenCase_CaseTemplate.xml``,
``doc/xml_format/_FmtXML__Parameters.xml``, ``doc/help/ComputeForces_Help.out``,
``examples/main/01_DamBreak``) and DesignSPHysics:

* **Case** — ``<case><casedef><constantsdef>… <mkconfig> <geometry><definition dp>
  <commands><mainlist>…</casedef><execution><parameters>…``. The tank (METHOD §4.2)
  is made of solid boxes of boundary particles (mkbound 0): the floor (z ≤ 0),
  the front wall (x ≤ 0), the back wall and the two side walls (|y| ≥ c). The
  shield is drawn cell by cell with ``drawquadri`` (GenCase's flat quadrilateral;
  each cell may be split into sub × sub quads that follow the true bilinear
  surface), one **mkbound per cell**: ``mkbound = mkbound_first + cell_id``
  (cell ids of :mod:`hyparshield.cells`). Behind the shield each quad is
  repeated ``layers`` times, offset by dp along the surface normal into the
  panel, so that the cell is a slab of boundary particles at least the kernel
  support 2hs thick. Water fills the void between the front wall and the shield
  up to the free surface (``fillbox`` with ``modefill void``, seeded midway
  between the front wall and the shield base); the particle lattice is placed
  so that the top fluid layer lies at z_w − dp/2 and fills its dp-cell up to
  the free surface z_w (a misplaced surface by δ would change the load by
  about ρ g δ per unit of wetted area), and in y so that the water's outer
  columns lie dp/2 inside the side walls' faces at ±c (the water fills the
  panel's width). The tank's slabs are drawn **after** the shield: GenCase lets
  a later command overwrite an earlier one, so a cell's particles that fall in
  a wall or the floor become wall particles instead of collecting the walls'
  fluid forces. The manifest states, from a lattice replay of the case
  (:mod:`hyparshield.fluid.gencase_model`), the particles each Mk should hold, the
  fluid count in front of and behind the panel, the effective width and the
  freeboard, and ``dualsphysics read --gencase`` compares GenCase's counts.
* **Mk numbering** — DualSPHysics' post-processing tools use the absolute Mk:
  Mk = mkbound + fluidcount + 1 = mkbound + 10 with the default
  ``<mkconfig fluidcount="9">`` (the DamBreak example: ``setmkbound mk="10"`` →
  ``ComputeForces -onlymk:20``; DesignSPHysics' MKFLUID_LIMIT = 10). With the
  default mkbound_first = 1, cell ``i`` has Mk = 11 + i; :func:`cell_mk`.
* **Forces** — ComputeForces sums the force over all selected particles, one
  row per saved part: ``Part;Time [s];Np;ForceFluid.x [N];ForceFluid.y [N];
  ForceFluid.z [N];ForceFluid [N]`` (separator ``;``, or ``,`` with
  ``-csvsep:1``; 2-D runs write N/m; floating bodies add Weight/ForceTotal, a
  moment request adds Moment columns). Per-cell forces therefore need one run
  per Mk; the ``computeforces.sh`` written beside the case does that and names
  the files ``Cell_mk<Mk>.csv``. :func:`read_forces` maps Mk → cell id and
  averages each cell's force over the last ``window`` seconds.

Parameters follow METHOD §4.1 with DualSPHysics' names: Kernel 2 (Wendland),
ViscoTreatment 1 (artificial) with Visco α and ViscoBoundFactor fvb (not hyparshield's laminar ``nu`` on top of
it: DualSPHysics takes one viscosity or the other), DensityDT 1
(Molteni) with DensityDTvalue δΦ (0 when δΦ = 0), StepAlgorithm 1 (Verlet) with
VerletSteps, Boundary 1 (DBC), cflnumber, coefh, coefsound, gamma, hswl auto,
rhopgradient 2 (hydrostatic start), TimeMax = t_end, TimeOut = series_every,
RhopOutMin/Max. Settings are :class:`hyparshield.fluid.sph.settings.SphSettings`.
"""

from hyparshield.fluid.dualsphysics.case import (
    FLUIDCOUNT,
    FORCE_FILE,
    MK_FIRST,
    MK_OFFSET,
    MKBOUND_FIRST,
    MKBOUND_TANK,
    WrittenCase,
    boundary_layers,
    case_xml,
    cell_mk,
    cell_quads,
    write_case,
)
from hyparshield.fluid.dualsphysics.forces import (
    ForceHistory,
    ForceSeries,
    history_cell_forces,
    read_computeforces_csv,
    read_force_history,
    read_forces,
    save_history_csv,
)

__all__ = [
    "FLUIDCOUNT",
    "FORCE_FILE",
    "MKBOUND_FIRST",
    "MKBOUND_TANK",
    "MK_FIRST",
    "MK_OFFSET",
    "ForceHistory",
    "ForceSeries",
    "WrittenCase",
    "boundary_layers",
    "case_xml",
    "cell_mk",
    "cell_quads",
    "history_cell_forces",
    "read_computeforces_csv",
    "read_force_history",
    "read_forces",
    "save_history_csv",
    "write_case",
]
