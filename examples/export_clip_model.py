"""Writes models/hcm_pneumatic_body/hcm_clip.xml (builder + assembly).

Only the pneumatic body is shipped as MJCF: MuJoCo keyframes hold qpos but not the rods'
reference frames (mjSTATE_PLASTIC), and for the strongly twisted clips (servo body, theta = 20 deg)
the frames re-propagated on load differ enough to diverge (BADQACC) from the keyframe. Those run
from the saved full state instead (`hcm_swim.assemble`, `hcm-swim mechanism`).
"""

import pathlib

import hcm_swim
from hcm_swim.assembly import export_mjcf

MODELS = pathlib.Path(__file__).resolve().parent.parent / "models"

for name in ("hcm_pneumatic_body",):
    scenario = hcm_swim.load_scenario(name)
    clip = hcm_swim.build_clip(scenario.geometry, scenario.material, scenario.resolution, scenario.options)
    states = hcm_swim.assemble(clip, scenario.assembly)
    out = MODELS / name / "hcm_clip.xml"
    export_mjcf(clip, states, out)
    print(f"wrote {out}")
