"""Every shipped scenario's outputs at its defaults, as one JSON file: theory, the mechanism
experiment and the speed trials, without wall times. Two runs of this script on two versions of
the code (``diff`` of the files) tell whether a refactoring changed any number, to the last digit:

    .venv/bin/python scripts/scenario_outputs.py --out before.json     # on the old version
    .venv/bin/python scripts/scenario_outputs.py --out after.json      # on the new one
    diff before.json after.json

The clips are assembled afresh (a temporary assembly cache) so that the assembly code runs too
(~6 min on a 2-core machine).
"""

from __future__ import annotations

import argparse
import json
import os
import pathlib
import sys
import tempfile

TIMING_KEYS = {"wall_time_s", "wall_s", "cpu_s", "created"}


def _strip(value):
    if isinstance(value, dict):
        return {k: _strip(v) for k, v in value.items() if k not in TIMING_KEYS}
    if isinstance(value, list):
        return [_strip(v) for v in value]
    return value


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--out", required=True)
    args = parser.parse_args()
    os.environ["HCM_SWIM_CACHE"] = tempfile.mkdtemp(prefix="hcm-swim-outputs-")
    from hcm_swim.cli import main as cli

    outputs = {}
    names = sorted(p.stem for p in (pathlib.Path(__file__).resolve().parent.parent / "scenarios").glob("*.toml"))
    import contextlib
    import io

    for name in names:
        for command in ("theory", "mechanism", "trial"):
            buffer = io.StringIO()
            with contextlib.redirect_stdout(buffer), contextlib.redirect_stderr(io.StringIO()):
                code = cli([command, name, "--json"])
            if code == 0:
                outputs[f"{command} {name}"] = _strip(json.loads(buffer.getvalue()))
            print(f"{command} {name}: exit {code}", file=sys.stderr, flush=True)
    pathlib.Path(args.out).write_text(json.dumps(outputs, indent=1, sort_keys=True) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
