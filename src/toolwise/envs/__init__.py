"""Gymnasium environments over the problems' scenes.

Importing this package registers, for every problem in
:data:`toolwise.problems.PROBLEMS`, ``toolwise/<Name>-v0`` (discrete actions)
and ``toolwise/<Name>Continuous-v0`` (``(v, omega, grip, lift)``), where
``<Name>`` is the problem's name in CamelCase (``stick-tube`` is
``StickTube``)::

    import gymnasium
    import toolwise.envs

    env = gymnasium.make("toolwise/StickTube-v0", render_mode="rgb_array")
    obs, info = env.reset(seed=0)

:class:`ToolEnv` says what the agent sees and does; :class:`AtomsObservation`
gives the abstract state as atoms instead.
"""

from __future__ import annotations

import gymnasium as gym

from toolwise.envs.atoms import AtomsObservation
from toolwise.envs.toolenv import ACTIONS, ToolEnv
from toolwise.problems import PROBLEMS

MAX_STEPS = {"discrete": 200, "continuous": 600}  # the time limit, in steps


def env_id(problem: str, action: str = "discrete") -> str:
    """The registered id of ``problem``'s environment (``toolwise/StickTube-v0``)."""
    name = "".join(part.capitalize() for part in problem.replace("_", "-").split("-"))
    return f"toolwise/{name}{'Continuous' if action == 'continuous' else ''}-v0"


def register_all() -> list[str]:
    """Register every problem's environments (again, harmlessly); return their ids."""
    ids = []
    for problem in PROBLEMS:
        for action, steps in MAX_STEPS.items():
            ident = env_id(problem, action)
            if ident not in gym.registry:
                gym.register(
                    id=ident,
                    entry_point="toolwise.envs.toolenv:ToolEnv",
                    max_episode_steps=steps,
                    kwargs={"problem": problem, "action": action},
                )
            ids.append(ident)
    return ids


ENV_IDS = register_all()

__all__ = ["ACTIONS", "ENV_IDS", "AtomsObservation", "ToolEnv", "env_id", "register_all"]
