"""hyparshield: analysis and design of deployable hypar umbrellas used as coastal armour."""

__version__ = "0.17.3"
