"""The one place that advances MuJoCo, and detects divergence the step it happens."""

from __future__ import annotations

import contextlib
from typing import Iterator

import mujoco
import numpy as np


class SimulationDiverged(RuntimeError):
    """The state became non-finite or MuJoCo flagged instability."""


_FATAL_WARNINGS = (
    mujoco.mjtWarning.mjWARN_BADQACC,
    mujoco.mjtWarning.mjWARN_BADQVEL,
    mujoco.mjtWarning.mjWARN_BADQPOS,
)


def step(model: mujoco.MjModel, data: mujoco.MjData, phase: str) -> None:
    """One mj_step; raises SimulationDiverged naming the phase, time and a hint."""
    time_s = data.time  # the failing step's start; MuJoCo resets data.time when it detects instability
    mujoco.mj_step(model, data)
    check(model, data, phase, time_s)


def step2(model: mujoco.MjModel, data: mujoco.MjData, phase: str, time_s: float) -> None:
    """The second half of a split step (after ``mj_step1`` and the caller's forces), checked like ``step``."""
    mujoco.mj_step2(model, data)
    check(model, data, phase, time_s)


def check(model: mujoco.MjModel, data: mujoco.MjData, phase: str, time_s: float) -> None:
    """Raises SimulationDiverged if the step that started at ``time_s`` went bad."""
    bad = [w for w in _FATAL_WARNINGS if data.warning[w].number]
    if bad or not np.isfinite(data.qpos).all():
        names = ", ".join(mujoco.mjtWarning(w).name for w in bad) or "non-finite qpos"
        raise SimulationDiverged(
            f"simulation diverged during {phase} at t = {time_s:.4f} s ({names}); "
            f"hint: halve sim.timestep_s (now {model.opt.timestep:g} s) or raise sim.solver_iterations")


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

    MuJoCo's energy computation (``mjENBL_ENERGY``) leaves out the 1D-flex (rod) elasticity, so the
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

    def step(self, phase: str) -> None:
        step(self.model, self.data, phase)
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
