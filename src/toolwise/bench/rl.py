"""``toolwise bench rl``: PPO, the baseline a newcomer thinks of first, beside toolwise.

PPO (stable-baselines3, ``pip install 'toolwise[rl]'``) trains on
``toolwise/StickTube-v0`` for a fixed budget of steps, on instances drawn as
the generator draws them, with the environment's own reward: 1 when the
reward is held. toolwise learns from one demonstration by the rival and its
own experiments. Both are then tried on the same held-out natural
instances (:func:`toolwise.problems.natural_instance`): PPO's policy acting
greedily within the environment's time limit, toolwise as ``evaluate``
solves them. Each instance is graded by the measured truth, so a success
rate over the solvable ones is reported beside the rate over all.

The peer ratio is of experience: the simulated seconds PPO trained for,
against the simulated seconds of toolwise's experiments.
"""

from __future__ import annotations

import importlib.util
import tempfile
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

from toolwise.bench.backends import LOCAL, Where, run_jobs
from toolwise.bench.runs import learn_from_rival, share
from toolwise.core.errors import InputError

PROBLEM = "stick-tube"
STEPS = 100_000  # PPO's training budget, in environment steps
INSTANCES = 20  # held-out instances each is tried on
LEARN_SEED = 0  # the rival's demonstration toolwise learns from
PPO_SEED = 0
RL_MISSING = "bench rl needs stable-baselines3: pip install 'toolwise[rl]'"


def check_installed() -> None:
    """Refuse before any work where stable-baselines3 is not installed."""
    if importlib.util.find_spec("stable_baselines3") is None:
        raise InputError(RL_MISSING)


def run_benchmark(
    progress: Callable[[str], None] = lambda _: None,
    steps: int = STEPS,
    instances: int = INSTANCES,
    where: Where = LOCAL,
    knowledge: Path | None = None,
) -> dict[str, Any]:
    """Train PPO, learn with toolwise (unless ``knowledge`` is given), try both."""
    check_installed()
    seeds = list(range(instances))
    with tempfile.TemporaryDirectory() as folder:
        began = time.perf_counter()
        experiments: dict[str, Any] = {"experiments": None, "experiment_sim_time_s": None}
        if knowledge is None:
            progress(f"rl: toolwise learns {PROBLEM} from the rival (instance {LEARN_SEED})")
            knowledge, lesson = learn_from_rival(PROBLEM, LEARN_SEED, Path(folder))
            records = [r for part in lesson.parts if part.campaign for r in part.campaign.records]
            experiments = {
                "experiments": len(records),
                "experiment_sim_time_s": sum(
                    r.outcome.details.get("sim_time_s", 0.0) for r in records
                ),
            }
        learn_s = time.perf_counter() - began
        progress("rl: toolwise solves the held-out instances")
        from toolwise.commands.evaluate import episode

        solved = run_jobs(episode, [(str(knowledge), PROBLEM, s) for s in seeds], where)
    grades = [str(r["grade"]) for r in solved]
    progress(f"rl: PPO trains for {steps} steps")
    ppo = _train_and_try(steps, seeds, grades, progress)
    mine = {
        **experiments,
        "demonstrations": 1,
        "learn_wall_time_s": learn_s,
        **_rates([bool(r["success"]) for r in solved], grades),
        "correct_no_tool_rate": share(
            [r["answer"] == "no suitable tool" for r in solved if r["grade"] == "unsolvable"]
        ),
    }
    spent = mine["experiment_sim_time_s"]
    return {
        "benchmark": "rl",
        "problem": PROBLEM,
        "held_out_instances": instances,
        "grades": {g: grades.count(g) for g in ("solvable", "unsolvable", "ambiguous")},
        "ppo": ppo,
        "toolwise": mine,
        "experience_ratio": ppo["training_sim_time_s"] / spent if spent else None,
        "runs": [
            {"instance": s, "grade": g, "ppo": p, "toolwise": bool(r["success"])}
            for s, g, p, r in zip(seeds, grades, ppo.pop("outcomes"), solved, strict=True)
        ],
    }


def _train_and_try(
    steps: int, seeds: list[int], grades: list[str], progress: Callable[[str], None]
) -> dict[str, Any]:
    """PPO trained for ``steps`` on drawn instances, then tried on ``seeds``' instances
    (graded ``grades``)."""
    import gymnasium as gym
    import torch
    from stable_baselines3 import PPO
    from stable_baselines3.common.logger import Logger
    from stable_baselines3.common.monitor import Monitor

    import toolwise.envs as envs
    from toolwise.problems import natural_instance

    torch.set_num_threads(1)  # one core, and the same run every time
    ident = envs.env_id(PROBLEM)
    began = time.perf_counter()
    train = Monitor(gym.make(ident))
    train.reset(seed=PPO_SEED)
    rollout = min(2048, max(steps, 2))  # PPO's default, or the whole of a small budget
    model = PPO(
        "MultiInputPolicy",
        train,
        n_steps=rollout,
        batch_size=min(64, rollout),
        seed=PPO_SEED,
        device="cpu",
        verbose=0,
    )
    model.set_logger(Logger(None, []))  # SB3's default logger makes a folder in /tmp
    model.learn(total_timesteps=steps)
    train_s = time.perf_counter() - began
    returns = train.get_episode_rewards()
    outcomes = []
    test = gym.make(ident)
    for k, seed in enumerate(seeds):
        progress(f"rl: PPO tries held-out instance {k + 1}/{len(seeds)}")
        obs, _ = test.reset(options={"scene": natural_instance(PROBLEM, seed)})
        done = False
        reward = 0.0
        while not done:
            action, _ = model.predict(obs, deterministic=True)
            obs, got, terminated, truncated, _ = test.step(int(action))
            reward += float(got)
            done = terminated or truncated
        outcomes.append(reward > 0)
    trained = train.unwrapped
    assert isinstance(trained, envs.ToolEnv)
    return {
        "training_steps": int(model.num_timesteps),
        "training_sim_time_s": trained.simulated_s,
        "training_episodes": len(returns),
        "training_successes": sum(r > 0 for r in returns),
        "train_wall_time_s": train_s,
        **_rates(outcomes, grades),
        "outcomes": outcomes,
    }


def _rates(outcomes: list[bool], grades: list[str]) -> dict[str, float | None]:
    return {
        "success_rate": share(outcomes),
        "success_rate_solvable": share(
            [o for o, g in zip(outcomes, grades, strict=True) if g == "solvable"]
        ),
    }


def render_table(report: dict[str, Any]) -> str:
    ppo, mine = report["ppo"], report["toolwise"]
    grades = report["grades"]

    def rate(x: float | None) -> str:
        return "-" if x is None else f"{x:.2f}"

    lines = [
        f"{report['held_out_instances']} held-out {report['problem']} instances: "
        f"{grades['solvable']} solvable, {grades['unsolvable']} unsolvable, "
        f"{grades['ambiguous']} ambiguous",
        "learner    experience                                  success  on solvable",
        f"PPO        {ppo['training_steps']} steps, {ppo['training_sim_time_s']:.0f} s simulated, "
        f"{ppo['training_successes']}/{ppo['training_episodes']} episodes won"
        f"   {rate(ppo['success_rate'])}     {rate(ppo['success_rate_solvable'])}",
        f"toolwise   1 demonstration, {mine['experiments']} experiments, "
        f"{(mine['experiment_sim_time_s'] or 0):.0f} s simulated"
        f"   {rate(mine['success_rate'])}     {rate(mine['success_rate_solvable'])}",
    ]
    if report["experience_ratio"] is not None:
        lines.append(f"PPO had {report['experience_ratio']:.1f}x toolwise's simulated experience")
    return "\n".join(lines)
