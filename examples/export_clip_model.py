"""Writes models/hcm_pneumatic_body/hcm_clip.xml from the scenario (builder + assembly)."""

import pathlib

import hcm_swim
from hcm_swim.assembly import export_mjcf

scenario = hcm_swim.load_scenario("hcm_pneumatic_body")
clip = hcm_swim.build_clip(scenario.geometry, scenario.material, scenario.resolution, scenario.options)
states = hcm_swim.assemble(clip, scenario.assembly)
out = pathlib.Path(__file__).resolve().parent.parent / "models" / "hcm_pneumatic_body" / "hcm_clip.xml"
export_mjcf(clip, states, out)
print(f"wrote {out}")
