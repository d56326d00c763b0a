"""The fluid model term by term against closed forms, and against a plain per-panel implementation."""

import math

import mujoco
import numpy as np
import pytest

from hcm_swim import MATERIALS, RectangularSection
from hcm_swim.water import fluid
from hcm_swim.ribbon.clip_model import build_strip

WATER = fluid.Water(density_kg_m3=1000.0, kinematic_viscosity_m2_s=1.0e-6)
PLATE_XML = """
<mujoco><option timestep="1e-3" integrator="discrete" gravity="0 0 0"/>
<worldbody><body name="plate">
  <joint name="x" type="slide" axis="1 0 0"/><joint name="y" type="slide" axis="0 1 0"/>
  <joint name="z" type="slide" axis="0 0 1"/>
  <geom type="box" size="0.02 0.0005 0.01" mass="0.01"/>
</body></worldbody></mujoco>"""
AREA, SPAN, CHORD = 0.04 * 0.02, 0.02, 0.04  # plate face area [m^2], span (z), chord (x) [m]


def _plate(terms=fluid.FluidTerms(), drag_coefficient=1.98):
    model = mujoco.MjModel.from_xml_string(PLATE_XML)
    panels = fluid.rigid_panels(model.body("plate").id, np.zeros((1, 3)), np.array([[0.0, 1.0, 0.0]]),
                                drag_coefficient * AREA, 2 * AREA, CHORD,
                                fluid.strip_added_mass_kg(WATER, SPAN, CHORD), 0.0, "plate")
    # The plate's slides hang on the world, so MuJoCo keeps them decoupled in M; its normal is
    # along the y slide, so no coupling is lost.
    return model, mujoco.MjData(model), fluid.FluidModel(model, panels, WATER, terms, allow_decoupled_dofs=True)


def _forces_at(velocity, terms):
    model, data, fm = _plate(terms)
    data.qvel[:] = velocity
    mujoco.mj_step1(model, data)
    return fm.apply(data)


def test_normal_pressure_drag_is_half_rho_cd_a_v_squared():
    # Hoerner: F = 1/2 rho C_D A v^2 against the motion, for a plate moving normal to itself.
    v = 0.3
    f = _forces_at([0.0, v, 0.0], fluid.FluidTerms(friction=False, added_mass=False, buoyancy=False))
    expected = 0.5 * WATER.density_kg_m3 * 1.98 * AREA * v**2
    np.testing.assert_allclose(f.drag[0], [0.0, -expected, 0.0], rtol=1e-12)
    np.testing.assert_allclose(f.friction, 0.0)


def test_tangential_skin_friction_is_blasius_on_both_faces():
    # Blasius: C_f = 1.328 / sqrt(Re_L), F = 1/2 rho C_f (2 A) U^2 for a plate sliding along itself.
    u = 0.2
    f = _forces_at([u, 0.0, 0.0], fluid.FluidTerms(drag=False, added_mass=False, buoyancy=False))
    c_f = 1.328 / math.sqrt(u * CHORD / WATER.kinematic_viscosity_m2_s)
    expected = 0.5 * WATER.density_kg_m3 * c_f * 2 * AREA * u**2
    np.testing.assert_allclose(f.friction[0], [-expected, 0.0, 0.0], rtol=1e-12)
    np.testing.assert_allclose(f.drag, 0.0)  # no normal velocity, no pressure drag


def test_added_mass_acts_along_the_normal_only():
    # A constant force F accelerates the plate at F / (m + m_a) along its normal (m_a = rho pi s^2 c / 4)
    # and at F / m along its face: the inertia goes through MuJoCo's mass matrix, read by the
    # discrete integrator after mj_factorM.
    force = 0.05
    m_a = WATER.density_kg_m3 * math.pi * SPAN**2 / 4 * CHORD
    for axis, mass in ((1, 0.01 + m_a), (0, 0.01), (2, 0.01)):
        model, data, fm = _plate(fluid.FluidTerms(drag=False, friction=False, buoyancy=False))
        data.qfrc_applied[:] = 0.0
        mujoco.mj_step1(model, data)
        fm.apply(data)
        data.qfrc_applied[axis] += force
        mujoco.mj_step2(model, data)
        assert data.qacc[axis] == pytest.approx(force / mass, rel=1e-9)


def test_buoyancy_is_rho_g_v_upwards():
    model, data, fm = _plate(fluid.FluidTerms(drag=False, friction=False, added_mass=False))
    fm.gravity = np.array([0.0, 0.0, -9.81])
    fm.panels.volume_m3[:] = 2e-6
    mujoco.mj_step1(model, data)
    f = fm.apply(data)
    np.testing.assert_allclose(f.buoyancy[0], [0.0, 0.0, 1000.0 * 9.81 * 2e-6])


def _reference_forces(points_v, normals, panels, water):
    """Plain per-panel loop of the drag and friction formulas (the vectorised model must agree)."""
    out = []
    for k, (v, n) in enumerate(zip(points_v, normals)):
        v_n = float(np.dot(v, n))
        drag = -0.5 * water.density_kg_m3 * panels.drag_area_m2[k] * abs(v_n) * v_n * n
        v_t = v - v_n * n
        speed = float(np.linalg.norm(v_t))
        re = max(speed * panels.friction_length_m[k] / water.kinematic_viscosity_m2_s, 1.0)
        friction = -0.5 * water.density_kg_m3 * (1.328 / math.sqrt(re)) * panels.wetted_area_m2[k] * speed * v_t
        out.append(drag + friction)
    return np.array(out)


def test_vectorised_model_matches_a_per_panel_loop_on_a_bent_ribbon():
    # A strip bent out of plane and moving: ribbon normals and velocities vary along it.
    plastic = MATERIALS["plastic"]
    n = 12
    model = build_strip(0.1, 0.015, 0.381e-3, plastic, n, timestep_s=1e-3)
    data = mujoco.MjData(model)
    rng = np.random.default_rng(1)
    data.qpos[:] = rng.normal(0.0, 2e-3, model.nq)
    data.qvel[:] = rng.normal(0.0, 0.2, model.nv)
    polyline = np.column_stack([np.linspace(0, 0.1, n + 1), np.zeros(n + 1), np.zeros(n + 1)])
    panels = fluid.ribbon_panels(model, "strip", polyline, 0.015, 0.381e-3, 1.98, 0.1, WATER)
    fm = fluid.FluidModel(model, panels, WATER, fluid.FluidTerms(added_mass=False, buoyancy=False))
    mujoco.mj_step1(model, data)
    f = fm.apply(data)
    expected = _reference_forces(f.velocities, f.normals, panels, WATER)
    np.testing.assert_allclose(f.total, expected, rtol=1e-10, atol=1e-14)
    # Normals are unit vectors perpendicular to the local tangent.
    np.testing.assert_allclose(np.linalg.norm(f.normals, axis=1), 1.0)
    x = data.flexvert_xpos
    tangents = x[panels.neighbours[:, 1]] - x[panels.neighbours[:, 0]]
    assert np.max(np.abs(np.einsum("ki,ki->k", tangents, f.normals))) < 1e-12


def _tip_frequency(water_on: bool, n=16, periods=2.5):
    plastic = MATERIALS["plastic"]
    length, width, thickness = 0.1, 0.015, 0.381e-3
    model = build_strip(length, width, thickness, plastic, n, timestep_s=2e-4)
    data = mujoco.MjData(model)
    polyline = np.column_stack([np.linspace(0, length, n + 1), np.zeros(n + 1), np.zeros(n + 1)])
    panels = fluid.ribbon_panels(model, "strip", polyline, width, thickness, 1.98, length, WATER)
    # The strip's vertex slides hang on the world (decoupled in MuJoCo's M): the x-y coupling of
    # m_a n n^T is dropped, ~(1e-3 / 0.1)^2 of m_a for this 1 mm tip deflection.
    fm = fluid.FluidModel(model, panels, WATER, fluid.FluidTerms(drag=False, friction=False, buoyancy=False,
                                                                  added_mass=water_on), allow_decoupled_dofs=True)
    x = np.linspace(0, length, n + 1)
    shape = (x / length) ** 2 * (3 - x / length) / 2 * 1e-3
    for i in range(2, n + 1):
        body = model.body(f"strip_{i}").id
        data.qpos[model.jnt_qposadr[model.body_jntadr[body] + 1]] = shape[i]
    tip = model.body(f"strip_{n}").id
    section = RectangularSection(width, thickness)
    omega_vac = 1.8751**2 * math.sqrt(plastic.young_pa * section.weak_inertia_m4
                                      / (plastic.density_kg_m3 * section.area_m2 * length**4))
    m_ratio = 1.0 + WATER.density_kg_m3 * math.pi * width**2 / 4 / (plastic.density_kg_m3 * section.area_m2)
    omega_guess = omega_vac / (math.sqrt(m_ratio) if water_on else 1.0)
    ys, ts = [], []
    for _ in range(int(periods * 2 * math.pi / omega_guess / model.opt.timestep)):
        mujoco.mj_step1(model, data)
        fm.apply(data)
        mujoco.mj_step2(model, data)
        ys.append(data.xpos[tip][1])
        ts.append(data.time)
    ys, ts = np.array(ys), np.array(ts)
    up = np.flatnonzero((ys[:-1] < 0) & (ys[1:] >= 0))
    assert len(up) >= 2
    return 2 * math.pi / np.mean(np.diff(ts[up])), m_ratio


def test_cantilever_in_water_slows_by_the_added_mass():
    # Euler-Bernoulli with a distributed added mass m_a = rho pi h^2 / 4 on the rod's own rho A:
    # omega_water / omega_vacuum = sqrt(rho A / (rho A + m_a)) = 0.193 for this strip (m_a/m = 25.8).
    # The same discretisation in both runs cancels the rod's own O(1/N) frequency error; the
    # added mass lumped at the vertices like the rod mass keeps the ratio exact up to the
    # integrator's dispersion (< 1 % at 2e-4 s); 2 % is asserted.
    omega_air, _ = _tip_frequency(False)
    omega_water, m_ratio = _tip_frequency(True)
    assert omega_water / omega_air == pytest.approx(1.0 / math.sqrt(m_ratio), rel=0.02)


def test_added_mass_on_decoupled_dofs_is_refused_unless_allowed():
    model = mujoco.MjModel.from_xml_string(PLATE_XML)
    panels = fluid.rigid_panels(model.body("plate").id, np.zeros((1, 3)), np.array([[0.0, 1.0, 0.0]]),
                                1e-3, 1e-3, 0.04, 0.01, 0.0, "plate")
    with pytest.raises(ValueError, match="decoupled"):
        fluid.FluidModel(model, panels, WATER)


def test_plate_added_mass_factor():
    # Blevins (1979) Table 14-2: K = 0.579 for a square plate, tending to the strip value 1.
    assert fluid.plate_added_mass_factor(1.0) == pytest.approx(0.579)
    assert fluid.plate_added_mass_factor(2.0) == pytest.approx(0.757)
    assert 0.952 < fluid.plate_added_mass_factor(40.0) < 1.0
    with pytest.raises(ValueError):
        fluid.plate_added_mass_factor(0.5)


def test_trailing_edge_work_is_the_energy_left_in_the_wake():
    # Lighthill (1971) from energy: a trailing edge moving at u along its tangent tau (towards the
    # edge; a fish swimming forwards has u = -U) and w along its normal leaves behind it, per unit
    # time, a wake of added mass m per length with lateral speed w laid down at the rate U: kinetic
    # energy 1/2 m w^2 U per second, which the body must supply. So the power of the edge force on
    # the edge, F . v, must be -1/2 m w^2 U = 1/2 m w^2 u for every orientation and velocity, and
    # the force along -tau (the thrust) 1/2 m w^2 >= 0 whichever way the edge moves sideways.
    # A wrong sign or factor in either of the force's two terms breaks one of these.
    model, data, _ = _plate()
    empty = fluid.rigid_panels(model.body("plate").id, np.zeros((0, 3)), np.zeros((0, 3)), 0, 0, 1, 0, 0, "none")
    m = 0.3
    rng = np.random.default_rng(7)
    for _ in range(5):
        angle = rng.uniform(-math.pi, math.pi)
        tangent = np.array([math.cos(angle), math.sin(angle), 0.0])
        normal = np.array([-math.sin(angle), math.cos(angle), 0.0])
        edge = fluid.TrailingEdge(model.body("plate").id, np.array([0.02, 0.0, 0.0]), tangent, normal, m)
        fm = fluid.FluidModel(model, empty, WATER, fluid.FluidTerms(), trailing_edge=edge, allow_decoupled_dofs=True)
        velocity = np.r_[rng.normal(0.0, 0.3, 2), 0.0]
        data.qvel[:] = velocity
        mujoco.mj_step1(model, data)
        force = fm.apply(data).trailing_edge
        u, w = velocity @ tangent, velocity @ normal
        assert force @ velocity == pytest.approx(0.5 * m * w * w * u, rel=1e-12)
        assert -force @ tangent == pytest.approx(0.5 * m * w * w, rel=1e-12)
        np.testing.assert_allclose(data.qfrc_applied, force, rtol=1e-12)  # applied to the body
    off = fluid.FluidModel(model, empty, WATER, fluid.FluidTerms(trailing_edge=False), trailing_edge=edge,
                           allow_decoupled_dofs=True)
    np.testing.assert_allclose(off.apply(data).trailing_edge, 0.0)


def test_normal_rates_are_the_time_derivative_of_the_normals():
    # dn/dt is computed from velocities (ribbon: the tangent's and the head's rates; rigid panels:
    # omega x n); it must match a central finite difference of the normals along the motion.
    from hcm_swim.fish.assembled import assembled_fish
    from hcm_swim.scenario.trial_scenario import load_trial_scenario
    s = load_trial_scenario("fig3_pneumatic_hcm")
    fish, data = assembled_fish(s.design, s.resolution, s.assembly, water=s.water, coefficients=s.coefficients)
    model = fish.model
    fm = fluid.FluidModel(model, fish.panels, s.water, s.terms, lateral_body=fish.head_id)
    data.qvel[:] = np.random.default_rng(3).normal(0.0, 0.2, model.nv)
    mujoco.mj_forward(model, data)
    points, normals = fm.points_and_normals(data)
    velocities = np.einsum("kic,kc->ki", fm._chain_jacobians(data, points),
                           np.r_[data.qvel, 0.0][fm._chains])
    rates = fm.normal_rates(data, normals, velocities)
    h = 1e-6
    shifted = []
    for sign in (1, -1):
        d = mujoco.MjData(model)
        d.qpos[:] = data.qpos
        mujoco.mj_setState(model, d, _plastic(model, data), mujoco.mjtState.mjSTATE_PLASTIC)
        mujoco.mj_integratePos(model, d.qpos, data.qvel, sign * h)
        mujoco.mj_kinematics(model, d)
        mujoco.mj_flex(model, d)
        shifted.append(fm.points_and_normals(d)[1])
    finite = (shifted[0] - shifted[1]) / (2 * h)
    np.testing.assert_allclose(rates, finite, atol=1e-5 * np.max(np.abs(finite)) + 1e-9)


def _plastic(model, data):
    buf = np.empty(mujoco.mj_stateSize(model, mujoco.mjtState.mjSTATE_PLASTIC))
    mujoco.mj_getState(model, data, buf, mujoco.mjtState.mjSTATE_PLASTIC)
    return buf


def test_added_mass_update_equals_the_dense_sum_on_a_fish():
    # The chain-sparse update of MuJoCo's CSR mass matrix must equal sum_k m_a J_n^T J_n computed
    # densely from mj_jac, including the couplings between a vertex's slides and the head's DOFs.
    from hcm_swim.fish.assembled import assembled_fish
    from hcm_swim.scenario.trial_scenario import load_trial_scenario
    s = load_trial_scenario("fig4_servo")
    fish, data = assembled_fish(s.design, s.resolution, s.assembly, water=s.water, coefficients=s.coefficients)
    model = fish.model
    fm = fluid.FluidModel(model, fish.panels, s.water, s.terms, lateral_body=fish.head_id)
    mujoco.mj_step1(model, data)
    before = np.zeros((model.nv, model.nv))
    mujoco.mj_fullM(model, data, before)
    points, normals = fm.points_and_normals(data)
    dense = np.zeros((model.nv, model.nv))
    jac = np.zeros((3, model.nv))
    for k in range(len(fish.panels)):
        mujoco.mj_jac(model, data, jac, None, points[k], int(fish.panels.body[k]))
        jn = normals[k] @ jac
        dense += fish.panels.added_mass_kg[k] * np.outer(jn, jn)
    fm.apply(data)
    after = np.zeros((model.nv, model.nv))
    mujoco.mj_fullM(model, data, after)
    np.testing.assert_allclose(after - before, dense, rtol=0, atol=1e-12 * np.abs(dense).max())
    assert np.abs(dense[np.tril_indices(model.nv, -1)]).max() > 1e-4  # couplings were exercised


def test_rigid_panel_added_mass_conserves_energy():
    """A plate with added mass on a free chain, no drag: with the Kirchhoff terms (the full point
    acceleration and the Munk couple) the kinetic energy 1/2 v^T (M + M_a) v is conserved to the
    integrator's O(dt); the rate-of-normal force alone pumped energy into the rotations and diverged."""
    xml = """<mujoco><option timestep="1e-4" integrator="discrete" gravity="0 0 0"/><worldbody><body name="base">
    <joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 1 0"/><joint type="hinge" axis="0 0 1"/>
    <geom type="box" size="0.02 0.01 0.01" mass="0.01"/>
    <body name="plate" pos="0.03 0 0"><joint type="hinge" axis="1 0 0"/><joint type="hinge" axis="0 0 1"/>
    <geom type="box" size="0.03 0.0005 0.02" mass="0.002"/></body></body></worldbody></mujoco>"""
    m = mujoco.MjModel.from_xml_string(xml)
    pts = np.array([[0.01, 0, 0.005], [0.03, 0, -0.01], [0.05, 0, 0.0]])
    panels = fluid.rigid_panels(m.body("plate").id, pts, np.tile([0, 1.0, 0], (3, 1)), 0.0, 0.0, 0.05,
                                np.array([0.05, 0.08, 0.1]), 0.0, "fin")
    terms = fluid.FluidTerms(drag=False, friction=False, added_mass=True, buoyancy=False, trailing_edge=False)
    d = mujoco.MjData(m)
    d.qvel[:] = [0.3, -0.2, 2.0, 5.0, -3.0]
    model = fluid.FluidModel(m, panels, fluid.Water(), terms, allow_decoupled_dofs=True)
    full = np.zeros((m.nv, m.nv))
    energies = []
    for _ in range(3000):
        mujoco.mj_step1(m, d)
        model.apply(d)
        mujoco.mj_fullM(m, d, full)
        energies.append(0.5 * d.qvel @ full @ d.qvel)
        mujoco.mj_step2(m, d)
    energies = np.array(energies)
    assert np.all(np.isfinite(energies))
    assert np.abs(energies / energies[0] - 1.0).max() < 0.02


def test_rigid_velocity_products_equal_mj_jacdot_per_panel():
    """The per-body vectorised Kirchhoff terms equal one mj_jacDot / mj_jacBody per panel."""
    from hcm_swim.fish.assembled import assembled_fish
    from hcm_swim.scenario import trial_scenario
    sc = trial_scenario.load_trial_scenario("fig4_servo")
    fish, data = assembled_fish(sc.design, sc.resolution, sc.assembly)
    m = fish.model
    fm = fluid.FluidModel(m, fish.panels, sc.water, sc.terms, lateral_body=fish.head_id)
    data.qvel[:] = np.random.default_rng(0).normal(size=m.nv) * 0.1
    mujoco.mj_step1(m, data)
    points, normals = fm.points_and_normals(data)
    jac = fm._chain_jacobians(data, points)
    vel = np.einsum("kic,kc->ki", jac, np.r_[data.qvel, 0.0][fm._chains])
    v_n = np.einsum("ki,ki->k", vel, normals)
    forces = fm._rigid_velocity_products(data, points, normals, vel, v_n)
    p = fm.panels
    expected, munk = np.zeros_like(normals), np.zeros(m.nv)
    jp, jr = np.zeros((3, m.nv)), np.zeros((3, m.nv))
    for k in np.flatnonzero((p.vertex < 0) & (p.added_mass_kg > 0)):
        mujoco.mj_jacDot(m, data, jp, jr, points[k], int(p.body[k]))
        expected[k] = -p.added_mass_kg[k] * float(normals[k] @ (jp @ data.qvel)) * normals[k]
        mujoco.mj_jacBody(m, data, None, jr, int(p.body[k]))
        munk += jr.T @ (-p.added_mass_kg[k] * v_n[k] * np.cross(vel[k], normals[k]))
    assert np.abs(expected).max() > 1e-5 and np.abs(munk).max() > 1e-5  # exercised
    np.testing.assert_allclose(forces, expected, rtol=0, atol=1e-12 * np.abs(expected).max())
    np.testing.assert_allclose(fm._munk_generalized, munk, rtol=0, atol=1e-12 * np.abs(munk).max())
