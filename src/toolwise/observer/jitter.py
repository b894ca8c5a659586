"""Jitter removal: a literal that flicks on and off too briefly is smoothed away.

When the gripper closes on an object, ``holding(robot,X)`` may appear and
vanish a few times before the grip is firm; positioning noise does the same
to ``in`` and ``on`` at a boundary. Before explaining, every run of an atom's
value (true or false) shorter than ``min_duration`` seconds, and with the
same value on both sides, is set to that value. The first and last runs are
kept whatever their length: there is nothing on their other side.
"""

from __future__ import annotations

from toolwise.core.logic import Atom
from toolwise.core.state import AbstractState
from toolwise.observer.traces import Observation


def remove_jitter(
    observations: tuple[Observation, ...], min_duration: float
) -> tuple[Observation, ...]:
    """Return the observations with flickers shorter than ``min_duration`` removed."""
    if min_duration <= 0 or len(observations) < 3:
        return observations
    times = [o.t for o in observations]
    atoms: set[Atom] = set()
    for o in observations:
        atoms |= o.state.atoms
    truth = {a: [a in o.state for o in observations] for a in atoms}
    for values in truth.values():
        _smooth(values, times, min_duration)
    out = []
    for i, o in enumerate(observations):
        state = AbstractState((a for a, v in truth.items() if v[i]), o.state.values)
        out.append(Observation(o.t, state))
    return tuple(out)


def _smooth(values: list[bool], times: list[float], min_duration: float) -> None:
    changed = True
    while changed:
        changed = False
        runs = _runs(values)
        for k in range(1, len(runs) - 1):
            start, end = runs[k]
            before, after = runs[k - 1], runs[k + 1]
            lasted = times[after[0]] - times[start]
            if lasted < min_duration and values[before[0]] == values[after[0]]:
                for i in range(start, end + 1):
                    values[i] = values[before[0]]
                changed = True
                break


def _runs(values: list[bool]) -> list[tuple[int, int]]:
    runs = []
    start = 0
    for i in range(1, len(values) + 1):
        if i == len(values) or values[i] != values[start]:
            runs.append((start, i - 1))
            start = i
    return runs
