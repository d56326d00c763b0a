"""The water tank around a fish: pictures only (no contact, no mass), kept out of the robot.

The trial's model is the fish in its tank (``fish_model.build_fish`` adds it, so that videos show
the floor and the water surface); the robot file ``models/<fish>/fish.xml`` leaves the tank out
(``export.fish_spec`` removes it) and ``scene.xml`` puts the same tank around it.
"""

from __future__ import annotations

import mujoco

# name, size [m], position [m], colour: the floor 12 cm below the fish, the surface 7 cm above.
TANK_GEOMS = (("tank_floor", [3, 3, 0.01], [0, 0, -0.12], [0.75, 0.8, 0.85, 1]),
              ("water_surface", [3, 3, 0.0005], [0, 0, 0.07], [0.4, 0.65, 0.9, 0.12]))


def add_tank(spec: mujoco.MjSpec) -> None:
    """A directional light, the tank's floor and the water surface, and the headlight's levels."""
    for light in spec.lights:
        light.type = mujoco.mjtLightType.mjLIGHT_DIRECTIONAL
        light.dir = [0.3, 0.5, -1.0]
    spec.visual.headlight.ambient = [0.45, 0.45, 0.45]
    spec.visual.headlight.diffuse = [0.55, 0.55, 0.55]
    for name, size, pos, rgba in TANK_GEOMS:
        spec.worldbody.add_geom(name=name, type=mujoco.mjtGeom.mjGEOM_PLANE if name == "tank_floor"
                                else mujoco.mjtGeom.mjGEOM_BOX, size=size, pos=pos, rgba=rgba,
                                contype=0, conaffinity=0)


def remove_tank(spec: mujoco.MjSpec) -> None:
    """The robot alone: the tank's geoms and every light taken out of ``spec`` (in place)."""
    for name, *_ in TANK_GEOMS:
        geom = spec.geom(name)
        if geom is not None:
            spec.delete(geom)
    for light in list(spec.lights):
        spec.delete(light)


def scene_xml_geoms() -> str:
    """The tank's geoms as MJCF lines, for ``scene.xml``."""
    lines = []
    for name, size, pos, rgba in TANK_GEOMS:
        kind = "plane" if name == "tank_floor" else "box"
        lines.append(f'    <geom name="{name}" type="{kind}" size="{" ".join(map(str, size))}" '
                     f'pos="{" ".join(map(str, pos))}" rgba="{" ".join(map(str, rgba))}" contype="0" conaffinity="0"/>')
    return "\n".join(lines)
