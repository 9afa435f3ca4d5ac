"""Readers of superIbmFoam's per-particle series (python/superibm/particles.py)."""

import numpy as np

from superibm.particles import period_mean


def test_a_period_mean_counts_each_phase_once():
    # Four steps per period, times rounded as OpenFOAM writes them; a
    # window closed at both ends would hold the phase at t_end twice
    pattern = np.array([1.62, 1.77, 1.80, 1.80])
    dt = 1.0 / 32
    k = np.arange(1, 289)
    t = np.round(k * dt, 8)
    y = pattern[k % 4]
    for t_end in (9.0, 8.96875, 5.0):
        assert abs(period_mean(t, y, t_end, 8 * dt) - pattern.mean()) < 1e-12


def test_a_period_mean_takes_only_the_window():
    t = np.arange(0.0, 10.0, 0.5) + 0.5
    y = np.where(t > 8.0, 1.0, 100.0)
    assert period_mean(t, y, 10.0, 2.0) == 1.0
