"""Read superIbmFoam's per-particle time series (postProcessing/particles)."""

from pathlib import Path

import numpy as np

from .foamio import read_table


def particle_series(case, name):
    """All time series of particle `name` (restarts concatenated, later start
    times overriding), as a dict column -> numpy array."""
    files = sorted((Path(case) / "postProcessing" / "particles").glob(f"*/{name}.dat"),
                   key=lambda p: float(p.parent.name))
    if not files:
        raise FileNotFoundError(f"{case}: no postProcessing/particles/*/{name}.dat")
    columns, data = None, None
    for f in files:
        cols, d = read_table(f)
        d = np.atleast_2d(d)
        if data is not None:
            data = data[data[:, 0] < d[0, 0]]
            data = np.vstack([data, d])
        else:
            columns, data = cols, d
    return {c: data[:, k] for k, c in enumerate(columns)}


def steady_value(t, y, window=0.1):
    """Mean of y over the last `window` fraction of the time span and its
    relative drift per unit time there (for a steadiness check)."""
    t = np.asarray(t)
    y = np.asarray(y)
    sel = t >= t[-1] - window * (t[-1] - t[0])
    mean = float(y[sel].mean())
    slope = np.polyfit(t[sel], y[sel], 1)[0] if sel.sum() > 2 else 0.0
    return mean, float(abs(slope) / max(abs(mean), 1e-300))


def period_mean(t, y, t_end, span):
    """Mean of y over the samples in (t_end - span, t_end], times matched
    to within half a step: for a series written every step and a span of
    whole periods, each phase of the period counts once."""
    t = np.asarray(t, dtype=float)
    y = np.asarray(y, dtype=float)
    half_step = 0.5 * float(np.median(np.diff(t)))
    sel = (t > t_end - span + half_step) & (t <= t_end + half_step)
    return float(y[sel].mean())
