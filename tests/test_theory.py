"""The reconstructed theory (Eq. 1-3) against Timoshenko's closed form and the paper's numbers."""

import dataclasses

import numpy as np
import pytest

from hcm_swim import MATERIALS, RibbonGeometry, design_map, theory

PLASTIC, STEEL = MATERIALS["plastic"], MATERIALS["steel"]
PNEUMATIC = RibbonGeometry(-3.0, 6.0, 0.175, 0.015, 0.381e-3)
SERVO = RibbonGeometry(-23.5, 2.0, 0.174, 0.020, 0.762e-3)


def test_ltb_coefficient_matches_timoshenko():
    # Timoshenko & Gere, Theory of Elastic Stability, ch. 6: P_cr = 4.013 sqrt(EI GJ) / l^2.
    assert theory(PNEUMATIC, PLASTIC).k_cr == pytest.approx(4.013, abs=5e-4)


@pytest.mark.parametrize("change", [
    {"young_pa": 200e9}, {"density_kg_m3": 7850.0},
])
def test_shape_results_do_not_depend_on_material_modulus(change):
    base = theory(PNEUMATIC, PLASTIC)
    other = theory(PNEUMATIC, dataclasses.replace(PLASTIC, **change))
    assert other.psi_l_deg == pytest.approx(base.psi_l_deg, rel=1e-12)
    assert other.u_barr_dimensionless == pytest.approx(base.u_barr_dimensionless, rel=1e-12)


@pytest.mark.parametrize("change", [
    {"total_length_m": 0.5}, {"width_m": 0.03}, {"thickness_m": 0.1e-3},
])
def test_shape_results_do_not_depend_on_size(change):
    base = theory(PNEUMATIC, PLASTIC)
    other = theory(dataclasses.replace(PNEUMATIC, **change), PLASTIC)
    assert other.psi_l_deg == pytest.approx(base.psi_l_deg, rel=1e-12)
    assert other.u_barr_dimensionless == pytest.approx(base.u_barr_dimensionless, rel=1e-12)


def test_doubling_thickness_scales_barrier_eightfold():
    # The paper: twice t leaves psi_l and the dimensionless barrier alone, U_barr x 8.
    thick = dataclasses.replace(PNEUMATIC, thickness_m=2 * PNEUMATIC.thickness_m)
    assert theory(thick, PLASTIC).u_barr_j / theory(PNEUMATIC, PLASTIC).u_barr_j == pytest.approx(8.0)


def test_psi_l_at_the_paper_design_points():
    # Our derivation gives 35.6 and 31.1 deg where the paper quotes 39 and 34 deg: a constant
    # ratio (0.912 and 0.916), documented in docs/theory.md as the unexplained gap to the
    # paper's own (unpublished) SI derivation. The ratio between the two designs is the paper's.
    pneumatic, servo = theory(PNEUMATIC, PLASTIC).psi_l_deg, theory(SERVO, PLASTIC).psi_l_deg
    assert pneumatic == pytest.approx(35.57, abs=0.02)
    assert servo == pytest.approx(31.14, abs=0.02)
    assert servo / pneumatic == pytest.approx(34.0 / 39.0, rel=0.01)


def test_snap_time_scale_matches_paper():
    # Paper: t* = 67 ms (plastic, t = 0.381 mm) and 24 ms (steel, t = 0.254 mm), 2l = 175 mm.
    plastic = RibbonGeometry(20.0, 6.0, 0.175, 0.015, 0.381e-3)
    steel = dataclasses.replace(plastic, thickness_m=0.254e-3)
    assert theory(plastic, PLASTIC).snap_time_scale_s == pytest.approx(0.067, abs=0.0005)
    assert theory(steel, STEEL).snap_time_scale_s == pytest.approx(0.024, abs=0.0005)


def test_barrier_is_three_times_the_stored_energy():
    r = theory(PNEUMATIC, PLASTIC)
    assert r.u_barr_j == pytest.approx(3 * r.p_cr_n * PNEUMATIC.arm_length_m * PNEUMATIC.closing_angle_rad)


def test_non_closable_geometry_is_reported_not_bistable():
    r = theory(RibbonGeometry(-40.0, 2.0, 0.174, 0.02, 0.762e-3), PLASTIC)
    assert not r.bistable and r.psi_l_deg == 0.0 and r.u_barr_j == 0.0


def test_design_map_grows_with_closing_angle():
    m = design_map(np.array([-10.0, 0.0, 10.0, 20.0]), np.array([2.0, 6.0]), PLASTIC)
    assert m.psi_l_deg.shape == (2, 4)
    assert np.all(np.diff(m.psi_l_deg, axis=1) > 0)  # larger theta, larger closing angle
    assert np.all(np.diff(m.u_barr_dimensionless, axis=1) > 0)

