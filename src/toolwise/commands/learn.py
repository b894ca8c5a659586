"""``toolwise learn PROBLEM``: watch the rival once, and learn a new action per novel behaviour.

Writes into ``--out``: ``knowledge.json`` (load it with ``solve``),
``domain.pddl`` (the a-priori actions and the learned one), ``report.md``
with its pictures, and, where rendering works, ``demonstration.mp4`` (the
rival) and ``learned.mp4`` (the robot using a tool on a new instance).
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path
from typing import Any

from toolwise.commands import flags


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("problem", help="a built-in problem (stick-tube, ramp, tray, hook-tube)")
    parser.add_argument(
        "--seed",
        type=flags.seed,
        default=0,
        help="the demonstration's instance (default 0). On some instances the rival finds no "
        "tool that will do, or fails with the one it takes (about one in eight for the "
        "stick and tube, one in three for the ramp, one in three for the tray, about half "
        "for the hook): learn then "
        "stops, exits 1 and says so; "
        "try another",
    )
    parser.add_argument(
        "--out",
        type=flags.out_folder,
        default="learned",
        metavar="DIR",
        help="folder to write into",
    )
    parser.add_argument(
        "--noise",
        type=flags.real(0.0, 0.05),
        default=0.0,
        metavar="SIGMA",
        help="observation noise, metres",
    )
    parser.add_argument(
        "--experiments",
        choices=("designed", "informative", "random"),
        default=None,
        help="designed: the robot makes each trial's tool to halve what is still uncertain; "
        "informative: it picks among the objects at hand; random (default: designed where "
        "the problem can make the tool, else informative)",
    )
    parser.add_argument(
        "--max-experiments",
        type=flags.count(1, 1000),
        metavar="K",
        help="experiment budget, shared by the novel behaviours (default: 10 for one, 6 each "
        "for more; designed experiments take up to 12 for one behaviour, several share "
        "the default, and stop sooner when settled)",
    )
    parser.add_argument(
        "--knowledge", metavar="FILE.json", help="go on from this knowledge base (incremental)"
    )
    parser.add_argument(
        "--force",
        action="store_true",
        help="replace the knowledge.json already in --out (without this, learn refuses to)",
    )
    parser.add_argument("--no-video", action="store_true", help="do not render videos")
    parser.add_argument("--json", action="store_true", help="print a JSON summary")
    parser.add_argument("--quiet", action="store_true", help="no progress messages")


def run(args: argparse.Namespace) -> int:
    from toolwise.core.errors import InputError

    existing = Path(args.out) / "knowledge.json"
    going_on = args.knowledge and Path(args.knowledge).resolve() == existing.resolve()
    if existing.exists() and not going_on and not args.force:
        raise InputError(
            f"--out {args.out}: it holds a knowledge.json already; go on from it with "
            f"--knowledge {existing}, or replace it with --force"
        )
    summary, _ = learn_into(args)
    if args.json:
        print(json.dumps(summary))
    else:
        _print(summary)
    if not summary["novel_actions"]:
        print(
            "toolwise learn: nothing was learned (no clause fits the experiments)", file=sys.stderr
        )
        return 1
    return 0


def learn_into(
    args: argparse.Namespace, solve_seeds: tuple[int, ...] = ()
) -> tuple[dict[str, Any], Any]:
    """Run the whole learning pipeline for ``args``; return the summary and the knowledge."""
    from toolwise.agent.agent import Agent, LearnConfig
    from toolwise.agent.knowledge import KnowledgeBase
    from toolwise.bench.curve import held_out_curve
    from toolwise.core.errors import InputError, ToolwiseError
    from toolwise.core.files import write_text
    from toolwise.problems import get_problem, make_scene, makeable
    from toolwise.problems.demonstration import demonstrate
    from toolwise.strips.pddl_write import action_to_pddl

    started = time.perf_counter()
    get_problem(args.problem)
    if args.experiments == "designed" and not makeable(args.problem):
        raise InputError(
            f"the {args.problem} problem makes nothing, so its experiments cannot be "
            "designed: choose --experiments informative or random"
        )
    # A bad --knowledge is refused before anything is written.
    knowledge = KnowledgeBase.load(args.knowledge) if args.knowledge else None
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    say = _progress(args)
    videos: dict[str, str] = {}
    render = not args.no_video and rendering_available()

    def watch() -> tuple[dict[str, Any], Any]:
        video = str(out / "demonstration.mp4") if render else None
        shown = demonstrate(args.problem, args.seed, noise=args.noise, video=video)
        if not shown.outcome.success:
            raise ToolwiseError(
                f"the rival could not demonstrate on instance {args.seed} "
                f"({shown.outcome.reason}); try another --seed"
            )
        if video:
            videos["demonstration"] = "demonstration.mp4"
        write_text(out / "demonstration.json", json.dumps(shown.trace))
        return shown.trace, make_scene(args.problem, args.seed)

    agent = Agent(knowledge, progress=say)
    config = LearnConfig(
        strategy=args.experiments,
        max_experiments=args.max_experiments,
        seed=args.seed,
        frames=out / "experiments" if render else None,
    )
    lesson = agent.learn(args.problem, watch, config)
    kb = agent.knowledge
    _save(kb, out, args.problem)
    summary: dict[str, Any] = {
        "problem": args.problem,
        "seed": args.seed,
        "strategy": ", ".join(
            dict.fromkeys(p.campaign.strategy for p in lesson.parts if p.campaign)
        )
        or str(args.experiments),
        "explanation": [s.to_json() for s in lesson.explanation.steps],
        "novel_actions": [
            {
                "name": a.model.name,
                "use": a.use.value,
                "parameters": [str(p) for p in a.model.parameters],
                "precondition": [str(c) for c in a.model.precondition],
                "effects": [f"not {d}" for d in a.model.delete] + [str(x) for x in a.model.add],
                "clause": list(a.clauses),
                "pddl": action_to_pddl(a.model),
            }
            for a in lesson.actions
        ],
        "behaviours": [_part_json(part) for part in lesson.parts],
        "experiments": [e for part in lesson.parts for e in _experiments(part)],
        "n_experiments": sum(len(p.campaign.records) for p in lesson.parts if p.campaign),
        # Trials the motion planner refused before the tool moved teach the robot its
        # own geometry, but nothing was tried in the world: counted apart.
        "n_refused": sum(
            bool(r.outcome.details.get("refused"))
            for p in lesson.parts
            if p.campaign
            for r in p.campaign.records
        ),
        "n_made": sum(
            any(a.get("made") for a in r.candidate.about.values())
            for p in lesson.parts
            if p.campaign
            for r in p.campaign.records
        ),
        "settled": all(p.campaign is not None and p.campaign.settled for p in lesson.parts),
        "primitives": [p.to_json() for part in lesson.parts for p in part.primitives],
        "learning_curve": held_out_curve(lesson),  # graded: see toolwise.bench.curve
        "out": str(out),
        "videos": videos,
        "timings": dict(lesson.timings),
    }
    solved = []
    if lesson.actions:
        from toolwise.agent.solve import solve

        for seed in solve_seeds or (args.seed + 1,):
            # The video is of the first new instance the robot goes at with a tool.
            video = str(out / "learned.mp4") if render and "learned" not in videos else None
            say(f"solving a new instance ({seed}) with what was learned")
            result = solve(kb, args.problem, seed, video=video, progress=say)
            if video and Path(video).is_file():
                videos["learned"] = "learned.mp4"
            elif video:
                _note(summary, f"no video of instance {seed}: not attempted ({result.answer})")
            solved.append(result.to_json())
        _save(kb, out, args.problem)  # primitives of tools used while solving
    summary["solved"] = solved
    summary["timings"]["total_s"] = time.perf_counter() - started
    summary["report"] = str(_report(out, summary))
    return summary, kb


def _save(kb: Any, out: Path, problem: str) -> None:
    """Write knowledge.json and domain.pddl together, so that they always agree."""
    from toolwise.core.files import write_together
    from toolwise.strips.pddl_write import domain_to_pddl

    write_together(
        {
            out / "knowledge.json": kb.to_text(),
            out / "domain.pddl": domain_to_pddl(kb.domain(problem)),
        }
    )


def _part_json(part: Any) -> dict[str, Any]:
    """One novel behaviour's lesson: how the tool was used, and what was learned."""
    return {
        "behaviour": part.step.name,
        "use": part.setting.use.value,
        "tool": part.setting.tool,
        "object": part.setting.obj,
        "n_experiments": len(part.campaign.records) if part.campaign else 0,
        "n_examples": len(part.examples),
        "clause": [str(c.clause) for c in part.theory.clauses] if part.theory else [],
        "actions": [a.model.name for a in part.actions],
    }


def _experiments(part: Any) -> list[dict[str, Any]]:
    """The experiments of one novel behaviour, as the summary lists them."""
    if part.campaign is None:
        return []
    setting = part.setting
    records = part.campaign.records
    posed = any(r.outcome.seen for r in records)  # where how the objects lay was seen
    return [
        {
            "behaviour": part.step.name,
            "tool": setting.tool_tried(r.candidate),
            "attributes": r.candidate.about,
            "label": r.outcome.label,
            "reason": r.outcome.reason,
            "disagreement": r.disagreement,
            **({"pose": _pose(r, setting.roles)} if posed else {}),
            **{
                k: v
                for k, v in r.outcome.details.items()
                if k in ("frame", "seed", "wall_time_s", "refused")
            },
        }
        for r in records
    ]


def _pose(record: Any, roles: Any) -> list[str]:
    """The pose relations that held in a trial as it was set up, over the roles:
    ``toward(hook,tube)``; none where the trial turned them."""
    prefix = f"{record.candidate.id}_"
    out = []
    for name, args in record.outcome.seen:
        named = [roles.get(str(a).removeprefix(prefix), str(a)) for a in args]
        out.append(f"{name}({','.join(named)})")
    return out


def rendering_available() -> bool:
    """Whether videos can be made here; says why not when they cannot."""
    try:
        from toolwise.world._mujoco import GL_BACKEND
    except Exception:  # noqa: BLE001 - any failure to load GL means no videos
        return False
    if GL_BACKEND is None:
        print("toolwise: no OpenGL here, so no videos (install EGL or OSMesa)", file=sys.stderr)
        return False
    return True


def _report(out: Path, summary: dict[str, Any]) -> Path:
    from toolwise.motion.tools import ToolPrimitive
    from toolwise.viz.plots import learning_curve, primitive_vectors, video_frames
    from toolwise.viz.report import write_report

    pictures: dict[str, list[str]] = {}
    if summary["learning_curve"]:
        learning_curve(
            {summary["strategy"]: summary["learning_curve"]},
            out / "learning_curve.png",
            "held-out accuracy of the learned clause",
        )
        pictures["curve"] = ["learning_curve.png"]
    primitives = [ToolPrimitive.from_json(p) for p in summary["primitives"]]
    if primitives:
        primitive_vectors(primitives, out / "primitives.png", "tool primitives: object motion")
        pictures["primitives"] = ["primitives.png"]
    for name in ("demonstration", "learned"):
        if name in summary["videos"]:
            try:
                frames = video_frames(out / summary["videos"][name], out, name)
            except Exception as exc:  # noqa: BLE001 - a broken video must not lose what was learned
                _note(summary, f"no frames of {summary['videos'][name]}: {exc}")
                continue
            pictures[name] = [f.name for f in frames]
    return write_report(out, summary, pictures)


def _note(summary: dict[str, Any], text: str) -> None:
    """Say what could not be made, on stderr and in the report; learning stands."""
    print(f"toolwise learn: {text}", file=sys.stderr)
    summary.setdefault("notes", []).append(text)


def _print(summary: dict[str, Any]) -> None:
    from toolwise.generaliser.experiments import verdict

    print(
        f"learned from the rival's demonstration on {summary['problem']} "
        f"instance {summary['seed']}:"
    )
    for step in summary["explanation"]:
        print(f"  {step['name']}")
    from toolwise.viz.report import counted

    print(f"{counted(summary)}:")
    for e in summary["experiments"]:
        made = " (made)" if any(a.get("made") for a in e["attributes"].values()) else ""
        refused = ", refused" if e.get("refused") else ""
        print(f"  {e['tool']}{made}: {verdict(e['label'])}{refused} {e['reason']}")
    for action in summary["novel_actions"]:
        print(f"\n{action['clause'][0]}.\n\n{action['pddl']}")
    for s in summary["solved"]:
        tool = s["tried"][-1] if s["tried"] else "-"
        print(f"new instance {s['seed']}: {s['answer']} ({tool})")
    print(f"\nreport: {summary['report']}")


def _progress(args: argparse.Namespace):  # type: ignore[no-untyped-def]
    began = time.perf_counter()

    def say(text: str) -> None:
        if not (args.quiet or args.json):
            print(f"[{time.perf_counter() - began:5.0f} s] {text}", file=sys.stderr, flush=True)

    return say
