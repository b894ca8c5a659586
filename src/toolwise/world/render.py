"""Render a simulated scene to pictures and videos, headless.

Two cameras: ``top``, looking straight down on the whole arena, and
``perspective``, looking over the scene at an angle. Frames are RGB arrays;
:func:`write_png` and :class:`VideoWriter` put them in files. When no OpenGL
platform can be had (no EGL, no OSMesa, no display), the first render raises
:class:`RenderingUnavailable` with a one-line reason, and nothing else in the
library is affected: simulation never needs rendering.
"""

from __future__ import annotations

import os
from collections.abc import Callable
from contextlib import ExitStack
from enum import Enum
from pathlib import Path
from types import TracebackType
from typing import Any

import numpy as np

from toolwise.core.errors import InputError, ToolwiseError
from toolwise.core.files import write_bytes
from toolwise.world._mujoco import GL_BACKEND, GL_ERROR, mujoco
from toolwise.world.mjcf import view_circle
from toolwise.world.sim import Simulator

_INSTALL_HINT = "install EGL or OSMesa (apt-get install libegl1 or libosmesa6)"


class RenderingUnavailable(ToolwiseError):
    """No OpenGL platform is available to render with."""


class Camera(Enum):
    """The views a scene can be rendered from."""

    TOP = "top"
    PERSPECTIVE = "perspective"


class FrameRenderer:
    """Render frames of one simulator from one camera."""

    def __init__(
        self,
        sim: Simulator,
        camera: Camera = Camera.PERSPECTIVE,
        width: int = 640,
        height: int = 480,
    ) -> None:
        self.sim = sim
        self.camera = camera
        if GL_BACKEND is None:
            raise RenderingUnavailable(f"cannot render: {GL_ERROR}; {_INSTALL_HINT}")
        try:
            self._renderer = mujoco.Renderer(sim.model, height, width)
        except Exception as exc:  # MuJoCo raises several types when GL is missing
            first = str(exc).splitlines()[0] if str(exc) else type(exc).__name__
            raise RenderingUnavailable(
                f"cannot render: no OpenGL context with MUJOCO_GL={GL_BACKEND} ({first}); "
                f"{_INSTALL_HINT}"
            ) from None
        cx, cy, radius = view_circle(sim.scene)
        self._free = mujoco.MjvCamera()
        self._free.lookat[:] = (cx, cy, 0.0)
        self._free.distance = 2.0 * radius
        self._free.elevation = -42.0
        self._free.azimuth = 215.0

    def frame(self) -> np.ndarray:
        """Return the current view as an (height, width, 3) uint8 array.

        Rendering must not change the run: ``mj_forward`` would overwrite the
        solver's warm start, so it is saved and put back.
        """
        warm = self.sim.data.qacc_warmstart.copy()
        mujoco.mj_forward(self.sim.model, self.sim.data)
        self.sim.data.qacc_warmstart[:] = warm
        if self.camera is Camera.TOP:
            self._renderer.update_scene(self.sim.data, camera="top")
        else:
            self._renderer.update_scene(self.sim.data, camera=self._free)
        image: np.ndarray = self._renderer.render().copy()
        return image

    def close(self) -> None:
        self._renderer.close()

    def __enter__(self) -> FrameRenderer:
        return self

    def __exit__(self, *exc: Any) -> None:
        self.close()


def write_png(frame: np.ndarray, path: str | Path) -> None:
    """Write one frame as a PNG file."""
    import imageio.v3 as iio

    write_bytes(path, iio.imwrite("<bytes>", frame, extension=".png"))


class VideoWriter:
    """Write frames to an MP4 file (H.264 through imageio-ffmpeg).

    The frames go to a hidden file beside ``path``, renamed to ``path`` when
    the video is closed whole; a run that fails part way leaves any earlier
    video at ``path`` as it was.
    """

    def __init__(self, path: str | Path, fps: float = 20.0) -> None:
        import imageio

        self.path = Path(path)
        if self.path.suffix.lower() != ".mp4":
            raise InputError(f"{path}: videos are written as .mp4")
        self._partial = self.path.with_name(f".{self.path.stem}.partial.mp4")
        self._writer = imageio.get_writer(
            str(self._partial), fps=fps, codec="libx264", quality=7, macro_block_size=8
        )

    def add(self, frame: np.ndarray) -> None:
        self._writer.append_data(frame)

    def close(self, *, keep: bool = True) -> None:
        """Finish the file; keep it at ``path`` or, when not ``keep``, throw it away."""
        self._writer.close()
        if keep and self._partial.exists():  # no frame at all leaves no file to keep
            os.replace(self._partial, self.path)
        else:
            self._partial.unlink(missing_ok=True)

    def __enter__(self) -> VideoWriter:
        return self

    def __exit__(
        self, kind: type[BaseException] | None, exc: BaseException | None, tb: TracebackType | None
    ) -> None:
        self.close(keep=kind is None or issubclass(kind, ToolwiseError))


def record_video(
    stack: ExitStack, sim: Simulator, path: str | Path, fps: float = 10.0
) -> Callable[[], None]:
    """Open a renderer and an MP4 on ``stack``; return a callback that adds a frame.

    Commands that record a run (``execute``, ``demonstrate``) hand the
    callback to the recording robot, which calls it as simulated time passes.
    """
    renderer = stack.enter_context(FrameRenderer(sim))
    video = stack.enter_context(VideoWriter(path, fps=fps))

    def add_frame() -> None:
        video.add(renderer.frame())

    return add_frame
