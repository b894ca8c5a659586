"""A held tool's working points and the contacts tried at them, read from its shape."""

import math
from dataclasses import replace

import pytest

from toolwise.manipulation.experiments import GAP, JITTER_M, experiment_contacts
from toolwise.manipulation.working import (
    bumps,
    clear_beside,
    held_tool,
    inside_contacts,
    working_points,
)
from toolwise.motion.primitives import Displacement
from toolwise.motion.tools import Contact, contacts
from toolwise.world.objects import HOOK_TIP, Kind, ObjectSpec

STICK = ObjectSpec("stick1", Kind.STICK, 0, 0, length=0.6, width=0.03, height=0.03)
HOOK = ObjectSpec("hook1", Kind.HOOK, 0, 0, length=0.6, width=0.03, height=0.03, tip=0.08)
REWARD = ObjectSpec("reward", Kind.BOX, 0, 0, length=0.06, width=0.06, height=0.06)


def test_a_stick_works_with_its_tip_alone():
    assert working_points(STICK) == () and bumps(STICK) == ()
    assert experiment_contacts(STICK, REWARD) == contacts(0.03, 0.03)


def test_a_hooks_inside_face_is_a_working_point_that_pushes_back_toward_the_holder():
    (inside,) = working_points(HOOK)
    assert inside.dx == pytest.approx(-HOOK_TIP)  # the tip's face toward the holder
    assert inside.dy == pytest.approx(0.015 + 0.04)  # half way out along the tip, on its left
    assert inside.dtheta == pytest.approx(math.pi)
    right = replace(HOOK, tip=-0.08)
    assert working_points(right)[0].dy == pytest.approx(-inside.dy)
    # Held by its other end, the tip is at the near end: its inside faces away.
    (near,) = working_points(HOOK, far_is_plus_x=False)
    assert near.dx == pytest.approx(-0.6) and near.dy == pytest.approx(-inside.dy)


def test_the_discs_over_a_hooks_tip_reach_its_end_and_stay_on_its_side():
    discs = bumps(HOOK)
    assert all(y > 0.015 for _, y, _ in discs)
    assert max(y + r for _, y, r in discs) == pytest.approx(0.015 + 0.08, abs=0.006)
    held = held_tool(HOOK, Displacement(0.79, 0.0, 0.0))
    assert held.reach(1) == pytest.approx(0.04) and held.reach(0) == 0.0
    assert held.point(1).dx == pytest.approx(0.79 - HOOK_TIP)


def test_inside_contacts_leave_the_object_beside_the_handle_not_through_it():
    half = (0.03, 0.03)
    tried = inside_contacts(HOOK, 1, half, GAP, JITTER_M)
    assert tried and all(c.point == 1 for c in tried)
    assert all(clear_beside(HOOK, c, half, GAP, JITTER_M) for c in tried)
    # The object's centre on the handle's axis would put it through the handle.
    on_axis = Contact(0, working_points(HOOK)[0].dy, 0.0, 1)
    assert not clear_beside(HOOK, on_axis, half, GAP, JITTER_M)


def test_a_contact_says_which_point_it_is_at_and_older_files_mean_the_tip():
    contact = Contact(0, 0.01, 0.0, 1)
    assert Contact.from_json(contact.to_json()) == contact
    assert Contact.from_json({"face": 2, "offset_m": 0.0, "angle_rad": 0.0}).point == 0
