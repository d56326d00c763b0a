"""The flex rod (the first wave's ribbon, same builder code as its clip) against Euler-Bernoulli closed
forms; the articulated rod's checks are in tests/test_articulated.py."""

import math

import mujoco
import numpy as np
import pytest

from hcm_swim.ribbon.clip_model import build_strip

from cantilever import EI, H, L, OMEGA_1, PLASTIC, SECTION, T, released_cantilever


def _tip(model, data, elements):
    return data.xpos[mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, f"strip_{elements}")]


def _static(model, force, steps, elements):
    data = mujoco.MjData(model)
    tip = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, f"strip_{elements}")
    for _ in range(steps):
        data.xfrc_applied[tip, :3] = force
        mujoco.mj_step(model, data)
    return data


def _deflection_error(n):
    model = build_strip(L, H, T, PLASTIC, n, timestep_s=1e-3, damping_s=2e-3)
    p = 3 * EI * 0.01 * L / L**3  # 1 % of L by delta = P L^3 / (3 E I)
    data = _static(model, [0, p, 0], 3000, n)
    assert np.all(np.isfinite(data.qpos))
    return _tip(model, data, n)[1] / (0.01 * L) - 1.0


def test_cantilever_tip_deflection_converges_first_order():
    # delta = P L^3 / (3 E I). The clamped first edge is rigid and the bending of its far vertex
    # is spread over half an edge on each side, so the rod behaves as clamped half an edge out:
    # delta_N ~ (L - l_e/2)^3, an O(1/N) error (-7.3 % at N = 20, -3.7 % at N = 40, measured).
    coarse, fine = _deflection_error(20), _deflection_error(40)
    assert -0.08 < coarse < 0
    assert abs(fine) < abs(coarse) / 1.8  # first order: halving l_e halves the error


def _free_vibration(n, periods, damping_s=0.0):
    """Tip lateral trace after release from the static cantilever curve (close to mode 1)."""
    model, data, tip = released_cantilever(n, 2e-5, damping_s)
    ys, ts = [], []
    for _ in range(int(periods * 2 * math.pi / OMEGA_1 / model.opt.timestep)):
        mujoco.mj_step(model, data)
        ys.append(data.xpos[tip][1])
        ts.append(data.time)
    return np.array(ts), np.array(ys)


def _frequency_error(n):
    ts, ys = _free_vibration(n, 2.5)
    up = np.flatnonzero((ys[:-1] < 0) & (ys[1:] >= 0))
    assert len(up) >= 2
    return 2 * math.pi / np.mean(np.diff(ts[up])) / OMEGA_1 - 1.0


def test_first_natural_frequency_converges_first_order():
    # omega_1 = 1.8751^2 sqrt(EI / (rho A L^4)) in vacuum. The same half-edge clamp offset as for
    # the deflection gives omega ~ 1/(L - l_e/2)^2: +5.2 % at N = 20 (measured), halving with l_e.
    coarse, fine = _frequency_error(20), _frequency_error(40)
    assert 0 < coarse < 0.06
    assert abs(fine) < abs(coarse) / 1.7


# The flex rod's lateral-torsional buckling is not tested here: measured, it buckles between 1.1 and
# 1.25 P_cr (0.3 / 0.7 / 2.4 / 33 mm lateral response at 0.9 / 1.1 / 1.2 / 1.5 P_cr, 24 elements),
# and a bracket wide enough to pass that asserts no physics. The articulated rod, the default
# ribbon, is tested against P_cr = 4.013 sqrt(EI GJ) / L^2 to 1 % (tests/test_articulated.py).


def test_material_damping_gives_the_loss_factor():
    # Free decay of the first mode: logarithmic decrement delta = 2 pi zeta, and the loss factor
    # eta = 2 zeta must be the one asked for (0.05 here, a larger value for a clean decay).
    # 15 %: the decay is read off four periods of a lumped 20-element rod.
    from hcm_swim.ribbon.clip_model import flex_damping_for_loss_factor

    eta = 0.05
    _, ys = _free_vibration(20, 4.5, flex_damping_for_loss_factor(eta, OMEGA_1, H, T))
    peaks = [ys[k] for k in range(1, len(ys) - 1) if ys[k] > ys[k - 1] and ys[k] >= ys[k + 1] and ys[k] > 0]
    assert len(peaks) >= 3
    decrement = np.log(peaks[0] / peaks[-1]) / (len(peaks) - 1)
    assert 2 * decrement / (2 * math.pi) == pytest.approx(eta, rel=0.15)


def test_torsional_stiffness():
    # A torque T on the last edge's twist joint twists the free end by T L_t / (G J), with J the
    # Saint-Venant constant of the thin rectangle (Roark). The twist acts over the n - 1 unclamped
    # edges, L_t = L - l_e (the clamped first edge does not twist). Measured: 0.0 %; 1 % allowed.
    n = 20
    model = build_strip(L, H, T, PLASTIC, n, timestep_s=1e-3, damping_s=2e-3)
    data = mujoco.MjData(model)
    joint = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_JOINT, "strip_twist")
    gj = PLASTIC.shear_modulus_pa * SECTION.torsion_constant_m4
    torque = 1e-4
    for _ in range(5000):
        data.qfrc_applied[model.jnt_dofadr[joint]] = torque
        mujoco.mj_step(model, data)
    twist = data.qpos[model.jnt_qposadr[joint]]
    assert twist == pytest.approx(torque * (L - L / n) / gj, rel=0.01)
