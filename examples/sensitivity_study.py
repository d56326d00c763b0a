"""Sensitivity of the three speed trials to every uncertain modelling choice (docs/swimming.md).

Each row re-runs a trial with one ``--set`` override and reports the speed, the tail's peak
angular speed and the change from the shipped scenario. Run from the repository root:

    .venv/bin/python examples/sensitivity_study.py --out sensitivity.json

(~40 trials, ~8 minutes on a 2-core machine).
"""

from __future__ import annotations

import argparse
import pathlib

import hcm_swim
from hcm_swim.report import trial_record, write_json
from hcm_swim.trial_scenario import load_trial_scenario

COMMON = [
    ("dt halved", ["sim.timestep_s=5e-4"]),
    ("elements 40 -> 60", ["sim.elements=60"]),
    ("solver 1000 iterations", ["sim.solver_iterations=1000"]),
    ("no trailing-edge (Lighthill) term", ["fluid.trailing_edge=false"]),
    ("ribbon C_D 1.98 -> 1.2 (AR-5 plate)", ["fluid.ribbon_drag=1.2"]),
    ("fin C_D 1.17 -> 1.98 (2D plate)", ["fluid.fin_drag=1.98"]),
    ("head surge C_D x2", ["fluid.head_surge_drag=0.54"]),
    ("head lateral C_D x0.5", ["fluid.head_lateral_drag=0.6"]),
    ("no skin friction", ["fluid.friction=false"]),
    ("fin span x0.75", ["fin.tip_span_mm={tip75}"]),
    ("fin chord x0.75", ["fin.chord_mm={chord75}"]),
    ("fin 4x stiffer", ["fin.stiffness_scale=4"]),
    ("fin rigid (x1000)", ["fin.stiffness_scale=1000"]),
    ("head width x1.5", ["head.width_mm={hw15}"]),
    ("head 30 % longer", ["head.length_mm={hl13}"]),
]
PNEUMATIC = [
    ("actuator EI x0.5", ["actuator.bending_stiffness_n_m2=2.5e-3"]),
    ("actuator EI x2", ["actuator.bending_stiffness_n_m2=1e-2"]),
    ("fill/vent time 30 -> 60 ms", ["actuator.fill_time_s=0.06", "actuator.vent_time_s=0.06"]),
    ("pressure 150 -> 300 kPa", ["drive.pressure_kpa=300"]),
]
SERVO = [
    ("servo 750 -> 500 deg/s", ["actuator.speed_deg_s=500"]),
    ("servo amplitude 45 -> 60 deg", ["drive.servo_amplitude_deg=60"]),
    ("servo torque x0.5", ["actuator.stall_torque_n_m=0.108"]),
]
CLIP = [("ribbon width 15 -> 20 mm", ["clip.width_mm=20"])]


def rows_for(name: str):
    s = load_trial_scenario(name)
    fill = {"tip75": 0.75 * s.design.fin.tip_span_m * 1e3, "chord75": 0.75 * s.design.fin.chord_m * 1e3,
            "hw15": 1.5 * s.design.head.width_m * 1e3, "hl13": 1.3 * s.design.head.length_m * 1e3}
    rows = list(COMMON)
    rows += PNEUMATIC if "pneumatic" in name else SERVO
    if name == "fig3_pneumatic_hcm":
        rows += CLIP
    return [(label, [o.format(**fill) for o in overrides]) for label, overrides in rows]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--out", default="sensitivity.json")
    parser.add_argument("trials", nargs="*", default=["fig3_pneumatic_hcm", "fig3_pneumatic_reference", "fig4_servo"])
    args = parser.parse_args()
    results = []
    for name in args.trials:
        base = trial_record(s := load_trial_scenario(name), hcm_swim.run_trial_scenario(s))
        print(f"{name}: baseline {base['speed_cm_s']:.2f} cm/s, tail {base['tail_peak_angular_speed_deg_s']:.0f} deg/s")
        results.append({"trial": name, "label": "baseline", "overrides": [], **_short(base)})
        for label, overrides in rows_for(name):
            try:
                scenario = load_trial_scenario(name, overrides)
                rec = trial_record(scenario, hcm_swim.run_trial_scenario(scenario))
                row = _short(rec)
            except (hcm_swim.SimulationDiverged, RuntimeError) as err:
                row = {"error": str(err)}
            change = (row["speed_cm_s"] / base["speed_cm_s"] - 1) if "speed_cm_s" in row else None
            results.append({"trial": name, "label": label, "overrides": overrides, **row, "speed_change": change})
            print(f"  {label:38s} " + (f"{row['speed_cm_s']:6.2f} cm/s ({100 * change:+5.1f} %), "
                                       f"tail {row['tail_peak_angular_speed_deg_s']:5.0f} deg/s"
                                       if change is not None else row["error"]), flush=True)
        write_json(pathlib.Path(args.out), results)


def _short(rec):
    s = rec["summary"]
    return {k: rec[k] for k in ("speed_cm_s", "speed_bl_s", "tail_peak_angular_speed_deg_s", "strouhal",
                                "wall_time_s")} | {"crossings_per_period": s["crossings_per_period"],
                                                   "yaw_peak_to_peak_deg": s["yaw_peak_to_peak_deg"],
                                                   "tail_angle_amplitude_deg": s["tail_angle_amplitude_deg"]}


if __name__ == "__main__":
    main()
