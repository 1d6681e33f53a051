"""Uplift of the base edge: the parameter study of the paper (``study``), the largest water height without
uplift (``query``) and the force polygon that shows why (``polygon``)."""
