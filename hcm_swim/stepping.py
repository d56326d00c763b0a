"""The one place that advances MuJoCo, and detects divergence the step it happens."""

from __future__ import annotations

import contextlib
import math
import weakref
from typing import Callable, Iterator

import mujoco
import numpy as np

from hcm_swim.errors import RunError


class SimulationDiverged(RunError):
    """The state became non-finite, ran away, or MuJoCo flagged instability.

    Attributes: ``time_s`` (start of the failing step), ``cause`` (what was seen), ``where`` (the
    body of the offending DOF, when known).
    """

    def __init__(self, message: str, time_s: float = math.nan, cause: str = "", where: str = ""):
        super().__init__(message)
        self.time_s, self.cause, self.where = time_s, cause, where


FATAL_WARNINGS = (
    mujoco.mjtWarning.mjWARN_BADQACC,
    mujoco.mjtWarning.mjWARN_BADQVEL,
    mujoco.mjtWarning.mjWARN_BADQPOS,
)

# A point of these models moving faster than this has run away [m/s]. The fastest physical motion
# here is the steel clip's tip at the paper's ~14e3 deg/s over its ~87 mm arm (~21 m/s, Fig. 1F);
# swimming is ~1 m/s. A diverging implicit step inflates velocities by orders of magnitude within a
# few steps, long before MuJoCo's own 1e10 bound (mjWARN_BADQVEL) trips.
RUNAWAY_SPEED_M_S = 100.0

_slide_dofs: weakref.WeakKeyDictionary = weakref.WeakKeyDictionary()  # model -> slide DOFs


def step(model: mujoco.MjModel, data: mujoco.MjData, phase: str,
         forces: Callable[[mujoco.MjData], object] | None = None) -> None:
    """One step; raises SimulationDiverged naming the phase, time and a hint.

    ``forces(data)``, if given, runs between ``mj_step1`` and ``mj_step2`` (a fluid model writing
    ``qfrc_applied`` and the added mass); otherwise the step is a plain ``mj_step``.
    """
    time_s = data.time  # the failing step's start; MuJoCo resets data.time when it detects instability
    if forces is None:
        mujoco.mj_step(model, data)
    else:
        mujoco.mj_step1(model, data)
        forces(data)
        mujoco.mj_step2(model, data)
    check(model, data, phase, time_s)


def check(model: mujoco.MjModel, data: mujoco.MjData, phase: str, time_s: float) -> None:
    """Raises SimulationDiverged if the step that started at ``time_s`` went bad: a fatal MuJoCo
    warning (bad qacc/qvel/qpos, with the DOF MuJoCo names), a non-finite state, or a sliding
    DOF (a ribbon vertex, the head) faster than RUNAWAY_SPEED_M_S."""
    bad = [w for w in FATAL_WARNINGS if data.warning[w].number]
    cause, dof = "", -1
    if bad:
        cause = ", ".join(mujoco.mjtWarning(w).name for w in bad)
        dof = int(data.warning[bad[0]].lastinfo)
    elif not (np.isfinite(data.qpos).all() and np.isfinite(data.qvel).all()):
        cause = "non-finite state"
        dof = int(np.flatnonzero(~np.isfinite(data.qvel))[0]) if not np.isfinite(data.qvel).all() else -1
    else:
        slides = _slides(model)
        if slides.size:
            speeds = np.abs(data.qvel[slides])
            k = int(np.argmax(speeds))
            if speeds[k] > RUNAWAY_SPEED_M_S:
                cause = f"runaway velocity {speeds[k]:.3g} m/s > {RUNAWAY_SPEED_M_S:g} m/s"
                dof = int(slides[k])
    if not cause:
        return
    where = ""
    if 0 <= dof < model.nv:
        body = model.body(int(model.dof_bodyid[dof]))
        where = body.name or f"body {body.id}"
    raise SimulationDiverged(
        f"simulation diverged during {phase} at t = {time_s:.4f} s ({cause}"
        f"{' at ' + where if where else ''}); likely cause: the timestep "
        f"({model.opt.timestep * 1e3:g} ms) is too large for the stiffest element or constraint; "
        "hint: halve sim.timestep_s, or use fewer sim.elements (longer, softer elements; the articulated "
        "ribbon's stable step grows with the square of the element length), or on the flex ribbon a larger "
        "clip.rivet_inertia_kg_m2",
        time_s, cause, where)


def check_states(model: mujoco.MjModel, states: np.ndarray, spec: int, phase: str, start_times_s: np.ndarray,
                 scratch: mujoco.MjData) -> None:
    """``check`` on many states at once (rows of ``mj_getState(spec)``, which must hold the time,
    positions and velocities; ``start_times_s`` the time each state's step started): the
    non-finite and runaway checks in numpy, then ``check`` on the first bad one (in ``scratch``) for
    its message. MuJoCo's warnings are the caller's to check (they live in the MjData that stepped)."""
    nq_at = mujoco.mj_stateSize(model, int(mujoco.mjtState.mjSTATE_TIME))
    nv_at = mujoco.mj_stateSize(model, int(mujoco.mjtState.mjSTATE_TIME | mujoco.mjtState.mjSTATE_QPOS))
    qpos_qvel = states[:, nq_at:nv_at + model.nv]
    bad = ~np.isfinite(qpos_qvel).all(axis=1)
    slides = _slides(model)
    if slides.size:
        with np.errstate(invalid="ignore"):
            bad |= (np.abs(states[:, nv_at + slides]) > RUNAWAY_SPEED_M_S).any(axis=1)
    if not bad.any():
        return
    k = int(np.argmax(bad))
    mujoco.mj_setState(model, scratch, states[k], spec)
    check(model, scratch, phase, float(start_times_s[k]))
    raise AssertionError("check_states found a bad state that check passed")  # pragma: no cover


def kinetic_energy_j(model: mujoco.MjModel, data: mujoco.MjData) -> float:
    """0.5 v^T M v of the current state [J] (positions of this step's mj_step / mj_forward)."""
    mv = np.empty(model.nv)
    mujoco.mj_mulM(model, data, mv, data.qvel)
    return 0.5 * float(data.qvel @ mv)


class EnergyWatch:
    """Stops a phase without input (no drive, no external work) whose energy grows.

    The energy (elastic + kinetic) of an unforced, damped system can only fall; the discrete
    integrator and the soft equality constraints add round-off and a small constraint energy, so
    growth beyond ``tolerance`` of the energy at the phase's start, plus ``floor_j``, is divergence.
    """

    def __init__(self, phase: str, start_energy_j: float, tolerance: float = 0.05, floor_j: float = 1e-6):
        self.phase, self.limit_j = phase, start_energy_j * (1.0 + tolerance) + floor_j
        self.start_j = start_energy_j

    def check(self, model: mujoco.MjModel, energy_j: float, time_s: float) -> None:
        if not energy_j <= self.limit_j:
            raise SimulationDiverged(
                f"simulation diverged during {self.phase} at t = {time_s:.4f} s (energy grew without input: "
                f"{energy_j * 1e3:.4g} mJ from {self.start_j * 1e3:.4g} mJ); likely cause: the timestep "
                f"({model.opt.timestep * 1e3:g} ms) is too large for the stiffest element or constraint; "
                "hint: halve sim.timestep_s", time_s, "energy grew without input")


def _slides(model: mujoco.MjModel) -> np.ndarray:
    """Indices of the model's sliding DOFs (translations, in m/s), cached per model."""
    slides = _slide_dofs.get(model)
    if slides is None:
        slides = _slide_dofs[model] = np.flatnonzero(model.jnt_type[model.dof_jntid] == mujoco.mjtJoint.mjJNT_SLIDE)
    return slides


def warning_counts(data: mujoco.MjData) -> dict[str, int]:
    """MuJoCo's warning counters that fired (non-fatal ones included), by name."""
    return {mujoco.mjtWarning(i).name: int(w.number) for i, w in enumerate(data.warning) if w.number}


_quiet_depth = 0
_warning_handler = None  # the handler installed with set_warning_handler (None: MuJoCo's printer)


def set_warning_handler(handler) -> None:
    """Installs ``handler(message)`` for MuJoCo's warnings (None: MuJoCo's default printer), and
    remembers it so that ``quiet_mujoco_warnings`` puts it back."""
    global _warning_handler
    _warning_handler = handler
    mujoco.set_mju_user_warning(handler)


@contextlib.contextmanager
def quiet_mujoco_warnings() -> Iterator[None]:
    """Keeps MuJoCo's per-step warning text off stderr (the counters in mjData.warning still count,
    and fatal ones still raise through ``check``); restores the installed handler afterwards.
    Nests."""
    global _quiet_depth
    if _quiet_depth == 0:
        mujoco.set_mju_user_warning(lambda message: None)
    _quiet_depth += 1
    try:
        yield
    finally:
        _quiet_depth -= 1
        if _quiet_depth == 0:
            mujoco.set_mju_user_warning(_warning_handler)


class ElasticEnergyMeter:
    """Tracks the elastic energy of the rods by the work of MuJoCo's spring forces [J].

    MuJoCo's energy computation (``mjENBL_ENERGY``) left out the 1D-flex (rod) elasticity until
    4.2 (whose changelog adds its bending and twist), so, to give the same figure on every release, the
    stored energy is accumulated as U(q_{k+1}) = U(q_k) - dq_k . (f(q_k) + f(q_{k+1})) / 2, with f the
    conservative ``qfrc_spring`` (damping is in ``qfrc_damper``) and dq_k = dt * v_{k+1}, the
    discrete integrator's position increment: the trapezoid rule, O(dt^2) per step. ``mj_step``
    leaves f(q_k) of the step's start in ``qfrc_spring``, so the trapezoid for a step is closed one
    step later (no extra force evaluation); ``energy_j`` is the energy at ``energy_time_s``, one
    step behind ``data.time`` (call ``sync()`` to close it).
    """

    def __init__(self, model: mujoco.MjModel, data: mujoco.MjData, energy_j: float = 0.0):
        self.model, self.data = model, data
        self.energy_j = energy_j
        self.energy_time_s = data.time
        self._pending: tuple[np.ndarray, np.ndarray] | None = None  # (dq_k, f(q_k))

    def step(self, phase: str, forces: Callable[[mujoco.MjData], object] | None = None) -> None:
        step(self.model, self.data, phase, forces)
        self._close(self.data.qfrc_spring, self.data.time - self.model.opt.timestep)
        self._pending = (self.model.opt.timestep * self.data.qvel.copy(), self.data.qfrc_spring.copy())

    def sync(self) -> float:
        """Closes the last step (one force evaluation) and returns the energy at data.time [J]."""
        mujoco.mj_forward(self.model, self.data)
        self._close(self.data.qfrc_spring, self.data.time)
        self._pending = None
        return self.energy_j

    def _close(self, force_now: np.ndarray, time_now: float) -> None:
        if self._pending is not None:
            dq, f_old = self._pending
            self.energy_j -= 0.5 * float(dq @ (f_old + force_now))
            self.energy_time_s = time_now


class SpringEnergyMeter:
    """The elastic energy of a model whose strain energy is known in closed form (the articulated
    ribbon: the sum of its hinge springs' 1/2 k q^2), with ``ElasticEnergyMeter``'s interface:
    ``energy_j`` is the energy at ``energy_time_s``, here the state after the last step."""

    def __init__(self, model: mujoco.MjModel, data: mujoco.MjData, energy_of: Callable[[mujoco.MjData], float]):
        self.model, self.data, self._energy_of = model, data, energy_of
        self.energy_j = energy_of(data)
        self.energy_time_s = data.time

    def step(self, phase: str, forces: Callable[[mujoco.MjData], object] | None = None) -> None:
        step(self.model, self.data, phase, forces)
        self.energy_j, self.energy_time_s = self._energy_of(self.data), self.data.time

    def sync(self) -> float:
        return self.energy_j
