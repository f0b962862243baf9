"""Inverse kinematics: batched CCD, analytic two-bone, planted feet."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import jumplab as jl
from jumplab import ik

RIG2 = jl.humanoid_2d()
RIG3 = jl.humanoid_3d()


def leg_lengths(rig, side="l"):
    leg = rig.leg(side)
    return (float(np.linalg.norm(rig.joint(leg.knee).offset)),
            float(np.linalg.norm(rig.joint(leg.ankle).offset)))


def reachable_targets(rig, n, seed=0, lo=0.55, hi=0.97):
    """Targets for the ankle, relative to the hip, in front/below within reach."""
    rng = np.random.default_rng(seed)
    l1, l2 = leg_lengths(rig)
    r = rng.uniform(lo, hi, n) * (l1 + l2)
    ang = rng.uniform(-0.6, 0.9, n)  # from straight down, positive forward
    hip = rig.fk().positions[rig.index("hip_l")]
    t = np.zeros((n, rig.dim))
    t[:, 0] = r * np.sin(ang)
    t[:, 1] = -r * np.cos(ang)
    return hip + t


@settings(max_examples=60, deadline=None)
@given(r=st.floats(0.05, 0.99), ang=st.floats(-np.pi, np.pi))
def test_two_bone_reaches(r, ang):
    l1, l2 = 0.45, 0.4
    t = np.array([np.sin(ang), -np.cos(ang)]) * r * (l1 + l2)
    if np.linalg.norm(t) < abs(l1 - l2) + 1e-6:
        return
    hip, knee = ik.two_bone(l1, l2, t)
    p1 = l1 * np.array([np.sin(hip), -np.cos(hip)])
    end = p1 + l2 * np.array([np.sin(hip - knee), -np.cos(hip - knee)])
    np.testing.assert_allclose(end, t, atol=1e-9)
    assert 0 <= knee <= np.pi


def test_two_bone_unreachable_is_stretched():
    hip, knee = ik.two_bone(0.5, 0.5, [[3.0, 0.0]])
    assert knee[0] == 0.0 and hip[0] == pytest.approx(np.pi / 2)
    assert np.isfinite(ik.two_bone(0.5, 0.5, [[0.0, 0.0]])).all()


@pytest.mark.parametrize("rig", [RIG2, RIG3], ids=["2d", "3d"])
def test_ccd_reaches_under_a_millimetre(rig):
    t = reachable_targets(rig, 400)
    res = ik.ccd(rig, ik.leg_chain(rig), t, tol=1e-4, max_iter=300)
    assert res.angles.shape == (400, rig.n_dof)
    assert res.reached.mean() > 0.97
    assert np.all(res.residual[res.reached] < 1e-3)
    end = rig.fk(res.angles).positions[:, rig.index("ankle_l")]
    np.testing.assert_allclose(np.linalg.norm(end - t, axis=-1), res.residual, atol=1e-9)
    lim = rig.limits
    assert np.all(res.angles >= lim[:, 0] - 1e-12) and np.all(res.angles <= lim[:, 1] + 1e-12)
    assert res.iterations.min() >= 1 and res.iterations.max() <= 300


def test_ccd_agrees_with_two_bone():
    rig = RIG2
    t = reachable_targets(rig, 300, seed=1)
    res = ik.ccd(rig, ik.leg_chain(rig), t, tol=1e-7, max_iter=2000)
    ok = res.reached
    assert ok.mean() > 0.95
    hip0 = rig.fk().positions[rig.index("hip_l")]
    hip, knee = ik.two_bone(*leg_lengths(rig), t - hip0)
    np.testing.assert_allclose(res.angles[ok, rig.dof_index("knee_l")], knee[ok], atol=1e-3)
    np.testing.assert_allclose(res.angles[ok, rig.dof_index("hip_l")], hip[ok], atol=1e-3)


def test_ccd_three_bone_chain_and_unreachable_flagged():
    rig = RIG2
    hip = rig.fk().positions[rig.index("hip_l")]
    far = hip + np.array([[0.0, -3.0], [2.0, 0.0]])
    near = reachable_targets(rig, 50, seed=2, hi=0.85)
    toe_offset = np.array(rig.joint("toe_l").offset)
    res = ik.ccd(rig, ik.leg_chain(rig, bones=3), np.concatenate([far, near + toe_offset]))
    assert not res.reached[:2].any()
    assert np.all(np.isfinite(res.angles))
    # unreachable: chain stretched toward the target
    kin = rig.fk(res.angles[:2])
    d = kin.positions[:, rig.index("toe_l")] - hip
    u = (far - hip) / np.linalg.norm(far - hip, axis=-1, keepdims=True)
    cos = np.sum(d * u, -1) / np.linalg.norm(d, axis=-1)
    assert np.all(cos > 0.99)
    assert res.reached[2:].mean() > 0.9


def test_ccd_bad_input():
    with pytest.raises(jl.JumpLabError, match="ancestor"):
        ik.ccd(RIG2, ("knee_l", "hip_l"), np.zeros(2))
    with pytest.raises(jl.JumpLabError, match="finite"):
        ik.ccd(RIG2, ik.leg_chain(RIG2), [np.nan, 0.0])
    with pytest.raises(jl.JumpLabError, match="shape"):
        ik.ccd(RIG2, ik.leg_chain(RIG2), np.zeros((3, 3)))


@pytest.mark.parametrize("rig", [RIG2, RIG3], ids=["2d", "3d"])
def test_plant_feet_reachable(rig):
    rng = np.random.default_rng(4)
    n = 2000
    p = np.array(rig.root.offset) + rng.uniform(-1, 1, (n, rig.dim)) * np.array(
        [0.06, 0.12, 0.04][: rig.dim])
    p[:, 1] -= 0.15
    lean = rng.uniform(0, 0.6, n)
    res = ik.plant_feet(rig, p, trunk_lean=lean)
    assert res.angles.shape == (n, rig.n_dof)
    assert res.reached.mean() > 0.9
    assert np.all(res.residual[res.reached] < 1e-6)
    # planted: every contact at its rest place, pelvis where asked
    rot = -lean if rig.dim == 2 else np.stack([0 * lean, 0 * lean, -lean], -1)
    ok = res.reached
    cp = rig.contact_points(res.angles[ok], p[ok], rot[ok])
    np.testing.assert_allclose(cp, np.broadcast_to(rig.contact_points(), cp.shape), atol=1e-6)
    lim = rig.limits
    assert np.all(res.angles >= lim[:, 0] - 1e-12) and np.all(res.angles <= lim[:, 1] + 1e-12)


def test_plant_feet_unreachable_flagged():
    for rig in (RIG2, RIG3):
        top = np.array(rig.root.offset)
        p = np.stack([top + 0.3 * np.eye(rig.dim)[1], top + 0.8 * np.eye(rig.dim)[0]])
        res = ik.plant_feet(rig, p)
        assert not res.reached.any()
        assert np.all(np.isfinite(res.angles)) and np.all(np.isfinite(res.residual))
        # too high: legs straight under the pelvis
        assert abs(res.angles[0, rig.dof_index("knee_l")]) < 1e-9


def test_plant_feet_3d_sideways_shift():
    rig = RIG3
    p = np.array(rig.root.offset) + np.array([[0.0, -0.1, 0.08], [0.0, -0.1, -0.08]])
    res = ik.plant_feet(rig, p)
    assert res.reached.all()
    abd = res.angles[:, [rig.dof_index("hip_l.abd"), rig.dof_index("hip_r.abd")]]
    # shifting right abducts the left hip and adducts the right one (and vice versa)
    assert abd[0, 0] > 0 > abd[0, 1] and abd[1, 0] < 0 < abd[1, 1]


def test_plant_feet_matches_2d_for_sagittal_poses():
    p2 = np.array(RIG2.root.offset) + np.array([[0.05, -0.25], [-0.03, -0.1]])
    p3 = np.concatenate([p2, np.zeros((2, 1))], -1)
    a2 = ik.plant_feet(RIG2, p2, trunk_lean=0.3).angles
    a3 = ik.plant_feet(RIG3, p3, trunk_lean=0.3).angles
    for i, name in enumerate(RIG2.dof_names):
        np.testing.assert_allclose(a3[:, RIG3.dof_index(name)], a2[:, i], atol=1e-9)


def test_plant_feet_bad_input():
    with pytest.raises(jl.JumpLabError):
        ik.plant_feet(RIG2, np.zeros((4, 3)))
    with pytest.raises(jl.JumpLabError, match="finite"):
        ik.plant_feet(RIG2, [np.nan, 1.0])
    with pytest.raises(jl.JumpLabError, match="not both"):
        ik.plant_feet(RIG2, [0.0, 0.8], trunk_lean=0.1, root_rotation=0.1)


@pytest.mark.parametrize("rig", [RIG2, RIG3], ids=["2d", "3d"])
@settings(max_examples=25, deadline=None)
@given(data=st.data())
def test_plant_feet_property(rig, data):
    # any pelvis position: either planted to round-off, or flagged with finite angles
    n = 16
    off = data.draw(st.lists(st.tuples(st.floats(-0.3, 0.3), st.floats(-0.6, 0.4),
                                       st.floats(-0.15, 0.15)), min_size=n, max_size=n))
    p = np.array(rig.root.offset) + np.array(off)[:, : rig.dim]
    lean = data.draw(st.floats(-0.3, 0.8))
    res = ik.plant_feet(rig, p, trunk_lean=lean)
    assert np.all(np.isfinite(res.angles)) and np.all(np.isfinite(res.residual))
    assert np.all(res.residual[res.reached] < 1e-6)
    lim = rig.limits
    assert np.all(res.angles >= lim[:, 0] - 1e-12) and np.all(res.angles <= lim[:, 1] + 1e-12)


@settings(max_examples=40, deadline=None, derandomize=True)
@given(frac=st.floats(0.55, 0.97), ang=st.floats(-0.6, 0.9), bones=st.sampled_from([2, 3]))
def test_ccd_property_reachable_under_a_millimetre(frac, ang, bones):
    rig = RIG2
    l1, l2 = leg_lengths(rig)
    hip = rig.fk().positions[rig.index("hip_l")]
    t = hip + frac * (l1 + l2) * np.array([np.sin(ang), -np.cos(ang)])
    if bones == 3:
        t = t + np.array(rig.joint("toe_l").offset)
    res = ik.ccd(rig, ik.leg_chain(rig, bones=bones), t, tol=1e-4, max_iter=500)
    assert res.reached[0] and res.residual[0] < 1e-3
