"""The mono-stable reference body: one flat, straight strip of the same plastic sheet.

The paper's reference fish uses "a mono-stable plastic sheet made of the same material and
actuated by the same actuators" (Fig. 3), and its tail swings about as far as the HCM fish's. The
strip runs from the head (its first edge clamped there, like the clip's core centre) to a rivet
body at its far end that carries the fin, as in the clip. The actuators push the strip's vertex
at the actuator length L_a from the clamp sideways, with the same actuator model as on the clip's
core ends (a lateral spring whose rest position the pressure moves, fish_model.PneumaticActuator),
through the same tendon name ``core_push``.

The object mimics the parts of ``ClipModel`` that the fish and the trial use (``model``,
``flat_polylines``, ``tip_tangents``, ``set_closing``), so the fish builder, the fluid model and
the trial treat both bodies alike.
"""

from __future__ import annotations

import dataclasses
import xml.etree.ElementTree as ET
from typing import Callable

import mujoco
import numpy as np

from hcm_swim.ribbon.clip_model import (Resolution, _add_rod, _fmt, first_bending_frequency_rad_s,
                                 flex_damping_for_loss_factor, mjcf_header)
from hcm_swim.ribbon.geometry import RibbonGeometry
from hcm_swim.ribbon.materials import Material

STRIP = "strip"


@dataclasses.dataclass(frozen=True)
class StripDesign:
    """The reference body's strip [m]."""

    length_m: float
    width_m: float
    thickness_m: float


@dataclasses.dataclass
class StripBody:
    spec: mujoco.MjSpec
    model: mujoco.MjModel
    flat_polylines: dict[str, np.ndarray]
    push_vertex: int
    ribbon = "flex"
    rivet_body = "rivet_pos"  # the body the fish's fin hangs on

    def tip_tangents(self, data: mujoco.MjData) -> dict[str, np.ndarray]:
        f = mujoco.mj_name2id(self.model, mujoco.mjtObj.mjOBJ_FLEX, STRIP)
        adr, num = self.model.flex_vertadr[f], self.model.flex_vertnum[f]
        x = data.flexvert_xpos[adr:adr + num]
        e = x[-1] - x[-2]
        return {STRIP: e / np.linalg.norm(e)}

    def polyline(self, data: mujoco.MjData, name: str = STRIP) -> np.ndarray:
        """The strip's line in the world (its vertices) [m], for pictures and logs."""
        f = mujoco.mj_name2id(self.model, mujoco.mjtObj.mjOBJ_FLEX, STRIP)
        adr, num = self.model.flex_vertadr[f], self.model.flex_vertnum[f]
        return data.flexvert_xpos[adr:adr + num].copy()

    def set_closing(self, fraction: float) -> None:
        """Nothing to close: the strip has no prestress."""


def build_strip_body(strip: StripDesign, material: Material, resolution: Resolution, push_distance_m: float,
                     customize_xml: Callable[[ET.Element], None], customize_spec: Callable[[mujoco.MjSpec], None],
                     rivet_mass_kg: float, rivet_inertia_kg_m2: float, gravity: bool = True) -> StripBody:
    """Builds the strip fish body; ``customize_xml`` mounts it on the head, ``customize_spec`` adds
    the actuators (on the tendon ``core_push``, here the y slide of the pushed vertex)."""
    n = max(6, resolution.elements // 2)  # as many elements as one half of a clip
    points = np.column_stack([np.linspace(0.0, strip.length_m, n + 1), np.zeros(n + 1), np.zeros(n + 1)])
    push = int(np.clip(round(push_distance_m / (strip.length_m / n)), 2, n - 2))
    # Rayleigh damping for the material's loss factor at the strip's own first bending frequency.
    as_ribbon = RibbonGeometry(theta_deg=0.0, gamma_s=2.0, total_length_m=2 * strip.length_m,
                               width_m=strip.width_m, thickness_m=strip.thickness_m)
    beta = flex_damping_for_loss_factor(material.loss_factor, first_bending_frequency_rad_s(as_ribbon, material),
                                        strip.width_m, strip.thickness_m)
    root, world = mjcf_header("hcm_reference_strip", resolution, gravity)
    core = ET.SubElement(world, "body", name="core")
    _add_rod(core, STRIP, points, strip.width_m, strip.thickness_m, material, beta, resolution.solref_timeconst_s,
             [0, 1, n - 1, n])
    rivet = ET.SubElement(world, "body", name="rivet_pos", pos=_fmt(points[-1]))
    for axis, vec in zip("xyz", ("1 0 0", "0 1 0", "0 0 1")):
        ET.SubElement(rivet, "joint", name=f"rivet_pos_{axis}", type="slide", axis=vec)
    for axis, vec in zip("zyx", ("0 0 1", "0 1 0", "1 0 0")):
        ET.SubElement(rivet, "joint", name=f"rivet_pos_r{axis}", type="hinge", axis=vec)
    ET.SubElement(rivet, "inertial", pos="0 0 0", mass=_fmt([rivet_mass_kg]), diaginertia=_fmt([rivet_inertia_kg_m2] * 3))
    customize_xml(root)
    spec = mujoco.MjSpec.from_string(ET.tostring(root, encoding="unicode"))
    spec.body(f"{STRIP}_{push}").joints[1].name = "core_end_pos_y"
    rho_a = material.density_kg_m3 * strip.width_m * strip.thickness_m
    lumped = rho_a * strip.length_m / n * np.r_[0.5, np.ones(n - 1), 0.5]
    for i in range(2, n - 1):
        body = spec.body(f"{STRIP}_{i}")
        body.mass, body.inertia = float(lumped[i]), [1e-12] * 3
    spec.body("rivet_pos").mass = rivet_mass_kg + float(lumped[-2:].sum())
    flex = spec.flexes[0]
    bodies, verts = list(flex.vertbody), np.array(flex.vert).reshape(-1, 3)
    for k in (n - 1, n):
        bodies[k] = "rivet_pos"
        verts[k] = points[k] - points[-1]
    flex.vertbody, flex.vert = bodies, verts.ravel().tolist()
    customize_spec(spec)
    model = spec.compile()
    return StripBody(spec, model, {STRIP: points}, push)
