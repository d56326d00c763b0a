"""Scenario-level entry points: what the command line calls, and what user scripts call."""

from __future__ import annotations

import pathlib

from hcm_swim.mechanism import MechanismResult, run_mechanism
from hcm_swim.scenario import MechanismScenario, load_scenario
from hcm_swim.theory import TheoryResult, theory


def scenario_theory(scenario: MechanismScenario) -> TheoryResult:
    """Closed-form predictions (Eq. 1-3) for a scenario's ribbon."""
    return theory(scenario.geometry, scenario.material)


def run_mechanism_scenario(scenario: MechanismScenario | str | pathlib.Path,
                           overrides: list[str] | tuple[str, ...] = (), use_cache: bool = True) -> MechanismResult:
    """Assembles, settles and snaps the clip of a scenario (a loaded one, a path or a shipped name)."""
    if not isinstance(scenario, MechanismScenario):
        scenario = load_scenario(scenario, overrides)
    return run_mechanism(scenario.geometry, scenario.material, scenario.resolution, scenario.options,
                         scenario.assembly, scenario.snap, use_cache=use_cache)
