"""Measures on recorded time series (pure numpy, no MuJoCo)."""

from __future__ import annotations

import dataclasses

import numpy as np

ONSET_FRACTION = 0.1  # of the peak tip speed: where the snap's fast motion is taken to start


@dataclasses.dataclass(frozen=True)
class SnapMeasure:
    """The snap-through of the tip angle.

    snap_time_s is the time the tip angle takes to cover the middle 80 % (10 % to 90 %) of its
    jump, from its value when the fast motion starts (walking back from the peak speed, the last
    sample whose speed is below ONSET_FRACTION of the peak) to the first extremum on the far side;
    peak_speed_deg_s is the largest |d psi / dt|. The slow, trigger-driven drift before a snap
    reaches ~7 % of the peak speed at fine steps and is excluded by the 10 % threshold.
    """

    snapped: bool
    snap_time_s: float
    peak_speed_deg_s: float
    onset_time_s: float
    psi_before_deg: float
    psi_after_deg: float


def measure_snap(time_s: np.ndarray, psi_deg: np.ndarray) -> SnapMeasure:
    """Finds the snap in a tip-angle trace (a sign change of psi)."""
    time_s, psi_deg = np.asarray(time_s, float), np.asarray(psi_deg, float)
    crossings = np.flatnonzero(np.sign(psi_deg[1:]) != np.sign(psi_deg[:-1]))
    if crossings.size == 0 or psi_deg.size < 5:
        return SnapMeasure(False, float("nan"), float("nan"), float("nan"), float("nan"), float("nan"))
    speed = np.gradient(psi_deg, time_s)
    k_cross = crossings[0]
    # Peak speed within the swing that contains the first zero crossing.
    sign = -np.sign(psi_deg[k_cross])
    start = k_cross
    while start > 0 and np.sign(speed[start - 1]) == sign:
        start -= 1
    end = k_cross
    while end < psi_deg.size - 1 and np.sign(speed[end + 1]) == sign:
        end += 1
    swing = slice(start, end + 1)
    k_peak = start + int(np.argmax(np.abs(speed[swing])))
    peak = float(np.abs(speed[k_peak]))
    onset = k_peak
    while onset > start and abs(speed[onset]) > ONSET_FRACTION * peak:
        onset -= 1
    psi0, psi1 = psi_deg[onset], psi_deg[end]
    jump = psi1 - psi0
    frac = (psi_deg[onset:end + 1] - psi0) / jump
    t = time_s[onset:end + 1]
    t10, t90 = _first_cross(t, frac, 0.1), _first_cross(t, frac, 0.9)
    return SnapMeasure(True, t90 - t10, peak, float(time_s[onset]), float(psi0), float(psi1))


def _first_cross(t: np.ndarray, frac: np.ndarray, level: float) -> float:
    """Time at which frac first reaches level, interpolated linearly between samples."""
    k = int(np.flatnonzero(frac >= level)[0])
    if k == 0:
        return float(t[0])
    return float(np.interp(level, frac[k - 1:k + 1], t[k - 1:k + 1]))
