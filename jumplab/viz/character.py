"""The character: a stick figure in 2D, tubes with joint spheres in 3D (pyvista).

The bones are the rig's parent-child pairs; the same :class:`Character` draws on any
:class:`~jumplab.viz.base.Scene` and moves with :meth:`Character.update`.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from ..errors import JumpLabError
from .base import Scene, rgba

#: default colour of the character
BODY = "#333333"


def bones(rig: Any) -> tuple[np.ndarray, np.ndarray]:
    """Parent and child joint indices of every bone, each shape (n_joints - 1,)."""
    parents = np.asarray(rig.parent_index, dtype=int)
    children = np.flatnonzero(parents >= 0)
    return parents[children], children


def _left_joints(rig: Any) -> set[int]:
    """Joints on the character's left (drawn lighter so the two sides read apart)."""
    left: set[int] = set()
    for i, name in enumerate(getattr(rig, "names", ())):
        low = str(name).lower()
        if low.startswith(("l_", "left")) or low.endswith(("_l", ".l", "_left")):
            left.add(i)
    return left


def tip_joints(rig: Any) -> np.ndarray:
    """Indices of the joints whose limb ends in a tip (toe tip, head top, hand)."""
    return np.array([i for i, j in enumerate(rig.joints)
                     if np.any(np.asarray(getattr(j, "tip", ()) or (0.0,), dtype=float))],
                    dtype=int)


def bone_colours(rig: Any, colour: Any = BODY) -> np.ndarray:
    """An RGBA colour per bone, parent-child bones then tip bones, shape (n_bones, 4):
    ``colour``, lightened on the character's left side."""
    _, children = bones(rig)
    children = np.concatenate([children, tip_joints(rig)])
    base = rgba(colour, len(children))
    light = base.copy()
    light[:, :3] = 1 - 0.45 * (1 - light[:, :3])
    left = _left_joints(rig)
    mask = np.array([c in left for c in children], dtype=bool)
    base[mask] = light[mask]
    return base


class Character:
    """A character drawn on a scene.

    Parameters
    ----------
    scene : Scene
    rig : Rig
    positions : ndarray, shape (n_joints, dim)
        World joint positions of the pose to draw (``motion.positions[i]``).
    tips : ndarray, shape (n_joints, dim), optional
        World limb tips (``motion.tips[i]``); drawn as extra bones where the rig has tips.
    colour : matplotlib colour
    alpha : float
    width : float
        Line width (2D / matplotlib 3D).
    radius : float, optional
        Tube radius in metres for pyvista (default 1.2 % of the rig's height).
    joints : bool
        Also mark the joints with dots / spheres.
    """

    def __init__(self, scene: Scene, rig: Any, positions: Any, tips: Any = None, *,
                 colour: Any = BODY,
                 alpha: float = 1.0, width: float = 2.5, radius: float | None = None,
                 joints: bool = True):
        p = np.asarray(positions, dtype=float)
        n = len(rig.joints)
        if p.shape != (n, scene.dim):
            raise JumpLabError(
                f"character positions must have shape (n_joints, dim) = ({n}, {scene.dim}), "
                f"got {p.shape}"
            )
        self.scene = scene
        self.rig = rig
        self.parents, self.children = bones(rig)
        self.tip_idx = tip_joints(rig) if tips is not None else np.zeros(0, dtype=int)
        height = float(getattr(rig, "height", 1.75))
        tube = (radius or 0.012 * height) if scene.backend == "pyvista" else None
        colours = bone_colours(rig, colour)[: len(self.children) + len(self.tip_idx)]
        starts, ends = self._bones(p, tips)
        self.bone_handle = scene.segments(starts, ends, colour=colours, width=width, alpha=alpha,
                                          radius=tube)
        self.joint_handle = None
        if joints:
            size = (tube * 2.4 / 0.02) ** 2 * 6 if tube else 9.0
            self.joint_handle = scene.points(p, colour=colour, size=size, alpha=alpha)

    def _bones(self, p: np.ndarray, tips: Any) -> tuple[np.ndarray, np.ndarray]:
        starts, ends = p[self.parents], p[self.children]
        if len(self.tip_idx):
            t = np.asarray(tips, dtype=float)
            starts = np.concatenate([starts, p[self.tip_idx]])
            ends = np.concatenate([ends, t[self.tip_idx]])
        return starts, ends

    def update(self, positions: Any, tips: Any = None, alpha: float | None = None) -> None:
        """Move the character to new joint positions (n_joints, dim) and tips."""
        p = np.asarray(positions, dtype=float)
        if tips is None and len(self.tip_idx):
            raise JumpLabError("this character was drawn with tips; pass the new tips too")
        extra = {} if alpha is None else {"alpha": alpha}
        starts, ends = self._bones(p, tips)
        self.scene.update(self.bone_handle, starts=starts, ends=ends, **extra)
        if self.joint_handle is not None:
            self.scene.update(self.joint_handle, points=p, **extra)

    def remove(self) -> None:
        """Take the character off the scene."""
        self.scene.remove(self.bone_handle)
        if self.joint_handle is not None:
            self.scene.remove(self.joint_handle)


def draw_character(scene: Scene, motion: Any, frame: int = 0, **style: Any) -> Character:
    """Draw frame ``frame`` of ``motion`` (a :class:`~jumplab.motion.Motion`) on ``scene``.

    Style keywords go to :class:`Character` (``colour``, ``alpha``, ``width``, ``radius``).
    """
    i = int(frame) % motion.n_frames
    return Character(scene, motion.rig, motion.positions[i], motion.tips[i], **style)
