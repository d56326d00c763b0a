"""The pneumatic calibration (hcm_swim/study/calibration.py, benchmarks/calibrate_pneumatic.py): its
stored result is the one the fish use, and the calibrated reference fish reproduces its data."""

import tomllib

import pytest

from hcm_swim.study import calibration
from hcm_swim.scenario.trial_scenario import MODEL_DIR


def test_both_pneumatic_fish_use_the_fitted_constants():
    record = calibration.load_calibration()
    assert [d["output"] for d in record["data"]] == ["tail_peak_angular_speed_deg_s", "tail_angle_amplitude_deg"]
    assert [d["value"] for d in record["data"]] == [340.0, 39.0]
    assert record["command"].startswith("python benchmarks/")
    for fish in ("fig3_pneumatic_hcm", "fig3_pneumatic_reference"):
        actuator = tomllib.loads((MODEL_DIR / fish / "fish.toml").read_text())["actuator"]
        assert actuator["flow_model"] == "orifice"
        for key, fitted in record["fitted"].items():
            assert actuator[key] == pytest.approx(fitted, rel=1e-5), (fish, key)


def test_the_calibrated_reference_fish_reproduces_its_data():
    # One reference-fish trial (~6 s) at the fitted constants gives the record's figures to 1e-4
    # (the fish files round the constants to 6 digits); and these stay within 10 % of the data,
    # the read-off accuracy of the paper's plot and of "similar" (the stored residuals say how
    # close: the amplitude saturates near 36 deg at every C and c tried, docs/swimming.md).
    record = calibration.load_calibration()
    values = {f"actuator.{k}": v for k, v in record["fitted"].items()}
    out = calibration.evaluate(values)
    assert out["steady"]
    for datum in record["data"]:
        assert out["values"][datum["output"]] == pytest.approx(record["model_values"][datum["output"]], rel=1e-4)
        assert out["values"][datum["output"]] == pytest.approx(datum["value"], rel=0.10)
