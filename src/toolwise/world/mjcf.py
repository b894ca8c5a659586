"""Build the MJCF model of a scene: floor, lights, cameras, objects and robot.

Movable objects get a free joint; tubes, platforms and walls are fixed to the
world. Every movable object also gets a weld equality to the robot's lift,
inactive at first: the simulator engages it when the fingers close on that
object, so a held tool cannot slip, and releases it when they open.
"""

from __future__ import annotations

import math

from toolwise.world.objects import RAMP_LUGS, Kind, ObjectSpec, Part
from toolwise.world.robot import OBJECT_CONTACT, RobotSpec, robot_actuators, robot_body
from toolwise.world.scene import SceneSpec

# implicitfast stays stable at this step (tests/world); 0.004 halves the speed.
# Bodies at rest sleep until something touches them: sticks lying around cost
# nothing, which doubles the speed of the stick-tube scene (toolwise bench sim).
TIMESTEP = 0.008  # s
FLOOR_FRICTION = "1.0 0.01 0.001"
BOX_FRICTION = 0.6
TRAY_FRICTION = 0.12
TOP_FOVY = 50.0  # degrees
TUBE_ALPHA = 0.3  # tubes are drawn see-through, so what is inside shows


def view_circle(scene: SceneSpec) -> tuple[float, float, float]:
    """Return the centre (x, y) and radius of a circle around the robot and objects."""
    points = [(scene.robot.x, scene.robot.y)]
    for obj in scene.objects:
        reach = max(obj.length, obj.width) / 2
        points += [(obj.x - reach, obj.y - reach), (obj.x + reach, obj.y + reach)]
    xs, ys = [p[0] for p in points], [p[1] for p in points]
    cx, cy = (min(xs) + max(xs)) / 2, (min(ys) + max(ys)) / 2
    radius = max(math.hypot(x - cx, y - cy) for x, y in points) + 0.4
    return cx, cy, radius


def grasp_weld(robot: RobotSpec, obj: str) -> str:
    """Return the name of the weld that holds ``obj`` in ``robot``'s gripper."""
    return f"grasp_{robot.name}_{obj}"


def scene_xml(scene: SceneSpec, watcher: bool = False) -> str:
    """Return the complete MJCF document of ``scene``.

    With ``watcher``, a second, identical robot stands at the scene's watch
    place (``scene.watch``): the learner, parked while the rival demonstrates.
    """
    watching = watcher and scene.watch is not None
    learner_actuators = robot_actuators(scene.watch) if watching and scene.watch else ""
    meshes = "".join(_mesh(o) for o in scene.objects if o.kind is Kind.RAMP)
    bodies = "".join(_body(o) for o in scene.objects)
    welds = "".join(
        f'<weld name="{grasp_weld(scene.robot, o.name)}" body1="{scene.robot.name}_lift" '
        f'body2="{o.name}" active="false" solref="0.008 1" solimp="0.99 0.999 0.001"/>'
        for o in scene.objects
        if o.movable
    )
    # A robot's two fingers never touch each other (robot.FINGER_STOP keeps
    # them apart); excluded, a hard close cannot make them cross and lock.
    robots = [scene.robot.name] + ([scene.watch.name] if watching and scene.watch else [])
    finger_pairs = "".join(
        f'\n    <exclude body1="{n}_finger_l" body2="{n}_finger_r"/>' for n in robots
    )
    a = scene.arena
    cx, cy, radius = view_circle(scene)
    top_height = 1.15 * radius / math.tan(math.radians(TOP_FOVY / 2))
    return f"""<mujoco model="{scene.name}">
  <compiler angle="radian"/>
  <option timestep="{TIMESTEP}" integrator="implicitfast" cone="elliptic">
    <flag sleep="enable"/>
  </option>
  <default>
    <geom {OBJECT_CONTACT}/>
  </default>
  <visual>
    <global offwidth="1280" offheight="960"/>
    <quality shadowsize="0"/>
    <headlight ambient="0.3 0.3 0.3" diffuse="0.45 0.45 0.45" specular="0.05 0.05 0.05"/>
  </visual>
  <asset>
    <texture name="grid" type="2d" builtin="checker" width="512" height="512"
             rgb1="0.82 0.82 0.78" rgb2="0.74 0.74 0.7"/>
    <material name="grid" texture="grid" texrepeat="{a} {a}"/>
    <texture name="sky" type="skybox" builtin="gradient" rgb1="0.55 0.68 0.85" rgb2="0.95 0.95 0.97"
             width="256" height="256"/>
    {meshes}
  </asset>
  <worldbody>
    <light pos="{cx} {cy} {top_height}" dir="0 0 -1" castshadow="false" diffuse="0.5 0.5 0.5"/>
    <geom name="floor" type="plane" size="{a} {a} 0.1" material="grid" friction="{FLOOR_FRICTION}"/>
    <camera name="top" pos="{cx} {cy} {top_height}" xyaxes="1 0 0 0 1 0" fovy="{TOP_FOVY}"/>
    {bodies}
    {robot_body(scene.robot)}
    {robot_body(scene.watch) if watching and scene.watch else ""}
  </worldbody>
  <actuator>{robot_actuators(scene.robot)}{learner_actuators}
  </actuator>
  <equality>{welds}</equality>
  <contact>{finger_pairs}
  </contact>
</mujoco>
"""


def _mesh(ramp: ObjectSpec) -> str:
    half_w = ramp.width / 2
    toe, tall, h = -ramp.length / 2, ramp.length / 2, ramp.height
    # The toe is at local x = -length/2, the tall end at +length/2.
    verts = (
        f"{toe} {-half_w} 0 {toe} {half_w} 0 {tall} {-half_w} 0 {tall} {half_w} 0 "
        f"{tall} {-half_w} {h} {tall} {half_w} {h}"
    )
    return f'<mesh name="{ramp.name}_wedge" vertex="{verts}"/>'


def _body(obj: ObjectSpec) -> str:
    colour = obj.rgba if obj.kind is not Kind.TUBE else (*obj.rgba[:3], TUBE_ALPHA)
    rgba = " ".join(f"{c:g}" for c in colour)
    pose = f'pos="{obj.x} {obj.y} {obj.z}" euler="0 0 {obj.yaw}"'
    joint = f'<freejoint name="{obj.name}_free"/>' if obj.movable else ""
    if obj.kind is Kind.RAMP:
        geoms = (
            f'<geom name="{obj.name}" type="mesh" mesh="{obj.name}_wedge" mass="{obj.mass}" '
            f'friction="1.2 0.01 0.001" rgba="{rgba}"/>'
        ) + _lugs(obj, rgba)
    else:
        parts = obj.parts()
        volume = sum(_volume(p) for p in parts)
        geoms = "".join(
            _part_geom(obj, i, part, rgba, obj.mass * _volume(part) / volume)
            for i, part in enumerate(parts)
        )
    return f'\n    <body name="{obj.name}" {pose}>{joint}{geoms}</body>'


def _lugs(ramp: ObjectSpec, rgba: str) -> str:
    """The two push lugs at the ramp's toe (``RAMP_LUGS``); light, so the mass is the wedge's."""
    length, inner, outer, height = RAMP_LUGS
    half_w = min(outer, ramp.width / 2 - 0.01)
    if half_w <= inner:
        return ""
    x = -ramp.length / 2 + length / 2
    y = (inner + half_w) / 2
    size = f"{length / 2:g} {(half_w - inner) / 2:g} {height / 2:g}"
    return "".join(
        f'<geom name="{ramp.name}_lug{i}" type="box" size="{size}" '
        f'pos="{x:g} {side * y:g} {height / 2:g}" mass="0.05" rgba="{rgba}"/>'
        for i, side in enumerate((1, -1))
    )


def _volume(part: Part) -> float:
    return part.half[0] * part.half[1] * part.half[2]


def _part_geom(obj: ObjectSpec, index: int, part: Part, rgba: str, mass_kg: float) -> str:
    """Return one part's box geom; a movable object's mass is shared by volume."""
    name = obj.name if index == 0 else f"{obj.name}_{index}"
    mass = f' mass="{mass_kg:.6g}"' if obj.movable else ""
    friction = ' friction="1.0 0.01 0.001"'
    if obj.kind is Kind.BOX:
        # Boxes slide rather than tip over when a tool pushes them a little
        # above their middle; ``priority`` makes their friction the one used.
        friction = f' friction="{BOX_FRICTION} 0.01 0.001" priority="1"'
    elif obj.kind is Kind.TRAY:
        # A tray is smooth: it slides on the floor (dragged, it turns with the
        # robot instead of levering a wheel off the floor), and what lies on it
        # slides about as the robot starts and stops, so only a rim keeps it on.
        # ``priority`` 2 makes its friction the one used, a box's included.
        friction = f' friction="{TRAY_FRICTION} 0.01 0.001" priority="2"'
    hx, hy, hz = part.half
    return (
        f'<geom name="{name}" type="box" size="{hx:.6g} {hy:.6g} {hz:.6g}" '
        f'pos="{part.x:.6g} {part.y:.6g} {part.z:.6g}"{mass}{friction} rgba="{rgba}"/>'
    )
