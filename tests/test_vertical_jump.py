"""A target at the start point is a vertical jump, planned by its apex height (every method)."""

from __future__ import annotations

import numpy as np
import pytest

import jumplab as jl
from jumplab.controller.path import DEFAULT_APEX_HEIGHT, VERTICAL_RADIUS, vertical_apex


@pytest.mark.parametrize("method", ["energy", "torque"])
@pytest.mark.parametrize("make", [jl.humanoid_2d, jl.humanoid_3d], ids=["2d", "3d"])
def test_seed_methods_jump_straight_up_by_the_default_apex(method, make):
    rig = make()
    jump = jl.plan_jump(rig, np.zeros(rig.dim), method=method, n_samples=32)
    assert jump.estimate.t_air_source == "apex_height"
    rise = jump.path[:, 1].max() - jump.path[0, 1]
    assert rise == pytest.approx(DEFAULT_APEX_HEIGHT, abs=0.01)
    assert jump.landing_error < 1e-3
    # nearly straight up: the CoM only moves from over the start's feet to where the
    # landing pose has it over the same feet (a few centimetres back)
    horizontal = np.linalg.norm(np.delete(jump.takeoff_velocity, 1))
    assert np.degrees(np.arctan2(jump.takeoff_velocity[1], horizontal)) > 80.0


def test_an_apex_or_air_time_given_wins_and_a_step_away_is_not_vertical():
    rig = jl.humanoid_2d()
    high = jl.plan_jump(rig, (0.0, 0.0), method="energy", n_samples=32, apex_height=0.4)
    assert high.path[:, 1].max() - high.path[0, 1] == pytest.approx(0.4, abs=0.01)
    timed = jl.plan_jump(rig, (0.0, 0.0), method="energy", n_samples=32, t_air=0.3)
    assert timed.estimate.t_air_source == "t_air"
    near = jl.plan_jump(rig, (2.5 * VERTICAL_RADIUS, 0.0), method="energy", n_samples=32)
    assert near.estimate.t_air_source == "least_speed"


def test_vertical_apex_rule():
    assert vertical_apex([0.0, 0.0], [0.5 * VERTICAL_RADIUS, 0.0]) == DEFAULT_APEX_HEIGHT
    assert vertical_apex([0.0, 0.0, 0.0], [0.0, 1.0, 0.5 * VERTICAL_RADIUS]) \
        == DEFAULT_APEX_HEIGHT                         # a platform straight above: vertical
    assert vertical_apex([0.0, 0.0], [2 * VERTICAL_RADIUS, 0.0]) is None
    assert vertical_apex([0.0, 0.0], [0.0, 0.0], apex_height=0.2) == 0.2
