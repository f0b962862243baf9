"""The base of every slider panel: controls, a figure whose artists they update, a result.

A :class:`Panel` holds a dict of ipywidgets controls, a matplotlib figure (made with
:class:`matplotlib.figure.Figure`, so it never shows up twice in a notebook) and ``result``, a
dict of the numbers the current slider values give. Moving a slider calls :meth:`Panel.update`,
which recomputes ``result`` and moves the existing artists (``set_data``, ``set_offsets``,
``set_height`` ...) instead of drawing a new figure; the rendered image is then pushed into an
``ipywidgets.Output``. Observers fire synchronously, so a test sets ``panel.sliders["x"].value``
and asserts on ``panel.result`` and :meth:`Panel.snapshot` at once, without a browser.

>>> import ipywidgets as w
>>> class Square(Panel):
...     def build(self):
...         self.add_slider("x", w.FloatSlider(value=2.0, min=0.0, max=5.0))
...         ax = self.fig.add_subplot()
...         self.line, = ax.plot([0, 1], [0, 1])
...     def compute(self, x):
...         self.line.set_ydata([0, x * x])
...         return {"square": x * x}
>>> p = Square()
>>> p.result["square"]
4.0
>>> p.set(x=3.0)                 # returns None: a cell ending in it shows nothing more
>>> p.result["square"]
9.0

Readouts use plain fixed decimals with their unit, never scientific notation:

>>> vector_text([-0.0689, 0.998, 5.4e-19], "m")
'(-0.069, 0.998, 0.000) m'
"""

from __future__ import annotations

import io
from typing import Any

import numpy as np

__all__ = ["Panel", "deg_slider", "float_slider", "int_slider", "vector_text"]

#: resolution of a panel's figure (pixels per inch): the PNG is shown at this size
PANEL_DPI = 100.0
#: the smallest font of a panel's figure in points (8 pt at 100 dpi is 11 pixels)
MIN_FONT = 8.0
#: matplotlib settings a panel's figure is built with, whatever the notebook's backend set
PANEL_RC = {
    "font.size": 9.0,
    "legend.fontsize": MIN_FONT,
    "axes.titlesize": 10.0,
    "axes.labelsize": 9.0,
    "xtick.labelsize": MIN_FONT,
    "ytick.labelsize": MIN_FONT,
    "figure.facecolor": "white",
    "savefig.facecolor": "white",
    "figure.dpi": PANEL_DPI,
}
#: widest panel figure in inches (880 pixels): wider ones are scaled down whole, so the image
#: fits a notebook's output area on a 1280-pixel screen without the browser shrinking it
MAX_WIDTH = 8.8
#: width of a slider's track in pixels (the description column comes in front of it)
TRACK_WIDTH = 340


def vector_text(v, unit: str = "", decimals: int = 3) -> str:
    """A vector as plain fixed decimals with its unit: ``(0.120, -0.350) m``.

    Parameters
    ----------
    v : array_like, shape (k,)
    unit : str
        Appended after a space (none when empty).
    decimals : int
        Digits after the point; -0.000 is written 0.000.
    """
    a = np.asarray(v, dtype=float).ravel()
    parts = []
    for x in a:
        t = f"{x:.{decimals}f}"
        if float(t) == 0.0:
            t = f"{0.0:.{decimals}f}"
        parts.append(t)
    text = "(" + ", ".join(parts) + ")"
    return f"{text} {unit}" if unit else text


def float_slider(value: float, lo: float, hi: float, step: float, description: str,
                 readout_format: str = ".2f"):
    """A FloatSlider that updates on release (``continuous_update=False``)."""
    import ipywidgets as w

    return w.FloatSlider(value=value, min=lo, max=hi, step=step, description=description,
                         readout_format=readout_format, continuous_update=False,
                         style={"description_width": "initial"},
                         layout=w.Layout(width="420px"))  # a panel aligns its controls


def deg_slider(value_deg: float, lo: float, hi: float, description: str, step: float = 1.0):
    """An angle slider in degrees (the panel converts to radians)."""
    return float_slider(value_deg, lo, hi, step, description, readout_format=".0f")


def int_slider(value: int, lo: int, hi: int, description: str, step: int = 1):
    """An IntSlider that updates on release."""
    import ipywidgets as w

    return w.IntSlider(value=value, min=lo, max=hi, step=step, description=description,
                       continuous_update=False, style={"description_width": "initial"},
                       layout=w.Layout(width="420px"))


class Panel:
    """Controls + figure + result; subclasses fill :meth:`build` and :meth:`compute`.

    Parameters
    ----------
    figsize : (float, float)
        Figure size in inches (scaled down whole to at most :data:`MAX_WIDTH` wide); the
        figure is rendered at :data:`PANEL_DPI` pixels per inch with fonts of at least
        :data:`MIN_FONT` points.
    render : bool
        Push a PNG of the figure into :attr:`output` after each update (True in notebooks;
        tests may turn it off to save time).

    Attributes
    ----------
    sliders : dict of str -> ipywidgets.Widget
        The controls, by the keyword :meth:`compute` receives their value under.
    fig : matplotlib.figure.Figure
        The figure; its artists are created once in :meth:`build` and moved by :meth:`compute`.
    result : dict
        What the current control values give (numbers a notebook or a test can check).
    output : ipywidgets.Output
        Where the rendered figure is shown.
    widget : ipywidgets.VBox
        The controls, a text readout and the figure, ready to ``display``. The controls share
        one description width, so their tracks line up.
    """

    #: Text readout lines: (result key, format string); empty for none.
    readout: tuple[tuple[str, str], ...] = ()

    def __init__(self, figsize: tuple[float, float] = (8.0, 3.6), render: bool = True,
                 **options: Any):
        import ipywidgets as w
        import matplotlib as mpl
        from matplotlib.figure import Figure

        self.options = options
        self.render = render
        self.sliders: dict[str, Any] = {}
        self.result: dict[str, Any] = {}
        self.updates = 0
        self.output = w.Output()
        self.text = w.HTML()
        scale = min(1.0, MAX_WIDTH / float(figsize[0]))
        figsize = (float(figsize[0]) * scale, float(figsize[1]) * scale)
        with mpl.rc_context(PANEL_RC):
            self.fig = Figure(figsize=figsize, dpi=PANEL_DPI, layout="constrained")
            self.build()
        self.fig.set_dpi(PANEL_DPI)
        readable_fonts(self.fig)
        align_controls(list(self.sliders.values()))
        for slider in self.sliders.values():
            slider.observe(self._on_change, names="value")
        self.widget = w.VBox([*self.sliders.values(), self.text, self.output])
        self.update()

    # -- to override ------------------------------------------------------------------------
    def build(self) -> None:
        """Create the controls (with :meth:`add_slider`) and the figure's artists."""
        raise NotImplementedError

    def compute(self, **values: Any) -> dict[str, Any]:
        """Recompute from the control values, move the artists, return the new result."""
        raise NotImplementedError

    # -- machinery --------------------------------------------------------------------------
    def add_slider(self, name: str, slider: Any) -> Any:
        """Register a control; its value reaches :meth:`compute` as keyword ``name``."""
        self.sliders[name] = slider
        return slider

    @property
    def values(self) -> dict[str, Any]:
        """The current value of every control."""
        return {name: s.value for name, s in self.sliders.items()}

    def _on_change(self, change: Any) -> None:
        self.update()

    def update(self) -> Panel:
        """Recompute, move the artists and refresh the shown image."""
        self.result = dict(self.compute(**self.values))
        self.updates += 1
        self.text.value = self._readout_html()
        if self.render:
            self._push_image()
        return self

    def set(self, **values: Any) -> None:
        """Set several controls, recomputing once at the end.

        The shown panel moves with them; nothing is returned, so a cell ending in
        ``panel.set(...)`` does not display the panel a second time. Read ``panel.result``.
        """
        unknown = set(values) - set(self.sliders)
        if unknown:
            from ..errors import JumpLabError

            raise JumpLabError(f"unknown control(s) {sorted(unknown)}; this panel has "
                               f"{sorted(self.sliders)}")
        for name, value in values.items():
            s = self.sliders[name]
            s.unobserve(self._on_change, names="value")
            try:
                s.value = value
            finally:
                s.observe(self._on_change, names="value")
        self.update()

    def _readout_html(self) -> str:
        parts = []
        for key, fmt in self.readout:
            if key not in self.result or key == "message":    # the message: in bold below
                continue
            value = self.result[key]
            if isinstance(value, float) and not np.isfinite(value):
                continue                   # no value (a refused target): no line, not "nan"
            try:
                parts.append(fmt.format(value))
            except (TypeError, ValueError):
                parts.append(f"{key} = {value}")
        if "message" in self.result and self.result["message"]:
            parts.append(f"<b>{self.result['message']}</b>")
        return "<br>".join(parts)

    def png(self) -> bytes:
        """The figure rendered as PNG bytes (no time stamp, so equal figures give equal bytes)."""
        buf = io.BytesIO()
        self.fig.savefig(buf, format="png", dpi=PANEL_DPI, metadata={"Software": None},
                         facecolor="white")
        return buf.getvalue()

    def snapshot(self) -> np.ndarray:
        """The figure's pixels, shape (height, width, 4) uint8: what a test compares."""
        from matplotlib.backends.backend_agg import FigureCanvasAgg

        canvas = FigureCanvasAgg(self.fig)
        canvas.draw()
        return np.asarray(canvas.buffer_rgba()).copy()

    def _push_image(self) -> None:
        from IPython.display import Image

        self.output.outputs = ()
        self.output.append_display_data(Image(data=self.png(), format="png"))

    def _ipython_display_(self) -> None:
        from IPython.display import display

        display(self.widget)

    def __repr__(self) -> str:
        vals = ", ".join(f"{k}={v!r}" for k, v in self.values.items())
        return f"<{type(self).__name__} {vals}>"


def readable_fonts(fig: Any, smallest: float = MIN_FONT) -> None:
    """Raise every text of ``fig`` (legends, ticks, labels) to at least ``smallest`` points."""
    from matplotlib.text import Text

    for t in fig.findobj(Text):
        if t.get_fontsize() < smallest:
            t.set_fontsize(smallest)
    for ax in fig.axes:
        for axis in (ax.xaxis, ax.yaxis, *((ax.zaxis,) if hasattr(ax, "zaxis") else ())):
            size = axis.get_ticklabels()[0].get_fontsize() if axis.get_ticklabels() else None
            if size is not None and size < smallest:
                axis.set_tick_params(labelsize=smallest)


def align_controls(controls: list, track: int = TRACK_WIDTH) -> None:
    """Give ``controls`` one description width (the longest description) and one width, so
    their tracks start and end at the same place. Checkboxes keep their own layout."""
    import ipywidgets as w

    aligned = [c for c in controls if not isinstance(c, w.Checkbox)
               and hasattr(getattr(c, "style", None), "description_width")]
    if not aligned:
        return
    chars = max(len(getattr(c, "description", "") or "") for c in aligned)
    width = f"{0.62 * chars + 0.8:.1f}em"
    for c in aligned:
        c.style.description_width = width
        if isinstance(c, (w.FloatSlider, w.IntSlider, w.FloatRangeSlider, w.IntRangeSlider,
                          w.FloatLogSlider, w.SelectionSlider)):
            c.layout.width = f"calc({width} + {track}px)"
