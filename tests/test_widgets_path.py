"""The path panels of notebooks 04 and 11: every slider moves the result and the plot."""

from __future__ import annotations

import numpy as np
import pytest

from jumplab.errors import JumpLabError
from jumplab.widgets.path import ApexPanel, ObstaclePanel, PathPanel, clearance_air_time
from jumplab.widgets.testing import move_every_slider

G = 9.81


def test_path_panel_sliders():
    p = PathPanel(render=False)
    changed = move_every_slider(p, {"v_max": 2.5})
    assert "v0" in changed["t_air"] and "t_star" in changed["dx"]
    assert "reach_height" in changed["v_max"] and "v0" not in changed["v_max"]


def test_path_panel_lands_on_the_target():
    p = PathPanel(render=False)
    p.set(dx=1.5, dy=0.3, t_air=0.6)
    v0 = p.result["v0"]
    assert v0[0] * 0.6 == pytest.approx(1.5)
    assert v0[1] * 0.6 - 0.5 * G * 0.36 == pytest.approx(0.3)
    p.set(t_air=p.result["t_star"])
    assert p.result["speed"] == pytest.approx(p.result["min_speed"])


def test_path_panel_reach():
    p = PathPanel(render=False)
    p.set(dx=1.0, dy=0.0, v_max=float(np.sqrt(G * 1.0)) + 0.01)
    assert p.result["reachable"]
    p.set(v_max=float(np.sqrt(G * 1.0)) - 0.05)
    assert not p.result["reachable"] and "out of reach" in p.result["message"]


def test_apex_panel_sliders_and_apex():
    p = ApexPanel(render=False)
    move_every_slider(p, {"dy": 0.3})
    p.set(dx=1.0, dy=0.0, H=0.6)
    assert p.result["apex"] == pytest.approx(0.6, abs=2e-3)
    assert p.result["t_air"] == pytest.approx(2 * np.sqrt(2 * 0.6 / G))
    assert p.result["speed"] >= p.result["min_speed"]


def test_obstacle_panel_sliders_and_clearance():
    p = ObstaclePanel(render=False)
    move_every_slider(p, {"x_obstacle": 0.4})
    p.set(length=1.2, x_obstacle=0.6, height=0.4, t_air=0.4)
    assert not p.result["clears"]
    p.set(t_air=p.result["t_min"] + 1e-6)
    assert p.result["clears"] and abs(p.result["clearance"]) < 1e-4


def test_clearance_air_time_refuses_an_obstacle_outside_the_jump():
    with pytest.raises(JumpLabError, match="between takeoff and the landing"):
        clearance_air_time(1.0, 1.5, 0.3)
