"""``toolwise render PROBLEM --out FILE``: a picture of a scene, or a short video.

A ``.png`` is the scene at rest; an ``.mp4`` is a short scripted drive (the
robot drives forward, turns and backs off), one frame per control step.
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

from toolwise.commands import flags

SCRIPT = ((0.25, 0.0, 2.0), (0.0, 0.8, 1.5), (0.2, -0.4, 2.0), (-0.2, 0.0, 1.0))


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument(
        "problem", help="a built-in problem (see `toolwise problems`) or a scene spec .toml file"
    )
    parser.add_argument("--seed", type=flags.seed, default=0, help="instance (default %(default)s)")
    parser.add_argument("--camera", choices=["top", "perspective"], default="perspective")
    parser.add_argument(
        "--out", required=True, type=flags.out_file(".png", ".mp4"), help="FILE.png or FILE.mp4"
    )
    parser.add_argument("--width", type=flags.count(16, 1280), default=640)
    parser.add_argument("--height", type=flags.count(16, 960), default=480)
    parser.add_argument("--json", action="store_true", help="print a JSON summary")


def run(args: argparse.Namespace) -> int:
    out = Path(args.out)
    from toolwise.problems import make_scene
    from toolwise.world.render import Camera, FrameRenderer, VideoWriter, write_png
    from toolwise.world.sim import Simulator

    scene = make_scene(args.problem, args.seed)
    sim = Simulator(scene)
    sim.advance(0.2)
    frames = 0
    with FrameRenderer(sim, Camera(args.camera), args.width, args.height) as renderer:
        if out.suffix.lower() == ".png":
            write_png(renderer.frame(), out)
            frames = 1
        else:
            dt = sim.config.control_dt
            with VideoWriter(out, fps=1.0 / dt) as video:
                for v, omega, duration in SCRIPT:
                    sim.drive(v, omega)
                    for _ in range(round(duration / dt)):
                        sim.advance(dt)
                        video.add(renderer.frame())
                        frames += 1
    if args.json:
        print(
            json.dumps(
                {
                    "out": str(out),
                    "frames": frames,
                    "sim_time_s": sim.time,
                    "camera": args.camera,
                    "problem": args.problem,
                    "seed": args.seed,
                }
            )
        )
    else:
        print(f"wrote {out} ({frames} frame{'s' if frames != 1 else ''})")
    return 0
