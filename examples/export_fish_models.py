"""Writes models/<fish>/fish.xml and scene.xml for the three fish (builder + cached assembly).

    .venv/bin/python examples/export_fish_models.py
    .venv/bin/python -m mujoco.viewer --mjcf models/fig3_pneumatic_hcm/scene.xml
"""

import pathlib

from hcm_swim.export import export_fish
from hcm_swim.swim import prepare
from hcm_swim.trial_scenario import load_trial_scenario

MODELS = pathlib.Path(__file__).resolve().parent.parent / "models"

for name in ("fig3_pneumatic_hcm", "fig3_pneumatic_reference", "fig4_servo"):
    s = load_trial_scenario(name)
    fish, data = prepare(s.design, s.resolution, s.assembly, water=s.water, coefficients=s.coefficients)
    export_fish(fish, data, MODELS / name)
    print(f"wrote {MODELS / name / 'fish.xml'} and scene.xml")
