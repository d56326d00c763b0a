"""Design optimisation (``hcm-swim optimize``): the best point of a spec's ranges for an objective,
with Optuna's TPE sampler, each evaluation a speed trial on the sweep's executors.

Why Optuna (README.md, "hcm-swim optimize"): its ask-and-tell interface lets the trials run
anywhere (this process, local processes, a Dask cluster) while the sampler stays here; it takes
the spec's mixed spaces as they are (float and integer ranges, lists of choices, e.g. a material
name); a failed or diverged trial is told as failed and the search goes on; it is seeded; and
TPE needs no gradient and copes with the noisy, sometimes discontinuous objective a snap gives
(a clip that stops snapping halves the speed). With several workers, trials run side by side
(Optuna's constant liar keeps them apart), so the sequence then depends on which finishes first.

The space: a ``[random]`` spec's ranges (uniform floats, or integers for an integer field), or a
``[grid]`` spec's lists as choices. Objectives (sweep_spec.OBJECTIVES): ``speed_bl_s`` (default)
and ``speed_cm_s`` maximised, ``cost_of_transport`` (effort.py) minimised.
"""

from __future__ import annotations

import concurrent.futures as cf
import dataclasses
import math
import pathlib
import time
from typing import Any, Callable

from hcm_swim.study.executors import Pool, lost_result
from hcm_swim.outputs.report import write_json
from hcm_swim.scenario import ScenarioError
from hcm_swim.study.sweep import OUTPUTS, evaluate_point, make_row, write_point, write_table
from hcm_swim.scenario.sweep_spec import OBJECTIVES, Point, SweepSpec, check_objective, check_ranges, load_point


@dataclasses.dataclass
class OptimizeResult:
    objective: str
    direction: str
    budget: int
    seed: int
    executor: str
    wall_time_s: float
    evaluations: list[dict[str, Any]]
    best: dict[str, Any] | None

    def to_dict(self) -> dict[str, Any]:
        return dataclasses.asdict(self)


def distributions(spec: SweepSpec) -> dict[str, Any]:
    """Optuna's distribution of each field: a range, or the grid's values as choices."""
    import optuna.distributions as d

    out = {}
    for field in spec.fields:
        values = spec.values[field]
        if spec.mode == "grid":
            out[field] = d.CategoricalDistribution(values)
        elif isinstance(values[0], int):
            out[field] = d.IntDistribution(values[0], values[1])
        else:
            out[field] = d.FloatDistribution(values[0], values[1])
    return out


def optimize(spec: SweepSpec, budget: int, pool: Pool, objective: str | None = None, seed: int | None = None,
             out: pathlib.Path | None = None,
             on_evaluation: Callable[[dict[str, Any]], None] | None = None) -> OptimizeResult:
    """Runs ``budget`` trials chosen by TPE over the spec's space on ``pool`` and returns every
    evaluation and the best. The ranges are checked first (``check_ranges``: one line, nothing
    run). With ``out``, writes ``results.csv``, the points' files and ``optimize.json`` there."""
    import optuna

    objective = objective or spec.objective
    check_objective(objective)
    if budget < 1:
        raise ScenarioError(f"--budget must be >= 1, got {budget}")
    if out is not None and pathlib.Path(out).exists() and not pathlib.Path(out).is_dir():
        raise ScenarioError(f"--out {out}: exists and is not a folder")
    check_ranges(spec)
    seed = spec.optimize_seed if seed is None else seed
    direction = OBJECTIVES[objective]
    optuna.logging.set_verbosity(optuna.logging.WARNING)
    study = optuna.create_study(direction=direction, sampler=optuna.samplers.TPESampler(seed=seed))
    space = distributions(spec)
    t0 = time.perf_counter()
    evaluations: dict[int, dict[str, Any]] = {}
    rows: dict[int, dict[str, Any]] = {}
    pending: dict[cf.Future, tuple[Any, Point]] = {}
    asked = 0

    def tell(trial, point: Point | None, values: dict[str, Any], result: dict[str, Any]) -> None:
        record = result.get("record", {})
        value = record.get(objective) if result["status"] == "ok" else None
        finite = isinstance(value, (int, float)) and math.isfinite(value)
        if finite:
            study.tell(trial, value)
        else:
            study.tell(trial, state=optuna.trial.TrialState.FAIL)
        evaluation = {"trial": trial.number, "point": values, "objective": value if finite else None,
                      "status": result["status"]}
        if point is not None:
            row = make_row(spec, point, result)
            evaluation.update({k: row[k] for k in OUTPUTS}, key=point.key)
            rows[trial.number] = row
            if out is not None:
                if not result.get("lost"):
                    write_point(pathlib.Path(out), point.key, result)
                write_table(pathlib.Path(out) / "results.csv", spec, [rows[i] for i in sorted(rows)])
        evaluations[trial.number] = evaluation
        if on_evaluation:
            on_evaluation(evaluation)

    try:
        while asked < budget or pending:
            while asked < budget and len(pending) < pool.slots:
                trial = study.ask(space)
                values = {f: trial.params[f] for f in spec.fields}
                asked += 1
                try:
                    point = load_point(spec, values, trial.number)
                except ScenarioError as err:  # inside the checked ranges, but refused (e.g. a combination)
                    tell(trial, None, values, {"status": f"failed: {err}"})
                    continue
                pending[pool.executor.submit(evaluate_point, point)] = (trial, point)
            if pending:
                done, _ = cf.wait(list(pending), return_when=cf.FIRST_COMPLETED)
                for future in done:
                    trial, point = pending.pop(future)
                    try:
                        result = future.result()
                    except Exception as err:  # noqa: BLE001 - a lost run is a failed trial, the search goes on
                        result = lost_result(err)
                    tell(trial, point, point.values, result)
    except BaseException:
        for future in pending:
            future.cancel()
        raise
    ordered = [evaluations[i] for i in sorted(evaluations)]
    complete = [t for t in study.trials if t.state == optuna.trial.TrialState.COMPLETE]
    best = dict(evaluations[study.best_trial.number]) if complete else None
    result = OptimizeResult(objective, direction, budget, seed, pool.label, time.perf_counter() - t0, ordered, best)
    if out is not None:
        write_json(pathlib.Path(out) / "optimize.json", result.to_dict())
    return result


def format_result(result: OptimizeResult) -> str:
    lines = [f"{len(result.evaluations)} evaluations ({result.executor}, {result.wall_time_s:.1f} s), "
             f"objective {result.objective} ({result.direction})"]
    for e in result.evaluations:
        point = ", ".join(f"{k}={_g(v)}" for k, v in e["point"].items())
        status = "" if e["status"] == "ok" else "  " + e["status"][:90]
        lines.append(f"  #{e['trial']:<3d} {point}  ->  {_g(e['objective'])}{status}")
    if result.best is None:
        lines.append("no evaluation finished: no best point")
    else:
        b = result.best
        lines.append(f"best: #{b['trial']} " + ", ".join(f"{k}={_g(v)}" for k, v in b["point"].items())
                     + f"  {result.objective} = {_g(b['objective'])}")
    return "\n".join(lines)


def _g(value: Any) -> str:
    if value is None:
        return "-"
    return f"{value:.4g}" if isinstance(value, float) else str(value)

