"""The STRIPS Planner box: planner back ends, plan monitoring and repair."""
