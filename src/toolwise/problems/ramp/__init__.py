"""The ramp problem (monkey and bananas): a reward on a platform out of reach.

The robot can get up only by pushing a suitable ramp against the platform
and driving up it. Its a-priori actions, rival and ground truth come with
the Observer issue; the scenes are here.
"""

NAME = "ramp"
DESCRIPTION = "a reward on a platform out of reach; ramps lie around"
