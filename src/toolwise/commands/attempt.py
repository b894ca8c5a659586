"""``toolwise attempt PROBLEM --tool NAME``: try the demonstrated novel behaviour with a tool.

The novel behaviour comes from the rival's demonstration, explained with the
a-priori actions: its effects (``not in(reward,tube1)``) and the object they
are about. The robot picks up the tool, learns its primitives on the object
(or loads them from ``--knowledge``), plans a tool motion into the region
where the effects hold, and runs it closed loop.

How the tool is used follows from what the rival did with the demonstrated
one, as the explanation says (never from the object's kind), through the
agent's one dispatch (:func:`toolwise.agent.using.use_tool`): a held tool
pushes the object; a tool that was itself moved (a ramp) is pushed with the
fingers; a tool driven over is crossed. A tool that carries what the
effects are about (a tray) is attempted with the loads already on it, as
putting them there (a-priori pickups and drops) would leave them.
"""

from __future__ import annotations

import argparse
import json
import sys
from typing import Any

from toolwise.commands import flags


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("problem", help="a built-in problem with a rival")
    parser.add_argument("--seed", type=flags.seed, default=0, help="instance and randomness")
    parser.add_argument("--tool", required=True, help="the object to try as the tool")
    parser.add_argument(
        "--demo",
        metavar="TRACE.json",
        help="a recorded demonstration to explain (default: the rival shows it on --demo-seed)",
    )
    parser.add_argument(
        "--demo-seed", type=flags.seed, help="instance the rival demonstrates on (default: --seed)"
    )
    parser.add_argument(
        "--knowledge",
        metavar="FILE.json",
        help="load the tool's primitives from here if it has them; save them there if not",
    )
    parser.add_argument(
        "--video", type=flags.out_file(".mp4"), metavar="FILE.mp4", help="record the attempt"
    )
    parser.add_argument("--json", action="store_true", help="print a JSON summary")
    parser.add_argument("--quiet", action="store_true", help="no progress messages")


def run(args: argparse.Namespace) -> int:
    from toolwise.agent.knowledge import check_file
    from toolwise.agent.trials import worked_on
    from toolwise.agent.using import use_tool
    from toolwise.core.errors import InputError
    from toolwise.core.files import check_output
    from toolwise.core.usage import ToolUse
    from toolwise.executor.behaviours import GRASPABLE
    from toolwise.manipulation.knowledge import load_primitives, save_primitives, with_primitives
    from toolwise.problems import make_scene

    def say(text: str) -> None:
        if not (args.quiet or args.json):
            print(text, file=sys.stderr)

    if args.knowledge:  # checked, and checked writable, before any work
        check_file(args.knowledge)
        check_output(args.knowledge, "--knowledge")
    scene = make_scene(args.problem, args.seed)
    kinds = {o.name: o.kind for o in scene.objects}
    if args.tool not in kinds:
        raise InputError(f"--tool {args.tool}: no such object in instance {args.seed}")
    if not args.demo:
        say("the rival demonstrates, and its demonstration is explained ...")
    novel = _novel_behaviour(args)
    tool_spec = scene.object(args.tool)
    demonstrated = novel["tool"]
    use = novel["use"]
    if use is None:
        raise InputError(f"cannot tell how the rival used {demonstrated}")
    # The tool tried stands in for the demonstrated one: of the same kind
    # when the tool was itself moved, carried, or driven over.
    if use is not ToolUse.HELD and tool_spec.kind is not kinds.get(demonstrated):
        did = {ToolUse.MOVED: "moved", ToolUse.CARRIES: "carried the load on"}
        raise InputError(
            f"--tool {args.tool}: the rival {did.get(use, 'drove over')} {demonstrated}; "
            "try an object of its kind"
        )
    if use is ToolUse.CARRIES:
        # Effects said of the demonstrated tray itself are said of this one.
        return _carry(args, scene, _renamed(novel, demonstrated, args.tool), say)
    if use is ToolUse.HELD and tool_spec.kind not in GRASPABLE:
        raise InputError(f"--tool {args.tool}: a {tool_spec.kind.value} does not fit the gripper")
    # The object is what the effects are about (the demonstration's tool is not),
    # or the tool itself when it was what moved.
    about = [a for a in novel["arguments"] if a in kinds and a not in (args.tool, demonstrated)]
    obj = worked_on(use, args.tool, about, lambda a: kinds[a].movable)
    if obj is None and use is ToolUse.HELD:
        raise InputError("the novel behaviour moves no object this tool could push")
    if obj is None:
        raise InputError("the novel behaviour names no object to get to over the tool")
    if use is not ToolUse.HELD:
        novel = _renamed(novel, demonstrated, args.tool)
    known = None
    if args.knowledge and use is not ToolUse.SUPPORT:
        known = load_primitives(args.knowledge, tool_spec, scene.object(obj))
    entries = with_primitives([], tool_spec, scene.object(obj), known) if known else []
    say(f"trying {args.tool} on {obj} for {', '.join(novel['effects'])} ...")
    result, sim_time = _simulated(
        args,
        scene,
        lambda ctx: use_tool(ctx, entries, use, args.tool, obj, novel["literals"], args.seed),
    )
    if args.knowledge and known is None and result.primitives:
        save_primitives(args.knowledge, tool_spec, scene.object(obj), result.primitives)
    return _report(args, novel, result, sim_time, obj=obj)


def _simulated(args: argparse.Namespace, scene: Any, act: Any) -> tuple[Any, float]:
    """Run ``act(ctx)`` in a fresh simulator of ``scene`` (recording ``--video``);
    return its result and the simulated time it took."""
    from contextlib import ExitStack

    import numpy as np

    from toolwise.executor.behaviours import Context
    from toolwise.executor.calibration import default_primitives
    from toolwise.executor.recorder import RecordingRobot
    from toolwise.world.sim import SimConfig, Simulator

    sim = Simulator(scene, SimConfig(seed=args.seed))
    with ExitStack() as stack:
        on_frame = None
        if args.video:
            from toolwise.world.render import record_video

            on_frame = record_video(stack, sim, args.video)
        robot = RecordingRobot(sim, 0.1, on_frame)
        ctx = Context(robot, scene, default_primitives(), np.random.default_rng(args.seed))
        result = act(ctx)
    return result, sim.time


def _report(
    args: argparse.Namespace,
    novel: dict[str, Any],
    result: Any,
    sim_time: float,
    obj: str | None = None,
    carrying: bool = False,
) -> int:
    import statistics

    summary = {
        "success": result.success,
        "tool": args.tool,
        "object": obj,
        "effects": novel["effects"],
        "reason": result.reason,
        "primitives": [p.to_json() for p in result.primitives],
        "replans": result.replans,
        "planning_s": result.planning_s,
        "median_planning_s": statistics.median(result.planning_s) if result.planning_s else None,
        "sim_time_s": sim_time,
        "wall_time_s": result.wall_time_s,
    }
    if carrying:
        from toolwise.manipulation.carrying import kept

        summary["carrying_primitives"] = [p.name for p in kept(result.primitives)]
    if args.json:
        print(json.dumps(summary))
    elif result.success:
        print(
            f"{args.tool} did it: {', '.join(novel['effects'])} in {sim_time:.1f} s simulated, "
            f"{result.replans} replans, {len(result.primitives)} tool primitives"
        )
    if not result.success:
        print(f"toolwise attempt: {args.tool} did not do it: {result.reason}", file=sys.stderr)
        return 1
    return 0


def _carry(args: argparse.Namespace, scene: Any, novel: dict[str, Any], say: Any) -> int:
    """Load the tray ``--tool`` with what the effects are about, and carry it there."""
    from toolwise.manipulation.carrying import attempt_carry
    from toolwise.manipulation.knowledge import load_carrying, save_carrying

    tray = scene.object(args.tool)
    names = {n for n in novel["arguments"] if n != args.tool}
    loads = [o for o in scene.objects if o.name in names and o.movable]
    primitives = load_carrying(args.knowledge, tray, loads) if args.knowledge else None
    say(f"loading {args.tool} and carrying it for {', '.join(novel['effects'])} ...")
    result, sim_time = _simulated(
        args,
        scene,
        lambda ctx: attempt_carry(
            ctx, args.tool, novel["literals"], primitives, seed=args.seed, load=True
        ),
    )
    if args.knowledge and primitives is None and result.primitives:
        save_carrying(args.knowledge, tray, loads, result.primitives)
    return _report(args, novel, result, sim_time, carrying=True)


def _renamed(novel: dict[str, Any], old: str, new: str) -> dict[str, Any]:
    """The novel behaviour with object ``old`` replaced by ``new`` in its effects."""
    from toolwise.core.logic import renamed

    literals = renamed(novel["literals"], old, new)
    arguments = [new if a == old else a for a in novel["arguments"]]
    return {
        **novel,
        "literals": literals,
        "effects": [str(e) for e in literals],
        "tool": new,
        "arguments": arguments,
    }


def _novel_behaviour(args: argparse.Namespace) -> dict[str, Any]:
    """The first novel behaviour of the explained demonstration: effects and objects."""
    from toolwise.core.errors import ExecutionFailure, InputError
    from toolwise.observer.explain import explain
    from toolwise.observer.traces import check_against, load_trace, parse_trace
    from toolwise.problems import apriori_domain

    domain = apriori_domain(args.problem)
    seed = args.seed if args.demo_seed is None else args.demo_seed
    if args.demo:
        demo = load_trace(args.demo)
        if demo.problem is not None and demo.problem != args.problem:
            raise InputError(f"{args.demo}: a demonstration of {demo.problem}, not {args.problem}")
        check_against(demo, domain, args.demo)
    else:
        from toolwise.problems.demonstration import demonstrate

        shown = demonstrate(args.problem, seed)
        if not shown.outcome.success:
            raise ExecutionFailure(
                f"the rival could not demonstrate on instance {seed} ({shown.outcome.reason}); "
                "give --demo-seed or --demo"
            )
        demo = parse_trace(shown.trace, f"demonstration of instance {seed}")
    where = args.demo or f"the demonstration of instance {seed}"
    with flags.naming(where):
        explanation = explain(demo, domain)
    if not explanation.novel:
        raise InputError(f"{where}: it has no novel behaviour to attempt")
    step = explanation.novel[0]
    arguments = []
    for lit in step.effects:
        for arg in lit.atom.args:
            name = str(getattr(arg, "value", arg))
            if name not in arguments:
                arguments.append(name)
    return {
        "effects": [str(e) for e in step.effects],
        "literals": step.effects,
        "arguments": arguments,
        "tool": step.tool,
        "use": step.use,
    }
