"""The stick-and-tube problem: a reward lies in a tube the gripper cannot enter.

The robot's a-priori actions (``apriori.pddl``) are the paper's Figure 2:
``pickup`` refuses an object that is in a tube, and nothing takes an object
out of one. Getting the reward needs a tool action the robot must learn.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from toolwise.world.scene import SceneSpec

from importlib.resources import files

from toolwise.strips.domain import Domain, Problem
from toolwise.strips.pddl_read import read_domain, read_problem

NAME = "stick-tube"
DESCRIPTION = "a reward in a tube the gripper cannot enter; sticks lie around"


def apriori_domain_text() -> str:
    """Return the PDDL of the actions the robot is given a priori."""
    return files(__package__).joinpath("apriori.pddl").read_text(encoding="utf-8")


def apriori_domain() -> Domain:
    """Return the actions the robot is given a priori."""
    return read_domain(apriori_domain_text(), source="stick_tube/apriori.pddl")


def default_problem_text() -> str:
    """Return the PDDL of the default task: get hold of the reward in the tube."""
    return files(__package__).joinpath("default.pddl").read_text(encoding="utf-8")


def default_problem(domain: Domain | None = None) -> Problem:
    """Return the default task over ``domain`` (the a-priori actions by default)."""
    return read_problem(
        default_problem_text(), domain or apriori_domain(), source="stick_tube/default.pddl"
    )


def goal(scene: SceneSpec) -> list[str]:
    """Return what the rival achieves in ``scene``: holding the reward."""
    return ["holding(robot,reward)"]
