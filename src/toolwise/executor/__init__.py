"""The Executor box: hand-coded behaviours, and running plans in the world.

Behaviours reach the robot only through :class:`~toolwise.world.interface.
RobotInterface`; they plan their motion with :mod:`toolwise.motion`, whose
obstacles and primitives this package supplies.
"""
