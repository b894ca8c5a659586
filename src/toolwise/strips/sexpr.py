"""S-expressions with line numbers, the layer under the PDDL reader.

PDDL is case-insensitive, so symbols are lower-cased here; ``;`` starts a
comment that runs to the end of the line.
"""

from __future__ import annotations

import re

from toolwise.core.errors import ParseError
from toolwise.core.values import frozen

_TOKEN = re.compile(r"\s+|;[^\n]*|\(|\)|[^\s();]+")


@frozen
class Symbol:
    """A bare word of PDDL: a name, a variable, a keyword or a number."""

    text: str
    line: int


@frozen
class SList:
    """A parenthesised list, with the line of its opening parenthesis."""

    items: tuple[SExpr, ...]
    line: int

    def head(self) -> str | None:
        """Return the first item's text when it is a symbol."""
        if self.items and isinstance(self.items[0], Symbol):
            return self.items[0].text
        return None


SExpr = Symbol | SList


def read_sexpr(text: str, source: str) -> SList:
    """Read exactly one top-level list from ``text``."""
    stack: list[tuple[list[SExpr], int]] = []
    line = 1
    top: SList | None = None
    for m in _TOKEN.finditer(text):
        tok = m.group()
        if tok[0].isspace() or tok[0] == ";":
            line += tok.count("\n")
            continue
        if top is not None:
            raise ParseError(
                f"unexpected {tok!r} after the end of the definition", source=source, line=line
            )
        if tok == "(":
            stack.append(([], line))
        elif tok == ")":
            if not stack:
                raise ParseError("unbalanced ')'", source=source, line=line)
            items, start = stack.pop()
            node = SList(tuple(items), start)
            if stack:
                stack[-1][0].append(node)
            else:
                top = node
        else:
            if not stack:
                raise ParseError(f"expected '(', found {tok!r}", source=source, line=line)
            stack[-1][0].append(Symbol(tok.lower(), line))
    if stack:
        raise ParseError(
            "unbalanced '(': the list opened here is never closed", source=source, line=stack[-1][1]
        )
    if top is None:
        raise ParseError("the file is empty", source=source, line=None)
    return top
