"""Cost of a coupled bed step against a pimpleFoam step on the same mesh,
measured side by side in one run (a benchmark, not a test).

The bed is the tutorial's sphere or cylinder bed on the -quick cross-section
(or --width), packed once; from the packed state every solver runs the same
number of steps at a fixed deltaT with the gas at --velocity:
  pimpleFoam      Debian's binary, no particles;
  resting         superIbmFoam with the tutorial's settings (a particle is
                  mapped again only once it has moved 5 % of a cell);
  moving          superIbmFoam with remapTolerance 0: every particle mapped
                  every step, the cost of a bed in which all particles move.
It prints the CPU seconds per step (after the first), the ratios to pimpleFoam, the
split of the coupled step from superIbmFoam's log and the cost per
cell-step and per particle-step. With --ranks 2 each solver also runs on
two ranks (the tutorial's vertical columns): the speed-up is the serial CPU
time per step over the parallel run's (the first rank's; Open MPI waits
busily, so on otherwise idle cores its CPU time is its wall-clock time,
which the log gives only in whole seconds), and the parallel efficiency
speed-up/ranks. The machine must be otherwise idle for these numbers.

Finally it extrapolates to the paper's bed (0.11 m square, 0.4 m column,
D/dx 9.4 for spheres, 8 for cylinders, 3544 spheres or 4167 cylinders): the
cost per cell-step times its cells plus the coupling cost per particle-step,
scaled with the cells on a particle's surface ((D/dx)^2), times its
particles; steps per physical second from the Courant limit maxCo h/u_max
at the gas's largest speed --max-speed; divided by the measured parallel
efficiency when --ranks is given. The result is core-hours per physical
second, next to the paper's 192 threads x 1000 h per 10 s.

Usage: python validation/benchmark_bed.py [--shape spheres] [--steps 40]
           [--width 0.0288] [--resolution 5] [--velocity 0.4] [--ranks 2]
           [--max-speed 8]"""

import argparse
import re
import shutil
import subprocess
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "python"))
from superibm import bed, cases  # noqa: E402

RUNS = Path(__file__).resolve().parent / "runs" / "benchmark_bed"


def per_step(case, app, ranks=1):
    """CPU seconds per step (of the first rank) after the first (start-up
    and the first mapping left out), from the solver's ExecutionTime lines."""
    if ranks > 1:
        bed.set_ranks(case, ranks)
        cases.run(case, "decomposePar", "-force")
    log = cases.run(case, app, log=f"log.{app}", parallel=ranks if ranks > 1 else 0)
    cpu = [float(m) for m in re.findall(r"ExecutionTime = ([0-9.eE+-]+) s",
                                        Path(log).read_text())]
    return (cpu[-1] - cpu[0]) / (len(cpu) - 1)


def last_split(log):
    lines = [ln for ln in Path(log).read_text().splitlines() if " steps, " in ln]
    return lines[-1].split(": ", 1)[1] if lines else "(no split reported)"


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--shape", default="spheres", choices=["spheres", "cylinders"])
    ap.add_argument("--steps", type=int, default=40)
    ap.add_argument("--width", type=float, default=0.0288)
    ap.add_argument("--resolution", type=float, default=5)
    ap.add_argument("--velocity", type=float, default=0.4)
    ap.add_argument("--rounds", type=int, default=2)
    ap.add_argument("--ranks", type=int, default=1)
    ap.add_argument("--max-speed", type=float, default=8.0,
                    help="largest gas speed of the fluidised bed [m/s] (Courant limit)")
    args = ap.parse_args()

    base = RUNS / args.shape
    if base.parent.exists():
        shutil.rmtree(base.parent)
    case = bed.copy_case(base, args.shape)
    bed.set_schedule(case, [(0, args.velocity)])
    dt = 2e-4
    control = case / "system/controlDict"
    bed.set_entry(control, "adjustTimeStep", "no")
    bed.set_entry(control, "deltaT", dt)
    bed.set_entry(control, "endTime", 0)          # set up only
    # Packing, mesh and initial state (the summary of a run of no steps fails)
    subprocess.run(["./Allrun", "-width", str(args.width), "-resolution",
                    str(args.resolution)], cwd=case, env=cases.foam_env(),
                   capture_output=True, stdin=subprocess.DEVNULL)
    if not (case / "0/uniform/particleState").is_file():
        raise RuntimeError(f"{case}: Allrun did not set the bed up (see log.*)")
    bed.set_entry(control, "endTime", args.steps * dt)
    bed.set_entry(control, "writeInterval", args.steps * dt)   # the split is logged
    n_cells = cases.number_of_cells(case)
    n_particles = len(re.findall(r"\S+", (case / "0/uniform/particleState").read_text()
                                 .split("names")[1].split("(")[1].split(")")[0]))

    variants = {}
    for name in ("pimpleFoam", "resting", "moving"):
        v = case.parent / name
        shutil.copytree(case, v, ignore=shutil.ignore_patterns("log.*", "postProcessing"))
        props = v / "constant/particleProperties"
        if name == "pimpleFoam":
            props.unlink()
            # the particles' function objects need them; the pressure taps stay
            cases.remove_functions(v, "shapes", "bed")
        elif name == "moving":
            text = props.read_text()
            props.write_text(re.sub(r"remapTolerance\s+[0-9.eE+-]+;", "remapTolerance 0;",
                                    text))
        variants[name] = v

    cpu = {(k, r): float("inf") for k in variants for r in {1, args.ranks}}
    for _ in range(args.rounds):
        for name, v in variants.items():
            app = "pimpleFoam" if name == "pimpleFoam" else "superIbmFoam"
            for ranks in sorted({1, args.ranks}):
                for d in v.iterdir():
                    if (cases._is_number(d.name) and float(d.name) > 0) \
                            or d.name.startswith("processor"):
                        shutil.rmtree(d)
                cpu[name, ranks] = min(cpu[name, ranks], per_step(v, app, ranks))
    best = {name: cpu[name, 1] for name in variants}

    print(f"{args.shape}: {n_particles} particles, {n_cells} cells, D/dx "
          f"{args.resolution:g}, {args.steps} steps of {dt:g} s (best of {args.rounds})")
    for name in variants:
        print(f"  {name:10s} {best[name]:.4f} CPU s/step  ratio to pimpleFoam "
              f"{best[name] / best['pimpleFoam']:.2f}")
    for name in ("resting", "moving"):
        print(f"  {name} split: {last_split(variants[name] / 'log.superIbmFoam')}")
    extra = best["moving"] - best["pimpleFoam"]
    print(f"  per cell-step (pimpleFoam): {best['pimpleFoam'] / n_cells:.3e} s; "
          f"coupling per particle-step (moving): {extra / n_particles:.3e} s")
    efficiency = 1.0
    if args.ranks > 1:
        efficiency = cpu["moving", 1] / cpu["moving", args.ranks] / args.ranks
        for name in variants:
            speedup = cpu[name, 1] / cpu[name, args.ranks]
            print(f"  {name:10s} s/step: 1 rank {cpu[name, 1]:.4f}, {args.ranks} ranks "
                  f"{cpu[name, args.ranks]:.4f}; speed-up {speedup:.2f}, efficiency "
                  f"{speedup / args.ranks:.0%}")
    extrapolate(args, best["pimpleFoam"] / n_cells, extra / n_particles, efficiency)


PAPER = {"spheres": (9.4, 7.2e-3, 3544), "cylinders": (8.0, 6.902e-3, 4167)}


def extrapolate(args, cell_step, particle_step, efficiency):
    """Core-hours per physical second of the paper's bed from the measured
    costs (see the module's description)."""
    resolution, d, particles = PAPER[args.shape]
    h = d / resolution
    n_width = round(0.11 / h)
    cells = n_width * n_width * round(0.4 / 0.11 * n_width)
    step = cells * cell_step + particles * particle_step * (resolution / args.resolution) ** 2
    steps = args.max_speed / (0.5 * h)
    core_hours = step * steps / efficiency / 3600
    print(f"  paper bed ({args.shape}, D/dx {resolution:g}): {cells:.3g} cells, {particles} "
          f"particles, {step:.3g} core-s/step ({step / (cells * cell_step):.2f} x pimpleFoam), "
          f"{steps:.3g} steps/s at u_max {args.max_speed:g} m/s, parallel efficiency "
          f"{efficiency:.0%}: {core_hours:.3g} core-h per physical second (paper: 19,200)")


if __name__ == "__main__":
    main()
