"""The pneumatic calibration (hcm_swim/study/calibration.py, benchmarks/calibrate_pneumatic.py): its
stored result is the one the fish use, and the calibrated reference fish reproduces its datum."""

import tomllib

import pytest

from hcm_swim.study import calibration
from hcm_swim.scenario.trial_scenario import MODEL_DIR


def test_both_pneumatic_fish_use_the_fitted_conductance():
    record = calibration.load_calibration()
    fitted = record["fitted"]["sonic_conductance_l_s_bar"]
    assert record["data"]["value"] == 340.0 and record["data"]["output"] == "tail_peak_angular_speed_deg_s"
    assert abs(record["relative_residual"]) < 0.01 and record["command"].startswith("python benchmarks/")
    for fish in ("fig3_pneumatic_hcm", "fig3_pneumatic_reference"):
        actuator = tomllib.loads((MODEL_DIR / fish / "fish.toml").read_text())["actuator"]
        assert actuator["flow_model"] == "orifice"
        assert actuator["sonic_conductance_l_s_bar"] == pytest.approx(fitted, rel=1e-5)


def test_the_calibrated_reference_fish_reproduces_its_datum():
    # One reference-fish trial (~6 s): the tail's peak angular speed at the fitted conductance is
    # the paper's 340 deg/s to 1 % (the fit's residual is 2e-6; the fish files round C to 6 digits).
    record = calibration.load_calibration()
    out = calibration.evaluate(record["fitted"]["sonic_conductance_l_s_bar"])
    assert out["value"] == pytest.approx(340.0, rel=0.01)
    assert out["steady"]
