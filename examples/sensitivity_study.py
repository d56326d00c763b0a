"""Sensitivity of the three speed trials to every uncertain modelling choice, one change at a time
(docs/swimming.md, "Sensitivity", whose table this writes).

Each row re-runs a trial with ``--set`` overrides and reports the speed, the tail's peak angular
speed and the change from the shipped scenario. Rows scale the scenario's own values (its
timestep, element count, fin, head, valve), so they stay meaningful when a scenario changes. Run
from the repository root:

    .venv/bin/python examples/sensitivity_study.py --out sensitivity.json --update-docs

(~87 trials, 10-20 minutes on a 2-core machine; the rows with a free head, heave, pitch and
roll, are those of docs/swimming.md's "Heave, pitch and roll"). ``--update-docs`` rewrites the generated
"sensitivity" block of docs/swimming.md (hcm_swim/outputs/doc_tables.py); tests/test_doc_tables.py
checks that block's baseline row against the model as it is.
"""

from __future__ import annotations

import argparse
import pathlib

import hcm_swim
from hcm_swim.outputs import doc_tables
from hcm_swim.errors import HcmSwimError
from hcm_swim.outputs.report import REPRODUCE_SCENARIOS, trial_record, write_json
from hcm_swim.scenario.trial_scenario import load_trial_scenario

DOC = pathlib.Path(__file__).resolve().parent.parent / "docs" / "swimming.md"

COMMON = [
    ("dt halved", ["sim.timestep_s={dt_half}"]),
    # (the stable step falls with the square of the element length: doubling them needs dt / 4,
    # and the reference strip's rivet a little more)
    ("elements doubled, dt / 5", ["sim.elements={elements_x2}", "sim.timestep_s={dt_fifth}"]),
    ("solver 1000 iterations", ["sim.solver_iterations=1000"]),
    ("head free: heave, pitch, roll (centre of mass 10 mm low)", ["head.motion=free", "head.mass_centre_below_mm=10"]),
    ("head free (centre of mass 20 mm low)", ["head.motion=free", "head.mass_centre_below_mm=20"]),
    ("no trailing-edge (Lighthill) term", ["fluid.trailing_edge=false"]),
    ("no Kirchhoff terms", ["fluid.kirchhoff=false"]),
    ("no added mass", ["fluid.added_mass=false"]),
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
    ("actuator EI x0.5", ["actuator.bending_stiffness_n_m2={ei_half}"]),
    ("actuator EI x2", ["actuator.bending_stiffness_n_m2={ei_x2}"]),
    ("valve conductance C x2", ["actuator.sonic_conductance_l_s_bar={c_x2}"]),
    ("valve conductance C x0.5", ["actuator.sonic_conductance_l_s_bar={c_half}"]),
    ("chamber volume x2", ["actuator.chamber_volume_cm3={v_x2}"]),
    ("actuator loss c x0.5", ["actuator.damping_n_s_m={loss_half}"]),
    ("actuator loss c off", ["actuator.damping_n_s_m=0"]),
    ("actuator moving mass x2", ["actuator.moving_mass_g={m_x2}"]),
    ("pressure 150 -> 300 kPa", ["drive.pressure_kpa=300"]),
]
SERVO = [
    ("servo 750 -> 500 deg/s", ["actuator.speed_deg_s=500"]),
    ("servo amplitude 45 -> 60 deg", ["drive.servo_amplitude_deg=60"]),
    ("servo torque x0.5", ["actuator.stall_torque_n_m=0.108"]),
    ("servo as a slew-rate limit (no motor line)", ["actuator.servo_model=slew"]),
]
CLIP = [("ribbon width 15 -> 20 mm", ["clip.width_mm=20"])]


def rows_for(name: str) -> list[tuple[str, list[str]]]:
    s = load_trial_scenario(name)
    raw = s.raw
    fill = {"dt_half": s.resolution.timestep_s / 2, "dt_fifth": s.resolution.timestep_s / 5, "elements_x2": 2 * s.resolution.elements,
            "tip75": 0.75 * s.design.fin.tip_span_m * 1e3, "chord75": 0.75 * s.design.fin.chord_m * 1e3,
            "hw15": 1.5 * s.design.head.width_m * 1e3, "hl13": 1.3 * s.design.head.length_m * 1e3}
    rows = list(COMMON)
    if raw["actuator"]["kind"] == "pneumatic":
        act = raw["actuator"]
        fill |= {"ei_half": act["bending_stiffness_n_m2"] / 2, "ei_x2": act["bending_stiffness_n_m2"] * 2,
                 "c_x2": act.get("sonic_conductance_l_s_bar", 0) * 2,
                 "c_half": act.get("sonic_conductance_l_s_bar", 0) / 2,
                 "v_x2": act.get("chamber_volume_cm3", 0) * 2, "loss_half": act.get("damping_n_s_m", 0) / 2,
                 "m_x2": act.get("moving_mass_g", 0) * 2}
        rows += PNEUMATIC
    else:
        rows += SERVO
    if raw["fish"].get("body", "clip") == "clip" and "pneumatic" in name:
        rows += CLIP
    return [(label, [o.format(**fill) for o in overrides]) for label, overrides in rows]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--out", default="sensitivity.json")
    parser.add_argument("--update-docs", action="store_true", help="rewrite docs/swimming.md's sensitivity table")
    parser.add_argument("trials", nargs="*", default=list(REPRODUCE_SCENARIOS))
    args = parser.parse_args()
    results = []
    for name in args.trials:
        base = trial_record(s := load_trial_scenario(name), hcm_swim.run_trial_scenario(s))
        print(f"{name}: baseline {base['speed_cm_s']:.2f} cm/s, tail {base['tail_peak_angular_speed_deg_s']:.0f} deg/s")
        results.append({"trial": name, "label": "baseline", "overrides": [], **_short(base), "speed_change": 0.0})
        for label, overrides in rows_for(name):
            try:
                scenario = load_trial_scenario(name, overrides)
                row = _short(trial_record(scenario, hcm_swim.run_trial_scenario(scenario)))
            except HcmSwimError as err:  # a diverged run or a refused setting is a row of its own
                row = {"error": str(err)}
            change = (row["speed_cm_s"] / base["speed_cm_s"] - 1) if "speed_cm_s" in row else None
            results.append({"trial": name, "label": label, "overrides": overrides, **row, "speed_change": change})
            print(f"  {label:52s} " + (f"{row['speed_cm_s']:6.2f} cm/s ({100 * change:+5.1f} %), "
                                       f"tail {row['tail_peak_angular_speed_deg_s']:5.0f} deg/s"
                                       if change is not None else row["error"]), flush=True)
        write_json(pathlib.Path(args.out), results)
    if args.update_docs:
        changed = doc_tables.update(DOC, doc_tables.sensitivity_markdown(results), doc_tables.SENSITIVITY)
        print(f"{DOC}: {'updated' if changed else 'unchanged'}")


def _short(rec):
    s = rec["summary"]
    return {k: rec[k] for k in ("speed_cm_s", "speed_bl_s", "tail_peak_angular_speed_deg_s", "strouhal",
                                "steady", "wall_time_s")} | {"tail_angle_amplitude_deg": s["tail_angle_amplitude_deg"]}


if __name__ == "__main__":
    main()
