"""The closed-form predictions for a shipped scenario, and a small design map (Fig. 2C/F)."""

import numpy as np

import hcm_swim

scenario = hcm_swim.load_scenario("hcm_pneumatic_body", ["clip.theta_deg=0"])
result = hcm_swim.scenario_theory(scenario)
print(f"psi_l = {result.psi_l_deg:.1f} deg, U_barr = {result.u_barr_j * 1e3:.2f} mJ, "
      f"t* = {result.snap_time_scale_s * 1e3:.0f} ms")
grid = hcm_swim.design_map(np.linspace(-20, 20, 5), np.array([2.0, 4.0, 6.0]), scenario.material)
print("psi_l [deg] rows gamma_s = 2, 4, 6; columns theta = -20..20 deg")
print(np.round(grid.psi_l_deg, 1))
