"""The tool-use problems: stick and tube, ramp, tray.

Each problem is a subpackage that knows its a-priori actions and, as later
issues add them, its scenes, rival and ground truth. Problems register here
by name; nothing scans for them.
"""

from __future__ import annotations

import importlib
from types import ModuleType
from typing import TYPE_CHECKING, Any

from toolwise.core.errors import InputError

if TYPE_CHECKING:
    from collections.abc import Mapping

    from toolwise.strips.domain import Domain
    from toolwise.world.objects import ObjectSpec
    from toolwise.world.scene import SceneSpec

PROBLEMS: dict[str, str] = {
    "stick-tube": "toolwise.problems.stick_tube",
    "ramp": "toolwise.problems.ramp",
    "tray": "toolwise.problems.tray",
}


def get_problem(name: str) -> ModuleType:
    """Return the module of the problem registered as ``name``."""
    if name not in PROBLEMS:
        known = ", ".join(sorted(PROBLEMS))
        raise InputError(f"unknown problem {name!r} (known: {known})")
    return importlib.import_module(PROBLEMS[name])


def apriori_domain(problem: str) -> Domain:
    """Return the actions a registered problem gives the robot a priori (its apriori.pddl)."""
    from importlib.resources import files

    from toolwise.strips.pddl_read import read_domain

    get_problem(problem)
    package = PROBLEMS[problem]
    text = files(package).joinpath("apriori.pddl").read_text(encoding="utf-8")
    return read_domain(text, source=f"{package.rsplit('.', 1)[-1]}/apriori.pddl")


def make_scene(problem: str, seed: int = 0) -> SceneSpec:
    """Return the scene of a registered problem's instance ``seed``, or of a TOML spec.

    ``problem`` is a registered name, or the path of a ``.toml`` scene spec
    (see :mod:`toolwise.world.spec`), in which case ``seed`` is not used.
    """
    if problem.endswith(".toml"):
        from toolwise.world.spec import load_scene

        return load_scene(problem)
    return _scene_module(problem, "make_scene")(seed)  # type: ignore[no-any-return]


def experiment_pool(problem: str, seed: int = 0) -> dict[str, list[ObjectSpec]]:
    """Return the objects a problem offers for the robot's own experiments, by kind."""
    return _scene_module(problem, "experiment_pool")(seed)  # type: ignore[no-any-return]


def experiment_scene(problem: str, objects: Mapping[str, ObjectSpec], seed: int = 0) -> SceneSpec:
    """Return an instance of ``problem`` set up with ``objects`` under the names given."""
    return _scene_module(problem, "experiment_scene")(objects, seed)  # type: ignore[no-any-return]


def loaded_scene(problem: str, scene: SceneSpec, carrier: str) -> SceneSpec:
    """Return ``scene`` with the problem's loads already on ``carrier`` (a tray)."""
    return _scene_module(problem, "loaded")(scene, carrier)  # type: ignore[no-any-return]


def evaluation_scene(problem: str, seed: int, solvable: bool) -> SceneSpec:
    """A held-out instance of ``problem`` for grading, solvable or not by its ground truth.

    For grading only (``toolwise evaluate``): the truth is never on the learning path.
    """
    get_problem(problem)
    try:
        truth = importlib.import_module(PROBLEMS[problem] + ".truth")
    except ModuleNotFoundError:
        raise InputError(f"the {problem} problem has no ground truth to grade with yet") from None
    return truth.evaluation_scene(seed, solvable)  # type: ignore[no-any-return]


def _scene_module(problem: str, function: str) -> Any:
    get_problem(problem)
    module = importlib.import_module(PROBLEMS[problem] + ".scene")
    if not hasattr(module, function):
        raise InputError(f"the {problem} problem does not set up experiments yet")
    return getattr(module, function)
