"""superIbmFoam's steady path: iterationExtrapolation of the SIMPLE-C
iteration (a jump along the slowest decaying mode) and its input checks."""

import pytest

from superibm import cases
from superibm import singleparticle as sp
from superibm.particles import particle_series


def small_case(path, iterations, extrapolation):
    """Sphere at Re 0.1, D/dx 4 in a 5/10/5 d box (16k cells), Stokes start."""
    c = sp.Case(shape="sphere", re=0.1, resolution=4, upstream=5, downstream=10, side=5,
                convective_times=iterations / 10, steady_stop=False,
                extrapolation=extrapolation)
    c.write(path)
    cases.run(path, "blockMesh")
    c.initialise(path)
    return c


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    """(with extrapolation every 50 iterations: 200 iterations; without:
    600, where C_D has settled to 1e-7)"""
    root = tmp_path_factory.mktemp("steady_path")
    out = {}
    for name, its, ex in [("jump", 200, 50), ("plain", 600, 0)]:
        c = small_case(root / name, its, ex)
        cases.run(root / name, "superIbmFoam")
        out[name] = (root / name, particle_series(root / name, c.particle_name())["Cd"])
    return out


def test_extrapolation_reaches_the_converged_drag_sooner(runs):
    (_, jump), (_, plain) = runs["jump"], runs["plain"]
    assert len(jump) == 200 and len(plain) == 600
    converged = plain[-1]
    assert abs(plain[-1] - plain[-100]) < 1e-6 * converged
    # measured: 200 iterations with the jumps are 0.0035 from the converged
    # 272.825, without them 0.054 (15x further)
    assert abs(jump[-1] - converged) < 0.2 * abs(plain[199] - converged)
    assert abs(jump[-1] / converged - 1) < 5e-5
    log = (runs["jump"][0] / "log.superIbmFoam").read_text()
    assert log.count("iterationExtrapolation: one mode") + log.count("two modes") >= 1   # jumped
    assert "iterationExtrapolation" not in (runs["plain"][0] / "log.superIbmFoam").read_text()


@pytest.mark.parametrize("entry, message", [
    ("extrapolation { interval 1; }", "interval 1 must be >= 2"),
    ("extrapolation { interval 50; maxRatio 1; }", "maxRatio 1 outside (0, 1)"),
    ("extrapolation { interval 50; every 3; }", "unknown entry every"),
    ("extrapolation { maxRatio 0.9; }", "interval"),
])
def test_bad_extrapolation_entries_stop_with_clear_errors(tmp_path, entry, message):
    small_case(tmp_path, 2, 0)
    fv = tmp_path / "system/fvSolution"
    fv.write_text(fv.read_text().replace("nNonOrthogonalCorrectors 0;",
                                         "nNonOrthogonalCorrectors 0;\n    " + entry))
    with pytest.raises(RuntimeError) as err:
        cases.run(tmp_path, "superIbmFoam")
    assert "FOAM FATAL IO ERROR" in str(err.value) and message in str(err.value)


def test_extrapolation_refused_in_time_marching(tmp_path):
    c = sp.Case(shape="sphere", re=100, resolution=4, convective_times=0.1)
    c.write(tmp_path)
    cases.run(tmp_path, "blockMesh")
    fv = tmp_path / "system/fvSolution"
    fv.write_text(fv.read_text().replace("nNonOrthogonalCorrectors 0;",
                                         "nNonOrthogonalCorrectors 0;\n    "
                                         "extrapolation { interval 50; }"))
    with pytest.raises(RuntimeError) as err:
        cases.run(tmp_path, "superIbmFoam")
    assert "for a steady iteration (ddt steadyState)" in str(err.value)


def test_extrapolation_on_two_ranks_matches_serial(tmp_path, runs):
    """The jumps use global inner products, so 2 ranks jump where the serial
    run does: the same C_D after 200 iterations within solver tolerance."""
    c = small_case(tmp_path, 200, 50)
    cases.run(tmp_path, "decomposePar")
    log = cases.run(tmp_path, "superIbmFoam", parallel=2).read_text()
    assert log.count("iterationExtrapolation: one mode") + log.count("two modes") >= 1
    par = particle_series(tmp_path, c.particle_name())["Cd"]
    serial = runs["jump"][1]
    assert len(par) == len(serial) == 200
    assert abs(par[-1] / serial[-1] - 1) < 1e-6


def test_a_stopped_case_continued_200_iterations_stays_within_the_tolerance(tmp_path):
    """The steadyDrag stop does not fire while C_D still drifts: the small
    Re 0.1 case (SIMPLE-C with the extrapolation, the slowest path) stopped
    by it and continued for 200 more iterations changes its C_D by less than
    the stop's tolerance."""
    c = sp.Case(shape="sphere", re=0.1, resolution=4, upstream=5, downstream=10, side=5,
                convective_times=150)
    c.write(tmp_path)
    cases.run(tmp_path, "blockMesh")
    c.initialise(tmp_path)
    log = cases.run(tmp_path, "superIbmFoam")
    assert "steadyDrag: steady at" in log.read_text()
    first = particle_series(tmp_path, c.particle_name())
    t_stop, cd_stop = first["Time"][-1], first["Cd"][-1]
    assert t_stop < 0.9 * c.end_time()          # the stop ended it, not endTime
    cases.remove_functions(tmp_path, "stop")
    cases.set_entry(tmp_path / "system/controlDict", "startFrom", "latestTime")
    cases.set_entry(tmp_path / "system/controlDict", "endTime",
                    t_stop + 200 * sp.SIMPLE_STEP * c.t_conv)
    cases.run(tmp_path, "superIbmFoam", log="log.superIbmFoam.continued")
    cd = particle_series(tmp_path, c.particle_name())["Cd"]
    assert len(cd) >= len(first["Cd"]) + 200
    assert abs(cd[-1] / cd_stop - 1) < c.steady_tolerance
