"""A small frequency sweep of the servo fish through the Python API (the same calls as `hcm-swim trial`).

    .venv/bin/python examples/servo_frequency_sweep.py

Each trial returns a TrialResult: the summary figures and the time series (head track, tail angle,
trailing edge, horn angle) for your own analysis.
"""

import hcm_swim

for frequency in (1.5, 2.0, 3.0):
    scenario = hcm_swim.load_trial_scenario("fig4_servo", [f"drive.frequency_hz={frequency}",
                                                           "trial.duration_s=4.0", "trial.transient_s=2.0"])
    result = hcm_swim.run_trial_scenario(scenario)
    s = result.summary
    print(f"{frequency:4.1f} Hz: {100 * s.speed_m_s:5.1f} cm/s = {s.speed_bl_s:4.2f} BL/s, "
          f"tail +-{s.tail_angle_amplitude_deg:4.1f} deg at up to {s.tail_peak_angular_speed_deg_s:5.0f} deg/s, "
          f"St {s.strouhal:4.2f}, yaw {s.yaw_peak_to_peak_deg:4.1f} deg p-p "
          f"({len(result.time_s)} samples, {result.wall_time_s:.0f} s wall)")
