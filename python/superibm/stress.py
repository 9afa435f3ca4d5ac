"""Stress cases of the coupled solver (validation/stress.py and
tests/test_stress.py): free particles in a closed box of still fluid,
generated from their parameters, run without raising, and the outcome
read from the log and the outputs.

A case is a closed box of uniform cubes (wall patch `walls`, no slip) with
DEM walls on its six faces; the particles are free. Outcomes:
- pass: the run reached endTime, every checked quantity is finite, the
  particle count is constant, the largest overlap of bed.dat is below
  OVERLAP_BOUND, and the case's own checks (momentum balance, rebound) hold;
- refused: non-zero exit with a FOAM FATAL ERROR and its message, no signal;
- fail: a signal or uncaught exception, NaN in the log or the outputs, a
  lost particle, or a check that does not hold (silent nonsense)."""

import math
import re
import subprocess
import time
from pathlib import Path

import numpy as np

from . import cases
from .bed import bed_series
from .blockmesh import closed_box
from .particles import particle_series

HEADER = "FoamFile { version 2.0; format ascii; class dictionary; object %s; }\n"

# bedMonitor's default maxOverlap: the largest contact overlap over the
# smaller body's smallest half-length that the run accepts
OVERLAP_BOUND = 0.25

# In the log of a run ended by a signal (OpenFOAM's handlers print the
# stack) or by an uncaught exception; the start-up banner's "sigFpe :
# Enabling floating point exception trapping" (or "trapFpe: Floating
# point exception trapping enabled") is none of these: lines that say
# "trapping" are left out
SIGNALS = ("sigHandler", "Segmentation fault", "terminate called",
           "Floating point exception", "Aborted")

DEFAULT_MATERIAL = {"youngsModulus": 1e7, "poissonsRatio": 0.3}


# ------------------------------------------------------------------ shapes

def beta(x, y):
    return math.exp(math.lgamma(x) + math.lgamma(y) - math.lgamma(x + y))


def superquadric_volume(a, b, c, e1, e2):
    """V = 2abc e1 e2 B(e1/2 + 1, e1) B(e2/2, e2/2)"""
    return 2 * a * b * c * e1 * e2 * beta(e1 / 2 + 1, e1) * beta(e2 / 2, e2 / 2)


class Shape:
    """A sphere (half-lengths equal, exponents 1) or a superquadric of
    half-lengths (a, b, c) = scale * (ax, ay, az) and exponents eps1, eps2,
    scaled to the volume-equivalent diameter d."""

    def __init__(self, d, aspect=(1, 1, 1), eps1=1.0, eps2=1.0):
        unit = superquadric_volume(*aspect, eps1, eps2)
        s = (math.pi * d**3 / 6 / unit) ** (1 / 3)
        self.half = tuple(s * x for x in aspect)
        self.eps1, self.eps2, self.d = eps1, eps2, d
        self.sphere = len(set(aspect)) == 1 and eps1 == 1 and eps2 == 1

    @property
    def volume(self):
        return math.pi * self.d**3 / 6

    @property
    def min_half(self):
        return min(self.half)

    @property
    def contact_radius(self):
        """The Hertz radius the DEM uses: the radius of a sphere, the
        volume-equivalent radius of any other shape (src/superDEM/README.md)."""
        return self.half[0] if self.sphere else self.d / 2

    def entry(self):
        if self.sphere:
            return f"shape sphere; diameter {2 * self.half[0]:.10g};"
        a, b, c = self.half
        return (f"shape superquadric; halfLengths ({a:.10g} {b:.10g} {c:.10g});"
                f" epsilon1 {self.eps1:g}; epsilon2 {self.eps2:g};")


def effective_modulus(e1, nu1, e2, nu2):
    return 1 / ((1 - nu1**2) / e1 + (1 - nu2**2) / e2)


def hertz_force(e_eff, r_eff, delta):
    return 4 / 3 * e_eff * math.sqrt(r_eff) * max(delta, 0) ** 1.5


def hertz_max_overlap(m_eff, r_eff, e_eff, v):
    """Peak overlap of an undamped Hertz impact at speed v."""
    return (15 * m_eff * v**2 / (16 * e_eff * math.sqrt(r_eff))) ** 0.4


# ------------------------------------------------------------------ cases

def box_case(dest, lengths, dx, particles, *, rho_fluid=1000.0, nu=1e-4,
             gravity=(0, 0, -9.81), material=None, end_time=0.1, delta_t=1e-3,
             adjust=False, max_co=0.5, max_delta_t=1.0, extra=""):
    """A closed box [0, L]^3 of cubes of side ~dx in dest, fluid at rest,
    DEM walls on its faces, the given particles (name: entries in the
    particle dictionary without the material) of material `solid`
    (density 1000 unless a particle sets its own; youngsModulus and
    poissonsRatio from `material`); blockMesh done."""
    dest = Path(dest)
    for sub in ("0", "constant", "system"):
        (dest / sub).mkdir(parents=True, exist_ok=True)
    n = [max(1, round(L / dx)) for L in lengths]
    (dest / "system/blockMeshDict").write_text(closed_box(lengths, n))
    (dest / "system/controlDict").write_text(HEADER % "controlDict" + f"""
application superIbmFoam;
startFrom latestTime; startTime 0; stopAt endTime; endTime {end_time:.10g};
deltaT {delta_t:.10g};
writeControl {'adjustableRunTime' if adjust else 'runTime'}; writeInterval {end_time:.10g};
purgeWrite 0; writeFormat ascii; writePrecision 10; writeCompression off;
timeFormat general; timePrecision 10; runTimeModifiable false;
adjustTimeStep {'yes' if adjust else 'no'}; maxCo {max_co:g}; maxDeltaT {max_delta_t:.10g};
functions {{ particles {{ type particleLoads; libs ("libsuperIbm.so"); }}
             bed {{ type bedSeries; libs ("libsuperIbm.so"); }} }}
""")
    (dest / "system/fvSchemes").write_text(HEADER % "fvSchemes" + """
ddtSchemes { default Euler; }
gradSchemes { default Gauss linear; }
divSchemes { default none; div(phi,U) Gauss linearUpwind grad(U);
             div((nuEff*dev2(T(grad(U))))) Gauss linear; }
laplacianSchemes { default Gauss linear corrected; }
interpolationSchemes { default linear; }
snGradSchemes { default corrected; }
""")
    (dest / "system/fvSolution").write_text(HEADER % "fvSolution" + """
solvers
{
    p { solver GAMG; smoother DIC; tolerance 1e-9; relTol 0.01; }
    pFinal { $p; relTol 0; }
    "(U|UFinal)" { solver smoothSolver; smoother symGaussSeidel; tolerance 1e-10; relTol 0; }
}
PIMPLE { momentumPredictor yes; nOuterCorrectors 1; nCorrectors 2;
         nNonOrthogonalCorrectors 0; pRefCell 0; pRefValue 0; }
""")
    (dest / "constant/transportProperties").write_text(
        HEADER % "transportProperties" + f"transportModel Newtonian;\nnu {nu:.10g};\n")
    (dest / "constant/turbulenceProperties").write_text(
        HEADER % "turbulenceProperties" + "simulationType laminar;\n")
    field = HEADER.replace("class dictionary", "class %s")
    (dest / "0/U").write_text(field % ("volVectorField", "U") + """
dimensions [0 1 -1 0 0 0 0];
internalField uniform (0 0 0);
boundaryField { walls { type noSlip; } }
""")
    (dest / "0/p").write_text(field % ("volScalarField", "p") + """
dimensions [0 2 -2 0 0 0 0];
internalField uniform 0;
boundaryField { walls { type zeroGradient; } }
""")
    mat = dict(DEFAULT_MATERIAL, **(material or {}))
    body = "\n".join(f"    {name} {{ {entries} material solid; motion free; }}"
                     for name, entries in particles.items())
    lx, ly, lz = lengths
    (dest / "constant/particleProperties").write_text(
        HEADER % "particleProperties" + f"""
rhoFluid {rho_fluid:.10g};
gravity ({' '.join(f'{g:g}' for g in gravity)});
{extra}
materials
{{
    solid {{ density 1000; youngsModulus {mat['youngsModulus']:g};
            poissonsRatio {mat['poissonsRatio']:g}; }}
}}
walls {{ box {{ type box; min (0 0 0); max ({lx:.10g} {ly:.10g} {lz:.10g}); material solid; }} }}
particles
{{
{body}
}}
""")
    cases.run(dest, "blockMesh")
    return dest


def run(case, app="superIbmFoam"):
    """Run app in case without raising: (return code, wall seconds); the
    log is log.<app>."""
    start = time.time()
    with open(Path(case) / f"log.{app}", "w") as f:
        res = subprocess.run([app], cwd=case, env=cases.foam_env(), stdout=f,
                             stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL)
    return res.returncode, time.time() - start


def fatal_message(log):
    """The text of the first FOAM FATAL error of a log, on one line."""
    m = re.search(r"--> FOAM FATAL.*?\n(.*?)(?:\n\s*\n|FOAM exiting|$)", log, re.S)
    if not m:
        return ""
    return " ".join(m.group(1).split())


NAN = re.compile(r"(?<![A-Za-z])(nan|-nan|inf)(?![A-Za-z])", re.I)


def run_outcome(case, returncode, app="superIbmFoam"):
    """(outcome, message) from the exit code and the log alone: 'fail' for
    a signal, an uncaught exception or NaN in the log, 'refused' for a
    FOAM FATAL stop, None when the run ended normally (the case's checks
    decide)."""
    log = (Path(case) / f"log.{app}").read_text(errors="replace")
    scan = "\n".join(line for line in log.splitlines() if "trapping" not in line)
    for s in SIGNALS:
        if s in scan:
            return "fail", f"signal: {s!r} in the log"
    if returncode < 0:
        return "fail", f"killed by signal {-returncode}"
    body = log[log.find("Starting time loop"):] if "Starting time loop" in log else log
    nan = NAN.search(body)
    if "FOAM FATAL" in log:
        if returncode == 0:
            return "fail", "FOAM FATAL in the log of a run that exited 0"
        msg = fatal_message(log)
        return ("refused", msg) if msg else ("fail", "FOAM FATAL without a message")
    if returncode != 0:
        return "fail", f"exit code {returncode} without a FOAM FATAL error"
    if nan:
        line = body[max(0, nan.start() - 60):nan.end() + 20].replace("\n", " ")
        return "fail", f"non-finite number in the log: ...{line}..."
    if "End" not in log.splitlines()[-3:] and not log.rstrip().endswith("End"):
        return "fail", "the log does not end with End"
    return None, ""


# ------------------------------------------------------------------ checks

def common_checks(case, n_particles):
    """bed.dat of a finished run: finite, constant particle count, largest
    overlap below OVERLAP_BOUND. (failures, bed series)"""
    bed = bed_series(case)
    bad = []
    for k, v in bed.items():
        if not np.all(np.isfinite(v)):
            bad.append(f"bed.dat {k} not finite")
    if np.any(bed["particles"] != n_particles):
        bad.append(f"particle count {sorted(set(bed['particles']))}, {n_particles} at the start")
    if bed["maxOverlap"].max() >= OVERLAP_BOUND:
        bad.append(f"overlap {bed['maxOverlap'].max():.3g} >= {OVERLAP_BOUND}")
    return bad, bed


def series(case, name):
    """The particle's time series and the names of its non-finite columns."""
    s = particle_series(case, name)
    bad = [f"{name}.dat {k} not finite" for k, v in s.items() if not np.all(np.isfinite(v))]
    return s, bad


def end_time_reached(end_time, s):
    """The series s reaches end_time (to its 10 written digits)."""
    return abs(s["Time"][-1] - end_time) <= 1e-6 * end_time


# --------------------------------------------------------------- scenarios

class Scenario:
    """One stress case: name, group, parameters, how to build it in a
    folder, and its own checks of a finished run (a list of failures and a
    dict of measured values)."""

    def __init__(self, name, group, params, build, check, end_time, particles):
        self.name, self.group, self.params = name, group, params
        self.build, self.check = build, check
        self.end_time, self.particles = end_time, particles

    def evaluate(self, dest):
        """Build in dest, run superIbmFoam, classify: a row (dict)."""
        case = self.build(Path(dest))
        rc, wall = run(case)
        outcome, message = run_outcome(case, rc)
        measured = {}
        if outcome is None:
            bad, bed = common_checks(case, len(self.particles))
            for name in self.particles:
                s, b = series(case, name)
                bad += b
                if not end_time_reached(self.end_time, s):
                    bad.append(f"{name}: last time {s['Time'][-1]:g} before endTime")
            if not bad:
                b, measured = self.check(case)
                bad += b
            measured.setdefault("maxOverlap", float(bed["maxOverlap"].max()))
            measured["steps"] = len(bed["time"])
            outcome, message = ("fail", "; ".join(bad)) if bad else ("pass", "")
        co = max_courant(case)
        if co is not None:
            measured["maxCo"] = co
        return {"case": self.name, "group": self.group,
                "parameters": " ".join(f"{k}={v:g}" if isinstance(v, float) else f"{k}={v}"
                                       for k, v in self.params.items()),
                "outcome": outcome, "message": message,
                "measured": " ".join(f"{k}={v:.4g}" if isinstance(v, float) else f"{k}={v}"
                                     for k, v in measured.items()),
                "wall_seconds": f"{wall:.1f}"}


def max_courant(case):
    log = (Path(case) / "log.superIbmFoam").read_text(errors="replace")
    co = [float(x) for x in re.findall(r"Courant Number mean: \S+ max: (\S+)", log)
          if re.fullmatch(r"[-+0-9.eE]+", x)]
    return max(co) if co else None


D = 0.01            # volume-equivalent diameter of every body [m]
RHO_F = 1000.0      # fluid density [kg/m3]
G = 9.81
VIRTUAL_MASS = 2    # immersedBoundary's default C_v

# Bodies of the density-ratio group: shape and orientation (lying
# spheroid, standing cylinder)
BODIES = {
    "sphere": (dict(), None),
    "superellipsoid-AR4": (dict(aspect=(1, 1, 4)), "orientation { axis (1 0 0); angle 90; }"),
    "cylinder": (dict(aspect=(1, 1, 2), eps1=1e-4), None),
}


def _extents(shape, orientation):
    a, b, c = shape.half
    return (a, c, b) if orientation else (a, b, c)


def resting_check(shape, name, ratio, material, rho_f, gap, virtual_mass=VIRTUAL_MASS,
                  tol=0.05):
    """The vertical momentum balance at endTime, of a body either
    - resting on the floor (ratio > 1) or the lid, touching it and slower
      than 2 % of its free-fall or Stokes speed: the Hertz force of the
      reported overlap plus the hydrodynamic force balance its weight less
      buoyancy within tol of that weight; or
    - settling (rising) steadily, not touching, its vertical acceleration
      over the last step below 1 % of its reduced gravity: the
      hydrodynamic force alone balances that weight within tol.
    The hydrodynamic force is F' of the virtual-mass update, the force the
    DEM was given (it lags F by a few steps after a bounce)."""
    e = material.get("youngsModulus", DEFAULT_MATERIAL["youngsModulus"])
    nu = material.get("poissonsRatio", DEFAULT_MATERIAL["poissonsRatio"])
    e_eff = effective_modulus(e, nu, e, nu)

    def check(case, nu_fluid):
        bed = bed_series(case)
        s = particle_series(case, name)
        g_red = G * abs(1 - 1 / ratio)
        v_stokes = abs(ratio - 1) * rho_f * G * shape.d**2 / (18 * rho_f * nu_fluid)
        v_ref = min(v_stokes, math.sqrt(2 * g_red * max(gap, shape.d * 0.01)))
        speed = math.sqrt(s["Ux"][-1]**2 + s["Uy"][-1]**2 + s["Uz"][-1]**2)
        accel = abs(s["Uz"][-1] - s["Uz"][-2]) / (s["Time"][-1] - s["Time"][-2])
        weight = bed["netWeight"][-1]
        hydro = virtual_mass_force(s["Fz"], virtual_mass / ratio, start=weight)[-1]
        touching = bed["wallContacts"][-1] >= 1
        measured = {"speed": speed, "hydroUp/W": float(hydro / weight)}
        bad = []
        if touching and speed <= 0.02 * v_ref:
            delta = bed["maxOverlap"][-1] * shape.min_half
            contact = hertz_force(e_eff, shape.contact_radius, delta) * (1 if ratio > 1 else -1)
            residual = (contact + hydro - weight) / abs(weight)
            measured.update(state="resting", overlapEnd=float(bed["maxOverlap"][-1]),
                            balance=residual)
            if abs(residual) > tol:
                bad.append(f"at rest: contact + hydrodynamic force - net weight ="
                           f" {residual:+.3g} W (tolerance {tol:g})")
        elif not touching and accel <= 0.01 * g_red:
            residual = (hydro - weight) / abs(weight)
            measured.update(state="settling", balance=residual)
            if abs(residual) > tol:
                bad.append(f"settling steadily: hydrodynamic force - net weight ="
                           f" {residual:+.3g} W (tolerance {tol:g})")
        else:
            bad.append(f"neither at rest nor settling steadily at endTime: {speed:.3g} m/s,"
                       f" acceleration {accel:.3g} m/s2, "
                       + ("touching" if touching else "not touching"))
        return bad, measured
    return check


def settle(body, ratio, *, shape=None, orientation=None, nu=1e-4, gap=1e-3,
           adjust=True, max_co=0.5, delta_t=None, end_time=None, name=None,
           group="density", material=None, params=None, virtual_mass=None,
           virtual_inertia=None):
    """A free body settling (ratio > 1) onto the floor or rising (ratio < 1)
    to the lid of a closed box from `gap` away, in fluid of viscosity nu,
    run until it rests; checked by resting_check."""
    if shape is None:
        kw, orientation = BODIES[body]
        shape = Shape(D, **kw)
    material = material or {}
    dx = min(D / 6, shape.min_half / 3)
    ex, ey, ez = _extents(shape, orientation)
    margin = max(4 * dx, D / 2)
    lengths = (2 * ex + 2 * margin, 2 * ey + 2 * margin, 2 * ez + gap + 0.75 * D)
    lengths = tuple(round(L / dx) * dx for L in lengths)
    z = ez + gap if ratio > 1 else lengths[2] - ez - gap
    v_stokes = abs(ratio - 1) * G * D**2 / (18 * nu)
    if end_time is None:
        end_time = 0.15 + 30 * gap / min(v_stokes, math.sqrt(2 * G * gap))
    viscous = dx**2 / nu        # viscous number 1
    if delta_t is None:
        delta_t = min(viscous, 0.2 * dx / math.sqrt(2 * G * max(gap, 1e-3)))
    entries = (f"{shape.entry()} density {ratio * RHO_F:.10g};"
               f" position ({lengths[0] / 2:.10g} {lengths[1] / 2:.10g} {z:.10g});"
               + (f" {orientation}" if orientation else ""))
    check = resting_check(shape, "p", ratio, material, RHO_F, gap,
                          VIRTUAL_MASS if virtual_mass is None else virtual_mass)
    extra = ("" if virtual_mass is None else f"virtualMass {virtual_mass:g};") \
        + ("" if virtual_inertia is None else f" virtualInertia {virtual_inertia:g};")

    def build(dest):
        return box_case(dest, lengths, dx, {"p": entries}, nu=nu, material=material,
                        end_time=end_time, delta_t=delta_t, adjust=adjust, max_co=max_co,
                        max_delta_t=viscous, extra=extra)

    p = params or {"body": body, "ratio": float(ratio)}
    if virtual_mass is not None:
        p["virtualMass"] = float(virtual_mass)
    if virtual_inertia is not None:
        p["virtualInertia"] = float(virtual_inertia)
    tag = ("" if virtual_mass is None else f"-vm{virtual_mass:g}") \
        + ("" if virtual_inertia is None else f"-vi{virtual_inertia:g}")
    return Scenario(name or f"density-{body}-{ratio:g}{tag}", group, p, build,
                    lambda case: check(case, nu), end_time, ["p"])


def virtual_mass_force(force, c, start=0.0):
    """The force the DEM advances a free particle with, from the series of
    its hydrodynamic force (one component): with the virtual-mass update of
    immersedBoundary::moveParticles, F'_n = (F_n + c m a_(n-1) - c G)/(1 + c)
    and a_(n-1) = (F'_(n-1) + G)/m, so F'_n = (F_n + c F'_(n-1))/(1 + c),
    G (gravity less buoyancy) dropping out except at the start, where the
    last acceleration is 0: F'_(-1) = start = -G."""
    out = np.empty_like(force)
    last = start
    for k, f in enumerate(force):
        last = (f + c * last) / (1 + c)
        out[k] = last
    return out


IMPACT_DENSITY = 2500.0     # glass in water: rho_p/rho_f 2.5


def impact(target, speed, youngs, *, nu=1e-4, gap=1e-3, max_co=0.5):
    """A sphere (d = D, glass-like 2500 kg/m3) thrown at `speed` onto the
    floor (target wall) or onto a resting sphere (target particle) in a
    closed box without gravity, material E = youngs; adjustTimeStep with
    maxCo max_co (the particle's own limit maxParticleCo 0.5 and the DEM
    sub-steps also limit the step). Checked: the peak overlap is below
    OVERLAP_BOUND and at most 1.1 times the dry Hertz peak overlap at that
    speed, the body rebounds no faster than it came, nobody passes through
    the other, and with two spheres the particles' momentum changes only by
    the hydrodynamic impulse the DEM was given (relative 1e-3)."""
    shape = Shape(D)
    r = D / 2
    dx = D / 6
    material = {"youngsModulus": youngs}
    e_eff = effective_modulus(youngs, 0.3, youngs, 0.3)
    m = IMPACT_DENSITY * shape.volume
    end_time = (gap + D) / speed
    if target == "wall":
        lengths = (2 * D, 2 * D, 2.5 * D)
        particles = {"p": f"{shape.entry()} density {IMPACT_DENSITY:g};"
                          f" position ({D:g} {D:g} {r + gap:.10g}); velocity (0 0 {-speed:g});"}
        predicted = hertz_max_overlap(m, r, e_eff, speed) / r
    else:
        lengths = (4 * D, 2 * D, 2 * D)
        particles = {"a": f"{shape.entry()} density {IMPACT_DENSITY:g};"
                          f" position ({D:g} {D:g} {D:g}); velocity ({speed:g} 0 0);",
                     "b": f"{shape.entry()} density {IMPACT_DENSITY:g};"
                          f" position ({2 * D + gap:.10g} {D:g} {D:g});"}
        predicted = hertz_max_overlap(m / 2, r / 2, e_eff, speed) / r

    def build(dest):
        return box_case(dest, lengths, dx, particles, nu=nu, gravity=(0, 0, 0),
                        material=material, end_time=end_time,
                        delta_t=0.1 * dx / speed, adjust=True, max_co=max_co,
                        max_delta_t=dx**2 / nu)

    def check(case):
        bed = bed_series(case)
        overlap = float(bed["maxOverlap"].max())
        measured = {"maxOverlap": overlap, "hertzOverlap": predicted}
        bad = []
        if overlap > 1.1 * predicted:
            bad.append(f"peak overlap {overlap:.3g} above 1.1 x Hertz {predicted:.3g}")
        if target == "wall":
            s = particle_series(case, "p")
            before = -s["Uz"].min()
            after = s["Uz"].max()
            measured.update(impactSpeed=float(before), rebound=float(after / before))
            if s["z"].min() < r * (1 - OVERLAP_BOUND):
                bad.append(f"centre at {s['z'].min():.4g} m, below the floor's overlap bound")
            if after > before * (1 + 1e-6):
                bad.append(f"rebounds at {after:.4g} m/s, faster than it came ({before:.4g})")
            # (contacts are counted at the ends of the fluid steps only, and
            # a stiff contact lasts less than one)
            if s["z"].min() > r * 1.01 and bed["wallContacts"].max() < 1:
                bad.append("never touched the floor")
        else:
            a, b = particle_series(case, "a"), particle_series(case, "b")
            if np.any(b["x"] - a["x"] < 2 * r * (1 - OVERLAP_BOUND)):
                bad.append("the spheres pass into each other")
            if (b["x"] - a["x"]).min() > 2 * r * 1.01 and bed["particleContacts"].max() < 1:
                bad.append("never touched")
            dt = np.diff(np.concatenate([[0.0], a["Time"]]))
            c = VIRTUAL_MASS * RHO_F / IMPACT_DENSITY
            impulse = sum((virtual_mass_force(s["Fx"], c) * dt).sum() for s in (a, b))
            change = m * (a["Ux"][-1] + b["Ux"][-1] - speed)
            residual = (change - impulse) / (m * speed)
            approach = b["Ux"][-1] - a["Ux"][-1]
            measured.update(momentum=float(residual), separation=float(approach / speed))
            if abs(residual) > 1e-3:
                bad.append(f"momentum change - hydrodynamic impulse = {residual:+.3g} m v")
            if approach > speed * (1 + 1e-6):
                bad.append(f"separate at {approach:.4g} m/s, faster than they met")
        return bad, measured

    names = list(particles)
    return Scenario(f"impact-{target}-{speed:g}-E{youngs:g}", "impact",
                    {"target": target, "speed": float(speed), "E": float(youngs)},
                    build, check, end_time, names)


def courant(co, adjust):
    """A sphere (rho_p/rho_f 2) falling 2 d onto the floor of a closed box
    in fluid of nu 1e-5 (Galileo number 313) and coming to rest: with a
    fixed deltaT of co dx/U (U = 0.3 m/s, about the impact speed) or with
    adjustTimeStep at maxCo co; checked as the density-ratio cases."""
    dx = D / 6
    delta_t = co * dx / 0.3
    return settle("sphere", 2.0, nu=1e-5, gap=2 * D, adjust=adjust, max_co=co,
                  delta_t=delta_t, end_time=0.5,
                  name=f"courant-{co:g}-{'adjust' if adjust else 'fixed'}",
                  group="courant", params={"Co": float(co), "adjustTimeStep": adjust})


def shape_case(eps1, eps2, aspect, virtual_mass=None):
    """A superquadric of exponents eps1, eps2 and half-lengths 1 : 1 :
    aspect, its long axis (z of the body) turned horizontal, settling from
    half a cell above the floor (rho_p/rho_f 2, nu 1e-4); eps2 shapes the
    vertical cross-section (1e-4 a square on a face, 2 a diamond on a
    vertex), eps1 the profile along the axis; checked as the density-ratio
    cases."""
    shape = Shape(D, (1, 1, aspect), eps1, eps2)
    dx = min(D / 6, shape.min_half / 3)
    tag = "" if virtual_mass is None else f"-vm{virtual_mass:g}"
    return settle("superquadric", 2.0, shape=shape, gap=0.5 * dx,
                  orientation="orientation { axis (1 0 0); angle 90; }",
                  name=f"shape-e{eps1:g}-{eps2:g}-AR{aspect:g}{tag}", group="shape",
                  params={"eps1": float(eps1), "eps2": float(eps2), "AR": float(aspect)},
                  virtual_mass=virtual_mass)


def face_case(eps1):
    """A standing body of half-lengths 1 : 1 : 2 and exponents eps1, 1 (a
    cylinder at eps1 1e-4, a rounded one above) landing on its end face
    from 1 mm (rho_p/rho_f 2, nu 1e-4); checked as the density-ratio cases."""
    return settle("standing", 2.0, shape=Shape(D, (1, 1, 2), eps1, 1.0),
                  name=f"face-e{eps1:g}", group="face", params={"eps1": float(eps1)})


def scenarios():
    """Every stress case, in run order."""
    out = [settle(body, ratio) for body in BODIES for ratio in (0.3, 1.01, 1.1, 2, 10, 1000)]
    out += [settle(body, ratio, virtual_mass=4, virtual_inertia=8) for body in BODIES
            if body != "sphere"
            for ratio in (0.3, 1.01, 1.1)]
    out += [impact(target, v, e) for target in ("wall", "particle") for e in (1e6, 1e9)
            for v in (0.1, 1, 5, 20)]
    out += [shape_case(e1, e2, 2) for e1 in (1e-4, 0.5, 1, 2) for e2 in (1e-4, 0.5, 1, 2)]
    out += [shape_case(1, 1, ar) for ar in (1, 5, 10)]
    out += [shape_case(1e-4, 1, ar) for ar in (5, 10)]
    out += [shape_case(2, 0.5, 2, virtual_mass=4), shape_case(1, 1, 10, virtual_mass=4)]
    out += [face_case(e1) for e1 in (0.01, 0.1, 0.3)]   # 1e-4: density-cylinder-2
    out += [courant(co, adjust) for adjust in (False, True) for co in (0.2, 0.5, 1, 2, 5)]
    return out
