"""Checks for slider panels, used by the tests: moving a control changes the result and the plot.

>>> from jumplab.widgets.muscles import SpringPanel
>>> sorted(move_every_slider(SpringPanel(render=False)))
['k', 'r', 'theta']
"""

from __future__ import annotations

import numpy as np


def _flat(result: dict) -> dict:
    out = {}
    for key, value in result.items():
        try:
            out[key] = np.asarray(value, dtype=float).ravel()
        except (TypeError, ValueError):
            out[key] = str(value)
    return out


def _differs(a: dict, b: dict) -> list[str]:
    changed = []
    for key in a:
        x, y = a[key], b.get(key)
        if isinstance(x, str) or isinstance(y, str):
            if x != y:
                changed.append(key)
        elif y is None or x.shape != y.shape or not np.allclose(x, y, equal_nan=True):
            changed.append(key)
    return changed


def move_every_slider(panel, targets: dict | None = None) -> dict[str, list[str]]:
    """Move each control of ``panel`` (to ``targets[name]`` or to a value 30 % along its
    range from the current one) through ``slider.value`` so the observers fire; assert the
    result and the rendered figure both changed. Returns name -> result keys that changed."""
    targets = targets or {}
    changed = {}
    for name, slider in panel.sliders.items():
        before = _flat(panel.result)
        pixels = panel.snapshot()
        updates = panel.updates
        if name in targets:
            new = targets[name]
        else:
            lo, hi = slider.min, slider.max
            new = slider.value + 0.3 * (hi - lo)
            if new > hi:
                new = slider.value - 0.3 * (hi - lo)
            if isinstance(slider.value, int):
                new = int(round(new))
        slider.value = new
        assert panel.updates == updates + 1, f"{name}: moving the slider did not update"
        diff = _differs(before, _flat(panel.result))
        assert diff, f"{name}: moving the slider changed no result"
        after = panel.snapshot()
        assert after.shape != pixels.shape or not np.array_equal(after, pixels), (
            f"{name}: moving the slider did not change the plot")
        changed[name] = diff
    return changed
