"""MJCF files of the fish (``models/<fish>/fish.xml``) and their water-tank scenes (``scene.xml``).

The fish file is the builder's model with the clip's rivet closed and a keyframe ``assembled``
(qpos and the actuator's hold position). MuJoCo cannot hold the water model (``fluid.py``, applied
per step from Python) nor the rods' reference frames (keyframes store qpos only; MuJoCo
re-propagates the frames on load), so these files are for viewing and for users' own
experiments; speed trials run through ``hcm-swim trial``.
"""

from __future__ import annotations

import pathlib

import mujoco

from hcm_swim import files
from hcm_swim.clip_model import ClipModel
from hcm_swim.fish_model import FishModel

SCENE = """<mujoco model="{name} in a water tank">
  <!-- The water tank around models/{name}/fish.xml. MuJoCo does not apply hcm-swim's water
       forces (hcm_swim/fluid.py): in the viewer the fish moves as in air. -->
  <include file="fish.xml"/>
  <visual>
    <headlight ambient="0.35 0.35 0.4" diffuse="0.5 0.5 0.5"/>
    <global offwidth="1280" offheight="720"/>
  </visual>
  <!-- The fish file carries the tank's floor and water surface (visual only) so that hcm-swim's
       videos show them too; the scene adds the light and cameras. -->
  <worldbody>
    <light name="tank_light" pos="0 0 1" dir="0 0 -1" directional="true"/>
    <camera name="follow" mode="trackcom" pos="0.05 -0.45 0.25" xyaxes="1 0 0 0 0.5 0.87"/>
    <camera name="top" mode="trackcom" pos="0.05 0 0.6" xyaxes="1 0 0 0 1 0"/>
  </worldbody>
</mujoco>
"""


def export_fish(fish: FishModel, data: mujoco.MjData, folder: pathlib.Path) -> None:
    """Writes ``fish.xml`` (rivet closed, keyframe ``assembled``) and ``scene.xml`` into ``folder``."""
    spec = fish.clip.spec.copy()
    if isinstance(fish.clip, ClipModel) and fish.clip.options.tip_joint == "rivet":
        for k, axis in enumerate("xyz"):
            eq = spec.equality(f"rivet_{axis}")
            values = list(eq.data)
            values[0] = float(fish.clip.closing_offset[k])
            eq.data = values
    spec.body("fin_root").quat = fish.model.body_quat[fish.model.body("fin_root").id].tolist()
    hold = float(data.ten_length[fish.model.tendon("core_push").id])
    spec.add_key(name="assembled", qpos=data.qpos.tolist(), ctrl=[hold])
    spec.modelname = fish.design.name
    folder.mkdir(parents=True, exist_ok=True)
    _write(folder / "fish.xml", spec.to_xml())
    _write(folder / "scene.xml", SCENE.format(name=fish.design.name))


def _write(path: pathlib.Path, text: str) -> None:
    files.write_bytes(path, text.encode())
