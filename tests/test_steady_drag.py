"""The estimate of the steadyDrag stop on its own (Test-steadyDrag): the
closed form of a geometric decay, and the same numbers as steady.py's
estimate, which checks written series against the same criterion."""

import subprocess

import numpy as np
import pytest

from superibm import cases, steady


def solver_estimate(t, cd, window):
    text = f"{window!r}\n" + "".join(f"{a!r} {b!r}\n" for a, b in zip(t, cd))
    out = subprocess.run(["Test-steadyDrag"], input=text, capture_output=True, text=True,
                         env=cases.foam_env(), check=True).stdout.split()
    return float(out[0]), float(out[1])


def windowed(means, window, per_window=5):
    """Samples over three windows ending at t = 3 window, constant within
    each window (oldest mean first)."""
    t = np.arange(1, 3 * per_window + 1) * window / per_window
    age = t[-1] - t
    k = 2 - np.minimum((age / window).astype(int), 2)
    return t, np.asarray(means, dtype=float)[k]


@pytest.mark.parametrize("ratio", [0.2, 0.5, 0.8])
def test_remaining_change_of_a_geometric_decay(ratio):
    """Window means 1 + A r^k (k = 0, 1, 2): the change still to come is the
    distance of the last mean from the limit 1, A r^2, relative to the last
    mean; the range within a constant window is 0."""
    a, window = 0.01, 0.7
    t, cd = windowed([1 + a * ratio**k for k in range(3)], window)
    rng, remaining = solver_estimate(t, cd, window)
    assert rng == 0
    assert remaining == pytest.approx(a * ratio**2 / (1 + a * ratio**2), rel=1e-12)


def test_a_turning_point_counts_its_larger_change():
    t, cd = windowed([1.0, 1.02, 1.01], 1.0)
    assert solver_estimate(t, cd, 1.0)[1] == pytest.approx(0.02 / 1.01, rel=1e-12)


def test_too_short_a_series_is_not_judged():
    t, cd = windowed([1.0, 1.0, 1.0], 1.0)
    rng, remaining = solver_estimate(t[5:], cd[5:], 1.0)   # no sample 2 windows back
    assert rng == remaining == 1e15     # OpenFOAM's GREAT: never below a tolerance


def test_the_solver_and_python_agree_on_noisy_series():
    rng = np.random.default_rng(7)
    for _ in range(5):
        t = np.cumsum(rng.uniform(0.05, 0.15, 90))
        cd = 2 + 0.3 * np.exp(-t / 3) * np.cos(2 * t) + 1e-4 * rng.standard_normal(t.size)
        window = (t[-1] - t[0]) / 3.5
        ours = solver_estimate(t, cd, window)
        theirs = steady.estimate(t, cd, window)
        assert ours == pytest.approx(theirs, rel=1e-12)
