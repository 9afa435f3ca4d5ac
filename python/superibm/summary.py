"""One-line summary of a single-sphere run: steady C_D next to the
Clift-Grace-Weber value.  Usage: python -m superibm.summary CASE [PARTICLE]"""

import re
import sys
from pathlib import Path

from .particles import particle_series, steady_value
from .references import clift_grace_weber


def entry(path, key):
    """A scalar entry of an OpenFOAM dictionary (first match, comments off)."""
    text = re.sub(r"//[^\n]*", "", Path(path).read_text())
    m = re.search(rf"\b{key}\s+([-+0-9.eE]+)\s*;", text)
    if m is None:
        raise KeyError(f"{path}: no entry {key}")
    return float(m.group(1))


def sphere_summary(case, particle="sphere"):
    case = Path(case).resolve()
    nu = entry(case / "constant/transportProperties", "nu")
    props = case / "constant/particleProperties"
    u_ref = entry(props, "Uref")
    d = entry(props, "diameter")
    re_p = u_ref * d / nu
    s = particle_series(case, particle)
    cd, drift = steady_value(s["Time"], s["Cd"])
    ref = clift_grace_weber(re_p)
    err = 100 * (cd / ref - 1)
    return (f"{case.name}: Re = {re_p:.4g}, C_D = {cd:.4f} (mean of the last 10 % of "
            f"t = {s['Time'][-1]:.4g} s; relative drift {drift:.1e}/s), "
            f"Clift-Grace-Weber {ref:.4f}, error {err:+.2f} %")


if __name__ == "__main__":
    print(sphere_summary(*sys.argv[1:]))
