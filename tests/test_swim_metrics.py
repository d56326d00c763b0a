"""The trial's standard metrics and its steady state against hand-computed synthetic traces
(analysis.py, issue 12): the world-frame Strouhal number across the mean path, the tail's peak
angular speed relative to the head and in the world, the steady-state detection."""

import math

import numpy as np
import pytest

from hcm_swim.trial import analysis
from hcm_swim.scenario import ScenarioError
from hcm_swim.scenario.trial_scenario import load_trial_scenario


def _swimmer(f=2.0, u=0.2, heading_deg=30.0, amplitude_m=0.04, recoil_m=0.01, t_end=6.0, dt=1e-3):
    """A head moving at u along ``heading_deg`` with a lateral recoil, and a trailing edge 0.15 m
    behind it on the path whose world excursion across the path is +-amplitude_m / 2."""
    t = np.arange(0, t_end + 0.5 * dt, dt)
    h = math.radians(heading_deg)
    along, normal = np.array([math.cos(h), math.sin(h)]), np.array([-math.sin(h), math.cos(h)])
    w = 2 * math.pi * f
    head = np.outer(u * t, along) + np.outer(recoil_m * np.sin(w * t), normal)
    te = np.outer(u * t - 0.15, along) + np.outer(0.5 * amplitude_m * np.sin(w * t + 0.3), normal)
    return t, head, te, h


def test_world_strouhal_is_the_excursion_across_the_mean_path():
    # St = f A / U with A the trailing edge's peak-to-peak across its path (0.04 m), at any
    # heading; the head-frame amplitude is the trailing edge's offset from the head's axis,
    # which here (a head pointing along the path) adds the recoil: the two are told apart.
    f, u, a = 2.0, 0.2, 0.04
    for heading in (0.0, 30.0, -120.0):
        t, head, te, h = _swimmer(f, u, heading, a)
        yaw = np.full_like(t, h)
        lateral_head = (te - head) @ np.array([-math.sin(h), math.cos(h)])
        s = analysis.summarize(t, head, yaw, 30 * np.sin(2 * math.pi * f * t), lateral_head, f, 1.0, 0.2,
                               trailing_edge_xy_m=te)
        assert s.speed_m_s == pytest.approx(u, rel=1e-3)
        assert s.tail_beat_amplitude_m == pytest.approx(a, rel=2e-3)
        assert s.strouhal == pytest.approx(f * a / u, rel=3e-3)
        expected_head = float(np.ptp(0.02 * np.sin(2 * math.pi * f * t[:500] + 0.3)
                                     - 0.01 * np.sin(2 * math.pi * f * t[:500])))
        assert s.tail_beat_amplitude_head_frame_m == pytest.approx(expected_head, rel=2e-3)
        assert s.strouhal_head_frame == pytest.approx(f * expected_head / u, rel=3e-3)


def test_lateral_excursion_of_a_drifting_path_removes_the_drift():
    # A slow sideways drift (0.01 m/s across a 0.2 m/s path) is part of the mean path, not of the
    # excursion: the excursion is the sinusoid's to the drift's angle (cos(atan(0.05)) ~ 0.9988).
    f, dt = 2.0, 1e-3
    t = np.arange(0, 4, dt)
    xy = np.column_stack([0.2 * t, 0.01 * t + 0.02 * np.sin(2 * math.pi * f * t)])
    e = analysis.lateral_excursion(t, xy, f)
    assert np.isfinite(e).all()  # the ends extrapolated along the mean path
    assert float(np.ptp(e)) == pytest.approx(0.04 * math.cos(math.atan(0.05)), rel=2e-3)
    assert abs(float(np.mean(e))) < 1e-4


def test_tail_peak_angular_speeds_relative_to_the_head_and_in_the_world():
    # psi = 30 sin(w t) deg relative to the head, the head yawing -10 sin(w t) deg against it:
    # peak |dpsi/dt| = 30 w deg/s relative, (30 - 10) w in the world.
    f = 2.0
    w = 2 * math.pi * f
    t, head, te, _ = _swimmer(f, heading_deg=0.0)
    psi = 30 * np.sin(w * t)
    yaw = np.radians(-10 * np.sin(w * t))
    s = analysis.summarize(t, head, yaw, psi, 0 * t, f, 1.0, 0.2, trailing_edge_xy_m=te)
    assert s.tail_peak_angular_speed_deg_s == pytest.approx(30 * w, rel=1e-3)
    assert s.tail_peak_angular_speed_head_frame_deg_s == s.tail_peak_angular_speed_deg_s
    assert s.tail_peak_angular_speed_world_deg_s == pytest.approx(20 * w, rel=1e-3)


def _settling_track(u, tau, t):
    """x(t) = u (t - tau (1 - exp(-t / tau))): a speed u (1 - exp(-t / tau)) from rest."""
    return np.column_stack([u * (t - tau * (1 - np.exp(-t / tau))), np.zeros_like(t)])


def test_steady_state_of_a_speed_that_settles():
    # Period speeds of u (1 - exp(-t / tau)), in closed form: u_k = u (1 - c q^k) with q = exp(-T / tau)
    # and c = tau / T (1 - q). The first three within 1 % of their mean start at the k found here.
    f, u, tau = 2.0, 0.2, 0.8
    period = 1 / f
    t = np.arange(0, 12, 1e-3)
    q, c = math.exp(-period / tau), tau / period * (1 - math.exp(-period / tau))
    speeds = [u * (1 - c * q ** k) for k in range(30)]
    k = next(k for k in range(28) if max(speeds[k:k + 3]) - min(speeds[k:k + 3]) < 0.01 * np.mean(speeds[k:k + 3]))
    np.testing.assert_allclose(analysis.period_speeds(t, _settling_track(u, tau, t), f)[:20], speeds[:20], rtol=1e-5)
    assert analysis.steady_state(t, _settling_track(u, tau, t), f) == pytest.approx(k * period)
    s = analysis.summarize(t, _settling_track(u, tau, t), 0 * t, 30 * np.sin(2 * math.pi * f * t), 0 * t, f, 1.0, 0.2)
    assert s.steady and s.time_to_steady_s == pytest.approx(k * period)
    assert s.window_start_s == pytest.approx(max(k * period, 1.0))  # the averages start there


def test_steady_state_of_a_speed_that_does_not_settle():
    # A speed still growing 2 % per period, and one alternating +-1 % from period to period
    # (a period-doubled gait): neither is steady, and the window starts after the transient.
    f = 2.0
    t = np.arange(0, 8, 1e-3)
    x = 0.1 * (1.02 ** (2 * f * t) - 1) / (2 * f * math.log(1.02))  # u = 0.1 * 1.02 ** (2 f t): +2 %/period
    growing = np.column_stack([x, 0 * t])
    assert analysis.steady_state(t, growing, f) is None
    k = np.floor(t * f)
    alternating_speed = 0.2 * (1 + 0.01 * (-1) ** k)
    x = np.concatenate([[0], np.cumsum(alternating_speed[:-1] * np.diff(t))])
    alternating = np.column_stack([x, 0 * t])
    assert analysis.steady_state(t, alternating, f) is None
    s = analysis.summarize(t, alternating, 0 * t, 30 * np.sin(2 * math.pi * f * t), 0 * t, f, 1.0, 0.2)
    assert not s.steady and s.time_to_steady_s is None and s.window_start_s == pytest.approx(1.0)
    # A fish that does not move is steady (the 0.1 mm/s floor), at once.
    still = np.zeros((len(t), 2))
    assert analysis.steady_state(t, still, f) == 0.0


def test_stop_when_steady_must_be_a_boolean():
    with pytest.raises(ScenarioError, match="trial.stop_when_steady"):
        load_trial_scenario("fig4_servo", ["trial.stop_when_steady=3"])


def test_reproduce_says_which_trial_did_not_settle():
    from hcm_swim.outputs.report import format_reproduce

    def record(name, steady):
        return {"name": name, "speed_bl_s": 1.0, "paper_speed_bl_s": 1.4, "speed_cm_s": 18.6, "paper_speed_cm_s": 26.5,
                "rel_error": -0.3, "tail_peak_angular_speed_deg_s": 900.0, "tail_swing_speed_deg_s": 300.0,
                "paper_tail_peak_angular_speed_deg_s": 1200.0, "strouhal": 0.25, "steady": steady,
                "time_to_steady_s": 2.0 if steady else None, "sim_time_s": 15.0, "wall_time_s": 1.0}

    text = format_reproduce({"trials": [record("a", True), record("b", False)], "hcm_reference_speed_ratio": 2.0,
                             "paper_hcm_reference_speed_ratio": 2.03, "wall_time_s": 2.0})
    assert "b did not settle in 15.00 s" in text and "a did not settle" not in text
