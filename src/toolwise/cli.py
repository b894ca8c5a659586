"""The ``toolwise`` command: turns flags into configs and hands them to the library.

Each subcommand's module is imported only when it runs, so ``toolwise plan``
starts without loading what it does not use. Errors the library raises on
purpose are printed in one line with no traceback: bad input exits 2, a task
that could not be achieved exits 1.
"""

from __future__ import annotations

import argparse
import importlib
import sys
from collections.abc import Sequence

from toolwise import __version__
from toolwise.core.errors import InputError, ToolwiseError

TYPE_CHECKING = False  # typing.TYPE_CHECKING, without importing typing (see core/values.py)
if TYPE_CHECKING:
    from typing import NoReturn

# command -> module in toolwise.commands with add_arguments(parser) and run(args) -> int
COMMANDS: dict[str, tuple[str, str]] = {
    "demo": ("demo", "show what toolwise can do, on the stick and tube or another problem"),
    "plan": ("plan", "plan with a PDDL domain and problem"),
    "execute": ("execute", "plan with the a-priori actions and carry the plan out"),
    "demonstrate": ("demonstrate", "watch the rival solve an instance and record the trace"),
    "explain": ("explain", "explain a demonstration trace with the robot's own actions"),
    "attempt": ("attempt", "try the demonstrated novel behaviour with a given tool"),
    "induce": ("induce", "learn clauses from labelled examples (ILP)"),
    "learn": ("learn", "watch the rival once and learn a new tool action"),
    "solve": ("solve", "solve a new instance with the learned knowledge"),
    "evaluate": ("evaluate", "solve many held-out instances and report the rates"),
    "create": ("create", "design the tool the robot would make when none at hand will do"),
    "export": ("export", "write a PDDL task for numeric or (--strips) classical planners"),
    "problems": ("problems", "list the built-in problems and their scenes"),
    "render": ("render", "render a scene to a picture or a short video"),
    "bench": ("bench", "run a benchmark and print ratios against its peers"),
}


class _Parser(argparse.ArgumentParser):
    """An argument parser whose errors are one line on stderr, exit 2, like every other."""

    def error(self, message: str) -> NoReturn:
        self.exit(2, f"{self.prog}: error: {message} (see {self.prog} --help)\n")


def build_parser() -> _Parser:
    parser = _Parser(
        prog="toolwise",
        description="A simulated robot that learns to use objects as tools.",
    )
    parser.add_argument("--version", action="version", version=f"toolwise {__version__}")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", parser_class=_Parser)
    for name, (module, help_text) in COMMANDS.items():
        cmd = sub.add_parser(name, help=help_text, description=help_text)
        _command_module(module).add_arguments(cmd)
    return parser


def _command_module(module: str):  # type: ignore[no-untyped-def]
    return importlib.import_module(f"toolwise.commands.{module}")


def main(argv: Sequence[str] | None = None) -> int:
    """Run the command line; return the exit code."""
    args_list = list(sys.argv[1:] if argv is None else argv)
    # Build only the subparser that is needed: importing every command's
    # module would slow down the start of the fast ones.
    if args_list and args_list[0] in COMMANDS:
        name = args_list[0]
        module = _command_module(COMMANDS[name][0])
        parser = _Parser(prog=f"toolwise {name}", description=COMMANDS[name][1])
        module.add_arguments(parser)
        args = parser.parse_args(args_list[1:])
        runner = module.run
    else:
        parser = build_parser()
        args = parser.parse_args(args_list)
        parser.print_help()
        return 0 if not args_list else 2
    try:
        return int(runner(args))
    except InputError as exc:
        print(f"toolwise {name}: error: {exc}", file=sys.stderr)
        _json_failure(args, exc, 2)
        return 2
    except ToolwiseError as exc:
        print(f"toolwise {name}: {exc}", file=sys.stderr)
        _json_failure(args, exc, 1)
        return 1
    except KeyboardInterrupt:
        print(f"toolwise {name}: interrupted", file=sys.stderr)
        return 130
    except BrokenPipeError:
        return 0


def _json_failure(args: argparse.Namespace, exc: ToolwiseError, code: int) -> None:
    """With ``--json``, stdout always holds an object: on failure, the reason and the code."""
    if not getattr(args, "json", False):
        return
    import json

    failure = {
        "success": False,
        "reason": exc.message,
        "error": type(exc).__name__,
        "exit_code": code,
    }
    print(json.dumps(failure), flush=True)


if __name__ == "__main__":
    raise SystemExit(main())
