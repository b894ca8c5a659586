"""The Generaliser: ILP over the robot's experiments, and the learned STRIPS action."""
