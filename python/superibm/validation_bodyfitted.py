"""Body-fitted references of the single-particle cases (bodyfitted.py) next
to the immersed-boundary case in the same box: validation/Allrun
bodyfitted.

Each reference is three levels of a body-fitted polyhedral mesh solved by
simpleFoam in validation/runs/bodyfitted/<case>/L<level>, its Richardson
value and grid convergence index; the immersed-boundary case of the same
name (validation.make, D/dx 8) runs in validation/runs/<case> as in the
single-particle group.  Both are resumable: a finished level or case is
not run again.  Outputs: rows of summary.csv and
validation/results/bodyfitted.csv (every level's cells, coefficients and
core-seconds next to the immersed-boundary run's).
"""

import re
from pathlib import Path

from . import bodyfitted
from . import validation as val

# (shape, Re, angles) in the order they run
REFERENCES = (
    ("sphere", 100, (0,)),
    ("cylinder", 90, (0, 15, 30, 45, 90)),
    ("superellipsoid", 90, (0, 15, 30, 45, 90)),
    # table 4's AR 2 body in the 20/40/20 d box, against Happel-Brenner
    # x Oseen at +2.6 / +3.0 %
    ("superellipsoid-AR2", 0.1, (0, 90)),
)
# immersed-boundary cases at a finer D/dx, judged against the reference of
# their case at D/dx 8: is the D/dx-8 error the resolution's?
FINER = (("cylinder", 90, 0, 16),)
LEVELS = (1, 2, 3)
# the immersed boundary against the body-fitted value in the same box: the
# resolved target of the single-particle group (2 % at D/dx 8, Re <= 100)
TOLERANCE = val.TOLERANCES["resolved"]


def all_cases():
    """{name: Case} of the immersed-boundary twins (validation.make)."""
    out = {}
    for shape, re_, angles in REFERENCES:
        for angle in angles:
            name, c = val.make(shape, re_, angle)
            out[name] = c
    return out


def finer_cases():
    """{name: (Case, name of the D/dx-8 case whose reference judges it)}."""
    out = {}
    for shape, re_, angle, resolution in FINER:
        name, c = val.make(shape, re_, angle, resolution)
        out[name] = (c, val.make(shape, re_, angle)[0])
    return out


def run_reference(name, case, runs, log=print):
    """The three levels of one reference: [result of each level]."""
    return [bodyfitted.run_level(case, lv, Path(runs) / "bodyfitted" / name / f"L{lv}", log)
            for lv in LEVELS]


def finished_reference(name, case, runs):
    """The levels' results if all three are finished, else None."""
    import json
    out = []
    for lv in LEVELS:
        f = Path(runs) / "bodyfitted" / name / f"L{lv}" / "result.json"
        if not f.is_file():
            return None
        res = json.loads(f.read_text())
        if res.get("params") != bodyfitted.params(case, lv):
            return None
        out.append(bodyfitted.with_cpu_time(res, f.parent))
    return out


def run_group(runs, only=None, log=print):
    """Run (or resume) every reference and its immersed-boundary twin;
    returns {name: (ibm result, [level results])}."""
    out = {}
    for name, c in all_cases().items():
        if only and not re.search(only, name):
            continue
        ibm = val.run_case(name, c, runs, log)
        out[name] = (ibm, run_reference(name, c, runs, log))
    for name, (c, _) in finer_cases().items():
        if not only or re.search(only, name):
            val.run_case(name, c, runs, log)
    return out


def collect(runs):
    """{name: (ibm result or None, levels)} of every finished reference."""
    out = {}
    for name, c in all_cases().items():
        levels = finished_reference(name, c, runs)
        if levels is not None:
            out[name] = (val.finished(name, c, runs), levels)
    return out


def richardson_values(results):
    """{name: Richardson C_D} of collect's references."""
    return {name: bodyfitted.grid_study(levels)["Cd"] for name, (_, levels) in results.items()}


def finer_results(runs):
    """{name: (ibm result, name of its reference)} of the finished FINER
    cases."""
    out = {}
    for name, (c, ref_name) in finer_cases().items():
        res = val.finished(name, c, runs)
        if res is not None:
            out[name] = (res, ref_name)
    return out


def summary_rows(results, row, finer=None):
    """Rows of summary.csv for collect's results (and, with `finer`, the
    finer_results against the reference of their case)."""
    rows = []
    for name, (ibm, ref_name) in (finer or {}).items():
        if ref_name in results:
            g = bodyfitted.grid_study(results[ref_name][1])
            rows.append(row(name, "C_D against body-fitted", ibm["Cd"], g["Cd"],
                            f"body-fitted Richardson ({ref_name})", TOLERANCE))
    for name, (ibm, levels) in results.items():
        g = bodyfitted.grid_study(levels)
        fine = levels[-1]
        shape = ibm["params"]["shape"] if ibm else name.split("-")[0]
        order = "n/a" if g["order"] is None else f"{g['order']:.2f}"
        src = (f"body-fitted, Richardson from {fine['cells']} cells and two coarser "
               f"(order {order}, GCI {100 * g['gci']:.2f} %)")
        if g["order"] is not None:
            rows.append(row(f"bodyfitted-{name}", "observed order of C_D on three levels",
                            g["order"], 2.0, "second-order schemes", None))
        if ibm:
            # the reference against the correlation the IBM case is judged
            # by (no target: how far the correlation is from this box's C_D)
            ref_cd, source = _correlation(ibm["params"])
            rows.append(row(f"bodyfitted-{name}", "C_D Richardson (same box)", g["Cd"],
                            ref_cd, source, None))
        if ibm:
            rows.append(row(name, "C_D against body-fitted", ibm["Cd"], g["Cd"], src, TOLERANCE))
            # C_L where it is not zero by symmetry
            if abs(g_cl := fine["Cl"]) > 1e-3:
                rows.append(row(name, "C_L against body-fitted (finest level)", ibm["Cl"],
                                g_cl, "body-fitted", None))
    return rows


def _correlation(params):
    """(C_D, name) of the correlation of the single-particle group for a
    case: Clift-Grace-Weber (sphere), Happel-Brenner x Oseen (the AR 2
    spheroid at Re 0.1), Hoelzer-Sommerfeld (the table-1 bodies)."""
    from . import references as ref
    from .singleparticle import aspect_ratio
    shape, re_, angle = params["shape"], params["re"], params["angle"]
    if shape == "sphere":
        return ref.clift_grace_weber(re_), "Clift-Grace-Weber"
    if re_ < 1 and shape.startswith("superellipsoid"):
        c0, c90 = ref.happel_brenner_spheroid(re_, aspect_ratio(shape))
        c0, c90 = c0 * ref.oseen_factor(c0, re_), c90 * ref.oseen_factor(c90, re_)
        return ref.stokes_limit_cd(c0, c90, angle), "Happel-Brenner x Oseen"
    return ref.holzer_sommerfeld(re_, *val._body_sphericities(shape, angle)), "Hoelzer-Sommerfeld"


def cost_table(results):
    """Rows of bodyfitted.csv: each level and the immersed-boundary run."""
    table = []
    for name, (ibm, levels) in results.items():
        g = bodyfitted.grid_study(levels)
        for lv, r in zip(LEVELS, levels):
            table.append({"case": name, "run": f"body-fitted L{lv}", "cells": r["cells"],
                          "Cd": r["Cd"], "Cl": r["Cl"], "Ct": r["Ct"],
                          "iterations_or_steps": r["iterations"],
                          "core_seconds": r["core_seconds"],
                          "mesh_seconds": r["mesh_seconds"],
                          "Cd_vs_richardson_percent": 100 * (r["Cd"] / g["Cd"] - 1)})
        if ibm:
            table.append({"case": name, "run": "immersed boundary D/dx 8", "cells": ibm["cells"],
                          "Cd": ibm["Cd"], "Cl": ibm["Cl"], "Ct": ibm["Ct"],
                          "iterations_or_steps": ibm["steps"],
                          "core_seconds": ibm["core_seconds"],
                          "mesh_seconds": ibm.get("mesh_time", 0.0),
                          "Cd_vs_richardson_percent": 100 * (ibm["Cd"] / g["Cd"] - 1)})
    return table


COST_COLUMNS = ["case", "run", "cells", "Cd", "Cl", "Ct", "iterations_or_steps",
                "core_seconds", "mesh_seconds", "Cd_vs_richardson_percent"]


def markdown(results):
    lines = ["| case | IBM C_D | body-fitted L1 / L2 / L3 | Richardson | order | GCI | "
             "IBM error | IBM core-s | body-fitted core-s (L3) |",
             "|---|---|---|---|---|---|---|---|---|"]
    for name, (ibm, levels) in results.items():
        g = bodyfitted.grid_study(levels)
        ls = " / ".join(f"{r['Cd']:.4f}" for r in levels)
        order = "–" if g["order"] is None else f"{g['order']:.2f}"
        err = f"{100 * (ibm['Cd'] / g['Cd'] - 1):+.2f} %" if ibm else ""
        ibm_cd = f"{ibm['Cd']:.4f}" if ibm else ""
        ibm_cost = f"{ibm['core_seconds']:.0f}" if ibm else ""
        lines.append(f"| {name} | {ibm_cd} | {ls} | {g['Cd']:.4f} | {order} | "
                     f"{100 * g['gci']:.2f} % | {err} | {ibm_cost} | "
                     f"{levels[-1]['core_seconds'] + levels[-1]['mesh_seconds']:.0f} |")
    return "\n".join(lines)
