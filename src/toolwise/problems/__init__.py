"""The tool-use problems: stick and tube, ramp, tray, hook.

Each problem is a subpackage that knows its a-priori actions and, as later
issues add them, its scenes, rival and ground truth. Problems register here
by name; nothing scans for them.
"""

from __future__ import annotations

import importlib
from pathlib import Path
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
    "hook-tube": "toolwise.problems.hook_tube",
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
    if problem not in PROBLEMS and ("/" in problem or Path(problem).exists()):
        raise InputError(f"{problem}: a scene spec is a .toml file")
    return _scene_module(problem, "make_scene")(seed)  # type: ignore[no-any-return]


def experiment_pool(problem: str, seed: int = 0) -> dict[str, list[ObjectSpec]]:
    """Return the objects a problem offers for the robot's own experiments, by kind."""
    return _scene_module(problem, "experiment_pool")(seed)  # type: ignore[no-any-return]


def experiment_scene(problem: str, objects: Mapping[str, ObjectSpec], seed: int = 0) -> SceneSpec:
    """Return an instance of ``problem`` set up with ``objects`` under the names given."""
    return _scene_module(problem, "experiment_scene")(objects, seed)  # type: ignore[no-any-return]


def makeable(problem: str) -> dict[str, dict[str, tuple[float, float, float]]]:
    """What ``problem`` can make for designed experiments: role -> attribute ->
    (least, greatest, tolerance) in metres. Empty when it makes nothing."""
    return {role: dict(attrs) for role, attrs in _scene_constant(problem, "MAKEABLE").items()}


def makeable_symbols(problem: str) -> dict[str, dict[str, tuple[str, ...]]]:
    """The symbolic attributes ``problem`` can make for designed experiments: role ->
    attribute -> its values (a tray's orientation). Empty when it makes none."""
    return {
        role: {a: tuple(v) for a, v in attrs.items()}
        for role, attrs in _scene_constant(problem, "MAKEABLE_SYMBOLS").items()
    }


def with_made(problem: str, scene: SceneSpec, made: ObjectSpec, seed: int = 0) -> SceneSpec:
    """``scene`` with a tool the robot made (``made``) placed where the problem's tools lie."""
    place = _scene_module(problem, "with_made", "place a tool it made")
    return place(scene, made, seed)  # type: ignore[no-any-return]


def loaded_scene(problem: str, scene: SceneSpec, carrier: str) -> SceneSpec:
    """Return ``scene`` with the problem's loads already on ``carrier`` (a tray)."""
    return _scene_module(problem, "loaded")(scene, carrier)  # type: ignore[no-any-return]


GRADES = ("solvable", "unsolvable", "ambiguous")


def truth_of(problem: str) -> ModuleType:
    """The module of ``problem``'s measured truth (``truth.py``). For grading only."""
    get_problem(problem)
    try:
        return importlib.import_module(PROBLEMS[problem] + ".truth")
    except ModuleNotFoundError:
        raise InputError(f"the {problem} problem has no ground truth to grade with yet") from None


def natural_instance(problem: str, seed: int) -> SceneSpec:
    """Held-out instance ``seed`` of ``problem``, drawn as its generator draws them,
    from a seed of its own (not one ``learn`` or ``solve --seed`` would take)."""
    truth_of(problem)  # only a problem that can be graded has held-out instances
    return make_scene(problem, 1_000_003 * (seed + 1))


def grade(problem: str, scene: SceneSpec) -> str:
    """What the measured truth says of an instance: one of :data:`GRADES`.

    ``ambiguous`` when its best tool lies inside the truth's uncertainty band.
    For grading only (``toolwise evaluate``): the truth is never on the learning path.
    """
    said = truth_of(problem).grade(scene)
    assert said in GRADES, said
    return str(said)


def evaluation_scene(problem: str, seed: int, solvable: bool) -> SceneSpec:
    """The first held-out instance from ``seed`` on that the truth grades solvable
    (or unsolvable) without doubt: for benchmarks that need one kind only.

    For grading only: the truth is never on the learning path.
    """
    from toolwise.problems.grading import drawn_instance

    truth = truth_of(problem)
    wanted = "solvable" if solvable else "unsolvable"
    return drawn_instance(
        lambda s: make_scene(problem, s), lambda scene: truth.grade(scene) == wanted, seed
    )


def _scene_constant(problem: str, name: str) -> dict[str, Any]:
    """A table ``problem``'s ``scene.py`` may declare (``MAKEABLE``), or an empty one."""
    get_problem(problem)
    module = importlib.import_module(PROBLEMS[problem] + ".scene")
    return dict(getattr(module, name, {}))


def _scene_module(problem: str, function: str, what: str = "set up experiments") -> Any:
    get_problem(problem)
    module = importlib.import_module(PROBLEMS[problem] + ".scene")
    if not hasattr(module, function):
        raise InputError(f"the {problem} problem cannot {what} yet")
    return getattr(module, function)
