"""The world box: MuJoCo simulation of the robot, the object library and scenes.

Only this package imports MuJoCo (through :mod:`toolwise.world._mujoco`).
Specs (:mod:`.objects`, :mod:`.scene`, :mod:`.spec`) do not import it, so
perception and tests can use them without a simulator.
"""
