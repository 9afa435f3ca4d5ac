"""Single-particle generator, steady criterion and the validation pipeline
(a tiny sphere case through run_case -> summary.csv)."""

import csv
import re
import shutil
import subprocess
import json
import math
from pathlib import Path

import numpy as np
import pytest

from superibm import references as ref
from superibm import singleparticle as sp
from superibm import cases, steady, validation


def rotate(axis, deg, v):
    """Rodrigues' rotation of v about axis by deg."""
    k = np.asarray(axis, dtype=float)
    k /= np.linalg.norm(k)
    th = math.radians(deg)
    v = np.asarray(v, dtype=float)
    return (v * math.cos(th) + np.cross(k, v) * math.sin(th)
            + k * np.dot(k, v) * (1 - math.cos(th)))


@pytest.mark.parametrize("angle", [0, 15, 30, 45, 60, 75, 90])
def test_orientation_turns_the_symmetry_axis_in_the_drag_lift_plane(angle):
    axis, deg = sp.orientation(angle)
    z = rotate(axis, deg, (0, 0, 1))
    p = math.radians(angle)
    assert z == pytest.approx([math.cos(p), -math.sin(p), 0], abs=1e-12)
    assert z == pytest.approx(sp.symmetry_axis(angle), abs=1e-12)


@pytest.mark.parametrize("shape", list(sp.SHAPES))
def test_all_bodies_have_the_paper_volume(shape):
    # tables 1 and 4: all bodies are volume-equivalent to the d = 0.1 m sphere
    assert sp.equivalent_diameter(shape) == pytest.approx(0.1, rel=5e-4)


def test_aspect_ratios_of_table4():
    assert sp.aspect_ratio("superellipsoid-AR2") == pytest.approx(2)
    assert sp.aspect_ratio("cylinder-AR4") == pytest.approx(4)
    with pytest.raises(ValueError):
        sp.shape_name("cylinder", 3)


def test_case_files(tmp_path):
    c = sp.Case(shape="cylinder", re=90, angle=30, resolution=8)
    d = c.write(tmp_path / "case")
    props = (d / "constant/particleProperties").read_text()
    u = 90 * sp.NU / sp.equivalent_diameter("cylinder")
    assert f"Uref            {u:.10g};" in props
    assert "epsilon1        0.0001;" in props
    ctrl = (d / "system/controlDict").read_text()
    assert "type            steadyDrag;" in ctrl and "tolerance       0.001;" in ctrl
    dx = c.d / 8
    # viscous cap nu dt/dx^2 = 1 (the run blows up beyond ~10)
    assert f"maxDeltaT       {dx * dx / sp.NU:.8g};" in ctrl
    assert "ddtSchemes      { default backward; }" in (d / "system/fvSchemes").read_text()
    low = sp.Case(shape="sphere", re=0.1, steady_stop=False).write(tmp_path / "low")
    assert "steadyState;" in (low / "system/fvSchemes").read_text()
    assert "consistent          yes;" in (low / "system/fvSolution").read_text()
    assert "steadyDrag" not in (low / "system/controlDict").read_text()
    # written again over itself, with and without the stop
    again = sp.Case(shape="sphere", re=0.1).write(tmp_path / "low")
    assert (again / "system/controlDict").read_text().count("type            steadyDrag;") == 1
    assert "particleLoads" in (again / "system/controlDict").read_text()


CUSTOM = "superquadric:0.05,0.035,0.07,0.6,0.8"


def test_any_superquadric_is_a_case(tmp_path):
    """A body the tables do not list, given by its half-lengths and
    exponents: its dictionary, its volume-equivalent d (closed form) and a
    few steps of the solver, whose covered volume matches that volume."""
    a, b, c, e1, e2 = 0.05, 0.035, 0.07, 0.6, 0.8
    exact = 2 * a * b * c * e1 * e2 * sp._beta(e1 / 2 + 1, e1) * sp._beta(e2 / 2, e2 / 2)
    assert sp.volume(CUSTOM) == pytest.approx(exact, rel=1e-12)
    case = sp.Case(shape=CUSTOM, re=30, angle=20, resolution=6, convective_times=2)
    d = case.write(tmp_path / "custom")
    props = (d / "constant/particleProperties").read_text()
    assert "halfLengths     (0.05 0.035 0.07);" in props
    assert "epsilon1        0.6;" in props and "epsilon2        0.8;" in props
    assert "\n    body\n" in props
    assert f"Uref            {30 * sp.NU / sp.equivalent_diameter(CUSTOM):.10g};" in props
    cases.run(d, "blockMesh")
    log = cases.run(d, "superIbmFoam").read_text()
    covered = float(re.search(r"particles (\S+) m3 \((\S+) %\)", log)[2])
    assert abs(covered) < 2.0      # per cent, D/dx 6
    s = validation.particle_series(d, case.particle_name())
    assert len(s["Cd"]) > 3 and np.all(np.isfinite(s["Cd"]))


@pytest.mark.parametrize("shape", ["superquadric:0.05,0.035", "superquadric:0.05,0.03,0.07,0,1",
                                   "superquadric:a,b,c,1,1", "disc"])
def test_malformed_shapes_are_refused(shape):
    with pytest.raises(ValueError):
        sp.Case(shape=shape)


def test_steady_window_spread():
    t = np.linspace(0.0, 10.0, 101)
    assert steady.window_spread(t, np.full_like(t, 2.0), 1.0) == 0.0
    # linear ramp 9..10 over the last unit: range 1 about a mean of 9.5
    assert steady.window_spread(t, t, 1.0) == pytest.approx(1 / 9.5)
    assert steady.window_spread(t[:5], t[:5], 1.0) is None    # shorter than the window


def test_steady_criterion():
    t = np.linspace(0.0, 30.0, 301)
    assert steady.is_steady(t, 1 + 1e-5 * np.sin(t), 5.0, 1e-3)
    assert not steady.is_steady(t, 1 + 1e-2 * np.sin(t), 5.0, 1e-3)
    assert steady.estimate(t[t < 14], t[t < 14], 5.0) is None    # under three windows
    # a slow mode: C_D = 1 + 0.01 exp(-t/50) changes 1e-3 over a window
    # of 5 but has 0.55 % still to come at t = 30; the range test alone
    # would stop, the estimate says 0.55 % (geometric series, exact here)
    slow = 1 + 0.01 * np.exp(-t / 50)
    assert steady.window_spread(t, slow, 5.0) < 1.1e-3
    rng, remaining = steady.estimate(t, slow, 5.0)
    assert remaining == pytest.approx(0.01 * np.exp(-30 / 50), rel=0.05)
    assert not steady.is_steady(t, slow, 5.0, 2e-3)
    assert steady.is_steady(t, 1 + 1e-4 * np.exp(-t / 50), 5.0, 2e-3)
    # a turning point: a fast mode down, a slow one up (as SIMPLE-C at
    # Re 0.1 for the AR 2 superellipsoid at 45 deg); the range alone stops
    # at the flat part with 0.23 % still to come, the estimate later with
    # 0.16 % (the fast mode in the oldest window makes it low; within 2x)
    tt = np.linspace(0.0, 200.0, 2001)
    turn = 1 + 0.05 * np.exp(-tt / 1.5) + 0.004 * (1 - np.exp(-tt / 20))
    to_come = np.abs(turn / 1.004 - 1)
    by_range = next(k for k in range(5, tt.size)
                    if (steady.window_spread(tt[:k + 1], turn[:k + 1], 5.0) or 1) < 1e-3)
    by_both = next(k for k in range(5, tt.size)
                   if steady.is_steady(tt[:k + 1], turn[:k + 1], 5.0, 1e-3))
    assert to_come[by_range] > 2e-3 and to_come[by_both] < 2e-3
    # changes that do not shrink count ten times the last
    grow = 1 + 1e-4 * np.exp(t / 10)
    m = [grow[(t > a) & (t <= a + 5)].mean() for a in (15, 20, 25)]
    assert steady.estimate(t[1:], grow[1:], 5.0)[1] == pytest.approx(10 * (m[2] - m[1]) / m[2])
    assert not steady.is_steady(t, grow, 5.0, 1e-3)


def test_summary_rows_of_known_results():
    # the comparison logic on given numbers (no run): Happel-Brenner x Oseen
    # at AR 2, phi 0, and a cylinder/superellipsoid ratio
    res = {}
    for shape, angle, cd, cl in [("superellipsoid-AR2", 0.0, 233.0, 0.0),
                                 ("cylinder-AR2", 0.0, 247.7, 0.0)]:
        name, c = validation.make(shape, 0.1, angle)
        res[name] = {"name": name, "params": c.params(), "Cd": cd, "Cl": cl, "Ct": 0.0}
    rows = validation.compare(res)
    hb = [r for r in rows if r["reference_source"].startswith("Happel")]
    assert len(hb) == 1
    c0, _ = ref.happel_brenner_spheroid(0.1, 2)
    assert hb[0]["reference"] == pytest.approx(229.34 * (1 + 3 * (229.34 * 0.1 / 24) * 0.1 / 16),
                                               rel=2e-4)
    assert hb[0]["error_percent"] == pytest.approx(100 * (233.0 / hb[0]["reference"] - 1))
    ratio = [r for r in rows if "cylinder/superellipsoid" in r["quantity"]]
    assert ratio[0]["value"] == pytest.approx(247.7 / 233.0)
    assert ratio[0]["reference"] == pytest.approx(1.0632)


def test_pipeline_smoke(tmp_path):
    """A tiny sphere (Re = 100, D/dx = 4, 17k cells, stops steady near
    60 d/U) through run_case and summarise: the CSV has the issue's columns
    and a row against Clift-Grace-Weber's 1.087 (oracles.md table); the
    solver's steadyDrag stop fires where steady.is_steady first holds."""
    c = sp.Case(shape="sphere", re=100, resolution=4, convective_times=100, max_co=2)
    name = validation.case_name("sphere", 100, None, 4)
    res = validation.run_all({name: c}, runs=tmp_path / "runs")
    rows = validation.summarise(res, tmp_path / "results")
    with open(tmp_path / "results/summary.csv") as f:
        reader = csv.DictReader(f)
        assert reader.fieldnames == validation.COLUMNS
        table = list(reader)
    cgw = [r for r in table if r["reference_source"] == "Clift-Grace-Weber"]
    assert len(cgw) == 1 and cgw[0]["case"] == name
    assert float(cgw[0]["reference"]) == pytest.approx(1.087, rel=1e-3)
    # coarse: D/dx = 4 is +31 % after 60 d/U (validation/README);
    # only a sanity bound here, 50 % of the reference
    assert float(cgw[0]["value"]) == pytest.approx(1.087, rel=0.5)
    assert len(rows) == 1 and (tmp_path / "results/report.md").is_file()
    # the solver ended on its own criterion, which is the Python one
    assert res[name]["steady"] and res[name]["end_convective_times"] < 99
    s = validation.particle_series(tmp_path / "runs" / name, c.particle_name())
    t, cd, w = np.asarray(s["Time"]), np.asarray(s["Cd"]), c.steady_window * c.t_conv
    first = next(k for k in range(t.size) if steady.is_steady(t[:k + 1], cd[:k + 1], w, 1e-3))
    assert first == t.size - 1
    # resuming: the finished case is not run again
    again = validation.run_all({name: c}, runs=tmp_path / "runs")
    assert again[name]["wall_time"] == res[name]["wall_time"]


def test_stokes_initial_field_is_stokes_flow():
    """The SIMPLE path's initial field: no slip on the sphere, the stream
    far away, divergence-free, and grad p = nu lap u (Stokes' equations),
    checked by central differences at points around the sphere."""
    from superibm.initial import stokes_sphere_flow
    a, u, nu = 0.05, 2e-3, 1.5e-5
    rng = np.random.default_rng(3)
    dirs = rng.normal(size=(20, 3))
    dirs /= np.linalg.norm(dirs, axis=1)[:, None]
    vel, _ = stokes_sphere_flow(a * dirs, a, u, nu)
    assert np.abs(vel).max() < 1e-12 * u
    far, _ = stokes_sphere_flow(1e6 * a * dirs, a, u, nu)
    assert np.abs(far - [u, 0, 0]).max() < 1e-5 * u
    inside, _ = stokes_sphere_flow(0.5 * a * dirs, a, u, nu)
    assert np.abs(inside).max() == 0.0

    x0 = a * rng.uniform(1.3, 3.0, size=(10, 1)) * dirs[:10]
    h = 1e-4 * a
    e = np.eye(3) * h
    div = np.zeros(len(x0))
    lap = np.zeros((len(x0), 3))
    gradp = np.zeros((len(x0), 3))
    v0, _ = stokes_sphere_flow(x0, a, u, nu)
    for k in range(3):
        vp, pp = stokes_sphere_flow(x0 + e[k], a, u, nu)
        vm, pm = stokes_sphere_flow(x0 - e[k], a, u, nu)
        div += (vp[:, k] - vm[:, k]) / (2 * h)
        lap += (vp - 2 * v0 + vm) / h**2
        gradp[:, k] = (pp - pm) / (2 * h)
    scale = u / a
    assert np.abs(div).max() < 1e-6 * scale
    assert np.abs(gradp - nu * lap).max() < 1e-4 * nu * u / a**2
    # the SIMPLE path (Re < 10) starts from it, time marching from the stream
    assert sp.Case(shape="sphere", re=0.1).initial == "stokes"
    assert sp.Case(shape="sphere", re=100).initial == "uniform"


def test_grid_sequencing_names_and_parameters():
    # SIMPLE-C cases start from the next coarser run, which is itself the
    # case the grid study would run (same parameters, same name)
    name, c = validation.make("sphere", 0.1, resolution=8, upstream=10, downstream=20,
                              side=10, tag="dom10")
    assert c.precursor == 4
    pname, pc = validation.precursor_of(name, c)
    qname, qc = validation.make("sphere", 0.1, resolution=4, upstream=10, downstream=20,
                                side=10, tag="dom10")
    assert (pname, pc.params()) == (qname, qc.params()) == ("sphere-Re0.1-r4-dom10", qc.params())
    assert validation.make("sphere", 1, resolution=16)[1].precursor == 8
    assert validation.make("sphere", 100, resolution=8)[1].precursor is None   # time marching
    with pytest.raises(ValueError):
        sp.Case(re=0.1, resolution=8, precursor=8)


def test_tutorial_allrun_takes_the_validation_path(tmp_path):
    """A single-particle tutorial's Allrun and validation/Allrun make and
    run the same case: the same defaults, the precursor on the next coarser
    grid (Re 0.1, D/dx 6 from 4), the solver's stop; the C_D series of the
    two runs are identical to the last digit."""
    tut = tmp_path / "tutorials"
    tut.mkdir()
    shutil.copytree(cases.TUTORIALS / "superellipsoid", tut / "superellipsoid")
    shutil.copy(cases.TUTORIALS / "singleParticleAllrun", tut)
    run = subprocess.run(["./Allrun", "-shape", "sphere", "-Re", "0.1", "-angle", "0",
                          "-resolution", "6", "-convectiveTimes", "1"],
                         cwd=tut / "superellipsoid", env=cases.foam_env(),
                         capture_output=True, text=True, stdin=subprocess.DEVNULL)
    assert run.returncode == 0, run.stdout + run.stderr
    name, c = validation.make("sphere", 0.1, resolution=6, convective_times=1)
    assert c.precursor == 4
    validation.run_all({name: c}, runs=tmp_path / "runs")
    series = "postProcessing/particles/0/sphere.dat"
    for tutorial, valid in ((tut / "superellipsoid", tmp_path / "runs" / name),
                            (tut / "superellipsoid/precursor-r4",
                             tmp_path / "runs/sphere-Re0.1-r4")):
        assert (tutorial / series).read_text() == (valid / series).read_text()
    assert "interpolating U" in (tut / "superellipsoid/log.mapFields").read_text()


def test_grid_sequencing_maps_the_coarse_field(tmp_path):
    """Re 0.1, D/dx 6 from D/dx 3, 10 iterations each: the fine run starts
    from the coarse field (mapFields), and its cost includes the coarse one."""
    c = sp.Case(shape="sphere", re=0.1, resolution=6, upstream=5, downstream=10, side=5,
                convective_times=1, precursor=3)
    res = validation.run_all({"s-r6": c}, runs=tmp_path)
    pre = json.loads((tmp_path / "s-r3/result.json").read_text())
    assert res["s-r6"]["precursor"] == "s-r3" and pre["precursor"] is None
    # core-seconds are CPU seconds (the solver's ExecutionTime), not wall-clock
    cpu = [cases.cpu_seconds(tmp_path / n) for n in ("s-r6", "s-r3")]
    assert res["s-r6"]["cpu_time"] == cpu[0] > 0
    assert res["s-r6"]["core_seconds"] == pytest.approx(sum(cpu))
    # a result stored before the CPU time was recorded gets it from its log
    old = {k: v for k, v in res["s-r6"].items() if k != "cpu_time"}
    assert validation.with_cpu_time(old, tmp_path)["core_seconds"] == pytest.approx(sum(cpu))
    assert "interpolating U" in (tmp_path / "s-r6/log.mapFields").read_text()
    # after a spike in the first iteration (the sharper body meets the
    # coarse field) the fine C_D continues the coarse one within the change
    # of resolution (D/dx 3 -> 6: 11 %)
    fine = validation.particle_series(tmp_path / "s-r6", c.particle_name())["Cd"]
    coarse = validation.particle_series(tmp_path / "s-r3", c.particle_name())["Cd"]
    assert fine[0] > 1.2 * fine[4] and fine[4] == pytest.approx(coarse[-1], rel=0.15)


def test_richardson_recovers_a_second_order_limit():
    c = {r: 1.25 + 3.0 / r**2 for r in (4, 8, 16)}     # C(h) = C + k h^2
    p = validation.observed_order(c[4], c[8], c[16])
    assert p == pytest.approx(2.0, rel=1e-12)
    assert validation.richardson(c[8], c[16], 2.0, p) == pytest.approx(1.25, rel=1e-12)
    # first order: the same limit with p = 1
    c1 = {r: 1.25 + 0.7 / r for r in (4, 8, 16)}
    p1 = validation.observed_order(c1[4], c1[8], c1[16])
    assert p1 == pytest.approx(1.0, rel=1e-12)
    assert validation.richardson(c1[8], c1[16], 2.0, p1) == pytest.approx(1.25, rel=1e-12)
    # no order from differences that change sign or grow
    assert validation.observed_order(1.0, 1.1, 1.05) is None
    assert validation.observed_order(1.0, 1.1, 1.3) is None


def test_grid_study_rows_extrapolate_the_sphere():
    """compare() on a made-up grid study C_D = 1.09 + 4 h^2 on D/dx 4, 8,
    16, 30: the observed order 2 and the Richardson values 1.09 (from 8 and
    16, and from 16 and 30) come out as rows."""
    results = {}
    for r in (4, 8, 16, 30):
        name, case = validation.make("sphere", 100, resolution=r)
        results[name] = {"name": name, "params": case.params(),
                         "Cd": 1.09 + 4.0 / r**2, "Cl": 0.0, "Ct": 0.0}
    rows = validation.compare(results)
    order = [r for r in rows if r["quantity"].startswith("observed order")]
    extrapolated = [r for r in rows if r["quantity"].startswith("C_D Richardson")]
    assert len(order) == 1 and order[0]["value"] == pytest.approx(2.0, rel=1e-9)
    assert len(extrapolated) == 2
    assert all(r["value"] == pytest.approx(1.09, rel=1e-9) for r in extrapolated)
    assert [r["case"] for r in extrapolated] == ["sphere-Re100-r16", "sphere-Re100-r30"]
    # the grid study's normalisation is by the finest run, D/dx 30
    finest = [r for r in rows if r["quantity"] == "C_D/C_D(finest)"]
    assert len(finest) == 3
    assert all(r["reference_source"] == "finest grid run, D/dx = 30" for r in finest)


def test_domain_rows_extrapolate_in_one_over_L():
    """compare() on made-up Re 0.1 boxes C_D = 240 (1 + 0.8/L), L the side
    half-width 10, 20, 40 d: both two-box extrapolations give 240, and the
    20-vs-40 row documents the confinement of the default box."""
    results = {}
    for tag, side in (("dom10", 10), ("", 20), ("dom40", 40)):
        name, case = validation.make("sphere", 0.1, upstream=side, downstream=2 * side,
                                     side=side, tag=tag)
        results[name] = {"name": name, "params": case.params(),
                         "Cd": 240.0 * (1 + 0.8 / side), "Cl": 0.0, "Ct": 0.0}
    rows = validation.compare(results)
    inf = [r for r in rows if r["quantity"].startswith("C_D extrapolated to an unbounded")]
    assert [r["case"] for r in inf] == ["sphere-Re0.1-r8", "sphere-Re0.1-r8-dom40"]
    assert all(r["value"] == pytest.approx(240.0, rel=1e-12) for r in inf)
    box = [r for r in rows if r["quantity"] == "C_D domain 20/40/20 vs 40/80/40"]
    assert len(box) == 1 and box[0]["value"] == pytest.approx(249.6)
    assert box[0]["reference"] == pytest.approx(244.8) and box[0]["pass"] == "n/a"
