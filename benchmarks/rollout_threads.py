"""Parallel trials through MuJoCo's rollout threads: K fish swimming side by side, one thread or
several, in plain MuJoCo (the shipped models carry their water, the hcm.water plugin).

    .venv/bin/python benchmarks/rollout_threads.py [FISH ...] [--trials K] [--seconds S] [--threads 1 2]

Each trial starts from the model's assembled keyframe and is driven open-loop in its actuator's
control range at the scenario's beat, each with its own frequency (the scenario's, +-10 %), so the
trials differ. `mujoco.rollout.rollout(model, [data] * threads, ...)` steps them in C; the wall
time of the call is measured (threads: the wall clock is the measure; run on a quiet machine) and
the states checked equal between thread counts (each trial is stepped by one thread start to end).
"""

from __future__ import annotations

import argparse
import json
import math
import pathlib
import sys
import time

import mujoco
import numpy as np
from mujoco import rollout

import hcm_swim  # noqa: F401 - registers the hcm.water plugin
from hcm_swim.scenario.trial_scenario import load_trial_scenario

MODELS = pathlib.Path(__file__).resolve().parent.parent / "models"


def controls(model: mujoco.MjModel, frequencies_hz: np.ndarray, steps: int) -> np.ndarray:
    """(K, steps, nu) open-loop drives: each actuator swept over its ctrlrange at its trial's beat."""
    t = np.arange(steps) * model.opt.timestep
    low, high = model.actuator_ctrlrange[:, 0], model.actuator_ctrlrange[:, 1]
    phase = np.sin(2 * math.pi * frequencies_hz[:, None] * t[None, :])  # (K, steps)
    return 0.5 * (low + high) + 0.5 * (high - low) * phase[:, :, None]


def measure(fish: str, trials: int, seconds: float, thread_counts: list[int]) -> dict:
    model = mujoco.MjModel.from_xml_path(str(MODELS / fish / "scene.xml"))
    data = mujoco.MjData(model)
    mujoco.mj_resetDataKeyframe(model, data, 0)
    spec = mujoco.mjtState.mjSTATE_FULLPHYSICS
    state = np.zeros(mujoco.mj_stateSize(model, spec))
    mujoco.mj_getState(model, data, state, spec)
    steps = int(round(seconds / model.opt.timestep))
    beat = load_trial_scenario(fish).drive.frequency_hz
    frequencies = beat * np.linspace(0.9, 1.1, trials)
    ctrl = controls(model, frequencies, steps)
    initial = np.repeat(state[None, :], trials, axis=0)
    rows, reference = [], None
    for n in thread_counts:
        datas = [mujoco.MjData(model) for _ in range(n)]
        rollout.rollout(model, datas, initial, ctrl[:, :10], persistent_pool=n > 1)  # warm up the pool
        t0 = time.perf_counter()
        states, _ = rollout.rollout(model, datas, initial, ctrl, persistent_pool=n > 1)
        wall = time.perf_counter() - t0
        final = states[:, -1]
        if reference is None:
            reference = final
        rows.append({"threads": n, "wall_s": wall, "sim_s_per_wall_s": trials * seconds / wall,
                     "identical_to_one_thread": bool(np.array_equal(final, reference)),
                     "finite": bool(np.all(np.isfinite(final)))})
    rollout.shutdown_persistent_pool()
    base = rows[0]["wall_s"]
    for r in rows:
        r["speedup"] = base / r["wall_s"]
    return {"fish": fish, "trials": trials, "simulated_s_each": seconds, "timestep_s": model.opt.timestep,
            "rows": rows}


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("fish", nargs="*", default=["fig3_pneumatic_reference", "fig3_pneumatic_hcm"])
    parser.add_argument("--trials", type=int, default=4)
    parser.add_argument("--seconds", type=float, default=2.0)
    parser.add_argument("--threads", type=int, nargs="+", default=[1, 2])
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args(argv)
    results = [measure(f, args.trials, args.seconds, args.threads) for f in args.fish]
    if args.json:
        print(json.dumps(results, indent=2))
        return 0
    for r in results:
        print(f"{r['fish']}: {r['trials']} trials of {r['simulated_s_each']:g} s at {r['timestep_s'] * 1e6:.0f} us")
        for row in r["rows"]:
            print(f"  {row['threads']} thread(s): {row['wall_s']:.2f} s wall, {row['sim_s_per_wall_s']:.1f} "
                  f"simulated s per wall s, x{row['speedup']:.2f}, same states as one thread: "
                  f"{row['identical_to_one_thread']}, finite: {row['finite']}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
