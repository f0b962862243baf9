"""The skeleton: a typed tree of joints, with batched forward kinematics and centre of mass.

A :class:`Joint` holds what the seed's rig stores per joint (position offset, rotation, scale
and the mass of the limb it drives) plus hinge axes and limits. A :class:`Rig` is a validated
tree of joints (root first, parents before children) with muscles, ground contacts and legs.

Conventions (design notes, section 2): SI units, y up; 2D is the sagittal plane (x forward,
y up), 3D adds z to the character's right. Every hinge angle is a **flexion angle: 0 when the
limb is straight (the standing pose), positive as it bends**. In 2D every axis is ±z; the sign
of each axis is chosen so that positive is flexion.

Forward kinematics of joint ``j`` with parent ``p``::

    R_j = R_p · R_rest_j · Π_d R(axis_d, q_d)          (world rotation)
    x_j = x_p + S_p R_p offset_j                       (world position)

where ``S_p`` is the product of the ``scale`` of ``p`` and its ancestors. The root (pelvis)
sits at ``root_position`` with ``R_parent = R(root_rotation)``: a 2D angle about +z or a 3D
rotation vector. A pose is ``(angles (..., n_dof), root_position (..., dim),
root_rotation (...,) or (..., 3))``; every method takes any leading batch shape.

>>> import numpy as np
>>> leg = Rig((
...     Joint("hip", None, (0.0, 1.0), mass=1.0, dofs=((0, 0, 1),)),
...     Joint("knee", "hip", (0.0, -0.5), mass=1.0, dofs=((0, 0, -1),), tip=(0.0, -0.5)),
... ))
>>> kin = leg.fk(np.array([[0.0, 0.0], [np.pi / 2, 0.0]]))
>>> kin.positions[1].round(6).tolist()        # hip flexed 90°: the knee swings forward
[[0.0, 1.0], [0.5, 1.0]]
"""

from __future__ import annotations

import json
import math
from collections.abc import Mapping
from dataclasses import dataclass, replace
from functools import cached_property
from pathlib import Path
from typing import Any, NamedTuple

import numpy as np

from .errors import JumpLabError, RigError
from .muscles import Muscle, MuscleTable

__all__ = [
    "Joint",
    "Contact",
    "Leg",
    "Rig",
    "Pose",
    "Kinematics",
    "rotvec_to_matrix",
    "axis_angle_matrix",
    "rotation_2d",
]

_DEFAULT_LABELS = ("flex", "abd", "rot")


def _floats(value: Any, field: str) -> tuple[float, ...]:
    try:
        arr = np.asarray(value, dtype=float)
    except (TypeError, ValueError) as exc:
        raise RigError(field, f"expected a vector of numbers, got {value!r}") from exc
    if arr.ndim > 1:
        raise RigError(field, f"expected a flat vector, got shape {arr.shape}")
    return tuple(float(v) for v in arr.reshape(-1))


def _rows(value: Any, field: str) -> tuple[tuple[float, ...], ...]:
    try:
        rows = [tuple(float(v) for v in np.asarray(r, dtype=float).reshape(-1)) for r in value]
    except (TypeError, ValueError) as exc:
        raise RigError(field, f"expected a sequence of vectors, got {value!r}") from exc
    return tuple(rows)


def _inertia(value: Any, dim: int, field: str) -> float | tuple[tuple[float, ...], ...]:
    """Validate a limb inertia: a scalar >= 0 in 2D, a symmetric positive-definite (or zero)
    3x3 tensor in 3D (a scalar there means that value on every axis)."""
    try:
        arr = np.asarray(value, dtype=float)
    except (TypeError, ValueError) as exc:
        raise RigError(field, f"expected a number or a 3x3 tensor, got {value!r}") from exc
    if not np.all(np.isfinite(arr)):
        raise RigError(field, f"inertia must be finite, got {value!r}")
    if dim == 2:
        if arr.size != 1:
            raise RigError(field, f"a 2D limb's inertia is one number (about z), got {value!r}")
        val = float(arr.reshape(-1)[0])
        if val < 0:
            raise RigError(field, f"inertia must be >= 0 kg m^2, got {val}")
        return val
    if arr.ndim == 0:
        arr = np.eye(3) * float(arr)
    if arr.shape != (3, 3):
        raise RigError(field, f"a 3D limb's inertia is a 3x3 tensor, got shape {arr.shape}")
    if not np.allclose(arr, arr.T, rtol=0, atol=1e-12 * max(1.0, np.abs(arr).max())):
        raise RigError(field, f"inertia tensor must be symmetric, got {arr.tolist()}")
    if np.any(arr != 0):
        low = float(np.linalg.eigvalsh(arr).min())
        if not low > 0:
            raise RigError(
                field, f"inertia tensor must be positive-definite, smallest eigenvalue {low:.3g}"
            )
    return tuple(tuple(float(v) for v in row) for row in arr)


@dataclass(frozen=True)
class Joint:
    """One joint of the tree, driving the limb that hangs from it.

    Parameters
    ----------
    name : str
        Unique joint name.
    parent : str or None
        Name of the parent joint; None for the root.
    offset : sequence of float, shape (dim,)
        Position of this joint in its parent's frame, metres (for the root: its rest
        position in the world).
    mass : float
        Mass of the limb this joint drives, kg (> 0).
    com : sequence of float, shape (dim,)
        Centre of mass of that limb in this joint's frame, metres (default: the joint).
    dofs : sequence of axes, each shape (3,)
        Hinge axes in this joint's frame, applied in order ``R(a_0, q_0) R(a_1, q_1) ...``.
        In 2D every axis is (0, 0, ±1). Signs are chosen so a **positive angle is flexion**
        and 0 is the straight, standing limb.
    limits : sequence of (low, high), shape (n_dof, 2)
        Angle limits in rad (default ±π).
    rotation : sequence of float
        Rest rotation before the dofs: ``()`` for none, ``(angle,)`` in 2D, a rotation vector
        ``(3,)`` in 3D.
    scale : float
        Uniform scale of this joint's frame (multiplies its children's offsets, its com and
        tip, and cumulates down the tree).
    tip : sequence of float, shape (dim,)
        Far end of the limb in this joint's frame (for leaf limbs: toe tip, head top, hand).
    dof_labels : sequence of str
        Short label per dof (default ``flex``, ``abd``, ``rot``); the rig names dof
        ``d`` of joint ``j`` as ``"j.label"``.
    inertia : float or sequence, shape () in 2D, (3, 3) in 3D
        The limb's moment of inertia about its own centre of mass, kg m², in this joint's
        frame: in 2D a scalar about the flexion axis z, in 3D a symmetric 3x3 tensor.
        Default 0: a point mass at ``com`` (kinematics and balance need no more; the physics
        engine refuses it). Negative, NaN or (3D) non positive-definite raises
        :class:`RigError`. It is not multiplied by ``scale``.
    """

    name: str
    parent: str | None
    offset: tuple[float, ...]
    mass: float
    com: tuple[float, ...] = ()
    dofs: tuple[tuple[float, ...], ...] = ()
    limits: tuple[tuple[float, ...], ...] = ()
    rotation: tuple[float, ...] = ()
    scale: float = 1.0
    tip: tuple[float, ...] = ()
    dof_labels: tuple[str, ...] = ()
    inertia: Any = 0.0

    def __post_init__(self) -> None:
        f = f"joints[{self.name!r}]"
        s = object.__setattr__
        s(self, "name", str(self.name))
        s(self, "parent", None if self.parent is None else str(self.parent))
        s(self, "offset", _floats(self.offset, f + ".offset"))
        dim = len(self.offset)
        try:
            s(self, "mass", float(self.mass))
            s(self, "scale", float(self.scale))
        except (TypeError, ValueError) as exc:
            raise RigError(f + ".mass", f"expected numbers, got {self.mass!r}") from exc
        com = _floats(self.com, f + ".com")
        s(self, "com", com if com else (0.0,) * dim)
        tip = _floats(self.tip, f + ".tip")
        s(self, "tip", tip if tip else (0.0,) * dim)
        s(self, "rotation", _floats(self.rotation, f + ".rotation"))
        dofs = _rows(self.dofs, f + ".dofs")
        s(self, "dofs", dofs)
        limits = _rows(self.limits, f + ".limits")
        s(self, "limits", limits if limits else ((-math.pi, math.pi),) * len(dofs))
        labels = tuple(str(v) for v in self.dof_labels)
        if not labels:
            labels = tuple(
                _DEFAULT_LABELS[i] if i < len(_DEFAULT_LABELS) else f"dof{i}"
                for i in range(len(dofs))
            )
        s(self, "dof_labels", labels)
        s(self, "inertia", _inertia(self.inertia, dim, f + ".inertia"))

    @property
    def inertia_matrix(self) -> np.ndarray:
        """The inertia about the limb's CoM as an array: shape () in 2D, (3, 3) in 3D."""
        return np.array(self.inertia, dtype=float)

    @property
    def n_dof(self) -> int:
        """Number of hinge axes."""
        return len(self.dofs)

    def to_dict(self) -> dict:
        """Plain-JSON form of the joint."""
        return {
            "name": self.name,
            "parent": self.parent,
            "offset": list(self.offset),
            "mass": self.mass,
            "com": list(self.com),
            "dofs": [list(a) for a in self.dofs],
            "limits": [list(lim) for lim in self.limits],
            "rotation": list(self.rotation),
            "scale": self.scale,
            "tip": list(self.tip),
            "dof_labels": list(self.dof_labels),
            "inertia": self.inertia if isinstance(self.inertia, float)
            else [list(row) for row in self.inertia],
        }


@dataclass(frozen=True)
class Contact:
    """A ground-contact point fixed to a joint's frame (heel, toe tip, foot edges).

    Parameters
    ----------
    joint : str
        Joint whose frame holds the point.
    point : sequence of float, shape (dim,)
        The point in that frame, metres.
    foot : str
        Which foot it belongs to (``"l"`` or ``"r"``).
    name : str
        Label, e.g. ``"heel_l"``.
    """

    joint: str
    point: tuple[float, ...]
    foot: str
    name: str = ""

    def __post_init__(self) -> None:
        object.__setattr__(self, "point", _floats(self.point, f"contacts[{self.name!r}].point"))

    def to_dict(self) -> dict:
        return {"joint": self.joint, "point": list(self.point), "foot": self.foot,
                "name": self.name}


@dataclass(frozen=True)
class Leg:
    """The joint names of one leg, hip to toe; ``side`` is ``"l"`` or ``"r"``."""

    side: str
    hip: str
    knee: str
    ankle: str
    toe: str

    def to_dict(self) -> dict:
        return {"side": self.side, "hip": self.hip, "knee": self.knee, "ankle": self.ankle,
                "toe": self.toe}


class Pose(NamedTuple):
    """A pose: ``angles (n_dof,)``, ``root_position (dim,)``, ``root_rotation`` (2D: scalar
    angle about +z; 3D: rotation vector (3,)); batched poses add leading axes."""

    angles: np.ndarray
    root_position: np.ndarray
    root_rotation: np.ndarray


class Kinematics(NamedTuple):
    """Forward kinematics of a batch of poses.

    Attributes
    ----------
    positions : ndarray, shape (..., n_joints, dim)
        World position of every joint, in ``rig.names`` order.
    rotations : ndarray, shape (..., n_joints, dim, dim)
        World rotation matrix of every joint's frame.
    tips : ndarray, shape (..., n_joints, dim)
        World position of every joint's limb tip (the joint itself where ``tip`` is zero).
    """

    positions: np.ndarray
    rotations: np.ndarray
    tips: np.ndarray


def rotation_2d(angle) -> np.ndarray:
    """Rotation matrices about +z in the plane, shape ``(..., 2, 2)``.

    >>> rotation_2d(np.pi / 2).round(6).tolist()
    [[0.0, -1.0], [1.0, 0.0]]
    """
    a = np.asarray(angle, dtype=float)
    c, s = np.cos(a), np.sin(a)
    out = np.empty(a.shape + (2, 2))
    out[..., 0, 0] = c
    out[..., 0, 1] = -s
    out[..., 1, 0] = s
    out[..., 1, 1] = c
    return out


def _skew(v: np.ndarray) -> np.ndarray:
    z = np.zeros(v.shape[:-1])
    x, y, w = v[..., 0], v[..., 1], v[..., 2]
    return np.stack(
        [np.stack([z, -w, y], -1), np.stack([w, z, -x], -1), np.stack([-y, x, z], -1)], -2
    )


def axis_angle_matrix(axis, angle) -> np.ndarray:
    """Rotation matrices about a unit ``axis`` (3,) or (..., 3) by ``angle`` (...), Rodrigues.

    ``R = I + sin q K + (1 - cos q) K²`` with ``K`` the cross-product matrix of the axis.

    >>> axis_angle_matrix([0, 0, 1], np.pi / 2).round(6)[:2, :2].tolist()
    [[0.0, -1.0], [1.0, 0.0]]
    """
    k = _skew(np.asarray(axis, dtype=float))
    q = np.asarray(angle, dtype=float)[..., None, None]
    return np.eye(3) + np.sin(q) * k + (1.0 - np.cos(q)) * (k @ k)


def rotvec_to_matrix(rotvec) -> np.ndarray:
    """Rotation matrices from rotation vectors (axis × angle), shape (..., 3) → (..., 3, 3).

    Finite at the zero vector (series for small angles).

    >>> rotvec_to_matrix([0.0, 0.0, 0.0]).tolist() == np.eye(3).tolist()
    True
    """
    v = np.asarray(rotvec, dtype=float)
    th2 = np.sum(v * v, axis=-1)
    th = np.sqrt(th2)
    small = th < 1e-4
    safe = np.where(small, 1.0, th)
    a = np.where(small, 1.0 - th2 / 6.0, np.sin(safe) / safe)
    b = np.where(small, 0.5 - th2 / 24.0, (1.0 - np.cos(safe)) / (safe * safe))
    k = _skew(v)
    return np.eye(3) + a[..., None, None] * k + b[..., None, None] * (k @ k)


def _toposort(joints: tuple[Joint, ...]) -> tuple[Joint, ...]:
    if not joints:
        raise RigError("joints", "a rig needs at least one joint, got none")
    names = [j.name for j in joints]
    seen: set[str] = set()
    for j in joints:
        if j.name in seen:
            raise RigError(f"joints[{j.name!r}].name", f"duplicate joint name {j.name!r}")
        seen.add(j.name)
    roots = [j for j in joints if j.parent is None]
    if not roots:
        raise RigError("joints", "no root joint (every joint has a parent): the tree has a cycle")
    if len(roots) > 1:
        raise RigError(
            f"joints[{roots[1].name!r}].parent",
            f"more than one root: {[r.name for r in roots]} have no parent",
        )
    for j in joints:
        if j.parent is not None and j.parent not in seen:
            raise RigError(
                f"joints[{j.name!r}].parent", f"unknown parent {j.parent!r} (joints: {names})"
            )
        if j.parent == j.name:
            raise RigError(f"joints[{j.name!r}].parent", "a joint cannot be its own parent")
    children: dict[str, list[Joint]] = {}
    for j in joints:
        if j.parent is not None:
            children.setdefault(j.parent, []).append(j)
    order: list[Joint] = []
    placed: set[str] = set()
    stack = [roots[0]]
    while stack:  # depth first, children in the order given
        j = stack.pop()
        order.append(j)
        placed.add(j.name)
        stack.extend(reversed(children.get(j.name, [])))
    if len(order) != len(joints):
        lost = [j.name for j in joints if j.name not in placed]
        raise RigError(f"joints[{lost[0]!r}].parent", f"joints {lost} form a cycle")
    return tuple(order)


@dataclass(frozen=True)
class Rig:
    """A validated tree of joints with muscles, ground contacts and legs.

    Parameters
    ----------
    joints : sequence of Joint
        Any order; stored root first with parents before children (depth first, siblings in
        the order given).
    muscles : sequence of Muscle
    contacts : sequence of Contact
        Ground-contact points of the feet (heel and toe tip; in 3D inner and outer edges).
    legs : sequence of Leg
    name : str

    Raises
    ------
    RigError
        Naming the bad field: a cycle, unknown or missing parent, more than one root, a
        duplicate name, a non-positive or NaN mass, a zero-length limb, inverted limits,
        a wrong dimension, a muscle on unknown joints, ``k <= 0``.
    """

    joints: tuple[Joint, ...]
    muscles: tuple[Muscle, ...] = ()
    contacts: tuple[Contact, ...] = ()
    legs: tuple[Leg, ...] = ()
    name: str = "rig"

    def __post_init__(self) -> None:
        joints = tuple(self.joints)
        for j in joints:
            if not isinstance(j, Joint):
                raise RigError("joints", f"expected Joint objects, got {type(j).__name__}")
        object.__setattr__(self, "joints", _toposort(joints))
        object.__setattr__(self, "muscles", tuple(self.muscles))
        object.__setattr__(self, "contacts", tuple(self.contacts))
        object.__setattr__(self, "legs", tuple(self.legs))
        self._validate()

    # ------------------------------------------------------------------ validation
    def _validate(self) -> None:
        dim = len(self.joints[0].offset)
        if dim not in (2, 3):
            raise RigError(
                f"joints[{self.joints[0].name!r}].offset",
                f"dimension must be 2 or 3, got {dim}",
            )
        has_child = {j.parent for j in self.joints}
        for j in self.joints:
            f = f"joints[{j.name!r}]"
            for attr in ("offset", "com", "tip"):
                v = getattr(j, attr)
                if len(v) != dim:
                    raise RigError(f"{f}.{attr}", f"must have {dim} components, got {len(v)}")
                if not all(math.isfinite(x) for x in v):
                    raise RigError(f"{f}.{attr}", f"must be finite, got {v}")
            if not (math.isfinite(j.mass) and j.mass > 0):
                raise RigError(f"{f}.mass", f"mass must be a positive number of kg, got {j.mass}")
            if not (math.isfinite(j.scale) and j.scale > 0):
                raise RigError(f"{f}.scale", f"scale must be positive, got {j.scale}")
            want_rot = (0, 1) if dim == 2 else (0, 3)
            if len(j.rotation) not in want_rot:
                raise RigError(
                    f"{f}.rotation",
                    f"rest rotation must have {want_rot[1]} components in {dim}D (or none), "
                    f"got {len(j.rotation)}",
                )
            for d, ax in enumerate(j.dofs):
                if len(ax) != 3:
                    raise RigError(f"{f}.dofs[{d}]", f"axis must have 3 components, got {len(ax)}")
                norm = math.sqrt(sum(a * a for a in ax))
                if not (math.isfinite(norm) and abs(norm - 1.0) < 1e-9):
                    raise RigError(f"{f}.dofs[{d}]", f"axis must be a unit vector, got {ax}")
                if dim == 2 and not (abs(ax[0]) < 1e-12 and abs(ax[1]) < 1e-12):
                    raise RigError(f"{f}.dofs[{d}]", f"2D hinge axes must be ±z, got {ax}")
            if len(j.limits) != len(j.dofs):
                raise RigError(
                    f"{f}.limits", f"need one (low, high) per dof: {len(j.dofs)}, got "
                    f"{len(j.limits)}"
                )
            for d, lim in enumerate(j.limits):
                if len(lim) != 2 or not all(math.isfinite(x) for x in lim):
                    raise RigError(f"{f}.limits[{d}]", f"must be finite (low, high), got {lim}")
                if lim[0] > lim[1]:
                    raise RigError(
                        f"{f}.limits[{d}]", f"inverted limits: low {lim[0]} > high {lim[1]}"
                    )
            if len(j.dof_labels) != len(j.dofs) or len(set(j.dof_labels)) != len(j.dofs):
                raise RigError(f"{f}.dof_labels", f"need {len(j.dofs)} distinct labels")
            if j.name not in has_child and not any(abs(x) > 0 for x in j.tip):
                raise RigError(
                    f"{f}.tip", "zero-length limb: a leaf joint needs a non-zero tip"
                )
        for j in self.joints:
            if j.name in has_child:
                kids = [c for c in self.joints if c.parent == j.name]
                if not any(abs(x) > 0 for c in kids for x in c.offset) and not any(
                    abs(x) > 0 for x in j.tip
                ):
                    raise RigError(
                        f"joints[{j.name!r}].offset",
                        "zero-length limb: every child offset and the tip are zero",
                    )
        names = set(self.names)
        seen: set[str] = set()
        for i, m in enumerate(self.muscles):
            f = f"muscles[{i}]"
            if not isinstance(m, Muscle):
                raise RigError(f, f"expected a Muscle, got {type(m).__name__}")
            if m.name in seen:
                raise RigError(f"{f}.name", f"duplicate muscle name {m.name!r}")
            seen.add(m.name)
            if len(m.joints) != 3:
                raise RigError(f"{f}.joints", f"a muscle spans 3 joints, got {m.joints}")
            for jn in m.joints:
                if jn not in names:
                    raise RigError(f"{f}.joints", f"unknown joint {jn!r}")
            nb = self.joint(m.joints[1]).n_dof
            if not 0 <= m.dof < nb:
                raise RigError(
                    f"{f}.dof", f"joint {m.joints[1]!r} has {nb} dofs, got dof {m.dof}"
                )
            for attr in ("k", "r1", "r2"):
                v = getattr(m, attr)
                if not (math.isfinite(v) and v > 0):
                    raise RigError(f"{f}.{attr}", f"must be positive, got {v}")
            if not (math.isfinite(m.rest_length) and m.rest_length >= 0):
                raise RigError(f"{f}.rest_length", f"must be >= 0, got {m.rest_length}")
            if not math.isfinite(m.theta0):
                raise RigError(f"{f}.theta0", f"must be finite, got {m.theta0}")
        for i, c in enumerate(self.contacts):
            if c.joint not in names:
                raise RigError(f"contacts[{i}].joint", f"unknown joint {c.joint!r}")
            if len(c.point) != dim:
                raise RigError(f"contacts[{i}].point", f"must have {dim} components")
        for i, leg in enumerate(self.legs):
            for attr in ("hip", "knee", "ankle", "toe"):
                if getattr(leg, attr) not in names:
                    raise RigError(f"legs[{i}].{attr}", f"unknown joint {getattr(leg, attr)!r}")

    # ------------------------------------------------------------------ bookkeeping
    @property
    def dim(self) -> int:
        """2 (sagittal plane) or 3."""
        return len(self.joints[0].offset)

    @cached_property
    def names(self) -> tuple[str, ...]:
        """Joint names, root first."""
        return tuple(j.name for j in self.joints)

    @cached_property
    def _index(self) -> dict[str, int]:
        return {n: i for i, n in enumerate(self.names)}

    @property
    def n_joints(self) -> int:
        return len(self.joints)

    @property
    def root(self) -> Joint:
        return self.joints[0]

    def index(self, name: str) -> int:
        """Index of the joint called ``name`` in :attr:`names`."""
        try:
            return self._index[name]
        except KeyError:
            raise JumpLabError(f"unknown joint {name!r}; joints are {list(self.names)}") from None

    def joint(self, name: str) -> Joint:
        """The :class:`Joint` called ``name``."""
        return self.joints[self.index(name)]

    @cached_property
    def parent_index(self) -> np.ndarray:
        """Index of each joint's parent, shape (n_joints,), -1 for the root."""
        return np.array(
            [-1 if j.parent is None else self._index[j.parent] for j in self.joints], dtype=int
        )

    def children(self, name: str) -> tuple[str, ...]:
        """Names of the joints whose parent is ``name``."""
        self.index(name)
        return tuple(j.name for j in self.joints if j.parent == name)

    @cached_property
    def n_dof(self) -> int:
        """Total number of hinge angles."""
        return sum(j.n_dof for j in self.joints)

    @cached_property
    def dof_names(self) -> tuple[str, ...]:
        """``"joint.label"`` per dof, in angle-vector order (joints root first)."""
        return tuple(f"{j.name}.{lab}" for j in self.joints for lab in j.dof_labels)

    @cached_property
    def dof_joint(self) -> np.ndarray:
        """Joint index of each dof, shape (n_dof,)."""
        return np.array([i for i, j in enumerate(self.joints) for _ in j.dofs], dtype=int)

    @cached_property
    def dof_start(self) -> np.ndarray:
        """Index of each joint's first dof, shape (n_joints,) (next joint's start if none)."""
        return np.cumsum([0] + [j.n_dof for j in self.joints])[:-1].astype(int)

    def dof_index(self, name: str) -> int:
        """Index of a dof in the angle vector.

        ``name`` is ``"joint.label"`` (e.g. ``"hip_l.abd"``) or a joint name, which means that
        joint's first dof (its flexion), so ``rig.dof_index("knee_l")`` works in 2D and 3D.
        """
        if name in self._dof_lookup:
            return self._dof_lookup[name]
        raise JumpLabError(f"unknown dof {name!r}; dofs are {list(self.dof_names)}")

    @cached_property
    def _dof_lookup(self) -> dict[str, int]:
        out = {n: i for i, n in enumerate(self.dof_names)}
        for j, start in zip(self.joints, self.dof_start, strict=True):
            if j.n_dof:
                out.setdefault(j.name, int(start))
        return out

    @cached_property
    def limits(self) -> np.ndarray:
        """Angle limits, shape (n_dof, 2), rad (low, high)."""
        rows = [lim for j in self.joints for lim in j.limits]
        return np.array(rows, dtype=float).reshape(-1, 2)

    @cached_property
    def axes(self) -> np.ndarray:
        """Hinge axis of each dof in its joint's frame, shape (n_dof, 3)."""
        rows = [ax for j in self.joints for ax in j.dofs]
        return np.array(rows, dtype=float).reshape(-1, 3)

    @cached_property
    def masses(self) -> np.ndarray:
        """Limb masses, shape (n_joints,), kg."""
        return np.array([j.mass for j in self.joints])

    @cached_property
    def inertias(self) -> np.ndarray:
        """Limb inertias about their own CoMs in their joints' frames, kg m²: shape
        (n_joints,) in 2D (about z), (n_joints, 3, 3) in 3D (see :class:`Joint`)."""
        return np.array([j.inertia for j in self.joints], dtype=float)

    @property
    def mass(self) -> float:
        """Total body mass, kg."""
        return float(self.masses.sum())

    @cached_property
    def _offsets(self) -> np.ndarray:
        return np.array([j.offset for j in self.joints])

    @cached_property
    def _coms(self) -> np.ndarray:
        return np.array([j.com for j in self.joints])

    @cached_property
    def _tips(self) -> np.ndarray:
        return np.array([j.tip for j in self.joints])

    @cached_property
    def _cum_scale(self) -> np.ndarray:
        s = np.ones(self.n_joints)
        for i, j in enumerate(self.joints):
            p = self.parent_index[i]
            s[i] = j.scale * (s[p] if p >= 0 else 1.0)
        return s

    @cached_property
    def _parent_scale(self) -> np.ndarray:
        p = self.parent_index
        return np.where(p >= 0, self._cum_scale[np.maximum(p, 0)], 1.0)

    @cached_property
    def _ancestors(self) -> np.ndarray:
        """A[i, j] = 1 when joint i is joint j or one of its ancestors."""
        n = self.n_joints
        a = np.zeros((n, n))
        for j in range(n):
            i = j
            while i >= 0:
                a[i, j] = 1.0
                i = self.parent_index[i]
        return a

    @property
    def ancestor_matrix(self) -> np.ndarray:
        """``A[i, j] = 1.0`` when joint ``i`` is joint ``j`` or one of its ancestors,
        shape (n_joints, n_joints)."""
        return self._ancestors

    def subtree(self, name: str) -> np.ndarray:
        """Mask of joint ``name`` and every joint below it, shape (n_joints,) bool.

        >>> import jumplab as jl
        >>> rig = jl.humanoid_2d()
        >>> [n for n, m in zip(rig.names, rig.subtree("knee_l")) if m]
        ['knee_l', 'ankle_l', 'toe_l']
        """
        return self._ancestors[self.index(name)] > 0

    @cached_property
    def feet(self) -> np.ndarray:
        """Mask of the joints in the feet (each leg's ankle and every joint below it),
        shape (n_joints,) bool: what stands on the floor; the rest is what a fall lands on.

        >>> import jumplab as jl
        >>> rig = jl.humanoid_2d()
        >>> [n for n, m in zip(rig.names, rig.feet) if m]
        ['ankle_l', 'toe_l', 'ankle_r', 'toe_r']
        """
        feet = np.zeros(self.n_joints, dtype=bool)
        for leg in self.legs:
            feet |= self.subtree(leg.ankle)
        feet.setflags(write=False)
        return feet

    @cached_property
    def _contact_arrays(self) -> tuple[np.ndarray, np.ndarray]:
        idx = np.array([self._index[c.joint] for c in self.contacts], dtype=int)
        pts = np.array([c.point for c in self.contacts], dtype=float).reshape(-1, self.dim)
        return idx, pts

    @cached_property
    def muscle_table(self) -> MuscleTable:
        """The muscles as arrays (see :class:`jumplab.muscles.MuscleTable`)."""
        ms = self.muscles
        dof = np.array(
            [int(self.dof_start[self._index[m.joints[1]]]) + m.dof for m in ms], dtype=int
        )

        def col(a: str) -> np.ndarray:
            return np.array([getattr(m, a) for m in ms], dtype=float)

        return MuscleTable(dof, col("r1"), col("r2"), col("k"), col("rest_length"),
                           col("theta0"))

    @property
    def contact_feet(self) -> tuple[str, ...]:
        """Foot tag of each contact."""
        return tuple(c.foot for c in self.contacts)

    def leg(self, side: str) -> Leg:
        """The :class:`Leg` on ``side`` (``"l"`` or ``"r"``)."""
        for leg in self.legs:
            if leg.side == side:
                return leg
        raise JumpLabError(f"rig has no leg on side {side!r}; sides are "
                           f"{[g.side for g in self.legs]}")

    # ------------------------------------------------------------------ poses
    def rest_pose(self) -> Pose:
        """The standing rest pose: all angles 0, root at its rest offset, no root rotation."""
        rr = np.zeros(()) if self.dim == 2 else np.zeros(3)
        return Pose(np.zeros(self.n_dof), np.array(self.root.offset), rr)

    def _prepare(self, angles, root_position, root_rotation):
        if angles is None:
            angles = np.zeros(self.n_dof)
        q = np.asarray(angles, dtype=float)
        if q.ndim == 0 or q.shape[-1] != self.n_dof:
            raise JumpLabError(
                f"angles must have shape (..., {self.n_dof}) for this rig, got {q.shape}"
            )
        rp = np.asarray(self.root.offset if root_position is None else root_position, float)
        if rp.ndim == 0 or rp.shape[-1] != self.dim:
            raise JumpLabError(f"root_position must have shape (..., {self.dim}), got {rp.shape}")
        if root_rotation is None:
            rr = np.zeros(() if self.dim == 2 else (3,))
        else:
            rr = np.asarray(root_rotation, dtype=float)
        if self.dim == 3 and (rr.ndim == 0 or rr.shape[-1] != 3):
            raise JumpLabError(f"3D root_rotation is a rotation vector (..., 3), got {rr.shape}")
        rr_batch = rr.shape if self.dim == 2 else rr.shape[:-1]
        try:
            batch = np.broadcast_shapes(q.shape[:-1], rp.shape[:-1], rr_batch)
        except ValueError as exc:
            raise JumpLabError(
                f"pose batch shapes do not broadcast: angles {q.shape}, root_position "
                f"{rp.shape}, root_rotation {rr.shape}"
            ) from exc
        for label, arr in (("angles", q), ("root_position", rp), ("root_rotation", rr)):
            if not np.all(np.isfinite(arr)):
                raise JumpLabError(f"{label} must be finite, got NaN or inf")
        n = int(np.prod(batch, dtype=int))
        q = np.broadcast_to(q, batch + (self.n_dof,)).reshape(n, self.n_dof)
        rp = np.broadcast_to(rp, batch + (self.dim,)).reshape(n, self.dim)
        rr = np.broadcast_to(rr, batch + rr.shape[len(rr_batch):]).reshape((n,) + rr.shape[
            len(rr_batch):])
        return batch, q, rp, rr

    @cached_property
    def _angle_map(self) -> tuple[np.ndarray, np.ndarray]:
        """2D: world angle = angles @ W + rest @ Anc (+ root rotation)."""
        n = self.n_joints
        a = np.zeros((self.n_dof, n))
        a[np.arange(self.n_dof), self.dof_joint] = self.axes[:, 2]
        rest = np.array([j.rotation[0] if j.rotation else 0.0 for j in self.joints])
        return a @ self._ancestors, rest @ self._ancestors

    def _core(self, q, rp, rr):
        """Flat-batch FK. 2D returns (positions (B,n,2), world angles (B,n));
        3D returns (positions (B,n,3), rotations (B,n,3,3))."""
        if self.dim == 2:
            w, rest = self._angle_map
            phi = q @ w + rest + rr[:, None]
            e = np.exp(1j * phi)
            p = self.parent_index
            off = (self._offsets[:, 0] + 1j * self._offsets[:, 1]) * self._parent_scale
            terms = e[:, np.maximum(p, 0)] * off
            terms[:, 0] = rp[:, 0] + 1j * rp[:, 1]
            z = terms @ self._ancestors
            return np.stack([z.real, z.imag], -1), phi
        b = q.shape[0]
        n = self.n_joints
        pos = np.empty((n, b, 3))
        rot = np.empty((n, b, 3, 3))
        rroot = rotvec_to_matrix(rr)
        start = self.dof_start
        for i, j in enumerate(self.joints):
            p = self.parent_index[i]
            r = rroot if p < 0 else rot[p]
            if p < 0:
                pos[i] = rp
            else:
                pos[i] = pos[p] + r @ (self._parent_scale[i] * self._offsets[i])
            if j.rotation:
                r = r @ rotvec_to_matrix(np.array(j.rotation))
            for d in range(j.n_dof):
                k1, k2 = self._axis_k[start[i] + d]
                qd = q[:, start[i] + d]
                flat = r.reshape(-1, 3)
                r = (r + np.sin(qd)[:, None, None] * (flat @ k1).reshape(b, 3, 3)
                     + (1.0 - np.cos(qd))[:, None, None] * (flat @ k2).reshape(b, 3, 3))
            rot[i] = r
        return pos, rot

    @cached_property
    def _axis_k(self) -> list[tuple[np.ndarray, np.ndarray]]:
        out = []
        for ax in self.axes:
            k = _skew(ax)
            out.append((k, k @ k))
        return out

    def fk(self, angles=None, root_position=None, root_rotation=None) -> Kinematics:
        """Forward kinematics of a batch of poses.

        Parameters
        ----------
        angles : array_like, shape (..., n_dof)
            Joint angles in :attr:`dof_names` order, rad: 0 straight, positive flexion.
            Default: the rest pose.
        root_position : array_like, shape (..., dim)
            World position of the root joint (pelvis), m. Default: its rest offset.
        root_rotation : array_like, shape (...,) in 2D or (..., 3) in 3D
            Root rotation: angle about +z (2D) or rotation vector (3D). Default: none.

        Returns
        -------
        Kinematics
            ``positions (..., n_joints, dim)``, ``rotations (..., n_joints, dim, dim)``,
            ``tips (..., n_joints, dim)``.
        """
        batch, q, rp, rr = self._prepare(angles, root_position, root_rotation)
        pos, r = self._core(q, rp, rr)
        tips = self._local_points(pos, r, np.arange(self.n_joints), self._tips)
        if self.dim == 2:
            rot = rotation_2d(r)
        else:
            pos, rot = pos.transpose(1, 0, 2), r.transpose(1, 0, 2, 3)
        n, d = self.n_joints, self.dim
        return Kinematics(
            pos.reshape(batch + (n, d)),
            rot.reshape(batch + (n, d, d)),
            tips.reshape(batch + (n, d)),
        )

    def _local_points(self, pos, r, idx, pts):
        """World positions ``(B, k, dim)`` of points ``pts (k, dim)`` fixed in joints ``idx``.

        ``pos``/``r`` come from :meth:`_core` (2D: (B, n, 2) and angles (B, n); 3D joint-major
        (n, B, 3) and (n, B, 3, 3)).
        """
        pts = pts * self._cum_scale[idx][:, None]
        if self.dim == 2:
            e = np.exp(1j * r[:, idx])
            z = e * (pts[:, 0] + 1j * pts[:, 1])
            return pos[:, idx] + np.stack([z.real, z.imag], -1)
        rk = r[idx]  # (k, B, 3, 3)
        p = pts[:, None, None, :]
        out = pos[idx] + rk[..., 0] * p[..., 0] + rk[..., 1] * p[..., 1] + rk[..., 2] * p[..., 2]
        return out.transpose(1, 0, 2)

    def segment_coms(self, angles=None, root_position=None, root_rotation=None) -> np.ndarray:
        """World centre of mass of every limb, shape (..., n_joints, dim)."""
        batch, q, rp, rr = self._prepare(angles, root_position, root_rotation)
        pos, r = self._core(q, rp, rr)
        idx = np.arange(self.n_joints)
        c = self._local_points(pos, r, idx, self._coms)
        return c.reshape(batch + (self.n_joints, self.dim))

    def com(self, angles=None, root_position=None, root_rotation=None) -> np.ndarray:
        """Whole-body centre of mass, shape (..., dim), m: ``Σ m_i c_i / Σ m_i``.

        Same arguments as :meth:`fk`.

        >>> import jumplab as jl
        >>> rig = jl.humanoid_2d()
        >>> bool(0.5 < rig.com()[1] / rig.height < 0.6)
        True
        """
        c = self.segment_coms(angles, root_position, root_rotation)
        return np.einsum("...nd,n->...d", c, self.masses / self.mass)

    def contact_points(self, angles=None, root_position=None, root_rotation=None) -> np.ndarray:
        """World position of every ground contact, shape (..., n_contacts, dim).

        Same arguments as :meth:`fk`; order is :attr:`contacts`.
        """
        batch, q, rp, rr = self._prepare(angles, root_position, root_rotation)
        pos, r = self._core(q, rp, rr)
        idx, pts = self._contact_arrays
        c = self._local_points(pos, r, idx, pts)
        return c.reshape(batch + (len(self.contacts), self.dim))

    @cached_property
    def height(self) -> float:
        """Standing height: top of the highest joint or tip above the lowest contact, m."""
        kin = self.fk()
        top = max(kin.positions[:, 1].max(), kin.tips[:, 1].max())
        if self.contacts:
            bottom = self.contact_points()[:, 1].min()
        else:
            bottom = min(kin.positions[:, 1].min(), kin.tips[:, 1].min())
        return float(top - bottom)

    # ------------------------------------------------------------------ variants
    def with_stiffness(self, value: float | Mapping[str, float]) -> Rig:
        """A copy with new muscle stiffnesses.

        Parameters
        ----------
        value : float or mapping
            A float multiplies every ``k``. A mapping sets ``k`` (N/m) for each muscle whose
            name, crossed joint, or crossed joint without its side suffix (``"knee"`` for
            ``"knee_l"``) is a key; the most specific key wins.

        >>> import jumplab as jl
        >>> rig = jl.humanoid_2d()
        >>> stiff = rig.with_stiffness({"knee": 5000.0})
        >>> sorted({m.k for m in stiff.muscles if m.joints[1].startswith("knee")})
        [5000.0]
        """
        if isinstance(value, Mapping):
            out = []
            for m in self.muscles:
                b = m.joints[1]
                base = b.rsplit("_", 1)[0] if "_" in b else b
                k = m.k
                for key in (base, b, m.name):
                    if key in value:
                        k = float(value[key])
                out.append(replace(m, k=k))
            unknown = set(value) - {
                key for m in self.muscles
                for key in (m.name, m.joints[1], m.joints[1].rsplit("_", 1)[0])
            }
            if unknown:
                raise RigError("muscles", f"no muscle matches stiffness keys {sorted(unknown)}")
        else:
            scale = float(value)
            if not (math.isfinite(scale) and scale > 0):
                raise RigError("muscles.k", f"stiffness scale must be positive, got {value!r}")
            out = [replace(m, k=m.k * scale) for m in self.muscles]
        return replace(self, muscles=tuple(out))

    def with_limits(self, limits: Mapping[str, tuple[float, float]]) -> Rig:
        """A copy with new limits for the named dofs (``"knee_l"`` or ``"hip_l.abd"``)."""
        new = {}
        for key, lim in limits.items():
            d = self.dof_index(key)
            new[d] = (float(lim[0]), float(lim[1]))
        joints = []
        for i, j in enumerate(self.joints):
            lims = list(j.limits)
            for d in range(j.n_dof):
                g = int(self.dof_start[i]) + d
                if g in new:
                    lims[d] = new[g]
            joints.append(replace(j, limits=tuple(lims)))
        return replace(self, joints=tuple(joints))

    # ------------------------------------------------------------------ JSON
    def to_dict(self) -> dict:
        """Plain-JSON form of the rig."""
        return {
            "name": self.name,
            "dim": self.dim,
            "joints": [j.to_dict() for j in self.joints],
            "muscles": [m.to_dict() for m in self.muscles],
            "contacts": [c.to_dict() for c in self.contacts],
            "legs": [g.to_dict() for g in self.legs],
        }

    def to_json(self, indent: int | None = 1) -> str:
        """The rig as a JSON string; :meth:`from_json` restores it exactly.

        >>> import jumplab as jl
        >>> rig = jl.humanoid_3d()
        >>> Rig.from_json(rig.to_json()) == rig
        True
        """
        return json.dumps(self.to_dict(), indent=indent)

    @classmethod
    def from_dict(cls, data: Mapping[str, Any]) -> Rig:
        """Build a rig from :meth:`to_dict` output (validated)."""
        try:
            joints = [Joint(**{k: v for k, v in j.items()}) for j in data["joints"]]
            muscles = [Muscle(**m) for m in data.get("muscles", [])]
            contacts = [Contact(**c) for c in data.get("contacts", [])]
            legs = [Leg(**g) for g in data.get("legs", [])]
        except (KeyError, TypeError) as exc:
            raise RigError("json", f"malformed rig description: {exc}") from exc
        rig = cls(tuple(joints), tuple(muscles), tuple(contacts), tuple(legs),
                  str(data.get("name", "rig")))
        if "dim" in data and int(data["dim"]) != rig.dim:
            raise RigError("dim", f"says {data['dim']} but the offsets are {rig.dim}D")
        return rig

    @classmethod
    def from_json(cls, text: str) -> Rig:
        """Build a rig from a JSON string written by :meth:`to_json`."""
        try:
            data = json.loads(text)
        except json.JSONDecodeError as exc:
            raise RigError("json", f"not valid JSON: {exc}") from exc
        return cls.from_dict(data)

    def save(self, path: str | Path) -> Path:
        """Write the rig as JSON to ``path``; returns the path."""
        path = Path(path)
        path.write_text(self.to_json() + "\n", encoding="utf-8")
        return path

    @classmethod
    def load(cls, path: str | Path) -> Rig:
        """Read a rig written by :meth:`save`."""
        return cls.from_json(Path(path).read_text(encoding="utf-8"))

    # ------------------------------------------------------------------ display
    def tree(self) -> str:
        """The joint tree as indented text: name, dofs, limb mass.

        >>> import jumplab as jl
        >>> print(jl.humanoid_2d().tree().splitlines()[0])
        pelvis  (root)  mass 9.94 kg
        """
        lines = []
        depth = {}
        for j in self.joints:
            d = 0 if j.parent is None else depth[j.parent] + 1
            depth[j.name] = d
            dofs = ", ".join(j.dof_labels) if j.dofs else ("root" if j.parent is None else "fixed")
            lines.append(f"{'  ' * d}{j.name}  ({dofs})  mass {j.mass:.2f} kg")
        return "\n".join(lines)

    def __repr__(self) -> str:
        return (f"Rig({self.name!r}, dim={self.dim}, joints={self.n_joints}, dofs={self.n_dof}, "
                f"muscles={len(self.muscles)}, contacts={len(self.contacts)}, "
                f"mass={self.mass:.1f} kg)")
