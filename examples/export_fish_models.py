"""Writes models/<fish>/fish.xml and scene.xml for the three fish (builder + cached assembly):
each carries its water (the hcm.water plugin) and its drive's control range.

    .venv/bin/python examples/export_fish_models.py
    .venv/bin/python -c "import hcm_swim, mujoco.viewer; mujoco.viewer.launch_from_path('models/fig4_servo/scene.xml')"
"""

import pathlib

from hcm_swim.fish.export import export_fish
from hcm_swim.fish.assembled import assembled_fish
from hcm_swim.scenario.trial_scenario import load_trial_scenario

MODELS = pathlib.Path(__file__).resolve().parent.parent / "models"

for name in ("fig3_pneumatic_hcm", "fig3_pneumatic_reference", "fig4_servo"):
    s = load_trial_scenario(name)
    fish, data = assembled_fish(s.design, s.resolution, s.assembly, water=s.water, coefficients=s.coefficients)
    export_fish(fish, data, MODELS / name, s.drive, s.terms)
    print(f"wrote {MODELS / name / 'fish.xml'} and scene.xml")
