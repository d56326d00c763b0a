"""The reconstructed theory (Eq. 1-3) against Timoshenko's closed form and the paper's numbers, and the
authors' own method (``authors_theory``) against the numbers it gives in their archived code."""

import dataclasses
import math

import numpy as np
import pytest
from scipy import integrate, special

from hcm_swim import MATERIALS, RibbonGeometry, design_map, theory
from hcm_swim.ribbon.theory import AUTHORS_BESSEL_ZERO, AUTHORS_PETG, authors_theory, bessel_j_quarter_first_zero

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
    # ratio (0.912 and 0.916). The authors' archived code explains it (docs/theory.md, "The
    # authors' own method"): zero twist at both ends (+8.0 %) and a sin^2 energy balance; see the
    # authors_theory tests below. The ratio between the two designs is the paper's.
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



# --- The authors' own method (zechenxiong/BistableMechanism, shell.m / shellBarrEner.m, restated in
# --- /work/shared/reference/authors-theory-code.md) -----------------------------------------------

# The authors' own sheet and ribbon (E = 1738 MPa, nu = 0.3, h = 15 mm, t = 0.381 mm, 2l = 175 mm)
# with the paper's two fish shapes.
AUTHORS_PNEUMATIC = RibbonGeometry(-3.0, 6.0, 0.175, 0.015, 0.381e-3)
AUTHORS_SERVO = RibbonGeometry(-23.5, 2.0, 0.175, 0.015, 0.381e-3)


def test_bessel_zero_is_the_first_zero_of_j_quarter():
    z0 = bessel_j_quarter_first_zero()
    assert z0 == pytest.approx(AUTHORS_BESSEL_ZERO, abs=5e-9)  # the authors' 2.78088772
    assert abs(special.jv(0.25, z0)) < 1e-14
    assert np.all(special.jv(0.25, np.linspace(1e-6, z0 - 1e-6, 2000)) > 0)  # no earlier zero


# Tolerance 0.2 deg: the restated numbers carry one decimal (rounding +-0.05 deg), which leaves room
# for the authors' own quadrature, and 0.2 deg still rejects nu = 0.34 for 0.3 (-0.26 / -0.29 deg),
# the project's plastic for the authors' PETG (-0.32 / -0.36 deg), our cantilever mode (-2.7 /
# -3.1 deg) and atan for the slope (-3.3 / -4.8 deg). phi^2 for sin^2 (-0.14 / -0.21 deg) is below
# it; test_authors_amplitude_satisfies_their_energy_balance catches that one.
@pytest.mark.parametrize("geometry, slope_deg, atan_deg", [
    (PNEUMATIC, 39.0, 34.2),  # theta -3 deg, gamma 6, 2l 175 mm, h 15 mm, t 0.381 mm
    (SERVO, 34.1, 30.8),  # theta -23.5 deg, gamma 2, 2l 174 mm, h 20 mm, t 0.762 mm
])
def test_authors_method_reproduces_their_numbers(geometry, slope_deg, atan_deg):
    a = authors_theory(geometry, AUTHORS_PETG)
    assert a.bistable
    assert a.psi_l_slope_deg == pytest.approx(slope_deg, abs=0.2)
    assert a.psi_l_atan_deg == pytest.approx(atan_deg, abs=0.2)
    assert a.psi_l_atan_deg == pytest.approx(math.degrees(math.atan(math.radians(a.psi_l_slope_deg))))


@pytest.mark.parametrize("geometry, slope_deg", [(PNEUMATIC, 38.7), (SERVO, 33.9)])
def test_authors_slope_is_insensitive_to_poisson(geometry, slope_deg):
    # The authors' older sections used nu = 0.34: 38.7 / 33.9, under 1 % from nu = 0.3.
    older = authors_theory(geometry, dataclasses.replace(AUTHORS_PETG, poisson=0.34))
    assert older.psi_l_slope_deg == pytest.approx(slope_deg, abs=0.2)
    base = authors_theory(geometry, AUTHORS_PETG).psi_l_slope_deg
    assert 0 < base - older.psi_l_slope_deg < 0.01 * base


@pytest.mark.parametrize("geometry, quoted_deg", [(AUTHORS_PNEUMATIC, 39.0), (AUTHORS_SERVO, 34.0)])
def test_authors_slope_is_the_papers_quoted_angle(geometry, quoted_deg):
    # The paper quotes 39 and 34 deg; it is the slope du/dz in radians, quoted in degrees, that
    # matches (within 2 %), not the angle atan(du/dz), which is 9-12 % lower.
    a = authors_theory(geometry, AUTHORS_PETG)
    assert a.psi_l_slope_deg == pytest.approx(quoted_deg, rel=0.02)
    assert a.psi_l_atan_deg < 0.92 * quoted_deg


@pytest.mark.parametrize("change", [
    {"total_length_m": 0.5}, {"width_m": 0.03}, {"thickness_m": 0.1e-3},
])
def test_authors_slope_does_not_depend_on_size(change):
    # Eq. 1: psi_l depends on theta and gamma_s only (L1 scales with 2l at fixed gamma_s).
    base = authors_theory(PNEUMATIC, AUTHORS_PETG)
    other = authors_theory(dataclasses.replace(PNEUMATIC, **change), AUTHORS_PETG)
    assert other.psi_l_slope_deg == pytest.approx(base.psi_l_slope_deg, rel=1e-9)
    assert other.u_barr_dimensionless == pytest.approx(base.u_barr_dimensionless, rel=1e-9)


def test_authors_slope_does_not_depend_on_modulus():
    base = authors_theory(PNEUMATIC, AUTHORS_PETG)
    steel_modulus = authors_theory(PNEUMATIC, dataclasses.replace(AUTHORS_PETG, young_pa=200e9))
    assert steel_modulus.psi_l_slope_deg == pytest.approx(base.psi_l_slope_deg, rel=1e-9)
    assert steel_modulus.u_barr_dimensionless == pytest.approx(base.u_barr_dimensionless, rel=1e-9)
    assert steel_modulus.u_barr_j == pytest.approx(base.u_barr_j * 200e9 / 1738e6, rel=1e-9)


def test_authors_slope_grows_with_theta_and_differs_between_shapes():
    # The invariances above must not come from a constant: the slope does follow (theta, gamma_s).
    slopes = [authors_theory(dataclasses.replace(PNEUMATIC, theta_deg=th), AUTHORS_PETG).psi_l_slope_deg
              for th in (-5.0, 0.0, 10.0, 20.0)]
    assert np.all(np.diff(slopes) > 1.0)


def test_authors_critical_load_and_barrier_identity():
    g, m = SERVO, AUTHORS_PETG
    a = authors_theory(g, m)
    h, t = g.width_m, g.thickness_m
    ei, gj = m.young_pa * h * t**3 / 12, m.young_pa / (2 * 1.3) * h * t**3 / 3
    le = g.core_half_length_m * (g.gamma_s + 1)
    v_b = g.core_half_length_m * g.gamma_s * (math.radians(-23.5) + math.asin(1 / 2.0))
    p_cr = 2 * 2.78088772 / le**2 * math.sqrt(ei * gj)
    assert le == pytest.approx(0.087)
    assert a.p_cr_n == pytest.approx(p_cr, rel=1e-8)
    assert a.travel_m == pytest.approx(v_b, rel=1e-12)
    assert a.stored_energy_j == pytest.approx(2 * p_cr * v_b, rel=1e-8)
    assert a.max_energy_j == pytest.approx(4 * a.stored_energy_j)
    assert a.u_barr_j == pytest.approx(6 * p_cr * v_b, rel=1e-8)
    assert a.u_barr_dimensionless == pytest.approx(a.u_barr_j * g.core_half_length_m / ei)


def test_authors_barrier_scales_with_thickness_cubed():
    base = authors_theory(PNEUMATIC, AUTHORS_PETG)
    for factor in (2.0, 1.5):
        thick = authors_theory(dataclasses.replace(PNEUMATIC, thickness_m=factor * PNEUMATIC.thickness_m),
                               AUTHORS_PETG)
        assert thick.u_barr_j / base.u_barr_j == pytest.approx(factor**3, rel=1e-9)
        assert thick.u_barr_dimensionless == pytest.approx(base.u_barr_dimensionless, rel=1e-9)


def test_authors_amplitude_satisfies_their_energy_balance():
    # Re-evaluate the authors' integrals by adaptive quadrature, independently of the Gauss nodes
    # in theory.py: U(A1) = P_cr v_B with sin^2, and the slope from Eq. 1.
    g, m = PNEUMATIC, AUTHORS_PETG
    a = authors_theory(g, m)
    h, t = g.width_m, g.thickness_m
    ei, gj = m.young_pa * h * t**3 / 12, m.shear_modulus_pa * h * t**3 / 3
    le, z0 = a.le_m, 2.78088772
    b1 = 2 * z0 / le**2

    def phi(z):
        return math.sqrt(le - z) * a.amplitude_a1 * special.jv(0.25, b1 / 2 * (le - z) ** 2)

    def dphi(z):
        s = le - z
        if s == 0.0:
            return -a.amplitude_a1 * (b1 / 4) ** 0.25 / math.gamma(1.25)  # limit s -> 0
        return -a.amplitude_a1 * (0.5 / math.sqrt(s) * special.jv(0.25, b1 / 2 * s * s)
                                  + math.sqrt(s) * special.jvp(0.25, b1 / 2 * s * s) * b1 * s)

    quad = dict(epsabs=0.0, epsrel=1e-11, limit=200)
    bend = a.p_cr_n**2 / (2 * ei) * integrate.quad(lambda z: math.sin(phi(z)) ** 2 * (le - z) ** 2, 0, le,
                                                   **quad)[0]
    twist = gj / 2 * integrate.quad(lambda z: dphi(z) ** 2, 0, le, **quad)[0]
    assert bend + twist == pytest.approx(a.p_cr_n * a.travel_m, rel=1e-8)
    slope = a.p_cr_n / ei * integrate.quad(lambda z: phi(z) * (le - z), 0, le, **quad)[0]
    assert math.degrees(slope) == pytest.approx(a.psi_l_slope_deg, rel=1e-8)
    # The sin^2 matters at this amplitude: the phi^2 (linear) balance would need a smaller A1.
    linear_bend = a.p_cr_n**2 / (2 * ei) * integrate.quad(lambda z: phi(z) ** 2 * (le - z) ** 2, 0, le,
                                                          **quad)[0]
    assert linear_bend + twist > 1.005 * a.p_cr_n * a.travel_m


def test_theory_result_carries_the_authors_method():
    r, a = theory(PNEUMATIC, PLASTIC), authors_theory(PNEUMATIC, PLASTIC)
    d = r.as_dict()
    assert d["paper_psi_l_slope_deg"] == a.psi_l_slope_deg == pytest.approx(38.64, abs=0.01)
    assert d["paper_psi_l_atan_deg"] == a.psi_l_atan_deg
    assert d["paper_p_cr_n"] == a.p_cr_n and d["paper_u_barr_j"] == a.u_barr_j
    assert d["paper_u_barr_dimensionless"] == a.u_barr_dimensionless
    # Same length (Le = l), other boundary condition: the load ratio is 2 z0 / k_cr = 1.386.
    assert r.paper_p_cr_n / r.p_cr_n == pytest.approx(2 * 2.78088772 / 4.0126, rel=1e-4)
    # Same travel (v_B = L2 alpha), both halves, other P_cr: barrier ratio 2 x 1.386.
    assert r.paper_u_barr_j / r.u_barr_j == pytest.approx(2 * 2 * 2.78088772 / 4.0126, rel=1e-4)
    # Our psi_l_deg is also a slope; its atan is reported beside it.
    assert r.psi_l_atan_deg == pytest.approx(math.degrees(math.atan(math.radians(r.psi_l_deg))))


def test_non_bistable_geometry_has_no_authors_angle_or_barrier():
    r = theory(RibbonGeometry(-40.0, 2.0, 0.174, 0.02, 0.762e-3), PLASTIC)
    assert not r.bistable
    assert (r.paper_psi_l_slope_deg, r.paper_psi_l_atan_deg, r.paper_u_barr_j,
            r.paper_u_barr_dimensionless, r.psi_l_atan_deg) == (0.0, 0.0, 0.0, 0.0, 0.0)
    assert r.paper_p_cr_n > 0  # the buckling load exists whatever the closing angle, as p_cr_n
    a = authors_theory(RibbonGeometry(-40.0, 2.0, 0.174, 0.02, 0.762e-3), PLASTIC)
    assert not a.bistable and a.p_cr_n == r.paper_p_cr_n
    assert (a.travel_m, a.amplitude_a1, a.twist_peak_deg, a.stored_energy_j, a.max_energy_j) == (0.0,) * 5
