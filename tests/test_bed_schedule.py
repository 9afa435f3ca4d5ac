"""The velocity schedule of a bed's distributor, the means over its hold
windows and the function objects' series of restarted runs
(python/superibm/bed.py), on hand-made inputs and the shipped schedules."""

import numpy as np

from superibm import bed, cases, summary

U_TABLE = """
    distributor
    {
        type            uniformFixedValue;
        uniformValue    table       // comment (0 (0 0 9))
        (
            (0      (0 0 0.2))
            (0.15   (0 0 0.2))  (0.165 (0 0 0.4))
            (0.3    (0 0 0.4))  (0.315 (0 0 0.6))
        );
    }
"""


def test_schedule_is_the_runs_of_equal_velocity(tmp_path):
    """Each run of equal velocities is a window, the last one open-ended;
    a table inside a comment is not read."""
    u_file = tmp_path / "U"
    u_file.write_text(U_TABLE)
    assert bed.velocity_schedule(u_file) == [(0.2, 0.0, 0.15), (0.4, 0.165, 0.3),
                                             (0.6, 0.315, None)]


def test_window_means_of_a_run_that_ended_within_half_a_step():
    """OpenFOAM ends a run with adjustable steps up to half a step before
    endTime: the last window counts then, but not when the run stopped a
    step or more before its end. Means are over the second half."""
    windows = [(0.2, 0.0, 0.15), (0.4, 0.165, 0.3), (0.6, 0.315, None)]
    t = np.linspace(0.0, 0.4996 - 0.05, 451)        # steps of ~1e-3, 0.4 short of 0.45
    y = np.where(t < 0.16, 1.0, np.where(t < 0.31, 2.0, 3.0)) + 0.1 * (t > 0.4)
    rows = bed.window_means(t, y, windows, end_time=0.45)
    assert [r[0] for r in rows] == [0.2, 0.4, 0.6]
    assert rows[0][3] == 1.0 and rows[1][3] == 2.0
    second_half = t[(t >= 0.3825) & (t <= 0.45)]
    assert abs(rows[2][3] - (3.0 + 0.1 * np.mean(second_half > 0.4))) < 1e-12
    short = t[:-1]                                    # 1.4 steps before the end
    assert [r[0] for r in bed.window_means(short, y[:-1], windows, 0.45)] == [0.2, 0.4]


def test_ranks_split_the_column_into_near_square_columns(tmp_path):
    """N ranks become nx x ny vertical columns with nx ny = N, nx/ny as
    near 1 as N's factors allow and no cut across the height."""
    assert [bed.column_split(n) for n in (1, 2, 4, 6, 7, 192)] == [
        (1, 1), (2, 1), (2, 2), (3, 2), (7, 1), (16, 12)]
    case = bed.copy_case(tmp_path / "vollmariBed")
    bed.set_ranks(case, 6)
    text = (case / "system/decomposeParDict").read_text()
    assert "numberOfSubdomains 6;" in text
    assert "n (3 2 1);" in " ".join(text.split())


def test_shipped_schedules_hold_the_fixed_bed_briefly_and_the_fluidised_bed_long():
    """tutorials/vollmariBed: 0.2 to 1.2 m/s held 0.1 s each, 1.4 m/s 0.5 s,
    1.6 m/s to endTime 1 s later; the same for both shapes."""
    for shape in ("spheres", "cylinders"):
        case = cases.TUTORIALS / "vollmariBed" / shape
        windows = bed.velocity_schedule(case / "0.orig" / "U")
        assert [u for u, _, _ in windows] == [0.2, 0.4, 0.6, 0.8, 1.0, 1.2, 1.4, 1.6]
        holds = [t1 - t0 for _, t0, t1 in windows[:-1]]
        assert np.allclose(holds, [0.1] * 6 + [0.5])
        end = summary.entry(case / "system" / "controlDict", "endTime")
        assert np.isclose(end - windows[-1][1], 1.0)


def test_a_second_run_from_the_same_time_is_read_after_the_first(tmp_path):
    """OpenFOAM names the file of a second run from the same start time
    <stem>_<start>.dat; its rows replace the first run's from its start."""
    def write(start, file, rows):
        d = tmp_path / "postProcessing" / "tap" / start
        d.mkdir(parents=True, exist_ok=True)
        (d / file).write_text("# Time p\n" + "".join(f"{t:g} {v:g}\n" for t, v in rows))
    write("0", "surfaceFieldValue.dat", [(0.1, 1), (0.2, 1), (0.3, 1)])
    write("0.2", "surfaceFieldValue.dat", [(0.25, 2), (0.3, 2), (0.35, 2)])   # stopped
    write("0.2", "surfaceFieldValue_0.2.dat", [(0.25, 3), (0.3, 3), (0.4, 3)])
    rows = bed._series(tmp_path, "tap", "surfaceFieldValue.dat")
    assert rows[:, 0].tolist() == [0.1, 0.2, 0.25, 0.3, 0.4]
    assert rows[:, 1].tolist() == [1, 1, 3, 3, 3]
