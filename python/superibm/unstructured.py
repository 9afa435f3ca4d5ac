"""The immersed boundary on unstructured meshes: the single-particle case of
singleparticle.Case on a gmsh tetrahedral mesh of the same box, refined
round the body's place (the body is not in the mesh), and on that mesh's
polyDualMesh (general polyhedra), against the hex mesh of blockMesh at the
same local cell size.

Local cell size: D/dx = d / V^(1/3), V the mean volume of the cells whose
centre lies in |x|, |y|, |z| < d/2 (the sphere's bounding cube, inside the
uniform core of every mesh).  The edge h of tutorials/spherePolyhedral/
system/box.geo that gives a resolution is h = EDGE_PER_DX[mesh] d/(D/dx);
each result records the D/dx measured on its mesh.

    python -m superibm.unstructured --mesh polyDual --Re 100 DIR    # write a case and its mesh
    validation/Allrun unstructured                                   # run the group
"""

import argparse
import json
import re
import subprocess
from pathlib import Path

import numpy as np

from . import cases
from .foamio import read_internal_field
from .singleparticle import SHAPES, Case, default_domain

GEO = cases.TUTORIALS / "spherePolyhedral" / "system" / "box.geo"
MESHES = ("tet", "polyDual")
# Edge of box.geo per hex cell size d/(D/dx) at equal mean cell volume in
# the core, measured with d = 0.1: tetrahedra D/dx 7.98 at h = 0.0206, the
# polyDualMesh of the tetrahedra (about 5.5 tetrahedra per vertex, so
# 5.5 times the volume per cell) D/dx 7.90 at h = 0.0112
EDGE_PER_DX = {"tet": 1.65, "polyDual": 0.888}
# polyDualMesh's feature angle [deg]: the box's edges stay edges
FEATURE_ANGLE = 70
# The flow settings of every unstructured case and of its hex twin: with
# Gauss cubic convection at maxCo 2 (the hex cases' default) the sphere on
# the tetrahedra diverged after about 15 d/U (surface forcing with and without
# sharp flux, fraction forcing); Gauss linear at maxCo 1 runs on all three
# meshes
FLOW = dict(convection="linear", max_co=1.0)


def edge(mesh, d, resolution):
    """box.geo's h for a local resolution D/dx."""
    return EDGE_PER_DX[mesh] * d / resolution


def mesh_parameters(case, mesh):
    return {"mesh": mesh, "h": edge(mesh, case.d, case.resolution), "core": case.core(),
            "edge_per_dx": EDGE_PER_DX[mesh], "feature_angle": FEATURE_ANGLE}


def make_mesh(dest, case, mesh):
    """gmsh -> gmshToFoam (-> polyDualMesh) in dest, a case written by
    case.write (its 0/ fields are kept); returns mesh_parameters with the
    measured local resolution and the cell count."""
    dest = Path(dest)
    p = mesh_parameters(case, mesh)
    fields = {f: (dest / "0" / f).read_text() for f in ("U", "p")}
    numbers = dict(d=case.d, up=case.upstream, down=case.downstream, side=case.side,
                   h=p["h"], core=p["core"], growth=case.growth - 1)
    args = ["gmsh", "-3", "-nt", "1", "-format", "msh2", "-o", "box.msh"]
    for k, v in numbers.items():
        args += ["-setnumber", k, f"{v:.10g}"]
    with open(dest / "log.gmsh", "w") as f:
        subprocess.run(args + [str(GEO)], cwd=dest, check=True, stdout=f,
                       stderr=subprocess.STDOUT)
    cases.run(dest, "gmshToFoam", "box.msh")
    (dest / "box.msh").unlink()
    if mesh == "polyDual":
        cases.run(dest, "polyDualMesh", str(FEATURE_ANGLE), "-overwrite")
    # polyDualMesh maps the fields onto its mesh: the uniform ones again
    for f, text in fields.items():
        (dest / "0" / f).write_text(text)
    cases.run(dest, "checkMesh")
    p["cells"] = cases.number_of_cells(dest)
    p["resolution_measured"] = local_resolution(dest, case.d)
    return p


def local_resolution(dest, d):
    """d / V^(1/3), V the mean volume of the cells centred in |x_i| < d/2
    (from writeCellVolumes and writeCellCentres, removed again)."""
    dest = Path(dest)
    cases.run(dest, "postProcess", "-func", "writeCellVolumes", "-time", "0",
              log="log.writeCellVolumes")
    cases.run(dest, "postProcess", "-func", "writeCellCentres", "-time", "0",
              log="log.writeCellCentres")
    vol = read_internal_field(dest / "0/V")
    centre = read_internal_field(dest / "0/C")
    for f in ("V", "C", "Cx", "Cy", "Cz"):
        (dest / "0" / f).unlink(missing_ok=True)
    sel = (np.abs(centre) < d / 2).all(axis=1)
    return float(d / vol[sel].mean() ** (1.0 / 3.0))


def covered_volume(log):
    """(covered, exact) body volume [m3] as superIbmFoam logs them."""
    m = re.search(r"covered volume ([0-9.eE+-]+) m3, particles ([0-9.eE+-]+) m3",
                  Path(log).read_text())
    if m is None:
        raise ValueError(f"{log}: no covered volume")
    return float(m.group(1)), float(m.group(2))


def make(shape, re_, angle=0.0, resolution=8, mesh="hex"):
    """(name, Case) of the unstructured group: mesh hex, tet or polyDual."""
    from .validation import case_name
    up, down, side = default_domain(re_)
    c = Case(shape, re_, angle, resolution, upstream=up, downstream=down, side=side,
             convective_times=60.0, **FLOW)
    name = case_name(shape, re_, None if shape == "sphere" else angle, resolution,
                     f"{mesh}-linear")
    return name, c


def all_cases():
    """{name: (Case, mesh)}: the sphere at Re 100 and the table-1 cylinder
    at Re 90, 45 deg, at D/dx 8 on the three meshes."""
    out = {}
    for shape, re_, angle in (("sphere", 100, 0), ("cylinder", 90, 45)):
        for mesh in ("hex",) + MESHES:
            name, c = make(shape, re_, angle, 8, mesh)
            out[name] = (c, mesh)
    return out


def run_case(name, case, mesh, runs):
    """validation.run_case with the mesh of `mesh`; the result holds the
    covered volume and, off the hex mesh, the mesh parameters (a change of
    them runs the case again)."""
    from . import validation
    d = Path(runs) / name
    f = d / "result.json"
    if mesh != "hex" and f.is_file():
        stored = json.loads(f.read_text()).get("mesh", {})
        wanted = mesh_parameters(case, mesh)
        if any(stored.get(k) != v for k, v in wanted.items()):
            f.unlink()
    mesher = None if mesh == "hex" else (lambda dest: make_mesh(dest, case, mesh))
    res = validation.run_case(name, case, runs, mesher=mesher)
    if "covered_volume" not in res:
        res["covered_volume"], res["body_volume"] = covered_volume(d / "log.superIbmFoam")
        if mesh == "hex":
            res["mesh"] = {"mesh": "hex", "cells": res["cells"],
                           "resolution_measured": local_resolution_hex(case)}
        f.write_text(json.dumps(res, indent=1) + "\n")
    return res


def local_resolution_hex(case):
    """The hex mesh's core is uniform cubes of d/(D/dx)."""
    return case.resolution


# Tolerances [%], fixed before any result: the covered volume and C_D of
# the target
TOLERANCES = {"covered_volume": 0.5, "Cd": 2.0}


def summary_rows(results, row, references=None):
    """Rows of summary.csv: every mesh's covered volume against the exact
    body volume, each unstructured mesh's C_D against the hex mesh's, and
    the measured local resolution (no target); with `references`
    ({name: Richardson C_D} of validation_bodyfitted, names without the
    mesh tag) every mesh's C_D against the body-fitted value (no target)."""
    rows = []
    for name, (res, mesh) in results.items():
        if res is None:
            continue
        base = re.sub(rf"-{mesh}-linear$", "", name)
        if references and base in references:
            rows.append(row(name, "C_D against body-fitted", res["Cd"], references[base],
                            f"body-fitted Richardson ({base})", None))
        rows.append(row(name, "covered volume [m3]", res["covered_volume"],
                        res["body_volume"], "exact body volume",
                        TOLERANCES["covered_volume"]))
        m = res.get("mesh", {})
        if mesh != "hex":
            rows.append(row(name, f"D/dx from the mean cell volume ({m.get('cells')} cells)",
                            m.get("resolution_measured", float("nan")),
                            res["params"]["resolution"], "hex mesh's D/dx", None))
            hex_name = re.sub(rf"-{mesh}-linear$", "-hex-linear", name)
            twin = results.get(hex_name, (None, None))[0]
            if twin is not None:
                rows.append(row(name, "C_D", res["Cd"], twin["Cd"],
                                f"hex mesh ({hex_name})", TOLERANCES["Cd"]))
    return rows


def run_group(runs, only=None, log=print):
    """Run every case of the group (resumable), return {name: (result, mesh)}."""
    out = {}
    for name, (c, mesh) in all_cases().items():
        if only and not re.search(only, name):
            continue
        out[name] = (run_case(name, c, mesh, runs), mesh)
    return out


def collect(runs):
    """{name: (result, mesh)} of every finished case of the group."""
    from .validation import finished
    out = {}
    for name, (c, mesh) in all_cases().items():
        res = finished(name, c, runs)
        if res is not None and "covered_volume" in res:
            out[name] = (res, mesh)
    return out


def markdown(results):
    lines = ["| case | mesh | cells | D/dx | covered volume error | C_D | C_L | core-s |",
             "|---|---|---|---|---|---|---|---|"]
    for name, (r, mesh) in results.items():
        m = r.get("mesh", {})
        lines.append(f"| {name} | {mesh} | {r['cells']} | {m.get('resolution_measured', 0):.2f} | "
                     f"{100 * (r['covered_volume'] / r['body_volume'] - 1):+.3f} % | "
                     f"{r['Cd']:.4f} | {r['Cl']:.4f} | {r['core_seconds']:.0f} |")
    return "\n".join(lines)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--mesh", default="polyDual", choices=MESHES)
    ap.add_argument("--shape", default="sphere", choices=list(SHAPES))
    ap.add_argument("--Re", type=float, default=100)
    ap.add_argument("--angle", type=float, default=0)
    ap.add_argument("--resolution", type=float, default=8)
    ap.add_argument("dir")
    a = ap.parse_args(argv)
    _, c = make(a.shape, a.Re, a.angle, a.resolution, a.mesh)
    c.write(a.dir)
    info = make_mesh(a.dir, c, a.mesh)
    print(json.dumps(info))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
