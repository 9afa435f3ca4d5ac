"""The immersed boundary's parts on their own (Test-ibmForcing): the covered
cells of particles that share cells (particleCoverage) and the run-time
selected forcing's rates and loads (ibmForcing), without the solver."""

import math
import re

import pytest

from superibm import cases

CUBE = cases.PERIODIC_CUBE
MID = CUBE / 2
GAP = 1e-6  # the forcing's maxFractionGap (Test-ibmForcing)

# Spheres a and b (d 1) 0.8 apart overlap in a lens; the small sphere c
# (d 0.4) shares no cell with them. a moves at 0.1 m/s along x.
SPACING, SMALL = 0.8, 0.4
PARTICLES = f"""
    a {{ shape sphere; diameter 1; material solid; motion free;
        position ({MID - SPACING / 2} {MID} {MID}); velocity (0.1 0 0); }}
    b {{ shape sphere; diameter 1; material solid; motion free;
        position ({MID + SPACING / 2} {MID} {MID}); }}
    c {{ shape sphere; diameter {SMALL}; material solid; motion free;
        position ({MID} {MID + 0.7} {MID + 0.7}); }}
"""


def lens_volume(r, s):
    """Volume common to two spheres of radius r whose centres are s apart."""
    return math.pi * (4 * r + s) * (2 * r - s) ** 2 / 12


def sphere_volume(d):
    return math.pi * d**3 / 6


def parts_run(tmp_path, forcing, parallel=0):
    """Test-ibmForcing's "key [index] value..." lines as {key: [values]}
    (on `parallel` ranks if given) and the fluid's nu."""
    case = cases.periodic_sphere_case(tmp_path / "case", 16, 0.1)
    (case / "constant/particleProperties").write_text(f"""FoamFile {{ version 2.0; format ascii; class dictionary; object particleProperties; }}
rhoFluid 1;
maxInitialOverlap 0.45;
forcing {{ {forcing} }}
materials {{ solid {{ density 1000; }} }}
particles
{{
{PARTICLES}
}}
""")
    if parallel:
        cases.run(case, "decomposePar", "-force")
    log = cases.run(case, "Test-ibmForcing", parallel=parallel).read_text()
    out = {}
    for line in log.splitlines():
        m = re.match(r"^(coveredVolume|rateCentre|cellSize|forceCells|stillForce) (\d+) (.*)$", line)
        if m:
            out.setdefault(m[1], {})[int(m[2])] = [float(v) for v in m[3].split()]
            continue
        m = re.match(r"^(coveredTotal|maxVolumeFraction|maxShareSum|sharedCells|restForce|restTorque|balance|keptSearchMismatch) (\S+)$", line)
        if m:
            out[m[1]] = float(m[2])
    nu = float(re.search(r"\bnu\s+(?:\[[^]]*\]\s*)?([0-9.eE+-]+);",
                         (case / "constant/transportProperties").read_text())[1])
    return out, nu


@pytest.fixture(scope="module")
def fraction(tmp_path_factory):
    return parts_run(tmp_path_factory.mktemp("fraction"), "method fraction;")


@pytest.fixture(scope="module")
def surface(tmp_path_factory):
    return parts_run(tmp_path_factory.mktemp("surface"), "method surface;")


def test_overlapping_spheres_cover_their_union_once(fraction):
    out, _ = fraction
    assert out["sharedCells"] > 0
    assert out["maxVolumeFraction"] <= 1 + 1e-12
    assert out["maxShareSum"] <= 1 + 1e-12
    lens = lens_volume(0.5, SPACING)
    union = 2 * sphere_volume(1) - lens + sphere_volume(SMALL)
    # the lens is 2.8 % of the union: counted twice it would fail by that
    assert out["coveredTotal"] == pytest.approx(union, rel=5e-3)
    # a and b split their lens evenly; c keeps its own volume
    for i in (0, 1):
        assert out["coveredVolume"][i][0] == pytest.approx(sphere_volume(1) - lens / 2, rel=5e-3)
    assert out["coveredVolume"][2][0] == pytest.approx(sphere_volume(SMALL), rel=1e-2)


@pytest.mark.parametrize("name", ["fraction", "surface"])
def test_inside_rate_is_the_fully_covered_viscous_rate(name, request):
    out, nu = request.getfixturevalue(name)
    for i in range(3):
        h = out["cellSize"][i][0]
        assert out["rateCentre"][i][0] == pytest.approx(28 * nu / h**2 / GAP, rel=1e-9)


def test_surface_forcing_forces_the_cells_outside_too(fraction, surface):
    for i in range(3):
        assert surface[0]["forceCells"][i][0] > fraction[0]["forceCells"][i][0]


@pytest.mark.parametrize("name", ["fraction", "surface"])
def test_loads_balance_the_forcing_and_vanish_when_the_fluid_follows(name, request):
    out, _ = request.getfixturevalue(name)
    fa, fb, fc = (out["stillForce"][i] for i in range(3))
    # still fluid, a moving along x: a is held back; b, at rest, is dragged
    # only through the cells it shares with a; c feels nothing
    assert fa[0] < 0 and abs(fa[1]) < 1e-6 * abs(fa[0]) and abs(fa[2]) < 1e-6 * abs(fa[0])
    assert fb[0] < 0 and abs(fb[0]) < 0.5 * abs(fa[0])
    assert fc == [0.0, 0.0, 0.0]
    assert out["balance"] < 1e-12
    # fluid moving with all particles: no load to round-off
    assert out["restForce"] < 1e-12 * abs(fa[0])
    assert out["restTorque"] < 1e-12 * abs(fa[0])


@pytest.mark.parametrize("name", ["fraction", "surface"])
def test_two_ranks_give_the_serial_coverage_and_loads(name, request, tmp_path):
    """The spheres straddle the processor boundary: the covered volumes,
    shared cells, forcing cells and loads are the serial ones (the sums
    over the ranks may round differently)."""
    serial, _ = request.getfixturevalue(name)
    par, _ = parts_run(tmp_path, f"method {name};", parallel=2)
    for key in ("sharedCells", "coveredTotal"):
        assert par[key] == pytest.approx(serial[key], rel=1e-12)
    for key in ("coveredVolume", "forceCells", "rateCentre"):
        for i in range(3):
            assert par[key][i][0] == pytest.approx(serial[key][i][0], rel=1e-12)
    for i in range(3):
        assert par["stillForce"][i] == pytest.approx(serial["stillForce"][i], rel=1e-9, abs=1e-9)
    assert par["balance"] < 1e-12


@pytest.mark.parametrize("name", ["fraction", "surface"])
def test_kept_search_maps_as_a_fresh_one(name, request):
    """A particle mapped along a path of quarter-cell steps with the cells
    kept near it (searched again once it moves out of them, three cells
    along the path) covers exactly the cells, with exactly the fractions,
    of a fresh map at its last pose."""
    out, _ = request.getfixturevalue(name)
    assert out["keptSearchMismatch"] == 0
