"""One-line summaries of single-sphere runs.
Usage: python -m superibm.summary CASE [PARTICLE]   steady C_D vs Clift-Grace-Weber
       python -m superibm.summary --spin CASE        spin torque vs 8 pi mu a^3 omega"""

import math
import re
import sys
from pathlib import Path

from .particles import particle_series, steady_value
from .references import clift_grace_weber


def entry(path, key):
    """A scalar entry of an OpenFOAM dictionary (first match, comments off)."""
    text = re.sub(r"//[^\n]*", "", Path(path).read_text())
    m = re.search(rf"\b{key}\s+([-+0-9.eE]+)\s*;", text)
    if m is None:
        raise KeyError(f"{path}: no entry {key}")
    return float(m.group(1))


def sphere_summary(case, particle="sphere"):
    case = Path(case).resolve()
    nu = entry(case / "constant/transportProperties", "nu")
    props = case / "constant/particleProperties"
    u_ref = entry(props, "Uref")
    d = entry(props, "diameter")
    re_p = u_ref * d / nu
    s = particle_series(case, particle)
    cd, drift = steady_value(s["Time"], s["Cd"])
    ref = clift_grace_weber(re_p)
    err = 100 * (cd / ref - 1)
    return (f"{case.name}: Re = {re_p:.4g}, C_D = {cd:.4f} (mean of the last 10 % of "
            f"t = {s['Time'][-1]:.4g} s; relative drift {drift:.1e}/s), "
            f"Clift-Grace-Weber {ref:.4f}, error {err:+.2f} %")


def vector_entry(path, key):
    text = re.sub(r"//[^\n]*", "", Path(path).read_text())
    m = re.search(rf"\b{key}\s+\(([^)]*)\)\s*;", text)
    if m is None:
        raise KeyError(f"{path}: no entry {key}")
    return [float(v) for v in m.group(1).split()]


def spin_torque(case, particle="sphere"):
    """(measured, reference) torque about z of a sphere spinning about z in a
    closed box: Stokes -8 pi mu a^3 omega, confined by the nearest wall at R
    as for concentric spheres, / (1 - (a/R)^3)."""
    case = Path(case).resolve()
    nu = entry(case / "constant/transportProperties", "nu")
    props = case / "constant/particleProperties"
    rho = entry(props, "rhoFluid")
    a = entry(props, "diameter") / 2
    omega = vector_entry(props, "angularVelocity")[2]
    points = blockmesh_box(case / "system/blockMeshDict")
    r_wall = min(min(abs(lo), abs(hi)) for lo, hi in points)
    ref = -8 * math.pi * rho * nu * a**3 * omega / (1 - (a / r_wall) ** 3)
    return particle_series(case, particle)["Tz"][-1], ref


def blockmesh_box(path):
    """(min, max) per axis of a one-block blockMeshDict's vertices."""
    text = Path(path).read_text()
    body = text[text.index("vertices"):text.index("blocks")]
    pts = [[float(v) for v in m.split()] for m in re.findall(r"\(([-0-9.eE+ ]+)\)", body)]
    return [(min(p[k] for p in pts), max(p[k] for p in pts)) for k in range(3)]


def spin_summary(case, particle="sphere"):
    torque, ref = spin_torque(case, particle)
    return (f"{Path(case).resolve().name}: torque {torque:.5g} N m, Stokes "
            f"(confined) {ref:.5g} N m, error {100 * (torque / ref - 1):+.2f} %")


if __name__ == "__main__":
    if sys.argv[1] == "--spin":
        print(spin_summary(*sys.argv[2:]))
    else:
        print(sphere_summary(*sys.argv[1:]))
