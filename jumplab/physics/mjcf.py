"""A :class:`~jumplab.skeleton.Rig` as a MuJoCo model: the engine half of the ground truth.

:func:`build_model` writes the rig as MJCF and compiles it; :func:`engine_model` does the same
once per rig and option set (cached). The result is an :class:`EngineModel`: the ``MjModel``
with the index maps between the rig and the engine and the conversions pose ↔ ``qpos`` and
velocities ↔ ``qvel``.

What the model keeps of the rig (design notes, section 7):

- **Bodies.** One body per rig joint, its frame exactly the rig's joint frame: position
  ``offset`` (times the parent's cumulative ``scale``), rest ``rotation``, then one MuJoCo
  hinge per rig dof, in the rig's dof order, with the rig's axis and limits. The hinge angle
  *is* the rig's angle (a flexion angle: 0 for the straight limb, positive as it bends), so
  ``qpos`` holds ``angles`` unchanged. A joint with several dofs (3D hip, shoulder, ankle,
  spine) becomes a chain of bodies, one hinge each, at the joint's centre; every body but the
  last carries a speck of the limb's mass (:data:`SPECK_MASS`, a point at the hinge centre with
  an isotropic :data:`SPECK_INERTIA`) and the last carries the rest, placed so that mass,
  centre of mass and inertia of the chain are the rig's to round-off. (MuJoCo refuses
  massless moving bodies; the speck is why each muscle can see the rotation of its own dof
  alone.)
- **Mass.** ``Joint.mass`` at ``Joint.com`` with ``Joint.inertia`` about it, in the joint's
  frame (2D: the scalar about z on every axis; only z enters a planar model). A limb without
  inertia (0, a point mass) cannot be simulated: :class:`~jumplab.errors.RigError`.
- **Root.** 2D: a planar model, slide along x, slide along y and a hinge about z on the
  pelvis (MuJoCo's planar walkers), ``qpos[:3] = (x, y, root_rotation)``. 3D: a free joint,
  ``qpos[:7]`` = pelvis position and orientation quaternion.
- **Up.** MuJoCo is z-up, jumplab y-up. The conversion happens once, at the world: the
  worldbody → pelvis transform is :data:`Y_UP_TO_Z_UP` (a rotation of +90° about x, jumplab
  ``(x, y, z)`` → MuJoCo ``(x, -z, y)``), and every body below keeps jumplab's local
  coordinates. Gravity is MuJoCo's ``(0, 0, -g)``, the floor the plane z = 0 (jumplab y = 0).
  :meth:`EngineModel.to_world` / :meth:`EngineModel.from_world` convert points and vectors.
- **Feet.** Each rig ground contact (``rig.contacts``: heel and toe tip in 2D, four corners per
  foot in 3D) is a sphere of radius ``contact_radius`` whose lowest point in the rest pose is
  the contact point (centre raised by the radius along the rest frame's up), so the ground
  touches the character exactly where the rig says it stands. The feet meet the floor
  through these spheres alone. Every limb also has a capsule (radius 2 cm) from its joint
  to its children and tip; with ``body_contact=True`` (the default) those collide with the floor
  too (never with each other), so a body that falls lands on its knees, hands or head instead
  of sinking through the floor; with ``body_contact=False`` they are only drawn.
  ``friction`` is the sliding friction coefficient of foot on floor (default
  :data:`DEFAULT_FRICTION`, rubber sole on a sports floor); a fallen body's limbs slide with
  the same coefficient, so every contact keeps to the one cone the check holds motions to.
- **Muscles.** Each seed muscle is a spatial tendon, a straight line between two sites:
  one at ``r1`` from the crossed joint ``b`` in the frame *before* the muscle's dof, one at
  ``r2`` in the frame *after* it, at the angle ``pi - theta0`` from the first, so the length is
  exactly ``s² = r1² + r2² + 2 r1 r2 cos(theta0 + q)`` (:func:`jumplab.muscles.lengths`) at
  every pose, whatever the other dofs of ``b`` do. The first site lies toward ``a`` (the
  direction of ``a`` from ``b`` at rest, made perpendicular to the dof's axis), so for the
  default rigs the sites sit on the limbs as in the seed's figure. ``stiffness = k``,
  ``springlength = rest_length``: the tendon's passive force is ``k (rest_length - s)``, the
  seed's spring pushing when compressed, its generalised force ``-∂E/∂q`` (the "true"
  torque of :func:`jumplab.muscles.torques`).
- **PD control.** One position actuator per dof: ``force = kp (ctrl - q) - kv q̇``, clipped to
  ``±torque_limit``. Gains come from the seed's unit-mass PD law of :mod:`jumplab.control`
  (``kp = ω²``, per-step ``kd = 2ω / dt``, critically damped at ``ω``): per dof they are scaled by
  the joint-space inertia ``M_dd`` of the rest pose, plus a weight-bearing part:
  ``kp = M_dd ω² + 2 M g ℓ_d`` and ``kv = 2 M_dd ω + 2 M ℓ_d sqrt(g ℓ_d)``, with ``ℓ_d`` the
  lever of the body's weight about the joint (the farther of the CoM and the end of the
  joint's subtree, rest pose). In stance the body is an inverted pendulum on its ankles (and
  a foot bears it all): the weight's toppling stiffness is ``M g ℓ``, so twice that holds it,
  critically damped for the pendulum's inertia ``M ℓ²``; the limb's own inertia alone would
  leave the ankle and toes without strength. ``kp`` is capped at ``M_dd (0.5 / dt)²`` so the
  explicitly integrated stiffness stays stable on the light limb in the air (the damping is
  integrated implicitly). ``kv`` keeps its law's value where ``kp`` is capped, so a capped
  joint is damped far beyond its stiffness: the toe hinges' ``kv / kp`` is about 4.7 s,
  against 0.3 s at the ankles (a bent toe straightens slowly). ``kv`` is the continuous
  ``Kd``; the seed's per-step gain is ``kd = kv / dt`` at the engine's time step
  (:func:`jumplab.control.kd_discrete`, :attr:`EngineModel.kd_discrete`). To track a
  reference with the seed's error derivative, pass ``ctrl = q_ref + (kv / kp) q̇_ref``
  (:meth:`EngineModel.control`): then ``force = kp e + kv ė`` exactly. Torque limits are
  per joint kind, in N m per kg of body mass (:data:`TORQUE_LIMIT_PER_KG`, near human peak
  joint moments).

>>> import numpy as np
>>> import jumplab as jl
>>> rig = jl.humanoid_2d()
>>> em = engine_model(rig)
>>> em.model.nq, em.model.ntendon, len(em.contact_geom)
(17, 6, 4)
>>> q = np.zeros(rig.n_dof); q[rig.dof_index("knee_l")] = 0.8
>>> em.qpos(q, (0.0, 0.9), 0.0)[em.dof_qpos].tolist() == q.tolist()   # angles unchanged
True
>>> toe, ankle = rig.dof_index("toe_l"), rig.dof_index("ankle_l")
>>> [round(float(em.kv[i] / em.kp[i]), 1) for i in (toe, ankle)]     # kv / kp, s
[4.7, 0.3]
"""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any, Literal, get_args
from xml.sax.saxutils import quoteattr

import numpy as np

from ..errors import JumpLabError, RigError

if TYPE_CHECKING:  # pragma: no cover
    from ..skeleton import Rig

#: Which sensors an engine model carries (:attr:`EngineOptions.sensors`).
SensorSet = Literal["full", "aim"]

__all__ = [
    "SensorSet",
    "Y_UP_TO_Z_UP",
    "DEFAULT_FRICTION",
    "DEFAULT_TIMESTEP",
    "DEFAULT_CONTACT_TIMECONST",
    "DEFAULT_PD_FREQUENCY",
    "TORQUE_LIMIT_PER_KG",
    "SPECK_MASS",
    "SPECK_INERTIA",
    "EngineOptions",
    "EngineModel",
    "import_mujoco",
    "build_model",
    "engine_model",
    "rig_to_mjcf",
]

#: jumplab (x forward, y up, z right) → MuJoCo (x forward, y left, z up): ``v_mj = M @ v_jl``.
Y_UP_TO_Z_UP = np.array([[1.0, 0.0, 0.0], [0.0, 0.0, -1.0], [0.0, 1.0, 0.0]])
#: Sliding friction coefficient of foot on floor: 0.8, a rubber sole on a sports floor (0.8-1.2)
#: and the cone :func:`jumplab.check_physics` holds motions to.
DEFAULT_FRICTION = 0.8
#: Time constant of the soft foot-floor contact, s (MuJoCo ``solref``, default 0.02: half of
#: that is four times stiffer, so tens of body weights sink the feet by millimetres, not
#: centimetres; stiffer still makes the impacts' force peaks and integration error grow).
#: Never below twice the time step.
DEFAULT_CONTACT_TIMECONST = 0.01
#: Engine time step, s.
DEFAULT_TIMESTEP = 0.001
#: Natural frequency ω of the PD actuators, rad/s (critically damped).
DEFAULT_PD_FREQUENCY = 40.0
#: Peak actuator torque per joint kind, N m per kg of body mass (human peak joint moments:
#: hip and knee extension about 3-4, ankle plantar flexion about 2.5-3, elbow and shoulder
#: about 1). Kinds are joint names without the side suffix; others get ``"default"``.
TORQUE_LIMIT_PER_KG: dict[str, float] = {
    "hip": 4.0, "knee": 4.0, "ankle": 3.0, "toe": 0.5, "spine": 4.0, "head": 0.5,
    "shoulder": 1.2, "elbow": 1.0, "default": 2.0,
}
#: Mass (kg) and isotropic inertia (kg m²) of each intermediate body of a multi-dof joint.
SPECK_MASS = 1e-9
SPECK_INERTIA = 1e-12

_INSTALL = ("the physics engine needs MuJoCo: pip install mujoco (or pip install "
            "'jumplab[physics]'), then restart the kernel")


def import_mujoco():
    """Import MuJoCo, or raise :class:`~jumplab.errors.JumpLabError` saying how to install it.

    >>> import_mujoco().__name__
    'mujoco'
    """
    try:
        import mujoco
        import mujoco.rollout  # noqa: F401
    except ImportError as exc:
        raise JumpLabError(_INSTALL) from exc
    return mujoco


@dataclass(frozen=True)
class EngineOptions:
    """How a rig becomes an engine model (every field documented in the module docstring).

    Attributes
    ----------
    friction : float
        Sliding friction coefficient of the body (feet, and a fallen body's limbs) on the
        floor.
    timestep : float
        Engine step, s.
    contact_radius : float
        Radius of each foot-contact sphere, m.
    contact_timeconst : float
        Time constant of the soft contact, s (>= 2 timestep).
    body_contact : bool
        Let every limb's capsule collide with the floor (default True; False: only the feet
        touch it, and a fallen body sinks through).
    pd_frequency : float
        ω of the PD actuators, rad/s.
    torque_scale : float
        Multiplies every torque limit of :data:`TORQUE_LIMIT_PER_KG`.
    damping : float
        Viscous damping on every rig hinge, N m s/rad (default 0).
    g : float
        Gravity, m/s².
    sensors : {"full", "aim"}
        ``"full"`` (default): every sensor :func:`jumplab.simulate` reads (energies, tendon
        lengths, actuator forces and speeds, limit forces, every contact's force, point and
        velocity: the energy ledger's inputs). ``"aim"``: only the CoM, its velocity and the
        feet's contact sensors, which is all the physics method's batched aim reads. Sensors
        do not act on the dynamics: both models step to the same states; the lighter one
        steps faster.
    """

    friction: float = DEFAULT_FRICTION
    timestep: float = DEFAULT_TIMESTEP
    contact_radius: float = 0.01
    contact_timeconst: float = DEFAULT_CONTACT_TIMECONST
    body_contact: bool = True
    pd_frequency: float = DEFAULT_PD_FREQUENCY
    torque_scale: float = 1.0
    damping: float = 0.0
    g: float = 9.81
    sensors: SensorSet = "full"

    def __post_init__(self) -> None:
        if self.sensors not in get_args(SensorSet):
            raise JumpLabError(f"sensors must be one of {get_args(SensorSet)}, got "
                               f"{self.sensors!r}")
        for name in ("friction", "timestep", "contact_radius", "contact_timeconst",
                     "pd_frequency", "torque_scale", "g"):
            v = getattr(self, name)
            try:
                v = float(v)
            except (TypeError, ValueError) as exc:
                raise JumpLabError(f"{name} must be a number, got {v!r}") from exc
            if not (math.isfinite(v) and v > 0):
                raise JumpLabError(f"{name} must be a positive number, got {v!r}")
            object.__setattr__(self, name, v)
        d = float(self.damping)
        if not (math.isfinite(d) and d >= 0):
            raise JumpLabError(f"damping must be >= 0, got {self.damping!r}")
        object.__setattr__(self, "damping", d)
        if self.timestep > 0.01:
            raise JumpLabError(f"timestep must be at most 0.01 s, got {self.timestep!r}")
        if self.contact_timeconst < 2 * self.timestep:
            object.__setattr__(self, "contact_timeconst", 2 * self.timestep)
        object.__setattr__(self, "body_contact", bool(self.body_contact))


def _f(x) -> str:
    return " ".join(repr(float(v)) for v in np.atleast_1d(np.asarray(x, dtype=float)).ravel())


def _quat_from_matrix(r: np.ndarray) -> np.ndarray:
    """(w, x, y, z) of rotation matrices (..., 3, 3) (scipy, scalar first)."""
    from scipy.spatial.transform import Rotation

    shape = r.shape[:-2]
    q = Rotation.from_matrix(r.reshape(-1, 3, 3)).as_quat()
    return q[:, [3, 0, 1, 2]].reshape(shape + (4,))


def _matrix_from_quat(q: np.ndarray) -> np.ndarray:
    from scipy.spatial.transform import Rotation

    shape = q.shape[:-1]
    r = Rotation.from_quat(q.reshape(-1, 4)[:, [1, 2, 3, 0]]).as_matrix()
    return r.reshape(shape + (3, 3))


def _rest_matrix(rig: Rig, i: int) -> np.ndarray:
    from ..skeleton import rotvec_to_matrix

    j = rig.joints[i]
    if not j.rotation:
        return np.eye(3)
    if rig.dim == 2:
        c, s = math.cos(j.rotation[0]), math.sin(j.rotation[0])
        return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])
    return rotvec_to_matrix(np.array(j.rotation))


def _axis_angle(axis, angle: float) -> np.ndarray:
    from ..skeleton import axis_angle_matrix

    return axis_angle_matrix(np.asarray(axis, float), float(angle))


def _pad3(v) -> np.ndarray:
    v = np.asarray(v, dtype=float)
    return np.concatenate([v, np.zeros(3 - v.shape[-1])]) if v.shape[-1] < 3 else v


def _inertia3(rig: Rig, i: int) -> np.ndarray:
    j = rig.joints[i]
    f = f"joints[{j.name!r}].inertia"
    inertia = np.asarray(j.inertia, dtype=float)
    if rig.dim == 2:
        val = float(inertia)
        if not val > 0:
            raise RigError(f, "the physics engine needs each limb's inertia about its CoM "
                              f"(> 0 kg m²), got {val}: a point mass cannot be simulated")
        return np.eye(3) * val
    if not np.any(inertia != 0):
        raise RigError(f, "the physics engine needs each limb's inertia tensor about its CoM, "
                          "got zero: a point mass cannot be simulated")
    ev = np.linalg.eigvalsh(inertia)
    if ev[0] + ev[1] < ev[2] * (1 - 1e-9):
        raise RigError(f, f"principal moments {ev.tolist()} break the triangle inequality "
                          "(A + B >= C): no rigid body has them")
    return inertia


def _kind(name: str) -> str:
    return name.rsplit("_", 1)[0] if name.endswith(("_l", "_r")) else name


def _check_rig(rig: Rig) -> None:
    root = rig.root
    if root.n_dof:
        raise RigError(f"joints[{root.name!r}].dofs",
                       "the root's pose is root_position/root_rotation; root hinges are not "
                       "supported by the engine")
    if not rig.contacts:
        raise RigError("contacts", "the engine needs ground contacts (feet) to stand on")
    for i in range(rig.n_joints):
        _inertia3(rig, i)
    for k, m in enumerate(rig.muscles):
        b = rig.joint(m.joints[1])
        if b.parent is None:
            raise RigError(f"muscles[{k}].joints",
                           f"muscle {m.name!r} crosses the root {b.name!r}, which has no hinge")


@dataclass(frozen=True)
class _Layout:
    """What the XML writer decided, for the index maps."""

    xml: str
    body_names: tuple[str, ...]           # final body per rig joint
    hinge_names: tuple[str, ...]          # per dof
    tendon_names: tuple[str, ...]
    contact_geoms: tuple[str, ...]
    segment_geoms: tuple[str, ...]
    actuator_names: tuple[str, ...]
    contact_site_names: tuple[str, ...]
    contact_sensor_names: tuple[str, ...]
    body_contact_bodies: tuple[str, ...]  # bodies whose capsules meet the floor


def _layout(rig: Rig, opt: EngineOptions) -> _Layout:
    _check_rig(rig)
    kin = rig.fk()
    pos0 = _pad3_rows(kin.positions)
    if rig.dim == 2:
        ang = np.arctan2(kin.rotations[:, 1, 0], kin.rotations[:, 0, 0])
        rot0 = np.array([_axis_angle((0, 0, 1), a) for a in ang])
    else:
        rot0 = kin.rotations
    cum = rig._cum_scale
    pscale = rig._parent_scale
    n = rig.n_joints
    children: dict[int, list[int]] = {i: [] for i in range(n)}
    for i in range(1, n):
        children[int(rig.parent_index[i])].append(i)

    # --- muscle sites: (body name, local pos) for each end
    # chain body of joint i for dof d: f"{name}#{label}" except the last, the joint's name
    def chain_body(i: int, d: int) -> str:
        j = rig.joints[i]
        return j.name if d == j.n_dof - 1 else f"{j.name}#{j.dof_labels[d]}"

    sites: dict[str, list[tuple[str, np.ndarray]]] = {}

    def add_site(body: str, name: str, p: np.ndarray) -> None:
        sites.setdefault(body, []).append((name, p))

    tendons = []
    for m in rig.muscles:
        ia, ib, ic = (rig.index(x) for x in m.joints)
        jb = rig.joints[ib]
        d = m.dof
        axis = np.asarray(jb.dofs[d], float)
        # frame before dof d at rest = world rotation of b at rest (all angles 0)
        rb = rot0[ib]
        e = rb.T @ (pos0[ia] - pos0[ib])
        e = e - axis * (axis @ e)
        if np.linalg.norm(e) < 1e-9:
            e = rb.T @ (pos0[ib] - pos0[ic])
            e = e - axis * (axis @ e)
        if np.linalg.norm(e) < 1e-9:
            e = np.cross(axis, [1.0, 0.0, 0.0] if abs(axis[0]) < 0.9 else [0.0, 1.0, 0.0])
        e = e / np.linalg.norm(e)
        p1 = m.r1 * e
        p2 = -m.r2 * (_axis_angle(axis, m.theta0) @ e)
        if d == 0:
            ip = int(rig.parent_index[ib])
            body1 = rig.joints[ip].name
            p1 = _pad3(jb.offset) * pscale[ib] + _rest_matrix(rig, ib) @ p1
        else:
            body1 = chain_body(ib, d - 1)
        body2 = chain_body(ib, d)
        s1, s2 = f"muscle:{m.name}:1", f"muscle:{m.name}:2"
        add_site(body1, s1, p1)
        add_site(body2, s2, p2)
        tendons.append((m, s1, s2))

    # --- contacts
    up_world = np.array([0.0, 1.0, 0.0])
    contact_geoms_by_body: dict[str, list[tuple[str, np.ndarray, str]]] = {}
    contact_geoms, contact_sites = [], []
    for k, c in enumerate(rig.contacts):
        i = rig.index(c.joint)
        p = _pad3(c.point) * cum[i]
        up = rot0[i].T @ up_world
        centre = p + opt.contact_radius * up
        name = f"contact:{c.name or k}"
        contact_geoms_by_body.setdefault(c.joint, []).append((name, centre, f"{name}:site"))
        contact_geoms.append(name)
        contact_sites.append(f"{name}:site")

    limb_bodies: list[str] = []           # bodies whose capsules collide (body_contact)
    seg_type = 'contype="2" conaffinity="1"' if opt.body_contact else \
        'contype="0" conaffinity="0"'
    mass = rig.mass
    lines: list[str] = []
    w = lines.append
    g = opt.g
    w('<mujoco model=' + quoteattr(rig.name) + '>')
    w('  <compiler angle="radian" inertiafromgeom="false" autolimits="true"/>')
    w(f'  <option timestep="{opt.timestep!r}" gravity="0 0 {-g!r}" '
      'integrator="implicitfast" cone="elliptic">')
    w('    <flag energy="enable"/>')
    w('  </option>')
    w('  <size memory="8M"/>')
    w('  <worldbody>')
    sol = f'solref="{opt.contact_timeconst!r} 1"'
    # one friction for every geom that can meet the floor: the engine takes the larger of two
    # geoms' coefficients, and its default (a geom without the attribute) is 1
    fric = f'friction="{opt.friction!r} 0.005 0.0001"'
    w(f'    <geom name="floor" type="plane" size="0 0 1" contype="1" conaffinity="1" '
      f'{fric} {sol}/>')
    actuators: list[tuple[str, str, str]] = []
    hinge_names: list[str] = []
    segment_geoms: list[str] = []

    def emit(i: int, indent: str) -> None:
        j = rig.joints[i]
        inertia = _inertia3(rig, i)
        com = _pad3(j.com) * cum[i]
        if i == 0:
            quat = _quat_from_matrix(Y_UP_TO_Z_UP @ _rest_matrix(rig, 0))
            w(f'{indent}<body name={quoteattr(j.name)} pos="0 0 0" quat="{_f(quat)}">')
            if rig.dim == 2:
                rr = _rest_matrix(rig, 0)
                w(f'{indent}  <joint name="root:x" type="slide" axis="{_f(rr.T @ [1, 0, 0])}" '
                  'limited="false"/>')
                w(f'{indent}  <joint name="root:y" type="slide" axis="{_f(rr.T @ [0, 1, 0])}" '
                  'limited="false"/>')
                w(f'{indent}  <joint name="root:rot" type="hinge" axis="0 0 1" '
                  'limited="false"/>')
            else:
                w(f'{indent}  <freejoint name="root"/>')
            opened = 1
            final_indent = indent + "  "
        else:
            pos = _pad3(j.offset) * pscale[i]
            quat = _quat_from_matrix(_rest_matrix(rig, i))
            opened = 0
            cur = indent
            if j.n_dof == 0:
                w(f'{cur}<body name={quoteattr(j.name)} pos="{_f(pos)}" quat="{_f(quat)}">')
                opened = 1
                cur += "  "
            for d in range(j.n_dof):
                bname = chain_body(i, d)
                if d == 0:
                    w(f'{cur}<body name={quoteattr(bname)} pos="{_f(pos)}" quat="{_f(quat)}">')
                else:
                    w(f'{cur}<body name={quoteattr(bname)}>')
                opened += 1
                hname = f"{j.name}.{j.dof_labels[d]}"
                lo, hi = j.limits[d]
                w(f'{cur}  <joint name={quoteattr(hname)} type="hinge" axis="{_f(j.dofs[d])}" '
                  f'range="{lo!r} {hi!r}" limited="true" damping="{opt.damping!r}"/>')
                hinge_names.append(hname)
                limit = TORQUE_LIMIT_PER_KG.get(_kind(j.name), TORQUE_LIMIT_PER_KG["default"])
                actuators.append((f"pd:{hname}", hname, repr(limit * mass * opt.torque_scale)))
                if d < j.n_dof - 1:
                    w(f'{cur}  <inertial pos="0 0 0" mass="{SPECK_MASS!r}" '
                      f'diaginertia="{_f([SPECK_INERTIA] * 3)}"/>')
                    for sname, sp in sites.get(bname, []):
                        w(f'{cur}  <site name={quoteattr(sname)} pos="{_f(sp)}" size="0.005"/>')
                    cur += "  "
            final_indent = cur + "  "
        ind = final_indent
        # the limb's mass, minus the specks of its intermediate bodies
        n_speck = max(j.n_dof - 1, 0)
        m_rest = j.mass - n_speck * SPECK_MASS
        c_rest = com * j.mass / m_rest
        about0 = inertia + j.mass * (com @ com * np.eye(3) - np.outer(com, com))
        i_rest = (about0 - n_speck * SPECK_INERTIA * np.eye(3)
                  - m_rest * (c_rest @ c_rest * np.eye(3) - np.outer(c_rest, c_rest)))
        full = [i_rest[0, 0], i_rest[1, 1], i_rest[2, 2], i_rest[0, 1], i_rest[0, 2],
                i_rest[1, 2]]
        w(f'{ind}<inertial pos="{_f(c_rest)}" mass="{m_rest!r}" fullinertia="{_f(full)}"/>')
        for sname, sp in sites.get(j.name, []):
            w(f'{ind}<site name={quoteattr(sname)} pos="{_f(sp)}" size="0.005"/>')
        # a capsule along the limb: joint to each child and to the tip
        ends = [_pad3(rig.joints[c].offset) * pscale[c] for c in children[i]]
        tip = _pad3(j.tip) * cum[i]
        if np.any(tip != 0):
            ends.append(tip)
        first = ""
        for q, end in enumerate(ends):
            if np.linalg.norm(end) < 1e-6:
                continue
            gname = f"segment:{j.name}:{q}"
            # a foot touches the ground through its contact spheres only
            kind = 'contype="0" conaffinity="0"' if j.name in contact_geoms_by_body \
                else seg_type
            if opt.body_contact and j.name not in contact_geoms_by_body \
                    and j.name not in limb_bodies:
                limb_bodies.append(j.name)
            # a fallen body's limbs slide on the floor with the feet's friction
            w(f'{ind}<geom name={quoteattr(gname)} type="capsule" size="0.02" '
              f'fromto="0 0 0 {_f(end)}" {kind} {sol} {fric} rgba="0.6 0.6 0.7 1"/>')
            first = first or gname
        segment_geoms.append(first)
        for gname, centre, sname in contact_geoms_by_body.get(j.name, []):
            w(f'{ind}<geom name={quoteattr(gname)} type="sphere" '
              f'size="{opt.contact_radius!r}" pos="{_f(centre)}" contype="2" conaffinity="1" '
              f'{fric} {sol} rgba="0.9 0.3 0.2 1"/>')
            w(f'{ind}<site name={quoteattr(sname)} pos="{_f(centre)}" size="0.004"/>')
        for c in children[i]:
            emit(c, ind)
        for _ in range(opened):
            ind = ind[:-2]
            w(f'{ind}</body>')

    emit(0, "    ")
    w('  </worldbody>')
    if tendons:
        w('  <tendon>')
        for m, s1, s2 in tendons:
            w(f'    <spatial name={quoteattr("muscle:" + m.name)} stiffness="{m.k!r}" '
              f'springlength="{m.rest_length!r}" width="0.006">')
            w(f'      <site site={quoteattr(s1)}/>')
            w(f'      <site site={quoteattr(s2)}/>')
            w('    </spatial>')
        w('  </tendon>')
    w('  <actuator>')
    for aname, hname, lim in actuators:
        # gains set after compiling (they need the joint-space inertia)
        w(f'    <position name={quoteattr(aname)} joint={quoteattr(hname)} kp="1" kv="0" '
          f'forcerange="-{lim} {lim}" forcelimited="true"/>')
    w('  </actuator>')
    w('  <sensor>')
    sensors = []
    full = opt.sensors == "full"
    if full:
        w('    <e_kinetic name="energy:kinetic"/>')
        w('    <e_potential name="energy:potential"/>')
    root_name = quoteattr(rig.root.name)
    w(f'    <subtreecom name="com" body={root_name}/>')
    w(f'    <subtreelinvel name="com_velocity" body={root_name}/>')
    for m, _, _ in tendons if full else ():
        tn = quoteattr("muscle:" + m.name)
        w(f'    <tendonpos name={quoteattr("length:" + m.name)} tendon={tn}/>')
    for aname, _, _ in actuators if full else ():
        w(f'    <actuatorfrc name={quoteattr("frc:" + aname)} actuator={quoteattr(aname)}/>')
    for aname, _, _ in actuators if full else ():
        w(f'    <actuatorvel name={quoteattr("vel:" + aname)} actuator={quoteattr(aname)}/>')
    for hname in hinge_names if full else ():
        w(f'    <jointlimitfrc name={quoteattr("limit:" + hname)} joint={quoteattr(hname)}/>')
    for gname, sname in zip(contact_geoms, contact_sites, strict=True):
        body = next(b for b, lst in contact_geoms_by_body.items()
                    if any(x[0] == gname for x in lst))
        sn = f"grf:{gname}"
        sensors.append(sn)
        w(f'    <contact name={quoteattr(sn)} geom1="floor" geom2={quoteattr(gname)} num="1" '
          'reduce="netforce" data="found force pos"/>')
        if not full:
            continue
        w(f'    <framepos name={quoteattr("pos:" + sname)} objtype="site" '
          f'objname={quoteattr(sname)}/>')
        w(f'    <framelinvel name={quoteattr("linvel:" + sname)} objtype="site" '
          f'objname={quoteattr(sname)}/>')
        w(f'    <frameangvel name={quoteattr("angvel:" + sname)} objtype="body" '
          f'objname={quoteattr(body)}/>')
    for body in limb_bodies if full else ():
        bq = quoteattr(body)
        w(f'    <contact name={quoteattr("bodygrf:" + body)} geom1="floor" body2={bq} num="1" '
          'reduce="netforce" data="found force pos"/>')
        w(f'    <framepos name={quoteattr("bodypos:" + body)} objtype="xbody" objname={bq}/>')
        w(f'    <framelinvel name={quoteattr("bodylinvel:" + body)} objtype="xbody" '
          f'objname={bq}/>')
        w(f'    <frameangvel name={quoteattr("bodyangvel:" + body)} objtype="xbody" '
          f'objname={bq}/>')
    w('  </sensor>')
    w('</mujoco>')
    return _Layout(
        xml="\n".join(lines) + "\n",
        body_names=tuple(j.name for j in rig.joints),
        hinge_names=tuple(hinge_names),
        tendon_names=tuple("muscle:" + m.name for m in rig.muscles),
        contact_geoms=tuple(contact_geoms),
        segment_geoms=tuple(segment_geoms),
        actuator_names=tuple(a for a, _, _ in actuators),
        contact_site_names=tuple(contact_sites),
        contact_sensor_names=tuple(sensors),
        body_contact_bodies=tuple(limb_bodies),
    )


def _pad3_rows(p: np.ndarray) -> np.ndarray:
    if p.shape[-1] == 3:
        return p
    return np.concatenate([p, np.zeros(p.shape[:-1] + (1,))], -1)


def rig_to_mjcf(rig: Rig, **options: Any) -> str:
    """The MJCF text of a rig's engine model (before the PD gains are set).

    Parameters
    ----------
    rig : Rig
    **options
        Fields of :class:`EngineOptions`.

    Returns
    -------
    str
        An MJCF document (no MuJoCo needed to write it).

    Raises
    ------
    RigError
        Naming the field a model cannot be built from (see :func:`build_model`).

    >>> import jumplab as jl
    >>> xml = rig_to_mjcf(jl.humanoid_2d())
    >>> xml.count("<spatial "), xml.count('type="hinge"')
    (6, 15)
    """
    return _layout(rig, EngineOptions(**options)).xml


@dataclass(frozen=True, eq=False)
class EngineModel:
    """A compiled engine model of one rig, with the maps between rig and engine.

    Attributes
    ----------
    rig : Rig
    options : EngineOptions
    model : mujoco.MjModel
    xml : str
        The MJCF it was compiled from.
    root_qpos, root_qvel : ndarray of int
        ``qpos`` / ``qvel`` addresses of the root: 2D (x, y, rotation) both 3 long; 3D
        ``qpos`` 7 (position, quaternion w x y z) and ``qvel`` 6 (linear velocity in the world,
        angular velocity in the pelvis frame).
    dof_qpos, dof_qvel : ndarray of int, shape (n_dof,)
        Addresses of each rig dof (in ``rig.dof_names`` order).
    body : ndarray of int, shape (n_joints,)
        Engine body whose frame is each rig joint's frame.
    tendon : ndarray of int, shape (n_muscles,)
        Engine tendon of each muscle.
    contact_geom : ndarray of int, shape (n_contacts,)
        Sphere geom of each rig contact.
    floor_geom : int
    actuator : ndarray of int, shape (n_dof,)
        PD actuator of each dof.
    kp, kv : ndarray, shape (n_dof,)
        Actuator stiffness (N m/rad) and damping (N m s/rad).
    torque_limit : ndarray, shape (n_dof,)
        Actuator torque bound, N m.
    sensor : dict
        Sensor name → slice into ``sensordata``.
    contact_sensors, contact_sites : tuple of str
        The floor-contact sensor and the site of each rig contact (the feet).
    body_contacts : tuple of str
        With ``body_contact``: the bodies whose limb capsules meet the floor; each has a
        ``bodygrf:`` contact sensor (net force and point) and ``bodypos:``, ``bodylinvel:``,
        ``bodyangvel:`` frame sensors, so the ground force and the contact work count a fallen
        body's knees, hands and head as well as its feet.
    """

    rig: Any
    options: EngineOptions
    model: Any
    xml: str
    root_qpos: np.ndarray
    root_qvel: np.ndarray
    dof_qpos: np.ndarray
    dof_qvel: np.ndarray
    body: np.ndarray
    tendon: np.ndarray
    contact_geom: np.ndarray
    segment_geom: np.ndarray
    floor_geom: int
    actuator: np.ndarray
    kp: np.ndarray
    kv: np.ndarray
    torque_limit: np.ndarray
    sensor: dict = field(default_factory=dict)
    contact_sensors: tuple = ()
    contact_sites: tuple = ()
    body_contacts: tuple = ()

    @property
    def dim(self) -> int:
        return int(self.rig.dim)

    @property
    def nq(self) -> int:
        return int(self.model.nq)

    @property
    def nv(self) -> int:
        return int(self.model.nv)

    @property
    def kd_discrete(self) -> np.ndarray:
        """The seed's per-step derivative gain equal to ``kv`` at the engine step, shape
        (n_dof,): ``kv / timestep`` (:func:`jumplab.control.kd_discrete`)."""
        return self.kv / self.options.timestep

    # ------------------------------------------------------------- frames
    def to_world(self, v) -> np.ndarray:
        """jumplab points or vectors (..., dim) → MuJoCo world (..., 3)."""
        v = np.asarray(v, dtype=float)
        return _pad3_rows(v) @ Y_UP_TO_Z_UP.T

    def from_world(self, v) -> np.ndarray:
        """MuJoCo world points or vectors (..., 3) → jumplab (..., dim)."""
        out = np.asarray(v, dtype=float) @ Y_UP_TO_Z_UP
        return out[..., : self.dim]

    # ------------------------------------------------------------- state
    def qpos(self, angles, root_position, root_rotation) -> np.ndarray:
        """Engine ``qpos`` of rig poses, shape (..., nq).

        Parameters
        ----------
        angles : array_like, shape (..., n_dof)
            Rad, flexion angle: 0 for the straight limb, positive as it bends.
        root_position : array_like, shape (..., dim)
        root_rotation : array_like, shape (...,) in 2D, (..., 3) rotation vector in 3D
        """
        from ..skeleton import rotvec_to_matrix

        rig = self.rig
        q = np.asarray(angles, dtype=float)
        rp = np.asarray(root_position, dtype=float)
        rr = np.asarray(root_rotation, dtype=float)
        if rig.dim == 2:
            batch = np.broadcast_shapes(q.shape[:-1], rp.shape[:-1], rr.shape)
        else:
            batch = np.broadcast_shapes(q.shape[:-1], rp.shape[:-1], rr.shape[:-1])
        out = np.zeros(batch + (self.nq,))
        out[..., self.dof_qpos] = np.broadcast_to(q, batch + (rig.n_dof,))
        if rig.dim == 2:
            out[..., self.root_qpos[0]] = np.broadcast_to(rp[..., 0], batch)
            out[..., self.root_qpos[1]] = np.broadcast_to(rp[..., 1], batch)
            out[..., self.root_qpos[2]] = np.broadcast_to(rr, batch)
        else:
            out[..., self.root_qpos[:3]] = self.to_world(np.broadcast_to(rp, batch + (3,)))
            r = Y_UP_TO_Z_UP @ rotvec_to_matrix(np.broadcast_to(rr, batch + (3,))) \
                @ _rest_matrix(rig, 0)
            out[..., self.root_qpos[3:]] = _quat_from_matrix(r)
        return out

    def pose(self, qpos) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Rig pose ``(angles (..., n_dof), root_position (..., dim), root_rotation)`` of
        engine ``qpos`` (..., nq); the inverse of :meth:`qpos`."""
        from scipy.spatial.transform import Rotation

        qp = np.asarray(qpos, dtype=float)
        angles = qp[..., self.dof_qpos]
        if self.dim == 2:
            return angles, qp[..., self.root_qpos[:2]], qp[..., self.root_qpos[2]]
        rp = self.from_world(qp[..., self.root_qpos[:3]])
        r = Y_UP_TO_Z_UP.T @ _matrix_from_quat(qp[..., self.root_qpos[3:]]) \
            @ _rest_matrix(self.rig, 0).T
        shape = r.shape[:-2]
        rv = Rotation.from_matrix(r.reshape(-1, 3, 3)).as_rotvec().reshape(shape + (3,))
        return angles, rp, rv

    def qvel(self, angle_rates, root_velocity, root_angular_velocity,
             root_rotation=None) -> np.ndarray:
        """Engine ``qvel`` (..., nv) of rig velocities.

        Parameters
        ----------
        angle_rates : array_like, shape (..., n_dof)
            rad/s.
        root_velocity : array_like, shape (..., dim)
            Pelvis velocity in the world, m/s.
        root_angular_velocity : array_like, shape (...,) in 2D or (..., 3) in 3D
            Pelvis angular velocity in the world, rad/s.
        root_rotation : array_like, optional
            3D only: the pelvis rotation vector (MuJoCo's free joint takes the angular velocity
            in the body frame). Default: no rotation.
        """
        from ..skeleton import rotvec_to_matrix

        qd = np.asarray(angle_rates, dtype=float)
        v = np.asarray(root_velocity, dtype=float)
        w = np.asarray(root_angular_velocity, dtype=float)
        batch = np.broadcast_shapes(qd.shape[:-1], v.shape[:-1],
                                    w.shape if self.dim == 2 else w.shape[:-1])
        out = np.zeros(batch + (self.nv,))
        out[..., self.dof_qvel] = np.broadcast_to(qd, batch + (self.rig.n_dof,))
        if self.dim == 2:
            out[..., self.root_qvel[0]] = np.broadcast_to(v[..., 0], batch)
            out[..., self.root_qvel[1]] = np.broadcast_to(v[..., 1], batch)
            out[..., self.root_qvel[2]] = np.broadcast_to(w, batch)
        else:
            out[..., self.root_qvel[:3]] = self.to_world(np.broadcast_to(v, batch + (3,)))
            rr = np.zeros(3) if root_rotation is None else np.asarray(root_rotation, float)
            r = rotvec_to_matrix(np.broadcast_to(rr, batch + (3,))) @ _rest_matrix(self.rig, 0)
            out[..., self.root_qvel[3:]] = np.einsum("...ji,...j->...i", r,
                                                     np.broadcast_to(w, batch + (3,)))
        return out

    def rates(self, qpos, qvel) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Rig velocities ``(angle_rates (..., n_dof), root_velocity (..., dim),
        root_angular_velocity)`` of engine ``qpos`` (..., nq) and ``qvel`` (..., nv): the
        inverse of :meth:`qvel` (the pelvis's world angular velocity, (...,) in 2D and
        (..., 3) in 3D).

        >>> import jumplab as jl
        >>> em = engine_model(jl.humanoid_3d())
        >>> q, rp, rr = jl.humanoid_3d().rest_pose()
        >>> rr = np.array([0.1, -0.3, 0.2])
        >>> qv = em.qvel(np.full(26, 0.5), [1.0, 2.0, 3.0], [0.4, -0.2, 0.7], root_rotation=rr)
        >>> _, v, w = em.rates(em.qpos(q, rp, rr), qv)
        >>> bool(np.allclose(v, [1, 2, 3]) and np.allclose(w, [0.4, -0.2, 0.7]))
        True
        """
        from ..skeleton import rotvec_to_matrix

        qp = np.asarray(qpos, dtype=float)
        qv = np.asarray(qvel, dtype=float)
        rates = qv[..., self.dof_qvel]
        if self.dim == 2:
            return rates, qv[..., self.root_qvel[:2]], qv[..., self.root_qvel[2]]
        _, _, rr = self.pose(qp)
        r = rotvec_to_matrix(rr) @ _rest_matrix(self.rig, 0)
        w = np.einsum("...ij,...j->...i", r, qv[..., self.root_qvel[3:]])
        return rates, self.from_world(qv[..., self.root_qvel[:3]]), w

    def control(self, angles, angle_rates=None) -> np.ndarray:
        """Actuator controls (..., n_dof) that make the PD track ``angles`` with the seed's
        error derivative: ``ctrl = q_ref + (kv / kp) q̇_ref``, so the actuator force is
        ``kp (q_ref - q) + kv (q̇_ref - q̇)``.

        Parameters
        ----------
        angles : array_like, shape (..., n_dof)
            Reference flexion angles, rad.
        angle_rates : array_like, shape (..., n_dof), optional
            Reference rates, rad/s (default 0).
        """
        q = np.asarray(angles, dtype=float)
        if angle_rates is None:
            return q.copy()
        return q + (self.kv / self.kp) * np.asarray(angle_rates, dtype=float)

    def new_data(self):
        """A fresh ``MjData`` for this model."""
        mujoco = import_mujoco()
        return mujoco.MjData(self.model)


def build_model(rig: Rig, **options: Any) -> EngineModel:
    """Compile a rig into a MuJoCo model (no cache; see :func:`engine_model`).

    Parameters
    ----------
    rig : Rig
        Any valid rig with limb inertias, ground contacts and a dof-free root.
    **options
        Fields of :class:`EngineOptions`: ``friction``, ``timestep``, ``contact_radius``,
        ``contact_timeconst``, ``body_contact``, ``pd_frequency``, ``torque_scale``,
        ``damping``, ``g``.

    Returns
    -------
    EngineModel

    Raises
    ------
    RigError
        Naming the field: ``joints['x'].inertia`` for a limb without inertia (a point mass) or
        an impossible tensor, ``joints['root'].dofs`` for a root with hinges, ``contacts`` for a
        rig with nothing to stand on.
    JumpLabError
        MuJoCo is not installed (with how to install it), or a bad option.

    >>> import jumplab as jl
    >>> em = build_model(jl.humanoid_2d())
    >>> em.model.nq, em.model.ntendon, em.contact_geom.shape
    (17, 6, (4,))
    >>> bool(abs(em.model.body_mass.sum() - 70.0) < 1e-9)
    True
    """
    opt = EngineOptions(**options)
    layout = _layout(rig, opt)
    mujoco = import_mujoco()
    try:
        model = mujoco.MjModel.from_xml_string(layout.xml)
    except ValueError as exc:  # pragma: no cover - the layout is validated above
        raise RigError("joints", f"MuJoCo could not compile the rig: {exc}") from exc

    def ids(kind, names):
        return np.array([mujoco.mj_name2id(model, kind, nm) for nm in names], dtype=int)

    obj = mujoco.mjtObj
    hinge = ids(obj.mjOBJ_JOINT, layout.hinge_names)
    if rig.dim == 2:
        roots = ids(obj.mjOBJ_JOINT, ("root:x", "root:y", "root:rot"))
        root_qpos = model.jnt_qposadr[roots].astype(int)
        root_qvel = model.jnt_dofadr[roots].astype(int)
    else:
        r = mujoco.mj_name2id(model, obj.mjOBJ_JOINT, "root")
        root_qpos = int(model.jnt_qposadr[r]) + np.arange(7)
        root_qvel = int(model.jnt_dofadr[r]) + np.arange(6)
    act = ids(obj.mjOBJ_ACTUATOR, layout.actuator_names)
    dof_qvel = model.jnt_dofadr[hinge].astype(int)
    # PD gains from the joint-space inertia of the rest pose
    data = mujoco.MjData(model)
    tmp = EngineModel(rig, opt, model, layout.xml, root_qpos, root_qvel,
                      model.jnt_qposadr[hinge].astype(int), dof_qvel, np.zeros(0, int),
                      np.zeros(0, int), np.zeros(0, int), np.zeros(0, int), 0, act,
                      np.ones(rig.n_dof), np.zeros(rig.n_dof), np.zeros(rig.n_dof))
    pose = rig.rest_pose()
    data.qpos[:] = tmp.qpos(*pose)
    mujoco.mj_forward(model, data)
    full = np.zeros((model.nv, model.nv))
    mujoco.mj_fullM(model, data, full)
    mdd = np.diag(full)[dof_qvel]
    w = opt.pd_frequency
    lever = _reach(rig)
    load = 2.0 * rig.mass * opt.g * lever
    # the explicit stiffness must stay stable on the light limb alone: ω_d dt <= 1/2
    kp = np.minimum(mdd * w * w + load, mdd * (0.5 / opt.timestep) ** 2)
    kp = np.maximum(kp, mdd * w * w)
    kv = 2.0 * mdd * w + 2.0 * rig.mass * lever * np.sqrt(opt.g * lever)
    model.actuator_gainprm[act, 0] = kp
    model.actuator_biasprm[act, 1] = -kp
    model.actuator_biasprm[act, 2] = -kv
    lim = model.actuator_forcerange[act, 1].copy()
    sensor = {}
    for s in range(model.nsensor):
        name = mujoco.mj_id2name(model, obj.mjOBJ_SENSOR, s)
        adr, dim = int(model.sensor_adr[s]), int(model.sensor_dim[s])
        sensor[name] = slice(adr, adr + dim)
    return EngineModel(
        rig=rig, options=opt, model=model, xml=layout.xml,
        root_qpos=root_qpos, root_qvel=root_qvel,
        dof_qpos=model.jnt_qposadr[hinge].astype(int), dof_qvel=dof_qvel,
        body=ids(obj.mjOBJ_BODY, layout.body_names),
        tendon=ids(obj.mjOBJ_TENDON, layout.tendon_names),
        contact_geom=ids(obj.mjOBJ_GEOM, layout.contact_geoms),
        segment_geom=np.array([mujoco.mj_name2id(model, obj.mjOBJ_GEOM, g) if g else -1
                               for g in layout.segment_geoms], dtype=int),
        floor_geom=int(mujoco.mj_name2id(model, obj.mjOBJ_GEOM, "floor")),
        actuator=act, kp=kp, kv=kv, torque_limit=lim, sensor=sensor,
        contact_sensors=layout.contact_sensor_names, contact_sites=layout.contact_site_names,
        body_contacts=layout.body_contact_bodies,
    )


def _reach(rig: Rig) -> np.ndarray:
    """Per dof, the lever of the body's weight about its joint, m: in the rest pose, the
    larger of the farthest point of the joint's subtree (joints and tips; that end may bear the
    body) and the whole-body CoM (the rest of the body is an inverted pendulum on it)."""
    kin = rig.fk()
    com = rig.com()
    pts = np.concatenate([kin.positions, kin.tips], 0)
    owner = np.concatenate([np.arange(rig.n_joints)] * 2)
    out = np.zeros(rig.n_dof)
    for d, i in enumerate(rig.dof_joint):
        mask = rig.ancestor_matrix[i][owner] > 0
        far = np.linalg.norm(pts[mask] - kin.positions[i], axis=-1).max()
        out[d] = max(far, float(np.linalg.norm(com - kin.positions[i])))
    return out


@functools.lru_cache(maxsize=32)
def _cached(rig: Rig, opt: EngineOptions) -> EngineModel:
    return build_model(rig, **{f: getattr(opt, f) for f in opt.__dataclass_fields__})


def engine_model(rig: Rig, **options: Any) -> EngineModel:
    """The engine model of ``rig``, built once per rig and option set (an LRU cache of 32,
    keyed by the frozen rig's value and the :class:`EngineOptions`).

    Treat the returned model as read-only: it is shared. Parameters as :func:`build_model`.

    >>> import jumplab as jl
    >>> rig = jl.humanoid_2d()
    >>> engine_model(rig) is engine_model(rig)
    True
    """
    return _cached(rig, EngineOptions(**options))
