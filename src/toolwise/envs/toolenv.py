"""One Gymnasium environment over any registered problem's scenes.

An episode is one instance of the problem, simulated in MuJoCo as
everywhere else in toolwise. The agent acts on the robot's own body:

- ``action="discrete"``: one of the eight motion primitives (the robot's
  Figure 6 moves, each from rest to rest), then close, open, raise and lower
  the gripper (:data:`ACTIONS`);
- ``action="continuous"``: four numbers in [-1, 1], held for ``step_s``
  seconds: forward speed and turn rate as fractions of the primitives'
  largest (:data:`MAX_V` m/s, :data:`MAX_OMEGA` rad/s), the fingers closed
  where the third is above 0, and the lift's height from the bottom (-1) to
  the top (1) of its travel.

The reward is 1 on the step at which the problem's goal holds in the true
state (the episode then terminates) and 0 otherwise. A physics divergence
ends the episode as truncated, with the reason in ``info["error"]``.

``reset(seed=...)`` seeds the environment's generator, from which each
episode draws its instance's seed; ``options={"seed": n}`` asks for
instance ``n`` itself (the scene of ``toolwise solve PROBLEM --seed n``) and
``options={"scene": spec}`` for a :class:`SceneSpec` or a TOML file's path.
"""

from __future__ import annotations

from typing import Any, SupportsFloat

import gymnasium as gym
import numpy as np
from gymnasium import spaces

from toolwise.core.errors import InputError, SimulationError
from toolwise.core.logic import finite_number
from toolwise.core.primitive import PrimitiveState
from toolwise.envs.observation import check_fits, observation_space, observe
from toolwise.motion.primitives import ROBOT_PRIMITIVES, STOP_S
from toolwise.perception.abstract import abstract_state
from toolwise.problems import get_problem, make_scene
from toolwise.world.robot import LIFT_RANGE
from toolwise.world.scene import SceneSpec
from toolwise.world.sim import SimConfig, Simulator

LIFT_STEP = 0.05  # m: how far one raise or lower moves the lift
HAND_S = 0.5  # s: how long a gripper or lift command is given to take effect
ACTIONS: tuple[str, ...] = (
    *(p.name for p in ROBOT_PRIMITIVES),
    "close",
    "open",
    "raise",
    "lower",
)
MAX_V = max(abs(p.v) for p in ROBOT_PRIMITIVES)
MAX_OMEGA = max(abs(p.omega) for p in ROBOT_PRIMITIVES)


class ToolEnv(gym.Env[dict[str, Any], Any]):
    """The robot in one problem's scenes; see the module docstring."""

    metadata = {"render_modes": ["rgb_array"], "render_fps": 10}

    def __init__(
        self,
        problem: str = "stick-tube",
        *,
        action: str = "discrete",
        step_s: float = 0.2,
        max_objects: int = 12,
        gps_sigma: float = 0.0,
        render_mode: str | None = None,
        width: int = 480,
        height: int = 360,
    ) -> None:
        get_problem(problem)
        if action not in ("discrete", "continuous"):
            raise InputError(f"action must be 'discrete' or 'continuous', not {action!r}")
        if render_mode not in (None, "rgb_array"):
            raise InputError(f"render_mode must be None or 'rgb_array', not {render_mode!r}")
        sizes = (max_objects, width, height)
        if not all(isinstance(n, int) and not isinstance(n, bool) and n > 0 for n in sizes):
            raise InputError("max_objects, width and height must be positive whole numbers")
        if not (
            finite_number(step_s) and step_s > 0 and finite_number(gps_sigma) and gps_sigma >= 0
        ):
            raise InputError("step_s must be a positive number of seconds, gps_sigma not negative")
        self.problem = problem
        self.continuous = action == "continuous"
        self.step_s = float(step_s)
        self.max_objects = max_objects
        self.gps_sigma = float(gps_sigma)
        self.render_mode = render_mode
        self._size = (width, height)
        self._space = observation_space(max_objects)
        self.observation_space = self._space
        if self.continuous:
            self.action_space: spaces.Space[Any] = spaces.Box(-1.0, 1.0, (4,), np.float32)
        else:
            self.action_space = spaces.Discrete(len(ACTIONS))
        self.scene: SceneSpec | None = None
        self.instance: int | None = None
        self.sim: Simulator | None = None
        self._goal: tuple[str, ...] = ()
        self._lift = 0.0
        self._closed = False
        self._renderer: Any = None
        self.last_state: PrimitiveState | None = None  # what the last observation was read from
        self.simulated_s = 0.0  # simulated seconds of every step so far, for experience counts

    # -- Gymnasium ---------------------------------------------------------

    def reset(
        self, *, seed: int | None = None, options: dict[str, Any] | None = None
    ) -> tuple[dict[str, Any], dict[str, Any]]:
        super().reset(seed=seed)
        options = options or {}
        unknown = sorted(set(options) - {"seed", "scene"})
        if unknown:
            raise InputError(f"unknown reset option {unknown[0]!r} (known: scene, seed)")
        self.instance = None
        if "scene" in options:
            scene = options["scene"]
            if not isinstance(scene, SceneSpec):
                if not str(scene).endswith(".toml"):
                    raise InputError(
                        f"the scene option is a SceneSpec or a .toml file, not {scene!r}"
                    )
                scene = make_scene(str(scene))
        else:
            chosen = options.get("seed")
            if chosen is None:
                chosen = int(self.np_random.integers(0, 2**31 - 1))
            if isinstance(chosen, bool) or not isinstance(chosen, int | np.integer) or chosen < 0:
                raise InputError(f"the seed option is a whole number from 0, not {chosen!r}")
            self.instance = int(chosen)
            scene = make_scene(self.problem, self.instance)
        check_fits(scene, self.max_objects)
        self.close()
        self.scene = scene
        self._goal = tuple(get_problem(self.problem).goal(scene))
        # The instance's seed seeds the sensing noise, so an episode replays exactly.
        noise_seed = self.instance
        if noise_seed is None:
            noise_seed = int(self.np_random.integers(0, 2**31 - 1))
        self.sim = Simulator(scene, SimConfig(gps_sigma=self.gps_sigma, seed=noise_seed))
        self._lift = 0.0
        self._closed = False
        return self._observation(), self._info()

    def step(self, action: Any) -> tuple[dict[str, Any], SupportsFloat, bool, bool, dict[str, Any]]:
        sim = self._running()
        if not self.action_space.contains(action):
            raise InputError(f"action {action!r} is not in the action space {self.action_space}")
        info = self._info()
        before = sim.time
        try:
            if self.continuous:
                self._act_continuous(sim, np.asarray(action, dtype=float))
            else:
                self._act(sim, ACTIONS[int(action)])
        except SimulationError as exc:
            info["error"] = str(exc)
            return self._observation(), 0.0, False, True, info
        finally:
            self.simulated_s += sim.time - before
        done = self._goal_holds(sim)
        return self._observation(), float(done), done, False, info

    def render(self) -> np.ndarray | None:
        if self.render_mode is None:
            return None
        sim = self._running()
        if self._renderer is None:
            from toolwise.world.render import Camera, FrameRenderer

            width, height = self._size
            self._renderer = FrameRenderer(sim, Camera.PERSPECTIVE, width, height)
        frame: np.ndarray = self._renderer.frame()
        return frame

    def close(self) -> None:
        if self._renderer is not None:
            self._renderer.close()
            self._renderer = None

    # -- the robot's body --------------------------------------------------

    def _act(self, sim: Simulator, name: str) -> None:
        """Carry out one discrete action, from rest to rest."""
        if name in ("close", "open"):
            self._closed = name == "close"
            sim.set_gripper(self._closed)
            sim.advance(HAND_S)
            return
        if name in ("raise", "lower"):
            step = LIFT_STEP if name == "raise" else -LIFT_STEP
            self._lift = float(np.clip(self._lift + step, *LIFT_RANGE))
            sim.set_lift(self._lift)
            sim.advance(HAND_S)
            return
        primitive = ROBOT_PRIMITIVES[ACTIONS.index(name)]
        sim.run(primitive.v, primitive.omega, primitive.duration)
        sim.run(0.0, 0.0, STOP_S)

    def _act_continuous(self, sim: Simulator, action: np.ndarray) -> None:
        speed, turn, grip, height = (float(a) for a in action)
        closed = grip > 0
        low, high = LIFT_RANGE
        lift = low + (height + 1) / 2 * (high - low)
        if closed != self._closed:
            self._closed = closed
            sim.set_gripper(closed)
        self._lift = lift
        sim.set_lift(lift)
        sim.run(speed * MAX_V, turn * MAX_OMEGA, self.step_s)

    def _goal_holds(self, sim: Simulator) -> bool:
        assert self.scene is not None
        wanted = {goal.split("(", 1)[0] for goal in self._goal}
        now = abstract_state(self.scene, sim.true_state(), sorted(wanted), attributes=False)
        held = {str(atom) for atom in now.atoms}
        return all(goal in held for goal in self._goal)

    def _observation(self) -> dict[str, Any]:
        sim = self._running()
        assert self.scene is not None
        self.last_state = sim.observe()
        return observe(self.scene, self.last_state, self._space)

    def _info(self) -> dict[str, Any]:
        assert self.scene is not None
        return {
            "problem": self.problem,
            "instance": self.instance,
            "objects": [o.name for o in self.scene.objects],
            "goal": list(self._goal),
        }

    def _running(self) -> Simulator:
        if self.sim is None:
            raise gym.error.ResetNeeded("call reset() before step() or render()")
        return self.sim
