"""Fluidised beds from superIbmFoam: pressure drop against the superficial
velocity, Ergun and Wen-Yu references, bed height and orientation statistics.

Inputs are a case's own outputs: postProcessing/distributorPressure and
tapPressure (surfaceFieldValue area averages of the kinematic p),
postProcessing/bed/<t>/bed.dat (bedSeries) and the written
<time>/uniform/particleState. numpy only."""

import math
import re
import shutil
from pathlib import Path

import numpy as np

from . import cases, packing, references
from .foamio import read_internal_field

GRAVITY = 9.81


def read_columns(path):
    """Numeric table of a whitespace-separated file with '#' comments;
    vectors written as (x y z) become three columns."""
    rows = [line.replace("(", " ").replace(")", " ").split()
            for line in Path(path).read_text().splitlines()
            if line.strip() and not line.startswith("#")]
    return np.array(rows, dtype=float)


def _series(case, name, file):
    """Rows of postProcessing/<name>/<start>/<file> of every start time, in
    time order, the later run winning where runs overlap (a restart). A
    second run from the same start time finds <file> there and OpenFOAM
    writes <stem>_<start><suffix> beside it: that file follows <file>."""
    starts = sorted((p for p in (Path(case) / "postProcessing" / name).iterdir()
                     if (p / file).is_file()), key=lambda p: float(p.name))
    if not starts:
        raise FileNotFoundError(f"{case}: no postProcessing/{name}/*/{file}")
    stem, suffix = Path(file).stem, Path(file).suffix
    files = [f for p in starts for f in (p / file, p / f"{stem}_{p.name}{suffix}")
             if f.is_file()]
    parts = [read_columns(f) for f in files]
    out = parts[0]
    for part in parts[1:]:
        if len(part):
            out = np.vstack([out[out[:, 0] < part[0, 0]], part])
    return out


def pressure_drop(case, rho_fluid):
    """(time, Delta P [Pa]) between the distributor and the upper tap."""
    low = _series(case, "distributorPressure", "surfaceFieldValue.dat")
    high = _series(case, "tapPressure", "surfaceFieldValue.dat")
    n = min(len(low), len(high))
    if not np.allclose(low[:n, 0], high[:n, 0]):
        raise ValueError(f"{case}: the two pressure series have different times")
    return low[:n, 0], rho_fluid * (low[:n, 1] - high[:n, 1])


def interior_pressure_drop(case, time, rho_fluid, bed_height, z_low=0.02, z_high=0.09):
    """The pressure drop of the bed from the pressure gradient inside it
    [Pa]: the fluid-weighted mean of p over the horizontal cell layers of
    the case's column mesh (system/bedParameters: nWidth x nWidth x
    nHeight cubes over height), its slope between z_low and z_high times
    bed_height. Unlike the taps it holds nothing of the distributor face
    or of the bed's top."""
    params = Path(case) / "system/bedParameters"
    nw, nh = (int(cases.get_entry(params, k)) for k in ("nWidth", "nHeight"))
    height = float(cases.get_entry(params, "height"))
    folder = Path(case) / str(time)
    p = read_internal_field(folder / "p").reshape(nh, nw * nw)
    solid = read_internal_field(folder / "ibmVolumeFraction").reshape(nh, nw * nw)
    fluid = 1 - solid
    mean = (fluid * p).sum(axis=1) / np.maximum(fluid.sum(axis=1), 1e-30)
    z = (np.arange(nh) + 0.5) * height / nh
    low, high = np.interp([z_low, z_high], z, mean)
    return rho_fluid * (low - high) / (z_high - z_low) * bed_height


def bed_series(case):
    """bedSeries columns by name."""
    names = ("time particles mass zMean z95 zMax uzMean kineticEnergy maxOverlap "
             "particleContacts wallContacts hydroForceUp netWeight").split()
    data = _series(case, "bed", "bed.dat")
    return {k: data[:, i] for i, k in enumerate(names)}


def velocity_schedule(u_file):
    """Hold windows [(U, t_start, t_end)] of the table of the distributor's
    uniformFixedValue in the file 0/U (or 0.orig/U): each run of equal
    vertical velocities; the last is open-ended (None)."""
    text = re.sub(r"//[^\n]*", "", Path(u_file).read_text())
    rows = re.findall(r"\(\s*([-+0-9.eE]+)\s*\(\s*[-+0-9.eE]+\s+[-+0-9.eE]+\s+"
                      r"([-+0-9.eE]+)\s*\)\s*\)", text)
    if not rows:
        raise ValueError(f"{u_file}: no velocity table")
    points = [(float(t), float(u)) for t, u in rows]
    windows = [(u0, t0, t1) for (t0, u0), (t1, u1) in zip(points, points[1:])
               if u1 == u0]
    # the last value is held beyond the table (clamp)
    t_last, u_last = points[-1]
    if windows and windows[-1][0] == u_last and windows[-1][2] == t_last:
        windows[-1] = (u_last, windows[-1][1], None)
    else:
        windows.append((u_last, t_last, None))
    return windows


def window_means(t, y, windows, end_time, settle=0.5):
    """Mean and standard deviation of y over the last (1 - settle) of each
    hold window that the run has completed; rows (U, t0, t1, mean, std, n)."""
    out = []
    last_step = t[-1] - t[-2] if len(t) > 1 else 0.0
    for u, t0, t1 in windows:
        t1 = end_time if t1 is None else t1
        # complete when the run got there: Time ends a run within half a
        # step of endTime, and times are written to 8 digits
        if t1 > t[-1] + 0.5 * last_step + 1e-6 * abs(t[-1]) + 1e-9:
            continue
        mask = (t >= t0 + settle * (t1 - t0)) & (t <= t1)
        if mask.sum() >= 2:
            out.append((u, t0, t1, float(y[mask].mean()), float(y[mask].std()),
                        int(mask.sum())))
    return out


def ergun(u, height, voidage, d, rho, mu, sphericity=1.0):
    """Ergun (1952) pressure drop [Pa] over a fixed bed of the given height."""
    ds = sphericity * d
    e = voidage
    return height * (150 * mu * u * (1 - e) ** 2 / (e ** 3 * ds ** 2)
                     + 1.75 * rho * u * u * (1 - e) / (e ** 3 * ds))


def eisfeld_schnitzlein(u, height, voidage, d, rho, mu, column):
    """Fixed-bed pressure drop [Pa] with the wall effect of a column of
    (hydraulic) diameter `column`, Eisfeld & Schnitzlein (2001), spheres:
    psi = K1 A_w^2/Re (1 - e)^2/e^3 + A_w/B_w (1 - e)/e^3, psi = Delta P d
    /(H rho u^2), Re = rho u d/mu, A_w = 1 + 2/(3 (D/d)(1 - e)),
    B_w = (k1 (d/D)^2 + k2)^2, K1 = 154, k1 = 1.15, k2 = 0.87 (their fit
    to 2300 measurements, D/d 1.6-250)."""
    e = voidage
    re = rho * u * d / mu
    a_w = 1 + 2 / (3 * (column / d) * (1 - e))
    b_w = (1.15 * (d / column) ** 2 + 0.87) ** 2
    psi = 154 * a_w ** 2 / re * (1 - e) ** 2 / e ** 3 + a_w / b_w * (1 - e) / e ** 3
    return psi * height * rho * u * u / d


def beetstra_dp(u, height, voidage, d, rho, mu):
    """Fixed-bed pressure drop [Pa] from the drag of random sphere arrays of
    Beetstra, van der Hoef & Kuipers (2007): the bed's particles, each with
    the total force 3 pi mu d U F/(1 - phi), carry the pressure drop,
    Delta P = 18 phi H mu U F/(d^2 (1 - phi)), phi = 1 - voidage."""
    phi = 1 - voidage
    f = references.beetstra(phi, rho * u * d / mu)
    return 18 * phi * height * mu * u * f / (d * d * (1 - phi))


def wen_yu_umf(d, rho_p, rho, mu, g=GRAVITY):
    """Minimum fluidisation velocity of Wen & Yu (1966) [m/s]:
    Re_mf = sqrt(33.7^2 + 0.0408 Ar) - 33.7, Ar = d^3 rho (rho_p - rho) g / mu^2."""
    ar = d ** 3 * rho * (rho_p - rho) * g / mu ** 2
    return (math.sqrt(33.7 ** 2 + 0.0408 * ar) - 33.7) * mu / (rho * d)


def ergun_umf(dp_weight, height, voidage, d, rho, mu, sphericity=1.0):
    """The superficial velocity [m/s] at which Ergun's pressure drop over
    the fixed bed (its own height and voidage) equals dp_weight [Pa], the
    bed's weight per area: the minimum fluidisation velocity of this
    packing, where Wen and Yu's correlation assumes a typical one."""
    a = ergun(1.0, height, voidage, d, rho, 0.0, sphericity)     # the U^2 term
    b = ergun(1.0, height, voidage, d, 0.0, mu, sphericity)      # the U term
    return (-b + math.sqrt(b * b + 4 * a * dp_weight)) / (2 * a)


def fluidisation_velocity(levels, plateau, n_fixed=3):
    """U_mf where the straight line through the origin fitted to the lowest
    n_fixed levels' Delta P meets the plateau (the usual graphical reading);
    levels as returned by window_means."""
    u = np.array([r[0] for r in levels[:n_fixed]])
    dp = np.array([r[3] for r in levels[:n_fixed]])
    # Delta P ~ a U + b U^2 through the origin
    a, b = np.linalg.lstsq(np.stack([u, u * u], 1), dp, rcond=None)[0]
    if abs(b) < 1e-12:
        return plateau / a
    disc = a * a + 4 * b * plateau
    return (-a + math.sqrt(disc)) / (2 * b) if disc >= 0 else float("nan")


def state_times(case, t0, t1):
    """Written times in [t0, t1] with a particle state."""
    times = []
    for p in Path(case).iterdir():
        try:
            t = float(p.name)
        except ValueError:
            continue
        if t0 - 1e-9 <= t <= t1 + 1e-9 and (p / "uniform" / "particleState").is_file():
            times.append(p.name)
    return sorted(times, key=float)


def pooled_states(case, times):
    """Positions, velocities and quaternions of all particles over the times."""
    states = [packing.read_state(case, t) for t in times]
    return {k: np.vstack([s[k] for s in states])
            for k in ("position", "velocity", "quaternion")}


def coarse_drag(case, time, grid, d, rho, mu, ratio=1.9):
    """The drag of the particles of one written time on a coarse grid, the
    paper's eq. (3.4) made dimensionless as F of Beetstra et al.: in each
    coarse cell of about ratio x d (a whole number m of the uniform
    blockMesh cells, grid = (width, n_width, n_height)) with particles,
    the solid fraction phi from ibmVolumeFraction, the fluid's mean
    vertical velocity over its own volume, the particles' mean vertical
    velocity and hydrodynamic force (centres in the cell) give
        F = <F_z>/(3 pi mu d (u_f - u_p)),  Re = rho (1 - phi)|u_f - u_p| d/mu.
    Returns arrays (phi, Re, F, particles per cell) over the cells with a
    particle and a slip above 1 mm/s."""
    width, nx, nz = grid
    dx = width / nx
    m = max(1, round(ratio * d / dx))
    cx, cz = nx // m, nz // m
    eps = read_internal_field(Path(case) / time / "ibmVolumeFraction").reshape(nz, nx, nx)
    uz = read_internal_field(Path(case) / time / "U")[:, 2].reshape(nz, nx, nx)

    def blocks(a):
        return a[:cz * m, :cx * m, :cx * m].reshape(cz, m, cx, m, cx, m).sum(axis=(1, 3, 5))

    phi = blocks(eps) / m**3
    u_f = blocks((1 - eps) * uz) / np.maximum(blocks(1 - eps), 1e-12)
    state = packing.read_state(case, time)
    ijk = np.floor(state["position"][:, ::-1] / (m * dx)).astype(int)   # (k, j, i)
    ok = np.all((ijk >= 0) & (ijk < (cz, cx, cx)), axis=1)
    idx = tuple(ijk[ok].T)
    count = np.zeros_like(phi)
    force = np.zeros_like(phi)
    u_p = np.zeros_like(phi)
    np.add.at(count, idx, 1)
    np.add.at(force, idx, state["hydroForce"][ok, 2])
    np.add.at(u_p, idx, state["velocity"][ok, 2])
    sel = count > 0
    slip = u_f[sel] - u_p[sel] / count[sel]
    keep = np.abs(slip) > 1e-3
    n, slip, p = count[sel][keep], slip[keep], phi[sel][keep]
    f = force[sel][keep] / n / (3 * math.pi * mu * d * slip)
    return p, rho * (1 - p) * np.abs(slip) * d / mu, f, n


def height_histogram(z, top, bin_width):
    """Fractions of particle centres per height bin from 0 to top."""
    edges = np.arange(0.0, top + bin_width, bin_width)
    counts, _ = np.histogram(z, bins=edges)
    return edges, counts / max(1, counts.sum())


def summary_row(case, quantity, value, reference, tolerance):
    """A row of the validation format (error and pass only with a reference)."""
    if reference is None or tolerance is None:
        return [case, quantity, f"{value:.6g}", "", "", "", "n/a"]
    err = 100 * (value / reference - 1)
    return [case, quantity, f"{value:.6g}", f"{reference:.6g}", f"{err:+.2f}",
            f"{tolerance:g}", "pass" if abs(err) <= tolerance else "fail"]


def copy_case(dest, shape="spheres"):
    """tutorials/vollmariBed with one shape case in dest, without run
    results and with the shipped version of every file an earlier Allrun
    edited (FILE.orig); returns the shape case."""
    src_bed = cases.TUTORIALS / "vollmariBed"
    dest = Path(dest)
    dest.mkdir(parents=True)
    for f in ("Allrun.bed", "bedSummary.py"):
        shutil.copy(src_bed / f, dest / f)
    skip = shutil.ignore_patterns("processor*", "log.*", "postProcessing", "packing",
                                  "VTK", "polyMesh", "0")
    src = src_bed / shape

    def ignore(folder, names):
        out = set(skip(folder, names))
        if Path(folder) == src:
            out |= {n for n in names if cases._is_number(n)}
        return out

    case = Path(shutil.copytree(src, dest / shape, ignore=ignore))
    for orig in case.rglob("*.orig"):
        if orig.is_file():
            orig.replace(orig.with_suffix(""))
    return case


def set_schedule(case, points):
    """Replace the distributor's velocity table in 0.orig/U by the
    (time, vertical velocity) points."""
    u = Path(case) / "0.orig" / "U"
    table = " ".join(f"({t:g} (0 0 {v:g}))" for t, v in points)
    text, n = re.subn(r"uniformValue\s+table.*?\)\)\s*\)\s*;",
                      f"uniformValue table ({table});", u.read_text(), flags=re.S)
    if n != 1:
        raise ValueError(f"{u}: no uniformValue table")
    u.write_text(text)


def set_entry(path, key, value):
    """Set a top-level entry `key value;` of a case file by text, keeping
    its #include directives and $ macros (foamDictionary -set would expand
    them); the entry must exist, a value on one line or a dictionary
    without nested braces."""
    path = Path(path)
    value = str(value)
    new = f"{key} {value}" + ("" if value.startswith("{") else ";")
    text, n = re.subn(rf"^{key}\s+(\{{[^}}]*\}}|[^;\n{{]*;)", new, path.read_text(),
                      count=1, flags=re.M)
    if n != 1:
        raise KeyError(f"{path}: no one-line top-level entry {key}")
    path.write_text(text)


def column_split(ranks):
    """(nx, ny) with nx * ny = ranks, as near square as the factors allow:
    the bed's decomposition into vertical columns."""
    ny = max(k for k in range(1, int(ranks ** 0.5) + 1) if ranks % k == 0)
    return ranks // ny, ny


def set_ranks(case, ranks):
    """Decompose the bed case into `ranks` vertical columns (simple, n
    (nx ny 1)): every rank holds a share of the bed at every height, where
    a split across the height would leave the particles on the lowest ranks."""
    nx, ny = column_split(ranks)
    path = Path(case) / "system/decomposeParDict"
    set_entry(path, "numberOfSubdomains", ranks)
    set_entry(path, "simpleCoeffs", f"{{ n ({nx} {ny} 1); delta 0.001; }}")
