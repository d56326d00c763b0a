"""What each computation a scene does not need would cost: time saved and change in outputs.

    .venv/bin/python benchmarks/skipped_computations.py [SCENARIO] [--duration S]

Runs a short trial (default fig3_pneumatic_hcm, 3.9 s, steady window after 0.77 s) as shipped
and with each skipped computation put back, and prints the wall time, the difference and the
change in the steady speed and tail amplitude. Figures go into BENCHMARKS.md. Timing is wall
clock on one core; run it on a quiet machine.

Probes that switch something back on (contacts) do it from an observer's
``on_start``, which sees the built model before the first step: a benchmark device, not an API.
"""

from __future__ import annotations

import argparse
import pathlib
import sys
import tempfile
import time

import hcm_swim  # noqa: F401  (first: it picks the headless OpenGL backend before mujoco loads)
import mujoco

from hcm_swim import fluid, swim
from hcm_swim.trial_scenario import load_trial_scenario


class _Probe:
    """An observer that changes the model at the start (benchmark only)."""

    def __init__(self, change):
        self.change = change

    def on_start(self, fish, data):
        self.change(fish, data)

    def on_step(self, fish, data, forces):
        pass

    def finish(self, result):
        pass

    def abort(self):
        pass


def _contacts_flag_only(fish, data):
    # Collision detection on, every geom and flex still contype 0: the broad phase runs, finds nothing.
    fish.model.opt.disableflags &= ~int(mujoco.mjtDisableBit.mjDSBL_CONTACT)


def _contacts_default(fish, data):
    # MuJoCo's defaults (contype = conaffinity = 1) on every geom and both ribbon halves.
    m = fish.model
    m.opt.disableflags &= ~int(mujoco.mjtDisableBit.mjDSBL_CONTACT)
    m.geom_contype[:] = 1
    m.geom_conaffinity[:] = 1
    m.flex_contype[:] = 1
    m.flex_conaffinity[:] = 1


def run(scenario, observers=(), use_cache=True, terms=None, record_every=None, repeats=3):
    """The trial's result and its best wall time over ``repeats`` runs [s] (observers: once)."""
    settings = scenario.settings if record_every is None else swim.TrialSettings(
        scenario.settings.duration_s, scenario.settings.transient_s, record_every=record_every)
    best = float("inf")
    for _ in range(1 if observers and not isinstance(observers[0], _Probe) else repeats):
        t0 = time.perf_counter()
        result = swim.run_trial(scenario.design, scenario.drive, settings, scenario.resolution, scenario.assembly,
                                scenario.water, scenario.coefficients, terms or scenario.terms, use_cache=use_cache,
                                observers=observers)
        best = min(best, time.perf_counter() - t0)
    return result, best


def time_fluid_apply(scenario, per_panel: bool, steps: int = 400) -> float:
    """Mean wall time of FluidModel.apply per step [s], vectorised or with mj_jac per panel."""
    fish, data = swim.prepare(scenario.design, scenario.resolution, scenario.assembly, water=scenario.water,
                              coefficients=scenario.coefficients)
    m = fish.model
    model = fluid.FluidModel(m, fish.panels, scenario.water, scenario.terms, lateral_body=fish.head_id,
                             trailing_edge=fish.trailing_edge)
    if per_panel:
        model._hinge = None  # the general path: one mj_jac per panel
    total = 0.0
    for _ in range(steps):
        mujoco.mj_step1(m, data)
        t0 = time.perf_counter()
        model.apply(data)
        total += time.perf_counter() - t0
        mujoco.mj_step2(m, data)
    return total / steps


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("scenario", nargs="?", default="fig3_pneumatic_hcm")
    parser.add_argument("--duration", type=float, default=3.9)
    args = parser.parse_args(argv)
    period = None
    scenario = load_trial_scenario(args.scenario, ["trial.transient_s=0.7"], duration_s=args.duration)
    period = 1 / scenario.drive.frequency_hz
    swim.prepare(scenario.design, scenario.resolution, scenario.assembly)  # fill the assembly cache
    base, base_wall = run(scenario)
    s0 = base.summary
    rows = [("as shipped", base_wall, s0)]
    tmp = pathlib.Path(tempfile.mkdtemp())
    from hcm_swim.render import VideoObserver, VideoSettings
    from hcm_swim.rerun_log import RerunLogger

    cases = [
        ("collision detection on, nothing can collide", dict(observers=[_Probe(_contacts_flag_only)])),
        ("collision detection on, MuJoCo default contype", dict(observers=[_Probe(_contacts_default)])),
        ("video 480x320 @ 30 fps", dict(observers=[VideoObserver(tmp / "v.mp4", VideoSettings())])),
        ("rerun log", dict(observers=[RerunLogger(tmp / "r.rrd")])),
        ("no fluid (the clip in air)", dict(terms=fluid.FluidTerms(False, False, False, False, False, False))),
        ("record every 10th step", dict(record_every=10)),
    ]
    for label, kw in cases:
        try:
            result, wall = run(scenario, **kw)
            rows.append((label, wall, result.summary))
        except Exception as err:  # a probe that makes the run fail is a result too
            rows.append((label, float("nan"), f"{type(err).__name__}: {str(err)[:80]}"))
    # Re-assembly instead of the cached state (prepare only).
    t0 = time.perf_counter()
    swim.prepare(scenario.design, scenario.resolution, scenario.assembly, use_cache=True)
    cached = time.perf_counter() - t0
    t0 = time.perf_counter()
    swim.prepare(scenario.design, scenario.resolution, scenario.assembly, use_cache=False)
    fresh = time.perf_counter() - t0
    vec, loop = time_fluid_apply(scenario, False), time_fluid_apply(scenario, True)

    print(f"{scenario.name}: {args.duration:g} s trial, steady window after {s0.window_start_s:.2f} s "
          f"({s0.periods} periods of {period:.3f} s)")
    print(f"{'variant':<50}{'wall [s]':>9}{'vs shipped':>12}{'speed [cm/s]':>14}{'d speed':>9}{'tail amp':>10}")
    for label, wall, s in rows:
        if isinstance(s, str):
            print(f"{label:<50}{'-':>9}{'':>12}  {s}")
            continue
        d = (s.speed_m_s - s0.speed_m_s) / s0.speed_m_s
        print(f"{label:<50}{wall:>9.2f}{wall / base_wall - 1:>+11.0%} {100 * s.speed_m_s:>13.2f}{d:>+9.1%}"
              f"{s.tail_angle_amplitude_deg:>10.2f}")
    print(f"assembled state from the cache: prepare {cached:.2f} s; re-assembled: {fresh:.2f} s")
    print(f"fluid model per step: vectorised {1e3 * vec:.3f} ms, mj_jac per panel {1e3 * loop:.3f} ms "
          f"({loop / vec:.1f}x)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
