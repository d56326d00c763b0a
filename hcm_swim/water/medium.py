"""The medium around a mechanism experiment: vacuum, air or water (the ``[medium]`` table).

The paper measured its snaps (Fig. 1F) in air, and at the clip's tip speeds (~5-25 m/s) air's
quadratic drag on a 15 mm wide limb is of the order of the clip's driving force: the medium is part
of the experiment. It acts through the same quasi-steady model as the fish's water (fluid.py: drag,
skin friction, added mass along each face normal), on the ribbon's segments. Vacuum computes no
fluid at all.

Properties at 20 C and 1 atm: dry air rho = 1.204 kg/m^3, nu = 1.516e-5 m^2/s; fresh water
rho = 998 kg/m^3, nu = 1.0e-6 m^2/s (CRC Handbook of Chemistry and Physics, 97th ed., 6-1, 6-23).
"""

from __future__ import annotations

import dataclasses
import math

from hcm_swim.water import fluid
from hcm_swim.errors import InputError

PRESETS: dict[str, tuple[float, float]] = {
    "vacuum": (0.0, 0.0),
    "air": (1.204, 1.516e-5),
    "water": (998.0, 1.0e-6),
}


@dataclasses.dataclass(frozen=True)
class Medium:
    """What surrounds the clip.

    Attributes:
      name: "vacuum", "air" or "water" (the preset whose properties fill what is not given).
      density_kg_m3: rho [kg/m^3] (0 in vacuum).
      kinematic_viscosity_m2_s: nu [m^2/s].
    """

    name: str = "vacuum"
    density_kg_m3: float | None = None
    kinematic_viscosity_m2_s: float | None = None

    def __post_init__(self) -> None:
        if self.name not in PRESETS:
            raise InputError(f"medium.name must be one of {sorted(PRESETS)}, got {self.name!r}")
        rho, nu = PRESETS[self.name]
        if self.density_kg_m3 is None:
            object.__setattr__(self, "density_kg_m3", rho)
        if self.kinematic_viscosity_m2_s is None:
            object.__setattr__(self, "kinematic_viscosity_m2_s", nu)
        if self.name == "vacuum":
            if self.density_kg_m3 != 0.0:
                raise InputError(f"medium.density_kg_m3 must be 0 in vacuum, got {self.density_kg_m3} "
                                 "(hint: medium.name = 'air' with the density you want)")
            return
        if not (math.isfinite(self.density_kg_m3) and self.density_kg_m3 > 0):
            raise InputError(f"medium.density_kg_m3 must be a finite number > 0, got {self.density_kg_m3}")
        if not (math.isfinite(self.kinematic_viscosity_m2_s) and self.kinematic_viscosity_m2_s > 0):
            raise InputError("medium.kinematic_viscosity_m2_s must be a finite number > 0, got "
                             f"{self.kinematic_viscosity_m2_s}")

    @property
    def is_vacuum(self) -> bool:
        return self.name == "vacuum"

    def fluid(self) -> fluid.Water | None:
        """The fluid's properties for the water model, or None in vacuum."""
        if self.is_vacuum:
            return None
        return fluid.Water(self.density_kg_m3, self.kinematic_viscosity_m2_s)
