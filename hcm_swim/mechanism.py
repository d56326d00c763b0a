"""The mechanism experiment: assemble, settle, snap by pushing the core end, measure.

The snap is triggered the way the paper describes it, by a point displacement at the core end:
with the core centre held (the theory's clamp), the out-of-plane (y) positions of the two ends of
the core segment (the kinks) are driven at a constant, slow speed (x and z stay free), towards the
side opposite the clip's bulge (Fig. 1F loads the clip over ~5 s, then the clip snaps). Turning
the core about its own axis is no trigger for a free clip: it only rotates it rigidly (measured).
When the tip angle has changed sign and the clip has settled, the core ends are brought back and
let go; a bistable clip stays in its new state. Along the slow push the stored elastic energy
rises to a maximum before the snap; the energy barrier is that maximum minus the assembled
state's energy (the paper's definition: the difference between the maximum and minimum strain
energy during a snap).
"""

from __future__ import annotations

import dataclasses
import math
import time
from typing import Callable

import mujoco
import numpy as np

from hcm_swim import metrics, stepping
from hcm_swim.assembly import AssembledState, AssemblySettings, assemble
from hcm_swim.clip_model import ClipModel, ClipOptions, Resolution, build_clip
from hcm_swim.geometry import RibbonGeometry
from hcm_swim.materials import Material
from hcm_swim.theory import TheoryResult, theory


@dataclasses.dataclass(frozen=True)
class SnapSettings:
    """The core-end push that triggers the snap.

    Attributes:
      push_speed_m_s: speed of the driven core ends [m/s]; slow against the snap.
      max_push_m: give up (no snap) beyond this push [m].
      settle_time_s: simulated time after the snap before the core ends are brought back [s].
      release_time_s: time to bring the core ends back to their start, then again to hold the
        clip after letting go of them [s].
    """

    push_speed_m_s: float = 0.005
    max_push_m: float = 0.015
    settle_time_s: float = 0.25
    release_time_s: float = 0.5

    def __post_init__(self) -> None:
        for field in ("push_speed_m_s", "max_push_m", "settle_time_s", "release_time_s"):
            if not getattr(self, field) > 0:
                raise ValueError(f"snap.{field} must be > 0, got {getattr(self, field)}")


@dataclasses.dataclass
class MechanismResult:
    """Theory and simulation side by side, plus the recorded snap."""

    theory: TheoryResult
    bistable: bool
    psi_l_deg: float
    psi_l_mirror_deg: float
    energy_assembled_j: float
    energy_mirror_j: float
    snap: metrics.SnapMeasure | None
    u_barr_j: float
    critical_push_m: float
    wall_time_s: float
    core_half_length_m: float  # L1, for the dimensionless barrier U_barr L1 / (E I_eta)
    time_s: np.ndarray = dataclasses.field(repr=False, default_factory=lambda: np.zeros(0))
    psi_deg: np.ndarray = dataclasses.field(repr=False, default_factory=lambda: np.zeros(0))
    push_m: np.ndarray = dataclasses.field(repr=False, default_factory=lambda: np.zeros(0))
    energy_j: np.ndarray = dataclasses.field(repr=False, default_factory=lambda: np.zeros(0))

    def summary(self) -> dict[str, float | bool | None]:
        """The JSON-able figures (``hcm-swim mechanism --json``)."""
        th = self.theory
        snap = self.snap
        ok = snap is not None and snap.snapped
        ei = th.weak_bending_stiffness_n_m2
        return {
            "bistable": self.bistable,
            "psi_l_deg": self.psi_l_deg,
            "psi_l_theory_deg": th.psi_l_deg,
            "psi_l_mirror_deg": self.psi_l_mirror_deg,
            "energy_assembled_j": self.energy_assembled_j,
            "energy_mirror_j": self.energy_mirror_j,
            "snap_time_s": snap.snap_time_s if ok else None,
            "snap_time_theory_s": th.snap_time_scale_s,
            "peak_tip_speed_deg_s": snap.peak_speed_deg_s if ok else None,
            "critical_push_mm": self.critical_push_m * 1e3 if ok else None,
            "u_barr_j": self.u_barr_j if ok else None,
            "u_barr_theory_j": th.u_barr_j,
            "u_barr_dimensionless": (self.u_barr_j * self.core_half_length_m / ei) if ok else None,
            "u_barr_dimensionless_theory": th.u_barr_dimensionless,
            "closing_angle_deg": th.closing_angle_deg,
            "wall_time_s": self.wall_time_s,
        }


def run_mechanism(geometry: RibbonGeometry, material: Material, resolution: Resolution = Resolution(),
                  options: ClipOptions = ClipOptions(), assembly: AssemblySettings = AssemblySettings(),
                  snap: SnapSettings = SnapSettings(), use_cache: bool = True,
                  on_step: Callable[[mujoco.MjModel, mujoco.MjData], None] | None = None) -> MechanismResult:
    """Assembles (or loads) the clip, snaps it by pushing the core end, and measures it.

    ``on_step(model, data)`` is called after every step of the push and the release (a video);
    it must only read the state.
    """
    t_wall = time.perf_counter()
    th = theory(geometry, material)
    if not geometry.is_closable:
        return MechanismResult(th, False, 0.0, 0.0, 0.0, 0.0, None, float("nan"), float("nan"),
                               time.perf_counter() - t_wall, geometry.core_half_length_m)
    clip = build_clip(geometry, material, resolution, options)
    pos, neg = assemble(clip, assembly, use_cache=use_cache)
    record = _snap(clip, pos, snap, on_step or (lambda model, data: None))
    measure = metrics.measure_snap(record["t"], record["psi"])
    bistable = bool(abs(_psi(pos)) > 1.0 and np.sign(_psi(pos)) == -np.sign(_psi(neg))
                    and measure.snapped and np.sign(record["psi_released"]) == -np.sign(_psi(pos)))
    u_barr, push_crit = float("nan"), float("nan")
    if measure.snapped:
        before = record["t"] <= measure.onset_time_s
        u_barr = float(np.max(record["energy"][before]) - pos.elastic_energy_j)
        push_crit = float(np.interp(measure.onset_time_s, record["t"], record["push"]))
    return MechanismResult(th, bistable, _psi(pos), _psi(neg), pos.elastic_energy_j, neg.elastic_energy_j,
                           measure, u_barr, abs(push_crit), time.perf_counter() - t_wall,
                           geometry.core_half_length_m, record["t"], record["psi"], record["push"],
                           record["energy"])


def _psi(state: AssembledState) -> float:
    return float(np.mean(list(state.psi_l_deg.values())))


def _snap(clip: ClipModel, start: AssembledState, settings: SnapSettings,
          on_step: Callable[[mujoco.MjModel, mujoco.MjData], None]) -> dict[str, np.ndarray]:
    m = clip.model
    data = mujoco.MjData(m)
    start.restore(clip, data)
    kinks = [mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_BODY, b) for b in clip.kink_bodies]
    y_start = tuple(float(data.xpos[k][1]) for k in kinks)
    clip.set_core_end_targets(y_start)
    clip.set_core_ends_held(data, True)
    meter = stepping.ElasticEnergyMeter(m, data, start.elastic_energy_j)
    dt = m.opt.timestep
    psi0 = _psi(start)
    # Push towards the side opposite to the bulge (the kinks sit on the bulge side).
    bulge = math.copysign(1.0, float(np.mean(y_start)))
    velocity = -bulge * settings.push_speed_m_s
    times, psis, pushes, energies = [], [], [], []
    push, snapped_at = 0.0, None
    while True:
        if snapped_at is None:
            push += velocity * dt
            if abs(push) > settings.max_push_m:
                break
        elif data.time - snapped_at > settings.settle_time_s:
            break
        clip.set_core_end_targets(tuple(y + push for y in y_start))
        meter.step("snap")
        on_step(m, data)
        psi = clip.mean_tip_angle_deg(data)
        times.append(data.time)
        psis.append(psi)
        pushes.append(push)
        energies.append(meter.energy_j)
        if snapped_at is None and np.sign(psi) != np.sign(psi0):
            snapped_at = data.time
    # Energies lag one step (see ElasticEnergyMeter): energies[k] belongs to the state before
    # step k; close the last step so that each energy sits on its own time.
    energy = np.r_[np.asarray(energies)[1:], meter.sync()] if energies else np.zeros(0)
    # Release: bring the core ends back to their start, let go of them, and hold.
    push_end = push
    release_steps = round(settings.release_time_s / dt)
    for i in range(release_steps):
        s = (i + 1) / release_steps
        clip.set_core_end_targets(tuple(y + push_end * (1.0 - s * s * (3.0 - 2.0 * s)) for y in y_start))
        meter.step("release")
        on_step(m, data)
    clip.set_core_ends_held(data, False)
    # Let go: nothing drives the clip any more, so its energy must not grow.
    watch = stepping.EnergyWatch("the free hold after release", meter.sync() + stepping.kinetic_energy_j(m, data))
    kinetic_prev = None
    for _ in range(release_steps):
        meter.step("release")
        on_step(m, data)
        if kinetic_prev is not None:  # the meter's energy is one step behind data.time
            watch.check(m, meter.energy_j + kinetic_prev, meter.energy_time_s)
        kinetic_prev = stepping.kinetic_energy_j(m, data)
    released = clip.mean_tip_angle_deg(data)
    return {"t": np.asarray(times), "psi": np.asarray(psis), "push": np.asarray(pushes),
            "energy": energy, "psi_released": released}
