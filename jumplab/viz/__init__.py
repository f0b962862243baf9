"""Seeing the jump: one drawing interface for 2D and 3D, matplotlib and pyvista.

Every picture is built from a :class:`Scene` (``make_scene(dim, backend)``) and functions that
draw a :class:`~jumplab.motion.Motion` on any scene, so the same calls draw a 2D and a 3D jump:

- :class:`Character` / :func:`draw_character`: stick figure (2D), tubes and spheres (pyvista);
- :func:`draw_trail`, :func:`draw_ghosts`, :func:`draw_composite`: many frames in one picture;
- :func:`frame_sequence`: a labelled strip or grid of frames for print;
- :func:`animate` (``FuncAnimation``, ``to_jshtml``), :func:`write_gif` (matplotlib or pyvista);
- gizmos: :func:`draw_vector`, :func:`draw_muscle_forces`, :func:`draw_windup_cloud`,
  :func:`draw_support`, :func:`draw_target`, :func:`draw_path`;
- handles: :func:`draw_limits` (limit arcs) and :func:`limit_editor` (sliders);
- :class:`JumpView`: a jump ready to step through frames.

pyvista is imported only when a pyvista scene is made.

>>> from jumplab import viz
>>> scene = viz.make_scene(2, size=(200, 150))
>>> _ = scene.polyline([[0, 0], [1, 0.5]])
>>> scene.image().shape
(150, 200, 3)
"""

from __future__ import annotations

from .animate import animate, gif_frames, render_frames, save_animation, write_gif
from .base import Handle, Scene, make_scene
from .character import Character, draw_character
from .gizmos import (
    draw_muscle_forces,
    draw_path,
    draw_support,
    draw_target,
    draw_vector,
    draw_windup_cloud,
)
from .handles import LimitEditor, draw_limits, limit_arcs, limit_editor
from .mpl import MplScene, save_figure
from .sequence import frame_sequence
from .trails import draw_composite, draw_ghosts, draw_trail, key_frames
from .view import JumpView

__all__ = [
    "Character",
    "Handle",
    "JumpView",
    "LimitEditor",
    "MplScene",
    "Scene",
    "animate",
    "draw_character",
    "draw_composite",
    "draw_ghosts",
    "draw_limits",
    "draw_muscle_forces",
    "draw_path",
    "draw_support",
    "draw_target",
    "draw_trail",
    "draw_vector",
    "draw_windup_cloud",
    "frame_sequence",
    "gif_frames",
    "key_frames",
    "limit_arcs",
    "limit_editor",
    "make_scene",
    "render_frames",
    "save_animation",
    "save_figure",
    "write_gif",
]
