"""superDEMFoam, the DEM-only driver: a small sphere pack settles inside its
box at a random-packing solid fraction, a restart continues bit for bit, and
bad particle descriptions stop with a FatalIOError naming the problem."""

import math
import shutil

import numpy as np
import pytest

from superibm import cases, packing

HEADER = "FoamFile { version 2.0; format ascii; class dictionary; object %s; }\n"

D = 0.01          # sphere diameter [m]
BOX = 0.06        # box side: 6 diameters
MATERIALS = """
gravity (0 0 -9.81);
materials { bead { density 1000; } wall { density 1000; } }
interactions
{
    default  { restitution 0.5; friction 0.4; rollingFriction 0; }
    beadWall { materials (bead wall); restitution 0.5; friction 0.3; }
}
walls { bed { type box; min (0 0 0); max (%g %g 0.3); material wall; } }
""" % (BOX, BOX)


def control(end, write_interval, settle=0.0):
    return HEADER % "controlDict" + f"""
application superDEMFoam;
startFrom latestTime; startTime 0; stopAt endTime; endTime {end};
deltaT auto; impactSpeed 2;
writeControl runTime; writeInterval {write_interval};
writeFormat ascii; writePrecision 8; timePrecision 8;
progressInterval 1000; vtkSegments 6;
settledKineticEnergy {settle}; settledAfter 0.2;
"""


def make_case(path, particles, end=0.5, write_interval=0.1, settle=0.0):
    (path / "system").mkdir(parents=True)
    (path / "constant").mkdir()
    (path / "system/controlDict").write_text(control(end, write_interval, settle))
    (path / "constant/particleProperties").write_text(
        HEADER % "particleProperties" + MATERIALS + particles)
    return path


SPHERE_POUR = """
insertion
{
    beads
    {
        method random; min (0 0 0); max (%g %g 0.3); number 150; seed 4;
        particle { shape sphere; diameter %g; material bead; motion free; }
    }
}
""" % (BOX, BOX, D)


@pytest.fixture(scope="module")
def sphere_pack(tmp_path_factory):
    case = make_case(tmp_path_factory.mktemp("pack"), SPHERE_POUR, end=1.5,
                     write_interval=0.1, settle=1e-5)
    log = cases.run(case, "superDEMFoam")
    return case, log.read_text()


def test_pack_settles_inside_the_box(sphere_pack):
    case, log = sphere_pack
    assert "superDEMFoam: settled at" in log
    state = packing.read_state(case, packing.latest_time(case))
    x = state["position"]
    assert len(x) == 150
    r = D / 2
    # Hertz overlaps at rest are ~1e-3 r (E = 1e7): nobody further than 1 % of
    # r into a wall, and everybody in the lower part of the box
    assert x[:, :2].min() >= r * 0.99 and x[:, :2].max() <= BOX - r * 0.99
    assert x[:, 2].min() >= r * 0.99
    assert x[:, 2].max() < 0.1
    assert np.linalg.norm(state["velocity"], axis=1).max() < 0.05


def test_a_state_places_the_insertion_in_a_lowered_box(sphere_pack, tmp_path):
    """The bed tutorials lower the box's lid onto the packed bed before the
    gas runs. A random insertion of the dictionary's 150 spheres no longer
    fits below it (solid fraction 0.44 of the box; random sequential
    addition jams near 0.38), but the restart state places every particle:
    the insertion only counts them, and the pack continues where it rested."""
    case, _ = sphere_pack
    last = packing.latest_time(case)
    runs = {}
    for name, lid in (("same", 0.3), ("lowered", 0.05)):
        runs[name] = tmp_path / name
        shutil.copytree(case, runs[name])
        props = runs[name] / "constant/particleProperties"
        props.write_text(props.read_text().replace(
            f"max ({BOX:g} {BOX:g} 0.3); material wall",
            f"max ({BOX:g} {BOX:g} {lid:g}); material wall"))
        (runs[name] / "system/controlDict").write_text(control(float(last) + 0.01, 0.01))
        log = cases.run(runs[name], "superDEMFoam").read_text()
        assert "inserted 150 particles 'beads' (placed by the state" in log
    # the lid is above the pack: the two continue identically
    a, b = (packing.read_state(runs[k], packing.latest_time(runs[k])) for k in runs)
    assert packing.latest_time(runs["lowered"]) != last
    for key in ("position", "velocity", "quaternion"):
        assert np.array_equal(a[key], b[key]), key
    # without a state the same box is refused, as before
    fresh = make_case(tmp_path / "fresh", SPHERE_POUR.replace("0.3); number", "0.05); number"))
    with pytest.raises(RuntimeError, match="particles fit into"):
        cases.run(fresh, "superDEMFoam")


def test_pack_solid_fraction_is_a_random_packing(sphere_pack):
    """Core solid fraction between random loose (0.55) and random close
    packing (0.64) of frictional spheres; the band is widened to
    [0.52, 0.66] because the 'core' of a 6-diameter box still feels the
    walls and holds only ~40 spheres (voxels of d/25)."""
    case, _ = sphere_pack
    state = packing.read_state(case, packing.latest_time(case))
    res = packing.bed_summary(state["position"], state["quaternion"],
                              ((D / 2,) * 3, 1.0, 1.0), (0, 0, 0), (BOX, BOX, 0.3),
                              h=D / 25, wall_gap=D)
    print("sphere pack:", {k: v for k, v in res.items() if not k.startswith("profile")})
    assert 0.52 <= res["phi_core"] <= 0.66
    # mass balance: the whole bed (walls included) is looser than the core
    bulk = 150 * math.pi / 6 * D**3 / (BOX * BOX * res["height_half"])
    assert 0.45 <= bulk <= res["phi_core"] + 0.02


MIXED = """
insertion
{
    beads
    {
        method lattice; min (0 0 0); max (%g %g 0.05); number 16; spacing 1.05;
        jitter 0.5; seed 2;
        particle { shape sphere; diameter %g; material bead; motion free; }
    }
    rods
    {
        method random; min (0 0 0.05); max (%g %g 0.1); number 16; seed 3;
        particle
        {
            shape superquadric; halfLengths (0.004 0.004 0.006); epsilon1 0.1;
            epsilon2 1; material bead; orientation random; motion free;
        }
    }
}
""" % (BOX, BOX, D, BOX, BOX)


def test_restart_continues_bit_for_bit(tmp_path):
    full = make_case(tmp_path / "full", MIXED, end=0.1, write_interval=0.05)
    cases.run(full, "superDEMFoam")
    half = make_case(tmp_path / "half", MIXED, end=0.05, write_interval=0.05)
    cases.run(half, "superDEMFoam", log="log.first")
    (half / "system/controlDict").write_text(control(0.1, 0.05))
    log = cases.run(half, "superDEMFoam", log="log.restart").read_text()
    assert "state of 32 particles and" in log
    a = packing.read_state(full, "0.1")
    b = packing.read_state(half, "0.1")
    # the pairs must have been in contact for the test to mean anything
    text = (full / "0.1/uniform/particleState").read_text()
    n_contacts = int(text.split("pairs")[1].split()[0])
    assert n_contacts >= 20
    for key in ("position", "velocity", "quaternion"):
        assert np.array_equal(a[key], b[key]), key
    assert a["position"][:, 2].max() < 0.1          # they did fall
    assert not np.array_equal(a["position"], packing.read_state(full, "0.05")["position"])


ONE = "p%d { shape sphere; diameter 0.01; material bead; position (%s); motion free; }"


@pytest.mark.parametrize("particles, message", [
    ("particles { %s %s }" % (ONE % (0, "0.03 0.03 0.03"), ONE % (1, "0.03 0.03 0.039")),
     "pairs of particles overlap"),
    ("particles { %s }" % (ONE % (0, "0.03 0.03 0.002")), "cross a wall"),
    ("particles { %s }" % (ONE % (0, "0.03 0.03 0.5")), "cross a wall"),
    ("particles { p { shape sphere; diameter 0.01; material bead; position (0.03 0.03 0.03);"
     " motion free; colour red; } }", "Unknown entry 'colour'"),
    ("particles { p { shape superquadric; halfLengths (0.01 0.01 0.01); epsilon1 2.5;"
     " epsilon2 1; material bead; position (0.03 0.03 0.03); motion free; } }", "eps"),
    ("insertion { b { method random; min (0 0 0); max (0.06 0.06 0.02); number 500;"
     " particle { shape sphere; diameter 0.01; material bead; motion free; } } }",
     "particles fit into"),
    ("insertion { b { method hexagonal; min (0 0 0); max (0.06 0.06 0.02); number 5;"
     " particle { shape sphere; diameter 0.01; material bead; motion free; } } }",
     "method 'hexagonal'"),
    ("insertion { b { method random; min (0 0 0); max (0.06 0.06 0.02); number 5; mass 1;"
     " particle { shape sphere; diameter 0.01; material bead; motion free; } } }",
     "either number or mass"),
    ("insertion { b { method random; min (0 0 0); max (0.06 0.06 0.02); number 5;"
     " particle { shape sphere; diameter 0.01; material bead; orientation upright;"
     " motion free; } } }", "orientation 'upright'"),
    ("walls { lid { type cone; point (0 0 0); normal (0 0 1); material wall; } }",
     "type 'cone'"),
    ("particles { p { shape sphere; diameter 0.01; material steel;"
     " position (0.03 0.03 0.03); motion free; } }", "material 'steel'"),
])
def test_bad_inputs_stop_with_fatal_io_error(tmp_path, particles, message):
    case = make_case(tmp_path / "bad", particles, end=0.001, write_interval=0.001)
    with pytest.raises(RuntimeError) as err:
        cases.run(case, "superDEMFoam")
    assert "FOAM FATAL IO ERROR" in str(err.value)
    assert message in str(err.value)


def test_unknown_deltaT_word_is_an_error(tmp_path):
    case = make_case(tmp_path / "dt", "particles { %s }" % (ONE % (0, "0.03 0.03 0.03")))
    (case / "system/controlDict").write_text(control(0.01, 0.01).replace(
        "deltaT auto", "deltaT automatic"))
    with pytest.raises(RuntimeError) as err:
        cases.run(case, "superDEMFoam")
    assert "deltaT 'automatic'" in str(err.value)
