"""The snap measure on traces whose answer is known."""

import numpy as np
import pytest

from hcm_swim.metrics import measure_snap


def test_snap_measure_on_a_synthetic_trace():
    # A slow drift (the trigger, 20 deg/s) from 40 to 30 deg, then a swing at constant speed from
    # +30 to -50 deg in 40 ms, then rest: peak speed 2000 deg/s, 10-90 % time 0.8 * 40 ms. 2 %:
    # the finite-difference speed smears the corners over one 0.1 ms sample.
    t = np.arange(0.0, 1.0, 1e-4)
    psi = np.interp(t, [0.0, 0.5, 0.54, 1.0], [40.0, 30.0, -50.0, -50.0])
    m = measure_snap(t, psi)
    assert m.snapped
    assert m.peak_speed_deg_s == pytest.approx(2000.0, rel=0.01)
    assert m.snap_time_s == pytest.approx(0.032, rel=0.02)
    assert (m.psi_before_deg, m.psi_after_deg) == (pytest.approx(30.0, abs=0.5), pytest.approx(-50.0, abs=0.5))


def test_no_sign_change_is_no_snap():
    t = np.arange(0.0, 1.0, 1e-3)
    m = measure_snap(t, 30.0 + 5.0 * np.sin(2 * np.pi * 3 * t))
    assert not m.snapped and np.isnan(m.snap_time_s)
