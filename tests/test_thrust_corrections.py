"""plan_jump(..., thrust_corrections=n): the thrust's Newton corrections onto the target,
limited or switched off (0: the seed's single open-loop pass)."""

from __future__ import annotations

import numpy as np
import pytest

import jumplab as jl
from jumplab.controller.model import rig_model
from jumplab.controller.path import estimate_path
from jumplab.controller.plan import MAX_THRUST_CORRECTIONS
from jumplab.controller.thrust import solve_thrust
from jumplab.errors import JumpLabError, UnreachableTargetError

N = 32  # windup samples under test
TARGET = (0.8, 0.0)


@pytest.fixture(scope="module")
def rig2():
    return jl.humanoid_2d()


@pytest.fixture(scope="module")
def plans(rig2):
    """method -> {corrections: Jump} for None (the default) and 0..4, 10."""
    return {m: {n: jl.plan_jump(rig2, TARGET, method=m, n_samples=N, thrust_corrections=n)
                for n in (None, 0, 1, 2, 3, 4, 10)}
            for m in ("torque", "energy")}


def _frames(j):
    return np.concatenate([j.motion.angles.ravel(), j.motion.root_position.ravel(),
                           np.ravel(j.motion.root_rotation), j.landing, j.takeoff_velocity])


@pytest.mark.parametrize("method", ["torque", "energy"])
def test_default_is_the_full_solve(rig2, plans, method):
    default = jl.plan_jump(rig2, TARGET, method=method, n_samples=N)
    np.testing.assert_array_equal(_frames(default), _frames(plans[method][None]))
    assert default.landing_error < 1e-6
    assert default.options["thrust_corrections"] is None
    # ten corrections are the default's budget: the same jump when the default converges
    np.testing.assert_array_equal(_frames(default), _frames(plans[method][10]))
    assert plans[method][10].options["thrust_corrections"] == 10


@pytest.mark.parametrize("method", ["torque", "energy"])
def test_no_correction_is_one_open_loop_pass(plans, method):
    j = plans[method][0]
    assert j.thrust.iterations == 1 and len(j.thrust.history) == 1
    assert not j.thrust.converged
    # the same windup sample, and the push still starts along the planned velocity
    assert j.windup.chosen == plans[method][None].windup.chosen
    e, _ = jl.controller.thrust.line_angles(j.planned_velocity)
    assert np.arctan2(j.thrust.direction[1], j.thrust.direction[0]) == pytest.approx(e)
    # kept although it misses: the landing error is the open loop's, far above the solve's
    assert j.landing_error > 1e-3 > 1e-6 > plans[method][None].landing_error
    assert np.isfinite(_frames(j)).all()
    assert j.stages[-1] is jl.Stage.LANDING


@pytest.mark.parametrize("method", ["torque", "energy"])
def test_corrections_converge(plans, method):
    errors = [plans[method][n].landing_error for n in (0, 1, 2, 3, 4)]
    iterations = [plans[method][n].thrust.iterations for n in (0, 1, 2, 3, 4)]
    assert iterations[:3] == [1, 2, 3]
    assert errors[0] > errors[2] > errors[3], errors
    assert errors[3] < 1e-6 and errors[4] < 1e-6


def test_energy_budget_still_holds_uncorrected(plans):
    b = plans["energy"][0].budget
    # the budget rounds still run: the crouch stores what the uncorrected takeoff costs
    assert b.elastic >= b.kinetic * (1 - 1e-9)


def test_straight_3d_jump_stays_straight_uncorrected():
    j = jl.plan_jump(jl.humanoid_3d(), (0.8, 0.0, 0.0), method="torque", n_samples=16,
                     thrust_corrections=0)
    assert j.landing_error > 1e-3
    assert abs(j.landing[2]) < 1e-6


def test_unreachable_target_is_still_refused(rig2):
    with pytest.raises(UnreachableTargetError):
        jl.plan_jump(rig2, (3.0, 0.0), method="energy", n_samples=N, thrust_corrections=0)


@pytest.mark.parametrize("bad", [-1, MAX_THRUST_CORRECTIONS + 1, 1.5, 2.0, "2", True, [1]])
def test_bad_corrections_are_refused_by_name(rig2, bad):
    with pytest.raises(JumpLabError, match="thrust_corrections") as err:
        jl.plan_jump(rig2, TARGET, method="torque", n_samples=N, thrust_corrections=bad)
    assert repr(bad) in str(err.value)


def test_largest_corrections_accepted(rig2):
    j = jl.plan_jump(rig2, TARGET, method="torque", n_samples=N,
                     thrust_corrections=np.int64(MAX_THRUST_CORRECTIONS))
    assert j.landing_error < 1e-6


def test_physics_method_refuses_corrections(rig2):
    with pytest.raises(JumpLabError, match="torque' and 'energy"):
        jl.plan_jump(rig2, TARGET, method="physics", thrust_corrections=0)


def test_solve_thrust_corrections(rig2):
    model = rig_model(rig2)
    path = estimate_path(model.standing_com, np.array(TARGET), model.landing_offset)
    pelvis = model.standing_pelvis.copy()
    pelvis[1] -= 0.15
    speed = float(np.linalg.norm(path.v0))
    one = solve_thrust(model, path, pelvis, 0.1, method="energy", takeoff_speed=speed,
                       corrections=0)
    assert one.iterations == 1
    assert one.takeoff_speed == pytest.approx(speed)
    full = solve_thrust(model, path, pelvis, 0.1, method="energy", takeoff_speed=speed)
    assert full.residual < 1e-6 < one.residual
    for bad in (-1, 0.5, True):
        with pytest.raises(JumpLabError, match="corrections"):
            solve_thrust(model, path, pelvis, 0.1, method="energy", takeoff_speed=speed,
                         corrections=bad)
