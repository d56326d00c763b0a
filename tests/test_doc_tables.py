"""The generated tables of the documentation (hcm_swim/outputs/doc_tables.py) match the model as it is."""

import pathlib
import re

import pytest

from hcm_swim.outputs import doc_tables

DOC = pathlib.Path(__file__).resolve().parent.parent / "docs" / "swimming.md"


def test_a_block_is_replaced_and_nothing_else():
    text = "a\n<!-- BEGIN generated: reproduce -->\nold\n<!-- END generated: reproduce -->\nb\n"
    new = doc_tables.with_block(text, "new\n")
    assert new == "a\n<!-- BEGIN generated: reproduce -->\nnew\n<!-- END generated: reproduce -->\nb\n"
    assert doc_tables.generated_block(new) == "new\n"
    with pytest.raises(KeyError, match="no '<!-- BEGIN generated: other -->' block"):
        doc_tables.generated_block(new, "other")


def test_the_swimming_results_table_is_the_models():
    """Runs the three trials of `hcm-swim reproduce` (~30 s) and renders their table: it must be the
    one committed in docs/swimming.md, to the digits shown."""
    from hcm_swim.api import run_trial_scenario
    from hcm_swim.outputs.report import REPRODUCE_SCENARIOS, reproduce_table, trial_record
    from hcm_swim.scenario.trial_scenario import load_trial_scenario

    records = []
    for name in REPRODUCE_SCENARIOS:
        scenario = load_trial_scenario(name)
        records.append(trial_record(scenario, run_trial_scenario(scenario)))
    expected = doc_tables.reproduce_markdown(reproduce_table(records))
    text = DOC.read_text()
    # The block names the MuJoCo release that wrote it; the numbers must hold on the installed one
    # (a new release that moves a digit fails here, one that moves none does not).
    assert _without_release(doc_tables.generated_block(text)) == _without_release(expected), (
        "docs/swimming.md's results table is stale: run `python scripts/update_doc_tables.py`")
    # The sensitivity table's baseline row is these same trials: a model that moves one of them
    # has moved the table.
    baselines = doc_tables.sensitivity_baselines(doc_tables.generated_block(text, doc_tables.SENSITIVITY))
    assert baselines == {r["name"]: f"{r['speed_cm_s']:.4g}" for r in records}, (
        "docs/swimming.md's sensitivity table is stale: run `python examples/sensitivity_study.py --update-docs`")


def _without_release(block: str) -> str:
    return re.sub(r"MuJoCo [0-9][0-9.]*", "MuJoCo <release>", block)


def test_the_sensitivity_table_renders_its_rows():
    rows = [{"trial": "a", "label": "baseline", "speed_cm_s": 10.0, "steady": True, "speed_change": 0.0},
            {"trial": "a", "label": "x", "speed_cm_s": 12.0, "steady": False, "speed_change": 0.2},
            {"trial": "a", "label": "y", "speed_cm_s": 9.96, "steady": True, "speed_change": -0.004},
            {"trial": "b", "label": "baseline", "speed_cm_s": 5.125, "steady": False, "speed_change": 0.0},
            {"trial": "b", "label": "x", "error": "diverged at t = 1 s", "speed_change": None}]
    body = doc_tables.sensitivity_markdown(rows)
    assert body.splitlines()[2] == "| baseline | 10 | 5.125 (not steady) |"
    assert body.splitlines()[3] == "| x | 12 (+20 %), not steady | diverged |"
    assert body.splitlines()[4] == "| y | 9.96 (+0 %) | - |"  # not "-0 %"
    assert doc_tables.sensitivity_baselines(body) == {"a": "10", "b": "5.125"}
