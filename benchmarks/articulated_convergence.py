"""Convergence of the articulated ribbon's snap in the timestep and the element count, and its
scaling with density (the checks of docs/mechanism.md, "The articulated ribbon").

For each mechanism scenario and medium it runs the snap experiment at element counts N (uniform
segments) with dt a fixed fraction of the chain's explicit stability limit, then halves dt at one
N, then multiplies the density by 4. One JSON line per run, then a table.

    python benchmarks/articulated_convergence.py snap_plastic [--medium vacuum] [--elements 28 42 56]
        [--fraction 0.4] [--halve-at 42] [--density-at 42] [--json]
"""

from __future__ import annotations

import argparse
import json
import sys
import time

import hcm_swim
from hcm_swim.ribbon.articulated import linear_stability_limit_s

KEYS = ("psi_l_deg", "snap_time_s", "limb_snap_time_s", "swing_time_s", "limb_swing_time_s", "peak_tip_speed_deg_s",
        "peak_limb_speed_deg_s",
        "kinetic_energy_peak_j", "elastic_energy_released_j", "u_barr_j", "critical_push_mm")


def stable_step_s(scenario: str, elements: int, medium: str) -> float:
    """The chain's explicit stability limit (vacuum, free chain) at ``elements``."""
    sc = hcm_swim.load_scenario(scenario, [f"sim.elements={elements}", "sim.timestep_s=1e-5",
                                           f"medium.name={medium}"])
    clip = hcm_swim.build_clip(sc.geometry, sc.material, sc.resolution, sc.options)
    return linear_stability_limit_s(clip.model)


def run(scenario: str, overrides: list[str]) -> dict:
    t0 = time.perf_counter()
    try:
        summary = hcm_swim.run_mechanism_scenario(scenario, overrides, use_cache=True).summary()
        out = {k: summary[k] for k in KEYS}
    except (ValueError, RuntimeError) as err:
        out = {"error": str(err).splitlines()[0]}
    return {"overrides": overrides, **out, "wall_s": time.perf_counter() - t0}


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("scenario")
    p.add_argument("--medium", default="vacuum")
    p.add_argument("--elements", type=int, nargs="+", default=[28, 42, 56])
    p.add_argument("--fraction", type=float, default=0.4, help="dt as a fraction of the stability limit")
    p.add_argument("--halve-at", type=int, default=None, help="also run this N at dt / 2")
    p.add_argument("--density-at", type=int, default=None, help="also run this N at 4x density")
    p.add_argument("--json", action="store_true")
    args = p.parse_args(argv)
    rows = []
    base = hcm_swim.load_scenario(args.scenario).material.density_kg_m3
    for n in args.elements:
        dt = args.fraction * stable_step_s(args.scenario, n, args.medium)
        common = [f"sim.elements={n}", f"medium.name={args.medium}"]
        cases = [("", [f"sim.timestep_s={dt!r}"])]
        if n == args.halve_at:
            cases.append(("dt/2", [f"sim.timestep_s={dt / 2!r}"]))
        if n == args.density_at:
            # 4x density: every frequency halves, so the same step is stable.
            cases.append(("density x4", [f"sim.timestep_s={dt!r}", f"material.density_kg_m3={4 * base!r}"]))
        for label, extra in cases:
            row = {"scenario": args.scenario, "medium": args.medium, "elements": n, "case": label,
                   "timestep_s": float(extra[0].split("=")[1]), **run(args.scenario, common + extra)}
            rows.append(row)
            print(json.dumps(row), file=sys.stderr if not args.json else sys.stdout, flush=True)
    if not args.json:
        print(f"{'N':>4} {'case':>10} {'dt [us]':>8} " + " ".join(f"{k[:14]:>14}" for k in KEYS) + f" {'wall':>6}")
        for r in rows:
            vals = " ".join(f"{r.get(k, float('nan')):14.5g}" if isinstance(r.get(k), float) else f"{'-':>14}" for k in KEYS)
            print(f"{r['elements']:4d} {r['case']:>10} {r['timestep_s'] * 1e6:8.2f} {vals} {r['wall_s']:6.1f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
