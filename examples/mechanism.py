"""Assemble and snap a clip from Python; the same call as `hcm-swim mechanism`."""

import hcm_swim

result = hcm_swim.run_mechanism_scenario("hcm_pneumatic_body", ["sim.elements=40"])
summary = result.summary()
print(f"bistable: {summary['bistable']}; psi_l = {summary['psi_l_deg']:.1f} deg "
      f"(theory {summary['psi_l_theory_deg']:.1f} deg)")
print(f"snap: {summary['snap_time_s']} s, peak tip speed {summary['peak_tip_speed_deg_s']} deg/s")
# The recorded time series are on the result: result.time_s, result.psi_deg, result.push_m, result.energy_j
