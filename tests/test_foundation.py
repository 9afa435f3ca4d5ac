"""Foundation: superIbmFoam without particles is pimpleFoam; serial and
parallel agree; scotch decomposition works."""

import filecmp

import pytest

from superibm import cases
from superibm.foamio import max_relative_difference, read_internal_field

END_TIME = "0.1"


@pytest.fixture(scope="module")
def serial_cavity(tmp_path_factory):
    case = cases.copy_case("cavity3D", tmp_path_factory.mktemp("serial") / "cavity3D")
    cases.run(case, "blockMesh")
    cases.run(case, "superIbmFoam")
    return case


def fields(case, time=END_TIME):
    return {name: read_internal_field(case / time / name) for name in ("U", "p")}


def test_no_particles_reproduces_pimpleFoam(serial_cavity, tmp_path):
    ref = cases.copy_case("cavity3D", tmp_path / "cavity3D")
    cases.run(ref, "blockMesh")
    cases.run(ref, "/usr/bin/pimpleFoam")
    ours, theirs = fields(serial_cavity), fields(ref)
    for name in ("U", "p"):
        assert ours[name].shape == theirs[name].shape
        # The flow is not trivial: the lid drives a 3D vortex.
        assert abs(ours[name]).max() > 1e-3
        diff = max_relative_difference(ours[name], theirs[name])
        assert diff <= 1e-10, f"{name}: max relative difference {diff}"
        # Same algorithm, same binary libraries: expect identical bits.
        assert filecmp.cmp(serial_cavity / END_TIME / name, ref / END_TIME / name,
                           shallow=False), f"{name} files differ"


@pytest.mark.parametrize("method", ["scotch", "hierarchical"])
def test_two_ranks_match_serial(serial_cavity, tmp_path, method):
    case = cases.copy_case("cavity3D", tmp_path / "cavity3D")
    cases.run(case, "blockMesh")
    cases.set_entry(case / "system/decomposeParDict", "method", method)
    log = cases.run(case, "decomposePar", "-force")
    text = log.read_text()
    assert f"Selecting decompositionMethod {method}" in text
    assert "dummy" not in text
    cases.run(case, "superIbmFoam", parallel=2)
    cases.run(case, "reconstructPar", "-latestTime")
    ours, ref = fields(case), fields(serial_cavity)
    # A closed cavity's p is defined up to a constant, and pRefCell is a
    # processor-local index (the master's cell 0), so compare p about its mean
    for f in (ours, ref):
        f["p"] = f["p"] - f["p"].mean()
    for name in ("U", "p"):
        # Linear solvers converge to 1e-12 absolute; decomposition changes
        # the preconditioner, so agreement is to solver tolerance, not bits.
        diff = max_relative_difference(ours[name], ref[name])
        assert diff <= 1e-9, f"{name} ({method}): serial vs 2 ranks differ by {diff}"
