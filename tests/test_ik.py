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


# ---------------------------------------------------------------- 3D CCD against a reference

def reference_ccd(rig, chain, target, q0, tol=1e-4, max_iter=60):
    """One solve of Lander's CCD done the plain way: world positions and hinge axes from a
    full FK of the rig before every turn (the batched solver keeps its own frames)."""
    from jumplab.skeleton import axis_angle_matrix, rotvec_to_matrix

    idx = [rig.index(n) for n in chain]
    dofs = [(i, d) for i in idx[:-1] for d in range(rig.joints[i].n_dof)]
    gi = [int(rig.dof_start[i]) + d for i, d in dofs]
    lo, hi = rig.limits[gi, 0], rig.limits[gi, 1]
    q = np.array(q0, dtype=float)
    q[gi] = np.clip(q[gi], lo, hi)

    def turn(k):
        kin = rig.fk(q)
        i, d = dofs[k]
        p = rig.parent_index[i]
        r = kin.rotations[p] if p >= 0 else np.eye(3)
        if rig.joints[i].rotation:
            r = r @ rotvec_to_matrix(np.array(rig.joints[i].rotation))
        start = int(rig.dof_start[i])
        for dd in range(d):
            r = r @ axis_angle_matrix(rig.axes[start + dd], q[start + dd])
        a = r @ rig.axes[start + d]
        v1 = kin.positions[idx[-1]] - kin.positions[i]
        v2 = target - kin.positions[i]
        v1 = v1 - a * (a @ v1)
        v2 = v2 - a * (a @ v2)
        if np.linalg.norm(v1) <= 1e-9 * tol or np.linalg.norm(v1) * np.linalg.norm(v2) == 0:
            return
        ang = np.arctan2(a @ np.cross(v1, v2), v1 @ v2)
        q[gi[k]] = np.clip(q[gi[k]] + ang, lo[k], hi[k])

    def resid():
        return float(np.linalg.norm(rig.fk(q).positions[idx[-1]] - target))

    res, iters, kicks = resid(), 0, 0
    if res <= tol:
        return q, 0, res
    root = [k for k, (i, _) in enumerate(dofs) if i == idx[0]]
    for it in range(1, max_iter + 1):
        iters, before = it, res
        for k in range(len(dofs) - 1, -1, -1):
            turn(k)
        res = resid()
        if res <= tol:
            break
        if abs(before - res) <= 1e-3 * tol:
            if kicks == 3:
                break
            q[gi] += 0.5 * (0.5 * (lo + hi) - q[gi])
            for k in root:
                turn(k)
            kicks += 1
            res = resid()
    return q, iters, res


def _arm_rig():
    """A 3D arm with rest rotations, a non-coordinate hinge axis and a joint the chain skips."""
    J = jl.Joint
    return jl.Rig((
        J("base", None, (0.0, 1.0, 0.0), mass=1.0),
        J("shoulder", "base", (0.1, 0.2, 0.0), mass=1.0, dofs=((0, 0, 1), (1, 0, 0)),
          limits=((-2.0, 2.0), (-1.0, 1.0)), rotation=(0.1, 0.2, -0.3)),
        J("elbow", "shoulder", (0.0, -0.3, 0.05), mass=1.0, dofs=((0.6, 0.0, 0.8),),
          limits=((0.0, 2.5),)),
        J("wrist", "elbow", (0.0, -0.25, 0.0), mass=1.0, dofs=((0, 1, 0), (0, 0, -1)),
          limits=((-1.0, 1.0), (-0.5, 1.2)), rotation=(0.0, 0.3, 0.0)),
        J("hand", "wrist", (0.05, -0.1, 0.0), mass=0.5, tip=(0.0, -0.05, 0.0)),
    ))


def _leg_targets_3d(n, seed):
    """Targets around the 3D left leg: in reach, off the sagittal plane, and out of reach."""
    rng = np.random.default_rng(seed)
    hip = RIG3.fk().positions[RIG3.index("hip_l")]
    d = rng.normal(size=(n, 3)) * np.array([0.4, 0.3, 0.25]) + np.array([0.1, -0.6, 0.0])
    d[:2] = [[0.0, -2.0, 0.3], [1.5, 0.2, -0.4]]  # out of reach
    return hip + d


def test_ccd_3d_matches_reference_solver():
    targets = _leg_targets_3d(10, seed=5)
    chain = ik.leg_chain(RIG3)
    res = ik.ccd(RIG3, chain, targets, tol=1e-4, max_iter=60)
    start = np.zeros(RIG3.n_dof)  # ccd's default start: chain flexions at 0.3 rad
    for n in ("hip_l", "knee_l"):
        start[RIG3.dof_index(n)] = 0.3
    for i, t in enumerate(targets):
        q, iters, r = reference_ccd(RIG3, chain, t, start, tol=1e-4, max_iter=60)
        np.testing.assert_allclose(res.angles[i], q, atol=1e-7)
        assert res.iterations[i] == iters
        assert res.residual[i] == pytest.approx(r, abs=1e-9)
    assert not res.reached[:2].any()


@pytest.mark.parametrize("shared", [True, False], ids=["shared-start", "per-solve-start"])
def test_ccd_3d_general_chain_matches_reference(shared):
    rig = _arm_rig()
    chain = ("shoulder", "wrist", "hand")  # skips the elbow, whose angle stays as given
    rng = np.random.default_rng(7)
    n = 8
    q0 = np.zeros((n, rig.n_dof))
    q0[:, rig.dof_index("elbow")] = 0.7 if shared else rng.uniform(0.2, 1.5, n)
    q0[:, rig.dof_index("shoulder")] = 0.3
    q0[:, rig.dof_index("wrist.abd")] = 0.2
    rr = np.array([0.05, -0.1, 0.2])
    # reachable targets: the hand at random chain angles (the last two anywhere near)
    qt = q0.copy()
    for name in ("shoulder.flex", "shoulder.abd", "wrist.flex", "wrist.abd"):
        d = rig.dof_index(name)
        qt[:, d] = rng.uniform(*(0.9 * rig.limits[d]), n)
    targets = rig.fk(qt, None, rr).positions[:, rig.index("hand")]
    targets[-2:] += rng.normal(0.0, 0.2, (2, 3))
    res = ik.ccd(rig, chain, targets, q0, root_rotation=rr, tol=1e-5, max_iter=80)
    assert np.all(res.angles[:, rig.dof_index("elbow")] == q0[:, rig.dof_index("elbow")])
    end = rig.fk(res.angles, None, rr).positions[:, rig.index("hand")]
    np.testing.assert_allclose(np.linalg.norm(end - targets, axis=-1), res.residual, atol=1e-12)
    assert res.reached.any()

    def ref_rig_fk(q):
        return rig.fk(q, None, rr)

    # the reference walks world frames; give it the same root rotation through a wrapper rig
    class Rotated:
        def __getattr__(self, name):
            return getattr(rig, name)

        def fk(self, q):
            return ref_rig_fk(q)

    for i in range(n):
        q, iters, r = reference_ccd(Rotated(), chain, targets[i], q0[i], tol=1e-5, max_iter=80)
        np.testing.assert_allclose(res.angles[i], q, atol=1e-7)
        assert res.iterations[i] == iters


def test_ccd_3d_agrees_with_two_bone_in_the_sagittal_plane():
    t = reachable_targets(RIG3, 200, seed=3)
    res = ik.ccd(RIG3, ik.leg_chain(RIG3), t, tol=1e-7, max_iter=2000)
    ok = res.reached
    assert ok.mean() > 0.95
    hip0 = RIG3.fk().positions[RIG3.index("hip_l")]
    hip, knee = ik.two_bone(*leg_lengths(RIG3), (t - hip0)[:, :2])
    np.testing.assert_allclose(res.angles[ok, RIG3.dof_index("knee_l")], knee[ok], atol=1e-3)
    np.testing.assert_allclose(res.angles[ok, RIG3.dof_index("hip_l")], hip[ok], atol=1e-3)
    # in-plane targets never turn the hip out of the plane
    for name in ("hip_l.abd", "hip_l.rot"):
        assert np.abs(res.angles[:, RIG3.dof_index(name)]).max() < 1e-9


def test_ccd_3d_straight_limb_on_a_hinge_axis_does_not_turn():
    # with the knee straight the end lies on the hip's rotation axis (along the thigh):
    # that dof cannot move the end, so CCD leaves it exactly where it started
    hip = RIG3.fk().positions[RIG3.index("hip_l")]
    l1, l2 = leg_lengths(RIG3)
    q0 = np.zeros(RIG3.n_dof)
    q0[RIG3.dof_index("hip_l.rot")] = 0.25
    t = hip + (l1 + l2) * np.array([[np.sin(0.4), -np.cos(0.4), 0.0]])
    res = ik.ccd(RIG3, ik.leg_chain(RIG3), t, q0, tol=1e-6, max_iter=300)
    assert res.reached[0]
    assert res.angles[0, RIG3.dof_index("hip_l.rot")] == 0.25
    assert res.angles[0, RIG3.dof_index("hip_l.flex")] == pytest.approx(0.4, abs=1e-5)


def test_ccd_3d_three_bone_and_root_pose_batch():
    rig = RIG3
    n = 300
    rng = np.random.default_rng(11)
    rp = np.array(rig.root.offset) + rng.normal(0.0, 0.05, (n, 3))
    rr = rng.normal(0.0, 0.2, (n, 3))
    q_true = np.zeros((n, rig.n_dof))
    for name in ("hip_l.flex", "hip_l.abd", "hip_l.rot", "knee_l", "ankle_l.flex",
                 "ankle_l.inv"):
        d = rig.dof_index(name)
        q_true[:, d] = rng.uniform(*(0.8 * rig.limits[d]), n)
    t = rig.fk(q_true, rp, rr).positions[:, rig.index("toe_l")]  # reachable by construction
    res = ik.ccd(rig, ik.leg_chain(rig, bones=3), t, root_position=rp, root_rotation=rr,
                 tol=1e-4, max_iter=500)
    end = rig.fk(res.angles, rp, rr).positions[:, rig.index("toe_l")]
    np.testing.assert_allclose(np.linalg.norm(end - t, axis=-1), res.residual, atol=1e-12)
    assert res.reached.mean() > 0.9
    assert np.all(res.residual[res.reached] <= 1e-4)
    lim = rig.limits
    assert np.all(res.angles >= lim[:, 0] - 1e-12) and np.all(res.angles <= lim[:, 1] + 1e-12)


def test_ccd_3d_unreachable_is_stretched_toward_target_and_flagged():
    rig = RIG3
    hip = rig.fk().positions[rig.index("hip_l")]
    d = np.array([[0.3, -2.5, 0.4], [0.9, -1.2, -0.6], [-0.5, -1.5, 0.2]])
    res = ik.ccd(rig, ik.leg_chain(rig), hip + d, tol=1e-4, max_iter=500)
    assert not res.reached.any()
    assert np.all(np.isfinite(res.angles))
    l1, l2 = leg_lengths(rig)
    np.testing.assert_allclose(res.residual, np.linalg.norm(d, axis=-1) - (l1 + l2), atol=1e-3)
    end = rig.fk(res.angles).positions[:, rig.index("ankle_l")] - hip
    cos = np.sum(end * d, -1) / np.linalg.norm(end, axis=-1) / np.linalg.norm(d, axis=-1)
    assert np.all(cos > 0.999)


@settings(max_examples=30, deadline=None, derandomize=True)
@given(x=st.floats(-0.5, 0.6), y=st.floats(-0.85, -0.3), z=st.floats(-0.35, 0.35))
def test_ccd_3d_property_residual_is_true_and_limits_hold(x, y, z):
    rig = RIG3
    hip = rig.fk().positions[rig.index("hip_l")]
    t = hip + np.array([x, y, z])
    res = ik.ccd(rig, ik.leg_chain(rig), t, tol=1e-4, max_iter=500)
    end = rig.fk(res.angles[0]).positions[rig.index("ankle_l")]
    assert abs(np.linalg.norm(end - t) - res.residual[0]) < 1e-12
    assert res.reached[0] == (res.residual[0] <= 1e-4)
    lim = rig.limits
    assert np.all(res.angles >= lim[:, 0] - 1e-12) and np.all(res.angles <= lim[:, 1] + 1e-12)
    if np.linalg.norm(t - hip) < 0.8 * sum(leg_lengths(rig)) and y < -0.5:
        assert res.reached[0]


@pytest.mark.parametrize("rig", [RIG2, RIG3], ids=["2d", "3d"])
def test_ccd_solves_are_independent_of_their_batch(rig):
    t = reachable_targets(rig, 40, seed=9)
    if rig.dim == 3:
        t[:, 2] += np.linspace(-0.2, 0.2, 40)
    chain = ik.leg_chain(rig)
    both = ik.ccd(rig, chain, t, tol=1e-5, max_iter=400)
    for i in (0, 17, 39):
        one = ik.ccd(rig, chain, t[i], tol=1e-5, max_iter=400)
        np.testing.assert_allclose(one.angles[0], both.angles[i], atol=1e-9)
        assert one.iterations[0] == both.iterations[i]


def test_ccd_2d_unreachable_is_full_stretch_toward_target():
    rig = RIG2
    hip = rig.fk().positions[rig.index("hip_l")]
    d = np.array([[0.4, -1.5], [1.2, -0.3], [-0.6, -1.0]])
    res = ik.ccd(rig, ik.leg_chain(rig), hip + d, tol=1e-4, max_iter=500)
    assert not res.reached.any()
    l1, l2 = leg_lengths(rig)
    np.testing.assert_allclose(res.residual, np.linalg.norm(d, axis=-1) - (l1 + l2), atol=1e-3)
    assert np.all(res.angles[:, rig.dof_index("knee_l")] < 0.1)  # the knee (nearly) straight


def test_ccd_and_plant_feet_refuse_bad_shapes():
    chain = ik.leg_chain(RIG3)
    t = np.zeros((4, 3))
    cases = [({"angles0": np.zeros(5)}, "angles0 must have shape"),
             ({"angles0": np.zeros((3, RIG3.n_dof))}, "angles0 must have shape"),
             ({"angles0": np.full(RIG3.n_dof, np.nan)}, "angles0 must be finite"),
             ({"root_position": np.zeros(2)}, "root_position must have shape"),
             ({"root_rotation": 0.3}, "root_rotation must have shape"),
             ({"root_rotation": np.full(3, np.inf)}, "root_rotation must be finite")]
    for kw, msg in cases:
        with pytest.raises(jl.JumpLabError, match=msg):
            ik.ccd(RIG3, chain, t, **kw)
    with pytest.raises(jl.JumpLabError, match="tol"):
        ik.ccd(RIG3, chain, t, tol=0.0)
    with pytest.raises(jl.JumpLabError, match="max_iter"):
        ik.ccd(RIG3, chain, t, max_iter=0)
    p = np.array(RIG3.root.offset)[None] - [0.0, 0.1, 0.0]
    with pytest.raises(jl.JumpLabError, match="angles must broadcast"):
        ik.plant_feet(RIG3, p, angles=np.zeros(4))
    with pytest.raises(jl.JumpLabError, match="root_rotation must broadcast"):
        ik.plant_feet(RIG3, p, root_rotation=np.zeros(2))
    with pytest.raises(jl.JumpLabError, match="finite"):
        ik.plant_feet(RIG3, p, angles=np.full(RIG3.n_dof, np.nan))
    with pytest.raises(jl.JumpLabError, match="finite"):
        ik.two_bone(0.5, 0.5, [np.nan, -0.5])
    with pytest.raises(jl.JumpLabError, match="positive"):
        ik.two_bone(np.inf, 0.5, [0.0, -0.5])
