"""The drawing interface every backend implements.

A :class:`Scene` draws a handful of primitives in world coordinates (metres, y up, ``dim`` 2 or
3): segments, points, polylines, filled polygons, arrows and text. Everything in
:mod:`jumplab.viz` (characters, trails, ghosts, gizmos, handles) is written against these
primitives only, so the same call draws a 2D jump with matplotlib and a 3D jump with matplotlib
or pyvista.

Each primitive returns a :class:`Handle`; :meth:`Scene.update` moves its geometry without
rebuilding the scene (used by animations and sliders) and :meth:`Scene.remove` deletes it.

>>> rgba(["red", "#00ff00"]).shape
(2, 4)
"""

from __future__ import annotations

from abc import ABC, abstractmethod
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from ..errors import JumpLabError


@dataclass(eq=False)
class Handle:
    """A drawn primitive: its kind, the backend object(s) and the style it was drawn with."""

    kind: str
    obj: Any
    style: dict[str, Any] = field(default_factory=dict)


def rgba(colour: Any, n: int | None = None, alpha: float | None = None) -> np.ndarray:
    """Colours as an RGBA array, shape (n, 4) with values in [0, 1].

    ``colour`` is one matplotlib colour or a sequence of them; a single colour is repeated
    ``n`` times. ``alpha`` (if given) replaces the alpha channel.
    """
    from matplotlib.colors import to_rgba_array

    out = np.array(to_rgba_array(colour), dtype=float)
    if n is not None and out.shape[0] == 1:
        out = np.repeat(out, n, axis=0)
    if alpha is not None:
        out[:, 3] = alpha
    return out


def values_to_colours(values: Any, cmap: str = "viridis", vmin=None, vmax=None) -> np.ndarray:
    """Map scalar values, shape (n,), through a matplotlib colour map to RGBA (n, 4)."""
    import matplotlib as mpl

    v = np.asarray(values, dtype=float)
    lo = float(np.min(v)) if vmin is None else float(vmin)
    hi = float(np.max(v)) if vmax is None else float(vmax)
    span = hi - lo if hi > lo else 1.0
    return np.asarray(mpl.colormaps[cmap]((v - lo) / span), dtype=float)


def as_points(points: Any, dim: int, what: str = "points") -> np.ndarray:
    """Check and return ``points`` as a float array of shape (k, dim)."""
    p = np.asarray(points, dtype=float)
    if p.ndim == 1:
        p = p[None, :]
    if p.ndim != 2 or p.shape[1] != dim:
        raise JumpLabError(f"{what} must have shape (k, {dim}) in this {dim}D scene, got {p.shape}")
    if not np.all(np.isfinite(p)):
        raise JumpLabError(f"{what} hold a non-finite value")
    return p


class Scene(ABC):
    """A 2D or 3D drawing surface with world coordinates in metres, y up.

    Parameters
    ----------
    dim : int
        2 or 3.
    """

    #: name of the backend, "mpl" or "pyvista"
    backend = "base"

    def __init__(self, dim: int):
        if dim not in (2, 3):
            raise JumpLabError(f"a scene is 2D or 3D, got dim={dim!r}")
        self.dim = int(dim)
        self._bounds: np.ndarray | None = None

    # -- primitives -----------------------------------------------------------------------
    @abstractmethod
    def segments(self, starts, ends, *, colour="k", width=2.0, alpha=1.0, radius=None) -> Handle:
        """Line segments from ``starts`` (k, dim) to ``ends`` (k, dim); tubes in pyvista."""

    @abstractmethod
    def points(self, points, *, colour="k", size=20.0, alpha=1.0, marker="o") -> Handle:
        """Markers at ``points`` (k, dim); ``colour`` one colour or one per point."""

    @abstractmethod
    def polyline(self, points, *, colour="k", width=1.5, alpha=1.0, dashed=False) -> Handle:
        """A connected line through ``points`` (k, dim)."""

    @abstractmethod
    def polygon(self, points, *, colour="C0", alpha=0.3) -> Handle:
        """A filled polygon with vertices ``points`` (k, dim), in order."""

    @abstractmethod
    def arrows(self, origins, vectors, *, colour="k", width=1.5, alpha=1.0) -> Handle:
        """Arrows from ``origins`` (k, dim) along ``vectors`` (k, dim), in metres."""

    @abstractmethod
    def text(self, position, label: str, *, colour="k", size=9.0) -> Handle:
        """A text label at ``position`` (dim,)."""

    @abstractmethod
    def title(self, label: str, *, colour="k") -> None:
        """A title for the whole scene."""

    @abstractmethod
    def update(self, handle: Handle, **geometry: Any) -> None:
        """Change a primitive's geometry: ``starts``/``ends``, ``points``, ``origins``/``vectors``
        (the same keywords as the call that drew it), ``alpha`` or ``colour``."""

    @abstractmethod
    def remove(self, handle: Handle) -> None:
        """Delete a primitive."""

    @abstractmethod
    def _apply_view(self, lo: np.ndarray, hi: np.ndarray) -> None:
        """Set the visible world box."""

    @abstractmethod
    def image(self) -> np.ndarray:
        """The rendered scene as an RGB image, shape (height, width, 3), uint8."""

    @abstractmethod
    def save(self, path: str | Path, format: str | None = None) -> Path:
        """Write the scene to ``path`` (png; svg and pdf for matplotlib) with stable bytes."""

    @abstractmethod
    def close(self) -> None:
        """Free the backend's resources."""

    # -- shared helpers -------------------------------------------------------------------
    def ground(self, lo, hi, *, height: float = 0.0, colour="0.55") -> Handle:
        """The ground between world points ``lo`` and ``hi`` (only x, and z in 3D, are used)."""
        lo = np.asarray(lo, dtype=float)
        hi = np.asarray(hi, dtype=float)
        if self.dim == 2:
            return self.polyline([[lo[0], height], [hi[0], height]], colour=colour, width=1.2)
        corners = [
            [lo[0], height, lo[2]],
            [hi[0], height, lo[2]],
            [hi[0], height, hi[2]],
            [lo[0], height, hi[2]],
        ]
        return self.polygon(corners, colour=colour, alpha=0.25)

    def arc(self, centre, start, end_angle: float, normal=None, *, colour="k", width=1.0,
            alpha=1.0, n: int = 24) -> Handle:
        """An arc around ``centre`` starting at the vector ``start`` (dim,), sweeping
        ``end_angle`` radians about ``normal`` (3D; +z in 2D). Drawn as a polyline."""
        c = np.asarray(centre, dtype=float)
        s = np.asarray(start, dtype=float)
        a = np.linspace(0.0, float(end_angle), n)
        if self.dim == 2:
            ca, sa = np.cos(a), np.sin(a)
            pts = c + np.stack([ca * s[0] - sa * s[1], sa * s[0] + ca * s[1]], axis=-1)
        else:
            k = np.asarray([0.0, 0.0, 1.0] if normal is None else normal, dtype=float)
            k = k / np.linalg.norm(k)
            ca, sa = np.cos(a)[:, None], np.sin(a)[:, None]
            pts = c + s * ca + np.cross(k, s) * sa + np.outer(1 - np.cos(a), k * (k @ s))
        return self.polyline(pts, colour=colour, width=width, alpha=alpha)

    def include(self, points) -> None:
        """Grow the view so that ``points`` (k, dim) are visible."""
        p = as_points(points, self.dim)
        lo, hi = p.min(axis=0), p.max(axis=0)
        if self._bounds is None:
            self._bounds = np.stack([lo, hi])
        else:
            self._bounds = np.stack([np.minimum(self._bounds[0], lo),
                                     np.maximum(self._bounds[1], hi)])

    def fit(self, points=None, margin: float = 0.15, only: bool = False) -> None:
        """Set the view to the points included so far and ``points`` (only ``points`` when
        ``only``), plus ``margin`` metres."""
        if points is not None:
            if only:
                self._bounds = None
            self.include(points)
        if self._bounds is None:
            return
        lo, hi = self._bounds[0] - margin, self._bounds[1] + margin
        self._apply_view(lo, hi)

    def png_bytes(self) -> bytes:
        """The rendered scene as PNG bytes (no metadata, so equal scenes give equal bytes)."""
        import io

        from PIL import Image

        buf = io.BytesIO()
        Image.fromarray(self.image()).save(buf, format="PNG")
        return buf.getvalue()

    def _repr_png_(self) -> bytes:  # shown by Jupyter when a scene ends a cell
        return self.png_bytes()

    def __enter__(self) -> Scene:
        return self

    def __exit__(self, *exc: Any) -> None:
        self.close()


def make_scene(dim: int, backend: str = "mpl", **kwargs: Any) -> Scene:
    """A scene for ``dim`` 2 or 3 on ``backend`` ``"mpl"`` or ``"pyvista"`` (3D only).

    Keyword arguments go to the backend (``size=(width, height)`` pixels, ``ax=`` an existing
    matplotlib axes, ``dpi=``).

    >>> s = make_scene(2)
    >>> s.backend, s.dim
    ('mpl', 2)
    >>> s.close()
    """
    if backend == "mpl":
        from .mpl import MplScene

        return MplScene(dim, **kwargs)
    if backend == "pyvista":
        if dim != 3:
            raise JumpLabError("the pyvista backend draws 3D scenes only; use backend='mpl' in 2D")
        from .pv import PvScene

        return PvScene(**kwargs)
    raise JumpLabError(f"unknown backend {backend!r}; choose 'mpl' or 'pyvista'")
