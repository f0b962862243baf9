"""The jump panels of notebooks 00 and 06-10: every slider moves the result and the plot."""

from __future__ import annotations

import numpy as np
import pytest

import jumplab as jl
from jumplab.widgets.compare import (
    BudgetPanel,
    ComparePanel,
    FramePanel,
    SensitivityPanel,
    windup_depth,
)
from jumplab.widgets.testing import move_every_slider

N = 16


@pytest.fixture(scope="module")
def rig():
    return jl.humanoid_2d()


@pytest.fixture(scope="module")
def jump(rig):
    return jl.plan_jump(rig, (0.8, 0.0), method="energy", n_samples=N)


def test_frame_panel_slider(jump):
    p = FramePanel(jump, render=False)
    changed = move_every_slider(p, {"frame": jump.motion.n_frames // 2})
    assert "time" in changed["frame"] and "com" in changed["frame"]
    p.set(frame=0)
    assert p.result["stage"] == "windup" and p.result["on_ground"]


def test_frame_panel_takes_a_bare_motion(jump):
    p = FramePanel(jump.motion, render=False)
    p.set(frame=jump.motion.n_frames - 1)
    assert p.result["stage"] == "landing"


def test_compare_panel_sliders(rig):
    p = ComparePanel(rig, x=0.8, y=0.0, n_samples=N, render=False)
    changed = move_every_slider(p, {"x": 0.6, "y": 0.1})
    for key in ("x", "y"):
        assert "torque_error" in changed[key] or "torque_depth" in changed[key]
        assert "energy_depth" in changed[key]
    for m in ("torque", "energy"):
        assert p.result[f"{m}_error"] < 0.05 and p.result[f"{m}_time"] > 0


def test_compare_panel_reports_an_unreachable_target(rig):
    calls = []

    def planner(rig, target, method, **kw):
        calls.append(method)
        raise jl.UnreachableTargetError(target, (1.0, 0.0), 3.0)

    p = ComparePanel(rig, planner=planner, render=False)
    assert "out of reach" in p.result["message"]
    assert np.isnan(p.result["torque_error"]) and sorted(calls) == ["energy", "torque"]


def test_sensitivity_panel_sliders(rig):
    p = SensitivityPanel(rig, x=0.8, n_samples=N, render=False)
    changed = move_every_slider(p, {"k_scale": 1.5, "t_windup": 0.4, "x": 0.6})
    assert "energy_speed" in changed["x"]
    assert "energy_depth" in changed["k_scale"]
    assert "energy_windup_acceleration" in changed["t_windup"]
    assert len(p.history["energy"]) == 4


def test_budget_panel_sliders_and_budgets(rig):
    p = BudgetPanel(rig, x=0.3, n_samples=N, render=False)
    move_every_slider(p, {"x": 0.5, "budget": "full"})
    p.set(budget="kinetic")
    seed = dict(p.result)
    p.set(budget="full")
    assert p.result["elastic"] >= seed["elastic"]
    assert p.result["covers_full"]
    assert seed["required_full"] == pytest.approx(seed["kinetic"] + seed["potential"])
    assert 0.0 < p.result["remaining"] < p.result["elastic"]


def test_budget_panel_out_of_reach_gives_nan_not_the_last_numbers(rig):
    def planner(rig, target, method, energy_budget="kinetic", **kw):
        if energy_budget == "full":
            raise jl.UnreachableTargetError(target, (0.5, 0.0), 2.4)
        return jl.plan_jump(rig, target, method=method, energy_budget=energy_budget, **kw)

    p = BudgetPanel(rig, planner=planner, x=0.8, n_samples=N, render=False)
    assert np.isfinite(p.result["elastic"]) and p.result["message"] == ""
    p.set(budget="full")
    assert np.isnan(p.result["elastic"]) and not p.result["covers_full"]
    assert "out of reach" in p.result["message"]
    p.set(budget="kinetic")
    assert np.isfinite(p.result["elastic"])


def test_windup_depth_of_a_real_jump(jump):
    assert windup_depth(jump.motion) > 0.01
