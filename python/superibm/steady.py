"""The steady path for fixed bodies: stop a run once the drag has settled.

Criterion (the same as the `steadyState { tolerance; window; }` entry of
constant/particleProperties): over the last `window` convective times d/U,
(max - min)/|mean| of every particle's C_D is below `tolerance`.

Until superIbmFoam reads that entry itself, `run_to_steady` runs the solver
with runTimeModifiable on, watches postProcessing/particles/*/*.dat and,
when the criterion holds, sets `stopAt writeNow` in system/controlDict: the
solver writes the current time and ends.  When the solver has the entry
(see singleparticle.solver_has_steady_state) it stops by itself and the
monitor only watches.
"""

import os
import re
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


def set_stop_now(case):
    ctrl = Path(case) / "system/controlDict"
    text = ctrl.read_text()
    text = re.sub(r"^(\s*)stopAt\s+[^;]*;", r"\1stopAt          writeNow;", text,
                  count=1, flags=re.M)
    ctrl.write_text(text)


def run_to_steady(case, t_conv, window, tolerance, app="superIbmFoam",
                  log="log.superIbmFoam", poll=2.0, monitor=True):
    """Run `app` in case (serial, niced).  With monitor, stop it through
    controlDict once every particle's C_D is steady.  Returns a dict:
    wall time [s], whether the criterion was met, and when."""
    case = Path(case)
    start = time.time()
    stopped_at = None
    # OpenFOAM sees a file as modified only when its time stamp moved by
    # more than fileModificationSkew (10 s): date controlDict back, so an
    # edit early in a short run is not missed
    ctrl = case / "system/controlDict"
    os.utime(ctrl, (start - 60, start - 60))
    with open(case / log, "w") as f:
        proc = subprocess.Popen(["nice", "-n", "10", app], cwd=case, env=foam_env(),
                                stdout=f, stderr=subprocess.STDOUT,
                                stdin=subprocess.DEVNULL)
        while proc.poll() is None:
            time.sleep(poll)
            if not monitor or stopped_at is not None:
                continue
            series = _series(case)
            if series and all(is_steady(t, cd, window * t_conv, tolerance)
                              for t, cd in series.values()):
                stopped_at = max(t[-1] for t, _ in series.values())
                set_stop_now(case)
        rc = proc.wait()
    wall = time.time() - start
    if rc != 0:
        tail = "".join((case / log).read_text().splitlines(True)[-30:])
        raise RuntimeError(f"{app} failed in {case}:\n{tail}")
    series = _series(case)
    steady = bool(series) and all(is_steady(t, cd, window * t_conv, tolerance)
                                  for t, cd in series.values())
    return {"wall_time": wall, "steady": steady, "monitor_stop": stopped_at}
