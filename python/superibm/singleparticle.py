"""Single fixed particle in a uniform stream: the cases of the paper's
tables 1, 3 and 4 as one generator.

A case is a shape (sphere, the superellipsoid and cylinder of table 1, the
AR = 2 and 4 bodies of table 4), a Reynolds number based on the
volume-equivalent diameter d, an angle of attack and a mesh (resolution
D/dx in the uniform core, domain size in units of d).  The fluid is the
paper's air (rho = 1.2, mu = 1.8e-5); d is close to 0.1 m for every shape,
and the inlet speed is U = Re nu / d.

Orientation: the symmetry axis of a superquadric is its local z.  At
phi = 0 it points along the stream (x); phi turns it in the drag-lift
(x-y) plane towards -y, so that in Stokes flow the lift on a prolate body
points to +y (the lift direction) and C_L = (C_D,90 - C_D,0) sin phi cos phi
comes out positive.  (The paper's figures plot the lift with the opposite
sign: their C_L has a minimum at 45 degrees.)

Domain: inlet (fixed U) at -upstream d, outlet (p = 0) at +downstream d,
slip sides at +-side d; uniform cubes of D/dx in a core round the body,
graded outwards by `growth` per cell.  (A periodic cube driven by
meanVelocityForce, whose Stokes drag has the periodic-array confinement
correction, went unstable at the large time steps of the steady path
-- viscous number ~100 -- so it is not offered.)

Command line (writes into an existing case directory made from
tutorials/sphere, tutorials/superellipsoid or tutorials/cylinder):
    python -m superibm.singleparticle --shape cylinder --Re 90 --angle 45 DIR
"""

import argparse
import json
import math
import re
import shutil
import sys
from pathlib import Path

from .blockmesh import single_particle_box
from .cases import TUTORIALS

RHO = 1.2          # kg/m3, paper table 1
MU = 1.8e-5        # kg/(m s)
NU = MU / RHO      # 1.5e-5 m2/s

# name: (shape kind, half-lengths (a, b, c) or sphere diameter, eps1, eps2)
# Table 1 (c along the symmetry axis) and table 4 of the paper.
SHAPES = {
    "sphere": ("sphere", 0.1, None, None),
    "superellipsoid": ("superquadric", (0.0437, 0.0437, 0.0655), 1.0, 1.0),
    "cylinder": ("superquadric", (0.03815, 0.03815, 0.05725), 1e-4, 1.0),
    "superellipsoid-AR2": ("superquadric", (0.03969, 0.03969, 0.07938), 1.0, 1.0),
    "superellipsoid-AR4": ("superquadric", (0.0315, 0.0315, 0.126), 1.0, 1.0),
    "cylinder-AR2": ("superquadric", (0.03467, 0.03467, 0.06934), 1e-4, 1.0),
    "cylinder-AR4": ("superquadric", (0.02752, 0.02752, 0.11008), 1e-4, 1.0),
}


CUSTOM = "superquadric:"


def shape_spec(shape):
    """(kind, half-lengths or diameter, eps1, eps2) of a shape: a name of
    SHAPES, or any superquadric as 'superquadric:a,b,c,eps1,eps2' (half-
    lengths in m, c along the body axis that the angle of attack tilts)."""
    if shape in SHAPES:
        return SHAPES[shape]
    if not shape.startswith(CUSTOM):
        raise ValueError(f"unknown shape {shape}; known: {', '.join(SHAPES)} or "
                         f"{CUSTOM}a,b,c,eps1,eps2")
    try:
        a, b, c, e1, e2 = (float(v) for v in shape[len(CUSTOM):].split(","))
    except ValueError:
        raise ValueError(f"{shape}: expected {CUSTOM}a,b,c,eps1,eps2 (five numbers)") from None
    if not (min(a, b, c) > 0 and 0 < e1 <= 2 and 0 < e2 <= 2):
        raise ValueError(f"{shape}: half-lengths > 0 and 0 < eps1, eps2 <= 2")
    return ("superquadric", (a, b, c), e1, e2)


def shape_name(base, ar=None):
    """'superellipsoid', 3 -> error; 'cylinder', 2 -> 'cylinder-AR2'."""
    if ar is None:
        return base
    name = f"{base}-AR{ar:g}"
    if name not in SHAPES:
        raise ValueError(f"no {base} with AR = {ar:g} (paper table 4 has 2 and 4)")
    return name


def fv_schemes_body(ddt, div):
    """fvSchemes entries after the header: the ddt scheme and the div(phi,U)
    scheme given, Gauss linear elsewhere."""
    return f"""ddtSchemes      {{ default {ddt}; }}
gradSchemes     {{ default Gauss linear; }}
divSchemes
{{
    default         none;
    div(phi,U)      {div};
    div((nuEff*dev2(T(grad(U))))) Gauss linear;
}}
laplacianSchemes {{ default Gauss linear corrected; }}
interpolationSchemes {{ default linear; }}
snGradSchemes   {{ default corrected; }}
"""


def _beta(x, y):
    return math.exp(math.lgamma(x) + math.lgamma(y) - math.lgamma(x + y))


def volume(shape):
    kind, size, e1, e2 = shape_spec(shape)
    if kind == "sphere":
        return math.pi / 6 * size**3
    a, b, c = size
    return 2 * a * b * c * e1 * e2 * _beta(e1 / 2 + 1, e1) * _beta(e2 / 2, e2 / 2)


def equivalent_diameter(shape):
    """Diameter of the sphere of the same volume."""
    return (6 * volume(shape) / math.pi) ** (1.0 / 3.0)


def aspect_ratio(shape):
    kind, size, _, _ = shape_spec(shape)
    return 1.0 if kind == "sphere" else size[2] / size[0]


def _quat_mul(p, q):
    w1, x1, y1, z1 = p
    w2, x2, y2, z2 = q
    return (w1 * w2 - x1 * x2 - y1 * y2 - z1 * z2,
            w1 * x2 + x1 * w2 + y1 * z2 - z1 * y2,
            w1 * y2 - x1 * z2 + y1 * w2 + z1 * x2,
            w1 * z2 + x1 * y2 - y1 * x2 + z1 * w2)


def _quat(axis, deg):
    h = math.radians(deg) / 2
    n = math.sqrt(sum(v * v for v in axis))
    return (math.cos(h),) + tuple(math.sin(h) * v / n for v in axis)


def orientation(angle):
    """(axis, angle in degrees) taking the local z axis to
    (cos phi, -sin phi, 0): a turn of 90 degrees about y (z -> x) followed
    by -phi about z."""
    q = _quat_mul(_quat((0, 0, 1), -angle), _quat((0, 1, 0), 90))
    w = max(-1.0, min(1.0, q[0]))
    s = math.sqrt(max(0.0, 1 - w * w))
    deg = math.degrees(2 * math.acos(w))
    if s < 1e-12:
        return (0.0, 0.0, 1.0), 0.0
    return tuple(v / s for v in q[1:]), deg


def symmetry_axis(angle):
    """Direction of the body's symmetry axis at angle of attack phi."""
    p = math.radians(angle)
    return (math.cos(p), -math.sin(p), 0.0)


# Below this Re the steady path is SIMPLE-C (no time derivative), above it
# time marching at large maxCo (see Case)
SIMPLE_BELOW_RE = 10.0
# central differencing for div(phi,U) up to this grid Reynolds number
# U dx/nu (Re = 100 at D/dx = 8: 12.5), linearUpwind above
CENTRAL_MAX_CELL_RE = 20.0
# convection schemes a case may name
CONVECTION = {"linear": "Gauss linear", "cubic": "Gauss cubic",
              "linearUpwind": "Gauss linearUpwind grad(U)"}
# forcing entries of constant/particleProperties by name
FORCINGS = {"fraction": "", "surface": "forcing { method surface; sharpFlux yes; }"}
# pseudo time step of the SIMPLE-C iterations, in d/U: a window of W
# convective times is 10 W iterations
SIMPLE_STEP = 0.1
# iterations between the snapshots of superIbmFoam's iterationExtrapolation
# on the SIMPLE path (the steady window: 5 d/U = 50 iterations).  SIMPLE-C
# at Re 0.1 decays as a mode of ~0.4 per 50 iterations near the body and a
# far-field one of ~0.85: each jump removes the slowest (sphere, D/dx 4:
# C_D 241.37 after 323 iterations; 1000+ without)
SIMPLE_EXTRAPOLATION = 50
# The steady path's defaults, which the tutorials and validation/Allrun
# share (default_case): the Courant limit, the stop's tolerance and window
# (convective times d/U), and endTime in d/U if the stop never fires
MAX_CO = 2.0
STEADY_TOLERANCE = 1e-3
STEADY_WINDOW = 5.0
CONVECTIVE_TIMES = {"transient": 60.0, "simple": 150.0}
# grid sequencing on the SIMPLE path: the resolutions a case may start from
PRECURSORS = (4, 8, 16)


def default_precursor(algorithm, resolution):
    """Grid sequencing for SIMPLE-C: the next coarser of PRECURSORS, or
    None.  SIMPLE-C at low Re converges slowly on every scale beyond a few
    cells (C_D decays with ~150-500 iterations per e-fold at D/dx = 8), so
    a start from the converged coarse field saves most of the iterations."""
    if algorithm != "simple":
        return None
    coarser = [r for r in PRECURSORS if r < resolution]
    return max(coarser) if coarser else None


def default_case(shape, re, angle=0.0, resolution=8.0, **kw):
    """The Case of a body at Re with the defaults of the steady path (its
    box by Re, stop, endTime and precursor); kw overrides any of them."""
    up, down, side = default_domain(re)
    algorithm = kw.get("algorithm") or ("simple" if re < SIMPLE_BELOW_RE else "transient")
    params = dict(shape=shape, re=re, angle=angle, resolution=resolution,
                  upstream=up, downstream=down, side=side, max_co=MAX_CO,
                  convective_times=CONVECTIVE_TIMES[algorithm],
                  steady_tolerance=STEADY_TOLERANCE, steady_window=STEADY_WINDOW,
                  algorithm=algorithm,
                  precursor=default_precursor(algorithm, resolution))
    params.update(kw)
    return Case(**params)


class Case:
    """Parameters of one single-particle case; `write(dir)` makes it.

    algorithm (default by Re):
      transient  pimpleFoam time marching, adjustable step at max_co, capped
                 at a viscous number nu dt/dx^2 = max_viscous_number: beyond
                 ~10 the run blows up (measured at Re = 0.1 with backward
                 and Euler, 1 or 3 outer correctors; validation/
                 galilean_sphere.py's fixed sphere at Re 1 already at 4).
                 The explicit part of the viscous term,
                 nu div(dev2(T(grad U))), is not the cause: the Re 1 case
                 blows up without it too, and runs with 6 PISO correctors
                 instead of 2 or with SIMPLEC (consistent yes), so it is
                 most likely the pressure-velocity splitting, whose error
                 grows once the viscous coupling outweighs the time
                 derivative.
      simple     for Re < SIMPLE_BELOW_RE: no time derivative (steadyState),
                 SIMPLE-C (consistent) with U relaxed by 0.9, p by 1; each
                 iteration is a pseudo step of SIMPLE_STEP d/U, so the
                 steady window counts 10 iterations per d/U.  At low Re
                 time marching needs hundreds of viscous times d^2/nu to
                 settle (the drag decays like t^-1/2), SIMPLE-C a few
                 hundred iterations.
    """

    def __init__(self, shape="sphere", re=100.0, angle=0.0, resolution=8.0,
                 upstream=5.0, downstream=15.0, side=5.0,
                 growth=1.2, convective_times=30.0, max_co=MAX_CO,
                 steady_tolerance=STEADY_TOLERANCE, steady_window=STEADY_WINDOW,
                 algorithm=None,
                 max_viscous_number=1.0, steady_stop=True, initial=None,
                 precursor=None, extrapolation=None, forcing=None, convection=None):
        shape_spec(shape)   # a ValueError for an unknown or malformed shape
        self.shape, self.re, self.angle = shape, float(re), float(angle)
        self.resolution = float(resolution)
        self.upstream, self.downstream, self.side = float(upstream), float(downstream), float(side)
        self.growth = float(growth)
        self.convective_times, self.max_co = float(convective_times), float(max_co)
        self.steady_tolerance, self.steady_window = float(steady_tolerance), float(steady_window)
        if algorithm is None:
            algorithm = "simple" if self.re < SIMPLE_BELOW_RE else "transient"
        if algorithm not in ("transient", "simple"):
            raise ValueError("algorithm is transient or simple")
        self.algorithm = algorithm
        self.max_viscous_number = float(max_viscous_number)
        # keep the tutorial's steadyDrag stop (the solver ends once steady)
        self.steady_stop = bool(steady_stop)
        # initial field: Stokes flow past the equivalent sphere for the
        # SIMPLE path (see initial.py), the uniform stream otherwise
        if initial is None:
            initial = "stokes" if algorithm == "simple" else "uniform"
        if initial not in ("uniform", "stokes"):
            raise ValueError("initial is uniform or stokes")
        self.initial = initial
        # grid sequencing: the converged field of the same case at D/dx =
        # precursor (coarser) is mapped onto this mesh as the initial field
        # (validation.run_case runs it first); None: no precursor
        if precursor is not None and not (0 < float(precursor) < self.resolution):
            raise ValueError("precursor is a coarser resolution than the case's")
        self.precursor = None if precursor is None else float(precursor)
        # SIMPLE-C only: iterations between the snapshots of superIbmFoam's
        # iterationExtrapolation (None: SIMPLE_EXTRAPOLATION, 0: off)
        if extrapolation is None:
            extrapolation = SIMPLE_EXTRAPOLATION if algorithm == "simple" else 0
        if extrapolation and algorithm != "simple":
            raise ValueError("extrapolation is for the SIMPLE path only")
        self.extrapolation = int(extrapolation)
        # immersed-boundary forcing (immersedBoundary.H): "surface" = forcing {
        # method surface; sharpFlux yes; } (time marching: Re 100, D/dx 8, 5/15/5
        # d: C_D 1.1225 against the fraction method's 1.1661, CGW 1.087),
        # "fraction" = the paper's covered-fraction forcing, which the SIMPLE
        # path's cases were validated with
        if forcing is None:
            forcing = "fraction" if algorithm == "simple" else "surface"
        if forcing not in FORCINGS:
            raise ValueError(f"forcing is one of {', '.join(FORCINGS)}")
        self.forcing = forcing
        # div(phi,U): "auto" = cubic (time marching) or linear (SIMPLE-C)
        # up to a grid Reynolds number of CENTRAL_MAX_CELL_RE, linearUpwind
        # above; or a scheme name of CONVECTION
        if convection is None:
            convection = "auto"
        if convection != "auto" and convection not in CONVECTION:
            raise ValueError(f"convection is auto or one of {', '.join(CONVECTION)}")
        self.convection = convection

    # derived quantities
    @property
    def d(self):
        return equivalent_diameter(self.shape)

    @property
    def u(self):
        return self.re * NU / self.d

    @property
    def dx(self):
        return self.d / self.resolution

    @property
    def t_conv(self):
        """Convective time d/U [s]."""
        return self.d / self.u

    def params(self):
        return {k: getattr(self, k) for k in (
            "shape", "re", "angle", "resolution", "upstream", "downstream",
            "side", "growth", "convective_times", "max_co",
            "steady_tolerance", "steady_window", "algorithm", "max_viscous_number",
            "steady_stop", "initial", "precursor", "extrapolation", "forcing",
            "convection")}

    def core(self):
        """Half-width of the uniform core in units of d: the body's largest
        half-length plus a margin of two cells (at least 0.75 d)."""
        kind, size, _, _ = shape_spec(self.shape)
        half = size / 2 if kind == "sphere" else max(size)
        return max(0.75, (half + 2 * self.dx) / self.d)

    # file contents
    def particle_dict(self):
        kind, size, e1, e2 = shape_spec(self.shape)
        if kind == "sphere":
            geom = f"shape           sphere;\n        diameter        {size:g};"
        else:
            a, b, c = size
            geom = (f"shape           superquadric;\n"
                    f"        halfLengths     ({a:g} {b:g} {c:g});\n"
                    f"        epsilon1        {e1:g};\n"
                    f"        epsilon2        {e2:g};")
        axis, deg = orientation(self.angle)
        return f"""FoamFile
{{
    version     2.0;
    format      ascii;
    class       dictionary;
    object      particleProperties;
}}
// Generated by python/superibm/singleparticle.py: {self.shape}, Re = {self.re:g},
// angle of attack {self.angle:g} deg, d = {self.d:.6g} m (volume-equivalent)

rhoFluid        {RHO:g};
{FORCINGS[self.forcing]}

coefficients
{{
    Uref            {self.u:.10g};  // Re nu / d
    dragDirection   (1 0 0);
    liftDirection   (0 1 0);
}}

materials
{{
    solid
    {{
        density         1000;
    }}
}}

particles
{{
    {self.particle_name()}
    {{
        {geom}
        material        solid;
        position        (0 0 0);
        orientation     {{ axis ({axis[0]:.10g} {axis[1]:.10g} {axis[2]:.10g}); angle {deg:.10g}; }}
        motion          fixed;
    }}
}}
"""

    def mesh_dict(self):
        return single_particle_box(self.d, self.dx, self.upstream, self.downstream,
                                   self.side, self.core(), self.growth)

    def fv_solution(self):
        """Linear solvers: GAMG for U as well as p on the SIMPLE path -- at
        low Re the momentum matrix is diffusion-dominated and a smoother
        alone needs hundreds of sweeps; time marching keeps the smoother
        (GAMG diverged on the first step at Re = 100, maxCo 2, central
        convection: that matrix is not diagonally dominant)."""
        u_solver = ("solver          GAMG;\n        smoother        GaussSeidel;"
                    if self.algorithm == "simple" else
                    "solver          smoothSolver;\n        smoother        symGaussSeidel;")
        text = """FoamFile
{
    version     2.0;
    format      ascii;
    class       dictionary;
    object      fvSolution;
}
// Generated by python/superibm/singleparticle.py

solvers
{
    p
    {
        solver          GAMG;
        smoother        GaussSeidel;
        tolerance       1e-7;
        relTol          0.01;
    }
    pFinal
    {
        $p;
        relTol          0;
    }
    "(U|UFinal)"
    {
        U_SOLVER
        tolerance       1e-8;
        relTol          0;
    }
}

PIMPLE
{
    momentumPredictor   yes;
    nOuterCorrectors    1;
    nCorrectors         2;
    nNonOrthogonalCorrectors 0;
}
"""
        if self.algorithm == "simple":
            text = text.replace("nOuterCorrectors    1;\n", "nOuterCorrectors    1;\n"
                                "    consistent          yes;      // SIMPLE-C\n")
            if self.extrapolation:
                text = text.replace("nNonOrthogonalCorrectors 0;\n", "nNonOrthogonalCorrectors 0;\n"
                                    "    // jump along a slowly decaying mode (superIbmFoam)\n"
                                    f"    extrapolation {{ interval {self.extrapolation}; }}\n")
            text += """
// Only the final (single) outer iteration is ever run: relax its equations
relaxationFactors
{
    equations { U 0.9; UFinal 0.9; }
    fields    { p 1;   pFinal 1; }
}
"""
        text = text.replace("U_SOLVER", u_solver)
        return text

    def fv_schemes(self):
        ddt = "steadyState" if self.algorithm == "simple" else "backward"
        div = CONVECTION[self.convection_scheme()]
        return f"""FoamFile
{{
    version     2.0;
    format      ascii;
    class       dictionary;
    object      fvSchemes;
}}
// Generated by python/superibm/singleparticle.py

""" + fv_schemes_body(ddt, div)

    def convection_scheme(self):
        """Name (a key of CONVECTION) of the div(phi,U) scheme: central
        where the grid Reynolds number U dx/nu allows it (linearUpwind's
        diffusion added 2.7 % to the sphere's C_D at Re = 100, D/dx = 8),
        with the cubic correction when time marching (Re = 100, D/dx = 8,
        surface forcing: C_D 1.1059 against linear's 1.1225)."""
        if self.convection != "auto":
            return self.convection
        if self.re / self.resolution > CENTRAL_MAX_CELL_RE:
            return "linearUpwind"
        return "linear" if self.algorithm == "simple" else "cubic"

    def initialise(self, dest):
        """Initial fields once the mesh is made (blockMesh run in dest)."""
        if self.initial == "stokes":
            from .initial import write_stokes_initial_fields
            write_stokes_initial_fields(dest, self.d, self.u, NU)

    def particle_name(self):
        return "body" if self.shape.startswith(CUSTOM) else self.shape.replace("-", "_")

    def end_time(self):
        return self.convective_times * self.t_conv

    def write(self, dest):
        """Make the case in dest (created from the matching tutorial)."""
        dest = Path(dest)
        if not (dest / "system").is_dir():
            shutil.copytree(TUTORIALS / "sphere", dest, dirs_exist_ok=True,
                            ignore=shutil.ignore_patterns(
                                "processor*", "log.*", "postProcessing", "[1-9]*",
                                "polyMesh", "README.md", "Allrun", "Allclean", "summary"))
        (dest / "constant/particleProperties").write_text(self.particle_dict())
        (dest / "system/blockMeshDict").write_text(self.mesh_dict())
        (dest / "system/fvSolution").write_text(self.fv_solution())
        (dest / "system/fvSchemes").write_text(self.fv_schemes())
        _set(dest / "constant/transportProperties", "nu", f"{NU:g}")
        u = f"({self.u:.10g} 0 0)"
        _set(dest / "0/U", "internalField", f"uniform {u}")
        end = self.end_time()
        if self.algorithm == "simple":
            dt0 = max_dt = SIMPLE_STEP * self.t_conv
            adjust = "no"
        else:
            max_dt = min(end, self.max_viscous_number * self.dx**2 / NU)
            dt0 = min(self.max_co * self.dx / self.u, max_dt)
            adjust = "yes"
        ctrl = dest / "system/controlDict"
        for key, value in [("endTime", f"{end:.8g}"), ("deltaT", f"{dt0:.8g}"),
                           ("adjustTimeStep", adjust), ("maxCo", f"{self.max_co:g}"),
                           ("maxDeltaT", f"{max_dt:.8g}"), ("writeControl", "adjustable"),
                           ("writeInterval", f"{end:.8g}"), ("stopAt", "endTime")]:
            _set(ctrl, key, value)
        self._set_stop(ctrl)
        return dest

    def _set_stop(self, ctrl):
        """The tutorial's steadyDrag stop, the last function object of its
        controlDict, with this case's tolerance and window, or none
        (steady_stop off)."""
        text = ctrl.read_text()
        end = text.find("\n    stop\n")
        if end < 0:     # written before without the stop: the functions' brace
            end = text.rindex("}") - 1
        text = text[:end + 1]
        if self.steady_stop:
            text += STEADY_STOP.format(tolerance=self.steady_tolerance,
                                       window=self.steady_window)
        ctrl.write_text(text + "}\n")


STEADY_STOP = """    stop
    {{
        // End the run once the drag has settled: the range of every C_D
        // over the last `window` convective times d/Uref and its change
        // still to come are below `tolerance` (relative)
        type            runTimeControl;
        libs            ("libutilityFunctionObjects.so");
        conditions
        {{
            drag
            {{
                type            steadyDrag;
                tolerance       {tolerance:g};
                window          {window:g};
            }}
        }}
    }}
"""


def _set(path, key, value):
    """Set (or add) a top-level `key value;` entry in an OpenFOAM file."""
    text = Path(path).read_text()
    pat = re.compile(rf"^(\s*){re.escape(key)}\s+[^;]*;[^\n]*$", re.M)
    line = f"{key:<15} {value};"
    if pat.search(text):
        text = pat.sub(lambda m: m.group(1) + line, text, count=1)
    else:
        text = text.rstrip("\n") + "\n" + line + "\n"
    Path(path).write_text(text)


def default_domain(re):
    """Domain size (upstream, downstream, side) in d: the paper's 20/40/20
    for Re < 20, where the disturbance decays slowly (1/r in Stokes flow;
    at Re = 10, D/dx = 8, 5/15/5 raised C_D by 2.2 %: 4.378 against
    4.286); 5/15/5 above, measured to change C_D by less than the reported
    error (Re = 100, surface forcing: 1.4 % against 1.74 %)."""
    return (20.0, 40.0, 20.0) if re < 20 else (5.0, 15.0, 5.0)


def summary(case_dir):
    """C_D, C_L, C_T of a case written by this generator (mean over the
    last steady window) next to Hoelzer-Sommerfeld (and for a sphere
    Clift-Grace-Weber)."""
    from . import references as ref
    from .particles import particle_series
    case_dir = Path(case_dir)
    c = Case(**json.loads((case_dir / "case.json").read_text()))
    s = particle_series(case_dir, c.particle_name())
    t = s["Time"]
    sel = t >= t[-1] - c.steady_window * c.t_conv
    cd, cl, ct = (float(s[k][sel].mean()) for k in ("Cd", "Cl", "Ct"))
    kind, size, e1, e2 = shape_spec(c.shape)
    if kind == "sphere":
        r, src = ref.clift_grace_weber(c.re), "Clift-Grace-Weber"
    elif size[0] == size[1] and e2 == 1 and (e1 == 1 or e1 <= 1e-3):
        # spheroids and cylinders: sphericities in closed form
        sph = ref.sphericities("cylinder" if e1 < 0.5 else "spheroid", size[0], size[2],
                               c.angle)
        r, src = ref.holzer_sommerfeld(c.re, *sph), "Hoelzer-Sommerfeld"
    else:
        r, src = None, None
    against = f" ({src} {r:.4f}, {100 * (cd / r - 1):+.1f} %)" if r else " (no reference)"
    return (f"{c.shape}, Re = {c.re:g}, angle {c.angle:g} deg, D/dx = {c.resolution:g}: "
            f"C_D = {cd:.4f}{against}, "
            f"C_L = {cl:.4f}, C_T = {ct:.4f} (mean over t = {t[-1] / c.t_conv - c.steady_window:.1f}"
            f"-{t[-1] / c.t_conv:.1f} d/U)")


def add_arguments(p):
    p.add_argument("--shape", default="sphere",
                   help="sphere, superellipsoid, cylinder (with --AR 2 or 4: paper table 4), "
                        "or any superquadric:a,b,c,eps1,eps2 (half-lengths [m], c the axis)")
    p.add_argument("--AR", type=float, default=None, help="aspect ratio 2 or 4 (table 4)")
    p.add_argument("--Re", type=float, default=100)
    p.add_argument("--angle", type=float, default=0, help="angle of attack [deg]")
    p.add_argument("--resolution", type=float, default=8, help="D/dx in the core")
    p.add_argument("--upstream", type=float, default=None, help="[d], default by Re")
    p.add_argument("--downstream", type=float, default=None)
    p.add_argument("--side", type=float, default=None)
    p.add_argument("--growth", type=float, default=1.2, help="cell growth outside the core")
    p.add_argument("--convective-times", type=float, default=None,
                   help="endTime in units of d/U (a cap: the steady stop ends the run); "
                        "default by algorithm, " + ", ".join(
                            f"{k} {v:g}" for k, v in CONVECTIVE_TIMES.items()))
    p.add_argument("--maxCo", type=float, default=None,
                   help=f"Courant limit (default {MAX_CO:g}: the steady path; the forcing"
                        " is implicit)")
    p.add_argument("--algorithm", default=None, choices=("transient", "simple"),
                   help=f"default: simple below Re = {SIMPLE_BELOW_RE:g}, else transient")
    p.add_argument("--full", action="store_true",
                   help="the paper's full size: D/dx 30, domain 20/40/20 d")
    p.add_argument("--forcing", default=None, choices=tuple(FORCINGS),
                   help="default: fraction on the SIMPLE path, wall (with sharp flux) otherwise")
    p.add_argument("--convection", default=None, choices=("auto",) + tuple(CONVECTION),
                   help="div(phi,U); auto: cubic when time marching, linear on the SIMPLE"
                        f" path, linearUpwind above a grid Re of {CENTRAL_MAX_CELL_RE:g}")


def case_from_args(a):
    """The Case of the command line: default_case, as validation/Allrun
    makes it, with what the line sets."""
    kw = {k: v for k, v in (("upstream", a.upstream), ("downstream", a.downstream),
                            ("side", a.side), ("convective_times", a.convective_times),
                            ("max_co", a.maxCo), ("algorithm", a.algorithm),
                            ("forcing", a.forcing), ("convection", a.convection))
          if v is not None}
    res = a.resolution
    if a.full:
        kw.update(upstream=20.0, downstream=40.0, side=20.0)
        res = 30.0
    return default_case(shape_name(a.shape, a.AR), a.Re, a.angle, res, growth=a.growth, **kw)


def run_precursor(case_dir, log=sys.stderr):
    """Run the precursor of the case in case_dir (written by this module)
    into case_dir/precursor-r<its D/dx>, the way validation/Allrun runs it (its own
    precursors first, mesh, initial field, solver to its stop); returns
    that directory, or None if the case has none."""
    from . import validation
    case_dir = Path(case_dir)
    c = Case(**json.loads((case_dir / "case.json").read_text()))
    if not c.precursor:
        return None
    pname, pcase = validation.precursor_of(f"precursor-r{c.resolution:g}", c)
    validation.run_case(pname, pcase, runs=case_dir, log=lambda m: print(m, file=log))
    return case_dir / pname


if __name__ == "__main__":
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    add_arguments(parser)
    parser.add_argument("--summary", action="store_true",
                        help="print the coefficients of the case in DIR and stop")
    parser.add_argument("--initialise", action="store_true",
                        help="after blockMesh: write the initial fields of the case in DIR"
                             " (Stokes flow for the SIMPLE path) and stop")
    parser.add_argument("--precursor", action="store_true",
                        help="after blockMesh and --initialise: run the coarser case whose"
                             " field starts the case in DIR (the SIMPLE path's grid"
                             " sequencing) and print its directory for mapFields")
    parser.add_argument("dir")
    args = parser.parse_args()
    if args.precursor:
        pre = run_precursor(args.dir)
        print(pre or "")
        raise SystemExit(0)
    if args.summary:
        print(summary(args.dir))
        raise SystemExit(0)
    if args.initialise:
        c = Case(**json.loads((Path(args.dir) / "case.json").read_text()))
        c.initialise(args.dir)
        print(f"{args.dir}: initial field {c.initial}")
        raise SystemExit(0)
    c = case_from_args(args)
    c.write(args.dir)
    (Path(args.dir) / "case.json").write_text(json.dumps(c.params(), indent=1) + "\n")
    print(f"{args.dir}: {c.shape}, Re = {c.re:g}, angle {c.angle:g} deg, D/dx = "
          f"{c.resolution:g}, U = {c.u:.6g} m/s, d/U = {c.t_conv:.6g} s, "
          f"endTime {c.end_time():.6g} s")
