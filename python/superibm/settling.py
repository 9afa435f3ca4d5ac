"""A free sphere settling onto the floor of a closed box (tutorials/settlingSphere):
its terminal velocity against the Clift-Grace-Weber drag balance, with the
box's wall effect estimated by Di Felice's wall factor.
Writes <case>/postProcessing/summary.csv (validation format) and
settling.png.
Usage: python -m superibm.settling CASE [PARTICLE]"""

import csv
import math
import re
import sys
from pathlib import Path

import numpy as np

from . import references as ref
from .bed import summary_row as _bed_row
from .blockmesh import settling_box
from .particles import particle_series
from .summary import blockmesh_box, entry, vector_entry

# Tolerances [%], fixed before any result was seen: the 2 % target of the
# resolved drag at D/dx = 8 (validation/README.md) against the
# wall-corrected reference; against the unbounded one the same plus the
# wall effect Di Felice's factor gives for the tutorial's box (3 %)
TOLERANCE_CONFINED = 2.0
TOLERANCE_UNBOUNDED = 5.0

# The plateau: centre heights above the floor [diameters] over which the
# terminal velocity is averaged. The floor slows the sphere by less than
# 0.03 % above 4 d (0.06 % at 3.4 d, 0.3 % at 2.2 d at Re_t 30), and a
# fall of 14 d from rest comes within 0.02 % of the plateau, so with the
# tutorial's release at 20 d the window measures neither the start nor the
# landing
PLATEAU = (4.0, 6.0)


def configure(case, resolution=8, width=0.32, height=0.23, release=0.2, growth=1.25):
    """Rewrite a copy of tutorials/settlingSphere for another mesh or box:
    D/dx `resolution`, box width x width x height [m], sphere released with
    its centre at z = release [m]; the DEM box follows the mesh."""
    case = Path(case)
    props = case / "constant/particleProperties"
    d = entry(props, "diameter")
    (case / "system/blockMeshDict").write_text(
        settling_box(d, d / resolution, width, height, release + 0.75 * d, growth=growth))
    h = width / 2
    text = props.read_text()
    text = re.sub(r"min \([^)]*\); max \([^)]*\);",
                  f"min ({-h:g} {-h:g} 0); max ({h:g} {h:g} {height:g});", text)
    text = re.sub(r"position\s+\([^)]*\);", f"position        (0 0 {release:g});", text)
    props.write_text(text)
    return case


def summary_row(case, quantity, value, reference, tolerance):
    """A row of the validation format; with a reference and no tolerance
    the error is shown and pass is n/a."""
    if reference is not None and tolerance is None:
        err = 100 * (value / reference - 1)
        return [case, quantity, f"{value:.6g}", f"{reference:.6g}", f"{err:+.2f}", "", "n/a"]
    return _bed_row(case, quantity, value, reference, tolerance)


def parameters(case):
    """d, rho_p, rho_f, nu, |g| and the box width of a settling case (one
    material, one block)."""
    case = Path(case)
    props = case / "constant/particleProperties"
    text = re.sub(r"//[^\n]*", "", props.read_text())
    materials = text[text.index("materials"):]
    m = re.search(r"\bdensity\s+([-+0-9.eE]+)\s*;", materials)
    (lo, hi), _, _ = blockmesh_box(case / "system/blockMeshDict")
    return {
        "d": entry(props, "diameter"),
        "rho_p": float(m.group(1)),
        "rho_f": entry(props, "rhoFluid"),
        "nu": entry(case / "constant/transportProperties", "nu"),
        "g": float(np.linalg.norm(vector_entry(props, "gravity"))),
        "width": hi - lo,
    }


def plateau(series, d):
    """The terminal velocity of a fall from rest onto the floor z = 0: the
    mean downward speed while the centre is PLATEAU diameters above the
    floor, with the rise of the speed across that window (the mean over
    its lower half less that over its upper half, relative: how flat the
    plateau is) and the largest downward speed of the run."""
    z, u = series["z"] / d, -series["Uz"]
    window = (z >= PLATEAU[0]) & (z <= PLATEAU[1]) & (np.arange(len(z)) < np.argmin(z))
    mid = 0.5 * (PLATEAU[0] + PLATEAU[1])
    lower, upper = window & (z < mid), window & (z >= mid)
    if not lower.any() or not upper.any():
        raise ValueError(f"no fall through {PLATEAU[0]:g}-{PLATEAU[1]:g} d above the floor")
    mean = float(u[window].mean())
    t = series["Time"][window]
    return {"u": mean, "rise": float((u[lower].mean() - u[upper].mean()) / mean),
            "max": float(u.max()), "window": (float(t.min()), float(t.max()))}


def speeds(series, radius):
    """The speed particlesAtRest judges at every step: the larger of |u| and
    |omega| radius (radius the bounding radius, d/2 for a sphere)."""
    u = np.sqrt(series["Ux"] ** 2 + series["Uy"] ** 2 + series["Uz"] ** 2)
    w = np.sqrt(series["wx"] ** 2 + series["wy"] ** 2 + series["wz"] ** 2)
    return np.maximum(u, w * radius)


def rest(series, d):
    """Gap between the sphere and the floor z = 0 over d, and the speed, at
    the last step."""
    speed = math.sqrt(series["Ux"][-1] ** 2 + series["Uy"][-1] ** 2 + series["Uz"][-1] ** 2)
    return {"gap": float((series["z"][-1] - d / 2) / d), "speed": speed,
            "time": float(series["Time"][-1])}


def drag_balance(p, u):
    """The drag coefficient that balances the weight less buoyancy at the
    speed u: at its terminal velocity that is the settling sphere's C_D."""
    weight = (p["rho_p"] - p["rho_f"]) * math.pi * p["d"] ** 3 / 6 * p["g"]
    return weight / (0.5 * p["rho_f"] * u * u * math.pi * p["d"] ** 2 / 4)


def summary(case, particle="sphere"):
    """The rows of summary.csv, the reference velocities and the series."""
    case = Path(case).resolve()
    p = parameters(case)
    s = particle_series(case, particle)
    top = plateau(s, p["d"])
    end = rest(s, p["d"])
    u_cgw = ref.terminal_velocity(p["d"], p["rho_p"], p["rho_f"], p["nu"], p["g"])
    re_t = top["u"] * p["d"] / p["nu"]
    lam = p["d"] / p["width"]
    wall = ref.di_felice_wall_factor(lam, re_t)
    name = case.name
    rows = [["case", "quantity", "value", "reference", "error_percent",
             "tolerance_percent", "pass"],
            summary_row(name, "terminal velocity [m/s] vs Clift-Grace-Weber",
                        top["u"], u_cgw, TOLERANCE_UNBOUNDED),
            summary_row(name, f"terminal velocity [m/s] vs Clift-Grace-Weber x Di Felice "
                        f"wall factor {wall:.4f} (d/W {lam:.4g})",
                        top["u"], u_cgw * wall, TOLERANCE_CONFINED),
            summary_row(name, "terminal Reynolds number", re_t, None, None),
            summary_row(name, "C_D of the weight at the terminal velocity vs "
                        "Clift-Grace-Weber at Re_t", drag_balance(p, top["u"]),
                        ref.clift_grace_weber(re_t), None),
            summary_row(name, f"rise of the speed across the plateau {PLATEAU[0]:g}-"
                        f"{PLATEAU[1]:g} d above the floor [%]", 100 * top["rise"], None, None),
            summary_row(name, "largest downward speed [m/s]", top["max"], None, None),
            summary_row(name, "gap to the floor at the end / d", end["gap"], None, None),
            summary_row(name, "speed at the end [m/s]", end["speed"], None, None),
            summary_row(name, "end time [s]", end["time"], None, None)]
    return rows, {"cgw": u_cgw, "wall": u_cgw * wall, "plateau": top}, s


def plot(path, series, refs):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(6, 3.8))
    top = refs["plateau"]
    ax.axvspan(*top["window"], color="C0", alpha=0.15, lw=0,
               label=f"plateau {PLATEAU[0]:g}-{PLATEAU[1]:g} d above the floor: "
                     f"{top['u']:.4f} m/s")
    ax.plot(series["Time"], -series["Uz"], label="superIbmFoam")
    ax.axhline(refs["cgw"], color="k", ls="--", lw=1,
               label=f"Clift-Grace-Weber {refs['cgw']:.4f} m/s")
    ax.axhline(refs["wall"], color="grey", ls=":", lw=1,
               label=f"x Di Felice wall factor {refs['wall']:.4f} m/s")
    ax.set(xlabel="t [s]", ylabel="downward velocity [m/s]", title="settling sphere")
    ax.set_ylim(bottom=0)
    ax.legend(loc="lower right")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def main(case, particle="sphere"):
    rows, refs, s = summary(case, particle)
    out = Path(case) / "postProcessing"
    out.mkdir(parents=True, exist_ok=True)
    with open(out / "summary.csv", "w", newline="") as f:
        csv.writer(f).writerows(rows)
    plot(out / "settling.png", s, refs)
    width = max(len(r[1]) for r in rows)
    for r in rows[1:]:
        extra = f"  ref {r[3]}  error {r[4]} %" if r[3] else ""
        extra += f"  ({r[6]}, tolerance {r[5]} %)" if r[5] else ""
        print(f"{r[1]:<{width}}  {r[2]}{extra}")


if __name__ == "__main__":
    main(*sys.argv[1:])
