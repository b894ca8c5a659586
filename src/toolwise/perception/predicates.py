"""The registry of abstract predicates, each defined over primitive state.

A predicate is a function ``f(view, *args) -> bool`` registered with the kinds
of argument it takes. Argument kinds are object kinds (``"box"``,
``"stick"``, ...) or one of ``"robot"``, ``"gripper"`` and ``"room"``. The
thresholds a predicate uses are constants next to its definition, and
nowhere else. Add a predicate by decorating a function with :func:`predicate`.

Positions are body origins: for every object, the centre of its base on the
floor (or on whatever it rests on); for the robot, the floor under the middle
of its axle.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

from toolwise.core.primitive import BodyState, PrimitiveState
from toolwise.perception.geometry import Point, polygon_distance, rectangle, to_local
from toolwise.world.objects import TUBE_WALL, Kind, ObjectSpec
from toolwise.world.robot import footprint_half
from toolwise.world.scene import SceneSpec

ROBOT = "robot"
GRIPPER = "gripper"
ROOM = "room"
ANY_OBJECT = frozenset(k.value for k in Kind)
MOVABLE = frozenset(k.value for k in Kind if k.movable)


@dataclass(frozen=True, slots=True)
class View:
    """What a predicate sees: the scene's specs and one primitive state."""

    scene: SceneSpec
    state: PrimitiveState

    def body(self, name: str) -> BodyState:
        return self.state.body(name)

    def spec(self, name: str) -> ObjectSpec:
        return self.scene.object(name)

    def footprint(self, name: str) -> list[Point]:
        """Return the floor footprint of an object or the robot at its current pose."""
        body = self.body(name)
        if name == self.scene.robot.name:
            cx, half_l, half_w = footprint_half()
            local = rectangle(cx, 0.0, 0.0, half_l, half_w)
            return [_to_world(body, p) for p in local]
        spec = self.spec(name)
        half_w = spec.width / 2 + (TUBE_WALL if spec.kind is Kind.TUBE else 0.0)
        return rectangle(body.x, body.y, body.yaw, spec.length / 2, half_w)


@dataclass(frozen=True, slots=True)
class PredicateDef:
    """A registered predicate: its name, argument kinds and definition."""

    name: str
    arg_kinds: tuple[frozenset[str], ...]
    holds: Callable[..., bool]

    @property
    def arity(self) -> int:
        return len(self.arg_kinds)


PREDICATES: dict[str, PredicateDef] = {}


def predicate(
    name: str, *arg_kinds: frozenset[str] | set[str]
) -> Callable[[Callable[..., bool]], Callable[..., bool]]:
    """Register the decorated function as the definition of predicate ``name``."""

    def register(fn: Callable[..., bool]) -> Callable[..., bool]:
        if name in PREDICATES:
            raise ValueError(f"predicate {name} is registered twice")
        PREDICATES[name] = PredicateDef(name, tuple(frozenset(k) for k in arg_kinds), fn)
        return fn

    return register


def _to_world(body: BodyState, p: Point) -> Point:
    c, s = math.cos(body.yaw), math.sin(body.yaw)
    return (body.x + c * p[0] - s * p[1], body.y + s * p[0] + c * p[1])


# -- the gripper -------------------------------------------------------------


@predicate("holding", {ROBOT}, MOVABLE)
def holding(view: View, robot: str, obj: str) -> bool:
    """The robot's gripper has a firm hold of ``obj``."""
    return view.state.gripper.held == obj


@predicate("empty", {GRIPPER})
def empty(view: View, gripper: str) -> bool:
    """The gripper holds nothing."""
    return view.state.gripper.held is None


# -- containment and support -------------------------------------------------

IN_TUBE_HEIGHT_MARGIN = 0.01  # m below the floor an object may read, through noise
IN_TUBE_TOLERANCE = 0.02  # m a footprint may read outside the passage: twice 1 cm of noise


@predicate("in", {Kind.BOX.value, Kind.STICK.value, Kind.HOOK.value}, {Kind.TUBE.value})
def inside(view: View, obj: str, tube: str) -> bool:
    """All of ``obj``'s footprint lies in the tube's passage, below its roof.

    The whole footprint, not just the centre: a stick poked into a tube is
    not in it, and one longer than the tube never can be.
    """
    spec = view.spec(tube)
    body = view.body(obj)
    frame = view.body(tube)
    if not -IN_TUBE_HEIGHT_MARGIN <= body.z - frame.z < spec.height:
        return False
    for x, y in view.footprint(obj):
        lx, ly = to_local(frame, x, y)
        if (
            abs(lx) > spec.length / 2 + IN_TUBE_TOLERANCE
            or abs(ly) > spec.width / 2 + IN_TUBE_TOLERANCE
        ):
            return False
    return True


ON_HEIGHT_TOLERANCE = 0.03  # m between an object's base and the surface under it


@predicate(
    "on",
    {Kind.BOX.value, Kind.STICK.value, Kind.TRAY.value, ROBOT},
    {Kind.TRAY.value, Kind.PLATFORM.value, Kind.BOX.value},
)
def on(view: View, obj: str, base: str) -> bool:
    """``obj`` rests on ``base``: above its footprint, at the height of its surface.

    An object in the gripper rests on nothing, however low it is held.
    """
    if obj == base or view.state.gripper.held == obj:
        return False
    spec = view.spec(base)
    under = view.body(base)
    body = view.body(obj)
    lx, ly = to_local(under, body.x, body.y)
    if abs(lx) > spec.length / 2 or abs(ly) > spec.width / 2:
        return False
    return abs(body.z - (under.z + spec.support)) < ON_HEIGHT_TOLERANCE


@predicate("at", ANY_OBJECT | {ROBOT}, {ROOM})
def at(view: View, obj: str, room: str) -> bool:
    """``obj`` stands in ``room``."""
    body = view.body(obj)
    return view.scene.room(room).contains(body.x, body.y)


# -- proximity ---------------------------------------------------------------

NEXT_TO_DISTANCE = 0.1  # m between footprints


@predicate("next_to", MOVABLE | {ROBOT}, ANY_OBJECT | {ROBOT})
def next_to(view: View, a: str, b: str) -> bool:
    """The floor footprints of ``a`` and ``b`` are within a hand's width."""
    if a == b:
        return False
    return polygon_distance(view.footprint(a), view.footprint(b)) < NEXT_TO_DISTANCE


@predicate("touching", MOVABLE | {ROBOT}, ANY_OBJECT | {ROBOT})
def touching(view: View, a: str, b: str) -> bool:
    """The physics reports a contact between ``a`` and ``b``."""
    return a != b and view.state.touching(a, b)


AGAINST_GAP = 0.03  # m at most between the ramp and the platform
AGAINST_PROBE = 0.06  # m past the ramp's tall end that must lie over the platform


@predicate("against", {Kind.RAMP.value}, {Kind.PLATFORM.value})
def against(view: View, ramp: str, platform: str) -> bool:
    """The ramp stands at the platform with its tall end facing it, ready to climb.

    Facing it: the floor just past the middle of the tall end lies under the
    platform, so that driving up the ramp's axis leads onto it (wherever
    along a long platform the ramp stands).
    """
    if polygon_distance(view.footprint(ramp), view.footprint(platform)) > AGAINST_GAP:
        return False
    body = view.body(ramp)
    probe = _to_world(body, (view.spec(ramp).length / 2 + AGAINST_PROBE, 0.0))
    lx, ly = to_local(view.body(platform), *probe)
    spec = view.spec(platform)
    return abs(lx) <= spec.length / 2 and abs(ly) <= spec.width / 2


# -- how a tool lies against what it is to work on ---------------------------

OFF_AXIS_M = 0.02  # m off a tube's axis that an object in it lies to one side


@predicate("toward", {Kind.STICK.value, Kind.HOOK.value}, {Kind.TUBE.value})
def toward(view: View, tool: str, tube: str) -> bool:
    """A part that stands out beside the tool's handle (a hook's tip) is on the side
    of the tube where something in it lies, as seen going in.

    A tube walled up at one end is gone into at the other; seen from there,
    looking in, its +y side is on the left. The tool is held by the end away
    from the part and pointed in, so the part is on the holder's left when it
    stands out to +y of a part at the tool's +x end. A straight tool has no
    such part; an open tube no one way in.
    """
    spec, container = view.spec(tool), view.spec(tube)
    if not container.closed:
        return False
    half_w = spec.width / 2
    sides = {
        math.copysign(1.0, part.y) * (1.0 if part.x >= 0 else -1.0)
        for part in spec.parts()[1:]
        if abs(part.y) - part.half[1] >= half_w - 1e-9
    }
    if not sides:
        return False
    frame = view.body(tube)
    for other in view.scene.objects:
        if other.name in (tool, tube) or not other.kind.movable or other.on is not None:
            continue
        body = view.body(other.name)
        ly = to_local(frame, body.x, body.y)[1]
        off = abs(ly) > OFF_AXIS_M and math.copysign(1.0, ly) in sides
        if off and inside(view, other.name, tube):
            return True
    return False
