"""Fixed random arrays (python/superibm/arrays.py): the realisation, its
periodic images on the mesh, and the drag of a small array against the
laws of Beetstra et al. and Tenneti et al."""

import itertools
import math

import numpy as np
import pytest

from superibm import arrays
from superibm import cases
from superibm import references as ref
from superibm.foamio import read_internal_field


def brute_force_min_distance(x, length):
    """Smallest centre distance over all pairs and all 27 image shifts
    (independent of the minimum-image code under test)."""
    best = np.inf
    shifts = [np.array(s) * length for s in itertools.product((-1, 0, 1), repeat=3)]
    for i, j in itertools.combinations(range(len(x)), 2):
        for s in shifts:
            best = min(best, np.linalg.norm(x[i] - x[j] - s))
    return best


@pytest.mark.parametrize("phi, seed", [(0.1, 1), (0.2, 2), (0.3, 3), (0.4, 4)])
def test_realisation_keeps_the_gap_across_periodic_faces(phi, seed):
    c = arrays.ArrayCase(phi=phi, n=30, seed=seed)
    x, q = c.realisation()
    assert q is None and x.shape == (30, 3)
    assert np.all((x >= 0) & (x < c.length))
    assert brute_force_min_distance(x, c.length) >= 1 + c.gap - 1e-9
    # the solid fraction of the cube is the target by construction
    assert 30 * math.pi / 6 / c.length**3 == pytest.approx(phi, rel=1e-12)


def test_realisations_are_seeded():
    a, _ = arrays.ArrayCase(phi=0.2, n=20, seed=5).realisation()
    b, _ = arrays.ArrayCase(phi=0.2, n=20, seed=5).realisation()
    c, _ = arrays.ArrayCase(phi=0.2, n=20, seed=6).realisation()
    assert np.array_equal(a, b)
    assert not np.allclose(a, c)


def test_the_time_step_limit_is_written_and_checked(tmp_path):
    """maxCo (--max-co) reaches the case's controlDict; a non-positive one
    is refused before anything is written."""
    case = arrays.ArrayCase(phi=0.2, n=20, re=10, max_co=0.5)
    case.write(tmp_path / "c")
    text = (tmp_path / "c" / "system" / "controlDict").read_text()
    assert "maxCo           0.5;" in text
    with pytest.raises(ValueError, match="max_co"):
        arrays.ArrayCase(phi=0.2, n=20, max_co=0)


def test_image_copies_cover_every_face_crossing():
    """Every point of a particle's ball (radius plus the forcing margin),
    wrapped into the cube, lies in one of its copies; no copy lies wholly
    outside the cube."""
    c = arrays.ArrayCase(phi=0.3, n=30, seed=3)
    copies = c.copies()
    reach = 0.5 + arrays.MARGIN_CELLS * c.dx
    rng = np.random.default_rng(0)
    for i, xi in enumerate(c.realisation()[0]):
        mine = np.array([p for _, k, p, _ in copies if k == i])
        v = rng.normal(size=(4000, 3))
        v *= (reach * rng.uniform(size=(4000, 1)) ** (1 / 3)) / np.linalg.norm(v, axis=1)[:, None]
        wrapped = np.mod(xi + v, c.length)
        near = np.linalg.norm(wrapped[:, None, :] - mine[None, :, :], axis=-1).min(axis=1)
        assert near.max() < reach + 1e-9
        for p in mine:
            assert np.linalg.norm(p - np.clip(p, 0, c.length)) < reach
    assert len(copies) > 30                      # some particles are cut by the faces


def test_isotropic_orientations():
    from superibm.random_bodies import random_quaternions
    q = random_quaternions(20000, np.random.default_rng(0))
    assert np.linalg.norm(q, axis=1) == pytest.approx(1.0)
    # the body z axis of a uniform rotation is uniform on the sphere:
    # <z_i z_j> = delta_ij/3
    w, x, y, z = q.T
    axis = np.stack([2 * (x * z + w * y), 2 * (y * z - w * x), 1 - 2 * (x * x + y * y)])
    assert axis @ axis.T / len(w) == pytest.approx(np.eye(3) / 3, abs=0.01)


@pytest.fixture(scope="module")
def small_array(tmp_path_factory):
    """20 spheres, phi 0.2, Re 10, D/dx 6 (22^3 cells): run to steady."""
    c = arrays.ArrayCase(phi=0.2, re=10, n=20, resolution=6, seed=1)
    d = tmp_path_factory.mktemp("array")
    res = arrays.make_and_run(d, c, log=lambda *a: None)
    return d, c, res


def test_images_put_the_solid_fraction_on_the_mesh(small_array):
    d, c, res = small_array
    # the covered fractions of all copies, particles cut by the faces
    # included, add up to phi; no cell is covered twice
    t = sorted((p.name for p in d.iterdir() if p.name.replace(".", "").isdigit()),
               key=float)[-1]
    cases.set_entry(d / "system/controlDict", "writeFormat", "ascii")
    cases.run(d, "foamFormatConvert", "-time", t)
    eps = read_internal_field(d / t / "ibmVolumeFraction")
    assert eps.size == c.cells**3
    assert eps.mean() == pytest.approx(c.phi, rel=0.01)
    assert eps.max() <= 1 + 1e-9


def test_small_array_drag_against_the_laws(small_array):
    d, c, res = small_array
    assert res["steady"]
    # at steady state the loads carry the whole driving force rho g V
    assert abs(res["balance"]) < 1e-6
    bvk, tgs = ref.beetstra(c.phi, c.re), ref.tenneti(c.phi, c.re)
    print("small array: F =", res["F"], "BVK", bvk, "Tenneti", tgs,
          "std", res["F_std"], "wall", res["wall_time"])
    # Tolerance 12 %: the method error at D/dx 6 (a few per cent; 50 spheres
    # at phi 0.3, D/dx 8 read +5 %) plus the scatter of a 20-sphere
    # realisation, whose per-particle spread is ~15 %, i.e. ~4 % on the mean.
    # The frictional/total mix-up would be 25 % off, missing image copies
    # far more.
    assert res["F"] == pytest.approx(bvk, rel=0.12)
    assert res["F"] == pytest.approx(tgs, rel=0.12)
    assert 0.05 < res["F_std"] / res["F_total"] < 0.4


def test_summary_rows_of_the_arrays_group():
    from superibm import validation, validation_arrays as va
    name = va.case_name(0.3, 10)
    c = va.all_cases()[name]
    fake = {name: {"params": c.params(), "F": 1.05 * ref.beetstra(0.3, 10), "balance": 0.0}}
    rows = va.summary_rows(fake, validation.row)
    bvk = [r for r in rows if r["reference_source"].startswith("Beetstra")]
    assert len(bvk) == 1 and bvk[0]["pass"] == "yes"
    assert bvk[0]["error_percent"] == pytest.approx(5.0)
    fake[name]["F"] = 1.2 * ref.beetstra(0.3, 10)
    bvk = [r for r in va.summary_rows(fake, validation.row)
           if r["reference_source"].startswith("Beetstra")]
    assert bvk[0]["pass"] == "no"


def test_observed_order_on_uneven_grids():
    from superibm.validation_arrays import observed_order
    # F = 10 - 3 h^2 on D/dx 8, 12, 16
    f = [10 - 3 / r**2 for r in (8, 12, 16)]
    assert observed_order((8, 12, 16), f) == pytest.approx(2.0, rel=1e-6)
    assert observed_order((8, 12, 16), [1.0, 2.0, 1.5]) is None


def test_non_spheres_get_orientations_and_their_own_gaps():
    c = arrays.ArrayCase(phi=0.1, n=20, shape="superellipsoid", seed=2)
    x, q = c.realisation()
    assert q.shape == (20, 4) and np.linalg.norm(q, axis=1) == pytest.approx(1.0)
    # volume-equivalent diameter 1 after scaling
    a, b, cc = c.half_lengths()
    assert 2 * a * b * cc * math.pi * 4 / 3 / 2 == pytest.approx(math.pi / 6, rel=1e-3)
    # the bodies, grown by half the gap, overlap no other (test_random_bodies
    # checks the gap pair by pair); closer than bounding spheres would allow
    from superibm import random_bodies as rb
    body = rb.Body(c.half_lengths(), 1.0, 1.0, grow=c.gap / 2)
    assert not rb.HardBodyBox(body, x, q, c.length).clashing().any()
    assert arrays.pair_distances(x, c.length).min() < 2 * c.bounding_radius() + c.gap
    # an ellipsoid's bounding radius is its largest half-length; a cube-like
    # superquadric (eps 0.1) reaches past its point at eta = omega = 45 deg,
    # (0.5^0.1, 0.5^0.1, 0.5^0.05), but not the cube's corner
    assert c.bounding_radius() == pytest.approx(cc, rel=2e-3)
    r = arrays.superquadric_bounding_radius(1, 1, 1, 0.1, 0.1)
    assert math.sqrt(2 * 0.5**0.2 + 0.5**0.1) <= r < math.sqrt(3)
    text = c.particle_dict()
    assert text.count("quaternion (") == len(c.copies())
    assert "shape superquadric" in text and "diameter" not in text


def test_a_stopped_case_resumes_at_its_last_segment(tmp_path, monkeypatch):
    """A case stopped by a signal after its first window goes on from the
    written time: the next call runs only the second segment, keeps the
    first one's wall time and series, and neither rewrites nor remeshes."""
    c = arrays.ArrayCase(phi=0.2, re=10, n=6, resolution=4, seed=1, window=1.0,
                         convective_times=2.0)
    d = tmp_path / "case"
    run_segment = arrays._run_segment
    calls = []

    def stopped_after_one(*a, **kw):
        if calls:
            raise KeyboardInterrupt
        calls.append(1)
        return run_segment(*a, **kw)

    monkeypatch.setattr(arrays, "_run_segment", stopped_after_one)
    with pytest.raises(KeyboardInterrupt):
        arrays.make_and_run(d, c, log=lambda *a: None)
    assert arrays.written_times(d)[-1] == pytest.approx(1.0)
    mesh = (d / "constant/polyMesh/owner").stat().st_mtime_ns
    first_wall = arrays._segments(d)[0]["wall_time"]
    monkeypatch.setattr(arrays, "_run_segment", run_segment)
    assert arrays.resumable(d, c)
    res = arrays.make_and_run(d, c, log=lambda *a: None)
    assert res["end_time"] == pytest.approx(2.0)
    assert len(arrays._segments(d)) == 2 and res["wall_time"] > first_wall
    assert (d / "constant/polyMesh/owner").stat().st_mtime_ns == mesh
    assert (d / "log.superIbmFoam.00").is_file() and (d / "log.superIbmFoam.01").is_file()
    # the loads run over both segments without a gap
    t, _, _ = arrays.read_loads(d)
    assert t[0] < 0.5 and np.diff(t).max() < 0.5 and t[-1] == pytest.approx(2.0)
