"""Plots of finished results: the learning curve and the tool primitives.

Each function takes plain figures (lists and primitives), draws with
matplotlib's file-only back end, and writes a PNG. Nothing here runs or
learns anything.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

from toolwise.motion.tools import ToolPrimitive


def _pyplot() -> Any:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def learning_curve(curves: Mapping[str, Sequence[float]], path: str | Path, title: str) -> Path:
    """Held-out accuracy after each experiment, one line per strategy."""
    plt = _pyplot()
    fig, ax = plt.subplots(figsize=(6, 3.6), dpi=110)
    for label, values in curves.items():
        xs = list(range(1, len(values) + 1))
        ax.plot(xs, values, marker="o", label=label)
    ax.set_xlabel("experiments")
    ax.set_ylabel("held-out accuracy")
    ax.set_ylim(0.0, 1.02)
    ax.grid(alpha=0.3)
    ax.set_title(title, fontsize=10)
    ax.legend(loc="lower right", fontsize=8)
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)
    return Path(path)


def primitive_vectors(primitives: Sequence[ToolPrimitive], path: str | Path, title: str) -> Path:
    """Each tool primitive as an arrow: how far and which way it moves the object.

    The arrows are in the contact frame (x into the face), drawn from the
    contact's point on a unit box, with the spread as a circle at the tip.
    """
    plt = _pyplot()
    fig, ax = plt.subplots(figsize=(5.2, 4.4), dpi=110)
    ax.add_patch(plt.Rectangle((-0.03, -0.03), 0.06, 0.06, fill=False, lw=1.5, color="grey"))
    for k, p in enumerate(primitives):
        face_angle = p.contact.face * math.pi / 2
        # The contact frame's x axis points into the object, from the face.
        ux, uy = -math.cos(face_angle), -math.sin(face_angle)
        sx, sy = -ux * 0.03 + uy * p.contact.offset, -uy * 0.03 - ux * p.contact.offset
        dx = ux * p.object.dx - uy * p.object.dy
        dy = uy * p.object.dx + ux * p.object.dy
        colour = f"C{k % 10}"
        ax.annotate(
            "",
            xy=(sx + dx, sy + dy),
            xytext=(sx, sy),
            arrowprops={"arrowstyle": "->", "color": colour, "lw": 1.6},
        )
        radius = math.hypot(p.spread.dx, p.spread.dy)
        ax.add_patch(plt.Circle((sx + dx, sy + dy), radius, color=colour, alpha=0.2))
        ax.plot([], [], color=colour, label=f"{p.name} ({p.moves_object_m * 100:.1f} cm)")
    ax.set_aspect("equal")
    ax.autoscale()
    ax.margins(0.15)
    ax.set_xlabel("m")
    ax.set_ylabel("m")
    ax.set_title(title, fontsize=10)
    ax.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.0, 1.0))
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)
    return Path(path)


def video_frames(video: str | Path, out_dir: str | Path, stem: str, count: int = 3) -> list[Path]:
    """Still frames spread through a video (start, middle, end), as PNGs."""
    import imageio.v3 as iio

    frames = list(iio.imiter(Path(video)))
    if not frames:
        return []
    picks = sorted({round(i * (len(frames) - 1) / max(count - 1, 1)) for i in range(count)})
    out = []
    for i, k in enumerate(picks):
        path = Path(out_dir) / f"{stem}_{i + 1}.png"
        iio.imwrite(path, frames[k])
        out.append(path)
    return out
