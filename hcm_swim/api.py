"""Scenario-level entry points: what the command line calls, and what user scripts call."""

from __future__ import annotations

import pathlib
from typing import Callable

from hcm_swim.mechanism import MechanismResult, run_mechanism
from hcm_swim.scenario import MechanismScenario, load_scenario
from hcm_swim.swim import TrialResult, run_trial
from hcm_swim.theory import TheoryResult, theory
from hcm_swim.trial_scenario import TrialScenario, load_trial_scenario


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


def run_trial_scenario(scenario: TrialScenario | str | pathlib.Path, overrides: list[str] | tuple[str, ...] = (),
                       use_cache: bool = True, progress: Callable[[float], None] | None = None) -> TrialResult:
    """Runs the speed trial of a scenario (a loaded one, a path or a shipped name such as fig4_servo)."""
    if not isinstance(scenario, TrialScenario):
        scenario = load_trial_scenario(scenario, overrides)
    return run_trial(scenario.design, scenario.drive, scenario.settings, scenario.resolution, scenario.assembly,
                     scenario.water, scenario.coefficients, scenario.terms, use_cache=use_cache, progress=progress)
