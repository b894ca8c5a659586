"""Step a random policy in the stick-and-tube environment and save a video.

    python examples/random_policy.py [OUT.mp4] [STEPS]

It trains nothing: it shows what an agent of your own sees and does.
"""

import sys

import gymnasium as gym

import toolwise.envs  # noqa: F401  (registers toolwise/StickTube-v0 and the others)
from toolwise.world.render import VideoWriter

out = sys.argv[1] if len(sys.argv) > 1 else "random.mp4"
steps = int(sys.argv[2]) if len(sys.argv) > 2 else 60

env = gym.make("toolwise/StickTube-v0", render_mode="rgb_array")
obs, info = env.reset(seed=0)
env.action_space.seed(0)
print(f"instance {info['instance']}: {info['objects']}, goal {info['goal']}")
with VideoWriter(out, fps=4) as video:
    video.add(env.render())
    for _ in range(steps):
        obs, reward, terminated, truncated, info = env.step(env.action_space.sample())
        video.add(env.render())
        if terminated or truncated:
            break
print(f"robot at {obs['robot'].round(2)}, reward {reward}; video in {out}")
env.close()
