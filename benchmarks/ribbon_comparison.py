"""The two ribbons side by side, in one run: the articulated ribbon at the shipped defaults against
MuJoCo's flex rod at the first wave's shipped defaults and (snap_plastic) at its converged step.

    python benchmarks/ribbon_comparison.py [--skip-converged-flex] [--json]

For each mechanism scenario (in vacuum: the ribbons' own comparison) psi_l, the tip's snap time and
peak speed, the barrier U_barr and the cost; for each fish the steady speed, tail amplitude and
cost. Cost is CPU seconds per simulated second (time.process_time over the run; MuJoCo steps on
one thread, and on a shared machine the wall clock varies severalfold with the other load). A
mechanism run includes its assembly (no cache); a trial is timed after its clip's assembly.

The flex rows use the first wave's settings (BENCHMARKS.md of 2026-12-13): 40 elements; 1 ms
(fish bodies, HCM and servo fish), 0.25 ms (snap_plastic), 0.5 ms with the rivet inertia 1e-5
kg m^2 (snap_steel), 2 ms and 24 elements (reference fish); 10 Newton iterations (clips), 30
(fish). Its converged step for the plastic snap is ~8 us (issue 10's measurement: 7.8 us).
"""

from __future__ import annotations

import argparse
import json
import sys
import time

import hcm_swim
from hcm_swim.study import convergence

FLEX = {
    "hcm_pneumatic_body": ["sim.elements=40", "sim.timestep_s=1e-3"],
    "hcm_servo_body": ["sim.elements=40", "sim.timestep_s=1e-3"],
    "snap_plastic": ["sim.elements=40", "sim.timestep_s=2.5e-4"],
    "snap_steel": ["sim.elements=40", "sim.timestep_s=5e-4", "clip.rivet_inertia_kg_m2=1e-5"],
    "fig3_pneumatic_hcm": ["sim.elements=40", "sim.timestep_s=1e-3", "sim.solver_iterations=30"],
    "fig3_pneumatic_reference": ["sim.elements=24", "sim.timestep_s=2e-3", "sim.solver_iterations=30"],
    "fig4_servo": ["sim.elements=40", "sim.timestep_s=1e-3", "sim.solver_iterations=30"],
}
FLEX_CONVERGED = {"snap_plastic": ["sim.elements=40", "sim.timestep_s=7.8e-6"]}
MECHANISMS = ("hcm_pneumatic_body", "hcm_servo_body", "snap_plastic", "snap_steel")
FISH = ("fig3_pneumatic_hcm", "fig3_pneumatic_reference", "fig4_servo")


def mechanism_row(name: str, ribbon: str, label: str, overrides: list[str]) -> dict:
    over = [f"clip.ribbon={ribbon}", "medium.name=vacuum", *overrides]
    c0 = time.process_time()
    try:
        r = hcm_swim.run_mechanism_scenario(name, over, use_cache=False)
    except (ValueError, RuntimeError) as err:
        return {"scenario": name, "ribbon": label, "error": str(err).splitlines()[0][:160]}
    cpu = time.process_time() - c0
    s = r.summary()
    sim_s = convergence.mechanism_simulated_s(r, hcm_swim.load_scenario(name, over))
    return {"scenario": name, "ribbon": label, "psi_l_deg": s["psi_l_deg"], "snap_time_s": s["snap_time_s"],
            "peak_tip_speed_deg_s": s["peak_tip_speed_deg_s"], "u_barr_j": s["u_barr_j"],
            "cpu_s": cpu, "sim_s": sim_s, "cpu_per_sim_s": cpu / sim_s}


def fish_row(name: str, ribbon: str, label: str, overrides: list[str]) -> dict:
    try:
        m = convergence.measure(name, tuple([f"clip.ribbon={ribbon}", *overrides]))
    except (ValueError, RuntimeError) as err:
        return {"scenario": name, "ribbon": label, "error": str(err).splitlines()[0][:160]}
    return {"scenario": name, "ribbon": label, **m.outputs, "cpu_s": m.cpu_s, "sim_s": m.sim_s,
            "cpu_per_sim_s": m.cpu_s / m.sim_s}


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--skip-converged-flex", action="store_true", help="leave out the flex at ~8 us (minutes)")
    p.add_argument("--json", action="store_true")
    args = p.parse_args(argv)
    rows = []
    for name in MECHANISMS:
        cases = [("articulated", "articulated (defaults)", []), ("flex", "flex (first-wave defaults)", FLEX[name])]
        if name in FLEX_CONVERGED and not args.skip_converged_flex:
            cases.append(("flex", "flex (converged step)", FLEX_CONVERGED[name]))
        for ribbon, label, over in cases:
            rows.append(mechanism_row(name, ribbon, label, over))
            print(json.dumps(rows[-1]), file=sys.stderr, flush=True)
    for name in FISH:
        for ribbon, label, over in (("articulated", "articulated (defaults)", []),
                                    ("flex", "flex (first-wave defaults)", FLEX[name])):
            rows.append(fish_row(name, ribbon, label, over))
            print(json.dumps(rows[-1]), file=sys.stderr, flush=True)
    if args.json:
        print(json.dumps(rows, indent=2))
        return 0
    f = lambda v, k=1.0, d=3: "-" if v is None else f"{v * k:.{d}g}"  # noqa: E731
    print("| scenario | ribbon | psi_l [deg] | tip snap [ms] | peak tip [deg/s] | U_barr [mJ] | CPU per simulated s |")
    print("|---|---|---|---|---|---|---|")
    for r in rows:
        if r["scenario"] not in MECHANISMS:
            continue
        if "error" in r:
            print(f"| {r['scenario']} | {r['ribbon']} | {r['error']} | | | | |")
            continue
        print(f"| {r['scenario']} | {r['ribbon']} | {f(r['psi_l_deg'], d=4)} | {f(r['snap_time_s'], 1e3)} | "
              f"{f(r['peak_tip_speed_deg_s'], d=4)} | {f(r['u_barr_j'], 1e3)} | {f(r['cpu_per_sim_s'])} |")
    print()
    print("| fish | ribbon | speed [cm/s] | tail amplitude [deg] | CPU per simulated s |")
    print("|---|---|---|---|---|")
    for r in rows:
        if r["scenario"] not in FISH:
            continue
        if "error" in r:
            print(f"| {r['scenario']} | {r['ribbon']} | {r['error']} | | |")
            continue
        print(f"| {r['scenario']} | {r['ribbon']} | {f(r['speed_m_s'], 100)} | {f(r['tail_angle_amplitude_deg'])} | "
              f"{f(r['cpu_per_sim_s'])} |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
