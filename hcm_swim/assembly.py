"""Assembles the clip by simulation, and caches the assembled states.

Assembly does what the maker does: the flat ribbon's tips are brought together and riveted. The
rivet target is driven from the flat offset to zero along a smooth ramp, the ribbon buckles
laterally-torsionally, and the clip settles. The side it buckles to is chosen by a geometric
imperfection, a lateral (y) offset side * a * (s/l)^2 of every free vertex, s the arc length from
the core centre (a = imperfection_fraction * l): without it the flat closing path is a perfect
bifurcation and the side would be decided by round-off. The mirror state is assembled the same
way with the opposite imperfection; both are equilibria of the same model (same energy, psi_l of
opposite sign) and are kept, with the full MuJoCo state (``mjSTATE_INTEGRATION``, which includes the
rods' reference frames in ``mjSTATE_PLASTIC``), in an .npz cache keyed by everything that affects
them, so later runs start from them instead of re-assembling.
"""

from __future__ import annotations

import dataclasses
import hashlib
import json
import os
import pathlib
import sys

import mujoco
import numpy as np

from hcm_swim import files, stepping
from hcm_swim.clip_model import HALVES, ClipModel



@dataclasses.dataclass(frozen=True)
class AssemblySettings:
    """How the clip is closed.

    Attributes:
      closing_time_s: duration of the smooth closing ramp [s].
      settle_time_s: settling time after closing [s].
      settle_damping_s: Rayleigh damping used while assembling [s], a numerical device that
        removes the closing transient quickly; the material value is restored afterwards.
      imperfection_fraction: lateral imperfection amplitude a / l [-].
      max_gap_fraction: the assembled rivet gap must be below this fraction of the flat gap.
    """

    closing_time_s: float = 0.3
    settle_time_s: float = 0.7
    settle_damping_s: float = 0.01
    imperfection_fraction: float = 1e-2
    max_gap_fraction: float = 1e-2

    def __post_init__(self) -> None:
        for field in ("closing_time_s", "settle_time_s", "imperfection_fraction", "max_gap_fraction"):
            if not getattr(self, field) > 0:
                raise ValueError(f"assembly.{field} must be > 0, got {getattr(self, field)}")
        if self.settle_damping_s < 0:
            raise ValueError(f"assembly.settle_damping_s must be >= 0, got {self.settle_damping_s}")


@dataclasses.dataclass(frozen=True)
class AssembledState:
    """One stable state of the assembled clip."""

    side: int  # +1 or -1: the imperfection's sign
    state: np.ndarray  # mj_getState(..., mjSTATE_INTEGRATION)
    psi_l_deg: dict[str, float]  # per half
    elastic_energy_j: float
    rivet_gap_m: float

    def restore(self, clip: ClipModel, data: mujoco.MjData) -> None:
        """Loads this state into ``data`` (the clip's rivet target must be closed)."""
        clip.set_closing(1.0)
        clip.set_core_rotation(0.0)
        mujoco.mj_setState(clip.model, data, self.state, mujoco.mjtState.mjSTATE_INTEGRATION)
        mujoco.mj_forward(clip.model, data)


def cache_dir() -> pathlib.Path:
    """Where assembled states are kept: $HCM_SWIM_CACHE, else ~/.cache/hcm-swim."""
    return pathlib.Path(os.environ.get("HCM_SWIM_CACHE", pathlib.Path.home() / ".cache" / "hcm-swim"))


def cache_key(clip: ClipModel, settings: AssemblySettings) -> str:
    payload = {
        "geometry": dataclasses.asdict(clip.geometry),
        "material": dataclasses.asdict(clip.material),
        "resolution": dataclasses.asdict(clip.resolution),
        "options": dataclasses.asdict(clip.options),
        "settings": dataclasses.asdict(settings),
        "mujoco": mujoco.__version__,
        "code": _code_fingerprint(),
    }
    return hashlib.sha256(json.dumps(payload, sort_keys=True).encode()).hexdigest()[:20]


def _code_fingerprint() -> str:
    """Hash of the sources that decide an assembled state, so that a code change invalidates the
    cache without anyone having to remember to bump a version."""
    from hcm_swim import clip_model, geometry, materials, stepping

    digest = hashlib.sha256()
    for module in (clip_model, geometry, materials, stepping, sys.modules[__name__]):
        digest.update(pathlib.Path(module.__file__).read_bytes())
    return digest.hexdigest()[:16]


def assemble(clip: ClipModel, settings: AssemblySettings = AssemblySettings(),
             use_cache: bool = True) -> tuple[AssembledState, AssembledState]:
    """Returns the two assembled states (side +1, side -1), from the cache when present.

    Leaves the clip's rivet target closed.
    """
    path = cache_dir() / f"assembled-{cache_key(clip, settings)}.npz"
    if use_cache and path.exists():
        states = _load(path)
    else:
        states = tuple(_assemble_side(clip, settings, side) for side in (1, -1))
        if use_cache:
            _save(path, states)
    clip.set_closing(1.0)
    return states


def _assemble_side(clip: ClipModel, settings: AssemblySettings, side: int) -> AssembledState:
    m = clip.model
    material_damping = m.flex_damping.copy()
    m.flex_damping[:] = max(settings.settle_damping_s, clip.rayleigh_damping_s)
    try:
        data = mujoco.MjData(m)
        clip.set_closing(0.0)
        clip.set_core_rotation(0.0)
        _apply_imperfection(clip, data, side * settings.imperfection_fraction)
        mujoco.mj_forward(m, data)
        flat_gap = _rivet_gap(clip, data)
        ramp_steps = max(1, round(settings.closing_time_s / m.opt.timestep))
        settle_steps = round(settings.settle_time_s / m.opt.timestep)
        meter = stepping.ElasticEnergyMeter(m, data, energy_j=0.0)
        for i in range(ramp_steps + settle_steps):
            s = min(1.0, (i + 1) / ramp_steps)
            clip.set_closing(s * s * (3.0 - 2.0 * s))  # smoothstep: no jerk at either end
            meter.step("assembly")
    finally:
        m.flex_damping[:] = material_damping
    gap = _rivet_gap(clip, data)
    if gap > settings.max_gap_fraction * flat_gap:
        raise RuntimeError(
            f"assembly did not close the rivet: gap {gap * 1e3:.3f} mm of {flat_gap * 1e3:.2f} mm "
            "(hint: a longer assembly.closing_time_s or a smaller sim.timestep_s)")
    # The meter starts at U = 0 from the imperfect flat state; the imperfection's own energy is
    # O(imperfection^2) (~3e-4 of U_eq for the pneumatic body) and left out.
    data.qvel[:] = 0.0  # start at rest; the settle phase has removed the transient
    energy = meter.sync()
    state = np.empty(mujoco.mj_stateSize(m, mujoco.mjtState.mjSTATE_INTEGRATION))
    mujoco.mj_getState(m, data, state, mujoco.mjtState.mjSTATE_INTEGRATION)
    return AssembledState(side, state, clip.tip_angles_deg(data), energy, gap)


def _apply_imperfection(clip: ClipModel, data: mujoco.MjData, amplitude_fraction: float) -> None:
    m, l = clip.model, clip.geometry.half_length_m
    for name, _ in HALVES:
        pts = clip.flat_polylines[name]
        arc = np.r_[0.0, np.cumsum(np.linalg.norm(np.diff(pts, axis=0), axis=1))]
        for i, s in enumerate(arc):
            body_id = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_BODY, f"{name}_{i}")
            if body_id < 0:
                continue  # pinned vertex
            y_joint = m.body_jntadr[body_id] + 1  # flexcomp vertex bodies: slides x, y, z
            data.qpos[m.jnt_qposadr[y_joint]] = amplitude_fraction * l * (s / l) ** 2
    if clip.options.tip_joint == "rivet":
        rivet_y = m.jnt_qposadr[mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_JOINT, "rivet_pos_y")]
        data.qpos[rivet_y] += amplitude_fraction * l


def _rivet_gap(clip: ClipModel, data: mujoco.MjData) -> float:
    m = clip.model
    if clip.options.tip_joint == "rivet":
        a, b = (mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_BODY, n) for n in ("rivet_pos", "rivet_neg"))
        return float(np.linalg.norm(data.xpos[a] - data.xpos[b]))
    return float(np.linalg.norm(clip.vertices(data, "arm_pos")[-1] - clip.vertices(data, "arm_neg")[-1]))


def _save(path: pathlib.Path, states) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    arrays = {}
    for st in states:
        k = "pos" if st.side > 0 else "neg"
        arrays[f"{k}_state"] = st.state
        arrays[f"{k}_meta"] = np.array(json.dumps({
            "side": st.side, "psi_l_deg": st.psi_l_deg, "elastic_energy_j": st.elastic_energy_j,
            "rivet_gap_m": st.rivet_gap_m}))
    # Write to a temporary file and rename: a cache entry is complete or absent.
    with files.atomic_path(path) as tmp:
        np.savez(tmp, **arrays)


def _load(path: pathlib.Path):
    with np.load(path) as z:
        out = []
        for k in ("pos", "neg"):
            meta = json.loads(str(z[f"{k}_meta"]))
            out.append(AssembledState(meta["side"], z[f"{k}_state"].copy(), meta["psi_l_deg"],
                                      meta["elastic_energy_j"], meta["rivet_gap_m"]))
    return tuple(out)


def export_mjcf(clip: ClipModel, states: tuple[AssembledState, AssembledState], path: pathlib.Path) -> None:
    """Writes the clip as MJCF with the rivet closed and keyframes ``assembled`` / ``assembled_mirror``.

    The keyframes hold qpos only (MuJoCo keyframes carry no rod reference frames); loading one
    re-propagates the frames from the first edge, which is what the viewer needs.
    """
    spec = clip.spec.copy()
    if clip.options.tip_joint == "rivet":
        for k, axis in enumerate("xyz"):
            data = list(spec.equality(f"rivet_{axis}").data)
            data[0] = float(clip.closing_offset[k])
            spec.equality(f"rivet_{axis}").data = data
    else:
        data = list(spec.equality("rivet").data)
        data[3:6] = [0.0, 0.0, 0.0]
        spec.equality("rivet").data = data
    scratch = mujoco.MjData(clip.model)
    for name, st in (("assembled", states[0]), ("assembled_mirror", states[1])):
        mujoco.mj_setState(clip.model, scratch, st.state, mujoco.mjtState.mjSTATE_INTEGRATION)
        spec.add_key(name=name, qpos=scratch.qpos.tolist())
    files.write_bytes(path, spec.to_xml().encode())
