"""Fluid models: each turns a panel and its water into the forces on the shield's cells (``CellForces``).

``exact`` integrates the hydrostatic pressure exactly, ``goda`` applies Goda's wave pressures, ``sph`` runs
the weakly compressible SPH tank, and ``dualsphysics`` writes a DualSPHysics case and reads its forces back.
They depend on the core (geometry, cells, reactions) only, never on the structure or the checks.
"""
