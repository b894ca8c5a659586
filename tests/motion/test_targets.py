"""Where pushes should take the object: targets from rays through the goal region."""

import math

from toolwise.motion.geometry import Rect, Workspace
from toolwise.motion.holding import object_discs
from toolwise.motion.targets import goal_targets

BOUNDS = (-3.0, 3.0, -3.0, 3.0)
HALF = (0.03, 0.03)
# A tube along x at the origin, 0.6 m long, its passage 0.1 m wide; the box inside.
WALLS = [
    Rect("tube#0", 0.0, 0.055, 0.0, 0.3, 0.005),
    Rect("tube#1", 0.0, -0.055, 0.0, 0.3, 0.005),
]
TUBE = Workspace(WALLS, BOUNDS, object_discs(HALF))
BOX = (0.0, 0.0, 0.0)


def out_of_the_tube(pose):
    return abs(pose[0]) > 0.3 or abs(pose[1]) > 0.05


def test_a_box_in_a_tube_is_sent_out_of_either_end_and_not_through_the_walls():
    targets = goal_targets(out_of_the_tube, BOX, TUBE)
    assert sorted(round(math.cos(a)) for a in targets.directions) == [-1, 1]
    assert all(abs(p[1]) < 1e-9 and abs(p[0]) > 0.3 for p in targets.poses)
    assert targets.towards(BOX, (0.15, 0.0, 0.0))  # along the tube, either way
    assert targets.towards(BOX, (-0.15, 0.0, 0.0))
    assert not targets.towards(BOX, (0.0, 0.04, 0.0))  # into a wall
    # Out of a tube a box may lie any way round: no heading band.
    assert targets.bands == (None, None)
    assert targets.towards(BOX, (0.15, 0.0, 1.0))


def test_a_goal_that_depends_on_heading_keeps_pushes_from_turning_the_object_out_of_it():
    # A "platform" face at x = 1: the object must come within 5 cm of it, facing it.
    def facing_the_face(pose):
        return 0.9 <= pose[0] + 0.03 <= 1.0 and abs(pose[2]) < 0.2

    open_floor = Workspace([Rect("platform", 1.5, 0.0, 0.0, 0.5, 2.0)], BOUNDS, object_discs(HALF))
    targets = goal_targets(facing_the_face, BOX, open_floor)
    assert targets.poses and all(band is not None for band in targets.bands)
    assert targets.towards(BOX, (0.15, 0.0, 0.05))
    assert not targets.towards(BOX, (0.15, 0.0, 0.6))  # turned well out of the band
    assert not targets.towards(BOX, (-0.15, 0.0, 0.0))  # away from the face
    # Already turned out of the band, a push that turns it back counts.
    assert targets.towards((0.2, 0.0, 0.6), (0.35, 0.0, 0.4))


def test_with_no_way_to_the_goal_every_push_counts():
    boxed = Workspace(
        [
            *WALLS,
            Rect("end#0", 0.31, 0.0, 0.0, 0.005, 0.06),
            Rect("end#1", -0.31, 0.0, 0.0, 0.005, 0.06),
        ],
        BOUNDS,
        object_discs(HALF),
    )
    targets = goal_targets(out_of_the_tube, BOX, boxed)
    assert targets.poses == ()
    assert targets.towards(BOX, (0.0, 0.04, 0.0))
    assert targets.distance(BOX) == 0.0


def test_a_box_just_out_of_the_mouth_may_still_be_pushed_straight_out():
    # Half out of the +x mouth, with room to spare asked of it (8 cm back toward where
    # it started must be out too, as an attempt's aim asks): the nearest target lies
    # over the wall's end, at a slant no push goes, and straight out is 2 cm further.
    def out(pose):
        return abs(pose[0]) + 0.03 > 0.32 or abs(pose[1]) + 0.03 > 0.07

    def out_with_room(pose):
        norm = math.hypot(pose[0], pose[1])
        back = (pose[0] * (1 - 0.08 / norm), pose[1] * (1 - 0.08 / norm))
        return out(pose) and out(back)

    just_out = (0.31, 0.0, 0.0)
    targets = goal_targets(out_with_room, just_out, TUBE)
    directions = sorted(round(math.degrees(a)) % 360 for a in targets.directions)
    assert 0 in directions and len(directions) > 1  # straight out, beside the slanted ones
    assert targets.towards(just_out, (0.46, 0.0, 0.0))  # a push along the tube is progress
