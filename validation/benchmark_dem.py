"""Benchmark of libsuperDEM through superDEMFoam (a script, not a test).

Measures particle-steps per second for
  1. the packed Vollmari sphere bed and cylinder bed (the settled states of
     tutorials/vollmariPacking/{spheres,cylinders}; the tutorial is run
     first if it has no state), restarted for a fixed number of steps
     (no state written inside the timed loop);
  2. the same sphere bed in LIGGGHTS 3.8.0 (Debian package liggghts, Hertz
     with tangential history, same materials, walls and time step), side by
     side with the ratio;
  3. cost growth with N: the settled sphere bed cut to a quarter (~900) and
     tiled side by side 1x1, 3x3 and 5x5 (3544 ... 88600 spheres).
The packed beds run with 1 and 2 DemSolver threads (controlDict demThreads;
rates per wall-clock second, since CPU time adds up over the threads) and
are set side by side with LIGGGHTS on one process. The growth runs are one
thread (rates per CPU second).

Usage (from the repository, after ./Allwmake):
    . etc/bashrc
    $SUPERIBMFOAM_VENV/bin/python validation/benchmark_dem.py [--quick] [--no-growth]
--quick: fewer steps and N up to 3x3 tiles; --no-growth: skip part 3. Runs go to validation/runs/benchmark_dem.
"""

import argparse
import os
import re
import shutil
import subprocess
import sys
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO / "python"))
from superibm import cases, packing  # noqa: E402

RUNS = REPO / "validation" / "runs" / "benchmark_dem"
TUTORIALS = REPO / "tutorials" / "vollmariPacking"


def run_logged(case, cmd, log):
    t0 = time.time()
    cases.run(case, *cmd, log=log)
    return time.time() - t0, (case / log).read_text()


def settled_case(name):
    """A copy of the settled tutorial case (runs the tutorial if needed)."""
    tut = TUTORIALS / name
    try:
        packing.latest_time(tut)
    except FileNotFoundError:
        print(f"  running tutorials/vollmariPacking/{name} first (settling) ...", flush=True)
        subprocess.run(["bash", str(tut / "Allrun")], check=True)
    return tut


def restart_benchmark(name, steps, threads=1):
    """Particle-steps/s of superDEMFoam continuing the settled bed with the
    given number of DemSolver threads (rate: per wall-clock second)."""
    src = settled_case(name)
    t0 = packing.latest_time(src)
    dest = RUNS / name
    shutil.rmtree(dest, ignore_errors=True)
    dest.mkdir(parents=True)
    for sub in ("system", "constant", t0):
        shutil.copytree(src / sub, dest / sub)
    cd = dest / "system/controlDict"
    # No state written inside the timed loop (the LIGGGHTS run dumps
    # nothing either): writing the settled sphere bed costs ~8 % of a
    # 2000-step run
    for key, value in (("settledKineticEnergy", 0), ("vtkSegments", 0),
                       ("writeControl", "timeStep"), ("writeInterval", 100 * steps),
                       ("progressInterval", max(1, steps // 4)), ("startFrom", "latestTime"),
                       ("demThreads", threads)):
        cases.set_entry(cd, key, value)
    # endTime: t0 + steps deltaT (deltaT from the log of the settling run)
    dt = float(re.search(r"deltaT auto: (\S+) s", (src / "log.superDEMFoam").read_text()).group(1))
    cases.set_entry(cd, "deltaT", dt)
    cases.set_entry(cd, "endTime", float(t0) + (steps + 0.5) * dt)
    _, log = run_logged(dest, ["superDEMFoam"], "log.superDEMFoam")
    m = re.search(r"superDEMFoam: (\d+) steps of (\S+) s, (\d+) particles, (\S+) s CPU: (\S+) "
                  r"particle-steps/s", log)
    w = re.search(r"wall clock (\S+) s, (\d+) threads: (\S+) particle-steps/s", log)
    last = [l for l in log.splitlines() if l.startswith("Time =")][-1]
    contacts = re.search(r"contacts = (\d+) \+ (\d+)", last)
    return {"steps": int(m.group(1)), "dt": float(m.group(2)), "n": int(m.group(3)),
            "cpu": float(m.group(4)), "cpu_rate": float(m.group(5)),
            "wall": float(w.group(1)), "threads": int(w.group(2)), "rate": float(w.group(3)),
            "contacts": int(contacts.group(1)), "wall_contacts": int(contacts.group(2)),
            "case": dest, "time": t0}


LIGGGHTS_INPUT = """# The settled Vollmari sphere bed of superDEMFoam, continued for {steps} steps
atom_style      granular
atom_modify     map array
boundary        f f f
newton          off
communicate     single vel yes
units           si
read_data       bed.data
neighbor        {skin} bin
neigh_modify    delay 0
fix m1 all property/global youngsModulus peratomtype 1e7 1e7
fix m2 all property/global poissonsRatio peratomtype 0.3 0.3
fix m3 all property/global coefficientRestitution peratomtypepair 2 0.5 0.5 0.5 0.5
fix m4 all property/global coefficientFriction peratomtypepair 2 0.4 0.3 0.3 0.3
pair_style      gran model hertz tangential history
pair_coeff      * *
timestep        {dt}
fix gravi all gravity 9.81 vector 0.0 0.0 -1.0
fix wx0 all wall/gran model hertz tangential history primitive type 2 xplane 0.0
fix wx1 all wall/gran model hertz tangential history primitive type 2 xplane {lx}
fix wy0 all wall/gran model hertz tangential history primitive type 2 yplane 0.0
fix wy1 all wall/gran model hertz tangential history primitive type 2 yplane {ly}
fix wz0 all wall/gran model hertz tangential history primitive type 2 zplane 0.0
fix wz1 all wall/gran model hertz tangential history primitive type 2 zplane {lz}
fix integr all nve/sphere
thermo          {thermo}
thermo_style    custom step atoms ke
run             {steps}
"""


def liggghts_benchmark(sph, steps):
    """The same settled sphere bed in LIGGGHTS: particle-steps/s."""
    exe = shutil.which("liggghts")
    if exe is None:
        return None
    state = packing.read_state(sph["case"], sph["time"])
    x, v = state["position"], state["velocity"]
    dest = RUNS / "liggghts_spheres"
    shutil.rmtree(dest, ignore_errors=True)
    dest.mkdir(parents=True)
    lx, ly, lz = 0.11, 0.11, 0.41
    lines = ["LIGGGHTS data file: settled superDEMFoam sphere bed", "",
             f"{len(x)} atoms", "2 atom types", "",
             f"0 {lx} xlo xhi", f"0 {ly} ylo yhi", f"0 {lz} zlo zhi", "", "Atoms", ""]
    lines += [f"{i + 1} 1 0.0072 772.5 {p[0]!r} {p[1]!r} {p[2]!r}" for i, p in enumerate(x)]
    lines += ["", "Velocities", ""]
    lines += [f"{i + 1} {u[0]!r} {u[1]!r} {u[2]!r} 0 0 0" for i, u in enumerate(v)]
    (dest / "bed.data").write_text("\n".join(lines) + "\n")
    (dest / "in.bed").write_text(LIGGGHTS_INPUT.format(
        steps=steps, dt=sph["dt"], skin=0.0007, lx=lx, ly=ly, lz=lz,
        thermo=max(1, steps // 4)))
    t0 = time.time()
    res = subprocess.run([exe, "-in", "in.bed", "-log", "log.liggghts"], cwd=dest,
                         capture_output=True, text=True)
    wall = time.time() - t0
    log = (dest / "log.liggghts").read_text() if (dest / "log.liggghts").exists() else res.stdout
    m = re.search(r"Loop time of (\S+) on (\d+) procs for (\d+) steps with (\d+) atoms", log)
    if res.returncode != 0 or m is None:
        print(res.stdout[-2000:], res.stderr[-2000:])
        raise RuntimeError("LIGGGHTS run failed")
    loop, nsteps, natoms = float(m.group(1)), int(m.group(3)), int(m.group(4))
    return {"rate": nsteps * natoms / loop, "loop": loop, "wall": wall, "n": natoms,
            "lost": len(x) - natoms}


BED = """FoamFile {{ version 2.0; format ascii; class dictionary; object particleProperties; }}
gravity (0 0 -9.81);
maxInitialOverlap 0.05;     // a settled bed: Hertz overlaps of ~1e-3 r
materials {{ bead {{ density 772.5; }} wall {{ density 1190; }} }}
interactions
{{
    beads    {{ materials (bead bead); restitution 0.5; friction 0.4; }}
    beadWall {{ materials (bead wall); restitution 0.5; friction 0.3; }}
    walls    {{ materials (wall wall); restitution 0.5; friction 0.3; }}
}}
walls {{ bed {{ type box; min (0 0 0); max ({L} {L} 0.41); material wall; }} }}
particles
{{
{particles}
}}
"""

CONTROL = """FoamFile {{ version 2.0; format ascii; class dictionary; object controlDict; }}
application superDEMFoam; startFrom startTime; startTime 0; stopAt endTime;
endTime {end}; deltaT {dt}; writeControl timeStep; writeInterval 100000000;
writeFormat ascii; writePrecision 8; timePrecision 8; progressInterval {prog};
vtkSegments 0;
"""


def growth_benchmark(sph, tiles, steps):
    """The settled sphere bed tiled tiles x tiles side by side (tiles < 1:
    the part of one bed with x, y < tiles x 0.11), as named particles."""
    state = packing.read_state(sph["case"], sph["time"])
    x0, v0 = state["position"], state["velocity"]
    r, side = 0.0036, 0.11
    xs, vs = [], []
    if tiles < 1:
        L = tiles * side
        keep = (x0[:, 0] + r < L) & (x0[:, 1] + r < L)
        xs, vs = [x0[keep]], [v0[keep]]
    else:
        L = tiles * side
        for i in range(tiles):
            for j in range(tiles):
                xs.append(x0 + [i * side, j * side, 0])
                vs.append(v0)
    import numpy as np
    x, v = np.concatenate(xs), np.concatenate(vs)
    body = "\n".join(
        f"p{k} {{ shape sphere; diameter 0.0072; material bead; motion free; "
        f"position ({p[0]!r} {p[1]!r} {p[2]!r}); velocity ({u[0]!r} {u[1]!r} {u[2]!r}); }}"
        for k, (p, u) in enumerate(zip(x, v)))
    dest = RUNS / f"tiled_{len(x)}"
    shutil.rmtree(dest, ignore_errors=True)
    (dest / "system").mkdir(parents=True)
    (dest / "constant").mkdir()
    (dest / "constant/particleProperties").write_text(BED.format(L=L, particles=body))
    dt = sph["dt"]
    (dest / "system/controlDict").write_text(CONTROL.format(end=(steps + 0.5) * dt, dt=dt,
                                                            prog=max(1, steps // 2)))
    wall, log = run_logged(dest, ["superDEMFoam"], "log.superDEMFoam")
    m = re.search(r"(\d+) steps of \S+ s, (\d+) particles, (\S+) s CPU: (\S+) particle-steps/s",
                  log)
    last = [l for l in log.splitlines() if l.startswith("Time =")][-1]
    contacts = int(re.search(r"contacts = (\d+)", last).group(1))
    return {"n": int(m.group(2)), "steps": int(m.group(1)), "cpu": float(m.group(3)),
            "rate": float(m.group(4)), "contacts": contacts, "wall": wall}


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="fewer steps, N <= 1e4")
    ap.add_argument("--no-growth", action="store_true", help="only the packed beds and LIGGGHTS")
    args = ap.parse_args()
    RUNS.mkdir(parents=True, exist_ok=True)
    # Threads sleep instead of spinning while they wait: on a shared machine
    # a spinning thread takes the core its partner needs
    os.environ.setdefault("OMP_WAIT_POLICY", "passive")
    print(f"OMP_WAIT_POLICY={os.environ['OMP_WAIT_POLICY']}; load average before: "
          f"{' '.join(f'{x:.2f}' for x in os.getloadavg())}")
    s_steps, c_steps = (500, 300) if args.quick else (2000, 1500)

    print("== packed beds (superDEMFoam restarted from the settled state) and LIGGGHTS "
          "(1 process), interleaved: 5 rounds, rates per wall-clock second")
    # The machine is shared and its speed drifts by +-20 % over minutes:
    # every round runs each bed and LIGGGHTS once, back to back, so that a
    # round's ratios compare runs made under the same conditions; reported
    # are the best rate of each over the rounds and the median of the
    # same-round ratios
    rounds = 5
    best = lambda runs: max(runs, key=lambda r: r["rate"])
    runs = {}
    ratios = {}
    have_liggghts = shutil.which("liggghts") is not None
    for k in range(rounds):
        line = []
        for name, steps in (("spheres", s_steps), ("cylinders", c_steps)):
            for threads in (1, 2):
                r = restart_benchmark(name, steps, threads)
                runs.setdefault((name, threads), []).append(r)
                line.append(f"{name[:3]} {threads}t {r['rate']:.3g}")
        if have_liggghts:
            lig = liggghts_benchmark(runs["spheres", 1][0], s_steps)
            runs.setdefault("liggghts", []).append(lig)
            line.append(f"LIGGGHTS {lig['rate']:.3g}")
            for key in (("spheres", 1), ("spheres", 2), ("cylinders", 1), ("cylinders", 2)):
                ratios.setdefault(key, []).append(runs[key][-1]["rate"] / lig["rate"])
        print(f"  round {k + 1}: " + ", ".join(line), flush=True)
    beds = {key: best(v) for key, v in runs.items() if key != "liggghts"}
    for (name, threads), r in sorted(beds.items()):
        print(f"  {name:9s} N = {r['n']:5d}  {r['steps']} steps  {threads} thread{'s' if threads > 1 else ' '}  "
              f"best wall {r['wall']:.2f} s  CPU {r['cpu']:.2f} s  {r['rate']:.3g} particle-steps/s  "
              f"({r['contacts']} + {r['wall_contacts']} wall contacts)")
    sph = beds["spheres", 1]
    lig = best(runs["liggghts"]) if have_liggghts else None
    if lig is None:
        print("  liggghts not found (apt-get install liggghts)")
    else:
        print(f"  LIGGGHTS  N = {lig['n']:5d}  {s_steps} steps  best loop {lig['loop']:.2f} s  "
              f"{lig['rate']:.3g} particle-steps/s  (atoms lost: {lig['lost']})")
    median = lambda v: sorted(v)[len(v) // 2]
    print("== particle-steps/s side by side (ratio: superDEM / LIGGGHTS spheres, 1 process; "
          "best of the rounds, and the median of the same-round ratios)")
    print(f"  {'bed':9s} {'1 thread':>10s} {'2 threads':>10s} {'2/1':>5s}   {'ratio 1t':>8s} {'ratio 2t':>8s}"
          f"   {'median 1t':>9s} {'median 2t':>9s}")
    for name in ("spheres", "cylinders"):
        r1, r2 = beds[name, 1]["rate"], beds[name, 2]["rate"]
        cols = (f"{r1 / lig['rate']:8.2f} {r2 / lig['rate']:8.2f}   "
                f"{median(ratios[name, 1]):9.2f} {median(ratios[name, 2]):9.2f}" if lig is not None
                else f"{'-':>8s} {'-':>8s}")
        print(f"  {name:9s} {r1:10.3g} {r2:10.3g} {r2 / r1:5.2f}   {cols}")
    if lig is not None:
        print(f"  LIGGGHTS  {lig['rate']:10.3g}   (targets: spheres >= 1, cylinders >= 0.2)")

    if args.no_growth:
        return
    print("== growth: the settled sphere bed cut to a quarter, and tiled 1x1, 3x3, 5x5")
    tiles = (0.5, 1, 3) if args.quick else (0.5, 1, 3, 5)
    base = None
    for t in tiles:
        # at least 2e6 particle-steps, so the CPU clock (10 ms) resolves it
        n_est = int(3544 * t * t)
        g = growth_benchmark(sph, t, max(200, 2_000_000 // n_est))
        per = g["cpu"] / (g["n"] * g["steps"])
        base = base or per
        print(f"  N = {g['n']:6d}  {g['steps']} steps  {g['cpu']:.2f} s CPU  "
              f"{g['rate']:.3g} particle-steps/s  cost per particle-step x{per / base:.2f}  "
              f"({g['contacts']} contacts, {g['contacts'] / g['n']:.2f} per particle; "
              f"run incl. set-up {g['wall']:.0f} s)", flush=True)


if __name__ == "__main__":
    main()
