"""The articulated rod (hcm_swim/ribbon/articulated.py) against closed forms and an independent rod code.

The strip is the paper's PETG sheet, 87.5 mm x 15 mm x 0.381 mm (one half of the clip), clamped
at x = 0. Closed forms: Timoshenko & Gere (lateral-torsional buckling), Euler-Bernoulli
(deflection, frequency), Saint-Venant torsion with Roark's J (shared/reference/physics-references.md).
"""

import math

import mujoco
import numpy as np
import pytest
import scipy.integrate
import scipy.linalg

from hcm_swim import MATERIALS
from hcm_swim.ribbon.articulated import ChainSection, build_strip, linear_stability_limit_s

PLASTIC = MATERIALS["plastic"]
L, H, T = 0.0875, 0.015, 0.381e-3
SECTION = ChainSection(H, T, PLASTIC)
EI, GJ = SECTION.weak_bending_stiffness_n_m2, SECTION.torsional_stiffness_n_m2


def _strip(n, fraction=0.4):
    model, chain = build_strip(L, H, T, PLASTIC, n, 1e-5)
    model.opt.timestep = fraction * linear_stability_limit_s(model)
    return model, chain


def _settle(model, force, torque=(0.0, 0.0, 0.0), data=None, time_s=0.5, rate=60.0):
    """Static equilibrium under a dead load at the tip: steps with the velocities damped at
    ``rate`` [1/s] (faster than the strip's first mode, 60 rad/s, so 0.5 s settles it to 1e-9)."""
    data = data or mujoco.MjData(model)
    site = model.site("tip").id
    decay = math.exp(-rate * model.opt.timestep)
    for _ in range(round(time_s / model.opt.timestep)):
        _load(model, data, site, force, torque)
        mujoco.mj_step(model, data)
        data.qvel[:] *= decay
    return data


def _load(model, data, site, force, torque=(0.0, 0.0, 0.0)):
    data.qfrc_applied[:] = 0.0
    mujoco.mj_applyFT(model, data, np.asarray(force, float), np.asarray(torque, float), data.site_xpos[site],
                      int(model.site_bodyid[site]), data.qfrc_applied)


def test_small_tip_deflection_converges_at_second_order():
    # delta = P L^3 / (3 EI); the chain's error is exactly 1 / (2 N^2) (nodes' Voronoi springs),
    # so 0.5 % at 10 segments, a quarter of it at 20. 0.05 %: the settle residue.
    p = 3 * EI * 1e-3 * L / L**3  # 0.1 % of L: linear
    errors = {}
    for n in (10, 20):
        model, _ = _strip(n)
        data = _settle(model, (0.0, p, 0.0))
        errors[n] = data.site_xpos[model.site("tip").id][1] / (p * L**3 / (3 * EI)) - 1
        assert errors[n] == pytest.approx(1 / (2 * n * n), abs=5e-4)
    assert abs(errors[10]) < 0.02


def test_twist_under_a_tip_torque_is_exact():
    # phi = T L / (G J): the twist hinges in series, G J / l each.
    torque = GJ * 1e-3 / L
    model, chain = _strip(10)
    data = _settle(model, (0.0, 0.0, 0.0), (torque, 0.0, 0.0))
    r = data.xmat[model.body(chain.tip_body).id].reshape(3, 3)
    assert math.atan2(r[2, 1], r[1, 1]) == pytest.approx(torque * L / GJ, rel=1e-6)


@pytest.mark.parametrize("n", [10, 20])
def test_first_bending_frequency(n):
    # omega_1 = 1.8751^2 sqrt(E I / (rho A L^4)) (clamped-free): -0.46 % at 10 segments, -0.11 % at
    # 20 (second order; the rigid segments' rotational inertia), within 2 %. Generalised eigenvalues
    # of the hinge springs against MuJoCo's mass matrix.
    model, _ = _strip(n)
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    mass = np.zeros((model.nv, model.nv))
    mujoco.mj_fullM(model, data, mass)
    omega = np.sqrt(scipy.linalg.eigh(np.diag(model.jnt_stiffness[model.dof_jntid]), mass, eigvals_only=True))
    closed = 1.8751**2 * math.sqrt(EI / (SECTION.mass_per_length_kg_m * L**4))
    assert omega[0] == pytest.approx(closed, rel=0.02)


@pytest.mark.parametrize("n", [10, 20])
def test_lateral_torsional_buckling_load(n):
    # P_cr = 4.013 sqrt(E I_w G J) / L^2 for a tip load through the centroid in the stiff plane
    # (Timoshenko & Gere, ch. 6): the smallest P at which the elastic stiffness plus the load's
    # geometric stiffness (d(J^T F)/dq at the straight strip) is singular. -0.24 % at 10 segments,
    # -0.06 % at 20; within 1 %.
    model, _ = _strip(n)
    data = mujoco.MjData(model)
    site = model.site("tip").id

    def generalised_load(q):
        data.qpos[:] = q
        mujoco.mj_kinematics(model, data)
        mujoco.mj_comPos(model, data)
        jac = np.zeros((3, model.nv))
        mujoco.mj_jacSite(model, data, jac, None, site)
        return jac.T @ np.array([0.0, 0.0, 1.0])

    geometric = np.zeros((model.nv, model.nv))
    for j in range(model.nv):
        q = np.zeros(model.nq)
        q[j] = 1e-7
        plus = generalised_load(q)
        q[j] = -1e-7
        geometric[:, j] = (plus - generalised_load(q)) / 2e-7
    elastic = np.diag(model.jnt_stiffness[model.dof_jntid])
    loads = scipy.linalg.eigvals(elastic, 0.5 * (geometric + geometric.T))
    loads = np.abs(loads[np.isfinite(loads) & (np.abs(loads.imag) < 1e-9 * np.abs(loads))].real)
    assert loads.min() == pytest.approx(4.0126 * math.sqrt(EI * GJ) / L**2, rel=0.01)


def _elastica_tip_deflection(load_n: float) -> float:
    """Tip deflection of a cantilever under a dead tip load normal to it (the inextensible
    elastica): theta' = m / EI, m' = -P cos(theta), theta(0) = 0, m(L) = 0; y = int sin(theta)."""
    s = np.linspace(0.0, L, 201)

    def rhs(_, y):
        return np.vstack([y[1] / EI, -load_n * np.cos(y[0]), np.sin(y[0])])

    def bc(a, b):
        return np.array([a[0], b[1], a[2]])

    guess = np.vstack([np.zeros_like(s), load_n * (L - s), np.zeros_like(s)])
    sol = scipy.integrate.solve_bvp(rhs, bc, s, guess, tol=1e-10, max_nodes=100000)
    assert sol.success
    return float(sol.y[2, -1])


def test_large_deflection_against_the_elastica():
    # 0.05 N in the thin direction bends the strip to a tip deflection of 62 % of its length:
    # within 0.5 % at 10 segments (measured 0.44 %), 0.2 % at 20 (0.11 %).
    closed = _elastica_tip_deflection(0.05)
    for n, tolerance in ((10, 0.005), (20, 0.002)):
        model, _ = _strip(n)
        data = _settle(model, (0.0, 0.05, 0.0), time_s=0.4)
        assert data.site_xpos[model.site("tip").id][1] == pytest.approx(closed, rel=tolerance)


def _released_lateral_torsional(n, fraction=0.4):
    # The peer case (benchmarks/peers/pyelastica_strip.py): a dead load of 0.05 N in -y bends the
    # strip, a sideways 2 mN in z is added, the strip settles; the 2 mN is released at rest and the
    # tip's z oscillates, undamped. Returns the static sideways offset [m] and the period [s].
    model, _ = _strip(n, fraction)
    site = model.site("tip").id
    data = _settle(model, (0.0, -0.05, 2e-3), time_s=0.4)
    offset = float(data.site_xpos[site][2])
    data.qvel[:] = 0.0
    z, t = [], []
    for _ in range(round(0.13 / model.opt.timestep)):
        _load(model, data, site, (0.0, -0.05, 0.0))
        mujoco.mj_step(model, data)
        z.append(data.site_xpos[site][2])
        t.append(data.time)
    z, t = np.asarray(z) - np.mean(z), np.asarray(t)
    up = np.flatnonzero((z[:-1] < 0) & (z[1:] >= 0))
    crossings = t[up] - z[up] * (t[up + 1] - t[up]) / (z[up + 1] - z[up])
    return offset, float(np.mean(np.diff(crossings))), np.ptp(z) / 2


def test_released_strip_against_pyelastica():
    # PyElastica 1.0.0 on the same case converges at first order in its elements (its clamp makes
    # the first element rigid); extrapolated from 80 / 160 elements: offset 0.3458 mm, period
    # 30.57 ms, and a 3-D Kirchhoff-rod solve in scipy gives the offset 0.3457 mm
    # (benchmarks/peers/README.md). The chain at 20 segments: 0.3418 mm (-1.2 %), 30.36 ms (-0.7 %);
    # the band is 5 %.
    offset, period, amplitude = _released_lateral_torsional(20)
    assert offset == pytest.approx(0.3458e-3, rel=0.05)
    assert period == pytest.approx(30.57e-3, rel=0.05)
    # No numerical damping: the oscillation's amplitude is the released offset (1 %: the static
    # part of the z under the remaining load is subtracted as the mean).
    assert amplitude == pytest.approx(offset, rel=0.02)


def test_released_period_does_not_depend_on_the_step():
    # Halving dt moves the period by less than 0.1 % (measured 0.02 %): the motion follows time.
    _, period, _ = _released_lateral_torsional(10, 0.4)
    _, period_half, _ = _released_lateral_torsional(10, 0.2)
    assert period_half == pytest.approx(period, rel=1e-3)


def test_stability_limit_is_where_euler_diverges():
    # 2 / omega_max of the free chain is the semi-implicit Euler limit: stable just below it,
    # unstable just above it (the strip at 10 segments, 3000 steps from random velocities).
    model, _ = _strip(10)
    limit = linear_stability_limit_s(model)

    def stable(dt):
        model.opt.timestep = dt
        data = mujoco.MjData(model)
        data.qvel[:] = np.random.default_rng(0).normal(size=model.nv) * 1e-3
        for _ in range(3000):
            mujoco.mj_step(model, data)
        # MuJoCo resets a diverged state to rest (and counts a warning): look at both.
        diverged = data.warning[mujoco.mjtWarning.mjWARN_BADQACC].number > 0
        return bool(not diverged and np.isfinite(data.qvel).all() and np.abs(data.qvel).max() < 1.0)

    assert stable(0.97 * limit)
    assert not stable(1.03 * limit)
