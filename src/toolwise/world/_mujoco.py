"""Import MuJoCo with a headless OpenGL back end chosen first.

MuJoCo picks its OpenGL platform once, when it is imported, from
``MUJOCO_GL``. Unless the user set it, toolwise picks EGL when ``libEGL``
loads, else OSMesa when it is installed. If importing MuJoCo with the chosen
platform fails (``MUJOCO_GL=osmesa`` without OSMesa makes ``import mujoco``
itself raise), the reason is kept in :data:`GL_ERROR` and MuJoCo is imported
with OpenGL disabled: simulation never depends on rendering, and rendering
then fails with that reason. Every module of ``world`` imports MuJoCo from
here, and nothing outside ``world`` imports MuJoCo at all.
"""

from __future__ import annotations

import ctypes
import ctypes.util
import os
import sys


def _choose_gl() -> str | None:
    chosen = os.environ.get("MUJOCO_GL")
    if chosen:
        return chosen
    for backend, library in (("egl", "libEGL.so.1"), ("osmesa", "libOSMesa.so")):
        try:
            ctypes.CDLL(library)
        except OSError:
            found = ctypes.util.find_library(library.removeprefix("lib").split(".so")[0])
            if found is None:
                continue
        os.environ["MUJOCO_GL"] = backend
        os.environ.setdefault("PYOPENGL_PLATFORM", backend)
        return backend
    return None


GL_BACKEND = _choose_gl()
GL_ERROR: str | None = None if GL_BACKEND else "no EGL or OSMesa library was found"

try:
    import mujoco  # MUJOCO_GL must be set before this import
except (RuntimeError, AttributeError, OSError) as exc:
    GL_ERROR = f"MUJOCO_GL={GL_BACKEND} does not work here ({type(exc).__name__}: {exc})"
    GL_BACKEND = None
    for name in [m for m in sys.modules if m.split(".")[0] in ("mujoco", "OpenGL")]:
        del sys.modules[name]
    os.environ["MUJOCO_GL"] = "disable"
    import mujoco

__all__ = ["mujoco", "GL_BACKEND", "GL_ERROR"]
