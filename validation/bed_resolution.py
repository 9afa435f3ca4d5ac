"""Fixed-bed pressure drop of the Vollmari sphere bed against resolution and
forcing: the -quick cross-section (0.0288 m square, the same packed bed at
every resolution), gas at a constant superficial velocity below minimum
fluidisation, Delta P averaged once the flow is steady, against Ergun, the
random-array drag of Beetstra et al. (2007) and the packed-bed law with the
column's wall effect of Eisfeld and Schnitzlein (2001) at the packed bed's
own height and voidage. dP is the taps' (distributor to upper tap),
dP_interior the pressure gradient inside the bed times its height
(bed.interior_pressure_drop), which holds nothing of the distributor face.
The covered fractions are either the tetrahedra refined twice on the
radial distance (radial2) or cell-sized tetrahedra on the harmonic level
set (harmonic0, see particleCellMap).

Usage: python validation/bed_resolution.py [--resolutions 4 6 8]
           [--forcings matrix viscous] [--fractions radial2 harmonic0]
           [--velocity 0.4] [--end-time 0.05] [--column 0.4] [--courant 0.5]
--column shortens the column above the distributor (the upper tap 0.05 m
below its top) for the fine grids: below minimum fluidisation nothing
rises above the packed bed (0.11 m), and the pressure drop between the
distributor and any plane above the bed is the same. --courant sets maxCo
(the step is limited by the jets through the pores): the steady pressure
drop of a given mesh depends on it.
Results: validation/results/bed_resolution.csv and bed_resolution.png; a
case whose row exists is not run again (delete the row to repeat it)."""

import argparse
import csv
import shutil
import subprocess
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "python"))
from superibm import bed, cases, packing  # noqa: E402

RESULTS = Path(__file__).resolve().parent / "results"
RUNS = Path(__file__).resolve().parent / "runs" / "bed_resolution"
WIDTH = 0.0288
FORCINGS = {
    "matrix": "{ method fraction; scale matrix; }",
    "viscous": "{ method fraction; scale viscous; }",
    "surface": "{ method surface; }",
    "surfaceSharp": "{ method surface; sharpFlux yes; }",
}
FRACTIONS = {
    "radial2": "{ maxDepth 2; refineBand 0.25; levelSet radial; remapTolerance 0.05; }",
    "harmonic0": "{ maxDepth 0; levelSet harmonic; remapTolerance 0.05; }",
}
FIELDS = ["forcing", "fraction", "resolution", "column", "courant", "cells", "U", "dP",
          "dP_interior",
          "ergun", "error_percent",
          "bvk", "bvk_error_percent", "eisfeld", "eisfeld_error_percent", "height", "voidage",
          "steps", "wall_seconds"]


def run_dir(forcing, fraction, resolution, column, courant):
    return RUNS / f"{forcing}-{fraction}-r{resolution:g}-c{column:g}-co{courant:g}"


def with_interior(row, end_time):
    """The row with dP_interior (bed.interior_pressure_drop at end_time)
    where its run directory is there to give it."""
    if not row.get("dP_interior"):
        case = run_dir(row["forcing"], row["fraction"], float(row["resolution"]),
                       float(row["column"]), float(row["courant"])) / "spheres"
        time = f"{end_time:g}"
        if (case / time / "p").is_file():
            dp = bed.interior_pressure_drop(case, time, 1.2, float(row["height"]))
            row["dP_interior"] = f"{dp:.4g}"
    return row


def run_case(forcing, fraction, resolution, velocity, end_time, column=0.4, courant=0.5):
    folder = run_dir(forcing, fraction, resolution, column, courant)
    if folder.exists():
        shutil.rmtree(folder)
    case = bed.copy_case(folder)
    bed.set_entry(case / "system/bedParameters", "height", column)
    bed.set_entry(case / "system/bedParameters", "tapHeight", min(0.31, column - 0.05))
    bed.set_schedule(case, [(0, velocity)])
    bed.set_entry(case / "system/controlDict", "endTime", end_time)
    bed.set_entry(case / "system/controlDict", "writeInterval", end_time)
    bed.set_entry(case / "system/controlDict", "maxCo", courant)
    bed.set_entry(case / "constant/particleProperties", "forcing", FORCINGS[forcing])
    bed.set_entry(case / "constant/particleProperties", "volumeFraction", FRACTIONS[fraction])
    start = time.time()
    res = subprocess.run(["./Allrun", "-width", str(WIDTH), "-resolution", str(resolution)],
                         cwd=case, env=cases.foam_env(), capture_output=True, text=True,
                         stdin=subprocess.DEVNULL)
    wall = time.time() - start
    if res.returncode != 0:
        raise RuntimeError(f"{case}: Allrun failed\n{res.stdout}\n{res.stderr}")
    t, dp = bed.pressure_drop(case, 1.2)
    steady = t > 0.5 * end_time
    state = packing.read_state(case, "0")
    r = 3.6e-3
    s = packing.bed_summary(state["position"], state["quaternion"], ((r, r, r), 1, 1),
                            (0, 0, 0), (WIDTH, WIDTH, 0.41))
    volume = len(state["position"]) * 4 / 3 * 3.141592653589793 * r ** 3
    height = s["height_half"]
    voidage = 1 - volume / (WIDTH * WIDTH * height)
    row = {
        "forcing": forcing, "fraction": fraction, "resolution": resolution, "column": column,
        "courant": courant,
        "cells": cases.number_of_cells(case), "U": velocity, "dP": f"{dp[steady].mean():.4g}",
        "height": f"{height:.4g}", "voidage": f"{voidage:.4f}", "steps": len(t),
        "wall_seconds": f"{wall:.0f}",
    }
    return with_interior(with_references(row), end_time)


def with_references(row):
    """The Ergun, Beetstra and Eisfeld-Schnitzlein (the wall effect of the
    square column, its side the hydraulic diameter) pressure drops of a row
    and its errors."""
    args = (float(row["U"]), float(row["height"]), float(row["voidage"]), 7.2e-3, 1.2, 1.8e-5)
    dp = float(row["dP"])
    for key, error, ref in (("ergun", "error_percent", bed.ergun(*args)),
                            ("bvk", "bvk_error_percent", bed.beetstra_dp(*args)),
                            ("eisfeld", "eisfeld_error_percent",
                             bed.eisfeld_schnitzlein(*args, WIDTH))):
        row[key] = f"{ref:.4g}"
        row[error] = f"{100 * (dp / ref - 1):+.1f}"
    if not row.get("fraction"):
        row["fraction"] = "radial2"
    if not row.get("column"):
        row["column"] = 0.4
    if not row.get("courant"):
        row["courant"] = 0.5
    return row


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--resolutions", type=float, nargs="+", default=[4, 6, 8])
    ap.add_argument("--forcings", nargs="+", default=["matrix", "viscous"],
                    choices=sorted(FORCINGS))
    ap.add_argument("--fractions", nargs="+", default=["radial2"], choices=sorted(FRACTIONS))
    ap.add_argument("--velocity", type=float, default=0.4)
    ap.add_argument("--end-time", type=float, default=0.05)
    ap.add_argument("--column", type=float, default=0.4,
                    help="column height above the distributor [m]")
    ap.add_argument("--courant", type=float, nargs="+", default=[0.5],
                    help="maxCo of the runs")
    args = ap.parse_args()

    RESULTS.mkdir(parents=True, exist_ok=True)
    out = RESULTS / "bed_resolution.csv"
    rows = ([with_interior(with_references(r), args.end_time) for r in csv.DictReader(open(out))]
            if out.exists() else [])
    done = {(r["forcing"], r["fraction"], float(r["resolution"]), float(r["U"]),
             float(r["column"]), float(r["courant"])) for r in rows}
    todo = [(f, v, res, co) for res in args.resolutions for f in args.forcings
            for v in args.fractions for co in args.courant
            if (f, v, res, args.velocity, args.column, co) not in done]
    for forcing, fraction, res, co in todo:
        print(f"bed_resolution: {forcing} {fraction} D/dx {res:g} U {args.velocity:g} "
              f"column {args.column:g} m maxCo {co:g}", flush=True)
        rows.append(run_case(forcing, fraction, res, args.velocity, args.end_time,
                             args.column, co))
        write_rows(out, rows)
        print("  ", rows[-1], flush=True)
    write_rows(out, rows)      # the references of rows written before them
    plot(rows)


def write_rows(out, rows):
    with open(out, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=FIELDS)
        w.writeheader()
        w.writerows(rows)


def plot(rows):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(5, 3.5))
    def variant(r):
        return r["forcing"], r["fraction"], f"maxCo {float(r['courant']):g}"

    for v in sorted({variant(r) for r in rows}):
        sel = sorted((float(r["resolution"]), float(r["dP"]) / float(r["ergun"]))
                     for r in rows if variant(r) == v)
        ax.plot(*zip(*sel), "o-", label=" ".join(v))
    ax.axhline(1, color="k", ls="--", label="Ergun")
    if rows:
        ax.axhline(float(rows[0]["bvk"]) / float(rows[0]["ergun"]), color="k", ls=":",
                   label="Beetstra et al.")
        ax.axhline(float(rows[0]["eisfeld"]) / float(rows[0]["ergun"]), color="k", ls="-.",
                   label="Eisfeld-Schnitzlein (walls)")
    ax.set(xlabel="D/dx", ylabel="ΔP / Ergun", yscale="log",
           title="fixed sphere bed, 4 d square")
    ax.legend()
    fig.tight_layout()
    fig.savefig(RESULTS / "bed_resolution.png", dpi=110)


if __name__ == "__main__":
    main()
