"""``toolwise problems``: the built-in problems, and what their scenes contain."""

from __future__ import annotations

import argparse
import json

from toolwise.commands import flags
from toolwise.problems import PROBLEMS, get_problem, make_scene


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument(
        "--seed", type=flags.seed, default=0, help="instance to describe (default 0)"
    )
    parser.add_argument(
        "--json", action="store_true", help="print each scene's objects and attributes as JSON"
    )


def run(args: argparse.Namespace) -> int:
    if not args.json:
        for name in PROBLEMS:
            print(f"{name:<12} {get_problem(name).DESCRIPTION}")
        return 0
    out = []
    for name in PROBLEMS:
        scene = make_scene(name, args.seed)
        out.append(
            {
                "problem": name,
                "description": get_problem(name).DESCRIPTION,
                "seed": args.seed,
                "robot": {"x_m": scene.robot.x, "y_m": scene.robot.y, "yaw_rad": scene.robot.yaw},
                "rooms": [r.name for r in scene.rooms],
                "objects": [
                    {
                        "name": o.name,
                        "kind": o.kind.value,
                        "x_m": o.x,
                        "y_m": o.y,
                        "z_m": o.z,
                        "yaw_rad": o.yaw,
                        "movable": o.movable,
                        "attributes": {
                            **{
                                f"{k}_m"
                                if k in ("length", "width", "height", "rim")
                                else _unit(k): v
                                for k, v in o.attributes().items()
                            },
                            **o.symbols(),
                        },
                    }
                    for o in scene.objects
                ],
            }
        )
    print(json.dumps({"problems": out}, indent=2))
    return 0


def _unit(key: str) -> str:
    return {"mass": "mass_kg", "slope": "slope_rad", "area": "area_m2"}.get(key, key)
