"""The most telling cases of the stress suite (validation/stress.py,
python/superibm/stress.py): free bodies in a closed box of still fluid at
the edges of the method. Each ends as expected: pass with its checks
(momentum balance, overlap, rebound), or refused with a FOAM FATAL ERROR
that says what to change, never a signal or silent nonsense."""

import shutil

import numpy as np

from superibm import cases, packing, stress

SCENARIOS = {s.name: s for s in stress.scenarios()}


def evaluate(tmp_path, name):
    row = SCENARIOS[name].evaluate(tmp_path / name)
    return row, dict(kv.split("=", 1) for kv in row["measured"].split())


def test_near_neutral_sphere_rests_with_its_weight_on_the_floor(tmp_path):
    """rho_p/rho_f 1.01: the Hertz force of the overlap carries the weight
    less buoyancy (measured 3e-10 of it)."""
    row, m = evaluate(tmp_path, "density-sphere-1.01")
    assert row["outcome"] == "pass", row
    assert m["state"] == "resting"
    assert abs(float(m["balance"])) < 1e-3


def test_soft_spheres_meeting_at_1_m_s_keep_their_momentum(tmp_path):
    """E = 1e6 Pa spheres meeting at 1 m/s share cells for several fluid
    steps. Each particle's own forcing in the shared cells coupled their
    relative velocity at the fully covered rate and threw them apart at
    over 100 m/s within a step; with the cell's load split by shares their
    momentum changes by the hydrodynamic impulse only (measured 1e-10 m v)
    and they part slower than they met."""
    row, m = evaluate(tmp_path, "impact-particle-1-E1e+06")
    assert row["outcome"] == "pass", row
    assert abs(float(m["momentum"])) < 1e-6
    assert 0 < float(m["separation"]) < 1
    assert float(m["maxOverlap"]) < float(m["hertzOverlap"])


def test_stiff_sphere_hits_the_wall_at_20_m_s(tmp_path):
    row, m = evaluate(tmp_path, "impact-wall-20-E1e+09")
    assert row["outcome"] == "pass", row
    assert 0 < float(m["rebound"]) < 1
    assert float(m["maxOverlap"]) < stress.OVERLAP_BOUND


def test_soft_sphere_at_20_m_s_is_refused(tmp_path):
    """A Hertz impact of an E = 1e6 Pa sphere at 20 m/s would overlap by
    2.2 radii: refused before the first step, naming what to change."""
    row, _ = evaluate(tmp_path, "impact-wall-20-E1e+06")
    assert row["outcome"] == "refused", row
    for text in ("would overlap by 2.19", "bedMonitor maxOverlap 0.25",
                 "Raise the material's youngsModulus"):
        assert text in row["message"], row["message"]


def test_courant_2_without_adjust_time_step(tmp_path):
    row, m = evaluate(tmp_path, "courant-2-fixed")
    assert row["outcome"] == "pass", row
    assert float(m["maxCo"]) > 1.5
    assert abs(float(m["balance"])) < 0.01


def test_light_spheroid_needs_virtual_mass_4(tmp_path):
    """A free AR-4 spheroid at rho_p/rho_f 1.1 spins up without bound at
    virtualMass 2 (with virtualInertia 4): refused; at virtualMass 4 and
    virtualInertia 8 it settles and rests."""
    row, _ = evaluate(tmp_path, "density-superellipsoid-AR4-1.1")
    assert row["outcome"] == "refused", row
    assert "Set virtualMass 4" in row["message"], row["message"]
    row, m = evaluate(tmp_path, "density-superellipsoid-AR4-1.1-vm4-vi8")
    assert row["outcome"] == "pass", row
    assert abs(float(m["balance"])) < 0.05


def test_light_standing_cylinder_rests_on_its_end_face(tmp_path):
    """An eps1 = 1e-4 cylinder at rho_p/rho_f 1.1 standing on the floor:
    with virtualInertia 4 it rocked on its end face (balance +5.3 %); at 8,
    which light non-spheres must set, it rests with its weight."""
    row, m = evaluate(tmp_path, "density-cylinder-1.1-vm4-vi8")
    assert row["outcome"] == "pass", row
    assert m["state"] == "resting"
    assert abs(float(m["balance"])) < 0.02


def test_slender_spheroid_lying_on_the_floor_rests(tmp_path):
    """An AR-10 spheroid at rho_p/rho_f 2 lying on the floor: its inertia
    about the long axis is small, and with the torque of the last step
    weighted as for translation (virtualInertia 2) its spin about that
    axis grew with a sign alternating from step to step; with the default
    virtualInertia 4 it rests with its weight on the floor."""
    row, m = evaluate(tmp_path, "shape-e1-1-AR10")
    assert row["outcome"] == "pass", row
    assert m["state"] == "resting"
    assert abs(float(m["balance"])) < 1e-3


def test_pointed_body_lying_on_the_floor_rests(tmp_path):
    """eps1 2, eps2 0.5, aspect ratio 2, at rho_p/rho_f 2 on its flat side:
    the load of a step resists the last step's sliding with about 20 times
    its free Stokes drag, explicit damping at k dt/m' of 1.5 to 4 at the
    viscous step cap: without a limit it slides to and fro at 2-4 mm/s,
    the sign changing from step to step. Held to the measured response
    time m'/k it rests with its weight on the floor."""
    row, m = evaluate(tmp_path, "shape-e2-0.5-AR2")
    assert row["outcome"] == "pass", row
    assert m["state"] == "resting"
    assert abs(float(m["balance"])) < 1e-3


def test_a_restart_keeps_the_response_time_limit(tmp_path):
    """The pointed body while its step is held to the response time (from
    about 0.07 s on): continued from the state written at 0.1 s it reaches
    the state of the run that went on. A restart that measured afresh would
    take the viscous cap's step first."""
    case = SCENARIOS["shape-e2-0.5-AR2"].build(tmp_path / "continuous")
    control = case / "system/controlDict"
    for key, value in (("endTime", 0.14), ("writeInterval", 0.02), ("writePrecision", 17)):
        cases.set_entry(control, key, value)
    cases.run(case, "superIbmFoam")
    restarted = tmp_path / "restarted"
    shutil.copytree(case, restarted, ignore=lambda d, names: {
        n for n in names if cases._is_number(n) and float(n) > 0.1 + 1e-9}
        | {"postProcessing"})
    cases.run(restarted, "superIbmFoam")
    log = (case / "log.superIbmFoam").read_text()
    assert "(particles)" in log[log.index("Time = 0.1"):]   # the limit acts there
    a = packing.read_state(case, "0.14")
    b = packing.read_state(restarted, "0.14")
    # measured 5e-18 m; measuring afresh after the restart moved it 4e-12 m
    assert np.abs(a["position"] - b["position"]).max() < 1e-15
    assert np.abs(a["velocity"] - b["velocity"]).max() < 1e-14


def test_lying_cylinder_rests_on_its_side(tmp_path):
    """eps1 = 1e-4, aspect ratio 2, on its side: a line contact."""
    row, m = evaluate(tmp_path, "shape-e0.0001-1-AR2")
    assert row["outcome"] == "pass", row
    assert m["state"] == "resting"
    assert abs(float(m["balance"])) < 0.01


def test_standing_cylinder_lands_on_its_end_face(tmp_path):
    """eps1 = 1e-4, rho_p/rho_f 10, dropped 1 mm onto its end face. The
    face covers the cells on the floor fully; held at the fully covered
    rate (1/maxFractionGap) their fluid, which cannot follow the body into
    the wall, pushed with 779 N on a body of 0.046 N weight less buoyancy
    and sent it through the floor within one step. With those cells at
    most 95 % covered it rests on the floor with its weight."""
    row, m = evaluate(tmp_path, "density-cylinder-10")
    assert row["outcome"] == "pass", row
    assert m["state"] == "resting"
    assert abs(float(m["balance"])) < 1e-3
