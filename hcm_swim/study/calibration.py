"""Calibration of actuator constants against actuator-level observations (issue 12, item 3).

Only actuator constants are fitted, and only to the tail's kinematics, never to a swimming speed:
the pneumatic valve line's sonic conductance C (pneumatics.ValveLine) is fitted so that the
reference fish's tail (paper Fig. 3C: ~340 deg/s peak at 1.3 Hz and 150 kPa) moves as measured;
the HCM fish's tail speed and all three swimming speeds are then predictions.

The fit is scipy.optimize.least_squares on log10(C) (C spans decades; one trial per evaluation,
forward differences of 2 % in log C, a coarse tolerance: the observation is read off a plot to a
few per cent). ``benchmarks/calibrate_pneumatic.py`` runs it and writes the result with its data
and command to ``models/fig3_pneumatic_reference/calibration.json``; the fitted value goes into
both pneumatic fish files (same actuators, paper), tests/test_calibration.py checks they agree
and that the calibrated fish reproduces its datum.
"""

from __future__ import annotations

import dataclasses
import json
import math
import pathlib
import time
from typing import Any

import mujoco
import numpy as np

from hcm_swim.scenario.trial_scenario import MODEL_DIR, load_trial_scenario

CALIBRATION_FILE = MODEL_DIR / "fig3_pneumatic_reference" / "calibration.json"


@dataclasses.dataclass(frozen=True)
class Observation:
    """One actuator-level datum: a trial scenario and the tail figure the paper gives for it."""

    scenario: str
    output: str  # a TrialSummary field
    value: float
    source: str


# Paper Fig. 3C (and text): the reference fish's tail at ~340 deg/s at 1.3 Hz, 150 kPa.
REFERENCE_TAIL = Observation("fig3_pneumatic_reference", "tail_peak_angular_speed_deg_s", 340.0,
                             "Xiong, Chen, Lipson: Fig. 3C and text ('the reference one of 340 deg/s')")
PARAMETER = "actuator.sonic_conductance_l_s_bar"


def evaluate(conductance_l_s_bar: float, observation: Observation = REFERENCE_TAIL,
             overrides: tuple[str, ...] = ()) -> dict[str, Any]:
    """Runs the observation's trial at a conductance [dm^3/(s bar)]; returns its figures."""
    from hcm_swim.api import run_trial_scenario

    scenario = load_trial_scenario(observation.scenario,
                                   ["actuator.flow_model=orifice", f"{PARAMETER}={conductance_l_s_bar!r}", *overrides])
    t0 = time.perf_counter()
    result = run_trial_scenario(scenario)
    s = result.summary
    return {"sonic_conductance_l_s_bar": conductance_l_s_bar, "value": float(getattr(s, observation.output)),
            "steady": s.steady, "crossings_per_period": s.crossings_per_period,
            "sim_time_s": float(result.time_s[-1]), "wall_time_s": time.perf_counter() - t0}


def calibrate(initial_l_s_bar: float = 0.02, observation: Observation = REFERENCE_TAIL,
              overrides: tuple[str, ...] = (), log=print) -> dict[str, Any]:
    """Fits C so that the observation's trial reproduces its value; returns the record."""
    from scipy.optimize import least_squares

    history: list[dict[str, Any]] = []

    def residual(x: np.ndarray) -> np.ndarray:
        record = evaluate(float(10.0 ** x[0]), observation, overrides)
        history.append(record)
        log(f"  C = {record['sonic_conductance_l_s_bar']:.5g} dm^3/(s bar): {observation.output} = "
            f"{record['value']:.1f} (target {observation.value:g}), {record['wall_time_s']:.1f} s")
        return np.array([(record["value"] - observation.value) / observation.value])

    fit = least_squares(residual, x0=[math.log10(initial_l_s_bar)], bounds=([-3.0], [0.0]), diff_step=[0.02],
                        xtol=1e-3, ftol=1e-4, method="trf")
    best = float(10.0 ** fit.x[0])
    final = evaluate(best, observation, overrides)
    return {
        "parameter": PARAMETER,
        "fitted": {"sonic_conductance_l_s_bar": best},
        "data": dataclasses.asdict(observation),
        "model_value": final["value"],
        "relative_residual": (final["value"] - observation.value) / observation.value,
        "final_trial": final,
        "evaluations": history,
        "optimizer": {"method": "scipy.optimize.least_squares (trf, log10 C in [-3, 0], diff_step 0.02)",
                      "nfev": int(fit.nfev), "status": int(fit.status), "message": str(fit.message)},
        "overrides": list(overrides),
        "command": "python benchmarks/calibrate_pneumatic.py",
        "mujoco_version": mujoco.__version__,
    }


def load_calibration(path: pathlib.Path = CALIBRATION_FILE) -> dict[str, Any]:
    return json.loads(path.read_text())
