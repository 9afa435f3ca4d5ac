"""Initial fields for the low-Re steady path: the Stokes flow past a sphere.

SIMPLE-C converges slowly at low Re because the disturbance of a body
decays like 1/r: starting from a uniform stream, the far field takes
hundreds of iterations to form (the sphere at Re = 0.1 had moved C_D by
0.1 % per 100 iterations after 990).  Starting from Stokes' solution for a
sphere of the body's volume-equivalent diameter puts that far field in
place at once; the iterations are then left with the body's shape, the
Oseen wake and the box.
"""

import re
from pathlib import Path

import numpy as np

from . import cases
from .foamio import read_internal_field


def stokes_sphere_flow(x, a, u, nu):
    """Velocity (n, 3) and kinematic pressure (n,) of Stokes flow past a
    fixed sphere of radius a at the origin, uniform stream u along +x;
    zero velocity inside the sphere."""
    x = np.asarray(x, dtype=float)
    r = np.linalg.norm(x, axis=1)
    rs = np.maximum(r, a)
    ux = u * x[:, 0]                      # (U . x)
    e = np.zeros_like(x)
    e[:, 0] = u
    c1 = 0.75 * a / rs
    c2 = 0.25 * a**3 / rs**3
    vel = (e * (1 - c1 - c2)[:, None]
           - (ux / rs**2 * (c1 - 3 * c2))[:, None] * x)
    vel[r < a] = 0.0
    p = -1.5 * nu * a * ux / rs**3
    return vel, p


def _field_text(path, values, boundary_fix):
    """Replace the internalField of an ASCII field file by a nonuniform list
    and every `$internalField` reference by boundary_fix."""
    text = Path(path).read_text()
    if values.ndim == 2:
        rows = "\n".join(f"({v[0]:.10g} {v[1]:.10g} {v[2]:.10g})" for v in values)
        kind = "vector"
    else:
        rows = "\n".join(f"{v:.10g}" for v in values)
        kind = "scalar"
    entry = f"internalField   nonuniform List<{kind}>\n{len(values)}\n(\n{rows}\n)\n;"
    text = re.sub(r"^internalField\s+[^;]*;", lambda _: entry, text, count=1, flags=re.M)
    return text.replace("$internalField", boundary_fix)


def write_stokes_initial_fields(case, d, u, nu):
    """0/U and 0/p of case (mesh made) from Stokes flow past a sphere of
    diameter d centred at the origin; the boundary values stay uniform."""
    case = Path(case)
    ctrl = case / "system/controlDict"
    original = ctrl.read_text()
    try:
        ctrl.write_text(re.sub(r"^writeFormat\s+\w+;", "writeFormat ascii;", original,
                               flags=re.M))
        cases.run(case, "postProcess", "-func", "writeCellCentres", "-time", "0")
    finally:
        ctrl.write_text(original)
    centres = read_internal_field(case / "0/C")
    for name in ("C", "Cx", "Cy", "Cz"):
        (case / "0" / name).unlink(missing_ok=True)
    vel, p = stokes_sphere_flow(centres, d / 2, u, nu)
    (case / "0/U").write_text(_field_text(case / "0/U", vel, f"uniform ({u:.10g} 0 0)"))
    (case / "0/p").write_text(_field_text(case / "0/p", p, "uniform 0"))
