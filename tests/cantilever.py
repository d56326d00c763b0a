"""A rod cantilever (the clip's rod builder) released from its static shape, shared by the rod
closed-form tests and the timestep-convergence test."""

import math

import mujoco
import numpy as np

from hcm_swim import MATERIALS, RectangularSection
from hcm_swim.ribbon.clip_model import build_strip

PLASTIC = MATERIALS["plastic"]
L, H, T = 0.1, 0.015, 0.381e-3  # length, width, thickness [m]
SECTION = RectangularSection(H, T)
EI = PLASTIC.young_pa * SECTION.weak_inertia_m4
OMEGA_1 = 1.8751**2 * math.sqrt(EI / (PLASTIC.density_kg_m3 * SECTION.area_m2 * L**4))  # [rad/s]


def released_cantilever(n, timestep_s, damping_s=0.0):
    """(model, data, tip body id) with the tip bent 1 mm along the static cantilever curve (close
    to mode 1) and at rest."""
    model = build_strip(L, H, T, PLASTIC, n, timestep_s=timestep_s, damping_s=damping_s)
    data = mujoco.MjData(model)
    tip = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, f"strip_{n}")
    x = np.linspace(0, L, n + 1)
    shape = (x / L) ** 2 * (3 - x / L) / 2 * 1e-3
    for i in range(2, n + 1):
        body = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, f"strip_{i}")
        data.qpos[model.jnt_qposadr[model.body_jntadr[body] + 1]] = shape[i]
    return model, data, tip
