"""Golden summaries: each shipped scenario at its default settings against its cached convergence
reference (benchmarks/references/<scenario>.json, made by `hcm-swim bench --regenerate-references`).

Each output must stay within the issue's 2 % band of the reference (``bench.ERROR_BAND``), except
where the defaults are measured not to reach it at an affordable cost: those are listed in
``KNOWN_OUTSIDE_BAND`` with the measured signed error, and are pinned to it (within
``PIN_TOLERANCE``), so that a drift either way, a fix included, fails the test. A reference for a changed scenario fails the test with the command that
regenerates it. The three fish take ~1 min; the four clips (marked slow) ~8 min more.
"""

import pytest

from hcm_swim.study import bench, convergence

# (scenario, output) -> why the defaults miss the band (measured by `hcm-swim bench`, BENCHMARKS.md).
# On the articulated ribbon the steel clip, the pneumatic body and the three fish are inside the
# band at their defaults (the HCM fish since its actuators' loss: it settles, -1.5 %). The
# plastic clip's and the servo body's snaps are not
# converged in their element counts (the snap depends on how finely the short core is cut: the
# plastic clip's tip snap is 7.78 / 8.20 / 8.31 / 8.40 ms at 28 / 42 / 56 / 84 elements; the servo
# body's 1.87 ms at 36, 1.71 at 72).
KNOWN_OUTSIDE_BAND: dict[tuple[str, str], tuple[float, str]] = {
    # The clips' references and defaults run in vacuum (convergence.measure: a check of the ribbon).
    ("hcm_servo_body", "snap_time_s"): (+0.088, "1.87 vs 1.71 ms: 36 elements, against 72 at the reference"),
    ("snap_plastic", "snap_time_s"): (-0.026, "8.18 vs 8.40 ms: 42 elements cut the short core in 3, "
                                               "against 6 at the reference (docs/mechanism.md)"),
}
# A pinned error may move by this much (absolute, in relative-error units): the runs are
# deterministic on one machine; 0.5 % leaves room for another CPU's rounding of a chaotic snap.
PIN_TOLERANCE = 0.005


def _cases():
    for name in bench.BENCH_SCENARIOS:
        kind = convergence.scenario_kind(name)
        for output in convergence.OUTPUTS[kind]:
            # The clips' default runs take 1-3 min each on 2 cores (the articulated ribbon at 36-42
            # elements and 5-15 us): out of CI, where tests/test_mechanism.py checks the same snap
            # for dt, density and medium at 16 elements; the fish (5-15 s each) stay in.
            marks = [pytest.mark.slow] if kind == "mechanism" else []
            yield pytest.param(name, output, marks=marks, id=f"{name}-{output}")


_measured: dict[str, convergence.Measurement] = {}


def _default_run(name):
    if name not in _measured:
        _measured[name] = convergence.measure(name)
    return _measured[name]


@pytest.mark.parametrize("name,output", list(_cases()))
def test_default_settings_within_band_of_reference(name, output):
    reference = convergence.load_reference(name)
    measured = _default_run(name)
    error = convergence.relative_errors(measured.outputs, reference["outputs"])[output]
    if (name, output) in KNOWN_OUTSIDE_BAND:
        pinned, why = KNOWN_OUTSIDE_BAND[(name, output)]
        signed = measured.outputs[output] / reference["outputs"][output] - 1.0
        assert abs(signed - pinned) <= PIN_TOLERANCE, (
            f"{name} {output}: {100 * signed:+.2f} % against the reference, pinned at {100 * pinned:+.1f} % "
            f"({why}): update KNOWN_OUTSIDE_BAND (and BENCHMARKS.md) if the change is meant")
        return
    assert error <= bench.ERROR_BAND, (
        f"{name} {output}: {measured.outputs[output]} at the defaults vs {reference['outputs'][output]} "
        f"at the reference settings ({100 * error:.1f} % > {100 * bench.ERROR_BAND:.0f} %)")
