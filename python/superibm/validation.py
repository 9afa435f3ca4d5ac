"""Single-particle validation: run the cases, compare with the
literature, write validation/results/{summary.csv, cases.csv, report.md,
*.png}.

    python -m superibm.validation [--quick] [--jobs N] [--only REGEX] [--list]
    python -m superibm.validation benchmark [--Re 1 100] [--resolutions 4 8 16]
    python -m superibm.validation bodyfitted | unstructured [--only REGEX] [--list]

Every case runs in validation/runs/<name>; a case whose result.json matches
its parameters is not run again, so an interrupted run resumes.  The
summary has one row per compared number; a row fails when |error| exceeds
its tolerance, and tolerances are fixed here (see TOLERANCES), never
adjusted to a result.
"""

import argparse
import csv
import json
import math
import re
import shutil
import sys
import threading
import time
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import numpy as np

from . import cases
from . import references as ref
from .particles import particle_series
from .singleparticle import (MAX_CO, SHAPES, SIMPLE_BELOW_RE, Case, aspect_ratio,
                             default_case, default_precursor)
from .steady import estimate, run_to_steady

REPO = Path(__file__).resolve().parents[2]
RUNS = REPO / "validation" / "runs"
RESULTS = REPO / "validation" / "results"

COLUMNS = ["case", "quantity", "value", "reference", "reference_source",
           "error_percent", "tolerance_percent", "pass"]

# Tolerances [%], fixed before any result was seen:
TOLERANCES = {
    # target: sphere C_D within 2 % of the reference at D/dx = 8 (and so
    # at any finer grid); the same target for the Stokes-regime bodies whose
    # reference is analytical (Happel-Brenner with the Oseen factor)
    "resolved": 2.0,
    # Hoelzer-Sommerfeld is a fit to measured and simulated data with a mean
    # deviation of about 14 % (their 2008 paper), so a resolved result
    # cannot be held closer to it than that
    "correlation": 14.0,
    # cylinder/superellipsoid ratios against the paper's own simulations:
    # the same 2 % as the resolved target
    "paper": 2.0,
}

GRID_STUDY = (4, 8, 16, 30)
# The unsteady wake at Re 1000 never meets the steady stop: marched at
# maxCo 0.8 for 100 d/U, its coefficients are the means over the second
# half of the run (the first half is the start-up from the uniform stream)
UNSTEADY = dict(max_co=0.8, convective_times=100.0)
ANGLES = (0, 15, 30, 45, 60, 75, 90)


# ---------------------------------------------------------------------------
# The cases

def case_name(shape, re_, angle=None, resolution=8, tag=""):
    s = f"{shape}-Re{re_:g}"
    if angle is not None:
        s += f"-a{angle:g}"
    s += f"-r{resolution:g}" + (f"-{tag}" if tag else "")
    return s


def make(shape, re_, angle=0.0, resolution=8, tag="", **kw):
    """(name, Case): the case of default_case (the tutorials' too) and its
    name in validation/runs."""
    c = default_case(shape, re_, angle, resolution, **kw)
    name = case_name(shape, re_, None if shape == "sphere" else angle, resolution, tag)
    return name, c


def all_cases(quick=False):
    """{name: Case} of the full single-particle set, or of the --quick subset."""
    out = {}

    def add(*a, **kw):
        name, c = make(*a, **kw)
        out[name] = c

    if quick:
        for re_ in (1, 10, 100):
            add("sphere", re_)
        add("sphere", 100, resolution=4)
        for angle in (0, 45, 90):
            add("superellipsoid", 90, angle)
        return out

    # 1. sphere, paper table 3, and the grid study (fig. 4)
    for re_ in (0.1, 1, 10, 100):
        add("sphere", re_)
    # Re 1000: an unsteady wake, time-averaged (see UNSTEADY); D/dx 8 and 16
    for r in (8, 16):
        add("sphere", 1000, resolution=r, **UNSTEADY)
    # confinement at Re = 0.1: the paper's 20/40/20 d against 10/20/10 d,
    # extrapolated to an unbounded domain assuming C_D - C_D(inf) ~ 1/L
    add("sphere", 0.1, upstream=10, downstream=20, side=10, tag="dom10")
    # and 40/80/40 d: beyond the Oseen length d/Re = 10 d the disturbance
    # decays faster than 1/r, so the two smaller boxes alone overstate it
    add("sphere", 0.1, upstream=40, downstream=80, side=40, tag="dom40")
    for re_ in (1, 100):
        for r in GRID_STUDY:
            # Re 100 at D/dx 30 starts from the converged D/dx 16 field: from
            # rest C_D still varied by 2.3e-3 over 5 d/U after 24 d/U and 1.9
            # core-hours; from D/dx 16, steady after 15 d/U and 0.8 core-hours
            seq = dict(precursor=16) if (re_, r) == (100, 30) else {}
            add("sphere", re_, resolution=r, **seq)
    # domain checks at D/dx = 8: the paper's 20/40/20 against 5/15/5 (Re =
    # 100 runs in 5/15/5, Re = 10 in 20/40/20, see default_domain)
    add("sphere", 100, upstream=20, downstream=40, side=20, tag="dom20")
    add("sphere", 10, upstream=5, downstream=15, side=5, tag="dom5")
    # 2. table 1 bodies, Re 0.3 and 90, phi = 0..90 (fig. 6, 7)
    for shape in ("superellipsoid", "cylinder"):
        for re_ in (0.3, 90):
            for angle in ANGLES:
                add(shape, re_, angle)
    # 3. table 4 bodies, Re = 0.1 (fig. 9-11)
    for shape in ("superellipsoid-AR2", "superellipsoid-AR4", "cylinder-AR2", "cylinder-AR4"):
        for angle in (0, 45, 90):
            add(shape, 0.1, angle)
    return out


# ---------------------------------------------------------------------------
# Running

def _window_mean(t, y, t_window):
    t, y = np.asarray(t), np.asarray(y)
    sel = t >= t[-1] - t_window
    if sel.sum() < 3:
        sel = t >= t[-1] - 0.1 * (t[-1] - t[0])
    return float(y[sel].mean()), float(y[sel].max() - y[sel].min())


def finished(name, case, runs=RUNS):
    """The stored result of a case, if it ran with these parameters."""
    f = Path(runs) / name / "result.json"
    if f.is_file():
        res = json.loads(f.read_text())
        stored = dict(res.get("params", {}))
        stored.setdefault("initial", "uniform")  # runs before the Stokes start
        stored.setdefault("precursor", None)     # runs before grid sequencing
        stored.setdefault("extrapolation", 0)    # and before the extrapolation
        # runs before the forcing and convection choices: the fraction forcing
        # and linear convection (linearUpwind above CENTRAL_MAX_CELL_RE),
        # what "auto" still gives on the SIMPLE path
        stored.setdefault("forcing", "fraction")
        if stored["forcing"] == "wall":       # the surface forcing's old name
            stored["forcing"] = "surface"
        stored.setdefault("convection", "auto")
        # the first runs stopped from Python (`monitor`) on the range
        # criterion the solver's steadyDrag condition took over
        if stored.pop("monitor", None) is not None:
            stored.setdefault("steady_stop", True)
        # SIMPLE-C runs before the stop estimated the change still to come
        # stopped too early and are run again; time-marching ones are kept
        # (the default tutorial: C_D the same to 1e-4 with either stop)
        old_stop = res.get("stop", "range") == "range" and stored.get("steady_stop", True)
        if old_stop and stored.get("algorithm") == "simple":
            return None
        if stored == case.params():
            return with_cpu_time(res, runs)
    return None


def with_cpu_time(res, runs=RUNS):
    """A stored result with its CPU time: results written before the CPU
    time was recorded held the wall-clock time as core-seconds; the
    solver's log in the run directory gives the CPU time."""
    if "cpu_time" in res:
        return res
    cpu = cases.cpu_seconds(Path(runs) / res["name"])
    if cpu is None:
        return res
    pre = 0.0
    if res.get("precursor"):
        f = Path(runs) / res["precursor"] / "result.json"
        pre = with_cpu_time(json.loads(f.read_text()), runs)["core_seconds"]
    return {**res, "cpu_time": cpu, "core_seconds": cpu + pre}


def precursor_of(name, case):
    """(name, Case) of the coarser run whose field starts case."""
    p = dict(case.params())
    p["resolution"] = case.precursor
    p["precursor"] = default_precursor(case.algorithm, case.precursor)
    pname = re.sub(rf"-r{case.resolution:g}(?=-|$)", f"-r{case.precursor:g}", name, count=1)
    return pname, Case(**p)


_case_locks = {}
_locks_guard = threading.Lock()


def run_case(name, case, runs=RUNS, log=print, mesher=None):
    """Run one case unless runs/<name>/result.json holds its result (one
    thread at a time per case: --jobs N may share a precursor).  mesher:
    a function of the case directory that makes constant/polyMesh instead
    of blockMesh and returns what the result records of the mesh (under
    "mesh"), e.g. unstructured.make_mesh."""
    with _locks_guard:
        lock = _case_locks.setdefault(str(Path(runs) / name), threading.Lock())
    with lock:
        return _run_case(name, case, runs, log, mesher)


def _run_case(name, case, runs, log, mesher=None):
    d = Path(runs) / name
    result_file = d / "result.json"
    params = case.params()
    done = finished(name, case, runs)
    if done:
        return done
    pre = None
    if case.precursor:
        pname, pcase = precursor_of(name, case)
        pre = run_case(pname, pcase, runs, log)
    if d.exists():
        shutil.rmtree(d)
    d.parent.mkdir(parents=True, exist_ok=True)
    case.write(d)
    t0 = time.time()
    mesh_info = None
    if mesher is None:
        cases.run(d, "blockMesh")
    else:
        mesh_info = mesher(d)
    case.initialise(d)
    if pre:
        cases.run(d, "mapFields", str(Path(runs).resolve() / pre["name"]), "-consistent",
                  "-sourceTime", "latestTime")
    mesh_time = time.time() - t0
    log(f"validation: {name}: {cases.number_of_cells(d)} cells, running ...")
    run = run_to_steady(d, case.t_conv, case.steady_window, case.steady_tolerance)
    s = particle_series(d, case.particle_name())
    tw = case.steady_window * case.t_conv
    if not run["steady"] and case.algorithm == "transient":
        # not steady by the end: average over the second half
        tw = 0.5 * float(s["Time"][-1])
    cd, cd_range = _window_mean(s["Time"], s["Cd"], tw)
    # what the stop does not see: the relative change of C_D over the last
    # 10 d/U (100 SIMPLE-C iterations), a measure of unfinished convergence
    t, cds = np.asarray(s["Time"]), np.asarray(s["Cd"])
    back = np.searchsorted(t, t[-1] - 10 * case.t_conv)
    drift = float((cds[-1] - cds[back]) / cds[-1]) if t[-1] - t[0] >= 10 * case.t_conv else None
    # the stop's own estimate of the relative change still to come
    est = estimate(t, cds, tw)
    cl, _ = _window_mean(s["Time"], s["Cl"], tw)
    ct, _ = _window_mean(s["Time"], s["Ct"], tw)
    res = {
        "name": name, "params": params, "algorithm": case.algorithm,
        "cells": cases.number_of_cells(d),
        "Cd": cd, "Cl": cl, "Ct": ct, "Cd_window_range": cd_range, "Cd_drift_10": drift,
        "Cd_to_come": est[1] if est else None,
        "averaged_over": tw / case.t_conv,   # d/U: the window, or the second half
        "steady": run["steady"], "end_time": float(s["Time"][-1]),
        "end_convective_times": float(s["Time"][-1] / case.t_conv),
        "steps": int(len(s["Time"])), "wall_time": run["wall_time"],
        "cpu_time": run["cpu_time"], "mesh_time": mesh_time,
        # the solver's CPU seconds with the precursor's (and its precursors')
        "core_seconds": run["cpu_time"] + (pre["core_seconds"] if pre else 0.0),
        "precursor": pre["name"] if pre else None,
        "stop": "range+estimate",
        "d": case.d, "U": case.u,
    }
    if mesh_info is not None:
        res["mesh"] = mesh_info
    result_file.write_text(json.dumps(res, indent=1) + "\n")
    log(f"validation: {name}: C_D = {cd:.5g}, C_L = {cl:.4g}, C_T = {ct:.4g}, "
        f"t = {res['end_convective_times']:.1f} d/U in {res['steps']} steps, "
        f"{run['wall_time']:.1f} s, steady {run['steady']}")
    return res


def run_all(todo, runs=RUNS, jobs=1):
    results = {}
    if jobs <= 1:
        for name, c in todo.items():
            results[name] = run_case(name, c, runs)
    else:
        with ThreadPoolExecutor(max_workers=jobs) as pool:
            futs = {name: pool.submit(run_case, name, c, runs)
                    for name, c in todo.items()}
            for name, f in futs.items():
                results[name] = f.result()
    return results


# ---------------------------------------------------------------------------
# Comparisons

def row(case, quantity, value, reference, source, tol):
    err = 100.0 * (value / reference - 1.0) if reference else float("nan")
    ok = "n/a" if tol is None else ("yes" if abs(err) <= tol else "no")
    return {"case": case, "quantity": quantity, "value": value, "reference": reference,
            "reference_source": source, "error_percent": err,
            "tolerance_percent": "" if tol is None else tol, "pass": ok}


def richardson(c_coarse, c_fine, ratio, order):
    """Grid-converged estimate from two grids ratio apart, error ~ h^order."""
    return c_fine + (c_fine - c_coarse) / (ratio**order - 1)


def observed_order(c4, c8, c16):
    """Order p of C(h) = C + k h^p from three grids halving h, or None when
    the differences do not shrink monotonically."""
    d1, d2 = c4 - c8, c8 - c16
    if d1 * d2 <= 0 or abs(d2) >= abs(d1):
        return None
    return math.log2(d1 / d2)


def _richardson_rows(re_, get):
    """The sphere's C_D extrapolated from D/dx = 8 and 16 with the order
    observed on 4, 8, 16: what the method converges to (the grid error of
    D/dx = 8 separated from everything else)."""
    runs = {r_: get("sphere", re_, resolution=r_) for r_ in (4, 8, 16)}
    if any(rr is None for _, rr in runs.values()):
        return []
    c4, c8, c16 = (runs[r_][1]["Cd"] for r_ in (4, 8, 16))
    p = observed_order(c4, c8, c16)
    if p is None:
        return []
    name = runs[16][0]
    rows = [row(name, "observed order of C_D on D/dx 4, 8, 16", p, 2.0,
                "second-order scheme", None),
            row(name, f"C_D Richardson-extrapolated from D/dx 8 and 16 (p = {p:.2f})",
                richardson(c8, c16, 2.0, p), ref.clift_grace_weber(re_),
                "Clift-Grace-Weber", TOLERANCES["resolved"])]
    # and from the two finest grids, with the same order
    name30, r30 = get("sphere", re_, resolution=30)
    if r30 is not None:
        rows.append(row(name30, f"C_D Richardson-extrapolated from D/dx 16 and 30 (p = {p:.2f})",
                        richardson(c16, r30["Cd"], 30 / 16, p), ref.clift_grace_weber(re_),
                        "Clift-Grace-Weber", TOLERANCES["resolved"]))
    return rows


def _body_sphericities(shape, angle):
    kind, size, e1, _ = SHAPES[shape]
    a, _, c = size
    return ref.sphericities("cylinder" if e1 < 0.5 else "spheroid", a, c, angle)


def compare(results):
    """Summary rows for every compared number whose cases ran."""
    rows = []
    T = TOLERANCES

    def get(shape, re_, angle=0.0, resolution=8, tag=""):
        name = case_name(shape, re_, None if shape == "sphere" else angle, resolution, tag)
        return name, results.get(name)

    # sphere against CGW / Stokes; the grid study
    for name, r in results.items():
        p = r["params"]
        if p["shape"] != "sphere":
            continue
        re_ = p["re"]
        tol = T["resolved"] if p["resolution"] >= 8 else None
        rows.append(row(name, "C_D", r["Cd"], ref.clift_grace_weber(re_),
                        "Clift-Grace-Weber", tol))
        if re_ <= 0.1:
            rows.append(row(name, "C_D", r["Cd"], ref.oseen(re_), "Oseen", tol))
    for re_ in (1, 100):
        fine = max((rr["params"]["resolution"] for rr in results.values()
                    if rr["params"]["shape"] == "sphere" and rr["params"]["re"] == re_
                    and rr["name"] == case_name("sphere", re_, None, rr["params"]["resolution"])),
                   default=None)
        if fine is None:
            continue
        _, rf = get("sphere", re_, resolution=fine)
        for r_ in GRID_STUDY:
            name, rr = get("sphere", re_, resolution=r_)
            if rr is None or r_ == fine:
                continue
            rows.append(row(name, "C_D/C_D(finest)", rr["Cd"] / rf["Cd"], 1.0,
                            f"finest grid run, D/dx = {fine:g}",
                            T["resolved"] if r_ >= 8 else None))
        rows.extend(_richardson_rows(re_, get))
    # Re = 0.1: domain-extrapolated C_D (confinement removed)
    name10, r10 = get("sphere", 0.1, tag="dom10")
    name20, r20 = get("sphere", 0.1)
    name40, r40 = get("sphere", 0.1, tag="dom40")

    def unbounded(small, large):
        """C_D at L -> infinity from two boxes, assuming C_D - C_D(inf) ~ 1/L
        (an upper bound on the correction once L passes the Oseen length)"""
        sa, sb = small["params"]["side"], large["params"]["side"]
        return (sb * large["Cd"] - sa * small["Cd"]) / (sb - sa)

    if r10 and r20:
        cd_inf = unbounded(r10, r20)
        rows.append(row(name20, "C_D extrapolated to an unbounded domain (1/L)", cd_inf,
                        ref.clift_grace_weber(0.1), "Clift-Grace-Weber", T["resolved"]))
        rows.append(row(name20, "C_D domain 20/40/20 vs unbounded (1/L)", r20["Cd"],
                        cd_inf, f"extrapolation from {name10} and {name20}", None))
    if r20 and r40:
        rows.append(row(name40, "C_D extrapolated to an unbounded domain (1/L, 20 and 40 d)",
                        unbounded(r20, r40), ref.clift_grace_weber(0.1), "Clift-Grace-Weber",
                        T["resolved"]))
        rows.append(row(name20, "C_D domain 20/40/20 vs 40/80/40", r20["Cd"], r40["Cd"],
                        f"same case in 40/80/40 d ({name40})", None))
    # domain check: the effect of 5/15/5 against 20/40/20 must stay below the
    # error reported at Re = 100 (which runs in 5/15/5); at Re = 10 it does
    # not, so Re = 10 runs in 20/40/20 and the row only documents it
    name, big = get("sphere", 100, tag="dom20")
    _, small = get("sphere", 100)
    if big and small:
        err = abs(100 * (small["Cd"] / ref.clift_grace_weber(100) - 1))
        rows.append(row(case_name("sphere", 100), "C_D domain 5/15/5 vs 20/40/20",
                        small["Cd"], big["Cd"], f"same case in 20/40/20 d ({name}); "
                        "tolerance = reported error vs CGW", round(err, 3)))
    name, small = get("sphere", 10, tag="dom5")
    _, big = get("sphere", 10)
    if big and small:
        rows.append(row(name, "C_D domain 5/15/5 vs 20/40/20", small["Cd"], big["Cd"],
                        f"same case in 20/40/20 d ({case_name('sphere', 10)})", None))

    # bodies of table 1 and 4
    for name, r in results.items():
        p = r["params"]
        shape, re_, angle = p["shape"], p["re"], p["angle"]
        if shape == "sphere":
            continue
        sph = _body_sphericities(shape, angle)
        rows.append(row(name, "C_D", r["Cd"], ref.holzer_sommerfeld(re_, *sph),
                        "Hoelzer-Sommerfeld (2008)", T["correlation"]))
        is_spheroid = SHAPES[shape][2] > 0.5
        ar = aspect_ratio(shape)
        if re_ <= 0.3 and is_spheroid:
            c0, c90 = ref.happel_brenner_spheroid(re_, ar)
            cd_ang = ref.stokes_limit_cd(c0, c90, angle)
            f = ref.oseen_factor(cd_ang, re_)
            rows.append(row(name, "C_D", r["Cd"], cd_ang * f,
                            "Happel-Brenner x Oseen factor", T["resolved"]))
            if 0 < angle < 90:
                cl = ref.stokes_limit_cl(c0 * ref.oseen_factor(c0, re_),
                                         c90 * ref.oseen_factor(c90, re_), angle)
                rows.append(row(name, "C_L", r["Cl"], cl,
                                "Happel-Brenner eq. 3.3 with Oseen-corrected C_D,0/90",
                                T["resolved"]))
        if re_ <= 0.3 and 0 < angle < 90:
            # consistency with the Stokes-limit laws from our own phi = 0, 90
            _, r0 = get(shape, re_, 0.0, p["resolution"])
            _, r90 = get(shape, re_, 90.0, p["resolution"])
            if r0 and r90:
                rows.append(row(name, "C_D", r["Cd"],
                                ref.stokes_limit_cd(r0["Cd"], r90["Cd"], angle),
                                "Stokes-limit law from our C_D(0), C_D(90)", T["resolved"]))
                rows.append(row(name, "C_L", r["Cl"],
                                ref.stokes_limit_cl(r0["Cd"], r90["Cd"], angle),
                                "Stokes-limit law from our C_D(0), C_D(90)", T["resolved"]))
    # cylinder vs superellipsoid (paper section 3.3)
    paper = {("AR2", 0.0, "Cd"): 1.0632, ("AR4", 0.0, "Cd"): 1.0625,
             ("AR2", 90.0, "Cd"): 1.0383, ("AR4", 90.0, "Cd"): 1.0382,
             ("AR2", 45.0, "Cl"): 1 - 0.1122, ("AR4", 45.0, "Cl"): 1 - 0.0391}
    for (ar, angle, q), value in paper.items():
        n_c, rc = get(f"cylinder-{ar}", 0.1, angle)
        _, rs = get(f"superellipsoid-{ar}", 0.1, angle)
        if rc and rs:
            qn = "C_D" if q == "Cd" else "C_L"
            rows.append(row(n_c, f"{qn} cylinder/superellipsoid", rc[q] / rs[q], value,
                            "paper section 3.3 (Wang et al. 2025)", T["paper"]))
    return rows


# ---------------------------------------------------------------------------
# Output

def _fmt(v):
    if isinstance(v, float):
        return "nan" if math.isnan(v) else f"{v:.6g}"
    return str(v)


def write_csv(path, rows, columns):
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=columns, extrasaction="ignore")
        w.writeheader()
        for r in rows:
            w.writerow({k: _fmt(r.get(k, "")) for k in columns})


CASE_COLUMNS = ["name", "algorithm", "cells", "Cd", "Cl", "Ct", "Cd_window_range", "averaged_over", "Cd_drift_10",
                "Cd_to_come", "steady", "precursor",
                "end_convective_times", "steps", "wall_time", "cpu_time", "core_seconds"]


def plots(results, out):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    files = []
    sph = [r for r in results.values() if r["params"]["shape"] == "sphere"
           and r["params"]["resolution"] == 8 and r["name"].endswith("-r8")]
    if sph:
        fig, ax = plt.subplots(figsize=(5, 4))
        re_ = np.logspace(-1.3, 3.2, 200)
        ax.loglog(re_, [ref.clift_grace_weber(x) for x in re_], "k-", label="Clift")
        ax.loglog(re_[re_ < 3], [ref.stokes(x) for x in re_[re_ < 3]], "k--", label="Stokes")
        ax.loglog([r["params"]["re"] for r in sph], [r["Cd"] for r in sph], "ro",
                  mfc="none", label="present, D/dx = 8")
        ax.set_xlabel("Re")
        ax.set_ylabel("$C_D$")
        ax.legend()
        fig.tight_layout()
        fig.savefig(out / "sphere_cd_re.png", dpi=120)
        plt.close(fig)
        files.append("sphere_cd_re.png")

    fig, ax = plt.subplots(figsize=(5, 4))
    any_grid = False
    for re_, mk in ((1, "s"), (100, "o")):
        pts = sorted((r["params"]["resolution"], r["Cd"]) for r in results.values()
                     if r["params"]["shape"] == "sphere" and r["params"]["re"] == re_
                     and r["name"] == case_name("sphere", re_, None, r["params"]["resolution"]))
        if len(pts) < 2:
            continue
        any_grid = True
        x, y = np.array(pts).T
        ax.plot(x, y / y[-1], mk + "-", label=f"Re = {re_}, by finest")
        ax.plot(x, y / ref.clift_grace_weber(re_), mk + ":", mfc="none",
                label=f"Re = {re_}, by Clift")
    if any_grid:
        ax.axhline(1, color="k", lw=0.5)
        ax.set_xlabel("$D_p$/cell")
        ax.set_ylabel("normalised $C_D$")
        ax.legend()
        fig.tight_layout()
        fig.savefig(out / "sphere_grid_study.png", dpi=120)
        files.append("sphere_grid_study.png")
    plt.close(fig)

    for shape in ("superellipsoid", "cylinder"):
        for re_ in (0.3, 90):
            pts = sorted((r["params"]["angle"], r["Cd"], r["Cl"], r["Ct"])
                         for r in results.values()
                         if r["params"]["shape"] == shape and r["params"]["re"] == re_)
            if not pts:
                continue
            a, cd, cl, ct = np.array(pts).T
            fine = np.linspace(0, 90, 91)
            fig, axs = plt.subplots(1, 3, figsize=(12, 3.6))
            axs[0].plot(fine, [ref.holzer_sommerfeld(re_, *_body_sphericities(shape, x))
                               for x in fine], "k-", label="Hölzer-Sommerfeld")
            if re_ <= 0.3 and SHAPES[shape][2] > 0.5:
                c0, c90 = ref.happel_brenner_spheroid(re_, aspect_ratio(shape))
                f0, f90 = ref.oseen_factor(c0, re_), ref.oseen_factor(c90, re_)
                axs[0].plot(fine, [ref.stokes_limit_cd(c0 * f0, c90 * f90, x) for x in fine],
                            "b--", label="Happel-Brenner × Oseen")
                axs[1].plot(fine, [ref.stokes_limit_cl(c0 * f0, c90 * f90, x) for x in fine],
                            "b--", label="eq. 3.3")
            for ax, y, lab in zip(axs, (cd, cl, ct), ("$C_D$", "$C_L$", "$C_T$")):
                ax.plot(a, y, "ro", mfc="none", label="present")
                ax.set_xlabel("angle of attack φ [°]")
                ax.set_ylabel(lab)
                ax.set_xticks(range(0, 91, 15))
                ax.legend(fontsize=8)
            fig.suptitle(f"{shape}, Re = {re_:g}")
            fig.tight_layout()
            fn = f"{shape}_Re{re_:g}_vs_angle.png"
            fig.savefig(out / fn, dpi=120)
            plt.close(fig)
            files.append(fn)

    ar_pts = [r for r in results.values() if "-AR" in r["params"]["shape"]]
    if ar_pts:
        fig, axs = plt.subplots(1, 3, figsize=(12, 3.6))
        ars = np.linspace(1.05, 4.5, 60)
        hb = np.array([ref.happel_brenner_spheroid(0.1, x) for x in ars])
        for k, angle in enumerate((0.0, 90.0)):
            axs[k].plot(ars, hb[:, k], "k-", label="Happel-Brenner")
            axs[k].plot(ars, [c * ref.oseen_factor(c, 0.1) for c in hb[:, k]], "k--",
                        label="× Oseen factor")
        axs[2].plot(ars, [ref.stokes_limit_cl(c0, c90, 45) for c0, c90 in hb], "k-",
                    label="eq. 3.3")
        for kind, mk in (("superellipsoid", "o"), ("cylinder", "s")):
            for k, (angle, q) in enumerate(((0.0, "Cd"), (90.0, "Cd"), (45.0, "Cl"))):
                p = sorted((aspect_ratio(r["params"]["shape"]), r[q]) for r in ar_pts
                           if r["params"]["shape"].startswith(kind)
                           and r["params"]["angle"] == angle)
                if p:
                    x, y = np.array(p).T
                    axs[k].plot(x, y, mk, mfc="none", label=kind)
        for ax, t in zip(axs, ("$C_D$, φ = 0°", "$C_D$, φ = 90°", "$C_L$, φ = 45°")):
            ax.set_xlabel("AR")
            ax.set_title(t + ", Re = 0.1")
            ax.legend(fontsize=8)
        fig.tight_layout()
        fig.savefig(out / "aspect_ratio_Re0.1.png", dpi=120)
        plt.close(fig)
        files.append("aspect_ratio_Re0.1.png")
    return files


def report(rows, results, figures, out, title="Single-particle validation"):
    n_pass = sum(r["pass"] == "yes" for r in rows)
    n_fail = sum(r["pass"] == "no" for r in rows)
    lines = [f"# {title}", "",
             f"{len(results)} cases, {len(rows)} compared numbers: {n_pass} pass, "
             f"{n_fail} fail, {len(rows) - n_pass - n_fail} without a target.", "",
             "Steady path: maxCo and the stopping criterion of each case are in its "
             "`result.json` (validation/runs/<case>); a run ends once (max − min)/|mean| of C_D over the last "
             "window of convective times d/U is below the tolerance (or at the "
             "endTime cap, then `steady` is False).", "",
             "Tolerances: " + "; ".join(f"{k} {v:g} %" for k, v in TOLERANCES.items())
             + " (see `TOLERANCES` in python/superibm/validation.py for the reasons).", "",
             "## Compared numbers", "",
             "| case | quantity | value | reference | source | error % | tol % | pass |",
             "|---|---|---|---|---|---|---|---|"]
    for r in rows:
        lines.append("| " + " | ".join(_fmt(r[c]) for c in COLUMNS) + " |")
    lines += ["", "## Cases", "",
              "t/(d/U) of a SIMPLE-C case is its pseudo time, 10 iterations per d/U.", "",
              "| case | algorithm | cells | C_D | C_L | C_T | steady | t/(d/U) | steps | wall s |",
              "|---|---|---|---|---|---|---|---|---|---|"]
    for name in sorted(results):
        r = results[name]
        alg = r.get("algorithm", r["params"].get("algorithm", ""))
        lines.append(f"| {name} | {alg} | {r['cells']} | {r['Cd']:.5g} | {r['Cl']:.4g} | "
                     f"{r['Ct']:.4g} | {r['steady']} | {r['end_convective_times']:.1f} | "
                     f"{r['steps']} | {r['wall_time']:.1f} |")
    lines += ["", "## Figures", ""] + [f"![{f}]({f})" for f in figures]
    (out / "report.md").write_text("\n".join(lines) + "\n")


def summarise(results, out=RESULTS, runs=None):
    """summary.csv, cases.csv, figures and report of the single-particle
    results; with `runs`, also the rows of every case of the arrays,
    body-fitted and unstructured groups finished there."""
    from . import unstructured, validation_arrays, validation_bodyfitted
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    rows = compare(results)
    if runs is not None:
        rows += validation_arrays.summary_rows(validation_arrays.collect(runs), row)
        references = validation_bodyfitted.collect(runs)
        rows += validation_bodyfitted.summary_rows(
            references, row, validation_bodyfitted.finer_results(runs))
        rows += unstructured.summary_rows(unstructured.collect(runs), row,
                                          validation_bodyfitted.richardson_values(references))
    write_csv(out / "summary.csv", rows, COLUMNS)
    write_csv(out / "cases.csv",
              [{"algorithm": results[k]["params"].get("algorithm", ""), **results[k]}
               for k in sorted(results)], CASE_COLUMNS)
    figures = plots(results, out)
    report(rows, results, figures, out)
    return rows


# ---------------------------------------------------------------------------
# Benchmark: run time against error

def benchmark(res_list=(4, 8, 16), re_list=(1, 100), runs=RUNS / "benchmark",
              out=RESULTS / "benchmark", transient_low_re=None):
    """transient_low_re: the resolutions of the mode without the steady
    path for Re < SIMPLE_BELOW_RE (all of res_list if None): time marching
    there runs under the viscous cap, (D/dx)^2/Re steps per d/U (1920 steps
    for 30 d/U at D/dx 8, Re 1)."""
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    table = []
    for re_ in re_list:
        for r_ in res_list:
            for mode in ("transient", "steady"):
                if (mode == "transient" and re_ < SIMPLE_BELOW_RE
                        and transient_low_re is not None and r_ not in transient_low_re):
                    continue
                # without the steady path: time marching at maxCo 0.8 to
                # 30 d/U (at low Re under the viscous cap: slow); with it:
                # the default algorithm, maxCo and stopping criterion
                kw = (dict(max_co=0.8, convective_times=30.0, algorithm="transient",
                           steady_stop=False)
                      if mode == "transient" else dict(max_co=MAX_CO))
                name, c = make("sphere", re_, resolution=r_, tag=mode, **kw)
                res = run_case(name, c, runs)
                cgw = ref.clift_grace_weber(re_)
                table.append({"Re": re_, "resolution": r_, "mode": mode,
                              "algorithm": c.algorithm, "maxCo": c.max_co, "cells": res["cells"],
                              "end_convective_times": res["end_convective_times"],
                              "steps": res["steps"], "wall_time": res["wall_time"],
                              "core_seconds": res["core_seconds"], "Cd": res["Cd"],
                              "reference": cgw,
                              "error_percent": 100 * (res["Cd"] / cgw - 1)})
    cols = list(table[0])
    write_csv(out / "benchmark.csv", table, cols)
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(5.5, 4))
    for re_, col in zip(re_list, ("tab:blue", "tab:red", "tab:green")):
        for mode, mk in (("transient", "s"), ("steady", "o")):
            p = [t for t in table if t["Re"] == re_ and t["mode"] == mode]
            ax.loglog([t["core_seconds"] for t in p],
                      [max(abs(t["error_percent"]), 1e-3) for t in p], mk + "-",
                      color=col, mfc="none" if mode == "transient" else col,
                      label=f"Re = {re_:g}, {mode}")
            for t in p:
                ax.annotate(f"{t['resolution']:g}", (t["core_seconds"],
                            max(abs(t["error_percent"]), 1e-3)), fontsize=7)
    ax.axhline(2, color="k", lw=0.5, ls="--")
    ax.set_xlabel("core-seconds")
    ax.set_ylabel("|C_D error| vs Clift [%]")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(out / "pareto.png", dpi=120)
    plt.close(fig)
    return table


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = p.add_subparsers(dest="cmd")
    b = sub.add_parser("benchmark", help="sphere: run time against error")
    b.add_argument("--Re", type=float, nargs="+", default=[1, 100])
    b.add_argument("--resolutions", type=float, nargs="+", default=[4, 8, 16])
    b.add_argument("--transient-low-re", type=float, nargs="+", default=None,
                   help="resolutions of the run without the steady path below Re 10 "
                        "(default: all; time marching there is (D/dx)^2/Re steps per d/U)")
    b.add_argument("--runs", default=str(RUNS / "benchmark"))
    b.add_argument("--results", default=str(RESULTS / "benchmark"))
    ar = sub.add_parser("arrays", help="fixed random arrays of spheres and superquadrics (drag_arrays.csv)")
    ar.add_argument("--only", default=None, help="regex on case names")
    ar.add_argument("--list", action="store_true", help="list the cases and stop")
    bf = sub.add_parser("bodyfitted", help="body-fitted references (bodyfitted.csv)")
    bf.add_argument("--only", default=None, help="regex on case names")
    bf.add_argument("--list", action="store_true", help="list the cases and stop")
    un = sub.add_parser("unstructured", help="the immersed boundary on tetrahedra and polyhedra")
    un.add_argument("--only", default=None, help="regex on case names")
    un.add_argument("--list", action="store_true", help="list the cases and stop")
    p.add_argument("--quick", action="store_true",
                   help="the < 20 min subset (and one sphere array)")
    p.add_argument("--jobs", type=int, default=1,
                   help="cases at a time (2 only on an otherwise idle machine)")
    p.add_argument("--only", default=None, help="regex on case names")
    p.add_argument("--list", action="store_true", help="list the cases and stop")
    p.add_argument("--runs", default=str(RUNS))
    p.add_argument("--results", default=str(RESULTS))
    a = p.parse_args(argv)
    if a.cmd == "benchmark":
        for t in benchmark(a.resolutions, a.Re, Path(a.runs), Path(a.results),
                           a.transient_low_re):
            print(" ".join(f"{k}={_fmt(v)}" for k, v in t.items()))
        return 0
    if a.cmd == "arrays":
        return _arrays(a)
    if a.cmd in ("bodyfitted", "unstructured"):
        return _group(a)
    todo = all_cases(a.quick)
    if a.only:
        todo = {k: v for k, v in todo.items() if re.search(a.only, k)}
    if a.list:
        for k, c in todo.items():
            print(k, json.dumps(c.params()))
        return 0
    results = run_all(todo, Path(a.runs), a.jobs)
    if a.quick:
        from . import validation_arrays
        name, case = validation_arrays.quick_case()
        if not a.only or re.search(a.only, name):
            validation_arrays.run_case(name, case, Path(a.runs))
    # the summary covers every finished case of the full set, not only
    # those of this call (--only, --quick)
    for name, c in {**all_cases(False), **all_cases(True)}.items():
        if name not in results:
            done = finished(name, c, Path(a.runs))
            if done:
                results[name] = done
    rows = summarise(results, Path(a.results), Path(a.runs))
    fails = [r for r in rows if r["pass"] == "no"]
    print(f"validation: {len(rows)} rows, {len(fails)} failing -> {a.results}/summary.csv")
    return 0


def finished_single_particle(runs):
    """{name: result} of every finished single-particle case."""
    out = {}
    for name, c in {**all_cases(False), **all_cases(True)}.items():
        done = finished(name, c, runs)
        if done:
            out[name] = done
    return out


def _group(a):
    """validation/Allrun bodyfitted | unstructured: run the group
    (resumable), print its table, then the summary of everything finished."""
    from . import unstructured, validation_bodyfitted
    runs, out = Path(a.runs), Path(a.results)
    if a.cmd == "bodyfitted":
        todo = validation_bodyfitted.all_cases()
    else:
        todo = {k: c for k, (c, _) in unstructured.all_cases().items()}
    if a.list:
        for k, c in todo.items():
            if not a.only or re.search(a.only, k):
                print(k, json.dumps(c.params()))
        return 0
    if a.cmd == "bodyfitted":
        validation_bodyfitted.run_group(runs, a.only)
        done = validation_bodyfitted.collect(runs)
        out.mkdir(parents=True, exist_ok=True)
        write_csv(out / "bodyfitted.csv", validation_bodyfitted.cost_table(done),
                  validation_bodyfitted.COST_COLUMNS)
        print(validation_bodyfitted.markdown(done))
    else:
        unstructured.run_group(runs, a.only)
        print(unstructured.markdown(unstructured.collect(runs)))
    rows = summarise(finished_single_particle(runs), out, runs)
    fails = [r for r in rows if r["pass"] == "no"]
    print(f"validation: {len(rows)} rows, {len(fails)} failing -> {out}/summary.csv")
    return 0


def _arrays(a):
    """validation/Allrun arrays: run the group, then the summary of
    everything finished."""
    from . import validation_arrays
    if a.list:
        for k, c in validation_arrays.all_cases().items():
            if not a.only or re.search(a.only, k):
                print(k, json.dumps(c.params()))
        return 0
    print(validation_arrays.markdown(
        validation_arrays.run_group(Path(a.runs), Path(a.results), a.only)))
    rows = summarise(finished_single_particle(Path(a.runs)), Path(a.results), Path(a.runs))
    fails = [r for r in rows if r["pass"] == "no"]
    print(f"validation: {len(rows)} rows, {len(fails)} failing -> {a.results}/summary.csv, "
          f"drag_arrays.csv")
    return 0


if __name__ == "__main__":
    sys.exit(main())
