"""What heave, pitch and roll change (issue 12, item 7): each trial with the head held in its
horizontal plane (``head.motion = "planar"``, the shipped fish) and free in all six degrees of
freedom under gravity and buoyancy (``"free"``, trimmed neutral, the centre of mass below the
centre of buoyancy by each of ``--mass-centre-below-mm``).

Prints, per fish and head, the speed and its change against the planar head, the head's heave,
pitch and roll (peak to peak over the steady window) and the trailing edge's vertical speed (rms
over the window). ``--json`` prints the rows as JSON.

    python benchmarks/head_motion.py                      # the three shipped trials
    python benchmarks/head_motion.py fig4_servo --mass-centre-below-mm 2 10 30
"""

from __future__ import annotations

import argparse
import json
import math

import numpy as np

from hcm_swim.api import run_trial_scenario
from hcm_swim.scenario.trial_scenario import load_trial_scenario

TRIALS = ("fig3_pneumatic_hcm", "fig3_pneumatic_reference", "fig4_servo")


class HeadMotionMeter:
    """A trial observer: the head's height and attitude and the trailing edge's height at every
    recorded step (it only reads the state)."""

    needs_forces = False

    def __init__(self) -> None:
        self.rows: list[tuple[float, float, float, float, float]] = []

    def on_start(self, fish, data) -> None:
        self.fish = fish

    def on_step(self, fish, data, fluid_forces) -> None:
        head = fish.head_id
        r = data.xmat[head].reshape(3, 3)
        pitch = math.asin(max(-1.0, min(1.0, -r[2, 0])))  # the head's axis out of the horizontal
        roll = math.atan2(r[2, 1], r[2, 2])  # the head's lateral axis out of the horizontal
        f = fish.design.fin
        te = data.xpos[fish.fin_id] + data.xmat[fish.fin_id, [0, 3, 6]] * (f.chord_m - f.hinge_offset_m)
        self.rows.append((float(data.time), float(data.xpos[head][2]), pitch, roll, float(te[2])))

    def finish(self, result) -> None:
        s = result.summary
        a = np.asarray(self.rows)
        w = (a[:, 0] > s.window_start_s - 1e-9) & (a[:, 0] <= s.window_end_s + 1e-9)
        t, z, pitch, roll, te_z = (a[w, k] for k in range(5))
        self.heave_mm = float(np.ptp(z)) * 1e3
        self.pitch_deg = math.degrees(float(np.ptp(pitch)))
        self.roll_deg = math.degrees(float(np.ptp(roll)))
        self.trailing_edge_vertical_rms_cm_s = float(np.sqrt(np.mean(np.gradient(te_z, t) ** 2))) * 1e2

    def abort(self) -> None:
        pass


def measure(trial: str, overrides: list[str]) -> dict:
    meter = HeadMotionMeter()
    result = run_trial_scenario(load_trial_scenario(trial, overrides), observers=[meter])
    s = result.summary
    return {"speed_bl_s": s.speed_bl_s, "steady": s.steady, "heave_pp_mm": meter.heave_mm,
            "pitch_pp_deg": meter.pitch_deg, "roll_pp_deg": meter.roll_deg,
            "trailing_edge_vertical_rms_cm_s": meter.trailing_edge_vertical_rms_cm_s}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("trials", nargs="*", default=TRIALS)
    parser.add_argument("--mass-centre-below-mm", type=float, nargs="+", default=[2.0, 10.0])
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args()
    rows = []
    for trial in args.trials:
        planar = measure(trial, [])
        rows.append({"trial": trial, "head": "planar", **planar, "speed_change": 0.0})
        for drop in args.mass_centre_below_mm:
            free = measure(trial, ["head.motion=free", f"head.mass_centre_below_mm={drop}"])
            rows.append({"trial": trial, "head": f"free, centre of mass {drop:g} mm low", **free,
                         "speed_change": free["speed_bl_s"] / planar["speed_bl_s"] - 1.0})
    if args.json:
        print(json.dumps(rows, indent=2))
        return
    print("| trial | head | speed [BL/s] | change | steady | heave p-p [mm] | pitch p-p [deg] | roll p-p [deg] "
          "| trailing edge vertical rms [cm/s] |")
    print("|---|---|---|---|---|---|---|---|---|")
    for r in rows:
        print(f"| {r['trial']} | {r['head']} | {r['speed_bl_s']:.3f} | {100 * r['speed_change']:+.1f} % | "
              f"{r['steady']} | {r['heave_pp_mm']:.2f} | {r['pitch_pp_deg']:.2f} | {r['roll_pp_deg']:.2f} | "
              f"{r['trailing_edge_vertical_rms_cm_s']:.2f} |")


if __name__ == "__main__":
    main()
