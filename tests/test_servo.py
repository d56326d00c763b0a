"""The servo from its datasheet (fish_model.ServoActuator, model "motor"; issue 12): on a bare pair
of sliders its loop and back-EMF give the DC motor's straight torque-speed line, so a saturated
horn accelerates to the no-load speed with the closed-form time constant."""

import math

import mujoco
import numpy as np
import pytest

from hcm_swim.fish.fish_model import ServoActuator, _add_actuators

SERVO = ServoActuator(0.02, 0.216, math.radians(750.0), math.radians(5.0), "motor")


def _sliders():
    spec = mujoco.MjSpec()
    spec.option.timestep = 1e-5
    spec.option.gravity = [0, 0, 0]
    for name in ("core_end_pos_y", "core_end_neg_y"):
        body = spec.worldbody.add_body(name=name)
        body.add_joint(name=name, type=mujoco.mjtJoint.mjJNT_SLIDE, axis=[0, 1, 0])
        body.add_geom(type=mujoco.mjtGeom.mjGEOM_SPHERE, size=[0.005, 0, 0], mass=0.01)
    _add_actuators(spec, SERVO)
    return spec.compile()


def test_stall_force_and_no_load_speed_at_the_horn_tip():
    # Blocked: the loop saturates at tau_stall / r = 10.8 N; free: the back-EMF damping cancels it
    # at omega_nl r = 0.262 m/s.
    assert SERVO.max_force_n == pytest.approx(0.216 / 0.02)
    assert SERVO.back_emf_damping_n_s_m * math.radians(750.0) * 0.02 == pytest.approx(SERVO.max_force_n)


def test_a_saturated_servo_reaches_its_no_load_speed_exponentially():
    # Two 10 g sliders on the tendon core_push = (q1 + q2) / 2, commanded far away, each with half
    # the gear train's reflected mass m_r (armature): each carries half the tendon force,
    # (m + m_r / 2) dv/dt = (F_stall - k_v v) / 2, so v(t) = v_nl (1 - exp(-t k_v / (2 m + m_r))).
    m = 0.01 + SERVO.reflected_mass_kg / 2
    model = _sliders()
    data = mujoco.MjData(model)
    data.ctrl[0] = 1.0  # 1 m away: the loop stays saturated
    v_nl = math.radians(750.0) * 0.02
    tau = 2 * m / SERVO.back_emf_damping_n_s_m
    times, speeds = [], []
    for _ in range(int(3 * tau / model.opt.timestep)):
        mujoco.mj_step(model, data)
        times.append(data.time)
        speeds.append(float(np.mean(data.qvel)))  # the tendon's velocity now (ten_velocity lags a step)
    expected = v_nl * (1 - np.exp(-np.array(times) / tau))
    # Semi-implicit Euler on a first-order decay: its error is O(dt / tau) = 2e-3 here.
    np.testing.assert_allclose(speeds, expected, rtol=0, atol=5e-3 * v_nl)
    assert abs(data.actuator_force[0]) == pytest.approx(SERVO.max_force_n)


def test_the_motor_model_does_not_slew_the_command():
    assert SERVO.command_slew_rad_s == math.inf
    assert ServoActuator(0.02, 0.216, 1.0, 0.1).command_slew_rad_s == 1.0  # "slew" keeps it
    with pytest.raises(ValueError, match="actuator.servo_model must be 'motor' or 'slew'"):
        ServoActuator(0.02, 0.216, 1.0, 0.1, "stepper")
