"""Animations: matplotlib ``FuncAnimation`` for notebooks (``to_jshtml``) and GIF files.

A GIF from matplotlib goes through ``PillowWriter``; a GIF from pyvista collects off-screen
screenshots and writes them with Pillow. Both play at ``fps`` frames per second of motion time.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np

from ..errors import JumpLabError
from .view import JumpView


def gif_frames(motion: Any, fps: float) -> np.ndarray:
    """Indices of the motion frames to show at ``fps`` output frames per second (the last
    frame always included)."""
    fps = float(fps)
    if not np.isfinite(fps) or fps <= 0:
        raise JumpLabError(f"animation fps must be a positive number, got {fps!r}")
    step = max(motion.fps / fps, 1.0)
    idx = np.unique(np.rint(np.arange(0, motion.n_frames, step)).astype(int))
    idx = idx[idx < motion.n_frames]
    if idx[-1] != motion.n_frames - 1:
        idx = np.append(idx, motion.n_frames - 1)
    return idx


def animate(motion: Any, *, jump: Any = None, fps: float = 30.0, size=(480, 320),
            **view: Any):
    """A matplotlib ``FuncAnimation`` of ``motion`` at ``fps`` (call ``.to_jshtml()`` in a
    notebook, or :func:`save_animation` for a GIF). Keywords go to :class:`JumpView`.

    Returns
    -------
    matplotlib.animation.FuncAnimation
        With the view as its ``view`` attribute.
    """
    from matplotlib.animation import FuncAnimation

    jv = JumpView(motion, jump=jump, backend="mpl", size=size, **view)
    frames = gif_frames(motion, fps)

    def step(i):
        jv.show(int(i))
        return []

    anim = FuncAnimation(jv.scene.fig, step, frames=list(frames), interval=1000.0 / fps,
                         blit=False, repeat=True, cache_frame_data=False)
    anim.view = jv
    return anim


def save_animation(anim: Any, path: str | Path, fps: float = 30.0) -> Path:
    """Write a matplotlib animation as a GIF with ``PillowWriter``."""
    from matplotlib.animation import PillowWriter

    path = Path(path)
    anim.save(path, writer=PillowWriter(fps=fps))
    return path


def write_images_gif(images: list[np.ndarray], path: str | Path, fps: float = 30.0,
                     colours: int = 64) -> Path:
    """Write RGB images (each (h, w, 3) uint8) as a looping GIF with Pillow."""
    from PIL import Image

    if not images:
        raise JumpLabError("no frames to write to the GIF")
    path = Path(path)
    frames = [Image.fromarray(np.asarray(im, dtype=np.uint8)).quantize(
        colors=colours, method=Image.Quantize.MEDIANCUT, dither=Image.Dither.NONE)
        for im in images]
    frames[0].save(path, format="GIF", save_all=True, append_images=frames[1:],
                   duration=int(round(1000.0 / fps)), loop=0, optimize=False)
    return path


def render_frames(motion: Any, frames: Any = None, *, backend: str = "mpl", jump: Any = None,
                  size=(480, 320), **view: Any) -> list[np.ndarray]:
    """Pixels of each of ``frames`` (default every frame) on ``backend``, one view reused."""
    frames = range(motion.n_frames) if frames is None else frames
    jv = JumpView(motion, jump=jump, backend=backend, size=size, **view)
    try:
        return [jv.show(int(i)).image() for i in frames]
    finally:
        jv.close()


def write_gif(motion: Any, path: str | Path, *, backend: str = "mpl", fps: float = 20.0,
              jump: Any = None, size=(320, 240), **view: Any) -> Path:
    """Write ``motion`` as a GIF at ``fps``: matplotlib through ``PillowWriter``, pyvista through
    off-screen screenshots."""
    if backend == "mpl":
        anim = animate(motion, jump=jump, fps=fps, size=size, **view)
        try:
            return save_animation(anim, path, fps)
        finally:
            anim.view.close()
    images = render_frames(motion, gif_frames(motion, fps), backend=backend, jump=jump,
                           size=size, **view)
    return write_images_gif(images, path, fps)
