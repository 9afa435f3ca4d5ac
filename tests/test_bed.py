"""The fluidised bed on a small cross-section: packing by superDEMFoam,
fluidisation by superIbmFoam through the tutorial's own Allrun, the pressure
drop against the bed's weight, restart and 2-rank parallel against serial."""

import csv
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest

from superibm import bed, cases, packing

BED = cases.TUTORIALS / "vollmariBed"
WIDTH = 0.0216          # 3 sphere diameters
RESOLUTION = 3          # D/dx
U_GAS = 1.2             # [m/s]: the bed fluidises (see small_bed)


def small_bed(dest, end_time, schedule=((0, 0), (0.05, U_GAS))):
    """A 3 d wide, 0.3 m tall bed at D/dx 3 with the gas at U_GAS after a
    0.05 s ramp, written every 0.05 s, with the matrix forcing rate."""
    case = bed.copy_case(dest)
    params = case / "system/bedParameters"
    bed.set_entry(params, "height", 0.3)
    bed.set_entry(params, "tapHeight", 0.25)
    bed.set_entry(params, "fillHeight", 0.3)     # the DEM box closes the column
    bed.set_schedule(case, schedule)
    # The paper's blend: at D/dx 3 its drag is high and the bed lifts at a
    # gas speed a short test affords. The tutorial's surface forcing holds
    # this loose bed down at these resolutions (Delta P 56 % of the weight at
    # 2 m/s and D/dx 3, 91 % at 2.4 m/s and D/dx 4); the machinery under
    # test is the same
    bed.set_entry(case / "constant/particleProperties", "forcing",
                  "{ method fraction; scale matrix; }")
    control = case / "system/controlDict"
    bed.set_entry(control, "endTime", end_time)
    bed.set_entry(control, "writeInterval", 0.05)
    return case


def allrun(case, *args, resolution=RESOLUTION):
    res = subprocess.run(["./Allrun", "-width", str(WIDTH), "-resolution",
                          str(resolution), *args], cwd=case, env=cases.foam_env(),
                         capture_output=True, text=True, stdin=subprocess.DEVNULL)
    logs = "".join(p.read_text()[-3000:] for p in case.glob("log.*"))
    assert res.returncode == 0, res.stdout + res.stderr + logs
    return res.stdout


@pytest.fixture(scope="module")
def fluidised(tmp_path_factory):
    case = small_bed(tmp_path_factory.mktemp("bed") / "vollmariBed", 0.4)
    allrun(case)
    return case


def test_small_bed_fluidises_at_its_weight(fluidised):
    """Above U_mf the pressure drop carries the bed: its mean over the last
    0.2 s is the weight per area within 15 %, the particles have lifted off
    and none is lost (bedMonitor would stop the run). The bed slugs in a
    column 3 d wide, and the wall friction of the rising slug and its
    changing momentum move the mean by up to 10 %: measured within 10 % and
    +10.1 % in two runs (with frictionless walls the plug rose to the lid
    and the mean fell 24 % below the weight)."""
    case = fluidised
    series = bed.bed_series(case)
    assert np.all(series["particles"] == series["particles"][0])
    t, dp = bed.pressure_drop(case, 1.2)
    t0, t1 = 0.2, 0.4
    late = t > t0
    mass = series["mass"][0]
    weight = mass * bed.GRAVITY / WIDTH ** 2
    assert dp[late & (t <= t1)].mean() == pytest.approx(weight, rel=0.15)
    z = series["zMean"]
    assert z[series["time"] > 0.2].mean() > 1.1 * z[0]
    assert series["maxOverlap"].max() < 0.25    # bedMonitor's default bound
    rows = list(csv.DictReader(open(case / "postProcessing/bed/summary.csv")))
    plateau = [r for r in rows if r["quantity"].startswith("dP plateau") and
               "weight/area" in r["quantity"]]
    assert plateau and float(plateau[0]["value"]) > 0
    # the taps weigh the particles between them: at most the whole bed
    below = [r for r in rows if r["quantity"].endswith("below the tap")]
    assert below and 0 < float(below[0]["reference"]) <= float(plateau[0]["reference"])
    assert (case / "postProcessing/bed/pressure.png").is_file()
    assert (case / "postProcessing/bed/snapshot.png").is_file()


def test_the_tutorial_forcing_holds_a_packed_bed_at_rest(tmp_path):
    """The tutorial's own particleProperties (surface forcing, the fully
    covered rate at maxFractionGap 1e-3) with gas through the packed bed
    below U_mf: the particles stay where the packing left them. A forcing
    whose fully covered cells turn the solver's residual into loads shakes
    such a bed apart within milliseconds (kinetic energy of order 1e-3 J);
    this one keeps the packing's own residual motion, 2e-8 to 7e-8 J, and
    settles on by 2 micrometres in the 0.06 s (measured)."""
    case = small_bed(tmp_path / "vollmariBed", 0.06, schedule=((0, 0), (0.01, 0.4)))
    shutil.copy(BED / "spheres/constant/particleProperties",
                case / "constant/particleProperties")
    bed.set_entry(case / "system/controlDict", "writeInterval", 0.06)
    allrun(case, resolution=4)
    series = bed.bed_series(case)
    late = series["time"] > 0.03
    assert np.all(series["particles"] == series["particles"][0])
    # 2e-7 J is a mean speed of 4 mm/s for these 0.021 kg
    assert series["kineticEnergy"][late].max() < 2e-7
    assert np.abs(series["zMean"] - series["zMean"][0]).max() < 1e-5
    assert series["maxOverlap"].max() < 0.02
    t, dp = bed.pressure_drop(case, 1.2)
    held = dp[t > 0.03]
    assert held.std() < 0.01 * held.mean()


def test_small_bed_restart_continues_exactly(fluidised, tmp_path):
    """From the slugging bed at 0.25 s, a run written every 0.005 s and its
    continuation from 0.255 s reach the same particle state at 0.26 s to
    round-off (not to the bit: an unidentified last bit differs). A restart that mapped the particles afresh instead of where
    the run had mapped them (remapTolerance) differs at once; over longer
    windows the bed's chaos amplifies even the last bit."""
    runs = {}
    for name, start in (("continuous", "0.25"), ("restarted", "0.255")):
        case = tmp_path / name
        src = fluidised if name == "continuous" else runs["continuous"]
        keep = {"0", start}
        shutil.copytree(src, case, ignore=lambda d, names: {
            n for n in names if Path(d) == Path(src) and cases._is_number(n)
            and n not in keep} | {n for n in names if n in ("postProcessing",)
                                  or n.startswith("log.")})
        control = case / "system/controlDict"
        bed.set_entry(control, "endTime", 0.26)
        bed.set_entry(control, "writeInterval", 0.005)
        cases.run(case, "superIbmFoam")
        runs[name] = case
    a = packing.read_state(runs["continuous"], "0.26")
    b = packing.read_state(runs["restarted"], "0.26")
    # measured 2e-13 m and 3e-10 m/s after the 25 or so steps
    assert np.abs(a["position"] - b["position"]).max() < 1e-11
    assert np.abs(a["velocity"] - b["velocity"]).max() < 1e-8


def test_small_bed_two_ranks_match_serial(fluidised, tmp_path):
    """With 2 scotch ranks the particles cross the processor boundary; the
    pressure drop of the first 100 steps and the particle state after them
    match the serial run within the solvers' tolerances."""
    runs = {}
    for name, procs in (("serial", 0), ("parallel", 2)):
        case = tmp_path / name
        shutil.copytree(fluidised, case, ignore=shutil.ignore_patterns(
            "0.*", "[1-9]*", "postProcessing", "log.*", "VTK"))
        control = case / "system/controlDict"
        bed.set_entry(control, "adjustTimeStep", "no")
        bed.set_entry(control, "deltaT", 2e-4)
        bed.set_entry(control, "endTime", 0.02)
        bed.set_entry(control, "writeInterval", 0.02)
        if procs:
            # scotch, not the tutorial's columns: its cut is the one a user
            # gets by default, and the particles cross it too
            cases.set_entry(case / "system/decomposeParDict", "method", "scotch")
            cases.run(case, "decomposePar", "-force")
            cases.run(case, "superIbmFoam", parallel=procs)
            cases.run(case, "reconstructPar", "-latestTime")
        else:
            cases.run(case, "superIbmFoam")
        runs[name] = case
    t0, dp0 = bed.pressure_drop(runs["serial"], 1.2)
    t1, dp1 = bed.pressure_drop(runs["parallel"], 1.2)
    assert len(t0) == len(t1) == 100
    assert np.allclose(dp0, dp1, rtol=1e-3, atol=1e-3 * np.abs(dp0).max())
    a = packing.read_state(runs["serial"], "0.02")
    b = packing.read_state(runs["parallel"], "0.02")
    assert a["names"] == b["names"]
    assert np.abs(a["position"] - b["position"]).max() < 1e-7


def two_spheres_case(tmp_path, overlap, series=None):
    """Two fixed d = 0.6 spheres of the periodic Stokes cube (n = 16) whose
    surfaces overlap by `overlap`, run for one step."""
    case = cases.periodic_sphere_case(tmp_path / "two", 16, 0.05)
    props = case / "constant/particleProperties"
    text = props.read_text()
    x = 0.3 - overlap / 2
    body = ("{{ shape sphere; diameter 0.6; material solid; position ({} 1.015 1.015);"
            " motion fixed; }}")
    particles = (f"particles\n{{\n    left {body.format(1.015 - x)}\n"
                 f"    right {body.format(1.015 + x)}\n}}\n")
    text = text[:text.index("particles\n{")] + particles
    if series is not None:
        cases.set_entry(case / "system/controlDict", "functions/particles/particles", series)
    props.write_text(text.replace("rhoFluid        1;",
                                  "rhoFluid        1;\nmaxInitialOverlap 0.2;"))
    return case


def test_shared_cells_are_covered_once(tmp_path):
    """Two spheres overlapping by 5 % of d at a contact: no cell is more than
    fully covered, and the covered volume is that of their union (two
    spheres less the lens) within the single sphere's discretisation error
    (0.5 %); the loads split between them (the equal
    drag of the symmetric pair in creeping flow, to 1e-4)."""
    d, overlap = 0.6, 0.03
    case = two_spheres_case(tmp_path, overlap)
    cases.run(case, "superIbmFoam")
    from superibm.foamio import read_internal_field
    eps = read_internal_field(case / "0.05/ibmVolumeFraction", 16 ** 3)
    assert eps.max() <= 1 + 1e-12
    volume = (cases.PERIODIC_CUBE / 16) ** 3 * eps.sum()
    r, h = d / 2, overlap / 2
    union = 2 * (4 / 3 * np.pi * r ** 3) - 2 * (np.pi * h * h * (3 * r - h) / 3)
    assert volume == pytest.approx(union, rel=5e-3)
    from superibm.particles import particle_series
    fl, fr = (particle_series(case, n)["Fx"][-1] for n in ("left", "right"))
    assert fl == pytest.approx(fr, rel=1e-4)


def test_particle_series_names_must_exist(tmp_path):
    """particleLoads naming no particle stops the run, naming the entry."""
    case = two_spheres_case(tmp_path, 0.0, series="(left middle)")
    with pytest.raises(RuntimeError, match="particles: no particle named middle"):
        cases.run(case, "superIbmFoam")


def test_interior_pressure_drop_is_the_bed_gradient(tmp_path):
    """bed.interior_pressure_drop on a column of 2 x 2 x 10 cubes: the
    fluid-weighted layer means of p have the fluid's slope, whatever the
    fully covered cells hold (here a slope of their own)."""
    nw, nh, height = 2, 10, 0.1
    (tmp_path / "system").mkdir()
    (tmp_path / "system/bedParameters").write_text(
        f"nWidth {nw};\nnHeight {nh};\nheight {height};\n")
    z = np.repeat((np.arange(nh) + 0.5) * height / nh, nw * nw)
    solid = np.tile([0.0, 0.0, 1.0, 0.5], nh)
    p = 100 - 400 * z + (solid == 1) * 5000 * z     # kinematic; the fluid's slope 400
    folder = tmp_path / "0.05"
    folder.mkdir()
    for name, values in (("p", p), ("ibmVolumeFraction", solid)):
        (folder / name).write_text(
            "FoamFile { version 2.0; format ascii; class volScalarField; object %s; }\n"
            "dimensions [0 0 0 0 0 0 0];\ninternalField nonuniform List<scalar> %d (%s);\n"
            "boundaryField {}\n" % (name, values.size, " ".join(f"{v:.12g}" for v in values)))
    dp = bed.interior_pressure_drop(tmp_path, "0.05", 1.2, 0.11)
    assert dp == pytest.approx(1.2 * 400 * 0.11, rel=1e-9)
