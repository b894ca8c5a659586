"""``toolwise induce TRAIN.json``: learn clauses from labelled examples (ILP).

The example format is documented in :mod:`toolwise.generaliser.examples` and
in docs/commands.md. With ``--test`` the learned clauses are run on each test
example; test labels are optional, and when present the test accuracy is
reported as well.
"""

from __future__ import annotations

import argparse
import json

from toolwise.commands import flags


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("train", metavar="TRAIN.json", help="labelled examples to learn from")
    parser.add_argument("--test", metavar="TEST.json", help="examples to predict")
    parser.add_argument("--seed", type=flags.seed, default=0, help="order of the seed examples")
    parser.add_argument(
        "--noise",
        type=flags.real(0.0, 0.99),
        default=0.2,
        metavar="F",
        help="largest share of a clause's covered examples that may be negative "
        "(default %(default)s)",
    )
    parser.add_argument(
        "--max-tests",
        type=flags.count(1, 12),
        default=4,
        metavar="K",
        help="clause-length bound, in comparisons and checks (default %(default)s)",
    )
    parser.add_argument(
        "--beam",
        type=flags.count(1, 1000),
        default=8,
        metavar="K",
        help="beam width (default %(default)s)",
    )
    parser.add_argument("--json", action="store_true", help="print a JSON summary")


def run(args: argparse.Namespace) -> int:
    import sys

    from toolwise.generaliser.examples import check_arities, load_examples
    from toolwise.generaliser.ilp import ILPConfig, learn

    train = load_examples(args.train)
    test = load_examples(args.test, labelled=False) if args.test else None
    if test is not None:
        check_arities(train.examples + test.examples, f"{args.train} and {args.test}")
    config = ILPConfig(noise=args.noise, max_tests=args.max_tests, beam=args.beam, seed=args.seed)
    with flags.naming(args.train):
        theory = learn(train, config)
    with flags.naming(args.test or args.train):
        predictions = theory.predict(test.examples) if test is not None else {}
    summary: dict[str, object] = {
        "target": theory.target,
        "clauses": [str(c.clause) for c in theory.clauses],
        "coverage": [c.to_json() for c in theory.clauses],
        "train_accuracy": theory.train_accuracy,
        "time_s": theory.time_s,
        "predictions": predictions,
    }
    if test is not None and test.labelled:
        summary["test_accuracy"] = theory.accuracy(test.examples)
    if args.json:
        print(json.dumps(summary))
    else:
        print(theory)
        print(
            f"% train accuracy {theory.train_accuracy:.3f} over {len(train.examples)} examples, "
            f"learned in {theory.time_s:.3f} s",
        )
        if "test_accuracy" in summary:
            print(
                f"% test accuracy {summary['test_accuracy']:.3f} over {len(predictions)} examples"
            )
        elif predictions:
            for ident, label in predictions.items():
                print(f"{ident} {label}")
    if not theory.clauses:
        print(f"toolwise induce: no clause for {theory.target} fits the examples", file=sys.stderr)
        return 1
    return 0
