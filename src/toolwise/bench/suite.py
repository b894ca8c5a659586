"""The tasks of a folder of planning-competition domains, for ``toolwise bench plan --suite``.

The layout is the one pyperplan's ``benchmarks/`` folder and most IPC copies
use: one folder per domain, holding its problems and either one domain file
for all of them (``domain.pddl``) or one per problem (``domain01.pddl`` beside
``task01.pddl``, ``p01-domain.pddl`` or ``domain-p01.pddl`` beside
``p01.pddl``). A file is a problem when it says ``(:domain``; every other
``.pddl`` file is a domain. A problem whose domain cannot be told is left out
and named, never guessed.
"""

from __future__ import annotations

import re
from pathlib import Path

from toolwise.core.errors import InputError
from toolwise.core.files import read_text

_DIGITS = re.compile(r"\d+")


def natural(name: str) -> tuple[object, ...]:
    """Sort key that puts ``task2`` before ``task10``."""
    return tuple(int(part) if part.isdigit() else part for part in re.split(r"(\d+)", name))


def suite_tasks(root: Path, per_domain: int) -> tuple[list[tuple[str, Path, Path]], list[str]]:
    """Return ``(name, domain, problem)`` for the first problems of each domain folder.

    Args:
        root: the suite's folder, holding one folder per domain (or the
            problems of one domain itself).
        per_domain: how many problems of each domain to take, in natural order.

    Returns:
        The tasks, and a note for each problem left out because its domain
        file could not be told.
    """
    if not root.is_dir():
        raise InputError(f"--suite {root}: not a folder")
    folders = [root, *sorted((p for p in root.iterdir() if p.is_dir()), key=lambda p: p.name)]
    tasks: list[tuple[str, Path, Path]] = []
    left_out: list[str] = []
    for folder in folders:
        files = sorted(folder.glob("*.pddl"), key=lambda p: natural(p.name))
        problems = [f for f in files if "(:domain" in read_text(f, "PDDL file").lower()]
        domains = [f for f in files if f not in problems]
        for problem in problems[:per_domain]:
            domain = _domain_of(problem, domains)
            label = f"{folder.name}/{problem.stem}"
            if domain is None:
                left_out.append(f"{label}: no domain file can be told for it")
            else:
                tasks.append((label, domain, problem))
    if not tasks and not left_out:
        raise InputError(f"--suite {root}: no PDDL problems in it or in its folders")
    return tasks, left_out


def _domain_of(problem: Path, domains: list[Path]) -> Path | None:
    """The problem's own domain file, else the folder's ``domain.pddl``, else its only one."""
    names = {d.name: d for d in domains}
    stem = problem.stem
    for name in (f"domain-{stem}.pddl", f"{stem}-domain.pddl", f"domain_{stem}.pddl"):
        if name in names:
            return names[name]
    digits = _DIGITS.findall(stem)
    matching = [d for d in domains if digits and _DIGITS.findall(d.stem) == digits]
    if len(matching) == 1:
        return matching[0]
    if "domain.pddl" in names:
        return names["domain.pddl"]
    return domains[0] if len(domains) == 1 else None
