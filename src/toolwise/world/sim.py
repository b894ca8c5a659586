"""The Simulator: a scene in MuJoCo behind the :class:`RobotInterface`.

It is a thin stateful wrapper. Commands set actuator targets; ``advance``
steps the physics; ``observe`` reads primitive state back out.

**Grasping.** The fingers close physically, by position control. Once both
fingers touch the same movable object, a weld equality between the lift and
that object is engaged at their relative pose of that moment (set into
``model.eq_data`` and switched on through ``data.eq_active``), so a held tool
cannot slip or twist. Opening the gripper switches the weld off and the
object falls or rests where it is. The object held is reported in
:class:`~toolwise.core.primitive.GripperState` as the Pioneer gripper's
paddle sensors would report it.

**Divergence.** After every step of control, non-finite state or speeds far
beyond anything physical raise :class:`SimulationError` naming the time and
the body, never silently.

**Noise.** With ``gps_sigma`` > 0, ``observe`` adds Gaussian noise to every
body's x and y (and ``yaw_sigma`` to its heading), drawn from the generator
seeded by ``seed``; ``true_state`` has none.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from toolwise.core.errors import SimulationError
from toolwise.core.primitive import (
    BodyState,
    GripperState,
    PrimitiveState,
    quat_from_yaw,
    with_yaw,
    yaw_of,
)
from toolwise.world._mujoco import mujoco
from toolwise.world.mjcf import grasp_weld, scene_xml
from toolwise.world.robot import (
    BODY_BIT,
    FINGER_BIT,
    FINGER_HALF_GAP,
    FINGER_TRAVEL,
    LIFT_RANGE,
    OBJECT_BIT,
    wheel_speeds,
)
from toolwise.world.scene import SceneSpec

MAX_SPEED = 50.0  # m/s or rad/s; anything faster is a numerical blow-up
# A wheel that loses the floor (a dragged tray levers it up, or it slips)
# spins up in a few steps: its own limit is far higher.
MAX_WHEEL_SPEED = 500.0  # rad/s
_BAD_STATE = (
    mujoco.mjtWarning.mjWARN_BADQPOS,
    mujoco.mjtWarning.mjWARN_BADQVEL,
    mujoco.mjtWarning.mjWARN_BADQACC,
)


@dataclass(frozen=True, slots=True)
class SimConfig:
    """How the simulator runs: control period and sensing noise."""

    control_dt: float = 0.05
    gps_sigma: float = 0.0
    yaw_sigma: float = 0.0
    seed: int | None = 0
    slipping_grasps: int = 0  # a fault to inject: the first N grasps do not take hold
    watcher: bool = False  # park a second robot (the learner) at the scene's watch place


@dataclass(frozen=True)
class Snapshot:
    """A saved simulation state (see :meth:`Simulator.snapshot`)."""

    physics: np.ndarray
    welds: np.ndarray
    held: str | None
    closed: bool
    clock: float


class Simulator:
    """A scene simulated in MuJoCo; implements :class:`RobotInterface`."""

    def __init__(self, scene: SceneSpec, config: SimConfig = SimConfig()) -> None:
        self.scene = scene
        self.config = config
        self.model = mujoco.MjModel.from_xml_string(scene_xml(scene, config.watcher))
        self.data = mujoco.MjData(self.model)
        self.rng = np.random.default_rng(config.seed)
        robot = scene.robot.name
        self._robot = robot
        self._act = {
            k: self.model.actuator(f"{robot}_{k}").id
            for k in ("wheel_l", "wheel_r", "lift", "finger_l", "finger_r")
        }
        self._qpos = {
            k: int(self.model.joint(f"{robot}_{k}").qposadr[0])
            for k in ("lift", "finger_l", "finger_r")
        }
        self._finger_geoms = (
            self.model.geom(f"{robot}_finger_l").id,
            self.model.geom(f"{robot}_finger_r").id,
        )
        self._lift_body = self.model.body(f"{robot}_lift").id
        self._tracked = [robot] + [o.name for o in scene.objects]
        if config.watcher and scene.watch is not None:
            self._tracked.append(scene.watch.name)
        self._body_ids = [self.model.body(n).id for n in self._tracked]
        self._ids = np.array(self._body_ids)
        free_rows, free_dofs, free_qpos = [], [], []
        for row, bid in enumerate(self._body_ids):
            jnt = int(self.model.body_jntadr[bid])
            if jnt >= 0 and self.model.jnt_type[jnt] == mujoco.mjtJoint.mjJNT_FREE:
                free_rows.append(row)
                free_dofs.append(int(self.model.jnt_dofadr[jnt]))
                free_qpos.append(int(self.model.jnt_qposadr[jnt]))
        self._free_rows = np.array(free_rows, dtype=int)
        self._free_dofs = np.array(free_dofs, dtype=int)
        self._free_qpos = np.array(free_qpos, dtype=int)
        self._speed_limit = np.full(self.model.nv, MAX_SPEED)
        watching = config.watcher and scene.watch is not None
        for name in [robot] + ([self._tracked[-1]] if watching else []):
            for wheel in ("wheel_l", "wheel_r"):
                self._speed_limit[self.model.joint(f"{name}_{wheel}").dofadr[0]] = MAX_WHEEL_SPEED
        self._owner = self._geom_owners()
        self._welds = {
            o.name: self.model.equality(grasp_weld(scene.robot, o.name)).id
            for o in scene.objects
            if o.movable
        }
        # Each movable object's geoms, whose contacts with the robots are
        # switched off while it is held (see world/robot.py, BODY_CONTACT).
        self._geoms = {
            name: np.flatnonzero(np.asarray(self._owner) == name) for name in self._welds
        }
        self._closed = False
        self._slips_left = config.slipping_grasps
        self._slipping = False
        self._clock = 0.0
        self._bad = self._bad_counts()  # MuJoCo's counts of bad-state warnings, seen so far
        self.held: str | None = None
        mujoco.mj_forward(self.model, self.data)

    def _geom_owners(self) -> list[str]:
        """Name the tracked body (object, robot or floor) each geom belongs to."""
        tracked = dict(zip(self._body_ids, self._tracked, strict=True))
        owners = []
        for g in range(self.model.ngeom):
            body = int(self.model.geom_bodyid[g])
            while body not in tracked and body != 0:
                body = int(self.model.body_parentid[body])
            owners.append(tracked.get(body, "floor"))
        return owners

    # -- RobotInterface ----------------------------------------------------

    @property
    def time(self) -> float:
        return float(self.data.time)

    def drive(self, v: float, omega: float) -> None:
        left, right = wheel_speeds(v, omega)
        self.data.ctrl[self._act["wheel_l"]] = left
        self.data.ctrl[self._act["wheel_r"]] = right

    def set_lift(self, height: float) -> None:
        self.data.ctrl[self._act["lift"]] = float(np.clip(height, *LIFT_RANGE))

    def set_gripper(self, closed: bool) -> None:
        if closed and self.held is not None:
            return  # already holding: the fingers stay where they took hold
        self._closed = closed
        travel = FINGER_TRAVEL if closed else 0.0
        self.data.ctrl[self._act["finger_l"]] = -travel
        self.data.ctrl[self._act["finger_r"]] = travel
        if not closed:
            self._slipping = False
            if self.held is not None:
                self.data.eq_active[self._welds[self.held]] = 0
                self._touch_robot(self.held, True)
                self.held = None

    def advance(self, duration: float) -> PrimitiveState:
        # Count steps against the commanded clock, so that durations which are
        # not whole numbers of physics steps do not make time drift.
        dt = self.model.opt.timestep
        target = self._clock + duration
        steps = max(1, round(target / dt) - round(self._clock / dt))
        self._clock = target
        warnings = [self.data.warning[w] for w in _BAD_STATE]
        for i in range(steps):
            before = float(self.data.time)
            mujoco.mj_step(self.model, self.data)
            for warning, seen in zip(warnings, self._bad, strict=True):
                if warning.number != seen:
                    self._diverged(before, int(warning.lastinfo), "state not finite")
            if self._closed and self.held is None and i % 3 == 0:
                self._try_grasp()
        self._check_divergence()
        return self.observe()

    def observe(self) -> PrimitiveState:
        state = self.true_state()
        if self.config.gps_sigma <= 0 and self.config.yaw_sigma <= 0:
            return state
        return _with_noise(state, self.rng, self.config.gps_sigma, self.config.yaw_sigma)

    # -- the rest ----------------------------------------------------------

    def run(self, v: float, omega: float, duration: float) -> PrimitiveState:
        """Drive at (v, omega) for ``duration`` seconds, one control period at a time."""
        self.drive(v, omega)
        state = self.observe()
        elapsed = 0.0
        while elapsed < duration - 1e-9:
            dt = min(self.config.control_dt, duration - elapsed)
            state = self.advance(dt)
            elapsed += dt
        return state

    def true_state(self) -> PrimitiveState:
        """Return the primitive state without sensing noise."""
        d = self.data
        ids = self._ids
        # After mj_step, xpos and xquat still describe the state before the
        # step; qpos and qvel are current. Free bodies are read from those, so
        # poses and velocities agree with each other and with data.time.
        pos = d.xpos[ids].copy()
        quat = d.xquat[ids].copy()
        # cvel is the spatial velocity about the subtree centre of mass of each
        # body's tree root; move its linear part to the body's own origin.
        # A free joint's qvel is the body origin's linear velocity in the world
        # frame, then its angular velocity in the body frame; fixed bodies rest.
        linear = np.zeros((len(ids), 3))
        omega = np.zeros((len(ids), 3))
        free = self._free_rows
        if len(free):
            qadr = self._free_qpos
            pos[free] = d.qpos[qadr[:, None] + np.arange(3)]
            quat[free] = d.qpos[qadr[:, None] + np.arange(3, 7)]
            adr = self._free_dofs
            linear[free] = d.qvel[adr[:, None] + np.arange(3)]
            local = d.qvel[adr[:, None] + np.arange(3, 6)]
            rot = d.xmat[ids[free]].reshape(-1, 3, 3)
            omega[free] = np.einsum("nij,nj->ni", rot, local)
        bodies = tuple(
            BodyState(name, _vec(pos[i]), _quat(quat[i]), _vec(linear[i]), _vec(omega[i]))
            for i, name in enumerate(self._tracked)
        )
        return PrimitiveState(round(float(d.time), 9), bodies, self._gripper(), self._contacts())

    def _gripper(self) -> GripperState:
        q = self.data.qpos
        travel = (-q[self._qpos["finger_l"]] + q[self._qpos["finger_r"]]) / 2
        opening = 2 * (FINGER_HALF_GAP - float(travel))
        return GripperState(float(q[self._qpos["lift"]]), opening, self._closed, self.held)

    def _contacts(self) -> frozenset[tuple[str, str]]:
        pairs = set()
        owner = self._owner
        for g1, g2 in self.data.contact.geom[: self.data.ncon].tolist():
            a, b = owner[g1], owner[g2]
            if a != b:
                pairs.add((a, b) if a < b else (b, a))
        return frozenset(pairs)

    def _try_grasp(self) -> None:
        touched: dict[str, set[int]] = {}
        for g1, g2 in self.data.contact.geom[: self.data.ncon].tolist():
            for finger, other in ((g1, g2), (g2, g1)):
                if finger in self._finger_geoms:
                    owner = self._owner[other]
                    if owner in self._welds:
                        touched.setdefault(owner, set()).add(finger)
        for obj, fingers in sorted(touched.items()):
            if len(fingers) == 2:
                if self._slips_left > 0:
                    self._slips_left -= 1
                    self._slipping = True
                if not self._slipping:
                    self._engage(obj)
                return

    def _engage(self, obj: str) -> None:
        """Weld ``obj`` to the lift at their current relative pose."""
        m, d = self.model, self.data
        b1, b2 = self._lift_body, m.body(obj).id
        inverse = np.zeros(4)
        mujoco.mju_negQuat(inverse, d.xquat[b1])
        rel_pos = np.zeros(3)
        mujoco.mju_rotVecQuat(rel_pos, d.xpos[b2] - d.xpos[b1], inverse)
        rel_quat = np.zeros(4)
        mujoco.mju_mulQuat(rel_quat, inverse, d.xquat[b2])
        weld = self._welds[obj]
        m.eq_data[weld, 0:3] = 0.0
        m.eq_data[weld, 3:6] = rel_pos
        m.eq_data[weld, 6:10] = rel_quat
        d.eq_active[weld] = 1
        self._touch_robot(obj, False)
        # The fingers stay where they took hold, no longer squeezing: the weld holds it.
        for finger in ("finger_l", "finger_r"):
            d.ctrl[self._act[finger]] = d.qpos[self._qpos[finger]]
        self.held = obj

    def _touch_robot(self, obj: str, touches: bool) -> None:
        """Let ``obj`` touch the robots (body and fingers), or not: only objects and the floor."""
        robots = BODY_BIT | FINGER_BIT if touches else 0
        self.model.geom_conaffinity[self._geoms[obj]] = OBJECT_BIT | robots

    def _bad_counts(self) -> tuple[int, ...]:
        """How many times MuJoCo has found positions, velocities and accelerations bad."""
        return tuple(int(self.data.warning[w].number) for w in _BAD_STATE)

    def _check_divergence(self) -> None:
        """Raise SimulationError on non-finite state or impossible speeds."""
        d = self.data
        finite = np.isfinite(d.qpos).all() and np.isfinite(d.qvel).all()
        if finite and (np.abs(d.qvel) < self._speed_limit).all():
            return
        excess = np.abs(d.qvel) / self._speed_limit
        dof = int(np.nanargmax(np.where(np.isfinite(excess), excess, np.inf)))
        why = "state not finite" if not finite else f"speed {abs(d.qvel[dof]):.3g}"
        self._diverged(float(d.time), dof, why)

    def _diverged(self, when: float, dof: int, why: str) -> None:
        """Raise the SimulationError for a blow-up at ``when`` in degree of freedom ``dof``.

        MuJoCo, left to itself, resets the state when positions, velocities or
        accelerations go bad and only counts a warning (which of them it
        checks first depends on its version); toolwise checks those counts
        after every step so that a blow-up is never silent.
        """
        body = (
            mujoco.mj_id2name(self.model, mujoco.mjtObj.mjOBJ_BODY, int(self.model.dof_bodyid[dof]))
            or "world"
        )
        raise SimulationError(
            f"the simulation diverged at t = {when:.3f} s: body {body!r} ({why})",
            time_s=when,
            body=body,
        )

    def snapshot(self) -> Snapshot:
        """Return the whole simulation state, to :meth:`restore` later (experiments)."""
        spec = mujoco.mjtState.mjSTATE_INTEGRATION
        size = mujoco.mj_stateSize(self.model, spec)
        physics = np.empty(size)
        mujoco.mj_getState(self.model, self.data, physics, spec)
        welds = self.model.eq_data.copy()
        return Snapshot(physics, welds, self.held, self._closed, self._clock)

    def restore(self, snap: Snapshot) -> None:
        """Go back to a :meth:`snapshot`: bodies, controls, welds, grip and clock."""
        mujoco.mj_setState(self.model, self.data, snap.physics, mujoco.mjtState.mjSTATE_INTEGRATION)
        self.model.eq_data[:] = snap.welds
        self.held, self._closed, self._clock = snap.held, snap.closed, snap.clock
        for obj in self._geoms:
            self._touch_robot(obj, obj != self.held)
        # The warning counter is not part of the state: count from where it is.
        self._bad = self._bad_counts()
        self._slipping = False
        mujoco.mj_forward(self.model, self.data)

    def slip(self, distance: float) -> None:
        """Let the held object slide ``distance`` metres along its long axis in the grip.

        A fault to inject (``toolwise bench faults``): the weld that holds it
        is moved, and the physics pulls the object to its new place in the
        fingers. Nothing happens when nothing is held.
        """
        if self.held is None:
            return
        weld = self._welds[self.held]
        axis = np.zeros(3)
        mujoco.mju_rotVecQuat(axis, np.array([1.0, 0.0, 0.0]), self.model.eq_data[weld, 6:10])
        self.model.eq_data[weld, 3:6] += distance * axis

    def kick(self, name: str, vx: float, vy: float) -> None:
        """Set a free body sliding at (vx, vy) m/s: a push by something outside the robot."""
        joint = self.model.joint(f"{name}_free")
        vadr = int(joint.dofadr[0])
        self.data.qvel[vadr : vadr + 2] = [vx, vy]

    def place(
        self, name: str, x: float, y: float, yaw: float = 0.0, z: float | None = None
    ) -> None:
        """Put a free body at a pose, at rest (for hand-made test states)."""
        joint = self.model.joint(f"{name}_root" if name == self._robot else f"{name}_free")
        adr = int(joint.qposadr[0])
        vadr = int(joint.dofadr[0])
        height = self.data.qpos[adr + 2] if z is None else z
        self.data.qpos[adr : adr + 7] = [x, y, height, *quat_from_yaw(yaw)]
        self.data.qvel[vadr : vadr + 6] = 0.0
        mujoco.mj_forward(self.model, self.data)


def _vec(a: np.ndarray) -> tuple[float, float, float]:
    return (float(a[0]), float(a[1]), float(a[2]))


def _quat(a: np.ndarray) -> tuple[float, float, float, float]:
    return (float(a[0]), float(a[1]), float(a[2]), float(a[3]))


def _with_noise(
    state: PrimitiveState, rng: np.random.Generator, sigma: float, yaw_sigma: float
) -> PrimitiveState:
    bodies = []
    for b in state.bodies:
        dx, dy = rng.normal(0.0, sigma, 2) if sigma > 0 else (0.0, 0.0)
        yaw = yaw_of(b.quaternion) + (rng.normal(0.0, yaw_sigma) if yaw_sigma > 0 else 0.0)
        quat = b.quaternion if yaw_sigma <= 0 else with_yaw(b.quaternion, yaw)
        bodies.append(
            BodyState(
                b.name,
                (b.x + float(dx), b.y + float(dy), b.z),
                quat,
                b.linear_velocity,
                b.angular_velocity,
            )
        )
    return PrimitiveState(state.time, tuple(bodies), state.gripper, state.contacts)
