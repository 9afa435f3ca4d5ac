"""Python helpers for superIbmFoam: OpenFOAM case I/O, reference values, and
running cases from tests and validation scripts."""
