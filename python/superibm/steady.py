"""The steady path for fixed bodies: stop a run once the drag has settled.

Criterion (that of the `steadyDrag` condition of a runTimeControl
function object in system/controlDict, on which superIbmFoam itself writes
and ends; `estimate` here and steadyDrag::estimateSteady there are the same
computation): with W = `window` convective times d/U, for every particle

  - the range (max - min)/|mean| of C_D over the last W, and
  - the change of C_D still to come, relative to |mean|, estimated from
    the sample means m0, m1, m2 of C_D over the last three windows W:
    with d1 = m1 - m0 and d2 = m2 - m1 of one sign and |d2| < |d1| the sum
    of the geometric series |d2| q/(1 - q), q = d2/d1; ten more changes
    like the last, 10 |d2|, if they do not shrink; max(|d1|, |d2|) after a
    turning point or an oscillation,

are both below `tolerance`.  The range alone fires too early on a slowly
decaying mode (SIMPLE-C at low Re: C_D still moving 0.1 % per 100
iterations) and at a turning point of C_D (two modes of opposite sign).
`run_to_steady` runs the solver and checks the criterion on the time
series it wrote.  (With iterationExtrapolation the solver also starts its
windows again after a jump that moved C_D by more than half the tolerance;
the written series does not mark jumps, so there the solver's own stop,
read from its log, is the one that counts.)
"""

import subprocess
import time
from pathlib import Path

import numpy as np

from .cases import cpu_seconds, foam_env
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


def estimate(t, cd, window):
    """(range, remaining) of cd at its last sample as the module docstring
    defines them, or None when the series spans less than three windows."""
    t = np.asarray(t, dtype=float)
    cd = np.asarray(cd, dtype=float)
    if t.size < 3 or t[-1] - t[0] < 3 * window:
        return None
    age = t[-1] - t
    keep = age < 3 * window
    w = 2 - np.minimum((age[keep] / window).astype(int), 2)   # 0 oldest, 2 newest
    y = cd[keep]
    if not all(np.any(w == k) for k in (0, 1)) or np.sum(w == 2) < 2:
        return None
    m0, m1, m2 = (y[w == k].mean() for k in (0, 1, 2))
    scale = max(abs(m2), 1e-300)
    last = y[w == 2]
    rng = (last.max() - last.min()) / scale
    d1, d2 = m1 - m0, m2 - m1
    if d1 * d2 > 0:
        q = d2 / d1
        remaining = abs(d2) * (q / (1 - q) if q < 10 / 11 else 10) / scale
    else:
        remaining = max(abs(d1), abs(d2)) / scale
    return float(rng), float(remaining)


def is_steady(t, cd, window, tolerance):
    e = estimate(t, cd, window)
    return e is not None and e[0] < tolerance and e[1] < tolerance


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
    """Run `app` in case (serial, niced).  Returns a dict: wall-clock and
    CPU time [s] and whether every particle's C_D met the criterion at the
    end."""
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
    # the solver's own stop decides when it ran; the same criterion on the
    # written series otherwise (a run without the steadyDrag condition)
    stopped = "steadyDrag: steady at" in (case / log).read_text()
    steady = stopped or (bool(series) and all(is_steady(t, cd, window * t_conv, tolerance)
                                              for t, cd in series.values()))
    return {"wall_time": wall, "cpu_time": cpu_seconds(case, log), "steady": steady}
