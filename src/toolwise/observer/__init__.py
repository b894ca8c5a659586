"""The Observer box: explaining a rival's demonstration with the robot's own actions.

It works on traces of abstract states only, never on the simulator, so it
can be tested, and reused, with traces written by hand.
"""
