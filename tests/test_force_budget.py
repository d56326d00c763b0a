"""The force budget (force_budget.py, issue 12 item 6) on a hand-computed synthetic trace: a fin
panel heaving along the swimming direction has the reactive force -m_a dv/dt, whose window mean
is zero and whose positive part averages m_a V w / pi; a constant drag is all drag."""

import math
import types

import numpy as np
import pytest

from hcm_swim.outputs.force_budget import ForceBudget, format_budget


def test_budget_of_a_synthetic_trace():
    f, v_amp, m_a, dt = 2.0, 0.3, 0.004, 1e-4
    w = 2 * math.pi * f
    t = np.arange(0, 2.0 + dt / 2, dt)
    fish = types.SimpleNamespace(panels=types.SimpleNamespace(part=np.array(["fin", "head"]),
                                                              added_mass_kg=np.array([m_a, 0.0])))
    budget = ForceBudget()
    budget.on_start(fish, None)
    forward = np.array([-1.0, 0.0, 0.0])  # the fish swims towards -x
    for ti in t:
        velocities = np.array([forward * v_amp * math.sin(w * ti), [-0.2, 0, 0]])
        normals = np.array([forward, [1.0, 0, 0]])
        drag = np.array([[0.0, 0, 0], [0.05, 0, 0]])  # the head's drag, against the motion
        forces = types.SimpleNamespace(velocities=velocities, normals=normals, drag=drag,
                                       friction=np.zeros((2, 3)), trailing_edge=np.array([-0.01, 0, 0]))
        budget.on_step(fish, types.SimpleNamespace(time=ti), forces)
    summary = types.SimpleNamespace(window_start_s=0.5, window_end_s=1.5)
    result = types.SimpleNamespace(summary=summary, time_s=t, head_xy_m=np.column_stack([-0.2 * t, 0 * t]))
    budget.finish(result)
    b = budget.budget
    assert b["forward_direction"] == pytest.approx([-1.0, 0.0])
    am = b["sources"]["fin_added_mass"]
    assert am["mean_n"] == pytest.approx(0.0, abs=5e-6)  # both window ends sampled: ~1/N of the 7.5 mN amplitude
    assert am["thrust_n"] == pytest.approx(m_a * v_amp * w / math.pi, rel=1e-3)
    assert am["drag_n"] == pytest.approx(-m_a * v_amp * w / math.pi, rel=1e-3)
    assert b["sources"]["head_resistive"] == pytest.approx({"mean_n": -0.05, "thrust_n": 0.0, "drag_n": -0.05})
    assert b["sources"]["trailing_edge"]["mean_n"] == pytest.approx(0.01)
    assert b["net_n"] == pytest.approx(-0.04, abs=5e-6)
    assert "fin_added_mass" in format_budget(b)


def test_trial_json_carries_the_force_budget(capsys, tmp_path):
    # A short servo trial (0.7 s, ~8 s with the water's forces at every recorded state): every
    # source is in the record, and the sum of their means is the budget's net.
    import json

    from hcm_swim.cli import main

    assert main(["trial", "fig4_servo", "--duration", "0.7", "--set", "trial.transient_s=0", "--json",
                 "--force-budget", "--plot", str(tmp_path)]) == 0
    b = json.loads(capsys.readouterr().out)["force_budget"]
    assert len(b["sources"]) == 10 and b["samples"] > 500
    assert sum(v["mean_n"] for v in b["sources"].values()) == pytest.approx(b["net_n"])
    assert b["total_thrust_n"] > 0 > b["total_drag_n"]
    # ... and as a plot beside the trial's own (a PNG that reads back).
    import matplotlib.image

    image = matplotlib.image.imread(tmp_path / "fig4_servo_force_budget.png")
    assert image.ndim == 3 and image.shape[0] > 100 and image.shape[1] > 300
