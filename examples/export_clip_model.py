"""Writes models/<scenario>/hcm_clip.xml for the two fish bodies (builder + assembly): the clip on
the articulated ribbon, its rivet closed, with the keyframes ``assembled`` and
``assembled_mirror`` (each the whole state: the model steps from it as hcm-swim does).

    .venv/bin/python examples/export_clip_model.py
"""

import pathlib

import hcm_swim
from hcm_swim.ribbon.assembly import export_mjcf

MODELS = pathlib.Path(__file__).resolve().parent.parent / "models"

for name in ("hcm_pneumatic_body", "hcm_servo_body"):
    # In vacuum, as the model stands: the file carries no medium.
    scenario = hcm_swim.load_scenario(name, ["medium.name=vacuum"])
    clip = hcm_swim.build_clip(scenario.geometry, scenario.material, scenario.resolution, scenario.options)
    states = hcm_swim.assemble(clip, scenario.assembly)
    out = MODELS / name / "hcm_clip.xml"
    out.parent.mkdir(parents=True, exist_ok=True)
    export_mjcf(clip, states, out)
    print(f"wrote {out}")
