"""Regenerates the generated tables of the documentation (hcm_swim/outputs/doc_tables.py) from the model:

    .venv/bin/python scripts/update_doc_tables.py       # runs the three trials (~40 s)

(The sensitivity table: ``python examples/sensitivity_study.py --update-docs``, ~20 min.)
"""

import pathlib
import sys

from hcm_swim.outputs import doc_tables
from hcm_swim.api import run_trial_scenario
from hcm_swim.outputs.report import REPRODUCE_SCENARIOS, reproduce_table, trial_record
from hcm_swim.scenario.trial_scenario import load_trial_scenario

DOC = pathlib.Path(__file__).resolve().parent.parent / "docs" / "swimming.md"


def main() -> int:
    records = []
    for name in REPRODUCE_SCENARIOS:
        scenario = load_trial_scenario(name)
        records.append(trial_record(scenario, run_trial_scenario(scenario)))
    changed = doc_tables.update(DOC, doc_tables.reproduce_markdown(reproduce_table(records)))
    print(f"{DOC}: {'updated' if changed else 'unchanged'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
