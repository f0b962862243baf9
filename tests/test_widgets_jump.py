"""The 2D jump slider panel: moving a control replans and moves the artists in place."""

from __future__ import annotations

import importlib.util
from types import SimpleNamespace

import numpy as np
import pytest

import jumplab as jl
from jumplab.errors import UnreachableTargetError
from jumplab.viz.demo import demo_motion
from jumplab.widgets.jump import JumpPanel


def demo_planner(rig, target, method="energy", t_air=None, **kw):
    if target[0] > 1.7:
        raise UnreachableTargetError(target, (1.7, 0.0), 3.8)
    m = demo_motion(rig, target, t_air=t_air or 0.5)
    return SimpleNamespace(motion=m, target=np.asarray(target), path=m.com,
                           landing=np.asarray(target), landing_error=0.01, t_air=t_air or 0.5,
                           takeoff_velocity=m.com_velocity[33])


PLANNERS = [pytest.param(demo_planner, id="demo")]
if importlib.util.find_spec("jumplab.controller.plan"):
    PLANNERS.append(pytest.param(None, id="plan_jump"))


@pytest.fixture(params=PLANNERS)
def panel(request):
    return JumpPanel(planner=request.param, render=False)


def test_moving_a_slider_replans_and_changes_the_plot(panel):
    before = panel.snapshot()
    line = panel.com.obj
    coll = panel.end.bone_handle.obj
    landing0 = panel.result["landing"].copy()
    panel.sliders["x"].value = 0.6
    assert panel.result["target"] == (0.6, 0.0)
    assert not np.allclose(panel.result["landing"], landing0)
    assert panel.result["landing"][0] == pytest.approx(0.6, abs=0.1)
    after = panel.snapshot()
    assert np.any(before != after)
    # the same artists were moved, not rebuilt
    assert panel.com.obj is line and panel.end.bone_handle.obj is coll
    assert np.allclose(line.get_xydata(), panel.jump.motion.com)


def test_air_time_and_method_controls(panel):
    panel.set(t_air=0.55)
    assert panel.result["t_air"] == pytest.approx(0.55, abs=0.02)
    n = panel.updates
    panel.sliders["method"].value = "torque"
    assert panel.updates == n + 1


def test_unreachable_target_keeps_drawing_and_says_why():
    panel = JumpPanel(planner=demo_planner, render=False)
    good = panel.result["landing"].copy()
    panel.sliders["x"].value = 1.8
    assert "out of reach" in panel.result["message"]
    assert np.allclose(panel.result["landing"], good)
    assert "out of reach" in panel.text.value


def test_render_pushes_an_image():
    panel = JumpPanel(planner=demo_planner, render=True)
    assert len(panel.output.outputs) == 1
    assert jl.Stage.IN_AIR in panel.jump.motion.stages
