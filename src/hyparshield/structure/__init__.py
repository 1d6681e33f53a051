"""Structural models: the OpenSees brick and shell models of the panel under ``CellForces`` (``fem``, the only
place that calls OpenSees) and the sections' moment–curvature analysis (``section``)."""
