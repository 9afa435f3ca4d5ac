"""The drag laws of the fixed random arrays at each case's own particles,
and the fit of the non-spherical array law to them.

A non-spherical particle's drag depends on its incidence (the angle of its
axis to the flow), so every law with a shape term is evaluated per particle
-- its sphericity, its crosswise and lengthwise sphericities at its angle
(references.sphericities) -- and averaged over the array's particles, as
the measured F is.  The angles are read back from the case's
particleProperties (the orientations the run used).

The fitted law is references.superquadric_array_drag,
F = F_BVK(phi, Re) [1 + (1/psi - 1)(a + b phi)(1 + c (sin^2 theta - 2/3))].
(a, b, c) minimise the squared relative error of the ratio F/F_sphere,
F_sphere the sphere array at the same phi, Re and D/dx, over the
non-spherical cases of seed 1 away from HELD_OUT_PHI: the ratio carries
the shape's effect without the immersed boundary's error on the spheres'
own drag.  The cases at HELD_OUT_PHI and of other seeds measure the error.
"""

import functools
import json
import math
import re
from pathlib import Path

import numpy as np

from . import references as ref
from .random_bodies import rotation_matrices
from .singleparticle import shape_spec

HELD_OUT_PHI = 0.3

_PARTICLE = re.compile(r"^\s*p(\d+)\s*\{[^}]*quaternion \(([^)]*)\)", re.M)


def axis_angles(case_dir):
    """Angles [deg] between each particle's axis (local z) and the flow (x),
    from the quaternions of constant/particleProperties (image copies,
    named p<i>_<k>, left out)."""
    text = (Path(case_dir) / "constant/particleProperties").read_text()
    q = np.array([[float(v) for v in m.group(2).split()] for m in _PARTICLE.finditer(text)])
    axis_x = rotation_matrices(q)[:, 0, 2]
    return np.degrees(np.arccos(np.clip(np.abs(axis_x), 0.0, 1.0)))


@functools.lru_cache(maxsize=None)
def body_sphericities(shape, angle):
    """(sphericity, crosswise, lengthwise) of a table-1/4 body at incidence
    `angle` [deg]: a spheroid for epsilon1 = 1, a circular cylinder for the
    flat-ended bodies."""
    _, size, e1, _ = shape_spec(shape)
    kind = "cylinder" if e1 < 0.5 else "spheroid"
    return ref.sphericities(kind, size[0], size[2], float(angle))


def _mean_over(angles, shape, law):
    """Mean of law(sphericity, crosswise, lengthwise) over the particles,
    angles rounded to 0.5 deg (the sphericities are smooth in the angle)."""
    values, counts = np.unique(np.round(2 * np.asarray(angles)) / 2, return_counts=True)
    per = [law(*body_sphericities(shape, float(a))) for a in values]
    return float(np.dot(per, counts) / counts.sum())


def mean_sin2(angles):
    return float(np.mean(np.sin(np.radians(np.asarray(angles, dtype=float))) ** 2))


def case_laws(phi, re_, shape="sphere", angles=None, coefficients=None):
    """{law: F} at (phi, Re) for the particles of one case (angles [deg]
    for a non-sphere); the sphere laws carry no shape term."""
    out = {"BVK": ref.beetstra(phi, re_), "Tenneti": ref.tenneti(phi, re_),
           "vdH_Stokes": ref.van_der_hoef(phi), "Gidaspow": ref.gidaspow(phi, re_)}
    if shape == "sphere":
        out.update(DiFelice_Ganser=ref.di_felice_ganser(phi, re_),
                   DiFelice_HS=ref.di_felice_holzer_sommerfeld(phi, re_),
                   Tenneti_HS=ref.tenneti_holzer_sommerfeld(phi, re_))
        return out
    out["DiFelice_Ganser"] = _mean_over(
        angles, shape, lambda s, c, l: ref.di_felice_ganser(phi, re_, s, math.sqrt(1 / c)))
    out["DiFelice_HS"] = _mean_over(
        angles, shape, lambda s, c, l: ref.di_felice_holzer_sommerfeld(phi, re_, s, c, l))
    out["Tenneti_HS"] = _mean_over(
        angles, shape, lambda s, c, l: ref.tenneti_holzer_sommerfeld(phi, re_, s, c, l))
    out["sphericity"] = body_sphericities(shape, 0.0)[0]
    out["sin2"] = mean_sin2(angles)
    if (coefficients or ref.ARRAY_LAW_COEFFICIENTS)[0] is not None:
        out["fitted"] = ref.superquadric_array_drag(phi, re_, out["sphericity"],
                                                    out["sin2"], coefficients)
    return out


def held_out(result):
    p = result["params"]
    return abs(p["phi"] - HELD_OUT_PHI) < 1e-9 or p["seed"] != 1


def sphere_reference(results, r):
    """F of the sphere array at the same phi, Re and D/dx as the result r
    (seed 1, default gap), or None."""
    p = r["params"]
    for q in results.values():
        pq = q["params"]
        if (pq["shape"] == "sphere" and pq["seed"] == 1 and pq["phi"] == p["phi"]
                and pq["re"] == p["re"] and pq["resolution"] == p["resolution"]):
            return q["F"]
    return None


def _training(results):
    """(phi, 1/psi - 1, sin^2 - 2/3, F/F_sphere) of the non-spherical
    results not held out that have their sphere array."""
    rows = []
    for r in results.values():
        p = r["params"]
        f_sphere = sphere_reference(results, r)
        if p["shape"] == "sphere" or held_out(r) or f_sphere is None:
            continue
        lw = r["laws"]
        rows.append((p["phi"], 1.0 / lw["sphericity"] - 1.0, lw["sin2"] - 2.0 / 3.0,
                     r["F"] / f_sphere))
    return np.array(rows)


def _solve_ab(data, c):
    """(a, b) minimising the squared relative error at a given c (the model
    is linear in them), and that error."""
    phi, k, s, ratio = data.T
    g = k * (1.0 + c * s)
    m = np.stack([g / ratio, phi * g / ratio], axis=1)
    rhs = 1.0 - 1.0 / ratio
    (a, b), *_ = np.linalg.lstsq(m, rhs, rcond=None)
    return float(a), float(b), float(np.sum((m @ np.array([a, b]) - rhs) ** 2))


def fit(results):
    """(a, b, c) of the fitted law from the non-spherical results (each
    with params, F and its laws) not held out: least squares on the
    relative error of F/F_sphere, linear in (a, b) at each c, c by golden
    section on [-10, 10]."""
    data = _training(results)
    if len(data) < 3:
        return None
    lo, hi = -10.0, 10.0
    g = (math.sqrt(5) - 1) / 2
    for _ in range(80):
        c1, c2 = hi - g * (hi - lo), lo + g * (hi - lo)
        if _solve_ab(data, c1)[2] < _solve_ab(data, c2)[2]:
            hi = c2
        else:
            lo = c1
    c = 0.5 * (lo + hi)
    a, b, _ = _solve_ab(data, c)
    return a, b, c


def errors(results, coefficients=None, select=held_out):
    """{law: mean |relative error| [%]} of the laws on the non-spherical
    results chosen by `select` (default: the held-out ones), and the count;
    'fitted_ratio' is the fitted law's error on F/F_sphere (the shape's
    effect without the spheres' own error)."""
    laws = ("fitted", "DiFelice_Ganser", "DiFelice_HS", "Tenneti_HS", "BVK")
    if (coefficients or ref.ARRAY_LAW_COEFFICIENTS)[0] is None:
        return {}, 0
    acc = {k: [] for k in laws}
    for r in results.values():
        p = r["params"]
        if p["shape"] == "sphere" or not select(r):
            continue
        lw = dict(r["laws"])
        lw["fitted"] = ref.superquadric_array_drag(p["phi"], p["re"], lw["sphericity"],
                                                   lw["sin2"], coefficients)
        for k in laws:
            acc[k].append(abs(r["F"] / lw[k] - 1.0) * 100.0)
        # the shape's effect alone: the law over BVK against F over F_sphere
        f_sphere = sphere_reference(results, r)
        if f_sphere is not None:
            acc.setdefault("fitted_ratio", []).append(
                abs((r["F"] / f_sphere) / (lw["fitted"] / lw["BVK"]) - 1.0) * 100.0)
    n = len(acc["fitted"])
    return {k: (float(np.mean(v)) if v else None) for k, v in acc.items()}, n


def write_coefficients(path, coefficients, results):
    """The fit and its errors as JSON (validation/results/array_law.json)."""
    train, n_train = errors(results, coefficients, select=lambda r: not held_out(r))
    test, n_test = errors(results, coefficients)
    Path(path).write_text(json.dumps({
        "coefficients": dict(zip("abc", coefficients)),
        "in_code": dict(zip("abc", ref.ARRAY_LAW_COEFFICIENTS)),
        "held_out": f"phi = {HELD_OUT_PHI} and seeds other than 1",
        "mean_abs_error_percent_training": train, "training_cases": n_train,
        "mean_abs_error_percent_held_out": test, "held_out_cases": n_test}, indent=1) + "\n")
