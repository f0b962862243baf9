"""The 2D jump slider: callback time (replan + redraw) beside a bare redraw of the same figure.

Goal: the callback answers in at most 100 ms median.
"""

from __future__ import annotations

import statistics
import time

from benchmarks.table import format_table

GOAL_MS = 100.0


def _median_ms(fn, repeats: int) -> float:
    times = []
    for k in range(repeats):
        t0 = time.perf_counter()
        fn(k)
        times.append((time.perf_counter() - t0) * 1000.0)
    return statistics.median(times)


def run(quick: bool) -> str:
    import matplotlib

    matplotlib.use("Agg")
    from jumplab.widgets.jump import JumpPanel

    repeats = 5 if quick else 25
    xs = [0.6, 0.8, 1.0, 1.15]
    rows = []
    for method in ("energy", "torque"):
        panel = JumpPanel(render=True)
        panel.set(method=method)
        planner = panel.planner
        rig = panel.rig

        def callback(k, panel=panel):
            panel.set(x=xs[k % len(xs)])

        def replan(k, planner=planner, rig=rig, method=method):
            planner(rig, (xs[k % len(xs)], 0.0), method=method, t_air=None)

        def redraw(k, panel=panel):
            panel._push_image()

        cb = _median_ms(callback, repeats)
        rows.append([method, cb, _median_ms(replan, repeats), _median_ms(redraw, repeats),
                     "yes" if cb <= GOAL_MS else "no"])
    return format_table(
        ["method", "callback ms (replan+redraw)", "replan ms", "bare redraw ms",
         f"<= {GOAL_MS:g} ms"], rows)
