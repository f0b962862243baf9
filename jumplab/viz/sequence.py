"""Frame sequences for print: a strip or grid of frames, each labelled with time and stage.

With matplotlib each cell is a real axes (vector output in svg/pdf); with pyvista each cell is
an off-screen render placed in a matplotlib grid. Every cell has the same scale and follows the
character.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from ..errors import JumpLabError
from ..stages import STAGE_COLOURS
from .character import Character
from .gizmos import draw_target
from .mpl import MplScene, new_figure
from .trails import key_frames
from .view import draw_ground, world_box


def _cell_box(motion: Any, i: int, half: float) -> np.ndarray:
    c = motion.root_position[i].copy()
    lo = c - half
    hi = c + half
    lo[1], hi[1] = -0.05, max(2 * half - 0.05, motion.positions[i][:, 1].max() + 0.05)
    return np.stack([lo, hi])


def frame_sequence(motion: Any, frames: Any = None, *, n: int = 6, cols: int | None = None,
                   backend: str = "mpl", cell=(150, 200), jump: Any = None):
    """A grid of frames (default :func:`~jumplab.viz.trails.key_frames`), ``cols`` per row
    (default all in one strip), each titled with its time and stage in the stage's colour.

    Returns
    -------
    matplotlib.figure.Figure
    """
    frames = key_frames(motion, n) if frames is None else [int(i) for i in frames]
    if not frames:
        raise JumpLabError("a frame sequence needs at least one frame")
    for i in frames:
        if not 0 <= i < motion.n_frames:
            raise JumpLabError(f"frame {i} is outside the motion's {motion.n_frames} frames")
    cols = len(frames) if cols is None else max(1, int(cols))
    rows = -(-len(frames) // cols)
    title_px = 34
    fig = new_figure((cols * cell[0], rows * (cell[1] + title_px)), dpi=100)
    height = float(getattr(motion.rig, "height", np.ptp(motion.positions[0][:, 1]) * 1.1))
    half = (0.62 if motion.dim == 2 else 0.5) * height
    box = world_box(motion)
    render = None
    if backend == "pyvista":
        from .pv import PvScene

        render = PvScene(size=(cell[0] * 2, cell[1] * 2))
        draw_ground(render, box)
        if jump is not None:
            draw_target(render, jump.target)
        char = Character(render, motion.rig, motion.positions[frames[0]], motion.tips[frames[0]])
    elif backend != "mpl":
        raise JumpLabError(f"unknown backend {backend!r}; choose 'mpl' or 'pyvista'")
    for k, i in enumerate(frames):
        stage = motion.stages[i]
        title = f"t = {motion.times[i]:.2f} s\n{stage.label}"
        cb = _cell_box(motion, i, half)
        if render is None:
            proj = "3d" if motion.dim == 3 else None
            ax = fig.add_subplot(rows, cols, k + 1, projection=proj)
            scene = MplScene(motion.dim, ax=ax, axes=False)
            draw_ground(scene, box)
            if jump is not None:
                draw_target(scene, jump.target)
            Character(scene, motion.rig, motion.positions[i], motion.tips[i],
                      colour=STAGE_COLOURS[stage])
            scene._apply_view(cb[0], cb[1])
        else:
            char.update(motion.positions[i], motion.tips[i])
            render._apply_view(cb[0], cb[1])
            ax = fig.add_subplot(rows, cols, k + 1)
            ax.imshow(render.image(), interpolation="antialiased")
            ax.set_axis_off()
        ax.set_title(title, color=STAGE_COLOURS[stage], fontsize=8)
    if render is not None:
        render.close()
    fig_h = rows * (cell[1] + title_px)
    fig.subplots_adjust(left=0.01, right=0.99, bottom=0.01, top=1 - title_px / fig_h,
                        wspace=0.05, hspace=title_px / cell[1])
    return fig
