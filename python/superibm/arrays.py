"""Fixed random arrays of particles in a fully periodic cube: the drag of
dense suspensions (particle-resolved DNS as van der Hoef et al. 2005,
Beetstra et al. 2007, Tenneti et al. 2011).

A case is N fixed particles of volume-equivalent diameter d = 1 at solid
fraction phi in a periodic cube of side L = (N V_p/phi)^(1/3) with
uniform cubic cells (D/dx = `resolution`, rounded to whole cells across
L).  Positions are a seed-selected realisation of hard spheres of
diameter d + gap (minimum surface gap `gap` in units of d, 1/8 by
default: one cell at D/dx = 8, the same realisation on every grid;
periodic images respected): random points pushed apart until no pair is closer, then
hard-sphere Monte Carlo sweeps so the result does not remember the
push.  Non-spheres are placed by hard-body Monte Carlo compression of the
bodies themselves, grown by half the gap (random_bodies.py), with
isotropic random orientations or all axes along (x) or across (y) the
flow.

The solver knows nothing about periodic particles, so every particle
whose bounding sphere (plus the surface forcing's two-cell margin) crosses a
face of the cube is also written as image copies shifted by +-L; the
copies cover the cells of the part inside the cube and their loads add up
to the particle's load.

Flow: meanVelocityForce holds Ubar, the mean of U over *all* cells,
solid ones included.  Inside the fixed bodies U = 0, so that mean is
(1/V) times the flux through the fluid, i.e. the superficial velocity
U_s = (1 - phi) W (W the mean interstitial velocity).  Ubar = U_s = 1,
nu = U_s d/Re, rho = 1: Re = rho U_s d/mu is the superficial Reynolds
number of Beetstra et al. and Tenneti et al.

Its pressure-gradient source g acts on every cell, the solid ones too,
so the immersed-boundary load F_i on particle i is the total force
(the mean pressure gradient's -V_p grad P included); at steady state
sum_i F_i = rho g V.  Reported (see references.py for the conventions):
  F_total = <F_x>/(3 pi mu d U_s)   (Tenneti et al.'s F)
  F = (1 - phi) F_total             (frictional drag; van der Hoef,
                                     Beetstra: <F_x - rho g V_p>/(3 pi mu d U_s))
  the standard deviation of F_x over the particles (same scaling; the
  frictional drags F_x - rho g V_p differ from F_x by a constant), the
  mean lift |F_perp|/(3 pi mu d U_s) and the mean torque |T|/(3 pi mu d U_s d/2),
  each particle's loads averaged over the last window first.

Steady path: Re >= 10 time-marches (backward, maxCo 2, viscous number
capped at 1) in segments of one window (5 d/U_s) until the array mean of
F meets steady.estimate's criterion (range and change still to come below
1e-3); below Re 10 SIMPLE-C iterations (0.1 d/U_s each) do the same.

    python -m superibm.arrays --phi 0.3 --Re 10 --N 50 --resolution 8 DIR [--run]
"""

import argparse
import json
import math
import shutil
import time
from pathlib import Path

import numpy as np

from . import cases
from . import references as ref
from .blockmesh import periodic_cube
from .singleparticle import fv_schemes_body
from .singleparticle import equivalent_diameter, shape_spec
from .steady import estimate
from . import random_bodies

SIMPLE_BELOW_RE = 10.0
SIMPLE_STEP = 0.1          # d/U_s per SIMPLE-C iteration
MARGIN_CELLS = 3           # image copies: bounding radius + this many cells
# body axis (local z) of the imposed orientations, as quaternions (w, x, y, z)
ORIENTATIONS = {"random": None,
                "along": (math.sqrt(0.5), 0.0, math.sqrt(0.5), 0.0),     # z -> x
                "across": (math.sqrt(0.5), -math.sqrt(0.5), 0.0, 0.0)}   # z -> y


# ---------------------------------------------------------------------------
# Geometry of the realisation

def box_side(n, phi, volume):
    """Side of the cube holding n particles of `volume` at solid fraction phi."""
    return (n * volume / phi) ** (1.0 / 3.0)


def periodic_delta(a, b, length):
    """Minimum-image vectors a - b in a periodic cube."""
    d = np.asarray(a, dtype=float) - np.asarray(b, dtype=float)
    return d - length * np.round(d / length)


def pair_distances(x, length):
    """(n, n) minimum-image centre distances (inf on the diagonal)."""
    r = np.linalg.norm(periodic_delta(x[:, None, :], x[None, :, :], length), axis=-1)
    np.fill_diagonal(r, np.inf)
    return r


def _push_apart(x, length, sigma, sweeps=20000):
    """Move overlapping pairs (closer than sigma) apart by half their
    overlap each, all at once, until none is left."""
    for _ in range(sweeps):
        d = periodic_delta(x[:, None, :], x[None, :, :], length)
        r = np.linalg.norm(d, axis=-1)
        np.fill_diagonal(r, np.inf)
        over = np.clip(1.0005 * sigma - r, 0.0, None)
        if not np.any(r < sigma):
            return x
        push = (over / (2.0 * r))[..., None] * d
        x = np.mod(x + push.sum(axis=1), length)
    raise RuntimeError("random_packing: could not remove the overlaps (too dense)")


def _mc_sweeps(x, length, sigma, sweeps, rng):
    """Hard-sphere Monte Carlo: random single-particle moves that keep every
    pair at least sigma apart; the step adapts to ~40 % acceptance."""
    step = 0.2 * sigma
    for _ in range(sweeps):
        accepted = 0
        for i in rng.permutation(len(x)):
            trial = np.mod(x[i] + rng.uniform(-step, step, 3), length)
            r = np.linalg.norm(periodic_delta(x, trial, length), axis=1)
            r[i] = np.inf
            if r.min() >= sigma:
                x[i] = trial
                accepted += 1
        rate = accepted / len(x)
        step *= 1.1 if rate > 0.4 else 0.9
        step = min(step, 0.5 * length)
    return x


def random_packing(n, length, sigma, seed, sweeps=200):
    """n centres in [0, length)^3, every minimum-image pair at least sigma
    apart, drawn from numpy's default_rng(seed)."""
    rng = np.random.default_rng(seed)
    x = rng.uniform(0.0, length, (n, 3))
    x = _push_apart(x, length, sigma)
    return _mc_sweeps(x, length, sigma, sweeps, rng)


def superquadric_bounding_radius(a, b, c, e1, e2, n=400):
    """Largest |x| on the superquadric surface (paper eq. 2.7), from its
    parametric form on an n x n grid of angles, plus 0.1 % for the points
    between the samples."""
    spow = lambda v, e: np.sign(v) * np.abs(v) ** e
    eta = np.linspace(-np.pi / 2, np.pi / 2, n)[:, None]
    om = np.linspace(-np.pi, np.pi, 2 * n)[None, :]
    x = a * spow(np.cos(eta), e1) * spow(np.cos(om), e2)
    y = b * spow(np.cos(eta), e1) * spow(np.sin(om), e2)
    z = c * spow(np.sin(eta), e1) * np.ones_like(om)
    return 1.001 * float(np.sqrt(x * x + y * y + z * z).max())


def image_shifts(x, length, reach):
    """Shifts s in {-L, 0, L}^3 for which a ball of radius `reach` about
    x + s meets the cube [0, L]^3 (s = 0 always)."""
    out = []
    for sx in (-1, 0, 1):
        for sy in (-1, 0, 1):
            for sz in (-1, 0, 1):
                c = np.asarray(x) + length * np.array([sx, sy, sz])
                nearest = np.clip(c, 0.0, length)
                if np.linalg.norm(c - nearest) < reach:
                    out.append((sx, sy, sz))
    return out


# ---------------------------------------------------------------------------
# The case

FORCING = "forcing { method surface; sharpFlux yes; }"


class ArrayCase:
    """Parameters of one array case; `write(dir)` makes it (then blockMesh
    and `run_to_steady`)."""

    def __init__(self, phi=0.3, re=10.0, n=50, resolution=8.0, seed=1, gap=0.125,
                 shape="sphere", algorithm=None, max_co=2.0, window=5.0,
                 tolerance=1e-3, convective_times=None, orientation="random"):
        shape_spec(shape)   # a ValueError for an unknown or malformed shape
        if orientation not in ORIENTATIONS:
            raise ValueError(f"orientation is one of {', '.join(ORIENTATIONS)}")
        if orientation != "random" and shape_spec(shape)[0] == "sphere":
            raise ValueError("a sphere has no orientation to impose")
        self.orientation = orientation
        self._placed = None
        if not 0 < phi < 0.6:
            raise ValueError("phi must lie in (0, 0.6)")
        self.phi, self.re, self.n = float(phi), float(re), int(n)
        self.resolution, self.seed, self.gap = float(resolution), int(seed), float(gap)
        self.shape = shape
        if algorithm is None:
            algorithm = "simple" if self.re < SIMPLE_BELOW_RE else "transient"
        if algorithm not in ("simple", "transient"):
            raise ValueError("algorithm is simple or transient")
        self.algorithm = algorithm
        if not max_co > 0:
            raise ValueError("max_co must be positive")
        self.max_co, self.window, self.tolerance = float(max_co), float(window), float(tolerance)
        # cap on the run in d/U_s: time marching / SIMPLE-C pseudo time
        if convective_times is None:
            convective_times = 60.0 if algorithm == "transient" else 150.0
        self.convective_times = float(convective_times)

    def params(self):
        keys = ["phi", "re", "n", "resolution", "seed", "gap", "shape", "algorithm",
                "max_co", "window", "tolerance", "convective_times"]
        if not self.is_sphere:
            keys.append("orientation")
        return {k: getattr(self, k) for k in keys}

    @property
    def is_sphere(self):
        return shape_spec(self.shape)[0] == "sphere"

    def half_lengths(self):
        """Half-lengths (a, b, c) of a superquadric scaled to d_v = 1."""
        return np.array(shape_spec(self.shape)[1], dtype=float) * self.scale()

    # derived quantities (d = 1, U_s = 1, rho = 1)
    @property
    def nu(self):
        return 1.0 / self.re

    def scale(self):
        """Length factor taking the shape's table size to d_v = 1."""
        return 1.0 / equivalent_diameter(self.shape)

    @property
    def length(self):
        return box_side(self.n, self.phi, math.pi / 6.0)

    @property
    def cells(self):
        """Cells across the cube."""
        return max(4, round(self.length * self.resolution))

    @property
    def dx(self):
        return self.length / self.cells

    def bounding_radius(self):
        if self.is_sphere:
            return 0.5
        a, b, c = self.half_lengths()
        _, _, e1, e2 = shape_spec(self.shape)
        return superquadric_bounding_radius(a, b, c, e1, e2)

    def realisation(self):
        """(positions (n, 3), quaternions (n, 4) or None for spheres), made
        once per case."""
        if self._placed is None:
            self._placed = self._place()
        return self._placed

    def _place(self):
        if self.is_sphere:
            sigma = 1.0 + self.gap
            return random_packing(self.n, self.length, sigma, self.seed), None
        _, _, e1, e2 = shape_spec(self.shape)
        body = random_bodies.Body(self.half_lengths(), e1, e2, grow=0.5 * self.gap)
        fixed = ORIENTATIONS[self.orientation]
        q = None if fixed is None else np.tile(fixed, (self.n, 1))
        return random_bodies.compress(body, self.n, self.length,
                                      np.random.default_rng(self.seed), quaternions=q)

    def axis_angles(self):
        """(n,) angles [deg] between each body axis and the flow (x)."""
        _, q = self.realisation()
        axis_x = random_bodies.rotation_matrices(q)[:, 0, 2]
        return np.degrees(np.arccos(np.clip(np.abs(axis_x), 0.0, 1.0)))

    def copies(self):
        """[(copy name, particle index, position, quaternion)]: every
        particle and its images (see the module docstring)."""
        x, q = self.realisation()
        reach = self.bounding_radius() + MARGIN_CELLS * self.dx
        out = []
        for i, xi in enumerate(x):
            for k, s in enumerate(image_shifts(xi, self.length, reach)):
                name = f"p{i:03d}" + (f"_{k}" if any(s) else "")
                out.append((name, i, xi + self.length * np.array(s),
                            None if q is None else q[i]))
        return out

    # file contents
    def geometry_entries(self):
        kind, size, e1, e2 = shape_spec(self.shape)
        if kind == "sphere":
            return "shape sphere; diameter 1;"
        a, b, c = (s * self.scale() for s in size)
        return (f"shape superquadric; halfLengths ({a:.10g} {b:.10g} {c:.10g}); "
                f"epsilon1 {e1:g}; epsilon2 {e2:g};")

    def particle_dict(self):
        geom = self.geometry_entries()
        lines = []
        for name, _, x, q in self.copies():
            rot = "" if q is None else f" quaternion ({' '.join(f'{v:.12g}' for v in q)});"
            lines.append(f"    {name} {{ {geom} material solid; "
                         f"position ({x[0]:.12g} {x[1]:.12g} {x[2]:.12g});{rot} motion fixed; }}")
        body = "\n".join(lines)
        return f"""{_header('dictionary', 'particleProperties')}
// Generated by python/superibm/arrays.py: {self.n} x {self.shape}, phi = {self.phi:g},
// seed {self.seed}, orientation {'-' if self.is_sphere else self.orientation},
// cube side {self.length:.8g}, {self.cells}^3 cells; names p<i>_<k> are periodic images of p<i>

rhoFluid        1;
{FORCING}

coefficients {{ Uref 1; dragDirection (1 0 0); liftDirection (0 1 0); }}

materials {{ solid {{ density 1000; }} }}

particles
{{
{body}
}}
"""

    def fv_options(self):
        return f"""{_header('dictionary', 'fvOptions')}
// The mean of U over all cells (solid ones hold U = 0): the superficial velocity
driveFlow
{{
    type            meanVelocityForce;
    selectionMode   all;
    fields          (U);
    Ubar            (1 0 0);
    relaxation      1;
}}
"""

    def fv_schemes(self):
        ddt, div = (("steadyState", "Gauss linear") if self.algorithm == "simple"
                    else ("backward", "Gauss cubic"))
        return _header("dictionary", "fvSchemes") + "\n" + fv_schemes_body(ddt, div)

    def fv_solution(self):
        """GAMG for U on the SIMPLE path (diffusion-dominated), a smoother
        when time marching (as singleparticle.Case)."""
        simple = self.algorithm == "simple"
        u_solver = ("solver GAMG; smoother GaussSeidel;" if simple
                    else "solver smoothSolver; smoother symGaussSeidel;")
        extra = ("    consistent          yes;\n" if simple else "")
        relax = ("\nrelaxationFactors\n{\n    equations { U 0.9; UFinal 0.9; }\n"
                 "    fields    { p 1;   pFinal 1; }\n}\n" if simple else "")
        return f"""{_header('dictionary', 'fvSolution')}
solvers
{{
    p {{ solver GAMG; smoother GaussSeidel; tolerance 1e-7; relTol 0.01; }}
    pFinal {{ $p; relTol 0; }}
    "(U|UFinal)" {{ {u_solver} tolerance 1e-8; relTol 0; }}
}}

PIMPLE
{{
    momentumPredictor   yes;
    nOuterCorrectors    1;
{extra}    nCorrectors         2;
    nNonOrthogonalCorrectors 0;
    pRefCell            0;
    pRefValue           0;
}}
{relax}"""

    def control_dict(self, end_time):
        """controlDict of a segment ending at end_time; writes every window
        (OpenFOAM counts write times from the start time of the run, here the
        previous segment's end)."""
        if self.algorithm == "simple":
            dt = max_dt = SIMPLE_STEP
            adjust = "no"
        else:
            # the interstitial peak is a few U_s; the viscous cap as singleparticle
            max_dt = self.dx**2 / self.nu
            dt = min(self.max_co * self.dx / 3.0, max_dt)
            adjust = "yes"
        return f"""{_header('dictionary', 'controlDict')}
application     superIbmFoam;
startFrom       latestTime;
startTime       0;
stopAt          endTime;
endTime         {end_time:.8g};
deltaT          {dt:.8g};
adjustTimeStep  {adjust};
maxCo           {self.max_co:g};
maxDeltaT       {max_dt:.8g};
writeControl    adjustable;
writeInterval   {self.window:.8g};
purgeWrite      2;
writeFormat     binary;
writePrecision  10;
writeCompression off;
timeFormat      general;
timePrecision   8;
runTimeModifiable false;

functions
{{
    // every particle's loads: read_loads sums them
    particles {{ type particleLoads; libs ("libsuperIbm.so"); particles (".*"); }}
}}
"""

    def write(self, dest):
        """Make the case in dest from tutorials/periodicSphereStokes."""
        dest = Path(dest)
        if dest.exists():
            shutil.rmtree(dest)
        cases.copy_case("periodicSphereStokes", dest)
        for f in ("Allrun", "Allclean"):
            (dest / f).unlink(missing_ok=True)
        files = {"system/blockMeshDict": periodic_cube(self.length, self.cells),
                 "constant/particleProperties": self.particle_dict(),
                 "constant/fvOptions": self.fv_options(),
                 "system/fvSchemes": self.fv_schemes(),
                 "system/fvSolution": self.fv_solution(),
                 "system/controlDict": self.control_dict(self.window)}
        for path, text in files.items():
            (dest / path).write_text(text)
        cases.set_entry(dest / "constant/transportProperties", "nu", f"{self.nu:.10g}")
        cases.set_entry(dest / "0/U", "internalField", "uniform (1 0 0)")
        (dest / "case.json").write_text(json.dumps(self.params(), indent=1) + "\n")
        return dest


def _header(cls, obj):
    return (f"FoamFile\n{{\n    version     2.0;\n    format      ascii;\n"
            f"    class       {cls};\n    object      {obj};\n}}")


# ---------------------------------------------------------------------------
# Running and reading

def read_loads(case):
    """(t, F, T): time (steps,), force and torque (particles, steps, 3) of
    every particle, its image copies added up."""
    from .particles import particle_series
    stems = sorted({f.stem for f in (Path(case) / "postProcessing/particles").glob("*/*.dat")})
    groups = {}
    for stem in stems:
        groups.setdefault(stem.split("_")[0], []).append(stem)
    t, forces, torques = None, [], []
    for name in sorted(groups):
        f = t_ = 0
        for stem in groups[name]:
            s = particle_series(case, stem)
            n = len(s["Time"]) if t is None else len(t)
            t_ = s["Time"][:n]
            f = f + np.stack([s[k][:n] for k in ("Fx", "Fy", "Fz", "Tx", "Ty", "Tz")], axis=1)
        t = t_
        forces.append(f[:, :3])
        torques.append(f[:, 3:])
    return np.asarray(t), np.array(forces), np.array(torques)


def pressure_gradient(case):
    """The last meanVelocityForce gradient g [m/s2] in the case's logs."""
    g = None
    for log in sorted(Path(case).glob("log.superIbmFoam*")):
        for line in log.read_text().splitlines():
            if "pressure gradient = " in line:
                g = float(line.rsplit("=", 1)[1])
    return g


def stokes_scale(case):
    """3 pi mu d U_s of the case (rho = d = U_s = 1)."""
    return 3 * math.pi * case.nu


def _run_segment(d, log, attempts=3):
    """superIbmFoam (niced) in d; a run ended by a signal (no FOAM FATAL in
    its log) starts again from the last written time."""
    for attempt in range(attempts):
        try:
            return cases.run(d, "nice", "-n", "10", "superIbmFoam",
                             log=log if attempt == 0 else f"{log}.retry{attempt}")
        except RuntimeError as err:
            if "FOAM FATAL" in str(err) or attempt == attempts - 1:
                raise


def _segment_cpu(d, k):
    """CPU seconds of segment k (its retries included)."""
    return cases.cpu_seconds(d, f"log.superIbmFoam.{k:02d}*")


def written_times(d):
    """Written times of the case in d (the 0 directory included)."""
    out = []
    for p in Path(d).iterdir():
        try:
            out.append(float(p.name))
        except ValueError:
            continue
    return sorted(out)


def _segments(d):
    f = Path(d) / "segments.json"
    return json.loads(f.read_text()) if f.is_file() else []


def run_to_steady(d, case, log=print):
    """Time-march (or iterate) the case in d (written, meshed) in segments
    of one window until the array mean of F_x settles; returns wall time,
    steps and whether it did.  A case stopped part-way resumes at the
    segment after its last written time (segments.json keeps the wall time
    of the segments done)."""
    d = Path(d)
    done = _segments(d)
    last = written_times(d)[-1]
    end, k, steady = last + case.window, len(done), False
    wall = sum(s["wall_time"] for s in done)
    while True:
        (d / "system/controlDict").write_text(case.control_dict(end))
        start = time.time()
        _run_segment(d, f"log.superIbmFoam.{k:02d}")
        wall += time.time() - start
        done.append({"end": end, "wall_time": time.time() - start,
                     "cpu_time": _segment_cpu(d, k)})
        (d / "segments.json").write_text(json.dumps(done) + "\n")
        t, f, _ = read_loads(d)
        est = estimate(t, f[:, :, 0].mean(axis=0), case.window)
        log(f"arrays: {d.name}: t = {t[-1]:.4g}, F_total = "
            f"{f[:, -1, 0].mean() / stokes_scale(case):.5g}, estimate {est}")
        if est is not None and max(est) < case.tolerance:
            steady = True
            break
        if end >= case.convective_times - 1e-9:
            break
        end, k = end + case.window, k + 1
    cpu = sum(s.get("cpu_time") or _segment_cpu(d, j) or 0.0 for j, s in enumerate(done))
    return {"wall_time": wall, "cpu_time": cpu, "steps": int(len(t)), "end_time": float(t[-1]),
            "steady": steady, "to_come": None if est is None else est[1]}


def analyse(d, case):
    """The normalised loads over the last window (see the module docstring)."""
    t, f, torque = read_loads(d)
    sel = t >= t[-1] - case.window
    fm, tm = f[:, sel, :].mean(axis=1), torque[:, sel, :].mean(axis=1)
    scale = stokes_scale(case)
    f_total = float(fm[:, 0].mean() / scale)
    g = pressure_gradient(d)
    volume = case.length**3
    return {
        "F_total": f_total,
        "F": (1 - case.phi) * f_total,
        "F_std": float(fm[:, 0].std(ddof=1) / scale),
        "lift": float(np.linalg.norm(fm[:, 1:], axis=1).mean() / scale),
        "torque": float(np.linalg.norm(tm, axis=1).mean() / (scale * 0.5)),
        "F_window_range": float(np.ptp(f[:, sel, 0].mean(axis=0)) / (scale * f_total)),
        "gradient": g,
        # sum of the loads against the driving force rho g V (steady: 0)
        "balance": None if g is None else float(fm[:, 0].sum() / (g * volume) - 1),
    }


def references(phi, re):
    """{law: F} of references.ARRAY_LAWS at (phi, Re), common convention."""
    return {name: law(phi, re) for name, law in ref.ARRAY_LAWS.items()}


def resumable(d, case):
    """Whether d holds this case, meshed and with its particles' series."""
    f = Path(d) / "case.json"
    return (f.is_file() and json.loads(f.read_text()) == case.params()
            and (Path(d) / "constant/polyMesh/owner").is_file())


def make_and_run(d, case, log=print):
    """Write, mesh and run the case in d (or resume it there); returns the
    result dict."""
    d = Path(d)
    if resumable(d, case):
        log(f"arrays: {d.name}: resuming after t = {written_times(d)[-1]:g}")
    else:
        case.write(d)
        cases.run(d, "blockMesh")
    run = run_to_steady(d, case, log)
    res = {"params": case.params(), "cells": cases.number_of_cells(d),
           "length": case.length, "D_dx": 1.0 / case.dx,
           "copies": len(case.copies()), **run, **analyse(d, case)}
    res["core_seconds"] = res["cpu_time"]      # serial
    return res


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--phi", type=float, default=0.3)
    p.add_argument("--Re", type=float, default=10.0)
    p.add_argument("--N", type=int, default=50)
    p.add_argument("--resolution", type=float, default=8.0, help="D/dx")
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--gap", type=float, default=0.125, help="minimum surface gap [d]")
    p.add_argument("--shape", default="sphere")
    p.add_argument("--orientation", default="random", choices=sorted(ORIENTATIONS))
    p.add_argument("--max-co", type=float, default=2.0, help="maxCo when time marching")
    p.add_argument("--run", action="store_true", help="mesh, run to steady, print the loads")
    p.add_argument("dir")
    a = p.parse_args(argv)
    c = ArrayCase(phi=a.phi, re=a.Re, n=a.N, resolution=a.resolution, seed=a.seed,
                  gap=a.gap, shape=a.shape, orientation=a.orientation, max_co=a.max_co)
    if not a.run:
        c.write(a.dir)
        print(f"{a.dir}: {c.n} {c.shape}, phi {c.phi:g}, L = {c.length:.5g}, "
              f"{c.cells}^3 cells, {len(c.copies())} copies")
        return 0
    res = make_and_run(a.dir, c)
    print(json.dumps({k: v for k, v in res.items() if k != "params"}, indent=1))
    for name, value in references(c.phi, c.re).items():
        print(f"  {name}: {value:.4f} ({100 * (res['F'] / value - 1):+.1f} %)")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
