"""The learning report: a Markdown page from a finished ``toolwise learn`` run.

It reads the same summary ``learn --json`` prints, and the pictures already
made, and writes ``report.md`` beside them: the explanation, the tool
primitives, the experiments with their outcomes, the learned clause and
action, the learning curve, the videos' frames, and the timings.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

from toolwise.core.files import write_text

# An experiment with no label was inconclusive; as generaliser.experiments.verdict
# says, which viz may not import (it draws finished results only).
_VERDICTS = {1: "worked", 0: "failed"}
# How the tool is used, as core.usage.ToolUse's values read.
_USES = {
    "held": "the tool held, moving another object",
    "moved": "the tool itself moved, pushed with the fingers",
    "carries": "the tool carrying what the effects are about",
    "support": "the robot getting there over the tool",
}


def write_report(
    out_dir: str | Path, summary: Mapping[str, Any], pictures: Mapping[str, Sequence[str]]
) -> Path:
    """Write ``report.md`` in ``out_dir``; ``pictures`` maps a section to image file names."""
    out = Path(out_dir)
    lines: list[str] = [f"# What the robot learned: {summary['problem']}", ""]
    lines += [
        f"Seed {summary['seed']}: {counted(summary)}, {summary['timings']['total_s']:.0f} s "
        "in all.",
        "",
    ]
    lines += _demonstration(summary, pictures)
    lines += _primitives(summary, pictures)
    lines += _experiments(summary, pictures)
    lines += _learned(summary, pictures)
    lines += _solving(summary, pictures)
    if summary.get("notes"):
        lines += ["## What could not be made", ""]
        lines += [f"- {note}" for note in summary["notes"]] + [""]
    lines += ["## Timings", "", "| stage | wall time (s) |", "| --- | ---: |"]
    for key, value in summary["timings"].items():
        lines.append(f"| {key.removesuffix('_s').replace('_', ' ')} | {value:.1f} |")
    lines.append("")
    path = out / "report.md"
    write_text(path, "\n".join(lines))
    return path


def _images(names: Sequence[str], alt: str) -> list[str]:
    return [" ".join(f"![{alt}]({n})" for n in names), ""] if names else []


def _video(
    summary: Mapping[str, Any], pictures: Mapping[str, Sequence[str]], key: str, lead: str, alt: str
) -> list[str]:
    """A link to the video ``key``, if there is one, and its frames."""
    video = summary.get("videos", {}).get(key)
    lines = [f"{lead}: [{video}]({video}).", ""] if video else []
    return lines + _images(pictures.get(key, ()), alt)


def _demonstration(summary: Mapping[str, Any], pictures: Mapping[str, Sequence[str]]) -> list[str]:
    lines = ["## The demonstration and its explanation", ""]
    lines += _video(summary, pictures, "demonstration", "The rival, on video", "the rival")
    lines += ["The robot explained what it saw with its own actions:", ""]
    lines += [
        "| from (s) | to (s) | step | effects | tool | how it was used |",
        "| ---: | ---: | --- | --- | --- | --- |",
    ]
    for step in summary["explanation"]:
        effects = ", ".join(step.get("effects", [])) or ""
        lines.append(
            f"| {step['t_start']:.1f} | {step['t_end']:.1f} | `{step['name']}` | {effects} | "
            f"{step.get('tool') or ''} | {_USES.get(step.get('use') or '', '')} |"
        )
    lines += ["", "The novel behaviour's effects are what the tool must achieve.", ""]
    return lines


def _primitives(summary: Mapping[str, Any], pictures: Mapping[str, Sequence[str]]) -> list[str]:
    if not summary["primitives"]:
        return [
            "## How the tool moves the object",
            "",
            "No tool primitives: the tool is driven over, or it carries what it moves, and "
            "then what the robot's motions do with it loaded is measured at each attempt.",
            "",
        ]
    lines = [
        "## How the tool moves the object",
        "",
        "Tool primitives from the contact experiments: each is one robot primitive at one "
        "contact (the tool's working point: its tip, or the inside of a part standing out "
        "beside its handle; the face, offset along it, angle of the tool), with the mean "
        "displacement of the object in the contact frame (x into the face) and its spread.",
        "",
        "| name | primitive | point | face | offset (m) | angle (rad) | object dx (m) | dy (m) "
        "| dyaw (rad) | spread (m) | trials |",
        "| --- | --- | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |",
    ]
    for p in summary["primitives"]:
        c, o, s = p["contact"], p["object"], p["spread"]
        spread = (s["dx_m"] ** 2 + s["dy_m"] ** 2) ** 0.5
        point = "tip" if not c.get("point") else f"inside {c['point']}"
        lines.append(
            f"| {p['name']} | {p['primitive']} | {point} | {c['face']} | {c['offset_m']:.3f} | "
            f"{c['angle_rad']:.2f} | {o['dx_m']:.3f} | {o['dy_m']:.3f} | {o['dtheta_rad']:.3f} | "
            f"{spread:.3f} | {p['trials']} |"
        )
    lines.append("")
    lines += _images(pictures.get("primitives", ()), "tool primitives")
    return lines


def counted(summary: Mapping[str, Any]) -> str:
    """How many experiments, how many of them refused before the tool moved, how many made."""
    said = f"{summary['n_experiments']} {summary.get('strategy', '')} experiments".replace(
        "  ", " "
    )
    extra = []
    if summary.get("n_refused"):
        extra.append(f"{summary['n_refused']} refused by the motion planner before the tool moved")
    if summary.get("n_made"):
        extra.append(f"{summary['n_made']} with a tool made for them")
    return said + (f" ({'; '.join(extra)})" if extra else "")


def _experiments(summary: Mapping[str, Any], pictures: Mapping[str, Sequence[str]]) -> list[str]:
    lines = [
        "## Experiments",
        "",
        "Each row is one attempt with other objects, on an instance the robot set up. "
        "*Split* is how evenly the hypotheses disagreed on it when it was chosen (a designed "
        "trial halves what is uncertain: 0.50). A tool marked *made* was made for the "
        "trial; a trial marked *refused* ended when the motion planner found no way to use "
        "the tool, before it moved. Where the robot saw how the objects lay (a hook's tip "
        "toward the reward), each row says which pose relations held as the trial was set up.",
        "",
        "| # | behaviour | objects tried (sizes in m, angles in rad) | outcome | reason "
        "| split | picture |",
        "| ---: | --- | --- | --- | --- | ---: | --- |",
    ]
    for k, e in enumerate(summary["experiments"], 1):
        picture = f"![]({e['frame']})" if e.get("frame") else ""
        lay = (
            "" if "pose" not in e else f"; as set up, {', '.join(e['pose']) or 'no pose relation'}"
        )
        lines.append(
            f"| {k} | {e.get('behaviour', '')} | {_described(e['attributes'])}{lay} | "
            f"{_VERDICTS.get(e['label'], 'inconclusive')}{' (refused)' if e.get('refused') else ''}"
            f" | {e['reason']} | "
            f"{e.get('disagreement', 0):.2f} | {picture} |"
        )
    lines.append("")
    lines += _images(pictures.get("curve", ()), "learning curve")
    if pictures.get("curve"):
        lines += [
            "The curve is graded against the problem's ground truth on held-out candidates; "
            "the robot never saw it.",
            "",
        ]
    return lines


def _described(attributes: Mapping[str, Mapping[str, Any]]) -> str:
    """Each object tried, by role: its name, then its attributes (``stick stick_a: length
    0.62, width 0.04, red``)."""
    parts = []
    for role, about in attributes.items():
        values = [
            f"{key} {value:.3f}" if isinstance(value, float) else str(value)
            for key, value in about.items()
            if key not in ("name", "names", "made")
        ]
        name = about.get("name") or " ".join(about.get("names", ()))  # a group: all of them
        if about.get("made"):
            name += " (made)"
        parts.append(f"{role} {name}: {', '.join(values)}")
    return "; ".join(parts)


def _learned(summary: Mapping[str, Any], pictures: Mapping[str, Sequence[str]]) -> list[str]:
    lines = ["## What was learned", ""]
    actions = summary["novel_actions"]
    if not actions:
        return [
            *lines,
            "No clause separated the experiments that worked from those that did not.",
            "",
        ]
    for action in actions:
        use = f" ({_USES[action['use']]})" if action.get("use") in _USES else ""
        lines += [f"### `{action['name']}`{use}", ""]
        lines += ["The clause:", "", "```prolog", *[f"{c}." for c in action["clause"]], "```", ""]
        lines += [
            f"The new action, `{action['name']}`:",
            "",
            "```",
            f"{action['name']}({', '.join(action['parameters'])})",
            f"  PRE: {', '.join(action['precondition'])}",
            f"  EFF: {', '.join(action['effects'])}",
            "```",
            "",
            "In PDDL (all of it is in `domain.pddl`):",
            "",
            "```pddl",
            action["pddl"],
            "```",
            "",
        ]
    return lines


def _solving(summary: Mapping[str, Any], pictures: Mapping[str, Sequence[str]]) -> list[str]:
    solved = summary.get("solved", [])
    if not solved and not pictures.get("learned"):
        return []
    lines = ["## Using it on new instances", ""]
    lines += _video(
        summary, pictures, "learned", "The robot using what it learned", "the learned behaviour"
    )
    if solved:
        lines += ["| instance | answer | tool | plan |", "| ---: | --- | --- | --- |"]
        for s in solved:
            tool = s["tried"][-1] if s["tried"] else ""
            lines.append(f"| {s['seed']} | {s['answer']} | {tool} | {', '.join(s['plan'])} |")
        lines.append("")
    return lines
