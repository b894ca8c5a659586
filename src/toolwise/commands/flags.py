"""Flag types shared by the commands: every value is checked while the flags are read.

A bad value is refused by ``argparse`` before any work starts, in one line
that names the flag (see :func:`toolwise.cli.main`). Numbers must be finite
and in range; output paths must be writable where they point.
"""

from __future__ import annotations

import argparse
import math
from collections.abc import Callable, Iterator
from contextlib import contextmanager

from toolwise.core.errors import InputError
from toolwise.core.files import check_output, check_output_folder

TYPE_CHECKING = False  # typing.TYPE_CHECKING, without importing typing (see core/values.py)
if TYPE_CHECKING:
    from toolwise.bench.backends import Where

MAX_SEED = 2**63 - 1


def seed(text: str) -> int:
    """A seed: a whole number from 0 to 2**63 - 1."""
    value = _int(text)
    if not 0 <= value <= MAX_SEED:
        raise argparse.ArgumentTypeError(f"a seed is a whole number from 0 to 2**63-1, not {text}")
    return value


def count(low: int = 1, high: int | None = None) -> Callable[[str], int]:
    """A whole number from ``low`` to ``high`` (no upper bound when None)."""

    def parse(text: str) -> int:
        value = _int(text)
        if value < low or (high is not None and value > high):
            top = "" if high is None else f" to {high}"
            raise argparse.ArgumentTypeError(f"must be a whole number from {low}{top}, not {text}")
        return value

    parse.__name__ = "count"  # argparse names the type in its messages
    return parse


def real(low: float, high: float, *, above: bool = False) -> Callable[[str], float]:
    """A finite number from ``low`` (or above it, when ``above``) to ``high``."""

    def parse(text: str) -> float:
        try:
            value = float(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"not a number: {text!r}") from None
        if not math.isfinite(value):
            raise argparse.ArgumentTypeError(f"must be a finite number, not {text}")
        if value < low or (above and value == low) or value > high:
            span = f"above {low:g} and at most" if above else f"from {low:g} to"
            raise argparse.ArgumentTypeError(f"must be {span} {high:g}, not {text}")
        return value

    parse.__name__ = "number"
    return parse


def out_file(*suffixes: str) -> Callable[[str], str]:
    """A file to write: its folder exists and takes files, and it ends in ``suffixes``."""

    def parse(text: str) -> str:
        try:
            return check_output(text, "", suffixes=suffixes)
        except InputError as exc:
            raise argparse.ArgumentTypeError(exc.message) from None

    parse.__name__ = "file"
    return parse


def out_folder(text: str) -> str:
    """A folder to write into: it exists as a folder, or can be made."""
    try:
        return check_output_folder(text, "")
    except InputError as exc:
        raise argparse.ArgumentTypeError(exc.message) from None


def _int(text: str) -> int:
    try:
        return int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"not a whole number: {text!r}") from None


@contextmanager
def naming(what: str) -> Iterator[None]:
    """Name ``what`` (a file, or a flag and its value) in any bad-input error that does not.

    The library reports what is wrong with a value; the command knows where
    the value came from. ``with naming(args.train): ...`` makes every refusal
    say both.
    """
    try:
        yield
    except InputError as exc:
        if what in exc.message or exc.message.startswith(what.split(" ")[0]):
            raise
        raise InputError(f"{what}: {exc.message}", **exc.info) from None


def backend(text: str) -> str:
    """A backend of :mod:`toolwise.bench.backends` that can run here (Ray only if installed)."""
    from toolwise.bench.backends import check_backend

    try:
        return check_backend(text)
    except InputError as exc:
        raise argparse.ArgumentTypeError(exc.message) from None


def add_backend(parser: argparse.ArgumentParser, what: str) -> None:
    """The flags that say where ``what`` runs: ``--workers``, ``--backend``, ``--address``."""
    parser.add_argument(
        "--workers",
        type=count(1, 64),
        default=2,
        metavar="K",
        help="processes, or the CPUs of a local Ray (default: %(default)s)",
    )
    parser.add_argument(
        "--backend",
        type=backend,
        default="process",
        metavar="NAME",
        help=f"where {what} run: process (default) or ray (pip install 'toolwise[ray]')",
    )
    parser.add_argument(
        "--address",
        metavar="ADDR",
        help="with --backend ray, the cluster to join (auto, or ray://HEAD:10001); "
        "without it a local Ray is started",
    )


def where(args: argparse.Namespace) -> Where:
    """Where the flags of :func:`add_backend` send the runs."""
    from toolwise.bench.backends import Where

    return Where(args.workers, args.backend, args.address)
