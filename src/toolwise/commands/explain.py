"""``toolwise explain TRACE.json``: explain a demonstration with the robot's actions."""

from __future__ import annotations

import argparse
import json

from toolwise.commands import flags


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("trace", help="a demonstration trace (JSON; see docs/commands.md)")
    parser.add_argument(
        "--domain",
        help="PDDL domain of the actions to explain with "
        "(default: the a-priori actions of the trace's problem)",
    )
    parser.add_argument(
        "--jitter",
        type=flags.real(0.0, 60.0),
        default=0.5,
        metavar="S",
        help="smooth away flickers shorter than S seconds (default %(default)s)",
    )
    parser.add_argument("--json", action="store_true", help="print the explanation as JSON")


def run(args: argparse.Namespace) -> int:
    from toolwise.core.errors import InputError
    from toolwise.observer.explain import explain, explanation_json
    from toolwise.observer.traces import check_against, load_trace

    demo = load_trace(args.trace)
    if args.domain:
        from toolwise.strips.pddl_read import load_domain

        domain = load_domain(args.domain)
    elif demo.problem is not None:
        from toolwise.problems import apriori_domain

        domain = apriori_domain(demo.problem)
    else:
        raise InputError(f"{args.trace}: the trace names no problem; give --domain")
    check_against(demo, domain, args.trace)
    with flags.naming(args.trace):
        explanation = explain(demo, domain, jitter_s=args.jitter)
    if args.json:
        print(json.dumps(explanation_json(explanation)))
        return 0
    for step in explanation.steps:
        line = f"{step.t_start:7.2f}-{step.t_end:7.2f} s  {step.name}"
        if step.effects and step.kind.value == "novel":
            line += f"   effects: {', '.join(str(e) for e in step.effects)}; tool: {step.tool}"
            if step.use is not None:
                line += f" ({step.use.value})"
        print(line)
    if not explanation.supported:
        print(
            "(no explanation satisfies the support constraint; showing the shortest: "
            f"{explanation.unsupported} supports nothing later)"
        )
    return 0
