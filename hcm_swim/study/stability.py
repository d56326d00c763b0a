"""Stability stress tests: where each scenario keeps running, and how it fails where it does not.

Each case is a shipped scenario with overrides that push one thing (timestep, element count,
material stiffness, pressure, frequency, shape factors) and a short run:

* mechanism scenarios: the assembly from the flat ribbon (closing and settling both stable states,
  ~2 s simulated), the phase where the prestress and the largest motions arise, without the
  cache;
* trial scenarios: the fish from rest for two tail-beat periods (at least 1 s), no transient.

A case is ``stable`` (ran to the end: the divergence checks of ``stepping.check`` never fired),
``diverged`` (the error, its time and cause), ``invalid`` (the scenario refuses the setting,
with its message) or ``failed`` (another error, e.g. a rivet that does not close).
"""

from __future__ import annotations

import math
import time

import mujoco
from typing import Any, Callable, Iterable

from hcm_swim.study import bench, convergence
from hcm_swim.scenario import ScenarioError
from hcm_swim.stepping import SimulationDiverged

# (stress, value label, overrides). Materials from plastic (PET, E = 4 GPa) to spring steel
# (200 GPa); the soft end (0.5 GPa) is a polyolefin sheet.
MECHANISM_CASES = [
    ("timestep", "0.25 ms", ("sim.timestep_s=0.00025",)),
    ("timestep", "2 ms", ("sim.timestep_s=0.002",)),
    ("timestep", "5 ms", ("sim.timestep_s=0.005",)),
    ("elements", "12", ("sim.elements=12",)),
    ("elements", "80", ("sim.elements=80",)),
    ("elements", "120", ("sim.elements=120",)),
    ("material", "E = 0.5 GPa", ("material.young_pa=0.5e9",)),
    ("material", "steel", ("clip.material=steel",)),
    ("shape", "gamma_s = 1.3", ("clip.gamma_s=1.3",)),
    ("shape", "gamma_s = 20", ("clip.gamma_s=20.0",)),
    ("shape", "theta = 30 deg", ("clip.theta_deg=30.0",)),
    ("shape", "t = 1.5 mm", ("clip.thickness_mm=1.5",)),
]
TRIAL_CASES = [
    ("timestep", "0.5 ms", ("sim.timestep_s=0.0005",)),
    ("timestep", "2 ms", ("sim.timestep_s=0.002",)),
    ("timestep", "4 ms", ("sim.timestep_s=0.004",)),
    ("elements", "16", ("sim.elements=16",)),
    ("elements", "60", ("sim.elements=60",)),
    ("frequency", "3 Hz", ("drive.frequency_hz=3.0",)),
    ("frequency", "5 Hz", ("drive.frequency_hz=5.0",)),
]
PNEUMATIC_CASES = [
    ("pressure", "300 kPa", ("drive.pressure_kpa=300.0",)),
    ("pressure", "500 kPa", ("drive.pressure_kpa=500.0",)),
]
QUICK = {
    "hcm_pneumatic_body": [("material", "steel"), ("timestep", "5 ms"), ("elements", "12")],
    "fig3_pneumatic_hcm": [("pressure", "300 kPa"), ("frequency", "5 Hz")],
    "fig3_pneumatic_reference": [("pressure", "300 kPa")],
    "fig4_servo": [("frequency", "5 Hz"), ("timestep", "2 ms")],
}


def cases(name: str, quick: bool = False) -> list[tuple[str, str, tuple[str, ...]]]:
    """The stress cases of a scenario (the quick map: a few per scenario, known edges included)."""
    kind = convergence.scenario_kind(name)
    if kind == "mechanism":
        all_cases = list(MECHANISM_CASES)
    else:
        all_cases = list(TRIAL_CASES)
        if "pressure_kpa" in convergence.load_any(name, ()).raw.get("drive", {}):
            all_cases += PNEUMATIC_CASES
    if quick:
        wanted = QUICK.get(name, [])
        return [c for c in all_cases if (c[0], c[1]) in wanted]
    return all_cases


def run_case(name: str, overrides: tuple[str, ...]) -> dict[str, Any]:
    """One short stressed run; never raises for a failure of the model."""
    t0 = time.perf_counter()
    try:
        if convergence.scenario_kind(name) == "mechanism":
            outputs, sim_s = _assemble(name, overrides)
        else:
            outputs, sim_s = _short_trial(name, overrides)
        return {"status": "stable", "outputs": outputs, "sim_s": sim_s, "wall_s": time.perf_counter() - t0}
    except SimulationDiverged as err:
        return {"status": "diverged", "time_s": err.time_s, "cause": err.cause, "where": err.where,
                "message": str(err), "wall_s": time.perf_counter() - t0}
    except (ScenarioError, ValueError) as err:
        return {"status": "invalid", "message": str(err), "wall_s": time.perf_counter() - t0}
    except (RuntimeError, mujoco.FatalError) as err:  # e.g. the rivet did not close in assembly
        return {"status": "failed", "message": f"{type(err).__name__}: {err}", "wall_s": time.perf_counter() - t0}


def _assemble(name, overrides):
    from hcm_swim.ribbon.assembly import assemble
    from hcm_swim.ribbon.clip_model import build_clip

    sc = convergence.load_any(name, overrides)
    if not sc.geometry.is_closable:
        raise ScenarioError("the ribbon cannot be closed (closing angle asin(1/gamma_s) + theta <= 0)")
    clip = build_clip(sc.geometry, sc.material, sc.resolution, sc.options)
    pos, _ = assemble(clip, sc.assembly, use_cache=False)
    psi = sum(pos.psi_l_deg.values()) / len(pos.psi_l_deg)
    return {"psi_l_deg": psi}, 2 * (sc.assembly.closing_time_s + sc.assembly.settle_time_s)


def _short_trial(name, overrides):
    from hcm_swim.trial import swim

    probe = convergence.load_any(name, overrides)
    duration = max(1.0, 2.0 / probe.drive.frequency_hz)
    sc = convergence.load_any(name, (*overrides, "trial.transient_s=0.0", f"trial.duration_s={duration!r}"))
    result = swim.run_trial(sc.design, sc.drive, sc.settings, sc.resolution, sc.assembly, sc.water,
                            sc.coefficients, sc.terms)
    s = result.summary
    return {"speed_m_s": s.speed_m_s, "tail_angle_amplitude_deg": s.tail_angle_amplitude_deg}, duration


def _run(task):
    name, stress, value, overrides = task
    return {"scenario": name, "stress": stress, "value": value, "overrides": list(overrides),
            **run_case(name, overrides)}


def stability_map(names: Iterable[str] = bench.BENCH_SCENARIOS, quick: bool = False, jobs: int = 1,
                  progress: Callable | None = None) -> list[dict[str, Any]]:
    """Runs the stress cases of the scenarios, ``jobs`` at a time; one row per case."""
    tasks = [(name, stress, value, overrides) for name in names for stress, value, overrides in cases(name, quick)]

    def report(task, row) -> None:
        progress(task[0], bench.Point(f"{task[1]} {task[2]}"), {"status": row["status"]})

    return bench.run_tasks(_run, tasks, jobs, report if progress else None)


def format_map(rows: list[dict[str, Any]]) -> str:
    """The stability map as text: one line per case."""
    lines = ["Stability map (short runs: mechanism = assembly, trial = two periods from rest)",
             f"  {'scenario':<26}{'stress':<11}{'value':<16}result"]
    for r in rows:
        if r["status"] == "stable":
            result = "stable  " + " ".join(
                f"{k}={v:.4g}" for k, v in r["outputs"].items() if v is not None and math.isfinite(v))
        elif r["status"] == "diverged":
            result = f"DIVERGED at t = {r['time_s']:.3f} s ({r['cause']}{' at ' + r['where'] if r['where'] else ''})"
        else:
            result = f"{r['status']}: {r['message'][:80]}"
        lines.append(f"  {r['scenario']:<26}{r['stress']:<11}{r['value']:<16}{result}")
    return "\n".join(lines)
