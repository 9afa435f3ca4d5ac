"""Pressure drop against the superficial velocity, bed height and (for
cylinders) orientation of a Vollmari bed run, against Ergun, the bed's weight
and Wen-Yu, and the drag on a coarse grid against BVK and Di Felice. Writes
<case>/postProcessing/bed/summary.csv (validation format), levels.csv,
heights.csv, orientation.csv, drag.csv and PNG plots.
Usage: python bedSummary.py <case>"""

import csv
import functools
import os
import subprocess
import sys
from pathlib import Path

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

sys.path.insert(0, str(Path(os.environ.get("SUPERIBMFOAM_DIR",
                                           Path(__file__).resolve().parents[2])) / "python"))
from superibm import bed, cases, packing, references  # noqa: E402

RHO_F, MU = 1.2, 1.8e-5
#- Tolerances [%] of the summary rows
FIXED_BED_TOL, PLATEAU_TOL, UMF_TOL = 15, 5, 20
#- Sphericity of the d 6.1 mm, L 6.2 mm cylinder
SPHERICITY_CYLINDER = 0.874


def entry(case, file, key):
    return cases.get_entry(Path(case) / file, key)


def particle_shape(case):
    """(half lengths, eps1, eps2, density, name) of the inserted particles."""
    props = "constant/particleProperties"
    name = subprocess.run(["foamDictionary", props, "-entry", "insertion", "-keywords"],
                          cwd=case, check=True, capture_output=True,
                          text=True).stdout.split()[0]
    tmpl = f"insertion/{name}/particle"
    material = entry(case, props, f"{tmpl}/material")
    density = float(entry(case, props, f"materials/{material}/density"))
    if entry(case, props, f"{tmpl}/shape") == "sphere":
        r = 0.5 * float(entry(case, props, f"{tmpl}/diameter"))
        return (r, r, r), 1.0, 1.0, density, "spheres"
    half = tuple(float(v) for v in entry(case, props, f"{tmpl}/halfLengths").strip("()").split())
    return (half, float(entry(case, props, f"{tmpl}/epsilon1")),
            float(entry(case, props, f"{tmpl}/epsilon2")), density, "cylinders")


def fixed_bed(case, shape, width):
    """Height (half-fraction surface) and mean voidage of the packed bed."""
    half, e1, e2 = shape[:3]
    state = packing.read_state(case, "0")
    s = packing.bed_summary(state["position"], state["quaternion"], (half, e1, e2),
                            (0, 0, 0), (width, width, 0.41))
    volume = len(state["position"]) * packing.particle_volume(half, e1, e2)
    return s["height_half"], 1 - volume / (width * width * s["height_half"]), s["d_eq"]


@functools.lru_cache(maxsize=None)
def late_states(case, t0, t1):
    """The written times of the second half of the window [t0, t1] and the
    particles pooled over them (None without a time); read once for the
    rows and histograms that use the same window."""
    times = bed.state_times(case, t0 + 0.5 * (t1 - t0), t1)
    return times, (bed.pooled_states(case, times) if times else None)


def tap_fraction(case, level):
    """Fraction of the particles whose centre lies below the upper tap,
    pooled over the written states of the second half of the level
    (u, t0, t1, ...); None without states there."""
    tap = float(entry(case, "system/bedParameters", "tapHeight"))
    _, pooled = late_states(case, level[1], level[2])
    if pooled is None:
        return None
    return float((pooled["position"][:, 2] < tap).mean())


def plot_pressure(out, t, dp, levels, weight, ergun_fn, below=None):
    """ΔP(t) and ΔP(U); below: (U, weight per area of the particles below
    the upper tap) of the top level, if known."""
    fig, ax = plt.subplots(1, 2, figsize=(10, 4))
    ax[0].plot(t, dp, lw=0.6)
    ax[0].axhline(weight, color="k", ls="--", label="weight / area")
    ax[0].set(xlabel="t [s]", ylabel="ΔP [Pa]", title="pressure drop")
    ax[0].legend()
    u = np.array([r[0] for r in levels])
    ax[1].errorbar(u, [r[3] for r in levels], yerr=[r[4] for r in levels], fmt="o",
                   label="superIbmFoam")
    uu = np.linspace(0, max(1.6, u.max() if len(u) else 1.6), 100)
    ax[1].plot(uu, np.minimum(ergun_fn(uu), 1e9), label="Ergun (bed's voidage)")
    ax[1].axhline(weight, color="k", ls="--", label="weight / area")
    if below is not None:
        ax[1].plot([below[0]], [below[1]], "k_", ms=18, mew=2,
                   label="weight / area below the tap")
    ax[1].set(xlabel="U [m/s]", ylabel="ΔP [Pa]", ylim=(0, 1.7 * weight),
              title="ΔP(U), mean of each step's second half")
    ax[1].legend(loc="upper left", fontsize=8)
    fig.tight_layout()
    fig.savefig(out / "pressure.png", dpi=110)
    plt.close(fig)


def plot_snapshot(out, case, time, width):
    s = packing.read_state(case, time)
    x, z, w = s["position"][:, 0], s["position"][:, 2], s["velocity"][:, 2]
    fig, ax = plt.subplots(figsize=(3.2, 8))
    lim = max(0.05, np.abs(w).max())
    sc = ax.scatter(x, z, c=w, cmap="coolwarm", vmin=-lim, vmax=lim, s=8)
    ax.set(xlim=(0, width), ylim=(0, 0.4), aspect="equal", xlabel="x [m]",
           ylabel="z [m]", title=f"t = {float(time):.3g} s")
    fig.colorbar(sc, label="u_z [m/s]")
    fig.tight_layout()
    fig.savefig(out / "snapshot.png", dpi=110)
    plt.close(fig)


def drag_laws(kind):
    """The drag laws of the paper's fig. 16 as F(phi, Re): BVK (spheres) and
    Di Felice's voidage function on Ganser's and Hoelzer-Sommerfeld's C_D.
    For the cylinders' random orientations the mean projected area of a
    convex body (a quarter of its surface, Cauchy) makes the crosswise and
    lengthwise sphericities equal to the sphericity.  The cylinders also get
    the superquadric array law fitted to the fixed random arrays
    (references.superquadric_array_drag) at isotropic orientations; its
    sphericity range holds this bed's cylinders, its aspect ratios (1.5-2)
    do not (theirs is 1)."""
    psi = 1.0 if kind == "spheres" else SPHERICITY_CYLINDER
    laws = {
        "BVK": references.beetstra,
        "DiFelice-Ganser": lambda p, re: references.di_felice_ganser(p, re, psi),
        "DiFelice-HolzerSommerfeld":
            lambda p, re: references.di_felice_holzer_sommerfeld(p, re, psi, psi, psi),
    }
    if kind != "spheres":
        laws["ArrayLaw"] = lambda p, re: references.superquadric_array_drag(p, re, psi, 2 / 3)
    return laws


def drag_table(case, levels, grid, d_eq, kind):
    """Per velocity step (states of its second half) and solid-fraction bin
    of 0.1: the coarse-grid drag F of the particles (bed.coarse_drag)
    against the laws at the bin's mean phi and Re."""
    laws = drag_laws(kind)
    table = []
    for u, t0, t1 in (r[:3] for r in levels):
        samples = [bed.coarse_drag(case, t, grid, d_eq, RHO_F, MU)
                   for t in bed.state_times(case, t0 + 0.5 * (t1 - t0), t1)]
        if not samples:
            continue
        phi, re, f, _ = (np.concatenate(a) for a in zip(*samples))
        for lo in np.arange(0.0, 0.7, 0.1):
            sel = (phi >= lo) & (phi < lo + 0.1) & (re > 0.1)
            if sel.sum() < 3:
                continue
            p, r = phi[sel].mean(), re[sel].mean()
            table.append([u, lo, lo + 0.1, int(sel.sum()), p, r, f[sel].mean(), f[sel].std()]
                         + [law(p, r) for law in laws.values()])
    return ["U", "phi_low", "phi_high", "cells", "phi", "Re", "F_DNS", "F_DNS_std"] \
        + [f"F_{k}" for k in laws], table


def plot_drag(out, header, table):
    fig, ax = plt.subplots(figsize=(6, 4))
    rows = np.array(table, dtype=float)
    sc = ax.scatter(rows[:, 4], rows[:, 6], c=rows[:, 0], cmap="viridis", label="superIbmFoam")
    for j, name in enumerate(header[8:], start=8):
        ax.plot(rows[:, 4], rows[:, j], ".", label=name[2:])
    ax.set(xlabel="solid fraction φ (coarse cell)", ylabel="F", yscale="log",
           title="drag on a coarse grid (cells ≈ 1.9 d)")
    fig.colorbar(sc, label="U [m/s]")
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(out / "drag.png", dpi=110)
    plt.close(fig)


def main(case):
    case = Path(case).resolve()
    out = case / "postProcessing" / "bed"
    out.mkdir(parents=True, exist_ok=True)
    half, e1, e2, rho_p, kind = particle_shape(case)
    width = float(entry(case, "system/bedParameters", "width"))
    area = width * width
    end_time = float(entry(case, "system/controlDict", "endTime"))

    series = bed.bed_series(case)
    mass = series["mass"][0]
    weight = mass * bed.GRAVITY / area
    net_weight = series["netWeight"][0] / area
    height, voidage, d_eq = fixed_bed(case, (half, e1, e2), width)
    sphericity = 1.0 if kind == "spheres" else SPHERICITY_CYLINDER
    ergun_fn = lambda u: bed.ergun(u, height, voidage, d_eq, RHO_F, MU, sphericity)  # noqa: E731

    t, dp = bed.pressure_drop(case, RHO_F)
    windows = bed.velocity_schedule(case / "0" / "U")
    levels = bed.window_means(t, dp, windows, end_time)
    u_mf_ref = bed.wen_yu_umf(d_eq, rho_p, RHO_F, MU)

    below_tap = None
    rows = [["case", "quantity", "value", "reference", "error_percent",
             "tolerance_percent", "pass"]]
    name = f"vollmariBed-{kind}"
    rows.append(bed.summary_row(name, "bed height packed [m]", height, None, None))
    rows.append(bed.summary_row(name, "voidage packed", voidage, None, None))
    # A level is fluidised when the bed has expanded (its mean particle
    # height 5 % above the packed bed's), fixed when it has not moved (1 %)
    heights = {r[0]: r[3] for r in bed.window_means(series["time"], series["zMean"],
                                                      windows, end_time)}
    z0 = series["zMean"][0]
    fixed = [r for r in levels if heights[r[0]] < 1.01 * z0]
    fluidised = [r for r in levels if heights[r[0]] > 1.05 * z0]
    with open(out / "levels.csv", "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["U", "t_start", "t_end", "dP_mean", "dP_std", "samples", "ergun",
                    "weight_per_area", "mean_height"])
        for u, t0, t1, m, sd, n in levels:
            w.writerow([u, t0, t1, f"{m:.5g}", f"{sd:.3g}", n, f"{ergun_fn(u):.5g}",
                        f"{weight:.5g}", f"{heights[u]:.4g}"])
    for u, t0, t1, m, sd, n in fixed:
        rows.append(bed.summary_row(name, f"dP fixed bed U {u:g} [Pa] vs Ergun", m,
                                    ergun_fn(u), FIXED_BED_TOL))
    if fluidised:
        top = fluidised[-1]
        rows.append(bed.summary_row(name, f"dP plateau U {top[0]:g} [Pa] vs weight/area",
                                    top[3], weight, PLATEAU_TOL))
        rows.append(bed.summary_row(name, f"dP plateau U {top[0]:g} [Pa] vs weight less "
                                    "buoyancy", top[3], net_weight, PLATEAU_TOL))
        # The taps weigh only the particles between them: in a column a few
        # d wide the slugs carry a part of the bed above the upper tap
        below = tap_fraction(case, top)
        if below is not None:
            below_tap = (top[0], below * weight)
            rows.append(bed.summary_row(name, f"dP plateau U {top[0]:g} [Pa] vs weight/area "
                                        "below the tap", top[3], below * weight,
                                        PLATEAU_TOL))
        if len(fixed) >= 2:
            u_mf = bed.fluidisation_velocity(fixed, top[3])
            rows.append(bed.summary_row(name, "U_mf [m/s] vs Wen-Yu", u_mf, u_mf_ref,
                                        UMF_TOL))
            # Wen and Yu assume a typical packing; Ergun's balance of the
            # net weight takes this bed's own height and voidage
            rows.append(bed.summary_row(
                name, "U_mf [m/s] vs Ergun at the packed voidage", u_mf,
                bed.ergun_umf(net_weight, height, voidage, d_eq, RHO_F, MU, sphericity),
                UMF_TOL))
    # Heights and orientations over the second half of the last completed window
    if levels:
        u, t0, t1 = levels[-1][:3]
        times, pooled = late_states(case, t0, t1)
        if times:
            z = pooled["position"][:, 2]
            rows.append(bed.summary_row(name, f"mean particle height U {u:g} [m]",
                                        float(z.mean()), None, None))
            rows.append(bed.summary_row(name, f"95th percentile height U {u:g} [m]",
                                        float(np.percentile(z, 95)), None, None))
            edges, frac = bed.height_histogram(z, 0.4, 0.01)
            np.savetxt(out / "heights.csv", np.column_stack([edges[:-1], edges[1:], frac]),
                       delimiter=",", header="z_low,z_high,fraction", comments="")
            if kind == "cylinders":
                edges, counts, frac = packing.orientation_histogram(pooled["quaternion"])
                np.savetxt(out / "orientation.csv",
                           np.column_stack([edges[:-1], edges[1:], frac,
                                            packing.isotropic_histogram()]),
                           delimiter=",", header="deg_low,deg_high,fraction,isotropic",
                           comments="")
            plot_snapshot(out, case, times[-1], width)
    grid = (width, int(entry(case, "system/bedParameters", "nWidth")),
            int(entry(case, "system/bedParameters", "nHeight")))
    header, table = drag_table(case, levels, grid, d_eq, kind)
    if table:
        with open(out / "drag.csv", "w", newline="") as f:
            w = csv.writer(f)
            w.writerow(header)
            w.writerows([[f"{v:.5g}" for v in r] for r in table])
        plot_drag(out, header, table)
        for u in sorted({r[0] for r in table}):
            sel = [r for r in table if r[0] == u]
            ratio = sum(r[3] * r[6] for r in sel) / sum(r[3] * r[8] for r in sel)
            rows.append(bed.summary_row(name, f"coarse-grid drag / BVK U {u:g}", ratio,
                                        None, None))
    with open(out / "summary.csv", "w", newline="") as f:
        csv.writer(f).writerows(rows)
    plot_pressure(out, t, dp, levels, weight, ergun_fn, below_tap)

    fig, ax = plt.subplots(figsize=(6, 3.5))
    ax.plot(series["time"], series["zMean"], label="mean")
    ax.plot(series["time"], series["z95"], label="95th percentile")
    ax.set(xlabel="t [s]", ylabel="particle height [m]", title="bed height")
    ax.legend()
    fig.tight_layout()
    fig.savefig(out / "height.png", dpi=110)
    plt.close(fig)

    for r in rows[1:]:
        print(f"{r[1]}: {r[2]}" + (f" (reference {r[3]}, {r[4]} %, {r[6]})" if r[3] else ""))
    print(f"Wen-Yu U_mf {u_mf_ref:.3g} m/s; largest overlap "
          f"{series['maxOverlap'].max():.3g} of the smallest half-length")


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else ".")
