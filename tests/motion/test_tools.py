"""Contacts and tool primitives as plain geometry."""

import math

from hypothesis import given
from hypothesis import strategies as st

from toolwise.motion.primitives import Displacement
from toolwise.motion.tools import Contact, ToolPrimitive, contacts

coords = st.floats(-3, 3)
angles = st.floats(-math.pi, math.pi)


@given(coords, coords, angles, st.integers(0, 3), st.floats(-0.02, 0.02), angles)
def test_the_object_pose_of_a_contact_frame_inverts_it(x, y, yaw, face, offset, angle):
    contact = Contact(face, offset, angle)
    frame = contact.frame((x, y, yaw), 0.05, 0.03)
    back = contact.object_pose(frame, 0.05, 0.03)
    assert math.dist(back[:2], (x, y)) < 1e-9
    assert abs(math.remainder(back[2] - yaw, 2 * math.pi)) < 1e-9


def test_the_contact_frame_points_into_the_object_from_its_face():
    frame = Contact(2, 0.0, 0.0).frame((1.0, 0.0, 0.0), 0.05, 0.03)  # the -x face
    assert math.dist(frame[:2], (0.95, 0.0)) < 1e-12 and abs(frame[2]) < 1e-12
    frame = Contact(1, 0.0, 0.0).frame((0.0, 0.0, 0.0), 0.05, 0.03)  # the +y face
    assert math.dist(frame[:2], (0.0, 0.03)) < 1e-12
    assert abs(math.remainder(frame[2] + math.pi / 2, 2 * math.pi)) < 1e-12


def test_contacts_cover_every_face_offset_and_angle():
    found = contacts(0.05, 0.03)
    assert len(found) == 4 * 3 * 3
    assert {c.face for c in found} == {0, 1, 2, 3}


def test_applying_a_push_moves_the_object_along_the_contact_normal():
    push = ToolPrimitive(
        "T1",
        "forward",
        Contact(2, 0.0, 0.0),
        Displacement(0.1, 0.0, 0.0),
        Displacement(0.1, 0.0, 0.0),
        Displacement(0.0, 0.0, 0.0),
        3,
    )
    obj = (0.0, 0.0, math.pi / 2)  # its -x face looks down -y
    frame = push.contact.frame(obj, 0.05, 0.03)
    moved = push.apply(frame, obj)
    assert math.dist(moved[:2], (0.0, 0.1)) < 1e-12
