"""The paper's open-loop drive through the dm_control environment, and the trial's speed back.

Trains nothing: it steps ``hcm_swim.envs.load(SCENARIO)`` with the square-wave drive of the
speed trials (``envs.open_loop_action``), records the head and tail after every control step,
measures the steady speed as ``hcm-swim trial`` does (analysis.summarize) and runs the trial itself
for comparison. The control period is the physics step here, so that the drive switches on the
same steps as in the trial.

    .venv/bin/python examples/env_open_loop.py fig3_pneumatic_reference
    .venv/bin/python examples/env_open_loop.py fig4_servo --set sim.elements=24 --set trial.duration_s=2
"""

from __future__ import annotations

import argparse
import json

import numpy as np

import hcm_swim
from hcm_swim.trial import analysis
from hcm_swim import envs


def run(scenario_name: str, overrides: list[str]) -> dict:
    scenario = hcm_swim.load_trial_scenario(scenario_name, overrides)
    env = envs.load(scenario_name, overrides=overrides, control_timestep_s=scenario.resolution.timestep_s)
    physics = env.physics
    time_step = env.reset()
    side = envs.snapping_side(physics)
    rows, rewards = [], []

    def record() -> None:
        x, y, yaw = physics.head_pose()
        rows.append((physics.time(), x, y, yaw, np.degrees(time_step.observation["tail_angle"][0]),
                     physics.fish.trailing_edge_lateral_m(physics.data.ptr)))

    record()
    while not time_step.last():
        time_step = env.step(envs.open_loop_action(physics, physics.time(), side))
        rewards.append(time_step.reward)
        record()
    t, x, y, yaw, psi, te = np.array(rows).T
    summary = analysis.summarize(t, np.column_stack([x, y]), np.unwrap(yaw), psi, te, scenario.drive.frequency_hz,
                                 scenario.settings.transient_s, scenario.design.body_length_m)
    trial = hcm_swim.run_trial_scenario(scenario)
    return {"scenario": scenario.name, "environment_speed_bl_s": summary.speed_bl_s,
            "trial_speed_bl_s": trial.summary.speed_bl_s,
            "relative_difference": summary.speed_bl_s / trial.summary.speed_bl_s - 1.0,
            "mean_reward_m_s": float(np.mean(rewards)), "control_steps": len(rewards)}


def main(argv: list[str] | None = None) -> dict:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("scenario", nargs="?", default="fig3_pneumatic_reference")
    parser.add_argument("--set", dest="overrides", action="append", default=[], metavar="SECTION.KEY=VALUE")
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args(argv)
    try:
        out = run(args.scenario, args.overrides)
    except hcm_swim.ScenarioError as err:
        parser.exit(2, f"env_open_loop: error: {err}\n")
    if args.json:
        print(json.dumps(out, indent=2))
    else:
        print(f"{out['scenario']}: environment {out['environment_speed_bl_s']:.4f} BL/s, trial "
              f"{out['trial_speed_bl_s']:.4f} BL/s ({100 * out['relative_difference']:+.3f} %); mean reward "
              f"{out['mean_reward_m_s']:.4f} m/s over {out['control_steps']} control steps")
    return out


if __name__ == "__main__":
    main()
