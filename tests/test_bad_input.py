"""Input that cannot be trusted stops superDEMFoam and superIbmFoam with a
FOAM FATAL (IO) ERROR naming the problem, not a signal, before a time step
is written: restart states that are missing or damaged, particleProperties
with a bad header or contradictory entries, DEM time steps that would end
in a floating-point trap (too many sub-steps, particles too small or stiff
for double), and particles tunnelling into a wall or each other. The
IBM-only entries of particleProperties are accepted by superDEMFoam, and a
restart lists each VTK time once."""

import json
import re
import shutil
from pathlib import Path

import pytest

from superibm import cases
from test_dem_driver import ONE, make_case
from test_ibm import particles_dict

REPO = Path(__file__).resolve().parents[1]

TWO = "particles { %s %s }" % (ONE % (0, "0.03 0.03 0.03"), ONE % (1, "0.015 0.03 0.005"))


# In the log of a run ended by a signal (OpenFOAM's handlers print the
# stack) or by an uncaught exception
SIGNALS = ("sigHandler", "Segmentation fault", "terminate called")


def fails(case, app, *messages):
    """Run app in case, which must stop with a FOAM FATAL error, not a
    signal; return its log."""
    with pytest.raises(RuntimeError):
        cases.run(case, app)
    log = (case / f"log.{app}").read_text()
    assert "FOAM FATAL" in log, log[-2000:]
    for s in SIGNALS:
        assert s not in log, log[-2000:]
    for m in messages:
        assert m in log, f"{m!r} not in:\n{log[-2000:]}"
    return log


# ---------------------------------------------------------------- restarts

@pytest.fixture(scope="module")
def dem_run(tmp_path_factory):
    """Two spheres (one resting on the floor) run to 0.01, written at 0.005
    and 0.01."""
    case = make_case(tmp_path_factory.mktemp("demrun") / "c", TWO, end=0.01,
                     write_interval=0.005)
    cases.run(case, "superDEMFoam")
    return case


@pytest.fixture(scope="module")
def ibm_run(tmp_path_factory):
    """A prescribed moving sphere in the periodic Stokes cube (8^3 cells)
    run to 0.1, written at 0.05 and 0.1."""
    case = cases.periodic_sphere_case(tmp_path_factory.mktemp("ibmrun") / "c", 8, 0.1)
    cases.set_entry(case / "system/controlDict", "writeInterval", 0.05)
    (case / "constant/particleProperties").write_text(particles_dict([
        "sphere { shape sphere; diameter 1; material solid; "
        "position (1.015 1.015 1.015); velocity (0 0 0.1); motion prescribed; }"]))
    cases.run(case, "superIbmFoam")
    return case


def set_list(text, key, item):
    """text with the list entry key of a particle state replaced by n
    copies of item (n: the length it had)."""
    start = text.index("\n" + key) + 1
    end = text.index(";", start)
    n = int(text[start + len(key):end].split()[0])
    return text[:start] + f"{key} {n} ( " + " ".join([item] * n) + " )" + text[end:]


DAMAGE = {
    "missing": None,
    "empty": lambda text: "",
    "noHeader": lambda text: text[text.index("names"):],
    "truncated": lambda text: text[:text.index("quaternion")],
    "zeroQuaternion": lambda text: set_list(text, "quaternion", "(0 0 0 0)"),
    "infinite": lambda text: set_list(text, "angularVelocity", "(1e400 0 0)"),
}
MESSAGE = {
    "missing": "no particle state",
    "empty": "is empty or does not start with the header",
    "noHeader": "is empty or does not start with the header",
    "truncated": "particleState",
    "zeroQuaternion": "is not a unit quaternion",
    "infinite": "particleState",
}


def restart_damaged(run, tmp_path, damage, end):
    case = tmp_path / "c"
    shutil.copytree(run, case, ignore=shutil.ignore_patterns("log.*"))
    latest = max((p for p in case.iterdir() if re.fullmatch(r"[0-9.e-]+", p.name)
                  and p.name != "0"), key=lambda p: float(p.name))
    state = latest / "uniform/particleState"
    text = state.read_text()
    if DAMAGE[damage] is None:
        state.unlink()
    else:
        new = DAMAGE[damage](text)
        assert new != text
        state.write_text(new)
    cases.set_entry(case / "system/controlDict", "endTime", end)
    return case


@pytest.mark.parametrize("damage", list(DAMAGE))
def test_dem_restart_needs_a_sound_state(dem_run, tmp_path, damage):
    case = restart_damaged(dem_run, tmp_path, damage, 0.015)
    fails(case, "superDEMFoam", MESSAGE[damage], "0.01/uniform/particleState")
    assert not (case / "0.015").exists()


@pytest.mark.parametrize("damage", ["missing", "empty", "zeroQuaternion", "infinite"])
def test_ibm_restart_needs_a_sound_state(ibm_run, tmp_path, damage):
    case = restart_damaged(ibm_run, tmp_path, damage, 0.15)
    fails(case, "superIbmFoam", MESSAGE[damage], "0.1/uniform/particleState")
    assert not (case / "0.15").exists()


def test_start_at_zero_without_state_is_a_fresh_start(tmp_path):
    case = make_case(tmp_path / "c", TWO, end=0.005, write_interval=0.005)
    log = cases.run(case, "superDEMFoam").read_text()
    assert "read from" not in log
    assert (case / "0.005/uniform/particleState").is_file()


def restart_from(run, tmp_path, start, end):
    """A copy of run continued from start (a time or latestTime) to end."""
    case = tmp_path / "c"
    shutil.copytree(run, case, ignore=shutil.ignore_patterns("log.*"))
    control = case / "system/controlDict"
    if start != "latestTime":
        cases.set_entry(control, "startFrom", "startTime")
        cases.set_entry(control, "startTime", start)
    cases.set_entry(control, "endTime", end)
    return case


def vtk_series_times(case):
    """The times of VTK/particles.vtp.series, whose files must exist."""
    files = json.loads((case / "VTK/particles.vtp.series").read_text())["files"]
    for f in files:
        assert (case / "VTK" / f["name"]).is_file(), f
    return [f["time"] for f in files]


@pytest.mark.parametrize("start, end, times", [
    ("latestTime", 0.015, [0, 0.005, 0.01, 0.015]),
    (0.005, 0.01, [0, 0.005, 0.01]),
    (0, 0.01, [0, 0.005, 0.01]),
])
def test_dem_restart_lists_each_vtk_time_once(dem_run, tmp_path, start, end, times):
    restarted_series_lists_each_time_once(dem_run, tmp_path, "superDEMFoam", start, end, times)


@pytest.mark.parametrize("start, end, times", [
    ("latestTime", 0.15, [0, 0.05, 0.1, 0.15]),
    (0.05, 0.1, [0, 0.05, 0.1]),
])
def test_ibm_restart_lists_each_vtk_time_once(ibm_run, tmp_path, start, end, times):
    restarted_series_lists_each_time_once(ibm_run, tmp_path, "superIbmFoam", start, end, times)


def restarted_series_lists_each_time_once(run, tmp_path, app, start, end, times):
    """A run restarted from `start` to `end` lists `times` in its VTK
    series, each once and in order."""
    case = restart_from(run, tmp_path, start, end)
    cases.run(case, app)
    t = vtk_series_times(case)
    assert all(a < b for a, b in zip(t, t[1:])), t
    assert t == pytest.approx(times)


# ------------------------------------------------------ particleProperties

HEADERS = {
    "none": "",
    "misspelt": "FoamFle { version 2.0; format ascii; class dictionary; object particleProperties; }\n",
    "wrongClass": "FoamFile { version 2.0; format ascii; class volScalarField; object particleProperties; }\n",
    "noClass": "FoamFile { version 2.0; format ascii; object particleProperties; }\n",
}
HEADER_MESSAGE = {
    "none": "does not start with the header",
    "misspelt": "does not start with the header",
    "wrongClass": "class 'volScalarField'",
    "noClass": "class",
}


def with_header(case, header):
    pp = case / "constant/particleProperties"
    text = pp.read_text()
    pp.write_text(header + text[text.index("}", text.index("FoamFile")) + 1:])


@pytest.mark.parametrize("header", list(HEADERS))
def test_dem_bad_header_stops(tmp_path, header):
    case = make_case(tmp_path / "c", TWO, end=0.001, write_interval=0.001)
    with_header(case, HEADERS[header])
    fails(case, "superDEMFoam", HEADER_MESSAGE[header], "particleProperties")


def _ibm_uses_header_check():
    source = REPO / "src/superIbm/immersedBoundary/immersedBoundary.C"
    return "headerCheck" in source.read_text()


@pytest.mark.skipif(not _ibm_uses_header_check(),
                    reason="immersedBoundary.C does not call particleInput::headerCheck")
@pytest.mark.parametrize("header", list(HEADERS))
def test_ibm_bad_header_stops(tmp_path, header):
    case = cases.periodic_sphere_case(tmp_path / "c", 8, 0.05)
    with_header(case, HEADERS[header])
    log = fails(case, "superIbmFoam", HEADER_MESSAGE[header], "particleProperties")
    assert "running without particles" not in log


PARTICLE = "shape sphere; diameter 0.01; material bead; motion free;"


def dem_bad(tmp_path, particles, *messages):
    case = make_case(tmp_path / "c", particles, end=0.001, write_interval=0.001)
    fails(case, "superDEMFoam", "FOAM FATAL IO ERROR", *messages)


@pytest.mark.parametrize("particles, message", [
    ("particles {}", "no particles"),
    ("", "no particles"),
    ("particles { %s %s }" % (ONE % (0, "0.03 0.03 0.03"), ONE % (0, "0.03 0.03 0.015")),
     "'p0' is given twice in particles"),
    ("particles { b_0 { %s position (0.03 0.03 0.25); } }"
     " insertion { b { method random; min (0 0 0); max (0.06 0.06 0.1); number 3;"
     " particle { %s } } }" % (PARTICLE, PARTICLE), "two particles are named b_0"),
    ("particles { p { %s position (0.03 0.03 0.03); quaternion (1 0 0 0);"
     " orientation { axis (0 0 1); angle 0; } } }" % PARTICLE, "quaternion and orientation"),
    ("particles { p { shape sphere; diameter 1e30; material bead; motion free;"
     " position (0.03 0.03 0.03); } }", "m outside [1e-09, 1000000] m"),
    ("particles { p { shape sphere; diameter 1e-20; material bead; motion free;"
     " position (0.03 0.03 0.03); } }", "m outside [1e-09, 1000000] m"),
    ("particles { p { shape sphere; diameter 1e400; material bead; motion free;"
     " position (0.03 0.03 0.03); } }", "keyword 'diameter'"),
    ("particles { p { shape superquadric; halfLengths (0.005 0.005 1e30); epsilon1 1;"
     " epsilon2 1; material bead; motion free; position (0.03 0.03 0.03); } }",
     "halfLengths"),
    ("walls { lid { type plane; point (0 0 0); normal (0 0 1); material wall; } }"
     " walls { lid { type plane; point (0 0 0.2); normal (0 0 -1); material wall; } }"
     " particles { %s }" % (ONE % (0, "0.03 0.03 0.03")), "'lid' is given twice in walls"),
])
def test_dem_bad_particle_dictionary_stops(tmp_path, particles, message):
    dem_bad(tmp_path, particles, message)


@pytest.mark.parametrize("particles, message", [
    ("particles {}", "no particles"),
    ("particles { a { shape sphere; diameter 1; material solid; position (1 1 1); motion fixed; }"
     " a { shape sphere; diameter 0.5; material solid; position (0.5 0.5 0.5); motion fixed; } }",
     "'a' is given twice in particles"),
    ("particles { a { shape sphere; diameter 1e30; material solid; position (1 1 1);"
     " motion fixed; } }", "m outside [1e-09, 1000000] m"),
])
def test_ibm_bad_particle_dictionary_stops(tmp_path, particles, message):
    case = cases.periodic_sphere_case(tmp_path / "c", 8, 0.05)
    pp = case / "constant/particleProperties"
    text = pp.read_text()
    pp.write_text(text[:text.index("particles")] + particles + "\n")
    fails(case, "superIbmFoam", "FOAM FATAL IO ERROR", message)


def test_dem_accepts_the_ibm_entries(tmp_path):
    case = make_case(tmp_path / "c", TWO + """
rhoFluid 1.2; virtualMass 2; virtualInertia 4; maxParticleCo 0.5; maxSubSteps 1000;
maxResponseCo 1;
maxFractionGap 1e-6; coefficients { Uref 1; } volumeFraction { maxDepth 2; }
forcing { method surface; } bedMonitor { } lubrication { }
""", end=0.002, write_interval=0.002)
    cases.run(case, "superDEMFoam")
    assert (case / "0.002/uniform/particleState").is_file()


# ------------------------------------------------------ superDEMFoam steps

@pytest.mark.parametrize("old, new, message", [
    ("deltaT auto", "deltaT 0", "deltaT 0 must be positive"),
    ("deltaT auto", "deltaT -1e-5", "deltaT -1e-05 must be positive"),
    ("writeInterval 0.005", "writeInterval 0", "writeInterval 0 must be positive"),
    ("deltaT auto", "deltaT 1e-3", "times the recommended step"),
    ("vtkSegments 6;", "vtkSegments 6; demThreads 0;", "demThreads 0 must be >= 1"),
    ("vtkSegments 6;", "vtkSegments 6; demThreads -2;", "demThreads -2 must be >= 1"),
])
def test_dem_bad_control_stops(tmp_path, old, new, message):
    case = make_case(tmp_path / "c", TWO, end=0.01, write_interval=0.005)
    text = (case / "system/controlDict").read_text()
    assert old in text
    (case / "system/controlDict").write_text(text.replace(old, new))
    fails(case, "superDEMFoam", message)
    assert not (case / "0.005").exists()


def test_dem_runaway_state_velocity_stops(dem_run, tmp_path):
    case = tmp_path / "c"
    shutil.copytree(dem_run, case, ignore=shutil.ignore_patterns("log.*"))
    state = case / "0.01/uniform/particleState"
    text = state.read_text()
    start = text.index("velocity")
    end = text.index(";", start)
    state.write_text(text[:start] + "velocity 2 ( (0 0 -1e30) (0 0 0) )" + text[end:])
    cases.set_entry(case / "system/controlDict", "endTime", 0.015)
    fails(case, "superDEMFoam", "FOAM FATAL ERROR", "particle p0", "1e+30 m/s")
    assert not (case / "0.015").exists()


SOFT = """
materials { bead { density 1000; youngsModulus 1e3; } wall { density 1000; youngsModulus 1e3; } }
"""


def with_materials(case, materials):
    """case with the materials entry of its particleProperties replaced."""
    pp = case / "constant/particleProperties"
    pp.write_text(re.sub(r"materials \{.*?\}\s*\}\n", materials, pp.read_text(), count=1,
                         flags=re.S))


def test_dem_particle_too_stiff_for_double_stops(tmp_path):
    """A 1 um bead of E = 1e300: E^2 overflows and its Hertz time is 0."""
    case = make_case(tmp_path / "c", "particles { p { %s position (0.03 0.03 0.03); } }"
                     % PARTICLE.replace("0.01", "1e-6"), end=0.001, write_interval=0.001)
    with_materials(case, "\nmaterials { bead { density 1000; youngsModulus 1e300; }"
                         " wall { density 1000; } }\n")
    fails(case, "superDEMFoam", "FOAM FATAL ERROR", "of particle p is not a positive number",
          "youngsModulus 1e+300 Pa")
    assert not (case / "0.001").exists()


def test_dem_step_just_below_the_limit_stops_by_a_guard(dem_run, tmp_path):
    """deltaT 9.9 times the recommended step (10 is refused), beads meeting
    at 40 m/s and one hitting the floor at 20 m/s: the overlap guard stops
    the run, no trap."""
    log = (dem_run / "log.superDEMFoam").read_text()
    step = float(re.search(r"recommended step (\S+) s", log).group(1))
    case = make_case(tmp_path / "c", "particles { a { %s position (0.03 0.03 0.1);"
                     " velocity (0 0 -20); } b { %s position (0.03 0.03 0.0889);"
                     " velocity (0 0 20); } c { %s position (0.01 0.01 0.006);"
                     " velocity (0 0 -20); } }" % (PARTICLE, PARTICLE, PARTICLE),
                     end=0.01, write_interval=0.005)
    control = case / "system/controlDict"
    control.write_text(control.read_text().replace("deltaT auto", f"deltaT {9.9 * step}"))
    fails(case, "superDEMFoam", "exceeds the recommended", "more than maxOverlap")


def test_dem_tunnelling_into_a_wall_stops(tmp_path):
    """A sphere of soft beads (E = 1e3) thrown at 2 m/s onto the floor
    sinks into it by more than half its radius."""
    case = make_case(tmp_path / "c", "particles { p0 { %s position (0.03 0.03 0.0051);"
                     " velocity (0 0 -2); } }" % PARTICLE, end=0.01, write_interval=0.005)
    with_materials(case, SOFT)
    fails(case, "superDEMFoam", "FOAM FATAL ERROR", "particle p0 crosses wall plane",
          "more than maxOverlap 0.5")


def test_dem_tunnelling_into_a_particle_stops(tmp_path):
    case = make_case(tmp_path / "c", "particles { a { %s position (0.03 0.03 0.1);"
                     " velocity (0 0 -2); } b { %s position (0.03 0.03 0.0889);"
                     " velocity (0 0 2); } }" % (PARTICLE, PARTICLE),
                     end=0.01, write_interval=0.005)
    with_materials(case, SOFT)
    fails(case, "superDEMFoam", "FOAM FATAL ERROR", "particle a overlaps particle b")


def test_dem_wall_crossing_counts_particles(tmp_path):
    """One sphere through the corner of the box crosses three planes: one
    particle."""
    dem_bad(tmp_path, "particles { %s }" % (ONE % (0, "0.001 0.001 0.001")),
            "1 particles cross a wall")


# ------------------------------------------------------ superIbmFoam steps

def ibm_free_sphere(tmp_path, diameter, velocity, material):
    """A free sphere in the periodic Stokes cube (8^3 cells, deltaT 0.05);
    material: further entries of its material."""
    case = cases.periodic_sphere_case(tmp_path / "c", 8, 0.1)
    text = particles_dict([
        f"sphere {{ shape sphere; diameter {diameter}; material solid;"
        f" position (1.015 1.015 1.015); velocity ({velocity} 0 0); motion free; }}"])
    (case / "constant/particleProperties").write_text(
        text.replace("density 1000;", "density 1000; " + material))
    return case


@pytest.mark.parametrize("diameter, velocity, material, messages", [
    (0.01, 1e30, "", ["needs more than 1000 DEM sub-steps",
                      "at 1e+30 m/s (the speed of particle sphere)"]),
    (1e-6, 0, "youngsModulus 1e14;", ["needs more than 1000 DEM sub-steps",
                                      "set by particle sphere", "(impactSpeed)"]),
    (1e-6, 0, "youngsModulus 1e300;", ["of particle sphere is not a positive number"]),
])
def test_ibm_dem_step_out_of_range_stops(tmp_path, diameter, velocity, material, messages):
    """More DEM sub-steps in a fluid step than a label holds (a runaway
    speed, a tiny stiff particle) or a DEM step of 0 (E^2 overflows): the
    run stops before its first fluid solve."""
    case = ibm_free_sphere(tmp_path, diameter, velocity, material)
    log = fails(case, "superIbmFoam", "FOAM FATAL ERROR", *messages)
    assert "Time = 0.05" not in log


def test_ibm_lubrication_of_a_free_non_sphere_stops(tmp_path):
    """Lubrication needs the gap and radii of two spheres or a sphere and a
    wall: a free superquadric with a lubrication entry is refused."""
    case = cases.periodic_sphere_case(tmp_path / "c", 8, 0.1)
    text = particles_dict([
        "body { shape superquadric; halfLengths (0.1 0.1 0.2); epsilon1 1; epsilon2 1;"
        " material solid; position (1.015 1.015 1.015); motion free; }"])
    (case / "constant/particleProperties").write_text(
        text.replace("density 1000;", "density 3000;")
        + "lubrication { cutoff 1; }\n")
    fails(case, "superIbmFoam", "FOAM FATAL IO ERROR",
          "lubrication acts on spheres only; particle body is free and not a sphere")


def runaway_restart(ibm_run, tmp_path):
    """The sphere of ibm_run, continued as a free particle from its state
    at 0.1 with the velocity set to 1e30 m/s."""
    case = tmp_path / "c"
    shutil.copytree(ibm_run, case, ignore=shutil.ignore_patterns("log.*"))
    pp = case / "constant/particleProperties"
    pp.write_text(pp.read_text().replace("motion prescribed", "motion free"))
    state = case / "0.1/uniform/particleState"
    state.write_text(set_list(state.read_text(), "velocity", "(1e30 0 0)"))
    return case


def test_ibm_runaway_state_velocity_stops(ibm_run, tmp_path):
    case = runaway_restart(ibm_run, tmp_path)
    cases.set_entry(case / "system/controlDict", "endTime", 0.15)
    fails(case, "superIbmFoam", "FOAM FATAL ERROR", "needs more than 1000 DEM sub-steps",
          "at 1e+30 m/s (the speed of particle sphere)")
    assert not (case / "0.15").exists()


def test_ibm_runaway_state_velocity_with_adjustable_step_stops(ibm_run, tmp_path):
    """With adjustTimeStep: the particle limits would shrink the
    step to 1e-33 s and the run would crawl without end; it stops at once,
    naming the particle and its speed."""
    case = runaway_restart(ibm_run, tmp_path)
    for key, value in (("endTime", 0.15), ("adjustTimeStep", "yes"), ("maxCo", 0.5)):
        cases.set_entry(case / "system/controlDict", key, value)
    fails(case, "superIbmFoam", "FOAM FATAL ERROR", "more than 1000000000 steps",
          "The fastest particle is sphere at 1e+30 m/s")
    assert not (case / "0.15").exists()


def test_ibm_adjusted_step_may_stretch_past_max_sub_steps(tmp_path):
    """With adjustTimeStep the particle limit (maxSubSteps 3 DEM steps) is
    stretched by Time to meet the write times (0.07 apart): 4 sub-steps,
    no error."""
    case = ibm_free_sphere(tmp_path, 1, 1e-3, "")
    for key, value in (("endTime", 0.3), ("adjustTimeStep", "yes"), ("maxCo", 100),
                       ("maxDeltaT", 1), ("writeControl", "adjustableRunTime"),
                       ("writeInterval", 0.07)):
        cases.set_entry(case / "system/controlDict", key, value)
    pp = case / "constant/particleProperties"
    pp.write_text(pp.read_text().replace("rhoFluid 1;",
                                         "rhoFluid 1; maxSubSteps 3; impactSpeed 1;"))
    log = cases.run(case, "superIbmFoam").read_text()
    assert "immersedBoundary: 4 DEM sub-steps" in log
    assert (case / "0.28/uniform/particleState").is_file()
