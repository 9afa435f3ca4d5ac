"""A free sphere settling onto the floor of a closed box ends its run by
the particlesAtRest condition of runTimeControl (tutorials/settlingSphere
on a coarse mesh), a bad condition stops superIbmFoam with a FOAM FATAL IO
ERROR naming it, and the references of the tutorial's summary."""

import math
import re

import pytest

from superibm import cases, settling
from superibm import references as ref
from superibm.particles import particle_series
from test_bad_input import fails

D = 0.01        # the tutorial's sphere diameter [m]
SPEED = 1e-3    # its particlesAtRest speed [m/s]
WINDOW = 0.05   # and window [s]
END = 1.0       # endTime: only a cap


def coarse_case(dest):
    """The tutorial at D/dx 4 in an 8 d box, released 5 d above the floor
    (11k cells); blockMesh done."""
    case = settling.configure(cases.copy_case("settlingSphere", dest), resolution=4,
                              width=8 * D, height=8 * D, release=5 * D, growth=1.3)
    cases.set_entry(case / "system/controlDict", "endTime", END)
    cases.run(case, "blockMesh")
    return case


def test_stop_at_rest_ends_the_run_on_the_floor(tmp_path):
    case = coarse_case(tmp_path / "coarse")
    log = cases.run(case, "superIbmFoam").read_text()
    assert "particlesAtRest: every free particle slower than" in log
    s = particle_series(case, "sphere")
    t_end = s["Time"][-1]
    # it fell (4.5 d, landing at 0.22 s) and stopped well before the cap
    assert -s["Uz"].min() > 0.2
    assert t_end < 0.8 * END
    # the end time was written, with the particle state
    written = [p for p in case.iterdir() if p.name not in ("0",) and cases._is_number(p.name)]
    assert max(float(p.name) for p in written) == pytest.approx(t_end, rel=1e-5)
    assert (case / max(written, key=lambda p: float(p.name)) / "uniform/particleState").is_file()
    # resting on the floor: the Hertz overlap under its own weight is 6e-4 d
    end = settling.rest(s, D)
    assert abs(end["gap"]) < 0.01
    assert end["speed"] < SPEED
    # it ended at the first step a whole window after the last step at or
    # above the speed (a step is 2 ms here)
    moving = s["Time"][settling.speeds(s, D / 2) >= SPEED]
    assert t_end - moving.max() >= WINDOW * (1 - 1e-6)
    assert t_end - moving.max() <= WINDOW + 2 * (s["Time"][-1] - s["Time"][-2])


@pytest.mark.parametrize("entry, message", [
    ("speed 1e-3; windw 0.05;", "Unknown entry 'windw'"),
    ("speed -1; window 0.05;", "particlesAtRest: speed -1 must be positive"),
    ("speed 1e-3; window 0;", "particlesAtRest: window 0 must be positive"),
    ("speed 1e-3;", "'window'"),
])
def test_bad_rest_condition_stops(tmp_path, entry, message):
    case = coarse_case(tmp_path / "bad")
    ctrl = case / "system/controlDict"
    text = ctrl.read_text()
    start = text.index("type            particlesAtRest;")
    ctrl.write_text(text[:start] + "type particlesAtRest; " + entry
                    + text[text.index("}", start):])
    fails(case, "superIbmFoam", "FOAM FATAL IO ERROR", message)
    assert not [p for p in case.iterdir() if cases._is_number(p.name) and float(p.name) > 0]


@pytest.mark.parametrize("entry, message", [
    ("stopAtRest { speed 1e-3; window 0.05; }", "stopAtRest: the stop is a condition"),
    ("steadyState { tolerance 1e-3; window 5; }", "steadyState: the stop is a condition"),
    ("particleSeries (sphere);", "particleSeries: the series are the function object particleLoads"),
    ("vtkSegments 8;", "vtkSegments: the VTK frames are the function object particleShapes"),
    ("bedMonitor { writeInterval 2; }", "bedMonitor: writeInterval: the bed series are the"
     " function object bedSeries"),
])
def test_a_stop_in_particle_properties_names_its_new_place(tmp_path, entry, message):
    case = coarse_case(tmp_path / "moved")
    props = case / "constant/particleProperties"
    props.write_text(props.read_text().replace("\nmaterials", f"\n{entry}\n\nmaterials", 1))
    fails(case, "superIbmFoam", "FOAM FATAL IO ERROR", message)


@pytest.mark.parametrize("function, entry, message", [
    ("shapes", "segments 2;", "shapes: segments 2 must be >= 4"),
    ("shapes", "segmentz 8;", "Unknown entry 'segmentz'"),
    ("particles", "particles (ball);", "particles: no particle named ball"),
    ("bed", "writeInterwal 2;", "Unknown entry 'writeInterwal'"),
])
def test_bad_output_function_object_stops(tmp_path, function, entry, message):
    case = coarse_case(tmp_path / "fo")
    ctrl = case / "system/controlDict"
    text = ctrl.read_text()
    start = text.index("{", text.index(f"\n    {function}\n"))
    key = entry.split()[0]
    text = re.sub(rf"\n[ \t]*{key}[ \t]+[^;\n]*;", "", text)     # the tutorial's own value
    ctrl.write_text(text[:start + 1] + " " + entry + text[start + 1:])
    fails(case, "superIbmFoam", "FOAM FATAL IO ERROR", message)


def test_steady_drag_refuses_free_particles(tmp_path):
    case = coarse_case(tmp_path / "free")
    ctrl = case / "system/controlDict"
    text = ctrl.read_text()
    start = text.index("type            particlesAtRest;")
    ctrl.write_text(text[:start] + "type steadyDrag; tolerance 1e-3; window 5;"
                    + text[text.index("}", start):])
    fails(case, "superIbmFoam", "FOAM FATAL IO ERROR",
          "is for fixed or prescribed particles only")


def test_references_of_the_summary():
    """The drag balance and the wall factor the summary compares with."""
    d, rho_p, rho_f, nu, g = D, 2500.0, 1000.0, 1e-4, 9.81
    u = ref.terminal_velocity(d, rho_p, rho_f, nu, g)
    weight = (rho_p - rho_f) * math.pi * d**3 / 6 * g
    drag = ref.clift_grace_weber(u * d / nu) * rho_f * u * u * math.pi * d * d / 8
    assert drag == pytest.approx(weight, rel=1e-9)
    assert u == pytest.approx(0.3059, rel=1e-3)      # the tutorial's Uref
    # Di Felice's factor: Haberman-Sayre in Stokes flow (within 0.5 % for
    # d/D <= 0.1), weaker walls at higher Re, none without walls
    for lam in (0.02, 0.05, 0.1):
        assert ref.di_felice_wall_factor(lam, 1e-6) == pytest.approx(
            ref.haberman_sayre(lam), rel=5e-3)
        assert ref.di_felice_wall_factor(lam, 30) > ref.di_felice_wall_factor(lam, 1)
    assert ref.di_felice_wall_factor(0.0, 30) == 1.0
