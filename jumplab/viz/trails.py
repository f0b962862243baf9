"""Trails, ghosts and frame composites: many frames of one motion in one picture.

- a **trail** leaves a marker at chosen joints (or the CoM) every few frames, coloured by stage;
- **ghosts** are copies of the character every ``n`` frames, fading in toward the last;
- a **composite** draws a few chosen frames, each in its stage's colour.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np

from ..errors import JumpLabError
from ..stages import STAGE_COLOURS, Stage
from .base import Handle, Scene
from .character import Character


def joint_indices(rig: Any, joints: Any) -> list[int]:
    """Indices of ``joints`` given as names or indices (a single one or a sequence)."""
    if isinstance(joints, (str, int, np.integer)):
        joints = [joints]
    out = []
    names = list(rig.names)
    for j in joints:
        if isinstance(j, (int, np.integer)):
            if not 0 <= int(j) < len(names):
                raise JumpLabError(f"joint index {j} is outside the rig's {len(names)} joints")
            out.append(int(j))
        elif j in names:
            out.append(names.index(j))
        else:
            raise JumpLabError(f"no joint named {j!r}; the rig has {names}")
    return out


def default_trail_joints(rig: Any) -> list[int]:
    """The root and each leg's toe (or ankle), falling back to the last joint."""
    idx = [0]
    for leg in getattr(rig, "legs", ()):
        end = getattr(leg, "toe", None) or getattr(leg, "ankle", None)
        if end in rig.names:
            idx.append(list(rig.names).index(end))
    if len(idx) == 1:
        idx.append(len(rig.names) - 1)
    return idx


def stage_colour_list(stages: Sequence[Stage]) -> list[str]:
    """The colour of each stage in ``stages`` (from :data:`jumplab.stages.STAGE_COLOURS`)."""
    return [STAGE_COLOURS[s] for s in stages]


def draw_trail(scene: Scene, motion: Any, joints: Any = None, *, every: int = 2,
               size: float = 10.0, alpha: float = 0.9, com: bool = False) -> Handle:
    """Markers at ``joints`` (names or indices; default root and toes) every ``every`` frames,
    coloured by the frame's stage. With ``com=True`` the trail follows the CoM instead."""
    if every < 1:
        raise JumpLabError(f"trail 'every' must be a whole number >= 1, got {every!r}")
    frames = np.arange(0, motion.n_frames, int(every))
    if com:
        pts = motion.com[frames]
        colours = stage_colour_list([motion.stages[i] for i in frames])
    else:
        idx = default_trail_joints(motion.rig) if joints is None else joint_indices(
            motion.rig, joints)
        pts = motion.positions[frames][:, idx].reshape(-1, motion.dim)
        colours = [STAGE_COLOURS[motion.stages[i]] for i in frames for _ in idx]
    return scene.points(pts, colour=colours, size=size, alpha=alpha)


def draw_ghosts(scene: Scene, motion: Any, every: int = 6, *, alpha=(0.12, 0.85),
                by_stage: bool = True, colour: Any = "#333333", **style: Any) -> list[Character]:
    """A copy of the character every ``every`` frames (and the last), opacity rising linearly
    from ``alpha[0]`` on the first copy to ``alpha[1]`` on the last."""
    if every < 1:
        raise JumpLabError(f"ghost 'every' must be a whole number >= 1, got {every!r}")
    frames = list(range(0, motion.n_frames, int(every)))
    if frames[-1] != motion.n_frames - 1:
        frames.append(motion.n_frames - 1)
    fades = np.linspace(alpha[0], alpha[1], len(frames))
    return [
        Character(scene, motion.rig, motion.positions[i], motion.tips[i],
                  colour=STAGE_COLOURS[motion.stages[i]] if by_stage else colour,
                  alpha=float(a), joints=False, **style)
        for i, a in zip(frames, fades, strict=True)
    ]


def key_frames(motion: Any, n: int = 6) -> list[int]:
    """``n`` telling frames: start, deepest crouch, takeoff, apex, touchdown and the end, then
    evenly spread extra frames if ``n`` is larger (fewer if the motion is short)."""
    keys = [0]
    root_y = motion.root_position[:, 1]
    wind = motion.stage_frames(Stage.WINDUP)
    if len(wind):
        keys.append(int(wind[np.argmin(root_y[wind])]))
    thrust = motion.stage_frames(Stage.THRUST)
    if len(thrust):
        keys.append(int(thrust[-1]))
    air = motion.stage_frames(Stage.IN_AIR)
    if len(air):
        keys.append(int(air[np.argmax(motion.com[air, 1])]))
    land = motion.stage_frames(Stage.LANDING)
    if len(land):
        keys.append(int(land[0]))
    keys.append(motion.n_frames - 1)
    keys = sorted(set(keys))
    n = max(int(n), 1)
    if len(keys) > n:
        pick = np.unique(np.rint(np.linspace(0, len(keys) - 1, n)).astype(int))
        return [keys[j] for j in pick]
    for i in np.linspace(0, motion.n_frames - 1, n + 2).astype(int)[1:-1]:
        if len(keys) >= n:
            break
        if int(i) not in keys:
            keys.append(int(i))
    return sorted(keys)


def draw_composite(scene: Scene, motion: Any, frames: Sequence[int] | None = None, *,
                   labels: bool = True, **style: Any) -> list[Character]:
    """The chosen ``frames`` (default :func:`key_frames`) drawn together, each in its stage's
    colour, optionally labelled with its time."""
    frames = key_frames(motion) if frames is None else [int(i) for i in frames]
    chars = []
    placed: list[np.ndarray] = []
    for i in frames:
        if not 0 <= i < motion.n_frames:
            raise JumpLabError(f"frame {i} is outside the motion's {motion.n_frames} frames")
        colour = STAGE_COLOURS[motion.stages[i]]
        chars.append(Character(scene, motion.rig, motion.positions[i], motion.tips[i],
                               colour=colour, **style))
        if labels:
            pts = np.concatenate([motion.positions[i], motion.tips[i]])
            top = pts[np.argmax(pts[:, 1])].copy()
            # stack labels of frames that stand close together
            near = sum(1 for p in placed if abs(p[0] - top[0]) < 0.3)
            placed.append(top)
            top = top.copy()
            top[1] += 0.06 + 0.1 * near
            scene.text(top, f"{motion.times[i]:.2f}s", colour=colour, size=7)
    return chars
