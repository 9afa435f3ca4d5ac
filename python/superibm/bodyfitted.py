"""Body-fitted references for the single-particle cases: the same body,
box and boundary conditions as the immersed-boundary case
(singleparticle.Case), meshed round the body by gmsh and solved by
OpenFOAM's own simpleFoam, so that the immersed boundary's error can be
told apart from a correlation's scatter and from the box's confinement.

Mesh (gmsh, OpenCASCADE): the box minus the body -- a sphere, the table-1
superellipsoid (epsilon1 = epsilon2 = 1: an ellipsoid, a dilated sphere)
or the table-1 cylinder (epsilon1 = 1e-4: a flat-ended circular cylinder
with sharp edges) -- turned to the angle of attack as in singleparticle
(local z along the stream at 0, towards -y as the angle grows).
Tetrahedra of edge h_s on the body, growing by `growth` per unit distance
from it up to h_max, then polyDualMesh: polyhedra, one per tetrahedron
vertex, whose faces on the body split the triangulated surface's
(FEATURE_ANGLE).  The refined layer round the body is isotropic (no
prisms); at Re <= 100 the boundary layer (~ d/sqrt(Re) = d/10 thick)
spans 2.4 to 5 surface edges from the coarsest level to the finest.  Patches: inlet, outlet, sides as in blockmesh.single_particle_box,
and body (a wall, no slip).

Levels: the whole size field (h_s, growth, h_max) scales by LEVEL_RATIO
from one level to the next, so the three levels are geometrically similar
refinements; the observed order p and the Richardson value come from
the three C_D, and the grid convergence index GCI = 1.25 |C_3 - C_2| /
(r^p - 1) / |C_3| of the finest level 3 (Roache) is the uncertainty of
the reference.

    python -m superibm.bodyfitted --shape sphere --Re 100 [--levels 1 2 3] DIR

Each level runs in DIR/L<level>; a level whose result.json matches its
parameters is not run again.
"""

import argparse
import json
import math
import shutil
import subprocess
import time
from pathlib import Path

from . import cases
from .foamio import read_table
from .singleparticle import NU, RHO, SHAPES, Case, shape_spec

# Size field of level 1 in units of d: edge on the body, growth of the edge
# per unit distance from it, largest edge
SURFACE_EDGE = 1.0 / 24.0
GROWTH = 0.15
MAX_EDGE = 1.5
# the size field shrinks by this factor from one level to the next
LEVEL_RATIO = 2.0 ** 0.5
# iteration cap of simpleFoam; residualControl ends it earlier
MAX_ITERATIONS = 3000
# polyDualMesh's feature angle [deg]: edges of the boundary sharper than
# this keep their points.  At 1 degree every edge of the triangulated
# curved surface does, so the dual's body is the tetrahedra's; at 70 the
# dual cuts the vertices off the surface (sphere, edge d/24: -0.54 % of
# the body's volume against -0.26 %)
FEATURE_ANGLE = 1


def body_geo(shape, angle):
    """gmsh (OpenCASCADE) commands making volume 2, the body at the origin
    turned to the angle of attack."""
    kind, size, e1, e2 = shape_spec(shape)
    if kind == "sphere":
        return f"Sphere(2) = {{0, 0, 0, {size / 2:.10g}}};\n"
    a, b, c = size
    if e2 != 1.0:
        raise ValueError(f"{shape}: only bodies of revolution (epsilon2 = 1)")
    if e1 == 1.0:
        make = (f"Sphere(2) = {{0, 0, 0, 1}};\n"
                f"Dilate {{{{0, 0, 0}}, {{{a:.10g}, {b:.10g}, {c:.10g}}}}} {{ Volume{{2}}; }}\n")
    elif e1 < 0.01:
        # epsilon1 -> 0: the flat-ended cylinder of radius a and length 2c
        make = f"Cylinder(2) = {{0, 0, {-c:.10g}, 0, 0, {2 * c:.10g}, {a:.10g}}};\n"
    else:
        raise ValueError(f"{shape}: epsilon1 {e1:g} is neither an ellipsoid nor a cylinder")
    # local z -> x (90 deg about y), then -phi about z: the axis of
    # singleparticle.symmetry_axis
    return make + (f"Rotate {{{{0, 1, 0}}, {{0, 0, 0}}, Pi/2}} {{ Volume{{2}}; }}\n"
                   f"Rotate {{{{0, 0, 1}}, {{0, 0, 0}}, {-math.radians(angle):.12g}}} "
                   f"{{ Volume{{2}}; }}\n")


def distance_expression(shape, angle):
    """gmsh MathEval expression of the distance from the body's surface
    outside it: exact for the sphere and the cylinder, for the ellipsoid
    a (rho - 1) with rho its normalised radius (at most the true distance
    -- c/a times too small at the tips -- so the mesh is finer, not
    coarser, than asked for).  (gmsh's Distance field does not mesh the
    ellipsoid's B-spline surface.)"""
    kind, size, e1, _ = shape_spec(shape)
    if kind == "sphere":
        return f"Sqrt(x*x + y*y + z*z) - {size / 2:.10g}"
    a, _, c = size
    p = math.radians(angle)
    ex, ey = math.cos(p), -math.sin(p)
    axial = f"(({ex:.12g})*x + ({ey:.12g})*y)"
    radial = f"Sqrt(Max(x*x + y*y + z*z - {axial}*{axial}, 0))"
    if e1 == 1.0:
        return f"{a:.10g}*(Sqrt({radial}*{radial}/{a * a:.10g} + {axial}*{axial}/{c * c:.10g}) - 1)"
    dr = f"Max({radial} - {a:.10g}, 0)"
    dz = f"Max(Fabs({axial}) - {c:.10g}, 0)"
    return f"Sqrt({dr}*{dr} + {dz}*{dz})"


def geo(case, level):
    """The .geo file of the body-fitted mesh of an immersed-boundary Case
    at a level (1 coarsest)."""
    d = case.d
    f = LEVEL_RATIO ** (1 - level)
    hs, growth, hmax = SURFACE_EDGE * d * f, GROWTH * f, MAX_EDGE * d * f
    x0, x1, s = -case.upstream * d, case.downstream * d, case.side * d
    eps = 1e-3 * d
    return f"""// Generated by python/superibm/bodyfitted.py: {case.shape}, angle {case.angle:g} deg,
// level {level}: edge {hs:.6g} m on the body, growing by {growth:.4g} per unit distance
// up to {hmax:.6g} m; box x [{x0:g}, {x1:g}], y, z [{-s:g}, {s:g}]
SetFactory("OpenCASCADE");
Box(1) = {{{x0:.10g}, {-s:.10g}, {-s:.10g}, {x1 - x0:.10g}, {2 * s:.10g}, {2 * s:.10g}}};
{body_geo(case.shape, case.angle)}BooleanDifference(3) = {{ Volume{{1}}; Delete; }}{{ Volume{{2}}; Delete; }};

// Patches by position
inlet() = Surface In BoundingBox{{{x0 - eps:.10g}, -1e9, -1e9, {x0 + eps:.10g}, 1e9, 1e9}};
outlet() = Surface In BoundingBox{{{x1 - eps:.10g}, -1e9, -1e9, {x1 + eps:.10g}, 1e9, 1e9}};
sides() = Surface In BoundingBox{{-1e9, {-s - eps:.10g}, -1e9, 1e9, {-s + eps:.10g}, 1e9}};
sides() += Surface In BoundingBox{{-1e9, {s - eps:.10g}, -1e9, 1e9, {s + eps:.10g}, 1e9}};
sides() += Surface In BoundingBox{{-1e9, -1e9, {-s - eps:.10g}, 1e9, 1e9, {-s + eps:.10g}}};
sides() += Surface In BoundingBox{{-1e9, -1e9, {s - eps:.10g}, 1e9, 1e9, {s + eps:.10g}}};
// the body: what is not the box (OpenCASCADE's bounding boxes of curved
// surfaces are loose)
body() = Abs(Boundary{{ Volume{{3}}; }});
body() -= {{inlet(), outlet(), sides()}};
Physical Surface("inlet") = {{inlet()}};
Physical Surface("outlet") = {{outlet()}};
Physical Surface("sides") = {{sides()}};
Physical Surface("body") = {{body()}};
Physical Volume("fluid") = {{3}};

// Edge {hs:.6g} on the body, growing with the distance from it
Field[1] = MathEval;
Field[1].F = "Min({hs:.8g} + {growth:.8g}*Max({distance_expression(case.shape, case.angle)}, 0), {hmax:.8g})";
Background Field = 1;
Mesh.CharacteristicLengthExtendFromBoundary = 0;
Mesh.CharacteristicLengthFromPoints = 0;
Mesh.CharacteristicLengthFromCurvature = 0;
"""


def _header(cls, obj):
    return f"""FoamFile
{{
    version     2.0;
    format      ascii;
    class       {cls};
    object      {obj};
}}
// Generated by python/superibm/bodyfitted.py
"""


def control_dict(case):
    d = case.d
    return _header("dictionary", "controlDict") + f"""
application     simpleFoam;
startFrom       startTime;
startTime       0;
stopAt          endTime;
endTime         {MAX_ITERATIONS};   // a cap: residualControl ends the run
deltaT          1;
writeControl    timeStep;
writeInterval   {MAX_ITERATIONS};
purgeWrite      0;
writeFormat     binary;
writePrecision  10;
writeCompression off;
timeFormat      general;
timePrecision   6;
runTimeModifiable false;

functions
{{
    // C_D, C_L as superIbmFoam defines them: the force over
    // 1/2 rho U^2 pi d^2/4 (d volume-equivalent); CmPitch is the torque
    // about the body's centre over the same times d/2, along
    // liftDir x dragDir = -z (v1912 takes its axes from liftDir and
    // dragDir alone), so superIbmFoam's C_T (along drag x lift) is -CmPitch
    forceCoeffs
    {{
        type            forceCoeffs;
        libs            ("libforces.so");
        writeControl    timeStep;
        writeInterval   1;
        patches         (body);
        rho             rhoInf;     // p is kinematic
        rhoInf          {RHO:g};
        CofR            (0 0 0);
        dragDir         (1 0 0);
        liftDir         (0 1 0);
        magUInf         {case.u:.10g};
        lRef            {d / 2:.10g};
        Aref            {math.pi * d * d / 4:.10g};
    }}
}}
"""


FV_SCHEMES = _header("dictionary", "fvSchemes") + """
ddtSchemes      { default steadyState; }
gradSchemes     { default Gauss linear; }
divSchemes
{
    default         none;
    div(phi,U)      bounded Gauss linearUpwind grad(U);
    div((nuEff*dev2(T(grad(U))))) Gauss linear;
}
laplacianSchemes { default Gauss linear corrected; }
interpolationSchemes { default linear; }
snGradSchemes   { default corrected; }
"""

FV_SOLUTION = _header("dictionary", "fvSolution") + """
solvers
{
    p
    {
        solver          GAMG;
        smoother        GaussSeidel;
        tolerance       1e-8;
        relTol          0.05;
    }
    U
    {
        solver          smoothSolver;
        smoother        symGaussSeidel;
        tolerance       1e-9;
        relTol          0.1;
    }
}

SIMPLE
{
    consistent      yes;        // SIMPLEC
    nNonOrthogonalCorrectors 1; // polyhedra: up to ~45 deg non-orthogonal
    residualControl
    {
        p               1e-6;
        U               1e-7;
    }
}

relaxationFactors
{
    equations { U 0.9; }
    fields    { p 1; }
}
"""


def u_field(case):
    return _header("volVectorField", "U") + f"""
dimensions      [0 1 -1 0 0 0 0];
internalField   uniform ({case.u:.10g} 0 0);
boundaryField
{{
    inlet       {{ type fixedValue; value $internalField; }}
    outlet      {{ type inletOutlet; inletValue uniform (0 0 0); value $internalField; }}
    sides       {{ type slip; }}
    body        {{ type noSlip; }}
}}
"""


P_FIELD = _header("volScalarField", "p") + """
dimensions      [0 2 -2 0 0 0 0];
internalField   uniform 0;
boundaryField
{
    inlet       { type zeroGradient; }
    outlet      { type fixedValue; value uniform 0; }
    sides       { type slip; }
    body        { type zeroGradient; }
}
"""


def params(case, level):
    """What a level's result depends on."""
    p = {k: v for k, v in case.params().items()
         if k in ("shape", "re", "angle", "upstream", "downstream", "side")}
    p.update(level=level, surface_edge=SURFACE_EDGE, growth=GROWTH, max_edge=MAX_EDGE,
             level_ratio=LEVEL_RATIO, feature_angle=FEATURE_ANGLE,
             max_iterations=MAX_ITERATIONS, solver="simpleFoam", mesh="polyDual")
    return p


def write(case, level, dest):
    dest = Path(dest)
    for sub in ("0", "constant", "system"):
        (dest / sub).mkdir(parents=True, exist_ok=True)
    (dest / "system/body.geo").write_text(geo(case, level))
    (dest / "system/controlDict").write_text(control_dict(case))
    (dest / "system/fvSchemes").write_text(FV_SCHEMES)
    (dest / "system/fvSolution").write_text(FV_SOLUTION)
    (dest / "0/U").write_text(u_field(case))
    (dest / "0/p").write_text(P_FIELD)
    (dest / "constant/transportProperties").write_text(
        _header("dictionary", "transportProperties")
        + f"\ntransportModel  Newtonian;\nnu              {NU:g};\n")
    (dest / "constant/turbulenceProperties").write_text(
        _header("dictionary", "turbulenceProperties") + "\nsimulationType  laminar;\n")


def make_mesh(dest):
    """gmsh -> gmshToFoam -> body a wall -> polyDualMesh; returns the
    wall-clock seconds it took (every step is serial)."""
    dest = Path(dest)
    t0 = time.time()
    with open(dest / "log.gmsh", "w") as f:
        subprocess.run(["gmsh", "-3", "-nt", "1", "-format", "msh2", "-o", "body.msh",
                        "system/body.geo"], cwd=dest, check=True, stdout=f,
                       stderr=subprocess.STDOUT)
    cases.run(dest, "gmshToFoam", "body.msh")
    (dest / "body.msh").unlink()
    # gmshToFoam makes every patch a `patch`; the body is a wall
    cases.run(dest, "foamDictionary", "constant/polyMesh/boundary",
              "-entry", "entry0/body/type", "-set", "wall", log="log.foamDictionary")
    cases.run(dest, "polyDualMesh", str(FEATURE_ANGLE), "-overwrite")
    # polyDualMesh maps the fields onto the new mesh: start again from the
    # uniform ones
    cases.run(dest, "checkMesh")
    return time.time() - t0


def coefficients(dest):
    """(iterations, C_D, C_L, C_T) of the last iteration and the relative
    change of C_D over the last 100 iterations."""
    files = sorted((Path(dest) / "postProcessing/forceCoeffs").glob("*/coefficient.dat"))
    cols, data = read_table(files[-1])
    col = {c: k for k, c in enumerate(cols)}
    last = data[-1]
    back = data[max(0, len(data) - 101)]
    cd = last[col["Cd"]]
    # forceCoeffs' pitch axis is liftDir x dragDir = -(drag x lift)
    return {"iterations": int(last[0]), "Cd": float(cd), "Cl": float(last[col["Cl"]]),
            "Ct": -float(last[col["CmPitch"]]),
            "Cd_change_100": float(abs(cd - back[col["Cd"]]) / abs(cd))}


def with_cpu_time(res, dest):
    """A level's stored result with simpleFoam's CPU time as core_seconds:
    results stored before the CPU time was recorded held the wall-clock
    time there; the log in dest has the CPU time."""
    if "wall_time" in res:
        return res
    cpu = cases.cpu_seconds(dest, "log.simpleFoam")
    return {**res, "wall_time": res["core_seconds"],
            "core_seconds": res["core_seconds"] if cpu is None else cpu}


def run_level(case, level, dest, log=print):
    """Run one level unless dest/result.json holds its result."""
    dest = Path(dest)
    p = params(case, level)
    f = dest / "result.json"
    if f.is_file():
        res = json.loads(f.read_text())
        if res.get("params") == p:
            return with_cpu_time(res, dest)
    if dest.exists():
        shutil.rmtree(dest)
    write(case, level, dest)
    mesh_seconds = make_mesh(dest)
    (dest / "0/U").write_text(u_field(case))
    (dest / "0/p").write_text(P_FIELD)
    cells = cases.number_of_cells(dest)
    log(f"bodyfitted: {dest.parent.name}/{dest.name}: {cells} cells, running simpleFoam ...")
    t0 = time.time()
    cases.run(dest, "nice", "-n", "10", "simpleFoam", log="log.simpleFoam")
    wall = time.time() - t0
    c = coefficients(dest)
    res = {"params": p, "cells": cells, **c, "converged": c["iterations"] < MAX_ITERATIONS,
           "wall_time": wall, "core_seconds": cases.cpu_seconds(dest, "log.simpleFoam"),
           "mesh_seconds": mesh_seconds, "d": case.d, "U": case.u}
    f.write_text(json.dumps(res, indent=1) + "\n")
    log(f"bodyfitted: {dest.parent.name}/{dest.name}: C_D = {c['Cd']:.5g}, C_L = {c['Cl']:.4g}, "
        f"C_T = {c['Ct']:.4g} after {c['iterations']} iterations, {wall:.0f} s")
    return res


def observed_order(c1, c2, c3, ratio):
    """Order p of C(h) = C + k h^p from levels 1, 2, 3 (h shrinking by
    ratio), or None unless the differences shrink monotonically."""
    d1, d2 = c1 - c2, c2 - c3
    if d1 * d2 <= 0 or abs(d2) >= abs(d1):
        return None
    return math.log(d1 / d2) / math.log(ratio)


def grid_study(levels, ratio=LEVEL_RATIO):
    """Richardson value and its uncertainty from three levels' results
    (coarse to fine): {'order', 'Cd', 'gci'} (GCI relative, of the finest
    level, safety factor 1.25); with a non-monotone sequence the order is
    None, the value the finest level's and the uncertainty the spread of
    the three."""
    c1, c2, c3 = (r["Cd"] for r in levels)
    p = observed_order(c1, c2, c3, ratio)
    if p is None:
        spread = (max(c1, c2, c3) - min(c1, c2, c3)) / abs(c3)
        return {"order": None, "Cd": c3, "gci": spread}
    ext = c3 + (c3 - c2) / (ratio**p - 1)
    gci = 1.25 * abs(c3 - c2) / (ratio**p - 1) / abs(c3)
    return {"order": p, "Cd": ext, "gci": gci}


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--shape", default="sphere",
                    help=f"{', '.join(SHAPES)} or superquadric:a,b,c,eps1,eps2")
    ap.add_argument("--Re", type=float, default=100)
    ap.add_argument("--angle", type=float, default=0)
    ap.add_argument("--levels", type=int, nargs="+", default=[1, 2, 3])
    ap.add_argument("dir")
    a = ap.parse_args(argv)
    from .singleparticle import default_domain
    up, down, side = default_domain(a.Re)
    case = Case(a.shape, a.Re, a.angle, upstream=up, downstream=down, side=side)
    res = [run_level(case, lv, Path(a.dir) / f"L{lv}") for lv in a.levels]
    if len(res) == 3:
        g = grid_study(res)
        print(f"Richardson C_D = {g['Cd']:.5g} (order {g['order']}, GCI {100 * g['gci']:.2f} %)")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
