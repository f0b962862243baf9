"""Gizmos: vectors, the windup sample cloud, the support polygon, the target and the path.

All draw on any :class:`~jumplab.viz.base.Scene`, in 2D or 3D.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from ..errors import JumpLabError
from .base import Handle, Scene, values_to_colours

VELOCITY = "#ff7f0e"
ACCELERATION = "#17becf"
FORCE = "#e377c2"
TARGET = "#d62728"
PATH = "#555555"


def vector_scale(motion: Any, kind: str) -> float:
    """Metres of arrow per unit of the CoM's velocity (0.15 s) or acceleration (the largest
    acceleration of the motion drawn 0.4 m long, at most 0.02 s²)."""
    if kind == "velocity":
        return 0.15
    if kind == "acceleration":
        peak = float(np.max(np.linalg.norm(motion.com_acceleration, axis=-1), initial=0.0))
        return min(0.02, 0.4 / peak) if peak > 0 else 0.02
    raise JumpLabError(f"unknown vector kind {kind!r}; choose 'velocity' or 'acceleration'")


def com_vector(motion: Any, frame: int, kind: str) -> np.ndarray:
    """The CoM's velocity or acceleration at ``frame``, shape (dim,)."""
    i = int(frame) % motion.n_frames
    if kind == "velocity":
        return motion.com_velocity[i]
    if kind == "acceleration":
        return motion.com_acceleration[i]
    raise JumpLabError(f"unknown vector kind {kind!r}; choose 'velocity' or 'acceleration'")


def draw_vector(scene: Scene, motion: Any, frame: int, kind: str = "velocity", *,
                scale: float | None = None, colour: Any = None) -> Handle:
    """The CoM's velocity (``kind="velocity"``) or acceleration (``"acceleration"``) at
    ``frame`` as an arrow from the CoM, ``scale`` metres per unit (default
    :func:`vector_scale`)."""
    v = com_vector(motion, frame, kind)
    s = vector_scale(motion, kind) if scale is None else float(scale)
    c = colour or (VELOCITY if kind == "velocity" else ACCELERATION)
    i = int(frame) % motion.n_frames
    return scene.arrows(motion.com[i][None], (v * s)[None], colour=c)


def muscle_anchors(motion: Any, frame: int) -> tuple[np.ndarray, np.ndarray]:
    """The two anchor points of every muscle at ``frame``, each shape (n_muscles, dim).

    A muscle spanning joints a-b-c is anchored at distance ``r1`` from b toward a and ``r2``
    from b toward c.
    """
    rig = motion.rig
    pos = motion.positions[int(frame) % motion.n_frames]
    names = list(rig.names)
    first, second = [], []
    for m in rig.muscles:
        a, b, c = (pos[names.index(j)] for j in m.joints)
        ua = (a - b) / max(np.linalg.norm(a - b), 1e-12)
        uc = (c - b) / max(np.linalg.norm(c - b), 1e-12)
        first.append(b + m.r1 * ua)
        second.append(b + m.r2 * uc)
    dim = motion.dim
    return (np.reshape(first, (-1, dim)), np.reshape(second, (-1, dim)))


def draw_muscle_forces(scene: Scene, motion: Any, frame: int, *, scale: float | None = None,
                       colour: Any = FORCE) -> Handle | None:
    """Each muscle's force at ``frame`` as two arrows at its anchors along the chord (pointing
    apart when it pushes), ``scale`` metres per newton (default: the largest force of the
    whole motion is drawn 0.25 m long). None if the rig has no muscles."""
    if not len(motion.rig.muscles):
        return None
    if scale is None:
        peak = float(np.max(np.abs(motion.muscle_forces))) if motion.muscle_forces.size else 0.0
        scale = 0.25 / peak if peak > 0 else 0.0
    pa, pc = muscle_anchors(motion, frame)
    f = motion.muscle_forces[int(frame) % motion.n_frames]
    chord = pa - pc
    u = chord / np.maximum(np.linalg.norm(chord, axis=1, keepdims=True), 1e-12)
    vec = u * (f * scale)[:, None]
    scene.segments(pa, pc, colour=colour, width=1.0, alpha=0.6)
    return scene.arrows(np.concatenate([pa, pc]), np.concatenate([vec, -vec]), colour=colour)


def draw_windup_cloud(scene: Scene, windup: Any, *, cmap: str = "viridis", size: float = 10.0,
                      chosen_colour: Any = TARGET) -> list[Handle]:
    """The windup pelvis samples (``windup.samples`` (n, dim)) coloured by
    ``windup.scores`` (n,), lower = better = darker; samples with a non-finite score
    (infeasible) in light grey; the chosen sample (``windup.chosen``) a large star."""
    samples = np.asarray(windup.samples, dtype=float)
    scores = np.asarray(windup.scores, dtype=float)
    finite = np.isfinite(scores)
    handles = []
    if (~finite).any():
        handles.append(scene.points(samples[~finite], colour="#cccccc", size=size * 0.6,
                                    alpha=0.6))
    if finite.any():
        shown = scores[finite]
        lo, hi = np.percentile(shown, [2, 98])
        colours = values_to_colours(np.clip(shown, lo, hi), cmap)
        handles.append(scene.points(samples[finite], colour=colours, size=size, alpha=0.85))
    handles.append(scene.points(samples[int(windup.chosen)][None], colour=chosen_colour,
                                size=size * 14, marker="*"))
    return handles


def draw_support(scene: Scene, motion: Any, frame: int, *, colour: Any = "#8c564b",
                 method: str = "hull") -> list[Handle]:
    """The support polygon at ``frame`` (a thick segment in 2D), the CoM's ground projection
    and a dashed drop line from the CoM to it."""
    i = int(frame) % motion.n_frames
    poly = motion.support_polygon(i, method=method)
    handles = []
    if motion.dim == 2:
        handles.append(scene.segments(poly[:1], poly[-1:], colour=colour, width=7.0, alpha=0.8))
    else:
        handles.append(scene.polygon(poly, colour=colour, alpha=0.35))
    proj = motion.com[i].copy()
    proj[1] = float(poly[:, 1].mean())
    handles.append(scene.points(proj[None], colour=colour, size=40.0, marker="x"))
    handles.append(scene.polyline(np.stack([motion.com[i], proj]), colour=colour, width=1.0,
                                  dashed=True))
    return handles


def draw_target(scene: Scene, target: Any, *, colour: Any = TARGET, radius: float = 0.08
                ) -> list[Handle]:
    """The jump target: a cross, and a ring on the ground in 3D."""
    t = np.asarray(target, dtype=float).ravel()
    if t.shape != (scene.dim,):
        raise JumpLabError(f"target must have {scene.dim} coordinates, got {t.shape[0]}")
    handles = [scene.points(t[None], colour=colour, size=80.0, marker="x")]
    if scene.dim == 3:
        a = np.linspace(0, 2 * np.pi, 33)
        ring = t + radius * np.stack([np.cos(a), np.zeros_like(a), np.sin(a)], axis=-1)
        handles.append(scene.polyline(ring, colour=colour, width=2.0))
    return handles


def draw_path(scene: Scene, path: Any, *, colour: Any = PATH, width: float = 1.2) -> Handle:
    """The predicted CoM path (k, dim) as a dashed line."""
    return scene.polyline(np.asarray(path, dtype=float), colour=colour, width=width, dashed=True)
