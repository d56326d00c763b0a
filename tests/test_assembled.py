"""The fish in its assembled state (hcm_swim/fish/assembled.py): the clip's assembled state is the
fish's, joint by joint; the mirror state is the mirror; a clip joint with no place in the fish
is caught, not dropped."""

import mujoco
import numpy as np
import pytest

from hcm_swim.fish import assembled
from hcm_swim.fish.assembled import assembled_fish
from hcm_swim.ribbon.assembly import assemble
from hcm_swim.scenario.trial_scenario import load_trial_scenario


@pytest.fixture(scope="module")
def hcm():
    return load_trial_scenario("fig3_pneumatic_hcm")


def _clip_alone(s, mirror=False):
    """The clip as assembled alone, from the cache the fish reads."""
    clip = assembled.clip_for_assembly(s.design, s.resolution)
    state = assemble(clip, s.assembly)[1 if mirror else 0]
    data = mujoco.MjData(clip.model)
    state.restore(clip, data)
    return clip, data, state


def test_the_fish_carries_the_clips_assembled_state_joint_by_joint(hcm):
    clip, clip_data, state = _clip_alone(hcm)
    fish, data = assembled_fish(hcm.design, hcm.resolution, hcm.assembly, water=hcm.water,
                                coefficients=hcm.coefficients)
    carried = 0
    for j in range(clip.model.njnt):
        name = clip.model.joint(j).name
        if mujoco.mj_name2id(fish.model, mujoco.mjtObj.mjOBJ_JOINT, name) < 0:
            continue
        a = clip.model.jnt_qposadr[j]
        b = fish.model.jnt_qposadr[fish.model.joint(name).id]
        assert data.qpos[b] == clip_data.qpos[a], name  # copied, bit for bit
        carried += 1
    assert carried >= 2 * hcm.resolution.elements  # every hinge of both halves, at least
    # The clip's tip angles, which set psi_l, are the assembled state's (the head is at the origin
    # with the core at its rear face, so the clip's frame is the fish's).
    for half, psi in fish.clip.tip_angles_deg(data).items():
        assert psi == pytest.approx(state.psi_l_deg[half], abs=1e-9)


def test_the_mirror_state_is_the_mirror(hcm):
    fish, data = assembled_fish(hcm.design, hcm.resolution, hcm.assembly, water=hcm.water,
                                coefficients=hcm.coefficients)
    _, mirrored = assembled_fish(hcm.design, hcm.resolution, hcm.assembly, water=hcm.water,
                                 coefficients=hcm.coefficients, mirror=True)
    up, down = fish.clip.tip_angles_deg(data), fish.clip.tip_angles_deg(mirrored)
    assert np.mean(list(up.values())) == pytest.approx(-np.mean(list(down.values())), abs=1e-6)
    assert abs(np.mean(list(up.values()))) > 20.0  # a bent clip, not the flat one


def test_a_clip_joint_the_fish_lacks_is_caught(hcm):
    # The HCM clip's bent hinges have no place in the reference fish (a straight strip, other
    # bodies): the transfer refuses instead of dropping them.
    from hcm_swim.fish.fish_model import build_fish

    clip, clip_data, _ = _clip_alone(hcm)
    ref = load_trial_scenario("fig3_pneumatic_reference")
    other = build_fish(ref.design, ref.resolution, water=ref.water, coefficients=ref.coefficients)
    with pytest.raises(RuntimeError, match="has no place in the fish"):
        assembled._transfer_state(clip.model, clip_data, other.model, mujoco.MjData(other.model))
