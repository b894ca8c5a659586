"""The abstract state as the observation: the ground atoms true now.

A planning agent, or a learner of symbolic models, sees what toolwise's own
robot perceives: every registered predicate over the scene's objects, with
the symbolic attributes (``colour(stick1,red)``), as sorted strings such as
``holding(robot,stick2)``. It reads the same simulator step as the wrapped
environment's own observation, so the two never disagree.
"""

from __future__ import annotations

import string
from typing import Any

import gymnasium as gym
from gymnasium import spaces

from toolwise.envs.toolenv import ToolEnv
from toolwise.perception.abstract import abstract_state

ATOM_CHARS = string.ascii_letters + string.digits + "(),_-."
MAX_ATOM = 128  # characters in one atom


class AtomsObservation(gym.ObservationWrapper[tuple[str, ...], Any, dict[str, Any]]):
    """Wrap a :class:`ToolEnv` so that it observes a tuple of atoms."""

    def __init__(self, env: gym.Env[dict[str, Any], Any]) -> None:
        super().__init__(env)
        if not isinstance(env.unwrapped, ToolEnv):
            raise TypeError(f"AtomsObservation wraps a toolwise environment, not {env.unwrapped!r}")
        self.observation_space = spaces.Sequence(
            spaces.Text(MAX_ATOM, min_length=1, charset=ATOM_CHARS)
        )

    def observation(self, observation: dict[str, Any]) -> tuple[str, ...]:
        inner = self.env.unwrapped
        assert isinstance(inner, ToolEnv)
        assert inner.scene is not None and inner.last_state is not None
        state = abstract_state(inner.scene, inner.last_state)
        return tuple(sorted(str(atom) for atom in state.atoms))
