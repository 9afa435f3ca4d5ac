"""Reference formulas against numbers checked by hand (oracles.md)."""

import math

import pytest

from superibm import references as r


@pytest.mark.parametrize("re, cgw", [(0.1, 244.26), (1, 27.16), (10, 4.258),
                                     (100, 1.087), (1000, 0.471)])
def test_clift_grace_weber_table(re, cgw):
    assert r.clift_grace_weber(re) == pytest.approx(cgw, rel=1e-3)


def test_oseen_and_stokes():
    assert r.stokes(0.1) == pytest.approx(240.0)
    assert r.oseen(1) == pytest.approx(24 * 19 / 16)
    assert r.oseen_factor(240.0, 0.1) == pytest.approx(1 + 3 * 0.1 / 16)


@pytest.mark.parametrize("re", [10, 100])
def test_holzer_sommerfeld_sphere(re):
    # all sphericities 1: 24/Re + 3/sqrt(Re) + 0.42, 10-12 % below CGW
    cd = r.holzer_sommerfeld(re, 1, 1, 1)
    assert cd == pytest.approx(24 / re + 3 / math.sqrt(re) + 0.42, rel=1e-12)
    assert -0.125 < cd / r.clift_grace_weber(re) - 1 < -0.10


def test_sphericities_of_a_sphere_and_cylinder():
    # a spheroid with a = c is a sphere: all 1, at any angle
    s = r.sphericities("spheroid", 1.0, 1.0, 30.0)
    assert s == pytest.approx((1.0, 1.0, 1.0), rel=1e-6)
    # cylinder of radius 1, length 2, axis along the flow: V = 2 pi, d^3 = 12,
    # A = 6 pi, shadow along the axis pi, mean shadow across 4
    d = 12 ** (1 / 3)
    phi, cross, length = r.sphericities("cylinder", 1.0, 1.0, 0.0)
    assert phi == pytest.approx(math.pi * d * d / (6 * math.pi), rel=1e-9)
    assert cross == pytest.approx(d * d / 4, rel=1e-9)
    assert length == pytest.approx(math.pi * d * d / 4 / (3 * math.pi - 4), rel=1e-9)
    # broadside: shadow in the flow 4, mean shadow across averages pi|cos| + 4|sin|
    _, cross90, _ = r.sphericities("cylinder", 1.0, 1.0, 90.0)
    assert cross90 == pytest.approx(math.pi * d * d / 16, rel=1e-9)


def test_spheroid_area():
    assert r.spheroid_area(1, 1) == pytest.approx(4 * math.pi)
    # prolate a = 1, c = 2: e = sqrt(3)/2, A = 2 pi (1 + 2/e asin e)
    e = math.sqrt(3) / 2
    assert r.spheroid_area(1, 2) == pytest.approx(2 * math.pi * (1 + 2 / e * math.asin(e)))


@pytest.mark.parametrize("ar, cd0, cd90, cd45, cl45", [
    (2, 229.34, 262.66, 246.00, 16.66), (4, 241.59, 310.92, 276.26, 34.67)])
def test_happel_brenner_table(ar, cd0, cd90, cd45, cl45):
    c0, c90 = r.happel_brenner_spheroid(0.1, ar)
    assert c0 == pytest.approx(cd0, rel=2e-4)
    assert c90 == pytest.approx(cd90, rel=2e-4)
    assert r.stokes_limit_cd(c0, c90, 45) == pytest.approx(cd45, rel=2e-4)
    assert r.stokes_limit_cl(c0, c90, 45) == pytest.approx(cl45, rel=1e-3)
    assert r.stokes_limit_cd(c0, c90, 0) == pytest.approx(c0)
    assert r.stokes_limit_cl(c0, c90, 90) == pytest.approx(0, abs=1e-9)


def test_happel_brenner_tends_to_the_sphere():
    c0, c90 = r.happel_brenner_spheroid(1.0, 1.0001)
    assert c0 == pytest.approx(24.0, rel=1e-3)
    assert c90 == pytest.approx(24.0, rel=1e-3)


def test_finite_re_correction_of_table4():
    # oracles 3: at Re = 0.1 the inertial correction adds about +2 %
    c0, _ = r.happel_brenner_spheroid(0.1, 2)
    assert r.oseen_factor(c0, 0.1) == pytest.approx(1 + 3 * (229.34 * 0.1 / 24) * 0.1 / 16,
                                                    rel=1e-4)
    assert 1.015 < r.oseen_factor(c0, 0.1) < 1.025


def test_periodic_array_confinement():
    # dilute series at phi = 0.027 within 1 % of Zick-Homsy's 2.008
    assert r.periodic_array_stokes(1.0, 0.027) / 24 == pytest.approx(2.008, rel=0.01)
    with pytest.raises(ValueError):
        r.periodic_array_stokes(1.0, 0.1)
