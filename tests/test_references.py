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


# Drag in fixed random arrays (common convention: frictional drag over
# 3 pi mu d U_s, Re superficial; see references.py)

@pytest.mark.parametrize("phi, f", [(0.1, 1 / 0.81 + 0.81 * (1 + 1.5 * math.sqrt(0.1))),
                                    (0.3, 7.015025), (0.5, 20 + 0.25 * (1 + 1.5 * math.sqrt(0.5)))])
def test_van_der_hoef(phi, f):
    # 0.3 by hand: 3/0.49 + 0.49 (1 + 1.5 x 0.547723) = 6.122449 + 0.892576
    assert r.van_der_hoef(phi) == pytest.approx(f, rel=1e-5)


def test_beetstra_by_hand_and_limits():
    # phi 0.3, Re 10 by hand: 0.413 x 10/(24 x 0.49) = 0.351190;
    # [1/0.7 + 0.63 + 8.4 x 10^-0.343] = 1.428571 + 0.63 + 3.813109 = 5.871680;
    # 1 + 10^0.9 x 10^-1.1 = 1 + 10^-0.2 = 1.630957
    assert r.beetstra(0.3, 10) == pytest.approx(7.015025 + 0.351190 * 5.871680 / 1.630957,
                                                rel=1e-5)
    # Stokes limit: van der Hoef's fit
    assert r.beetstra(0.3, 1e-6) == pytest.approx(r.van_der_hoef(0.3), rel=1e-4)
    assert r.van_der_hoef(1e-12) == pytest.approx(1.0, rel=1e-5)


def test_tenneti_by_hand():
    # phi 0.3, Re 10: 1.729632/0.343 + 5.081633 + 1.338307 + 0.265575
    f = 1.729632 / 0.343 + 5.081633 + 1.338307 + 0.265575
    assert r.tenneti_total(0.3, 10) == pytest.approx(f, rel=1e-5)
    assert r.tenneti(0.3, 10) == pytest.approx(0.7 * f, rel=1e-5)


@pytest.mark.parametrize("phi", [0.1, 0.2, 0.3, 0.4, 0.5])
@pytest.mark.parametrize("re", [1e-3, 1, 10])
def test_tenneti_and_beetstra_agree_once_converted(phi, re):
    # The two fits describe the same flows: in one convention they agree
    # within 10 % up to Re 10 (Stokes: Tenneti 7-9 % lower; at Re 100 it is
    # 19-22 % lower, the difference Tenneti et al. discuss).  Compared as published -- one with, one
    # without the mean pressure gradient -- they would differ by phi/(1-phi):
    # 11 % to 100 %.
    assert r.tenneti(phi, re) == pytest.approx(r.beetstra(phi, re), rel=0.10)
    if phi >= 0.2:
        assert abs(r.tenneti_total(phi, re) / r.beetstra(phi, re) - 1) > 0.15


def test_carman_kozeny_and_ergun_in_the_common_convention():
    # Carman-Kozeny -grad P = 180 mu phi^2 U_s/((1-phi)^3 d^2): per particle
    # F_total = -grad P V_p/phi, F_d = (1-phi) F_total -> 10 phi/(1-phi)^2,
    # the leading term of van der Hoef's fit
    phi = 0.5
    total = 180 * phi**2 / (1 - phi) ** 3 * (math.pi / 6) / phi / (3 * math.pi)
    assert (1 - phi) * total == pytest.approx(10 * phi / (1 - phi) ** 2)
    # Ergun: 150/180 of Carman-Kozeny at Re -> 0; inertial term 1.75 Re/(18 (1-phi)^2)
    assert r.ergun(phi, 0) == pytest.approx(150 / 180 * 10 * phi / (1 - phi) ** 2)
    assert r.ergun(0.3, 10) - r.ergun(0.3, 0) == pytest.approx(17.5 / (18 * 0.49))
    assert r.gidaspow(0.1, 10) == pytest.approx(r.wen_yu(0.1, 10))
    assert r.gidaspow(0.3, 10) == pytest.approx(r.ergun(0.3, 10))


def test_di_felice():
    # exponent 3.7 - 0.65 = 3.05 at log10 Re = 1.5, towards 3.7 far from it
    assert r.di_felice_exponent(10**1.5) == pytest.approx(3.05)
    assert r.di_felice_exponent(1e-4) == pytest.approx(3.7, abs=1e-4)
    # alone (phi -> 0) it is the particle's own drag: C_D Re/24
    assert r.di_felice(1e-12, 10, r.clift_grace_weber(10)) == pytest.approx(
        r.clift_grace_weber(10) * 10 / 24)
    # Wen-Yu is Di Felice with a constant exponent 3.65 on Schiller-Naumann
    assert r.wen_yu(0.2, 5) == pytest.approx(r.schiller_naumann(5) * 5 / 24 * 0.8**-3.65)


def test_ganser_and_holzer_sommerfeld_for_a_sphere():
    # sphere: K1 = K2 = 1; by hand at Re 10: 2.4 (1 + 0.1118 x 10^0.6567)
    # + 0.4305/(1 + 330.5) = 2.4 x 1.507021 + 0.001299
    assert r.ganser(10) == pytest.approx(2.4 * (1 + 0.1118 * 10**0.6567) + 0.4305 / 331.5)
    # this form lies 15-26 % below the sphere curve (oracles.md section 6)
    assert -0.16 < r.ganser(10) / r.clift_grace_weber(10) - 1 < -0.14
    assert -0.27 < r.ganser(100) / r.clift_grace_weber(100) - 1 < -0.25
    assert r.di_felice_holzer_sommerfeld(0.2, 10) == pytest.approx(
        r.di_felice(0.2, 10, 24 / 10 + 3 / math.sqrt(10) + 0.42))
    # a non-sphere: smaller sphericity, larger C_D
    assert r.ganser(10, sphericity=0.8, dn_over_dv=1.1) > r.ganser(10)


def test_tenneti_holzer_sommerfeld_by_hand():
    # He et al.'s combination: Tenneti's law with C_D,HS Re/24 in place of
    # 1 + 0.15 Re^0.687.  Sphere at phi 0.3, Re 10: C_D,HS = 2.4 + 3/sqrt(10)
    # + 0.42 = 3.768683, isolated term 1.570285 against Schiller-Naumann's
    # 1.729632
    f = 1.570285 / 0.343 + 5.081633 + 1.338307 + 0.265575
    assert r.tenneti_holzer_sommerfeld(0.3, 10) == pytest.approx(0.7 * f, rel=1e-5)
    # a less spherical particle drags more, at any phi
    for phi in (0.1, 0.4):
        assert (r.tenneti_holzer_sommerfeld(phi, 10, 0.85, 0.8, 0.9)
                > r.tenneti_holzer_sommerfeld(phi, 10))


def test_packed_bed_laws_of_the_bed_summary():
    from superibm import bed
    u, h, e, d, rho, mu = 0.4, 0.11, 0.48, 7.2e-3, 1.2, 1.8e-5
    re = rho * u * d / mu
    scale = h * rho * u * u / d          # Delta P = psi scale
    # Ergun by hand: psi = 150 (1-e)^2/(e^3 Re) + 1.75 (1-e)/e^3
    assert bed.ergun(u, h, e, d, rho, mu) == pytest.approx(
        scale * (150 * 0.52**2 / (0.48**3 * re) + 1.75 * 0.52 / 0.48**3))
    # Eisfeld-Schnitzlein, a column 4 d wide: A_w = 1 + 2/(3 4 0.52), B_w =
    # (1.15/16 + 0.87)^2
    a_w, b_w = 1 + 2 / (12 * 0.52), (1.15 / 16 + 0.87) ** 2
    psi = 154 * a_w**2 / re * 0.52**2 / 0.48**3 + a_w / b_w * 0.52 / 0.48**3
    assert bed.eisfeld_schnitzlein(u, h, e, d, rho, mu, 4 * d) == pytest.approx(scale * psi)
    # without walls: A_w = 1, B_w = 0.87^2
    wide = scale * (154 / re * 0.52**2 / 0.48**3 + 0.52 / (0.87**2 * 0.48**3))
    assert bed.eisfeld_schnitzlein(u, h, e, d, rho, mu, 1e6 * d) == pytest.approx(wide, rel=1e-5)
    # the walls of a narrow column raise it: here by 27 %, to about Ergun
    narrow = bed.eisfeld_schnitzlein(u, h, e, d, rho, mu, 4 * d)
    assert narrow / wide == pytest.approx(1.27, abs=0.01)
    # Beetstra et al.: Delta P = 18 phi H mu U F/(d^2 (1 - phi)) with their F
    assert bed.beetstra_dp(u, h, e, d, rho, mu) == pytest.approx(
        18 * 0.52 * h * mu * u * r.beetstra(0.52, re) / (d * d * 0.48))


def test_ergun_fluidisation_velocity_balances_the_weight():
    """U_mf of a packing: Ergun's pressure drop there is the weight per area;
    for the Vollmari spheres at the full bed's voidage (0.42) it is within
    5 % of Wen and Yu's 1.29 m/s, at the loose voidage of a column 4 d wide
    (0.48) a quarter above it."""
    from superibm import bed
    h, d, rho, mu, w = 0.0986, 7.2e-3, 1.2, 1.8e-5, 433.7
    for e in (0.42, 0.48):
        u = bed.ergun_umf(w, h, e, d, rho, mu)
        assert bed.ergun(u, h, e, d, rho, mu) == pytest.approx(w, rel=1e-12)
    assert bed.ergun_umf(w, h, 0.42, d, rho, mu) == pytest.approx(1.337, abs=1e-3)
    assert bed.ergun_umf(w, 0.1102, 0.4804, d, rho, mu) == pytest.approx(1.651, abs=1e-3)
