"""Convergence and divergence: errors shrink with the timestep at the expected order, unstable
settings are caught the step they fail, and the bench's bookkeeping (errors, Pareto front) is right.

The spatial order (element size) is tested against closed forms in test_rod_closed_forms.py
(cantilever deflection and first natural frequency, both first order in the element length).
"""

import math

import mujoco
import numpy as np
import pytest

import cantilever
from hcm_swim import MATERIALS, stepping
from hcm_swim.study import bench, convergence, stability
from hcm_swim.ribbon.clip_model import build_strip

PLASTIC = MATERIALS["plastic"]
L, H, T = cantilever.L, cantilever.H, cantilever.T


def _amplitude_after_two_periods(timestep_s, n=20):
    """Tip amplitude in the second period of an undamped cantilever released from its static shape:
    what the integrator's numerical damping takes away."""
    model, data, tip = cantilever.released_cantilever(n, timestep_s)
    period = 2 * math.pi / cantilever.OMEGA_1
    peak = 0.0
    while data.time < 2 * period:
        stepping.step(model, data, "free vibration")
        if data.time > period:
            peak = max(peak, abs(data.xpos[tip][1]))
    return peak


def test_timestep_error_shrinks_at_first_order():
    # The discrete integrator is implicit (Euler-like): an undamped oscillation loses amplitude at a
    # rate ~ omega^2 dt per unit time, so the amplitude error is first order in dt. Observed order
    # from three steps halving (Richardson, no reference needed): p = log2(d1 / d2) with d the
    # differences of successive amplitudes. Measured 0.89 (4e-4, 2e-4, 1e-4 s; with a 1.25e-5 s
    # reference the errors are 8.7 %, 4.4 %, 2.0 %). The band 0.7-1.3 rejects zeroth and second order.
    a = [_amplitude_after_two_periods(dt) for dt in (4e-4, 2e-4, 1e-4)]
    assert a[0] < a[1] < a[2] < 1e-3  # each halving removes numerical damping; none adds energy
    order = math.log2((a[1] - a[0]) / (a[2] - a[1]))
    assert 0.7 < order < 1.3


def test_divergence_of_a_trial_is_caught_with_time_cause_and_hint():
    # The strip-bodied reference fish on the flex ribbon at 2 ms and twice its pressure, driven by
    # the first-order chamber model (the orifice's slower fill does not drive it that hard) and
    # without the actuators' loss (which the flex ribbon cannot carry), runs away at t = 0.81 s
    # (measured; the articulated ribbon refuses a step above its stable one before running). The
    # stability map records it as diverged, naming the time, cause and body.
    row = stability.run_case("fig3_pneumatic_reference",
                             ("clip.ribbon=flex", "sim.timestep_s=0.002", "drive.pressure_kpa=300.0",
                              "actuator.flow_model=first_order", "actuator.damping_n_s_m=0"))
    assert row["status"] == "diverged"
    assert 0.5 < row["time_s"] < 1.5
    assert row["cause"].startswith(("runaway velocity", "mjWARN_BAD"))
    assert row["where"]
    assert "diverged during trial at t = " in row["message"]
    assert "hint: halve sim.timestep_s" in row["message"]


def test_non_finite_state_is_caught():
    model = build_strip(L, H, T, PLASTIC, 12, timestep_s=1e-3, damping_s=0.0)
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    data.qvel[3] = np.nan
    with pytest.raises(stepping.SimulationDiverged, match="non-finite state"):
        stepping.check(model, data, "test", 0.0)


def test_stability_map_row_for_a_refused_setting():
    row = stability.run_case("hcm_pneumatic_body", ("sim.elements=13",))
    assert row["status"] == "invalid"
    assert "sim.elements" in row["message"]


def test_relative_errors():
    ref = {"psi_l_deg": 40.0, "snap_time_s": None}
    assert convergence.relative_errors({"psi_l_deg": 41.0, "snap_time_s": None}, ref) == {
        "psi_l_deg": pytest.approx(0.025), "snap_time_s": 0.0}
    assert convergence.relative_errors({"psi_l_deg": 40.0, "snap_time_s": 0.05}, ref)["snap_time_s"] == math.inf


def test_pareto_front():
    rows = [{"status": "ok", "wall_s": w, "max_rel_error": e} for w, e in
            [(1.0, 0.10), (2.0, 0.05), (3.0, 0.06), (4.0, 0.0), (0.5, 0.5)]]
    rows.append({"status": "diverged", "max_rel_error": None})
    bench.pareto_front(rows)
    assert [r["pareto"] for r in rows] == [True, True, False, True, True, False]


def test_reference_settings_come_from_the_scenario():
    assert convergence.reference_overrides("fig3_pneumatic_hcm") == (
        "sim.elements=48", "sim.solver_iterations=100", "sim.solver_tolerance=1e-10", "sim.timestep_s=5e-05")


def test_bench_refuses_a_missing_reference(tmp_path, monkeypatch):
    monkeypatch.setattr(convergence, "REFERENCE_DIR", tmp_path)
    with pytest.raises(convergence.StaleReferenceError, match="hcm-swim bench snap_plastic --regenerate-references"):
        convergence.load_reference("snap_plastic")


def test_energy_growth_without_input_is_divergence():
    model = build_strip(L, H, T, PLASTIC, 12, timestep_s=1e-3, damping_s=0.0)
    watch = stepping.EnergyWatch("free hold", start_energy_j=1e-3)
    watch.check(model, 1.04e-3, 0.1)  # within the 5 % allowance: round-off and constraint energy
    with pytest.raises(stepping.SimulationDiverged, match="free hold at t = 0.2000 s .energy grew without input"):
        watch.check(model, 1.2e-3, 0.2)


def test_a_trial_whose_clip_stops_snapping_says_so():
    # At 20 kPa (the scenario's 150 kPa snaps it) the actuators bend the pneumatic clip but do not
    # snap it: the tail stays on one side (29-44 deg, measured). The run is stable, so the
    # trial's record carries a warning instead.
    from hcm_swim.outputs import report
    from hcm_swim import run_trial_scenario, load_trial_scenario
    overrides = ["drive.pressure_kpa=20", "trial.duration_s=2.4", "trial.transient_s=0.7"]
    scenario = load_trial_scenario("fig3_pneumatic_hcm", overrides)
    result = run_trial_scenario(scenario)
    record = report.trial_record(scenario, result)
    assert result.summary.crossings_per_period < 1.5
    # A 2.4 s run at 20 kPa does not settle either: both are said, each in its own line.
    assert sum("does not snap every half stroke" in w for w in record["warnings"]) == 1
    assert sum("did not settle" in w for w in record["warnings"]) == 1
    assert "warning: the tail crossed zero" in report.format_trial(record)


def test_cli_bench_quick_json(capsys):
    import json

    from hcm_swim.cli import main
    assert main(["bench", "hcm_pneumatic_body", "--quick", "--no-stability", "--json", "--jobs", "1"]) == 0
    report = json.loads(capsys.readouterr().out)
    (s,) = report["scenarios"]
    for key in ("default_settings", "default_rel_error", "default_realtime_factor", "reference_wall_s",
                "default_wall_s", "points"):
        assert key in s
    assert [p["label"] for p in s["points"]] == ["default", "elements=24", "dt=0.03ms", "elements=24,dt=auto"]
    assert s["default_settings"]["solver_iterations"] == 10 and s["default_settings"]["representation"] == "rod"
    assert s["default_rel_error"]["psi_l_deg"] < 0.02  # psi_l is converged at the defaults
    assert any(p["pareto"] for p in s["points"])


def test_cli_bench_refuses_an_unknown_scenario(capsys):
    from hcm_swim.cli import main
    assert main(["bench", "my_fish", "--quick"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "bench: unknown scenario 'my_fish'" in err[0]
