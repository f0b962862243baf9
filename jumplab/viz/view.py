"""A jump on a scene, ready to step through frames (used by animations, frame strips, sliders).

:class:`JumpView` draws the static context once (ground, target, predicted path) and the
moving parts (character, a growing CoM trail, velocity/acceleration arrows, a time and stage
label); :meth:`JumpView.show` moves them to another frame by updating their geometry.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from ..stages import STAGE_COLOURS
from .base import Scene, make_scene
from .character import Character
from .gizmos import com_vector, draw_path, draw_target, draw_vector, vector_scale
from .trails import stage_colour_list


def world_box(motion: Any, extra: Any = None, margin: float = 0.1) -> np.ndarray:
    """Lower and upper corners (2, dim) around every joint and limb tip of every frame (and
    ``extra``)."""
    pts = [motion.positions.reshape(-1, motion.dim), motion.tips.reshape(-1, motion.dim),
           motion.com]
    if extra is not None:
        pts.append(np.asarray(extra, dtype=float).reshape(-1, motion.dim))
    allp = np.concatenate(pts)
    lo, hi = allp.min(axis=0) - margin, allp.max(axis=0) + margin
    lo[1] = min(lo[1], -0.05)
    return np.stack([lo, hi])


def draw_ground(scene: Scene, box: np.ndarray, pad: float = 0.3):
    """The ground under ``box`` (from :func:`world_box`), ``pad`` metres wider."""
    lo, hi = box[0].copy(), box[1].copy()
    lo[0] -= pad
    hi[0] += pad
    if scene.dim == 3:
        lo[2] -= pad
        hi[2] += pad
    return scene.ground(lo, hi)


class JumpView:
    """A motion (and optionally its :class:`~jumplab.controller.Jump`) drawn on a scene.

    Parameters
    ----------
    motion : Motion
    jump : Jump, optional
        Adds the target and the predicted path.
    scene : Scene, optional
        Default a new scene on ``backend`` of ``size`` pixels.
    trail : bool
        Grow a CoM trail coloured by stage.
    vectors : sequence of str
        Arrows to draw at the CoM: ``"velocity"``, ``"acceleration"``.
    label : bool
        Title with time and stage.
    frame : int
        First frame shown.
    """

    def __init__(self, motion: Any, *, jump: Any = None, scene: Scene | None = None,
                 backend: str = "mpl", size=(480, 320), trail: bool = True,
                 vectors=("velocity",), label: bool = True, frame: int = 0,
                 axes: bool = True):
        self.motion = motion
        self.jump = jump
        if scene is None:
            kw = {"axes": axes} if backend == "mpl" else {}
            scene = make_scene(motion.dim, backend, size=size, **kw)
        self.scene = scene
        extra = None
        if jump is not None:
            extra = np.concatenate([np.reshape(jump.target, (1, -1)),
                                    np.reshape(jump.path, (-1, motion.dim))])
        self.box = world_box(motion, extra)
        draw_ground(scene, self.box)
        self.context: list[Any] = []
        if jump is not None:
            self.context.append(draw_path(scene, jump.path))
            self.context.extend(draw_target(scene, jump.target))
        i = int(frame) % motion.n_frames
        self.trail = None
        if trail:
            self.trail = scene.points(motion.com[: i + 1],
                                      colour=stage_colour_list(motion.stages[: i + 1]),
                                      size=8.0, alpha=0.8)
        self.character = Character(scene, motion.rig, motion.positions[i], motion.tips[i])
        self._scales = {kind: vector_scale(motion, kind) for kind in vectors}
        self.vectors = {kind: draw_vector(scene, motion, i, kind) for kind in vectors}
        self.label = label
        scene.fit(self.box, margin=0.05)
        self.frame = i
        if label:
            self._title(i)

    def _title(self, i: int) -> None:
        stage = self.motion.stages[i]
        self.scene.title(f"t = {self.motion.times[i]:.2f} s   {stage.label}",
                         colour=STAGE_COLOURS[stage])

    def show(self, frame: int) -> JumpView:
        """Move every moving part to ``frame``."""
        m = self.motion
        i = int(frame) % m.n_frames
        self.character.update(m.positions[i], m.tips[i])
        if self.trail is not None:
            self.scene.update(self.trail, points=m.com[: i + 1],
                              colour=stage_colour_list(m.stages[: i + 1]))
        for kind, handle in self.vectors.items():
            v = com_vector(m, i, kind) * self._scales[kind]
            self.scene.update(handle, origins=m.com[i][None], vectors=v[None])
        if self.label:
            self._title(i)
        self.frame = i
        return self

    def image(self) -> np.ndarray:
        """The current frame's pixels (height, width, 3)."""
        return self.scene.image()

    def close(self) -> None:
        self.scene.close()
