"""Galilean check of the immersed boundary: a sphere moving at U through
still fluid (motion prescribed) against the same sphere fixed in a stream U,
on the same mesh, both started impulsively, so that in the sphere's frame the
two are the same flow. Their C_D histories differ only by the discretisation
of a moving body. d = 1, U = 1, Re = 1/nu; the stream comes from x+ (the
moving sphere moves towards x+), inlet U fixed (0 for the moving sphere,
-U for the fixed one), outlet p = 0, slip sides 4 d from the axis; uniform
cubes d/res in the core x in [-3, 8] d, |y|, |z| <= 0.75 d, growing x1.2
outwards. The moving sphere runs from x = -2 d to 7 d in 9 d/U; the fixed
one sits at x = 2.5 d. C_D is compared as a mean over two cell crossings.

Usage: python validation/galilean_sphere.py [--Re 10] [--resolution 8]
           [--courant 0.5 [0.25 ...]] [--forcing fraction|surface]
           [--ddt "backward" | "Euler" | "CrankNicolson 0.9"]
The step is capped at a viscous number of 1, so at low Re the Courant
number is lowered (Re 1, D/dx 8: 0.125). Cases run in
validation/runs/galilean/<name>_{fixed,moving}; a case with
its particle series is not run again. Prints the C_D of both at t = 1..9
for each Courant number and writes the values at t = 4.5 d/U, where the
moving sphere passes the fixed one's position (same distances to inlet and
outlet), and the difference at t = 9 d/U to validation/results/galilean.csv
(rows of other cases are kept)."""

import argparse
import csv
import re
import shutil
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "python"))
from superibm import cases  # noqa: E402
from superibm.blockmesh import axis_grading  # noqa: E402
from superibm.particles import particle_series, period_mean  # noqa: E402
from superibm.validation import write_csv  # noqa: E402

RUNS = Path(__file__).resolve().parent / "runs" / "galilean"
RESULTS = Path(__file__).resolve().parent / "results" / "galilean.csv"
FIELDS = ["case", "Re", "resolution", "forcing", "ddt", "courant", "cd_fixed",
          "cd_moving", "error_percent", "error_percent_t9"]
FORCINGS = {"fraction": "", "surface": "forcing { method surface; }"}
END = 9.0
# When the moving sphere passes the fixed one's position, x = 2.5 d: the same
# distances to the inlet and the outlet
MATCHED = 4.5
# Largest viscous number nu dt/dx^2: at Re 1, Courant number 0.5 (viscous
# number 4) the fixed sphere's run with 2 PISO correctors grows an odd-even
# mode in time and ends in a floating-point exception, with either forcing,
# Euler or backward, 1 or 3 outer correctors, with or without the explicit
# part of the viscous term; with 6 correctors or SIMPLEC (consistent yes)
# it runs (see python/superibm/singleparticle.py)
MAX_VISCOUS_NUMBER = 1.0


def block_mesh(res, growth=1.2, x=(-8.0, -3.0, 8.0, 13.0), side=4.0):
    dx = 1.0 / res
    nx, gx = axis_grading(*x, dx, growth)
    ny, gy = axis_grading(-side, -0.75, 0.75, side, dx, growth)
    lo, hi, s = x[0], x[3], side
    return f"""FoamFile {{ version 2.0; format ascii; class dictionary; object blockMeshDict; }}
scale 1;
vertices
(
    ({lo} {-s} {-s}) ({hi} {-s} {-s}) ({hi} {s} {-s}) ({lo} {s} {-s})
    ({lo} {-s} {s}) ({hi} {-s} {s}) ({hi} {s} {s}) ({lo} {s} {s})
);
blocks ( hex (0 1 2 3 4 5 6 7) ({nx} {ny} {ny}) simpleGrading ( {gx} {gy} {gy} ) );
boundary
(
    outlet {{ type patch; faces ((0 4 7 3)); }}
    inlet  {{ type patch; faces ((1 2 6 5)); }}
    sides  {{ type patch; faces ((0 1 5 4) (3 7 6 2) (0 3 2 1) (4 5 6 7)); }}
);
"""


def set_entries(path, pairs):
    text = path.read_text()
    for key, value in pairs:
        text = re.sub(rf"\n{key}\s+[^;]*;[^\n]*", f"\n{key} {value};", text)
    path.write_text(text)


def make_case(dest, moving, re_, res, courant, forcing, ddt):
    """The case in dest, from tutorials/sphere's files; blockMesh not run."""
    if dest.exists():
        shutil.rmtree(dest)
    cases.copy_case("sphere", dest)
    (dest / "system/blockMeshDict").write_text(block_mesh(res))
    far = "(0 0 0)" if moving else "(-1 0 0)"
    u = (dest / "0/U").read_text()
    (dest / "0/U").write_text(u.replace("uniform (0.015 0 0)", f"uniform {far}")
                              .replace("inletValue      uniform (0 0 0)",
                                       f"inletValue      uniform {far}"))
    set_entries(dest / "constant/transportProperties", [("nu", 1.0 / re_)])
    cases.remove_functions(dest, "stop", "shapes")
    set_entries(dest / "system/controlDict",
                [("endTime", END), ("deltaT", courant / res), ("adjustTimeStep", "no"),
                 ("writeControl", "runTime"), ("writeInterval", END)])
    schemes = dest / "system/fvSchemes"
    text = re.sub(r"div\(phi,U\)\s+[^;]*;", "div(phi,U) Gauss linear;", schemes.read_text())
    schemes.write_text(re.sub(r"ddtSchemes\s*\{[^}]*\}", f"ddtSchemes {{ default {ddt}; }}", text))
    motion = ("position (-2 0 0); velocity (1 0 0); motion prescribed;" if moving
              else "position (2.5 0 0); motion fixed;")
    (dest / "constant/particleProperties").write_text(f"""\
FoamFile {{ version 2.0; format ascii; class dictionary; object particleProperties; }}
rhoFluid 1;
{FORCINGS[forcing]}
coefficients {{ Uref 1; dragDirection (-1 0 0); liftDirection (0 1 0); }}
materials {{ solid {{ density 1; }} }}
particles {{ sphere {{ shape sphere; diameter 1; material solid; {motion} }} }}
""")
    return dest


def mean_cd(series, t, res):
    """C_D averaged over two cell crossings (1/res each) ending at t."""
    return period_mean(series["Time"], series["Cd"], t, 2.0 / res)


def case_name(re_, res, courant, forcing, ddt):
    scheme = "" if ddt == "backward" else "-" + ddt.replace(" ", "")
    return f"Re{re_:g}-r{res}-co{courant:g}-{forcing}{scheme}"


def run_pair(re_, res, courant, forcing, ddt):
    """C_D series of the fixed and the moving sphere, run if missing."""
    name = case_name(re_, res, courant, forcing, ddt)
    series = {}
    for kind in ("fixed", "moving"):
        case = RUNS / f"{name}_{kind}"
        try:
            series[kind] = particle_series(case, "sphere")
            if series[kind]["Time"][-1] < END - 1e-9:
                raise FileNotFoundError
        except FileNotFoundError:
            make_case(case, kind == "moving", re_, res, courant, forcing, ddt)
            cases.run(case, "blockMesh")
            cases.run(case, "superIbmFoam")
            series[kind] = particle_series(case, "sphere")
    return name, series


def write_rows(new_rows):
    """galilean.csv with new_rows replacing the rows of the same cases."""
    old = []
    if RESULTS.is_file():
        with open(RESULTS, newline="") as f:
            old = list(csv.DictReader(f))
    names = {r["case"] for r in new_rows}
    rows = [r for r in old if r["case"] not in names] + new_rows
    rows.sort(key=lambda r: (r["forcing"], float(r["Re"]), int(r["resolution"]), r["ddt"],
                             -float(r["courant"])))
    RESULTS.parent.mkdir(parents=True, exist_ok=True)
    write_csv(RESULTS, rows, FIELDS)


def main():
    p = argparse.ArgumentParser(description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--Re", type=float, default=10)
    p.add_argument("--resolution", type=int, default=8)
    p.add_argument("--courant", type=float, nargs="+", default=[0.5],
                   help="U dt/dx of both")
    p.add_argument("--forcing", default="fraction", choices=tuple(FORCINGS))
    p.add_argument("--ddt", default="backward", help="ddtSchemes default of both")
    a = p.parse_args()
    rows, done = [], set()
    for asked in a.courant:
        # nu dt/dx^2 = Co res/Re with d = U = 1
        courant = min(asked, MAX_VISCOUS_NUMBER * a.Re / a.resolution)
        if courant < asked:
            print(f"Courant number {asked:g} -> {courant:g}: viscous number"
                  f" {MAX_VISCOUS_NUMBER:g} at Re {a.Re:g}, D/dx {a.resolution}")
        if courant in done:
            continue
        done.add(courant)
        name, series = run_pair(a.Re, a.resolution, courant, a.forcing, a.ddt)
        print(f"{name}: C_D fixed, moving, moving/fixed - 1")
        cd = {}
        for t in sorted({*range(1, int(END) + 1), MATCHED}):
            f, m = (mean_cd(series[k], t, a.resolution) for k in ("fixed", "moving"))
            cd[t] = (f, m)
            mark = " (at the fixed sphere's position)" if t == MATCHED else ""
            print(f"  t = {t:g} d/U: {f:.4f} {m:.4f} {100 * (m / f - 1):+.2f} %{mark}")
        f, m = cd[MATCHED]
        rows.append({"case": name, "Re": f"{a.Re:g}", "resolution": a.resolution,
                     "forcing": a.forcing, "ddt": a.ddt, "courant": f"{courant:g}",
                     "cd_fixed": f"{f:.5f}", "cd_moving": f"{m:.5f}",
                     "error_percent": f"{100 * (m / f - 1):.3f}",
                     "error_percent_t9": f"{100 * (cd[END][1] / cd[END][0] - 1):.3f}"})
    write_rows(rows)


if __name__ == "__main__":
    main()
