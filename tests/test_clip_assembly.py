"""The assembled clip: two mirror states of equal energy, psi_l convergence, the energy meter,
and shipped models stepping without MuJoCo warnings. The clip is the articulated ribbon unless a
test names the flex."""

import pathlib

import mujoco
import numpy as np
import pytest

from hcm_swim import MATERIALS, ClipOptions, Resolution, RibbonGeometry, assemble, build_clip
from hcm_swim.ribbon.clip_model import build_strip
from hcm_swim.stepping import ElasticEnergyMeter

PNEUMATIC = RibbonGeometry(-3.0, 6.0, 0.175, 0.015, 0.381e-3)
PLASTIC = MATERIALS["plastic"]
FLEX = ClipOptions(ribbon="flex")
MODELS = sorted((pathlib.Path(__file__).resolve().parent.parent / "models").glob("hcm_*/*.xml"))  # clip models; the fish: test_swim.py


@pytest.fixture(scope="module")
def states():
    clip = build_clip(PNEUMATIC, PLASTIC, Resolution(elements=40))
    return assemble(clip, use_cache=False)


def test_two_mirror_states_of_equal_energy(states):
    pos, neg = states
    psi_pos, psi_neg = np.mean(list(pos.psi_l_deg.values())), np.mean(list(neg.psi_l_deg.values()))
    assert psi_pos > 10 and psi_neg < -10
    # Mirror images: equal |psi_l| and energy. 1 % covers the settle residue (measured 0.3 %).
    assert abs(psi_neg) == pytest.approx(psi_pos, rel=0.01)
    assert neg.elastic_energy_j == pytest.approx(pos.elastic_energy_j, rel=0.01)
    assert pos.elastic_energy_j > 0


def test_rivet_is_closed(states):
    for st in states:
        assert st.rivet_gap_m < 1e-4 * PNEUMATIC.total_length_m


def test_psi_l_converges_with_elements():
    # Articulated ribbon (tip tangent extrapolated to the tip node, articulated.ChainReaders):
    # converged to 1 % from 16 elements, and within 2 % of the flex's 37.0 deg (the two ribbons'
    # discretisations differ); both mirror states exist at every resolution.
    psi = {}
    for n in (16, 24, 40):
        clip = build_clip(PNEUMATIC, PLASTIC, Resolution(elements=n))
        pos, neg = assemble(clip, use_cache=False)
        psi[n] = float(np.mean(list(pos.psi_l_deg.values())))
        assert np.mean(list(neg.psi_l_deg.values())) == pytest.approx(-psi[n], rel=0.01)
    assert psi[40] == pytest.approx(psi[24], rel=0.01)
    assert psi[24] == pytest.approx(psi[16], rel=0.01)
    assert psi[40] == pytest.approx(37.0, rel=0.02)


def test_ball_joint_gives_a_smaller_angle_than_the_rivet():
    # Flex ribbon (the articulated one has the rivet only): a ball joint transmits no moment.
    rivet, _ = assemble(build_clip(PNEUMATIC, PLASTIC, Resolution(elements=40), FLEX), use_cache=False)
    clip = build_clip(PNEUMATIC, PLASTIC, Resolution(elements=40), ClipOptions(tip_joint="ball", ribbon="flex"))
    ball, _ = assemble(clip, use_cache=False)
    assert 0 < abs(np.mean(list(ball.psi_l_deg.values()))) < abs(np.mean(list(rivet.psi_l_deg.values())))


def test_articulated_ribbon_refuses_the_ball_joint():
    with pytest.raises(ValueError, match="rivet tip joint only"):
        build_clip(PNEUMATIC, PLASTIC, Resolution(elements=24), ClipOptions(tip_joint="ball"))


def test_articulated_step_above_the_stability_limit_is_refused():
    # 40 elements: the chain's explicit limit is 43 us; 1 ms is refused with the step to use.
    with pytest.raises(ValueError, match=r"sim.timestep_s = 0.001 s is too large .* hint: sim.timestep_s <= 2"):
        build_clip(PNEUMATIC, PLASTIC, Resolution(elements=40, timestep_s=1e-3))


def test_energy_meter_matches_cantilever_work():
    # A static tip load P on a cantilever stores U = P delta / 2 (linear elasticity: the load is
    # sized for delta ~ 1 % of L); the meter integrates the spring forces' work along the damped
    # approach. 1 %: trapezoid rule and settle residue.
    length, n = 0.1, 20
    model = build_strip(length, 0.015, 0.381e-3, PLASTIC, n, timestep_s=1e-3, damping_s=2e-3)
    data = mujoco.MjData(model)
    tip = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, f"strip_{n}")
    meter = ElasticEnergyMeter(model, data)
    ei = PLASTIC.young_pa * 0.015 * 0.381e-3**3 / 12
    p = 3 * ei * 0.01 * length / length**3
    for _ in range(3000):
        data.xfrc_applied[tip, :3] = [0, p, 0]
        meter.step("test")
    energy = meter.sync()
    assert energy == pytest.approx(0.5 * p * data.xpos[tip][1], rel=0.01)


def test_unclosable_geometry_is_refused_by_the_builder():
    with pytest.raises(ValueError, match=r"closing angle .* <= 0"):
        build_clip(RibbonGeometry(-40.0, 2.0, 0.174, 0.02, 0.762e-3), PLASTIC)


@pytest.mark.parametrize("path", MODELS, ids=[p.parent.name for p in MODELS])
def test_shipped_models_step_without_warnings(path):
    model = mujoco.MjModel.from_xml_path(str(path))
    data = mujoco.MjData(model)
    for key in range(model.nkey):
        mujoco.mj_resetDataKeyframe(model, data, key)
        for _ in range(int(1.0 / model.opt.timestep)):
            mujoco.mj_step(model, data)
        assert np.all(np.isfinite(data.qpos))
        assert [w.number for w in data.warning] == [0] * len(data.warning)


def test_models_are_shipped():
    assert MODELS, "models/ holds no MJCF"


def test_mechanism_snaps_and_stays_flipped():
    # The whole mechanism run on the pneumatic body (24 elements, the step left to the builder, to
    # keep it short): the core-end push snaps the clip, which stays in its mirror state when let
    # go; the barrier is positive.
    from hcm_swim import run_mechanism_scenario

    summary = run_mechanism_scenario("hcm_pneumatic_body", ["sim.elements=24", "sim.timestep_s=auto"],
                                     use_cache=False).summary()
    assert summary["bistable"] is True
    assert summary["psi_l_mirror_deg"] == pytest.approx(-summary["psi_l_deg"], rel=0.01)
    assert 0 < summary["snap_time_s"] < 1.0
    assert summary["peak_tip_speed_deg_s"] > 100
    assert summary["u_barr_j"] > 0


def test_assembled_states_are_cached_and_reloaded(tmp_path, monkeypatch):
    # The second call loads the cache (identical state vectors); the cache file is complete.
    monkeypatch.setenv("HCM_SWIM_CACHE", str(tmp_path))
    clip = build_clip(PNEUMATIC, PLASTIC, Resolution(elements=24))
    first = assemble(clip)
    files = list(tmp_path.glob("assembled-*.npz"))
    assert len(files) == 1
    second = assemble(build_clip(PNEUMATIC, PLASTIC, Resolution(elements=24)))
    for a, b in zip(first, second):
        np.testing.assert_array_equal(a.state, b.state)
        assert a.psi_l_deg == b.psi_l_deg
