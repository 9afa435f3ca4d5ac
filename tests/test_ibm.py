"""superIbmFoam's immersed boundary: covered volume, Stokes drag against
Zick & Homsy, serial vs 2 ranks, exact restart."""

import math
import re
import shutil
from pathlib import Path

import numpy as np
import pytest

from superibm import cases
from superibm.foamio import read_internal_field
from superibm.particles import particle_series
from superibm.references import zick_homsy

CUBE = cases.PERIODIC_CUBE


def stokes_case(tmp_path, n, end_time=3.0, dt=0.05, name="case"):
    return cases.periodic_sphere_case(tmp_path / name, n, end_time, dt)


def particles_dict(entries):
    body = "\n".join(entries)
    return f"""FoamFile {{ version 2.0; format ascii; class dictionary; object particleProperties; }}
rhoFluid 1;
materials {{ solid {{ density 1000; }} }}
particles
{{
{body}
}}
"""


def covered_volume(case, time):
    """sum eps V from the written ibmVolumeFraction and cell volumes."""
    cases.run(case, "postProcess", "-func", "writeCellVolumes", "-time", time)
    eps = read_internal_field(case / time / "ibmVolumeFraction")
    vol = read_internal_field(case / time / "V")
    return float((eps * vol).sum())


# Shapes of equal volume-equivalent diameter ~1 (D/dx ~ 8 on n = 16)
SHAPES = {
    "sphere": ("shape sphere; diameter 1;", math.pi / 6),
    "ellipsoid": ("shape superquadric; halfLengths (0.4 0.45 0.694); "
                  "epsilon1 1; epsilon2 1;",
                  4 / 3 * math.pi * 0.4 * 0.45 * 0.694),
    "cylinder": ("shape superquadric; halfLengths (0.437 0.437 0.4365); "
                 "epsilon1 1e-4; epsilon2 1;",
                 None),  # closed form below
}


def superquadric_volume(a, b, c, e1, e2):
    """V = 2abc e1 e2 B(e1/2 + 1, e1) B(e2/2, e2/2) (oracles.md section 4)"""
    beta = lambda x, y: math.exp(math.lgamma(x) + math.lgamma(y) - math.lgamma(x + y))
    return 2 * a * b * c * e1 * e2 * beta(e1 / 2 + 1, e1) * beta(e2 / 2, e2 / 2)


@pytest.mark.parametrize("refined", [False, True], ids=["hex", "refinedPolyhedra"])
@pytest.mark.parametrize("shape", list(SHAPES))
def test_covered_volume(tmp_path, shape, refined):
    case = stokes_case(tmp_path, 16, end_time=0.05)
    if refined:
        # refine a box through the particle: split hexes next to unsplit
        # ones are polyhedra (hanging nodes)
        (case / "system/topoSetDict").write_text(
            "FoamFile { version 2.0; format ascii; class dictionary; object topoSetDict; }\n"
            "actions ( { name box; type cellSet; action new; source boxToCell;"
            " box (0.3 0.3 0.3) (1.2 1.9 1.5); } );\n")
        cases.run(case, "topoSet")
        cases.run(case, "refineMesh", "-overwrite")
        log = cases.run(case, "checkMesh")
        assert "polyhedra" in log.read_text()
    text, exact = SHAPES[shape]
    (case / "constant/particleProperties").write_text(particles_dict([
        f"p {{ {text} material solid; position (1.015 1.03 0.99); "
        "orientation { axis (1 2 3); angle 37; } motion fixed; }"]))
    cases.run(case, "superIbmFoam")
    if exact is None:
        exact = superquadric_volume(0.437, 0.437, 0.4365, 1e-4, 1)
        # a cylinder of radius a and length 2c as eps1 -> 0
        assert exact == pytest.approx(math.pi * 0.437**2 * 2 * 0.4365, rel=1e-3)
    vol = covered_volume(case, "0.05")
    assert vol == pytest.approx(exact, rel=5e-3), f"{shape}: {vol} vs {exact}"


def stokes_drag_factor(case):
    s = particle_series(case, "sphere")
    force = s["Fx"][-1]
    # steady: the last two steps agree
    assert abs(s["Fx"][-1] - s["Fx"][-2]) <= 1e-6 * abs(force)
    return force / (6 * math.pi * 1.0 * 0.5 * 1e-3)


def with_subdict(case, key, entries):
    """Add `key { entries }` to the case's particleProperties."""
    pp = case / "constant/particleProperties"
    pp.write_text(pp.read_text().replace("particles\n", f"{key} {{ {entries} }}\n\nparticles\n", 1))


def with_forcing(case, entries):
    """Add `forcing { entries }` to the case's particleProperties."""
    with_subdict(case, "forcing", entries)


def stokes_runs(tmp_path_factory, tag, forcing=""):
    """{n: (case, K)} of the Stokes array on n = 16 and 32 (D/dx 8, 16)
    with the given forcing entries (none: the default fraction forcing)."""
    out = {}
    for n in (16, 32):
        case = stokes_case(tmp_path_factory.mktemp(f"{tag}{n}"), n, end_time=2.0)
        if forcing:
            with_forcing(case, forcing)
        cases.run(case, "superIbmFoam")
        out[n] = (case, stokes_drag_factor(case))
    return out


def zick_homsy_errors(results, label):
    """Relative error of K against Zick & Homsy for each n of results."""
    k_ref = zick_homsy(math.pi / 6 / CUBE**3)
    err = {n: results[n][1] / k_ref - 1 for n in results}
    print(f"{label}, Stokes array K error:", {n / CUBE: e for n, e in err.items()})
    return err


SURFACE = "method surface;"
SHARP = "method surface; sharpFlux yes;"


@pytest.fixture(scope="module")
def stokes_results(tmp_path_factory):
    return stokes_runs(tmp_path_factory, "stokes")


@pytest.fixture(scope="module")
def surface_results(tmp_path_factory):
    out = stokes_runs(tmp_path_factory, "surface", SURFACE)
    for case, _ in out.values():
        assert "surface forcing" in (case / "log.superIbmFoam").read_text()
    return out


@pytest.fixture(scope="module")
def sharp_results(tmp_path_factory):
    return stokes_runs(tmp_path_factory, "sharp", SHARP)


def test_stokes_drag_converges_to_zick_homsy(stokes_results):
    err = zick_homsy_errors(stokes_results, "fraction forcing")
    # The viscous forcing rate (penaltyNumber 28) is calibrated on these
    # arrays; the drag must then hold within 2 % at D/dx = 8 and 16.
    assert abs(err[16]) < 0.02
    assert abs(err[32]) < 0.02


def test_surface_forcing_converges_to_zick_homsy_without_a_constant(surface_results):
    """forcing { method surface; } has no calibrated rate: the cells next to
    the inside ones make the viscous stencil exact for a linear wall
    profile.  Measured: -1.54 % at D/dx = 8, -0.05 % at 16."""
    err = zick_homsy_errors(surface_results, "surface forcing")
    assert abs(err[16]) < 0.02
    assert abs(err[32]) < 0.005
    assert abs(err[32]) < abs(err[16]) / 4      # second order or better


def test_sharp_flux_converges_to_zick_homsy(sharp_results):
    """The inside cells as a wall for the pressure equation keep the Stokes
    drag (measured -1.48 % at D/dx = 8, -0.16 % at 16)."""
    err = zick_homsy_errors(sharp_results, "sharp flux")
    assert abs(err[16]) < 0.02
    assert abs(err[32]) < 0.005


def _label_list(path):
    """The labels of an ASCII polyMesh owner/neighbour file."""
    text = path.read_text()
    text = text[text.index("}", text.index("FoamFile")) + 1:]
    text = re.sub(r"//.*", "", text)
    body = text[text.index("(") + 1: text.rindex(")")]
    return np.array(body.split(), dtype=int)


def _inside_face_flux(case, time, n):
    """max |phi| over the faces of cells whose centre lies inside the
    sphere, relative to Uref h^2."""
    cases.run(case, "postProcess", "-func", "writeCellCentres", "-time", time)
    centres = read_internal_field(case / time / "C")
    inside = np.linalg.norm(centres - 1.015, axis=1) < 0.5
    own = _label_list(case / "constant/polyMesh/owner")
    nei = _label_list(case / "constant/polyMesh/neighbour")
    phi = read_internal_field(case / time / "phi")
    faces = inside[own[:len(nei)]] | inside[nei]
    h = CUBE / n
    return inside.sum(), np.abs(phi[:len(nei)][faces]).max() / (1e-3 * h * h)


def test_sharp_flux_lets_no_flux_through_the_inside_cells(sharp_results, stokes_results):
    """With sharpFlux no flux crosses the boundary of the cells whose centre
    is inside (solver tolerance); the fraction method lets some through."""
    n_in, sharp = _inside_face_flux(sharp_results[16][0], "2", 16)
    _, fraction = _inside_face_flux(stokes_results[16][0], "2", 16)
    print("max face flux of inside cells / (Uref h^2): sharp", sharp, "fraction", fraction)
    assert n_in > 100
    assert sharp < 1e-6
    assert fraction > 100 * sharp


@pytest.mark.parametrize("entries, message", [
    ("method sharp;", "expected fraction or surface"),
    ("sharpFlux yes;", "sharpFlux needs method surface"),
    ("method surface; scale matrix;", "method surface needs scale viscous"),
    ("method wall;", "method 'wall' is now called surface"),
    ("scale time;", "expected viscous or matrix"),
    ("penaltyNumber -1;", "must be positive"),
    ("rate 3;", "Unknown entry 'rate'"),
])
def test_bad_forcing_entries_stop_with_clear_errors(tmp_path, entries, message):
    case = stokes_case(tmp_path, 8, end_time=0.05)
    with_forcing(case, entries)
    stops_with(case, message)


def stops_with(case, message):
    """superIbmFoam ends with a FOAM FATAL IO ERROR that says message."""
    with pytest.raises(RuntimeError) as err:
        cases.run(case, "superIbmFoam")
    assert "FOAM FATAL IO ERROR" in str(err.value)
    assert message in str(err.value)


@pytest.mark.parametrize("entries, message", [
    ("levelSet distance;", "distance"),
    ("maxDepth 7;", "maxDepth 7 outside [0, 6]"),
    ("remapTolerance 0.9;", "remapTolerance 0.9"),
    ("depth 1;", "Unknown entry 'depth'"),
])
def test_bad_volume_fraction_entries_stop_with_clear_errors(tmp_path, entries, message):
    case = stokes_case(tmp_path, 8, end_time=0.05)
    with_subdict(case, "volumeFraction", entries)
    stops_with(case, message)


@pytest.mark.parametrize("entry, message", [
    ("virtualMass 5;", "virtualMass 5 outside [0, 4]"),
    ("virtualInertia -1;", "virtualInertia -1 outside [0, 10]"),
    ("lubrication { cutoff 0; }", "cutoff 0 outside (0, 4] cells"),
    ("lubrication { cutoff 1; minimumGap 0.5; }", "minimumGap 0.5 outside (0, 0.1)"),
    ("lubrication { cutoff 1; gap 1e-3; }", "Unknown entry 'gap'"),
    ("lubrication { minimumGap 1e-3; }", "cutoff"),
])
def test_bad_coupling_entries_stop_with_clear_errors(tmp_path, entry, message):
    case = stokes_case(tmp_path, 8, end_time=0.05)
    pp = case / "constant/particleProperties"
    pp.write_text(pp.read_text() + entry + "\n")
    stops_with(case, message)


def test_harmonic_cell_tetrahedra_cover_the_refined_volume(tmp_path):
    """The harmonic level set on cell-sized tetrahedra (maxDepth 0) covers
    the sphere of the Stokes array at D/dx 8 within 0.3 % of the radial
    distance refined twice, and gives its drag within 1 %."""
    results = {}
    for name, entries in (("radial", "maxDepth 2; levelSet radial;"),
                          ("harmonic", "maxDepth 0; levelSet harmonic;")):
        case = stokes_case(tmp_path, 16, end_time=0.5, name=name)
        with_subdict(case, "volumeFraction", entries)
        log = cases.run(case, "superIbmFoam")
        covered = float(re.findall(r"covered volume ([0-9.eE+-]+)", Path(log).read_text())[0])
        fx = particle_series(case, "sphere")["Fx"][-1]
        results[name] = (covered, fx)
    print(results)
    (v_r, f_r), (v_h, f_h) = results["radial"], results["harmonic"]
    assert abs(v_h / v_r - 1) < 3e-3
    assert abs(f_h / f_r - 1) < 1e-2


def test_steady_drag_does_not_depend_on_time_step(tmp_path, stokes_results):
    """The forcing rate is viscous, not 1/dt: ten times the time step
    converges to the same Stokes drag."""
    _, k_small = stokes_results[16]
    case = stokes_case(tmp_path, 16, end_time=20.0, dt=0.5)
    cases.run(case, "superIbmFoam")
    assert stokes_drag_factor(case) == pytest.approx(k_small, rel=2e-3)


@pytest.mark.parametrize("results, forcing", [
    ("stokes_results", ""), ("surface_results", SURFACE), ("sharp_results", SHARP)],
    ids=["fraction", "surface", "surfaceSharp"])
def test_two_ranks_give_serial_forces(results, forcing, tmp_path, request):
    """The sphere straddles the processor boundary; with the surface forcing
    the inside neighbours across it count (their centres from the patch's
    delta) and, with sharpFlux, so do the walls of the inside cells."""
    _, k_serial = request.getfixturevalue(results)[16]
    case = stokes_case(tmp_path, 16, end_time=2.0)
    if forcing:
        with_forcing(case, forcing)
    cases.run(case, "decomposePar", "-force")
    cases.run(case, "superIbmFoam", parallel=2)
    assert stokes_drag_factor(case) == pytest.approx(k_serial, rel=1e-6)


@pytest.mark.parametrize("forcing", ["", SHARP], ids=["fraction", "surfaceSharp"])
def test_restart_continues_exactly(tmp_path, forcing):
    """A prescribed moving sphere (eps, and the wall cells, recomputed each
    step): stop at 0.25, restart, and compare with the uninterrupted run."""
    moving = particles_dict([
        "sphere { shape sphere; diameter 1; material solid; "
        "position (1.015 1.015 1.015); velocity (0 0 0.2); "
        "angularVelocity (0 0 0.5); motion prescribed; }"])
    runs = {}
    for name in ("continuous", "restarted"):
        case = stokes_case(tmp_path, 16, end_time=0.5, name=name)
        cases.set_entry(case / "system/controlDict", "writeInterval", 0.25)
        (case / "constant/particleProperties").write_text(moving)
        if forcing:
            with_forcing(case, forcing)
        if name == "restarted":
            cases.set_entry(case / "system/controlDict", "endTime", 0.25)
            cases.run(case, "superIbmFoam", log="log.first")
            cases.set_entry(case / "system/controlDict", "endTime", 0.5)
        cases.run(case, "superIbmFoam")
        runs[name] = case
    a = particle_series(runs["continuous"], "sphere")
    b = particle_series(runs["restarted"], "sphere")
    assert np.allclose(a["Time"], b["Time"])
    assert a["z"][-1] == pytest.approx(1.015 + 0.2 * 0.5, rel=1e-12)
    np.testing.assert_allclose(b["z"], a["z"], rtol=1e-12)
    np.testing.assert_allclose(b["Fx"], a["Fx"], rtol=1e-6)
    ua = read_internal_field(runs["continuous"] / "0.5" / "U")
    ub = read_internal_field(runs["restarted"] / "0.5" / "U")
    assert np.abs(ua - ub).max() <= 1e-8 * np.abs(ua).max()


@pytest.mark.parametrize("forcing", ["", SHARP], ids=["fraction", "surfaceSharp"])
def test_momentum_balance_from_written_fields(tmp_path, forcing):
    """The force the fluid receives (sum of rho f V over the written ibmForce
    field) is minus the force reported on the particle."""
    case = stokes_case(tmp_path, 16, end_time=0.5)
    if forcing:
        with_forcing(case, forcing)
    cases.set_entry(case / "system/controlDict", "writeInterval", 0.05)
    cases.run(case, "superIbmFoam")
    series = particle_series(case, "sphere")
    cases.run(case, "postProcess", "-func", "writeCellVolumes", "-time", "0.1:0.5")
    for time in ("0.1", "0.25", "0.5"):
        f = read_internal_field(case / time / "ibmForce")
        vol = read_internal_field(case / time / "V")
        fluid = (f * vol[:, None]).sum(axis=0)  # rhoFluid = 1
        k = int(np.argmin(abs(series["Time"] - float(time))))
        particle = np.array([series["Fx"][k], series["Fy"][k], series["Fz"][k]])
        assert np.abs(fluid + particle).max() <= 1e-8 * np.abs(particle).max()


@pytest.mark.parametrize("bad, message", [
    ("motion flying;", "motion 'flying'"),
    ("shape superquadric; halfLengths (0.5 0.5 0.5); epsilon1 0; epsilon2 1;",
     "epsilon1"),
    ("diameter -1;", "diameter -1"),
    ("colour red;", "Unknown entry 'colour'"),
    ("material steel;", "material 'steel'"),
])
def test_bad_particle_entries_stop_with_clear_errors(tmp_path, bad, message):
    case = stokes_case(tmp_path, 8, end_time=0.05)
    entries = {"shape": "shape sphere;", "diameter": "diameter 1;",
               "material": "material solid;", "motion": "motion fixed;"}
    key = bad.split()[0]
    entries[key] = bad
    text = " ".join(entries.values())
    (case / "constant/particleProperties").write_text(particles_dict(
        [f"p {{ {text} position (1 1 1); }}"]))
    with pytest.raises(RuntimeError) as err:
        cases.run(case, "superIbmFoam")
    assert "FOAM FATAL IO ERROR" in str(err.value)
    assert message in str(err.value)


def test_fixed_body_holds_still_fluid_without_spurious_flux(stokes_results):
    """Inside the fixed sphere the fluid is at rest, and the projection
    keeps every cell divergence-free (no flux created through the body)."""
    case, _ = stokes_results[16]
    time = "2"
    cases.run(case, "postProcess", "-func", "div(phi)", "-time", time)
    cases.run(case, "postProcess", "-func", "writeCellVolumes", "-time", time)
    eps = read_internal_field(case / time / "ibmVolumeFraction")
    u = read_internal_field(case / time / "U")
    div = read_internal_field(case / time / "div(phi)")
    vol = read_internal_field(case / time / "V")
    u_ref = 1e-3
    inside = eps > 0.999
    assert inside.sum() > 100
    # measured max |U| inside / Uref = 1.7e-8 (the forcing is 1e6 times
    # the viscous rate in fully covered cells)
    print("max |U| inside / Uref:", np.abs(u[inside]).max() / u_ref)
    assert np.abs(u[inside]).max() < 1e-6 * u_ref
    # net flux out of each cell relative to the flux through its face,
    # Uref * V^(2/3): solver tolerance everywhere, the body included
    # (measured 6e-10)
    rel = np.abs(div) * vol / (u_ref * vol ** (2 / 3))
    print("max cell continuity error:", rel.max(), "in the body:", rel[eps > 0].max())
    assert rel.max() < 1e-6
