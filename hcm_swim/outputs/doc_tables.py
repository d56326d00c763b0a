"""Tables of the documentation generated from runs, so that they cannot go stale. Each is written
between a pair of markers in docs/swimming.md,

    <!-- BEGIN generated: NAME -->
    <!-- END generated: NAME -->

* ``reproduce``: the results table, from ``hcm-swim reproduce --json`` (``report.reproduce_table``),
  by ``python scripts/update_doc_tables.py``; tests/test_doc_tables.py runs the three trials and
  fails, naming that command, when the committed table differs from what the model gives now.
* ``sensitivity``: one change at a time, by ``python examples/sensitivity_study.py --update-docs``
  (~20 min). Its baseline speeds are printed to four digits and the same test checks them against
  the three trials it runs: a model change that moves a baseline marks the whole table stale.
"""

from __future__ import annotations

import pathlib
import re
from typing import Any

MARK = "reproduce"
SENSITIVITY = "sensitivity"
_BLOCK = re.compile(r"(<!-- BEGIN generated: (?P<name>[\w-]+) -->\n)(?P<body>.*?)(<!-- END generated: (?P=name) -->)",
                    re.S)


def _f(value: float | None, digits: int = 3) -> str:
    return "-" if value is None else f"{value:.{digits}g}"


def reproduce_markdown(table: dict[str, Any]) -> str:
    """The reproduce table as Markdown: speeds against the paper, the tail's peak angular speed in
    the head frame and the world, Strouhal (world / head frame), steady and the simulated time."""
    lines = ["| trial | BL/s sim / paper | cm/s sim / paper | rel. error | tail peak head / world / paper "
             "[deg/s] | Strouhal world / head | steady (from [s]) | simulated [s] |",
             "|---|---|---|---|---|---|---|---|"]
    for r in table["trials"]:
        error = "-" if r["rel_error"] is None else f"{100 * r['rel_error']:+.0f} %"
        steady = f"yes ({r['time_to_steady_s']:.2f})" if r["steady"] else "**no**"
        lines.append(
            f"| {r['name']} | {_f(r['speed_bl_s'])} / {_f(r['paper_speed_bl_s'])} | {_f(r['speed_cm_s'])} / "
            f"{_f(r['paper_speed_cm_s'])} | {error} | {_f(r['tail_peak_angular_speed_deg_s'], 4)} / "
            f"{_f(r['tail_peak_angular_speed_world_deg_s'], 4)} / {_f(r['paper_tail_peak_angular_speed_deg_s'], 4)} | "
            f"{_f(r['strouhal'], 2)} / {_f(r['strouhal_head_frame'], 2)} | {steady} | {r['sim_time_s']:.2f} |")
    lines.append("")
    lines.append(f"HCM / reference speed ratio {_f(table['hcm_reference_speed_ratio'])} (paper "
                 f"{_f(table['paper_hcm_reference_speed_ratio'])}); MuJoCo {table['mujoco_version']}.")
    return "\n".join(lines) + "\n"


def sensitivity_markdown(rows: list[dict[str, Any]]) -> str:
    """The sensitivity study's rows (examples/sensitivity_study.py) as one table: a row per change,
    a column per trial with its speed [cm/s] and the change from that trial's baseline."""
    trials = list(dict.fromkeys(r["trial"] for r in rows))
    labels = list(dict.fromkeys(r["label"] for r in rows))
    cell = {(r["trial"], r["label"]): r for r in rows}
    lines = ["| change | " + " | ".join(f"{t} cm/s (change)" for t in trials) + " |",
             "|---|" + "---|" * len(trials)]
    for label in labels:
        cells = []
        for t in trials:
            r = cell.get((t, label))
            if r is None:
                cells.append("-")
            elif "error" in r:
                cells.append("diverged" if "diverge" in r["error"] else "refused")
            elif label == "baseline":
                cells.append(f"{r['speed_cm_s']:.4g}" + ("" if r["steady"] else " (not steady)"))
            else:
                cells.append(f"{r['speed_cm_s']:.3g} ({round(100 * r['speed_change']):+d} %)"  # no "-0 %"
                             + ("" if r["steady"] else ", not steady"))
        lines.append(f"| {label} | " + " | ".join(cells) + " |")
    return "\n".join(lines) + "\n"


def sensitivity_baselines(body: str) -> dict[str, str]:
    """The baseline speeds [cm/s], as printed, of a sensitivity block: trial name -> text."""
    lines = [line for line in body.splitlines() if line.startswith("|")]
    trials = [c.strip().split(" ")[0] for c in lines[0].strip("|").split("|")[1:]]
    base = next(line for line in lines if line.startswith("| baseline |"))
    values = [c.strip().split(" ")[0] for c in base.strip("|").split("|")[1:]]
    return dict(zip(trials, values))


def generated_block(text: str, name: str = MARK) -> str:
    """The body between a document's markers for ``name``."""
    for match in _BLOCK.finditer(text):
        if match["name"] == name:
            return match["body"]
    raise KeyError(f"no '<!-- BEGIN generated: {name} -->' block")


def with_block(text: str, body: str, name: str = MARK) -> str:
    """``text`` with the body of its ``name`` block replaced."""
    generated_block(text, name)  # it must be there
    return _BLOCK.sub(lambda m: m.group(1) + body + m.group(4) if m["name"] == name else m.group(0), text)


def update(path: pathlib.Path, body: str, name: str = MARK) -> bool:
    """Rewrites the ``name`` block of ``path`` with ``body``; True where it changed."""
    from hcm_swim import files

    text = path.read_text()
    new = with_block(text, body, name)
    if new != text:
        files.write_bytes(path, new.encode())
    return new != text
