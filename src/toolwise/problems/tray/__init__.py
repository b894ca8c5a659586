"""The tray problem: carry five small objects to the other room in one trip.

Only a suitable tray, the right way up, carries them all at once. Its
a-priori actions, rival and ground truth come with the Observer issue; the
scenes are here.
"""

NAME = "tray"
DESCRIPTION = "five small objects to carry to the other room in one trip; trays lie around"
