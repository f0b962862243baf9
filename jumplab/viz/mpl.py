"""The matplotlib backend: 2D scenes and simple 3D scenes (mplot3d, y up).

Figures are built with :class:`matplotlib.figure.Figure` and an Agg canvas, never through
``pyplot``, so nothing global changes and nothing opens a window.

>>> s = MplScene(2, size=(160, 120))
>>> h = s.segments([[0, 0]], [[1, 1]])
>>> s.update(h, starts=[[0, 0]], ends=[[1, 0]])
>>> s.image().shape
(120, 160, 3)
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np

from ..errors import JumpLabError
from .base import Handle, Scene, as_points, rgba

#: keyword arguments that make saved files byte-stable, per format
SAVE_METADATA = {
    "png": {"Software": None},
    "svg": {"Date": None},
    "pdf": {"CreationDate": None, "ModDate": None},
}
STABLE_RC = {"svg.hashsalt": "jumplab", "svg.fonttype": "path", "pdf.compression": 6}
#: Markers matplotlib draws with lines only (no face), and the line width they get, points.
LINE_MARKERS = frozenset({"x", "+", "|", "_", "1", "2", "3", "4"})
LINE_MARKER_WIDTH = 1.5


def save_figure(fig: Any, path: str | Path, format: str | None = None, dpi: float | None = None):
    """Save a matplotlib figure with stable bytes (no dates or version strings in metadata).

    Returns
    -------
    pathlib.Path
        The file written.
    """
    import matplotlib as mpl

    path = Path(path)
    fmt = (format or path.suffix.lstrip(".") or "png").lower()
    if fmt not in SAVE_METADATA:
        raise JumpLabError(f"unknown figure format {fmt!r}; choose png, svg or pdf")
    with mpl.rc_context(STABLE_RC):
        fig.savefig(path, format=fmt, metadata=SAVE_METADATA[fmt], dpi=dpi or fig.dpi)
    return path


def new_figure(size=(640, 400), dpi: float = 100.0):
    """A pyplot-free figure of ``size`` pixels (width, height) with an Agg canvas."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    fig = Figure(figsize=(size[0] / dpi, size[1] / dpi), dpi=dpi)
    FigureCanvasAgg(fig)
    return fig


class MplScene(Scene):
    """A scene on a matplotlib axes (2D) or mplot3d axes (3D, y vertical).

    Parameters
    ----------
    dim : int
        2 or 3.
    ax : matplotlib Axes, optional
        Draw into this axes (its figure is then owned by the caller); default a new figure.
    size : (int, int)
        Width and height in pixels of a new figure.
    dpi : float
        Resolution of a new figure.
    axes : bool
        Show the axes frame, ticks and labels (default True).
    """

    backend = "mpl"

    def __init__(self, dim: int = 2, *, ax: Any = None, size=(640, 400), dpi: float = 100.0,
                 axes: bool = True, elev: float = 18.0, azim: float = -60.0):
        super().__init__(dim)
        self._own = ax is None
        self._view: tuple[np.ndarray, np.ndarray] | None = None
        if ax is None:
            self.fig = new_figure(size, dpi)
            if dim == 3:
                ax = self.fig.add_subplot(projection="3d")
            else:
                ax = self.fig.add_axes((0.14, 0.12, 0.82, 0.8) if axes else (0, 0, 1, 1))
        else:
            self.fig = ax.figure
        self.ax = ax
        if dim == 3:
            if not hasattr(ax, "zaxis"):
                raise JumpLabError("a 3D MplScene needs an axes made with projection='3d'")
            ax.view_init(elev=elev, azim=azim, vertical_axis="y")
            ax.set_proj_type("ortho")
        if axes:
            ax.set_xlabel("x (m)")
            ax.set_ylabel("y (m)")
            if dim == 3:
                ax.set_zlabel("z (m)")
        else:
            ax.set_axis_off()

    # -- primitives -----------------------------------------------------------------------
    def segments(self, starts, ends, *, colour="k", width=2.0, alpha=1.0, radius=None) -> Handle:
        a = as_points(starts, self.dim, "segment starts")
        b = as_points(ends, self.dim, "segment ends")
        segs = np.stack([a, b], axis=1)
        c = rgba(colour, len(segs), alpha)
        if self.dim == 2:
            from matplotlib.collections import LineCollection

            coll = LineCollection(segs, colors=c, linewidths=width, capstyle="round", zorder=3)
            self.ax.add_collection(coll)
        else:
            from mpl_toolkits.mplot3d.art3d import Line3DCollection

            coll = Line3DCollection(segs, colors=c, linewidths=width)
            self.ax.add_collection3d(coll)
        self.include(np.concatenate([a, b]))
        return Handle("segments", coll)

    def points(self, points, *, colour="k", size=20.0, alpha=1.0, marker="o") -> Handle:
        p = as_points(points, self.dim)
        c = rgba(colour, len(p), alpha)
        # a marker drawn only by its lines (a cross) needs a line width to show at all
        lw = LINE_MARKER_WIDTH if marker in LINE_MARKERS else 0
        if self.dim == 2:
            art = self.ax.scatter(p[:, 0], p[:, 1], s=size, c=c, marker=marker, zorder=4,
                                  linewidths=lw)
        else:
            art = self.ax.scatter(p[:, 0], p[:, 1], p[:, 2], s=size, c=c, marker=marker,
                                  depthshade=False, linewidths=lw)
        self.include(p)
        return Handle("points", art)

    def polyline(self, points, *, colour="k", width=1.5, alpha=1.0, dashed=False) -> Handle:
        p = as_points(points, self.dim)
        ls = "--" if dashed else "-"
        (line,) = self.ax.plot(*p.T, color=colour, lw=width, alpha=alpha, ls=ls)
        self.include(p)
        return Handle("polyline", line)

    def polygon(self, points, *, colour="C0", alpha=0.3) -> Handle:
        p = as_points(points, self.dim)
        if self.dim == 2:
            from matplotlib.patches import Polygon

            patch = Polygon(p, closed=True, facecolor=colour, alpha=alpha, edgecolor=colour,
                            zorder=2)
            self.ax.add_patch(patch)
        else:
            from mpl_toolkits.mplot3d.art3d import Poly3DCollection

            patch = Poly3DCollection([p], facecolors=rgba(colour, 1, alpha), edgecolors=colour)
            self.ax.add_collection3d(patch)
        self.include(p)
        return Handle("polygon", patch)

    def arrows(self, origins, vectors, *, colour="k", width=1.5, alpha=1.0) -> Handle:
        o = as_points(origins, self.dim, "arrow origins")
        v = as_points(vectors, self.dim, "arrow vectors")
        if len(o) != len(v):
            raise JumpLabError(f"{len(o)} arrow origins but {len(v)} vectors")
        style = {"colour": colour, "width": width, "alpha": alpha}
        self.include(np.concatenate([o, o + v]))
        return Handle("arrows", self._quiver(o, v, **style), style)

    def _quiver(self, o, v, colour, width, alpha):
        c = rgba(colour, len(o), alpha)
        if self.dim == 2:
            return self.ax.quiver(o[:, 0], o[:, 1], v[:, 0], v[:, 1], angles="xy",
                                  scale_units="xy", scale=1.0, color=c, width=0.004 * width,
                                  zorder=5)
        return self.ax.quiver(*o.T, *v.T, colors=c, linewidths=width, arrow_length_ratio=0.2)

    def text(self, position, label: str, *, colour="k", size=9.0) -> Handle:
        p = np.asarray(position, dtype=float).ravel()
        return Handle("text", self.ax.text(*p[: self.dim], label, color=colour, fontsize=size))

    def title(self, label: str, *, colour="k") -> None:
        self.ax.set_title(label, color=colour, fontsize=10)
        if self._own and self.dim == 2:
            # leave room for every line of the title, then redo the equal-aspect view
            lines = label.count("\n") + 1
            fig_h = self.fig.get_size_inches()[1] * self.fig.dpi
            box = self.ax.get_position()
            top = 1.0 - (10 + 15 * lines) / fig_h
            self.ax.set_position((box.x0, box.y0, box.width, max(top - box.y0, 0.2)))
            if self._view is not None:
                self._apply_view(*self._view)

    # -- changes --------------------------------------------------------------------------
    def update(self, handle: Handle, **geometry: Any) -> None:
        kind, art = handle.kind, handle.obj
        alpha = geometry.pop("alpha", None)
        colour = geometry.pop("colour", None)
        if kind == "segments":
            if geometry:
                segs = np.stack([as_points(geometry["starts"], self.dim),
                                 as_points(geometry["ends"], self.dim)], axis=1)
                art.set_segments(segs)
        elif kind == "points":
            if geometry:
                p = as_points(geometry["points"], self.dim)
                if self.dim == 2:
                    art.set_offsets(p)
                else:
                    art._offsets3d = (p[:, 0], p[:, 1], p[:, 2])
        elif kind == "polyline":
            if geometry:
                p = as_points(geometry["points"], self.dim)
                art.set_data_3d(*p.T) if self.dim == 3 else art.set_data(p[:, 0], p[:, 1])
        elif kind == "polygon":
            if geometry:
                p = as_points(geometry["points"], self.dim)
                art.set_xy(p) if self.dim == 2 else art.set_verts([p])
        elif kind == "arrows":
            if geometry:
                o = as_points(geometry["origins"], self.dim)
                v = as_points(geometry["vectors"], self.dim)
                if self.dim == 2 and len(o) == len(art.X):
                    art.set_offsets(o)
                    art.set_UVC(v[:, 0], v[:, 1])
                else:
                    art.remove()
                    handle.obj = art = self._quiver(o, v, **handle.style)
        elif kind == "text":
            if "label" in geometry:
                art.set_text(geometry["label"])
            if "position" in geometry:
                p = np.asarray(geometry["position"], dtype=float).ravel()
                art.set_position(p[:2])
                if self.dim == 3:
                    art.set_3d_properties(p[2])
        else:  # pragma: no cover - every kind is handled above
            raise JumpLabError(f"cannot update a {kind!r} handle")
        if colour is not None:
            art.set_color(colour)
        if alpha is not None:
            art.set_alpha(alpha)

    def remove(self, handle: Handle) -> None:
        handle.obj.remove()

    def _apply_view(self, lo: np.ndarray, hi: np.ndarray) -> None:
        self._view = (np.array(lo, dtype=float), np.array(hi, dtype=float))
        if self.dim == 2:
            # grow the shorter side so that one metre is as long across as up
            bbox = self.ax.get_position()
            w_in, h_in = self.fig.get_size_inches()
            box_aspect = (bbox.height * h_in) / max(bbox.width * w_in, 1e-9)
            (x0, y0), (x1, y1) = lo[:2], hi[:2]
            w, h = max(x1 - x0, 1e-6), max(y1 - y0, 1e-6)
            if h / w < box_aspect:
                pad = (w * box_aspect - h) / 2
                y0, y1 = y0 - pad, y1 + pad
            else:
                pad = (h / box_aspect - w) / 2
                x0, x1 = x0 - pad, x1 + pad
            self.ax.set_xlim(x0, x1)
            self.ax.set_ylim(y0, y1)
            self.ax.set_aspect("equal", adjustable="box")
        else:
            self.ax.set_xlim(lo[0], hi[0])
            self.ax.set_ylim(lo[1], hi[1])
            self.ax.set_zlim(lo[2], hi[2])
            self.ax.set_box_aspect(np.maximum(hi - lo, 1e-3))

    # -- output ---------------------------------------------------------------------------
    def draw(self) -> None:
        """Render the figure's canvas (after updates)."""
        self.fig.canvas.draw()

    def image(self) -> np.ndarray:
        self.fig.canvas.draw()
        return np.asarray(self.fig.canvas.buffer_rgba())[..., :3].copy()

    def png_bytes(self) -> bytes:
        """The figure as PNG bytes (stable metadata), e.g. for an ipywidgets Image."""
        import io

        import matplotlib as mpl

        buf = io.BytesIO()
        with mpl.rc_context(STABLE_RC):
            self.fig.savefig(buf, format="png", metadata=SAVE_METADATA["png"])
        return buf.getvalue()

    def save(self, path: str | Path, format: str | None = None) -> Path:
        return save_figure(self.fig, path, format)

    def close(self) -> None:
        if self._own:
            self.fig.clear()
