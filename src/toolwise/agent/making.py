"""What the robot can make for a designed trial (:mod:`toolwise.agent.design`).

A problem says what it can make by role: each numeric attribute's range and
tolerance (``Makeable``: a stick's length and width, a hook's handle and
tip) and each symbolic attribute's values (``MakeableSymbols``: a tray's
orientation). Where it can make the members of a group (a tray's loads),
two groups are made from the demonstration's, at the ends of those ranges.
"""

from __future__ import annotations

from collections.abc import Mapping

from toolwise.world.objects import ObjectSpec

# role -> attribute -> (least, greatest, tolerance), in metres
Makeable = Mapping[str, Mapping[str, tuple[float, float, float]]]
# role -> symbolic attribute -> the values it can be made in
MakeableSymbols = Mapping[str, Mapping[str, tuple[str, ...]]]


def made_groups(
    members: Mapping[str, ObjectSpec], ranges: Mapping[str, tuple[float, float, float]]
) -> list[dict[str, ObjectSpec]]:
    """Two groups made from ``members``: every member with each attribute of
    ``ranges`` at the least, and then at the greatest, of what can be made. The
    number of members and the rest of what they are stay the demonstration's;
    the second is the hardest group there can be."""
    out = []
    for k, end in enumerate((0, 1), start=1):
        group = {}
        for name, member in members.items():
            made = {a: bounds[end] for a, bounds in ranges.items() if a in values_of(member)}
            group[name] = member.with_attributes(f"{member.name}_made{k}", **made)
        out.append(group)
    return out


def values_of(spec: ObjectSpec) -> dict[str, float]:
    """An object's numeric attributes, as floats."""
    return {k: float(v) for k, v in spec.attributes().items()}
