"""Ground-truth tool concepts of the three problems, and labelled examples drawn from them.

These grade the Generaliser in tests and benchmarks; nothing on the learning
path imports them. Each concept describes an example by two objects in their
roles (the tool and what it is used on) with the attributes that matter and
five distractors, and labels it by the true rule:

* **stick-tube**: the stick is longer than the tube and narrower than its
  opening;
* **ramp**: the ramp is at least as high as the platform, and its slope is
  below 0.42 rad (24 degrees);
* **tray**: the tray's area is at least the load's total footprint, and its
  rim is at least 2 cm high.

Examples are drawn half positive and half negative (rejection sampling), so
that even small sets have both; ``noise`` flips that fraction of labels.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from toolwise.core.errors import InputError
from toolwise.generaliser.examples import Example, ExampleSet, Fact

SLOPE_LIMIT_RAD = 0.42
RIM_MIN_M = 0.02
COLOURS = ("red", "green", "blue", "yellow")
MATERIALS = ("wood", "steel", "plastic")

Sample = dict[str, dict[str, float | str]]


@dataclass(frozen=True)
class Concept:
    """A true rule over two objects in their roles, and how to draw them."""

    name: str
    roles: tuple[str, str]
    draw: Callable[[np.random.Generator], Sample]
    rule: Callable[[Sample], bool]
    description: str


def _common(rng: np.random.Generator) -> dict[str, float | str]:
    return {
        "mass": round(float(rng.uniform(0.1, 3.0)), 3),
        "colour": str(rng.choice(COLOURS)),
        "material": str(rng.choice(MATERIALS)),
    }


def _uniform(rng: np.random.Generator) -> Callable[[float, float], float]:
    def draw(low: float, high: float) -> float:
        return round(float(rng.uniform(low, high)), 4)

    return draw


def _stick_tube(rng: np.random.Generator) -> Sample:
    u = _uniform(rng)
    return {
        "stick": {
            "length": u(0.2, 0.8),
            "width": u(0.01, 0.08),
            "height": u(0.01, 0.05),
            **_common(rng),
        },
        "tube": {
            "length": u(0.3, 0.6),
            "width": u(0.03, 0.07),
            "height": u(0.05, 0.12),
            **_common(rng),
        },
    }


def _ramp(rng: np.random.Generator) -> Sample:
    u = _uniform(rng)
    return {
        "ramp": {
            "height": u(0.05, 0.3),
            "slope": u(0.1, 0.7),
            "length": u(0.3, 1.2),
            "width": u(0.3, 0.8),
            **_common(rng),
        },
        "platform": {
            "height": u(0.05, 0.3),
            "length": u(0.8, 1.6),
            "width": u(0.8, 1.6),
            **_common(rng),
        },
    }


def _tray(rng: np.random.Generator) -> Sample:
    u = _uniform(rng)
    return {
        "tray": {
            "area": u(0.04, 0.3),
            "rim": u(0.0, 0.05),
            "length": u(0.2, 0.6),
            "width": u(0.2, 0.5),
            **_common(rng),
        },
        "load": {
            "area": u(0.04, 0.3),
            "height": u(0.03, 0.15),
            "length": u(0.05, 0.3),
            **_common(rng),
        },
    }


def _num(sample: Sample, role: str, key: str) -> float:
    value = sample[role][key]
    assert isinstance(value, float)
    return value


CONCEPTS: dict[str, Concept] = {
    "stick-tube": Concept(
        "stick-tube",
        ("stick", "tube"),
        _stick_tube,
        lambda s: (
            _num(s, "stick", "length") > _num(s, "tube", "length")
            and _num(s, "stick", "width") < _num(s, "tube", "width")
        ),
        "length(stick) > length(tube) and width(stick) < width(tube)",
    ),
    "ramp": Concept(
        "ramp",
        ("ramp", "platform"),
        _ramp,
        lambda s: (
            _num(s, "ramp", "height") >= _num(s, "platform", "height")
            and _num(s, "ramp", "slope") < SLOPE_LIMIT_RAD
        ),
        f"height(ramp) >= height(platform) and slope(ramp) < {SLOPE_LIMIT_RAD}",
    ),
    "tray": Concept(
        "tray",
        ("tray", "load"),
        _tray,
        lambda s: (
            _num(s, "tray", "area") >= _num(s, "load", "area")
            and _num(s, "tray", "rim") >= RIM_MIN_M
        ),
        f"area(tray) >= area(load) and rim(tray) >= {RIM_MIN_M}",
    ),
}


def concept(name: str) -> Concept:
    if name not in CONCEPTS:
        raise InputError(f"unknown concept {name!r} (known: {', '.join(CONCEPTS)})")
    return CONCEPTS[name]


def make_examples(
    name: str,
    n: int,
    seed: int = 0,
    noise: float = 0.0,
    prefix: str = "e",
    balanced: bool = True,
    missed: float = 0.0,
) -> ExampleSet:
    """Draw ``n`` labelled examples of concept ``name``.

    ``noise`` of the labels are flipped, either way. ``missed`` of the
    positives are labelled failures: the noise of the robot's own trials,
    where a tool that would do can still fail (a grip slips, a push strays),
    but a tool that cannot do does not succeed by chance.
    """
    c = concept(name)
    rng = np.random.default_rng(seed)
    misses = np.random.default_rng((seed, 1))  # the same draws as without them
    examples = []
    for i in range(n):
        want = i % 2 == 0
        for _ in range(10_000):
            sample = c.draw(rng)
            if not balanced or c.rule(sample) == want:
                break
        label = int(c.rule(sample))
        if noise and rng.random() < noise:
            label = 1 - label
        if missed and label == 1 and misses.random() < missed:
            label = 0
        examples.append(_example(f"{prefix}{i}", label, sample))
    order = rng.permutation(n)
    return ExampleSet("useful", tuple(examples[int(k)] for k in order))


def _example(ident: str, label: int, sample: Sample) -> Example:
    facts: list[Fact] = []
    for role in sample:
        facts.append((role, (ident, f"{ident}_{role}")))
    for role, attrs in sample.items():
        for key, value in attrs.items():
            facts.append((key, (f"{ident}_{role}", value)))
    return Example(ident, label, tuple(facts))
