"""The 2D-shell clip (hcm_swim/ribbon/shell_clip.py): assembly, symmetry, calibration, bad input, divergence.

Coarse meshes keep this under ~30 s on 2 cores. Measured values and their convergence are in the
module docstring of hcm_swim/ribbon/shell_clip.py.
"""

import math

import mujoco
import numpy as np
import pytest

from hcm_swim.ribbon import shell_clip
from hcm_swim.ribbon.geometry import RibbonGeometry
from hcm_swim.ribbon.materials import PLASTIC
from hcm_swim.scenario import load_scenario
from hcm_swim.ribbon.theory import theory


@pytest.fixture(scope="module")
def pneumatic():
    return load_scenario("hcm_pneumatic_body")


@pytest.fixture(scope="module")
def assembled(pneumatic):
    """Both buckling sides of the pneumatic body at the coarsest useful mesh (10 x 2 per half)."""
    return tuple(shell_clip.assemble_shell_clip(pneumatic.geometry, pneumatic.material, 10, 2,
                                                imperfection_fraction=side * 1e-2)
                 for side in (1, -1))


def test_pneumatic_shell_clip_is_bent_and_near_theory(pneumatic, assembled):
    up, down = assembled
    assert up.settled and down.settled
    assert up.rivet_gap_m < 1e-3 * up.flat_gap_m
    assert abs(up.psi_l_deg) > 20.0  # the assembled clip buckles out of plane (theory 35.6 deg)
    # The mesh is mirror-symmetric about the core centre, so both halves agree.
    assert abs(up.psi_l_halves_deg["pos"] - up.psi_l_halves_deg["neg"]) < 0.1
    # The two buckling sides are mirror states.
    assert down.psi_l_deg == pytest.approx(-up.psi_l_deg, abs=0.1)
    # Tolerance vs the closed-form theory (35.6 deg): the shell must lie 15-55 % ABOVE it. Why
    # above: MuJoCo 4.0.1's 2D hinge bending is ~2.2x too stiff in twist on this mesh while its
    # bending is ~right (test_strip_calibration below), and psi_l scales like (GJ / EI)^(1/4)
    # (theory.py: P_cr ~ sqrt(EI GJ), psi ~ sqrt(P_cr delta / EI)), i.e. +20-25 %; the coarse
    # 10 x 2 mesh adds ~+9 % over the 30 x 6 mesh (49.1 vs 44.9 deg). Measured ratio: 1.38.
    ratio = up.psi_l_deg / theory(pneumatic.geometry, pneumatic.material).psi_l_deg
    assert 1.15 < ratio < 1.55, ratio
    assert up.max_membrane_strain < 5e-3  # the sheet closes by buckling, not by stretching


def test_strip_calibration():
    """Straight cantilever strip (the pneumatic ribbon's half: 87.5 x 15 x 0.381 mm, plastic):
    bending is within 15 % of E h t^3 / 12, twist is 1.8-2.7x too stiff (measured 2.24 at 10 x 2,
    2.18 at 20 x 4 staggered; 3.2-11x with right-triangle meshes). If a MuJoCo update fixes the
    twist of 2D shells this test fails: re-measure the shell clip then."""
    s = shell_clip.strip_stiffness(0.0875, 0.015, 0.381e-3, PLASTIC, 10, 2)
    assert 0.85 < s.bending_ratio < 1.15, s
    assert 1.8 < s.torsion_ratio < 2.7, s


@pytest.mark.parametrize("kwargs, match", [
    (dict(elements_along=3), "elements_along"),
    (dict(elements_along=10, elements_across=3), "even"),
    (dict(elements_along=10, timestep_s=0.0), "timestep_s"),
    (dict(elements_along=10, imperfection_fraction=0.0), "imperfection_fraction"),
    (dict(elements_along=10, pattern="hex"), "pattern"),
])
def test_bad_settings_raise(pneumatic, kwargs, match):
    with pytest.raises(ValueError, match=match):
        shell_clip.assemble_shell_clip(pneumatic.geometry, pneumatic.material, **kwargs)


def test_impossible_ribbons_raise():
    # The tips meet without prestress (asin(1/6) + theta < 0): nothing to assemble.
    flat = RibbonGeometry(theta_deg=-20.0, gamma_s=6.0, total_length_m=0.175, width_m=0.015,
                          thickness_m=0.381e-3)
    with pytest.raises(ValueError, match="closing angle"):
        shell_clip.assemble_shell_clip(flat, PLASTIC, 10, 2)
    # A ribbon so wide that its kink's mitre runs past the core centre has no planar shell mesh.
    wide = RibbonGeometry(theta_deg=-3.0, gamma_s=6.0, total_length_m=0.175, width_m=0.040,
                          thickness_m=0.381e-3)
    with pytest.raises(ValueError, match="too wide"):
        shell_clip.assemble_shell_clip(wide, PLASTIC, 10, 2)


def test_divergence_is_detected(pneumatic):
    settings = shell_clip.ShellClipSettings(10, 2, "staggered", 1e-3, 0.3, 0.7, 0.01, 1e-2, 100,
                                            1e-8, 1e-4, 1e-6, 0.05)
    clip = shell_clip.build_shell_clip(pneumatic.geometry, pneumatic.material, settings)
    data = mujoco.MjData(clip.model)
    mujoco.mj_step(clip.model, data)
    shell_clip._check(clip.model, data, "closing", 0.0, settings)  # a healthy step passes
    data.qvel[3] = math.nan
    with pytest.raises(shell_clip.ShellClipDiverged, match="non-finite"):
        shell_clip._check(clip.model, data, "closing", 0.0, settings)
    data.qvel[:] = 0.0
    data.warning[mujoco.mjtWarning.mjWARN_BADQACC].number = 1
    with pytest.raises(shell_clip.ShellClipDiverged, match="BADQACC"):
        shell_clip._check(clip.model, data, "settling", 0.5, settings)
    assert np.isfinite(clip.mesh.points).all()
