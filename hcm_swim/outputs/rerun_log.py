"""rerun logs of a run (``--rerun out.rrd``) and reading them back (``hcm-swim inspect``).

Logged on the ``sim_time`` timeline (rerun-sdk 0.41):

* ``fish/ribbon/<half>``: the rod centre lines as line strips, ``fish/fin``: the fin's outline,
  ``fish/head``: the head's pose (Transform3D), each at ``shape_rate_hz`` (default 100 Hz);
* ``series/<name>``: the trial's time series, every recorded step, sent as columns at the end:
  tail angle psi_l [deg], tail angular speed [deg/s], head forward speed [m/s] (the head's
  velocity along its axis), head yaw [deg], the drive signal (net pressure [Pa] or horn angle
  [rad]) and the water's force on the fin [N] (magnitude, all terms).

The file is written to a temporary name and renamed when the run ends: complete or absent.
"""

from __future__ import annotations

import math
import pathlib

import mujoco
import numpy as np

from hcm_swim import files
from hcm_swim.errors import InputError

SERIES = ("tail_angle_deg", "tail_angular_speed_deg_s", "forward_speed_m_s", "head_yaw_deg", "drive_signal",
          "fin_fluid_force_n")


class RerunLogger:
    """Logs shapes during the run (``on_step``) and the time series at the end (``finish``)."""

    def __init__(self, path: str | pathlib.Path, shape_rate_hz: float = 100.0, application: str = "hcm-swim"):
        if not shape_rate_hz > 0:
            raise InputError(f"rerun shape rate must be > 0 Hz, got {shape_rate_hz}")
        import rerun as rr

        self._rr = rr
        self.path = pathlib.Path(path)
        self._tmp = files.temp_beside(self.path, suffix=".rrd")
        self._rec = rr.RecordingStream(application)
        self._rec.save(self._tmp)
        self._interval = 1.0 / shape_rate_hz
        self._next = 0.0
        self._fin_force: list[float] = []

    def on_start(self, fish, data: mujoco.MjData) -> None:
        """The state before the first step (the fish at rest: no water force yet)."""
        self._fin_force.append(0.0)

    def on_step(self, fish, data: mujoco.MjData, forces) -> None:
        """Called after every recorded step with the fish, its data and the fluid forces."""
        self._fin_force.append(_fin_force(fish, forces))
        if data.time + 1e-12 < self._next:
            return
        self._next += self._interval
        rr, rec = self._rr, self._rec
        rec.set_time("sim_time", duration=float(data.time))
        for name in fish.clip.flat_polylines:
            rec.log(f"fish/ribbon/{name}", rr.LineStrips3D([fish.clip.polyline(data, name)]))
        rec.log("fish/fin", rr.LineStrips3D([_fin_outline(fish, data)]))
        head = fish.head_id
        rec.log("fish/head", rr.Transform3D(translation=data.xpos[head], mat3x3=data.xmat[head].reshape(3, 3)))

    def finish(self, result) -> pathlib.Path:
        """Sends the time series and moves the file into place."""
        rr, rec = self._rr, self._rec
        t = result.time_s
        series = trial_series(result, np.asarray(self._fin_force[: len(t)] if self._fin_force else np.zeros(len(t))))
        for name, values in series.items():
            rec.send_columns(f"series/{name}", indexes=[rr.TimeColumn("sim_time", duration=t[: len(values)])],
                             columns=rr.Scalars.columns(scalars=values))
        rec.flush()
        rec.disconnect()
        files.commit(self._tmp, self.path)
        return self.path

    def abort(self) -> None:
        """Drops the partial file (a run that failed leaves nothing behind)."""
        try:
            self._rec.disconnect()
        finally:
            files.discard(self._tmp)


def trial_series(result, fin_force_n: np.ndarray) -> dict[str, np.ndarray]:
    """The logged time series of a trial, aligned with ``result.time_s``."""
    t = result.time_s
    yaw = result.head_yaw_rad
    vel = np.gradient(result.head_xy_m, t, axis=0) if len(t) > 1 else np.zeros((len(t), 2))
    forward = -(vel[:, 0] * np.cos(yaw) + vel[:, 1] * np.sin(yaw))  # the fish swims towards its -x
    n = len(t)
    fin = np.zeros(n)
    fin[: min(n, len(fin_force_n))] = fin_force_n[:n]
    return {
        "tail_angle_deg": result.tail_angle_deg,
        "tail_angular_speed_deg_s": np.gradient(result.tail_angle_deg, t) if n > 1 else np.zeros(n),
        "forward_speed_m_s": forward,
        "head_yaw_deg": np.degrees(yaw),
        "drive_signal": result.drive_signal,
        "fin_fluid_force_n": fin,
    }


def _fin_force(fish, forces) -> float:
    if forces is None:
        return 0.0
    mask = fish.panels.part == "fin"
    total = forces.total[mask].sum(axis=0) + forces.trailing_edge
    return float(np.linalg.norm(total))


def _fin_outline(fish, data: mujoco.MjData) -> np.ndarray:
    f = fish.design.fin
    body = fish.model.body("fin").id
    r, p = data.xmat[body].reshape(3, 3), data.xpos[body]
    x0, x1 = -f.hinge_offset_m, f.chord_m - f.hinge_offset_m
    local = np.array([[x0, 0, -f.root_span_m / 2], [x1, 0, -f.tip_span_m / 2], [x1, 0, f.tip_span_m / 2],
                      [x0, 0, f.root_span_m / 2], [x0, 0, -f.root_span_m / 2]])
    return p + local @ r.T


def inspect_rrd(path: str | pathlib.Path) -> dict:
    """What a log holds: per entity the rows, the time range, and for series min / max / mean."""
    from rerun.chunk import RrdReader

    path = pathlib.Path(path)
    if not path.exists():
        raise FileNotFoundError(f"{path}: no such file")
    entities: dict[str, dict] = {}
    for chunk in RrdReader(str(path)).stream():
        name = chunk.entity_path
        if name.startswith("/__"):
            continue
        batch = chunk.to_record_batch()
        info = entities.setdefault(name, {"rows": 0, "components": set(), "t_min_s": math.inf, "t_max_s": -math.inf,
                                          "values": []})
        info["rows"] += chunk.num_rows
        for column in batch.schema.names:
            if ":" in column:
                info["components"].add(column.split(":", 1)[0])
        if "sim_time" in batch.schema.names:
            # Durations are nanoseconds; converted to Python timedeltas (microseconds) they fail
            # without pandas as soon as a time is not a whole microsecond: read the integers.
            import pyarrow

            column = batch.column("sim_time").cast(pyarrow.int64())
            times = [ns * 1e-9 for ns in column.to_pylist() if ns is not None]
            if times:
                info["t_min_s"] = min(info["t_min_s"], min(times))
                info["t_max_s"] = max(info["t_max_s"], max(times))
        if "Scalars:scalars" in batch.schema.names:
            info["values"].extend(v[0] for v in batch.column("Scalars:scalars").to_pylist() if v)
    out = {}
    for name, info in sorted(entities.items()):
        entry = {"rows": info["rows"], "archetypes": sorted(info["components"]),
                 "time_range_s": [info["t_min_s"], info["t_max_s"]] if math.isfinite(info["t_min_s"]) else None}
        if info["values"]:
            v = np.asarray(info["values"], dtype=float)
            entry.update(min=float(v.min()), max=float(v.max()), mean=float(v.mean()), values=v)
        out[name] = entry
    return out
