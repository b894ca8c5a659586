"""Import MuJoCo with a headless OpenGL back end chosen first.

MuJoCo picks its OpenGL platform once, when it is imported, from
``MUJOCO_GL``. Unless the user set it, toolwise picks EGL when ``libEGL``
loads, else OSMesa when it is installed, and otherwise leaves rendering
unavailable; simulation works either way. Every module of ``world`` imports
MuJoCo from here, and nothing outside ``world`` imports MuJoCo at all.
"""

from __future__ import annotations

import ctypes
import ctypes.util
import os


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

import mujoco  # noqa: E402  (MUJOCO_GL must be set before this import)

__all__ = ["mujoco", "GL_BACKEND"]
