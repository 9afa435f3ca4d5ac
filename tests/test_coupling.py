"""The particles' side of the coupling on its own (Test-particleCoupling):
the virtual-mass update of a free sphere under a constant fluid load
against its closed form, the DEM sub-steps of a fluid step, and the fluid
step that moving particles allow."""

import math
import re

import numpy as np
import pytest

from superibm import cases

D, RHO_P, RHO_F, G = 0.5, 2000.0, 1000.0, 9.81
FORCE, TORQUE = (0.3, 0.0, 0.1), (0.0, 0.002, 0.0)
U0 = 0.2                       # initial speed along x [m/s]
H = cases.PERIODIC_CUBE / 16   # the mesh's cells


def coupling_run(tmp_path, entries="", dt=0.01, steps=4, resistance=0.0):
    """Test-particleCoupling on one free sphere in the periodic cube:
    {key: {index...: [values]}} of its "key index... value..." lines."""
    case = cases.periodic_sphere_case(tmp_path / "case", 16, 0.1)
    mid = cases.PERIODIC_CUBE / 2
    (case / "constant/particleProperties").write_text(f"""FoamFile {{ version 2.0; format ascii; class dictionary; object particleProperties; }}
rhoFluid {RHO_F:g};
gravity (0 0 -{G:g});
{entries}
materials {{ solid {{ density {RHO_P:g}; youngsModulus 1e7; poissonsRatio 0.3; }} }}
particles
{{
    ball {{ shape sphere; diameter {D:g}; material solid; motion free;
        position ({mid} {mid} {mid}); velocity ({U0:g} 0 0); }}
}}
""")
    vec = lambda v: "(" + " ".join(f"{x:g}" for x in v) + ")"
    log = cases.run(case, "Test-particleCoupling", "-deltaT", f"{dt:g}", "-steps", str(steps),
                    "-force", vec(FORCE), "-torque", vec(TORQUE),
                    "-resistance", f"{resistance:.17g}").read_text()
    out = {}
    for line in log.splitlines():
        m = re.match(r"^(demTimeStep|maxDeltaT|smallestCell|subSteps|velocity|omega)"
                     r"((?: \d+)*) \(?([^()]*)\)?$", line)
        if m:
            key = tuple(int(k) for k in m[2].split())
            out.setdefault(m[1], {})[key] = [float(v) for v in m[3].split()]
    return out


def closed_form(steps, dt, virtual_mass=2.0, virtual_inertia=4.0):
    """Velocity and spin after each step: (1 + c) a_k = a* + c a_(k-1),
    a_0 = 0, so a_k = a* (1 - r^k) with r = c/(1 + c), c = C_v rho_f/rho_p
    (rotation: C_i), a* the acceleration without virtual mass."""
    volume = math.pi * D**3 / 6
    m = RHO_P * volume
    weight = np.array([0, 0, -(m - RHO_F * volume) * G])
    a_star = (np.array(FORCE) + weight) / m
    alpha_star = np.array(TORQUE) / (m * D**2 / 10)
    u, w = [], []
    for coeff, star, start, out in ((virtual_mass, a_star, np.array([U0, 0, 0]), u),
                                    (virtual_inertia, alpha_star, np.zeros(3), w)):
        r = coeff * RHO_F / RHO_P / (1 + coeff * RHO_F / RHO_P)
        v = start
        for k in range(1, steps + 1):
            v = v + dt * star * (1 - r**k)
            out.append(v)
    return u, w


@pytest.mark.parametrize("virtual_mass, virtual_inertia", [(2.0, 4.0), (0.0, 0.0)])
def test_free_sphere_follows_the_virtual_mass_update(tmp_path, virtual_mass, virtual_inertia):
    out = coupling_run(tmp_path, f"virtualMass {virtual_mass:g}; "
                                 f"virtualInertia {virtual_inertia:g};")
    u, w = closed_form(4, 0.01, virtual_mass, virtual_inertia)
    for k in range(1, 5):
        np.testing.assert_allclose(out["velocity"][(0, k)], u[k - 1], rtol=1e-9, atol=1e-12)
        np.testing.assert_allclose(out["omega"][(0, k)], w[k - 1], rtol=1e-9, atol=1e-12)
    # without virtual mass the first step already has the full acceleration
    if virtual_mass == 0:
        assert out["velocity"][(0, 1)][2] == pytest.approx(u[0][2], rel=1e-12)


def test_sub_steps_and_the_fluid_step_limit(tmp_path):
    out = coupling_run(tmp_path, dt=0.01, steps=1)
    dem_dt = out["demTimeStep"][()][0]
    h = out["smallestCell"][(0,)][0]
    assert h == pytest.approx(H, rel=1e-12)
    assert out["subSteps"][(1,)][0] == math.ceil(0.01 / dem_dt)
    # maxParticleCo 0.5: the sphere's surface moves at most half a cell
    assert out["maxDeltaT"][()][0] == pytest.approx(min(0.5 * h / U0, 1000 * dem_dt), rel=1e-12)
    # with few sub-steps allowed, the DEM step limits the fluid step
    few = coupling_run(tmp_path / "few", "maxSubSteps 10;", dt=0.01, steps=1)
    assert 10 * dem_dt < 0.5 * h / U0
    assert few["maxDeltaT"][()][0] == pytest.approx(10 * dem_dt, rel=1e-12)


def test_too_many_sub_steps_stop_with_the_particle_named(tmp_path):
    with pytest.raises(RuntimeError, match=r"needs more than 1 DEM sub-steps.*particle ball"):
        coupling_run(tmp_path, "maxSubSteps 1;", dt=1.0, steps=1)


@pytest.mark.parametrize("gain", [3.0, 5.0, 0.5])
def test_a_resisting_load_holds_the_step_to_the_response_time(tmp_path, gain):
    """A load F - k u_old (u_old the velocity of the step before) is
    explicit damping: stable only for k dt/m < 2 (virtualMass 0, m' = m).
    At k dt/m = 3 the sphere's velocity reverses every step and grows;
    after the third step (the second in a row longer than the response
    time) the particles allow m/k, which the change of load against the
    change of velocity measures exactly for a linear load, but not below a
    quarter of the step (k dt/m = 5). At 0.5 the step is shorter than m/k
    and the limit stays the particle Courant number's."""
    m = RHO_P * math.pi * D**3 / 6
    dt = 0.01
    k = gain * m / dt
    out = coupling_run(tmp_path, "virtualMass 0; virtualInertia 0;", dt=dt, steps=5,
                       resistance=k)
    ux = [out["velocity"][(0, s)][0] for s in range(1, 6)]
    speed = [math.hypot(*out["velocity"][(0, s)]) + math.hypot(*out["omega"][(0, s)]) * D / 2
             for s in range(1, 6)]
    courant_limit = [0.5 * H / v for v in speed]
    limits = [out["maxDeltaT"][(s,)][0] for s in range(1, 6)]
    if gain > 2:
        assert all(a * b < 0 for a, b in zip(ux[1:], ux[2:]))
        # one step too long is not enough: a contact's jolt is one step
        for s in (0, 1):
            assert limits[s] == pytest.approx(courant_limit[s], rel=1e-9)
        response = max(m / k, dt / 4)
        assert response < courant_limit[2]
        for s in (2, 3, 4):
            assert limits[s] == pytest.approx(min(response, courant_limit[s]), rel=1e-9)
    else:
        assert all(u > 0 for u in ux)
        for s in range(5):
            assert limits[s] == pytest.approx(courant_limit[s], rel=1e-9)


@pytest.mark.parametrize("value", ["2", "0"])
def test_a_response_courant_number_outside_the_stable_range_stops(tmp_path, value):
    with pytest.raises(RuntimeError, match=rf"maxResponseCo {value} outside \(0, 2\)"):
        coupling_run(tmp_path, f"maxResponseCo {value};", steps=1)
