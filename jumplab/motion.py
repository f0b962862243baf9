"""Every frame of a jump, at a fixed frame rate.

A :class:`Motion` is what the controller produces and what the viewers, the figure command and
the BVH writer consume: one row per frame of the joint angles, the root pose, every joint's
world position and rotation, the centre of mass (CoM) with its velocity and acceleration, the
ground contacts, whether the feet are on the ground and the muscle forces.

Frames are evenly spaced: ``times[i] = times[0] + i / fps``. Producers build a motion with
:meth:`Motion.from_angles`, which runs the rig's forward kinematics so they do not repeat it.

>>> import numpy as np
>>> from jumplab.stages import Stage
>>> Stage.IN_AIR in FRAME_GROUND  # stages during which the feet touch the ground
False
"""

from __future__ import annotations

import dataclasses
import functools
from dataclasses import dataclass
from typing import Any

import numpy as np

from .errors import JumpLabError
from .stages import Stage

#: Stages whose frames have the feet on the ground (the default ``on_ground`` flag).
FRAME_GROUND = frozenset({Stage.PATH_ESTIMATION, Stage.WINDUP, Stage.THRUST, Stage.LANDING})

#: Per-frame float arrays and their shapes after the frame axis, in symbols of the rig.
_FIELDS: dict[str, tuple[str, ...]] = {
    "angles": ("n_dof",),
    "root_position": ("dim",),
    "positions": ("n_joints", "dim"),
    "rotations": ("n_joints", "dim", "dim"),
    "com": ("dim",),
    "com_velocity": ("dim",),
    "com_acceleration": ("dim",),
    "contact_points": ("n_contacts", "dim"),
    "muscle_forces": ("n_muscles",),
}


def _rig_sizes(rig: Any) -> dict[str, int]:
    return {
        "dim": int(rig.dim),
        "n_dof": int(rig.n_dof),
        "n_joints": len(rig.joints),
        "n_contacts": len(getattr(rig, "contacts", ())),
        "n_muscles": len(getattr(rig, "muscles", ())),
    }


def _time_derivative(values: np.ndarray, dt: float) -> np.ndarray:
    """Central differences along the frame axis (one-sided at the ends); zeros for one frame."""
    if values.shape[0] < 2:
        return np.zeros_like(values)
    return np.gradient(values, dt, axis=0)


@dataclass(frozen=True, eq=False)
class Motion:
    """Every frame of a jump of ``rig`` sampled at ``fps`` frames per second.

    Parameters
    ----------
    rig : Rig
        The character the motion belongs to.
    fps : float
        Frames per second; frame ``i`` is at ``times[0] + i / fps``.
    times : ndarray, shape (n,)
        Frame times, seconds.
    stages : tuple of Stage, length n
        The jump stage of each frame.
    angles : ndarray, shape (n, n_dof)
        Joint angles in radians, in ``rig.dof_names`` order (a hinge's flexion angle is 0 when
        the limb is straight, positive as it bends).
    root_position : ndarray, shape (n, dim)
        Pelvis position, metres.
    root_rotation : ndarray, shape (n,) in 2D or (n, 3) in 3D
        Pelvis rotation: angle about +z (2D) or rotation vector (3D), radians.
    positions : ndarray, shape (n, n_joints, dim)
        World position of each joint, in ``rig.names`` order.
    rotations : ndarray, shape (n, n_joints, dim, dim)
        World rotation matrix of each joint.
    com : ndarray, shape (n, dim)
        Whole-body centre of mass.
    com_velocity, com_acceleration : ndarray, shape (n, dim)
        Its first and second time derivatives.
    contact_points : ndarray, shape (n, n_contacts, dim)
        World position of each of ``rig.contacts``.
    on_ground : ndarray of bool, shape (n,)
        True on frames where the feet touch the ground.
    muscle_forces : ndarray, shape (n, n_muscles)
        Force of each of ``rig.muscles``, newtons (positive pushes the joint straight).

    Raises
    ------
    JumpLabError
        If an array has the wrong shape (the message names the field and the expected shape),
        a value is not finite, ``fps`` is not positive or the times are not evenly spaced at
        ``1 / fps``.
    """

    rig: Any
    fps: float
    times: np.ndarray
    stages: tuple[Stage, ...]
    angles: np.ndarray
    root_position: np.ndarray
    root_rotation: np.ndarray
    positions: np.ndarray
    rotations: np.ndarray
    com: np.ndarray
    com_velocity: np.ndarray
    com_acceleration: np.ndarray
    contact_points: np.ndarray
    on_ground: np.ndarray
    muscle_forces: np.ndarray

    def __post_init__(self) -> None:
        fps = float(self.fps)
        if not np.isfinite(fps) or fps <= 0:
            raise JumpLabError(f"Motion field 'fps' must be a positive number, got {self.fps!r}")
        object.__setattr__(self, "fps", fps)
        times = np.asarray(self.times, dtype=float)
        if times.ndim != 1 or times.shape[0] < 1:
            raise JumpLabError(
                f"Motion field 'times' must have shape (n,) with n >= 1, got {times.shape}"
            )
        n = times.shape[0]
        if not np.all(np.isfinite(times)):
            raise JumpLabError("Motion field 'times' holds a non-finite value")
        if n > 1:
            expected = times[0] + np.arange(n) / fps
            worst = float(np.max(np.abs(times - expected)))
            if worst > 1e-6 + 1e-3 / fps:
                raise JumpLabError(
                    f"Motion field 'times' must be evenly spaced at 1/fps = {1 / fps:.6g} s; "
                    f"a frame is off by {worst:.3g} s"
                )
        object.__setattr__(self, "times", times)

        stages = tuple(self.stages)
        if len(stages) != n:
            raise JumpLabError(
                f"Motion field 'stages' must have one Stage per frame ({n}), got {len(stages)}"
            )
        for i, s in enumerate(stages):
            if not isinstance(s, Stage):
                raise JumpLabError(f"Motion field 'stages[{i}]' must be a Stage, got {s!r}")
        object.__setattr__(self, "stages", stages)

        sizes = _rig_sizes(self.rig)
        dim = sizes["dim"]
        for name, symbols in _FIELDS.items():
            self._check(name, (n, *(sizes[s] for s in symbols)), ("n", *symbols))
        rot_shape = (n,) if dim == 2 else (n, 3)
        self._check("root_rotation", rot_shape, ("n",) if dim == 2 else ("n", "3"))
        on_ground = np.asarray(self.on_ground)
        if on_ground.shape != (n,):
            raise JumpLabError(
                f"Motion field 'on_ground' must have shape (n,) = ({n},), got {on_ground.shape}"
            )
        object.__setattr__(self, "on_ground", on_ground.astype(bool))

    def _check(self, name: str, shape: tuple[int, ...], symbols: tuple[str, ...]) -> None:
        value = np.asarray(getattr(self, name), dtype=float)
        if value.shape != shape:
            pairs = zip(symbols, shape, strict=True)
            spelled = ", ".join(f"{s}={v}" if s != str(v) else s for s, v in pairs)
            raise JumpLabError(
                f"Motion field {name!r} must have shape {shape} ({spelled}), got {value.shape}"
            )
        if not np.all(np.isfinite(value)):
            raise JumpLabError(f"Motion field {name!r} holds a non-finite value")
        object.__setattr__(self, name, value)

    # ------------------------------------------------------------------ building

    @classmethod
    def from_angles(
        cls,
        rig: Any,
        times: Any,
        stages: Any,
        angles: Any,
        root_position: Any,
        root_rotation: Any,
        *,
        fps: float | None = None,
        com_velocity: Any = None,
        com_acceleration: Any = None,
        on_ground: Any = None,
        muscle_forces: Any = None,
    ) -> Motion:
        """Build a motion from joint angles and root poses by running the rig's FK.

        Parameters
        ----------
        rig : Rig
        times : array_like, shape (n,)
            Evenly spaced frame times, seconds.
        stages : sequence of Stage, length n
        angles : array_like, shape (n, n_dof)
            Radians; a hinge's flexion angle is 0 when the limb is straight.
        root_position : array_like, shape (n, dim)
        root_rotation : array_like, shape (n,) in 2D or (n, 3) in 3D
        fps : float, optional
            Default ``1 / (times[1] - times[0])``, or 60 for a single frame.
        com_velocity, com_acceleration : array_like, shape (n, dim), optional
            Default: central differences of the CoM over the frames.
        on_ground : array_like of bool, shape (n,), optional
            Default: True except on in-air frames.
        muscle_forces : array_like, shape (n, n_muscles), optional
            Default: ``jumplab.muscles.forces(rig, angles)`` (empty when the rig has none).

        Returns
        -------
        Motion
        """
        times = np.asarray(times, dtype=float)
        if times.ndim != 1 or times.shape[0] < 1:
            raise JumpLabError(f"'times' must have shape (n,) with n >= 1, got {times.shape}")
        if fps is None:
            fps = 60.0 if times.shape[0] < 2 else 1.0 / float(times[1] - times[0])
        stages = tuple(stages)
        angles = np.asarray(angles, dtype=float)
        root_position = np.asarray(root_position, dtype=float)
        root_rotation = np.asarray(root_rotation, dtype=float)
        n = times.shape[0]
        for name, value, width in (
            ("angles", angles, int(rig.n_dof)),
            ("root_position", root_position, int(rig.dim)),
        ):
            if value.shape != (n, width):
                raise JumpLabError(f"{name!r} must have shape ({n}, {width}), got {value.shape}")
        rot_shape = (n,) if rig.dim == 2 else (n, 3)
        if root_rotation.shape != rot_shape:
            raise JumpLabError(
                f"'root_rotation' must have shape {rot_shape}, got {root_rotation.shape}"
            )
        kin = rig.fk(angles, root_position, root_rotation)
        com = np.asarray(rig.com(angles, root_position, root_rotation), dtype=float)
        dt = 1.0 / float(fps)
        if com_velocity is None:
            com_velocity = _time_derivative(com, dt)
        if com_acceleration is None:
            com_acceleration = _time_derivative(np.asarray(com_velocity, dtype=float), dt)
        if getattr(rig, "contacts", ()):
            contacts = rig.contact_points(angles, root_position, root_rotation)
        else:
            contacts = np.zeros((n, 0, int(rig.dim)))
        if on_ground is None:
            on_ground = np.array([s in FRAME_GROUND for s in stages], dtype=bool)
        if muscle_forces is None:
            if getattr(rig, "muscles", ()):
                from . import muscles

                muscle_forces = muscles.forces(rig, angles)
            else:
                muscle_forces = np.zeros((n, 0))
        return cls(
            rig=rig,
            fps=fps,
            times=times,
            stages=stages,
            angles=angles,
            root_position=root_position,
            root_rotation=root_rotation,
            positions=kin.positions,
            rotations=kin.rotations,
            com=com,
            com_velocity=com_velocity,
            com_acceleration=com_acceleration,
            contact_points=contacts,
            on_ground=on_ground,
            muscle_forces=muscle_forces,
        )

    # ------------------------------------------------------------------ queries

    @property
    def n_frames(self) -> int:
        """Number of frames."""
        return int(self.times.shape[0])

    @property
    def dim(self) -> int:
        """2 or 3."""
        return int(self.rig.dim)

    @functools.cached_property
    def tips(self) -> np.ndarray:
        """World position of every joint's limb tip, shape (n, n_joints, dim) (by FK; the joint
        itself where the rig gives no tip)."""
        kin = self.rig.fk(self.angles, self.root_position, self.root_rotation)
        return np.asarray(getattr(kin, "tips", kin.positions), dtype=float)

    @property
    def duration(self) -> float:
        """Time from the first to the last frame, seconds."""
        return float(self.times[-1] - self.times[0])

    def stage_frames(self, stage: Stage) -> np.ndarray:
        """Indices of the frames in ``stage``, ascending (empty if it has none).

        Returns
        -------
        ndarray of int, shape (k,)
        """
        if not isinstance(stage, Stage):
            raise JumpLabError(f"stage must be a jumplab.Stage, got {stage!r}")
        return np.flatnonzero([s is stage for s in self.stages])

    def stage_spans(self) -> list[tuple[Stage, int, int]]:
        """Runs of equal stage as ``(stage, first, stop)`` with ``stop`` exclusive."""
        spans: list[tuple[Stage, int, int]] = []
        start = 0
        for i in range(1, self.n_frames + 1):
            if i == self.n_frames or self.stages[i] is not self.stages[start]:
                spans.append((self.stages[start], start, i))
                start = i
        return spans

    def frame_at(self, t: float) -> int:
        """Index of the frame nearest time ``t`` (clipped to the motion)."""
        i = int(np.rint((float(t) - self.times[0]) * self.fps))
        return int(np.clip(i, 0, self.n_frames - 1))

    def _frame(self, i: int) -> int:
        n = self.n_frames
        ii = int(i)
        if not -n <= ii < n:
            raise JumpLabError(f"frame index {i} is outside the motion's {n} frames")
        return ii % n

    def support_polygon(self, i: int, method: str = "hull", tol: float = 0.02) -> np.ndarray:
        """The support polygon of frame ``i`` in world coordinates.

        The contacts within ``tol`` metres of the frame's lowest contact count as touching the
        ground; :func:`jumplab.balance.support_polygon` gives their polygon, lifted back to
        world space at those contacts' mean height.

        Returns
        -------
        ndarray, shape (k, dim)
            2D: the two ends of the supporting segment; 3D: polygon vertices in order
            (counter-clockwise seen from above, no repeats).
        """
        from . import balance

        pts = self.contact_points[self._frame(i)]
        if pts.shape[0] == 0:
            raise JumpLabError("the rig has no contact points, so there is no support polygon")
        low = pts[:, 1] <= pts[:, 1].min() + tol
        poly = np.asarray(balance.support_polygon(pts, method=method, mask=low), dtype=float)
        keep = np.ones(len(poly), dtype=bool)
        keep[1:] = np.any(np.abs(np.diff(poly, axis=0)) > 1e-12, axis=1)
        poly = poly[keep]
        height = float(pts[low, 1].mean())
        if self.dim == 2:
            return np.stack([poly[:, 0], np.full(poly.shape[0], height)], axis=-1)
        return np.stack([poly[:, 0], np.full(poly.shape[0], height), poly[:, 1]], axis=-1)

    # ------------------------------------------------------------------ resampling

    def resample(self, fps: float) -> Motion:
        """The same motion at another frame rate over the same time span.

        Angles, root position, CoM velocity/acceleration and muscle forces are interpolated
        linearly; 3D root rotations by spherical linear interpolation (scipy ``Slerp``); joint
        positions, rotations, CoM and contacts are recomputed by FK from the interpolated pose;
        stages and ``on_ground`` take the nearest frame's value.

        Parameters
        ----------
        fps : float
            The new frame rate, > 0.
        """
        fps = float(fps)
        if not np.isfinite(fps) or fps <= 0:
            raise JumpLabError(f"resample fps must be a positive number, got {fps!r}")
        n_new = int(np.floor(self.duration * fps + 1e-9)) + 1
        t = self.times[0] + np.arange(n_new) / fps
        u = (t - self.times[0]) * self.fps  # fractional source frame
        lo = np.clip(np.floor(u).astype(int), 0, self.n_frames - 1)
        hi = np.minimum(lo + 1, self.n_frames - 1)
        w = np.clip(u - lo, 0.0, 1.0)
        nearest = np.clip(np.rint(u).astype(int), 0, self.n_frames - 1)

        def lerp(a: np.ndarray) -> np.ndarray:
            ww = w.reshape((-1,) + (1,) * (a.ndim - 1))
            return a[lo] * (1 - ww) + a[hi] * ww

        if self.dim == 2:
            root_rotation = lerp(self.root_rotation)
        elif self.n_frames == 1:
            root_rotation = np.repeat(self.root_rotation, n_new, axis=0)
        else:
            from scipy.spatial.transform import Rotation, Slerp

            slerp = Slerp(self.times, Rotation.from_rotvec(self.root_rotation))
            root_rotation = slerp(np.clip(t, self.times[0], self.times[-1])).as_rotvec()
        return Motion.from_angles(
            self.rig,
            t,
            [self.stages[j] for j in nearest],
            lerp(self.angles),
            lerp(self.root_position),
            root_rotation,
            fps=fps,
            com_velocity=lerp(self.com_velocity),
            com_acceleration=lerp(self.com_acceleration),
            on_ground=self.on_ground[nearest],
            muscle_forces=lerp(self.muscle_forces),
        )

    def __repr__(self) -> str:
        counts = ", ".join(f"{s.value}={len(self.stage_frames(s))}" for s in Stage
                           if s in self.stages)
        return (f"Motion({self.n_frames} frames at {self.fps:g} fps, {self.duration:.3f} s, "
                f"dim={self.dim}, {counts})")

    def replace(self, **changes: Any) -> Motion:
        """A copy with some fields replaced (validated again)."""
        return dataclasses.replace(self, **changes)

    def turned(self, yaw: float) -> Motion:
        """The same motion turned by ``yaw`` rad about +y through the origin (3D): every
        position, velocity and orientation rotated, the joint angles as they are. The floor
        and gravity do not change under the turn, so a turned physical motion is physical.

        >>> import jumplab as jl
        >>> m = jl.plan_jump(jl.humanoid_3d(), (0.4, 0.0, 0.0), method="torque").motion
        >>> t = m.turned(np.pi / 2)
        >>> bool(np.allclose(t.com[:, 2], -m.com[:, 0]) and np.allclose(t.angles, m.angles))
        True
        >>> bool(np.allclose(t.turned(-np.pi / 2).positions, m.positions))
        True
        """
        if self.dim != 3:
            raise JumpLabError(f"only a 3D motion turns about +y, this one is {self.dim}D")
        from scipy.spatial.transform import Rotation

        from .skeleton import axis_angle_matrix

        r = axis_angle_matrix([0.0, 1.0, 0.0], float(yaw))
        turned = Rotation.from_matrix(r) * Rotation.from_rotvec(self.root_rotation)
        return self.replace(
            root_position=self.root_position @ r.T, root_rotation=turned.as_rotvec(),
            positions=self.positions @ r.T, rotations=r @ self.rotations,
            com=self.com @ r.T, com_velocity=self.com_velocity @ r.T,
            com_acceleration=self.com_acceleration @ r.T,
            contact_points=self.contact_points @ r.T)


@dataclass(frozen=True)
class Clearance:
    """How a body passes over an obstacle: :func:`body_clearance`'s result.

    Attributes
    ----------
    clearance : float
        Least height (m) of the body above the obstacle's top, over every frame and every
        point of the body within the obstacle's span; negative when the body goes through
        it, ``inf`` when no part of the body is ever over it.
    frame : int
        The frame of that least height (-1 when nothing is over the obstacle).
    point : ndarray, shape (dim,)
        The body point there (NaN when nothing is over the obstacle).
    per_frame : ndarray, shape (n,)
        The least height above the obstacle's top per frame (``inf`` on frames with no part
        of the body over it).
    clears : bool
        ``clearance >= 0``: every joint, tip and segment over the obstacle is above it.
    """

    clearance: float
    frame: int
    point: np.ndarray
    per_frame: np.ndarray

    @property
    def clears(self) -> bool:
        return bool(self.clearance >= 0)


def body_points(motion: Motion, samples: int = 5) -> np.ndarray:
    """Points along every segment of the body, per frame: joints, tips and the bones between.

    Each bone (parent joint → joint, and joint → its limb tip) is sampled at ``samples``
    evenly spaced points, ends included, so a shin that spans an obstacle counts even when
    its knee and ankle are on either side.

    Returns
    -------
    ndarray, shape (n, n_points, dim)
    """
    if int(samples) < 2:
        raise JumpLabError(f"samples must be at least 2 (the two ends), got {samples!r}")
    pos = np.asarray(motion.positions, dtype=float)
    tips = np.asarray(motion.tips, dtype=float)
    parents = np.asarray(motion.rig.parent_index)
    child = np.flatnonzero(parents >= 0)
    starts = np.concatenate([pos[:, parents[child]], pos], axis=1)
    ends = np.concatenate([pos[:, child], tips], axis=1)
    u = np.linspace(0.0, 1.0, int(samples))[None, None, :, None]
    pts = starts[:, :, None] + u * (ends - starts)[:, :, None]
    return pts.reshape(pts.shape[0], -1, pts.shape[-1])


def body_clearance(motion: Motion, x_range: tuple[float, float], height: float,
                   *, samples: int = 5) -> Clearance:
    """The least height of the whole body above an obstacle, over a motion.

    The obstacle is a block across the path (every z in 3D) from ``x_range[0]`` to
    ``x_range[1]`` along x, ``height`` m tall (y up). Every body point over that span
    (:func:`body_points`: the joints, the limb tips and the bones between them) must be above
    ``height`` for the body to clear it, not only the CoM.

    Parameters
    ----------
    motion : Motion
    x_range : (float, float)
        The obstacle's x extent, m (a thin hurdle: the same value twice).
    height : float
        The obstacle's top, m above y = 0.
    samples : int
        Points per bone, ends included.

    Examples
    --------
    >>> import numpy as np, jumplab as jl
    >>> from jumplab.stages import Stage
    >>> rig = jl.humanoid_2d()
    >>> q, rp, rr = rig.rest_pose()
    >>> still = Motion.from_angles(rig, np.arange(3) / 60, [Stage.WINDUP] * 3,
    ...                            np.tile(q, (3, 1)), np.tile(rp, (3, 1)), np.zeros(3))
    >>> c = body_clearance(still, (-0.1, 0.0), 0.3)   # a 30 cm block under the standing body
    >>> c.clears, round(c.clearance, 3)                # the feet are on the ground: -0.3 m
    (False, -0.3)
    """
    lo, hi = sorted(float(x) for x in x_range)
    if not (np.isfinite(lo) and np.isfinite(hi) and np.isfinite(float(height))):
        raise JumpLabError(f"the obstacle needs finite x_range and height, got {x_range!r}, "
                           f"{height!r}")
    pts = body_points(motion, samples)
    over = (pts[..., 0] >= lo) & (pts[..., 0] <= hi)
    above = np.where(over, pts[..., 1] - float(height), np.inf)
    per_frame = above.min(axis=1)
    if not np.isfinite(per_frame).any():
        return Clearance(float("inf"), -1, np.full(motion.dim, np.nan), per_frame)
    frame = int(np.argmin(per_frame))
    point = pts[frame, int(np.argmin(above[frame]))]
    return Clearance(float(per_frame[frame]), frame, point, per_frame)
