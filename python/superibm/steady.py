"""The steady path for fixed bodies: stop a run once the drag has settled.

Criterion (that of the `steadyState { tolerance; window; }` entry of
constant/particleProperties, on which superIbmFoam itself writes and ends):
over the last `window` convective times d/U, (max - min)/|mean| of every
particle's C_D is below `tolerance`.  `run_to_steady` runs the solver and
checks the criterion on the time series it wrote.
"""

import subprocess
import time
from pathlib import Path

import numpy as np

from .cases import foam_env
from .foamio import read_table


def window_spread(t, cd, window):
    """(max - min)/|mean| of cd over t >= t[-1] - window, or None when the
    series is shorter than the window or has fewer than 3 samples in it."""
    t = np.asarray(t, dtype=float)
    cd = np.asarray(cd, dtype=float)
    if t.size < 3 or t[-1] - t[0] < window:
        return None
    sel = t >= t[-1] - window
    if sel.sum() < 3:
        return None
    y = cd[sel]
    mean = abs(y.mean())
    if mean == 0:
        return None
    return float((y.max() - y.min()) / mean)


def is_steady(t, cd, window, tolerance):
    s = window_spread(t, cd, window)
    return s is not None and s < tolerance


def _series(case):
    """{particle: (t, cd)} of the latest time series of every particle."""
    out = {}
    for f in sorted((Path(case) / "postProcessing/particles").glob("*/*.dat"),
                    key=lambda p: float(p.parent.name)):
        try:
            cols, data = read_table(f)
        except ValueError:  # a line being written
            continue
        data = np.atleast_2d(data)
        if data.size == 0 or cols is None:
            continue
        out[f.stem] = (data[:, cols.index("Time")], data[:, cols.index("Cd")])
    return out


def run_to_steady(case, t_conv, window, tolerance, app="superIbmFoam",
                  log="log.superIbmFoam"):
    """Run `app` in case (serial, niced).  Returns a dict: wall time [s] and
    whether every particle's C_D met the criterion at the end."""
    case = Path(case)
    start = time.time()
    with open(case / log, "w") as f:
        rc = subprocess.run(["nice", "-n", "10", app], cwd=case, env=foam_env(),
                            stdout=f, stderr=subprocess.STDOUT,
                            stdin=subprocess.DEVNULL).returncode
    wall = time.time() - start
    if rc != 0:
        tail = "".join((case / log).read_text().splitlines(True)[-30:])
        raise RuntimeError(f"{app} failed in {case}:\n{tail}")
    series = _series(case)
    steady = bool(series) and all(is_steady(t, cd, window * t_conv, tolerance)
                                  for t, cd in series.values())
    return {"wall_time": wall, "steady": steady}
