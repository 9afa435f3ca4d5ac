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
           [--courant 0.5] [--forcing fraction|surface]
Cases run in validation/runs/galilean/<name>_{fixed,moving}; a case with
its particle series is not run again. Prints the C_D of both at t = 1..9."""

import argparse
import re
import shutil
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "python"))
from superibm import cases  # noqa: E402
from superibm.blockmesh import axis_grading  # noqa: E402
from superibm.particles import particle_series  # noqa: E402

RUNS = Path(__file__).resolve().parent / "runs" / "galilean"
FORCINGS = {"fraction": "", "surface": "forcing { method surface; }"}
END = 9.0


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


def make_case(dest, moving, re_, res, courant, forcing):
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
    schemes.write_text(re.sub(r"div\(phi,U\)\s+[^;]*;", "div(phi,U) Gauss linear;",
                              schemes.read_text()))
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
    sel = (series["Time"] > t - 2.0 / res - 1e-9) & (series["Time"] <= t + 1e-9)
    return float(series["Cd"][sel].mean())


def main():
    p = argparse.ArgumentParser(description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--Re", type=float, default=10)
    p.add_argument("--resolution", type=int, default=8)
    p.add_argument("--courant", type=float, default=0.5, help="U dt/dx of both")
    p.add_argument("--forcing", default="fraction", choices=tuple(FORCINGS))
    a = p.parse_args()
    name = f"Re{a.Re:g}-r{a.resolution}-co{a.courant:g}-{a.forcing}"
    series = {}
    for kind in ("fixed", "moving"):
        case = RUNS / f"{name}_{kind}"
        try:
            series[kind] = particle_series(case, "sphere")
            if series[kind]["Time"][-1] < END - 1e-9:
                raise FileNotFoundError
        except FileNotFoundError:
            make_case(case, kind == "moving", a.Re, a.resolution, a.courant, a.forcing)
            cases.run(case, "blockMesh")
            cases.run(case, "superIbmFoam")
            series[kind] = particle_series(case, "sphere")
    print(f"{name}: C_D fixed, moving, moving/fixed - 1")
    for t in range(1, int(END) + 1):
        f, m = (mean_cd(series[k], t, a.resolution) for k in ("fixed", "moving"))
        print(f"  t = {t} d/U: {f:.4f} {m:.4f} {100 * (m / f - 1):+.2f} %")


if __name__ == "__main__":
    main()
