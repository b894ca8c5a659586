"""The Motion Generator box: motion primitives, 2-D collision and the RRT over them.

Everything here works on floor poses (x, y, heading) and 2-D shapes. It never
sees the simulator: the Executor hands it obstacles, a validity callback and
calibrated primitives (see OMPL's style in the project's STYLE guide).
"""
