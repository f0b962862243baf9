"""Controller benchmark: landing error, reach and plan time over a fixed grid of targets.

For each dimension (2D, 3D) and method (energy, torque) it plans every target of a fixed grid
(forward, backward, lateral, diagonal, onto platforms, down drops) that lies under the rig's
torque-method safety parabola (so both methods can reach it), and a set of targets beyond each
method's reach, and reports the landing error (median, p95, max), the share of reachable
targets planned and of unreachable ones refused, the warm ``plan_jump`` time (median, p95) and
the time against the number of windup samples.
"""

from __future__ import annotations

import time

import numpy as np

import jumplab as jl
from benchmarks.table import format_table
from jumplab.controller.reach import max_takeoff_speed, required_speed
from jumplab.errors import UnreachableTargetError


def grid(dim: int, v_max: float, n_target: int, seed: int = 7) -> np.ndarray:
    """A fixed grid of reachable targets (needing at most 0.95 v_max), shape (n, dim)."""
    rng = np.random.default_rng(seed)
    out = []
    heights = [-0.5, -0.25, 0.0, 0.0, 0.15, 0.3]
    for _ in range(1000 * n_target):
        if len(out) >= n_target:
            break
        y = heights[len(out) % len(heights)]
        if dim == 2:
            x = rng.uniform(-0.9, 1.4)
            p = np.array([x, y])
            if abs(x) < 0.2:
                continue
        else:
            r, a = rng.uniform(0.25, 1.4), rng.uniform(-np.pi, np.pi)
            p = np.array([r * np.cos(a), y, r * np.sin(a)])
        if float(required_speed(p)) <= 0.95 * v_max:
            out.append(p)
    if len(out) < n_target:
        raise ValueError(f"only {len(out)} of {n_target} grid targets need at most 0.95 x "
                         f"{v_max:.3f} m/s")
    return np.array(out)


def unreachable(dim: int, v_max: float) -> np.ndarray:
    """Targets needing 1.1-2x the speed ``v_max``, in several directions, shape (k, dim)."""
    out = []
    for f in (1.1, 1.5, 2.0):
        d = f * f * v_max * v_max / 9.81
        for ang in ((0.0, np.pi) if dim == 2 else (0.0, np.pi, 0.7, 2.4)):
            if dim == 2:
                out.append([d * np.cos(ang), 0.0])
            else:
                out.append([d * np.cos(ang), 0.0, d * np.sin(ang)])
        h = f * f * v_max * v_max / (2 * 9.81)
        out.append([0.3, h] if dim == 2 else [0.3, h, 0.0])
    return np.array(out)


def _pct(a, q):
    return float(np.percentile(a, q)) if len(a) else float("nan")


def run(quick: bool) -> str:
    n_target = 24 if quick else 200
    n_samples = 32 if quick else 128
    rows = []
    sample_rows = []
    for dim, make in ((2, jl.humanoid_2d), (3, jl.humanoid_3d)):
        rig = make()
        v_torque = max_takeoff_speed(rig, "torque")
        targets = grid(dim, v_torque, n_target)
        for method in ("energy", "torque"):
            v_max = max_takeoff_speed(rig, method)
            jl.plan_jump(rig, targets[0], method=method, n_samples=n_samples)  # warm up
            errs, times, planned = [], [], 0
            for t in targets:
                t0 = time.perf_counter()
                try:
                    jump = jl.plan_jump(rig, t, method=method, n_samples=n_samples)
                except jl.JumpLabError:
                    continue
                times.append(time.perf_counter() - t0)
                planned += 1
                errs.append(jump.landing_error)
            bad = unreachable(dim, v_max)
            refused = 0
            for t in bad:
                try:
                    jl.plan_jump(rig, t, method=method, n_samples=n_samples)
                except UnreachableTargetError:
                    refused += 1
            errs_mm = np.array(errs) * 1000
            rows.append([f"{dim}D", method, len(targets), f"{np.median(errs_mm):.2e}",
                         f"{_pct(errs_mm, 95):.2e}", f"{errs_mm.max():.2e}",
                         f"{planned / len(targets):.0%}", f"{refused / len(bad):.0%}",
                         f"{np.median(times) * 1e3:.1f}", f"{_pct(times, 95) * 1e3:.1f}"])
            for n in ((8, 32, 128) if quick else (8, 32, 128, 512, 2048)):
                ts = []
                for t in targets[:5]:
                    t0 = time.perf_counter()
                    jl.plan_jump(rig, t, method=method, n_samples=n)
                    ts.append(time.perf_counter() - t0)
                sample_rows.append([f"{dim}D", method, n, f"{np.median(ts) * 1e3:.1f}"])
    a = format_table(["dim", "method", "targets", "err median mm", "err p95 mm", "err max mm",
                      "planned", "refused", "time median ms", "time p95 ms"], rows)
    b = format_table(["dim", "method", "n_samples", "time median ms"], sample_rows)
    return a + "\n\nplan_jump time against windup samples (5 targets each)\n\n" + b
