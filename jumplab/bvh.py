"""BVH export and import, for Blender, Maya and MotionBuilder.

:func:`write_bvh` writes a :class:`~jumplab.motion.Motion` as a Biovision Hierarchy file:
``HIERARCHY`` with ``ROOT`` / ``JOINT`` / ``End Site`` blocks (every ``{`` and ``}`` on its own
line, as Blender's line-based importer wants), ``OFFSET`` in metres, the root with three
position and three rotation channels, every other joint three rotation channels in degrees
(``Zrotation Xrotation Yrotation``), Y up; then ``MOTION``, ``Frames:`` and
``Frame Time:`` = 1 / fps. A 2D motion is written in the z = 0 plane.

A BVH joint's rotation is our joint's world rotation relative to its parent's, so BVH forward
kinematics reproduces :attr:`Motion.positions` exactly. Offsets come from the rig's rest pose.

:func:`read_bvh` parses a BVH file (ours or another program's) into a :class:`BVH` with the
joint tree, channels and frames, and its own forward kinematics; :func:`motion_from_bvh` turns
one of ours back into a :class:`Motion` of the rig it came from. A malformed file raises
:class:`~jumplab.errors.JumpLabError` naming the line.

>>> text = '''HIERARCHY
... ROOT hips
... {
... OFFSET 0 0 0
... CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation
... End Site
... {
... OFFSET 0 1 0
... }
... }
... MOTION
... Frames: 1
... Frame Time: 0.5
... 1 2 3 90 0 0
... '''
>>> b = parse_bvh(text)
>>> b.names, b.n_frames, b.fps
(('hips',), 1, 2.0)
>>> b.end_positions()[0, 0].round(6).tolist()   # the end site, rotated 90° about z
[0.0, 2.0, 3.0]
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from .errors import JumpLabError
from .stages import Stage

#: channel order of every rotation, outermost first (R = Rz Rx Ry)
ROTATION_ORDER = ("Zrotation", "Xrotation", "Yrotation")
POSITION_CHANNELS = ("Xposition", "Yposition", "Zposition")
_AXIS = {"X": 0, "Y": 1, "Z": 2}


def _as3(v: np.ndarray) -> np.ndarray:
    """Points (..., 2) -> (..., 3) with z = 0; (..., 3) unchanged."""
    v = np.asarray(v, dtype=float)
    if v.shape[-1] == 3:
        return v
    return np.concatenate([v, np.zeros(v.shape[:-1] + (1,))], axis=-1)


def _rot3(r: np.ndarray) -> np.ndarray:
    """Rotation matrices (..., 2, 2) -> (..., 3, 3) about z; (..., 3, 3) unchanged."""
    r = np.asarray(r, dtype=float)
    if r.shape[-1] == 3:
        return r
    out = np.zeros(r.shape[:-2] + (3, 3))
    out[..., :2, :2] = r
    out[..., 2, 2] = 1.0
    return out


def _euler_zxy(local: np.ndarray) -> np.ndarray:
    """Intrinsic Z-X-Y angles in degrees of rotations (n, 3, 3), unwrapped along the frames."""
    from scipy.spatial.transform import Rotation

    n = local.shape[:-2]
    ang = Rotation.from_matrix(local.reshape(-1, 3, 3)).as_euler("ZXY", degrees=True)
    ang = ang.reshape(n + (3,))
    return np.degrees(np.unwrap(np.radians(ang), axis=0))


def _elementary(axis: int, deg: np.ndarray) -> np.ndarray:
    a = np.radians(deg)
    c, s = np.cos(a), np.sin(a)
    out = np.zeros(a.shape + (3, 3))
    i, j = [(1, 2), (2, 0), (0, 1)][axis]
    out[..., axis, axis] = 1.0
    out[..., i, i] = c
    out[..., j, j] = c
    out[..., i, j] = -s
    out[..., j, i] = s
    return out


def _fmt(x: float) -> str:
    s = f"{x:.9f}".rstrip("0").rstrip(".")
    return "0" if s in ("-0", "") else s


# ---------------------------------------------------------------------------- writing


def rest_offsets(rig: Any) -> tuple[np.ndarray, np.ndarray]:
    """BVH offsets of the rig's joints and of their end sites, each (n_joints, 3), metres.

    A joint's offset is its rest position relative to its parent, in the parent's rest frame;
    an end site's is the joint's limb tip in its own rest frame (zero where it has none).
    """
    kin = rig.fk(*rig.rest_pose())
    pos, rot = _as3(kin.positions), _rot3(kin.rotations)
    tips = _as3(getattr(kin, "tips", kin.positions))
    parents = np.asarray(rig.parent_index)
    off = np.zeros_like(pos)
    for j, p in enumerate(parents):
        if p >= 0:
            off[j] = rot[p].T @ (pos[j] - pos[p])
    ends = np.einsum("nji,nj->ni", rot, tips - pos)
    return off, ends


def bvh_text(motion: Any) -> str:
    """The BVH file of ``motion`` as a string (see :func:`write_bvh`)."""
    rig = motion.rig
    names = list(rig.names)
    parents = np.asarray(rig.parent_index)
    offsets, ends = rest_offsets(rig)
    rot = _rot3(motion.rotations)  # (n, J, 3, 3) world
    local = rot.copy()
    for j, p in enumerate(parents):
        if p >= 0:
            local[:, j] = np.swapaxes(rot[:, p], -1, -2) @ rot[:, j]
    # a rest rotation that FK applies is part of the joint's world rotation; BVH rest frames
    # are the world axes, so the channels carry it too.
    euler = _euler_zxy(local)  # (n, J, 3)
    children: dict[int, list[int]] = {j: [] for j in range(len(names))}
    for j, p in enumerate(parents):
        if p >= 0:
            children[int(p)].append(j)
    has_tip = np.linalg.norm(ends, axis=1) > 1e-12

    lines = ["HIERARCHY"]

    def block(j: int, depth: int) -> None:
        pad = "  " * depth
        kind = "ROOT" if parents[j] < 0 else "JOINT"
        lines.append(f"{pad}{kind} {names[j]}")
        lines.append(f"{pad}{{")
        off = np.zeros(3) if parents[j] < 0 else offsets[j]
        lines.append(f"{pad}  OFFSET {' '.join(_fmt(v) for v in off)}")
        if parents[j] < 0:
            lines.append(f"{pad}  CHANNELS 6 {' '.join(POSITION_CHANNELS + ROTATION_ORDER)}")
        else:
            lines.append(f"{pad}  CHANNELS 3 {' '.join(ROTATION_ORDER)}")
        for c in children[j]:
            block(c, depth + 1)
        if not children[j] or has_tip[j]:
            lines.append(f"{pad}  End Site")
            lines.append(f"{pad}  {{")
            lines.append(f"{pad}    OFFSET {' '.join(_fmt(v) for v in ends[j])}")
            lines.append(f"{pad}  }}")
        lines.append(f"{pad}}}")

    order: list[int] = []

    def walk(j: int) -> None:
        order.append(j)
        for c in children[j]:
            walk(c)

    root = int(np.flatnonzero(parents < 0)[0])
    block(root, 0)
    walk(root)
    lines.append("MOTION")
    lines.append(f"Frames: {motion.n_frames}")
    lines.append(f"Frame Time: {1.0 / motion.fps:.9f}")
    root_pos = _as3(motion.root_position)
    for i in range(motion.n_frames):
        vals = list(root_pos[i])
        for j in order:
            vals.extend(euler[i, j])
        lines.append(" ".join(_fmt(v) for v in vals))
    return "\n".join(lines) + "\n"


def write_bvh(motion: Any, path: str | Path) -> Path:
    """Write ``motion`` as a BVH file at ``path`` (Y up, metres, degrees, 1 / fps frame time).

    Returns
    -------
    pathlib.Path
    """
    path = Path(path)
    path.write_text(bvh_text(motion), encoding="utf-8")
    return path


# ---------------------------------------------------------------------------- reading


@dataclass(frozen=True, eq=False)
class BVH:
    """A parsed BVH file.

    Attributes
    ----------
    names : tuple of str
        Joint names in file order (parents before children).
    parents : ndarray of int, shape (n_joints,)
        Parent index of each joint, -1 for the root.
    offsets : ndarray, shape (n_joints, 3)
        OFFSET of each joint.
    end_sites : ndarray, shape (n_joints, 3)
        OFFSET of each joint's End Site (NaN where it has none).
    channels : tuple of tuple of str
        Channel names of each joint.
    frame_time : float
        Seconds per frame.
    frames : ndarray, shape (n_frames, n_channels)
        Channel values, joints in file order.
    """

    names: tuple[str, ...]
    parents: np.ndarray
    offsets: np.ndarray
    end_sites: np.ndarray
    channels: tuple[tuple[str, ...], ...]
    frame_time: float
    frames: np.ndarray

    @property
    def n_frames(self) -> int:
        """Number of frames."""
        return int(self.frames.shape[0])

    @property
    def fps(self) -> float:
        """Frames per second, 1 / frame_time."""
        return 1.0 / self.frame_time

    def channel(self, joint: str, name: str) -> np.ndarray:
        """Values of one channel of one joint over the frames, shape (n_frames,)."""
        start = 0
        for j, chans in zip(self.names, self.channels, strict=True):
            if j == joint:
                if name not in chans:
                    raise JumpLabError(f"BVH joint {joint!r} has no channel {name!r}")
                return self.frames[:, start + chans.index(name)]
            start += len(chans)
        raise JumpLabError(f"no BVH joint named {joint!r}")

    def fk(self) -> tuple[np.ndarray, np.ndarray]:
        """World positions (n_frames, n_joints, 3) and rotations (n_frames, n_joints, 3, 3)."""
        n, J = self.n_frames, len(self.names)
        pos = np.zeros((n, J, 3))
        rot = np.zeros((n, J, 3, 3))
        col = 0
        for j, chans in enumerate(self.channels):
            local = np.broadcast_to(np.eye(3), (n, 3, 3)).copy()
            trans = np.zeros((n, 3))
            for k, c in enumerate(chans):
                v = self.frames[:, col + k]
                if c.endswith("position"):
                    trans[:, _AXIS[c[0]]] = v
                else:
                    local = local @ _elementary(_AXIS[c[0]], v)
            col += len(chans)
            p = self.parents[j]
            if p < 0:
                pos[:, j] = self.offsets[j] + trans
                rot[:, j] = local
            else:
                pos[:, j] = pos[:, p] + rot[:, p] @ self.offsets[j] + trans
                rot[:, j] = rot[:, p] @ local
        return pos, rot

    def positions(self) -> np.ndarray:
        """World joint positions, shape (n_frames, n_joints, 3)."""
        return self.fk()[0]

    def end_positions(self) -> np.ndarray:
        """World End Site positions, shape (n_frames, n_joints, 3), NaN where none."""
        pos, rot = self.fk()
        return pos + np.einsum("fjab,jb->fja", rot, self.end_sites)


def _error(lineno: int, msg: str) -> JumpLabError:
    return JumpLabError(f"malformed BVH at line {lineno}: {msg}")


def parse_bvh(text: str) -> BVH:
    """Parse BVH text into a :class:`BVH`.

    Raises
    ------
    JumpLabError
        Naming the line of the first problem (unknown keyword, unbalanced braces, a
        non-numeric value, a frame with the wrong number of values, a missing section).
    """
    lines = text.splitlines()
    names: list[str] = []
    parents: list[int] = []
    offsets: list[list[float]] = []
    ends: list[list[float]] = []
    channels: list[tuple[str, ...]] = []
    stack: list[int] = []  # joint indices; -2 marks an End Site block
    pending: int | None = None  # joint or end site waiting for its "{"
    i = 0

    def numbers(parts: list[str], lineno: int, count: int | None = None) -> list[float]:
        try:
            vals = [float(p) for p in parts]
        except ValueError:
            raise _error(lineno, f"expected numbers, got {' '.join(parts)!r}") from None
        if count is not None and len(vals) != count:
            raise _error(lineno, f"expected {count} numbers, got {len(vals)}")
        if not all(np.isfinite(vals)):
            raise _error(lineno, "a value is not finite")
        return vals

    while i < len(lines) and not lines[i].strip():
        i += 1
    if i >= len(lines) or lines[i].strip() != "HIERARCHY":
        raise _error(i + 1, "the file must start with HIERARCHY")
    i += 1
    while i < len(lines):
        lineno = i + 1
        parts = lines[i].split()
        i += 1
        if not parts:
            continue
        key = parts[0]
        if key in ("ROOT", "JOINT"):
            if len(parts) != 2:
                raise _error(lineno, f"{key} needs exactly one name")
            if key == "ROOT" and (names or stack):
                raise _error(lineno, "only one ROOT is supported")
            if key == "JOINT" and (not stack or stack[-1] < 0):
                raise _error(lineno, "JOINT outside a joint block")
            if pending is not None:
                raise _error(lineno, "expected '{'")
            names.append(parts[1])
            parents.append(stack[-1] if stack else -1)
            offsets.append([np.nan] * 3)
            ends.append([np.nan] * 3)
            channels.append(())
            pending = len(names) - 1
        elif key == "End":
            if parts != ["End", "Site"] or not stack or stack[-1] < 0:
                raise _error(lineno, "'End Site' must stand alone inside a joint block")
            if pending is not None:
                raise _error(lineno, "expected '{'")
            pending = -2 - stack[-1]
        elif key == "{":
            if len(parts) != 1 or pending is None:
                raise _error(lineno, "unexpected '{'")
            stack.append(pending)
            pending = None
        elif key == "}":
            if len(parts) != 1 or not stack or pending is not None:
                raise _error(lineno, "unexpected '}'")
            stack.pop()
        elif key == "OFFSET":
            if not stack or pending is not None:
                raise _error(lineno, "OFFSET outside a block")
            vals = numbers(parts[1:], lineno, 3)
            top = stack[-1]
            if top >= 0:
                offsets[top] = vals
            else:
                ends[-2 - top] = vals
        elif key == "CHANNELS":
            if not stack or stack[-1] < 0 or pending is not None:
                raise _error(lineno, "CHANNELS outside a joint block")
            try:
                count = int(parts[1])
            except (IndexError, ValueError):
                raise _error(lineno, "CHANNELS needs a count") from None
            chans = tuple(parts[2:])
            if len(chans) != count:
                raise _error(lineno, f"CHANNELS says {count} but lists {len(chans)}")
            for c in chans:
                if c not in POSITION_CHANNELS and c not in ("Xrotation", "Yrotation",
                                                            "Zrotation"):
                    raise _error(lineno, f"unknown channel {c!r}")
            channels[stack[-1]] = chans
        elif key == "MOTION":
            if stack or pending is not None:
                raise _error(lineno, "MOTION before every block is closed")
            break
        else:
            raise _error(lineno, f"unknown keyword {key!r}")
    else:
        raise _error(len(lines), "no MOTION section")
    if not names:
        raise _error(i, "no ROOT joint")
    for j, off in enumerate(offsets):
        if np.isnan(off).any():
            raise _error(i, f"joint {names[j]!r} has no OFFSET")

    def header(label: str) -> str:
        nonlocal i
        while i < len(lines) and not lines[i].strip():
            i += 1
        if i >= len(lines) or not lines[i].strip().startswith(label):
            raise _error(i + 1, f"expected '{label}'")
        value = lines[i].strip()[len(label):].strip()
        i += 1
        return value

    lineno = i + 1
    try:
        n_frames = int(header("Frames:"))
    except ValueError:
        raise _error(lineno, "Frames: needs a whole number") from None
    lineno = i + 1
    frame_time = numbers([header("Frame Time:")], lineno, 1)[0]
    if frame_time <= 0:
        raise _error(lineno, f"Frame Time must be positive, got {frame_time}")
    n_channels = sum(len(c) for c in channels)
    rows = []
    while i < len(lines) and len(rows) < n_frames:
        lineno = i + 1
        parts = lines[i].split()
        i += 1
        if not parts:
            continue
        rows.append(numbers(parts, lineno, n_channels))
    if len(rows) != n_frames:
        raise _error(len(lines), f"Frames: says {n_frames} but {len(rows)} frames follow")
    if any(line.strip() for line in lines[i:]):
        extra = next(k for k in range(i, len(lines)) if lines[k].strip())
        raise _error(extra + 1, f"more frame lines than Frames: {n_frames}")
    return BVH(
        names=tuple(names),
        parents=np.array(parents, dtype=int),
        offsets=np.array(offsets, dtype=float),
        end_sites=np.array(ends, dtype=float),
        channels=tuple(channels),
        frame_time=float(frame_time),
        frames=np.array(rows, dtype=float).reshape(n_frames, n_channels),
    )


def read_bvh(path: str | Path) -> BVH:
    """Read and parse a BVH file (see :func:`parse_bvh`)."""
    return parse_bvh(Path(path).read_text(encoding="utf-8"))


# ---------------------------------------------------------------------------- back to a Motion


def _hinge_angles(m: np.ndarray, axes: np.ndarray) -> np.ndarray:
    """Angles (n, k) with ``m = Π_d R(axes[d], q_d)`` for 1 to 3 orthogonal unit axes."""
    from scipy.spatial.transform import Rotation

    k = len(axes)
    if k == 1:
        a = axes[0]
        vee = np.stack([m[:, 2, 1] - m[:, 1, 2], m[:, 0, 2] - m[:, 2, 0],
                        m[:, 1, 0] - m[:, 0, 1]], axis=-1) / 2
        return np.arctan2(vee @ a, (np.trace(m, axis1=1, axis2=2) - 1) / 2)[:, None]
    full = list(axes) if k == 3 else [axes[0], axes[1], np.cross(axes[0], axes[1])]
    ang = Rotation.from_matrix(m).as_davenport(np.array(full), "intrinsic")
    return ang[:, :k]


def motion_from_bvh(bvh: BVH, rig: Any, stages: Any = None) -> Any:
    """The :class:`~jumplab.motion.Motion` of ``rig`` that a BVH file of ours holds.

    Joint angles are recovered from each joint's rotation relative to its parent (hinge axes
    must be orthogonal, as in the built-in rigs). BVH carries no stages: pass ``stages``
    (default every frame in-air).

    Raises
    ------
    JumpLabError
        If the BVH joint tree is not the rig's.
    """
    from .motion import Motion
    from .skeleton import axis_angle_matrix, rotvec_to_matrix

    names = tuple(rig.names)
    if set(bvh.names) != set(names) or len(bvh.names) != len(names):
        raise JumpLabError(f"the BVH joints {list(bvh.names)} are not the rig's {list(names)}")
    order = [bvh.names.index(n) for n in names]
    bparents = [bvh.parents[o] for o in order]
    want = [names[p] if p >= 0 else None for p in np.asarray(rig.parent_index)]
    got = [bvh.names[p] if p >= 0 else None for p in bparents]
    if want != got:
        raise JumpLabError("the BVH joint tree does not match the rig's parents")
    pos, rot = bvh.fk()
    pos, rot = pos[:, order], rot[:, order]
    dim = int(rig.dim)
    n = bvh.n_frames
    angles = np.zeros((n, int(rig.n_dof)))
    parents = np.asarray(rig.parent_index)
    root_rot = None
    for j, joint in enumerate(rig.joints):
        p = parents[j]
        local = rot[:, j] if p < 0 else np.swapaxes(rot[:, p], -1, -2) @ rot[:, j]
        if joint.rotation:
            r = np.array(joint.rotation, dtype=float)
            rest = (axis_angle_matrix(np.array([0.0, 0.0, 1.0]), r[0]) if dim == 2
                    else rotvec_to_matrix(r))
            rest = _rot3(rest)
            local = np.swapaxes(rest, -1, -2) @ local
        if p < 0:
            if joint.n_dof:
                raise JumpLabError("a root joint with hinge dofs cannot be read back from BVH")
            root_rot = local
            continue
        if joint.n_dof:
            start = int(rig.dof_start[j])
            axes = np.asarray(joint.dofs, dtype=float)
            axes = axes / np.linalg.norm(axes, axis=1, keepdims=True)
            angles[:, start:start + joint.n_dof] = _hinge_angles(local, axes)
    root_position = pos[:, 0, :dim]
    if dim == 2:
        root_rotation = np.arctan2(root_rot[:, 1, 0], root_rot[:, 0, 0])
    else:
        from scipy.spatial.transform import Rotation

        root_rotation = Rotation.from_matrix(root_rot).as_rotvec()
    times = np.arange(n) * bvh.frame_time
    stages = [Stage.IN_AIR] * n if stages is None else list(stages)
    return Motion.from_angles(rig, times, stages, angles, root_position, root_rotation,
                              fps=bvh.fps)
