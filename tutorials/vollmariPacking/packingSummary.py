"""Bed height, core packing fraction and (for non-spheres) the orientation
histogram of a packed bed from superDEMFoam, as CSV and PNG in
<case>/postProcessing/packing/. Usage: python packingSummary.py <case>"""

import csv
import subprocess
import sys
from pathlib import Path

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "python"))
from superibm import packing  # noqa: E402


def entry(case, key):
    out = subprocess.run(["foamDictionary", "constant/particleProperties", "-entry", key,
                          "-value"], cwd=case, check=True, capture_output=True, text=True)
    return out.stdout.strip()


def numbers(text):
    return [float(v) for v in text.strip("()").split()]


def main(case):
    case = Path(case)
    name = subprocess.run(["foamDictionary", "constant/particleProperties", "-entry",
                           "insertion", "-keywords"], cwd=case, check=True,
                          capture_output=True, text=True).stdout.split()[0]
    tmpl = f"insertion/{name}/particle"
    if entry(case, f"{tmpl}/shape") == "sphere":
        r = 0.5 * float(entry(case, f"{tmpl}/diameter"))
        shape = ((r, r, r), 1.0, 1.0)
    else:
        shape = (tuple(numbers(entry(case, f"{tmpl}/halfLengths"))),
                 float(entry(case, f"{tmpl}/epsilon1")), float(entry(case, f"{tmpl}/epsilon2")))
    lo = numbers(entry(case, "walls/bed/min"))
    hi = numbers(entry(case, "walls/bed/max"))

    time = packing.latest_time(case)
    state = packing.read_state(case, time)
    res = packing.bed_summary(state["position"], state["quaternion"], shape, lo, hi)
    speed = np.linalg.norm(state["velocity"], axis=1)

    out = case / "postProcessing" / "packing"
    out.mkdir(parents=True, exist_ok=True)
    rows = [
        ("time", time),
        ("particles", len(state["names"])),
        ("bed_height_half_m", f"{res['height_half']:.5f}"),
        ("bed_height_top_m", f"{res['height_top']:.5f}"),
        ("packing_fraction_core", f"{res['phi_core']:.4f}"),
        ("volume_equivalent_diameter_m", f"{res['d_eq']:.5f}"),
        ("max_speed_m_per_s", f"{speed.max():.3g}"),
        ("particles_outside_box", int(np.sum(np.any((state["position"] < lo) |
                                                     (state["position"] > hi), axis=1)))),
    ]
    with open(out / "summary.csv", "w", newline="") as f:
        csv.writer(f).writerows([("quantity", "value")] + rows)
    np.savetxt(out / "profile.csv", np.c_[res["profile_z"], res["profile_phi"]],
               delimiter=",", header="z_m,solid_fraction", comments="", fmt="%.6g")

    spherical = shape[0][0] == shape[0][1] == shape[0][2] and shape[1] == shape[2] == 1
    nplots = 1 if spherical else 2
    fig, axs = plt.subplots(1, nplots, figsize=(5 * nplots, 4), squeeze=False)
    ax = axs[0][0]
    ax.plot(res["profile_phi"], res["profile_z"] * 1e3)
    ax.axhline(res["height_half"] * 1e3, ls="--", c="k", lw=0.8)
    ax.set_xlabel("horizontally averaged solid fraction")
    ax.set_ylabel("z [mm]")
    ax.set_ylim(0, 1.3e3 * res["height_top"])
    ax.set_title(f"{case.resolve().name}: H = {res['height_half']*1e3:.1f} mm, "
                 f"phi core = {res['phi_core']:.3f}")
    if not spherical:
        edges, counts, frac = packing.orientation_histogram(state["quaternion"])
        iso = packing.isotropic_histogram()
        with open(out / "orientation.csv", "w", newline="") as f:
            w = csv.writer(f)
            w.writerow(("angle_from_deg", "angle_to_deg", "count", "fraction",
                        "isotropic_fraction"))
            for k in range(len(counts)):
                w.writerow((int(edges[k]), int(edges[k + 1]), int(counts[k]),
                            f"{frac[k]:.4f}", f"{iso[k]:.4f}"))
        ax = axs[0][1]
        mid = 0.5 * (edges[1:] + edges[:-1])
        ax.bar(mid, frac, width=9, label="packed bed")
        ax.plot(mid, iso, "k.--", label="isotropic")
        ax.set_xlabel("axis angle to the horizontal [deg] (0 = lying)")
        ax.set_ylabel("fraction of particles")
        ax.set_xticks(edges)
        ax.legend()
        rows.append(("orientation_fractions_10deg", " ".join(f"{v:.3f}" for v in frac)))
    fig.tight_layout()
    fig.savefig(out / "packing.png", dpi=120)
    for k, v in rows:
        print(f"{k:32s} {v}")


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else ".")
