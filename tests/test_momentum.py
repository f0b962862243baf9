"""Whole-body momenta (jumplab.physics.momentum) against finite differences and the definition."""

from __future__ import annotations

import numpy as np
import pytest
from numpy.testing import assert_allclose

import jumplab as jl
from jumplab.motion import Motion
from jumplab.physics import momentum as mm
from jumplab.skeleton import Joint, Rig, rotvec_to_matrix
from jumplab.stages import Stage


@pytest.fixture(scope="module", params=[2, 3])
def rig(request):
    return jl.humanoid_2d() if request.param == 2 else jl.humanoid_3d()


def random_state(rig, rng, batch=(5,)):
    q = rng.uniform(-0.8, 0.8, batch + (rig.n_dof,))
    rp = rng.normal(0, 0.5, batch + (rig.dim,))
    rshape = batch if rig.dim == 2 else batch + (3,)
    rr = rng.uniform(-1.5, 1.5, rshape)
    qd = rng.normal(0, 3, batch + (rig.n_dof,))
    vr = rng.normal(0, 2, batch + (rig.dim,))
    wr = rng.normal(0, 2, rshape)
    return q, rp, rr, qd, vr, wr


def test_velocities_match_finite_differences_of_fk(rig):
    rng = np.random.default_rng(1)
    q, rp, rr, qd, vr, rrd = random_state(rig, rng)
    k = mm.segment_kinematics(rig, q, rp, rr, qd, vr, rrd)
    h = 1e-6

    def at(s):
        return rig.segment_coms(q + s * qd, rp + s * vr, rr + s * rrd), \
            rig.fk(q + s * qd, rp + s * vr, rr + s * rrd)

    cp, kp = at(h)
    cm, km = at(-h)
    assert_allclose(k.coms, rig.segment_coms(q, rp, rr), atol=1e-12)
    assert_allclose(k.com_velocities, (cp - cm) / (2 * h), atol=1e-6)
    assert_allclose(k.velocities, (kp.positions - km.positions) / (2 * h), atol=1e-6)
    assert_allclose(k.rotations, rig.fk(q, rp, rr).rotations, atol=1e-12)
    rdot = (kp.rotations - km.rotations) / (2 * h)
    w = np.einsum("...ij,...kj->...ik", rdot, k.rotations)   # Ṙ Rᵀ = [ω]×
    if rig.dim == 2:
        assert_allclose(w[..., 1, 0], k.angular_velocities, atol=1e-6)
    else:
        got = np.stack([w[..., 2, 1], w[..., 0, 2], w[..., 1, 0]], -1)
        assert_allclose(got, k.angular_velocities, atol=1e-6)


def test_momentum_is_the_definition(rig):
    rng = np.random.default_rng(2)
    q, rp, rr, qd, vr, rrd = random_state(rig, rng, (3,))
    k = mm.segment_kinematics(rig, q, rp, rr, qd, vr, rrd)
    m = mm.momentum(rig, q, rp, rr, qd, vr, rrd)
    for b in range(3):
        c = rig.masses @ k.coms[b] / rig.mass
        v = rig.masses @ k.com_velocities[b] / rig.mass
        total = np.zeros(3)
        for i, mi in enumerate(rig.masses):
            r = np.zeros(3)
            u = np.zeros(3)
            r[: rig.dim] = k.coms[b, i] - c
            u[: rig.dim] = k.com_velocities[b, i] - v
            total += mi * np.cross(r, u)
            if rig.dim == 2:
                total[2] += rig.inertias[i] * k.angular_velocities[b, i]
            else:
                rot = k.rotations[b, i]
                total += rot @ rig.inertias[i] @ rot.T @ k.angular_velocities[b, i]
        assert_allclose(m.com[b], c, atol=1e-12)
        assert_allclose(m.linear[b], rig.mass * v, atol=1e-9)
        want = total[2] if rig.dim == 2 else total
        assert_allclose(m.angular[b], want, atol=1e-9)


def test_momentum_is_linear_in_the_velocities(rig):
    rng = np.random.default_rng(3)
    q, rp, rr, qd1, vr1, w1 = random_state(rig, rng, (4,))
    _, _, _, qd2, vr2, w2 = random_state(rig, rng, (4,))

    def ang(qd, vr, w):
        return mm.angular_momentum(rig, q, rp, rr, qd, vr, root_angular_velocity=w)

    a, b = 0.7, -1.3
    assert_allclose(ang(a * qd1 + b * qd2, a * vr1 + b * vr2, a * w1 + b * w2),
                    a * ang(qd1, vr1, w1) + b * ang(qd2, vr2, w2), atol=1e-9)
    # the root's linear velocity does not change L about the CoM
    assert_allclose(ang(qd1, vr1, w1), ang(qd1, vr2, w1), atol=1e-9)


def test_rotvec_rate_and_angular_velocity():
    rng = np.random.default_rng(4)
    r = rng.normal(0, 1, (6, 3))
    r[0] = [1e-6, 0.0, -2e-6]     # the small-angle series
    rd = rng.normal(0, 1, (6, 3))
    h = 1e-6
    rdot = (rotvec_to_matrix(r + h * rd) - rotvec_to_matrix(r - h * rd)) / (2 * h)
    w = np.einsum("...ij,...kj->...ik", rdot, rotvec_to_matrix(r))
    want = np.stack([w[..., 2, 1], w[..., 0, 2], w[..., 1, 0]], -1)
    got = mm.angular_velocity_from_rotvec_rate(r, rd)
    assert_allclose(got, want, atol=1e-7)
    assert_allclose(mm.rotvec_rate_from_angular_velocity(r, got), rd, atol=1e-9)


def test_root_rate_for_momentum_gives_that_momentum(rig):
    rng = np.random.default_rng(5)
    q, rp, rr, qd, vr, _ = random_state(rig, rng, (20,))
    lshape = (20,) if rig.dim == 2 else (20, 3)
    want = rng.normal(0, 30, lshape)
    w = mm.root_rate_for_momentum(rig, want, q, rp, rr, qd, vr)
    assert w.shape == lshape
    got = mm.angular_momentum(rig, q, rp, rr, qd, vr, root_angular_velocity=w)
    assert_allclose(got, want, rtol=0, atol=1e-9)
    # L broadcast against one pose
    one = mm.root_rate_for_momentum(rig, want, q[0], rp[0], rr[0], qd[0], vr[0])
    assert one.shape == lshape
    assert_allclose(mm.angular_momentum(rig, q[0], rp[0], rr[0], qd[0],
                                        root_angular_velocity=one), want, atol=1e-9)


def test_locked_inertia_matches_rigid_rotation(rig):
    rng = np.random.default_rng(6)
    q, rp, rr, _, _, _ = random_state(rig, rng, (4,))
    a = mm.locked_inertia(rig, q, rp, rr)
    if rig.dim == 2:
        got = mm.angular_momentum(rig, q, rp, rr, root_angular_velocity=np.full(4, 2.0))
        assert_allclose(got, 2.0 * a, rtol=1e-12)
    else:
        w = rng.normal(0, 1, (4, 3))
        got = mm.angular_momentum(rig, q, rp, rr, root_angular_velocity=w)
        assert_allclose(got, np.einsum("bij,bj->bi", a, w), atol=1e-10)
        assert_allclose(a, np.swapaxes(a, -1, -2), atol=1e-12)


def test_motion_momentum_of_a_spinning_rigid_body_is_constant():
    rig = jl.humanoid_3d()
    n = 60
    t = np.arange(n) / 60
    q, rp, _ = rig.rest_pose()
    w = np.array([0.5, 4.0, -1.0])     # a rotation vector sweeping past π
    rr = np.outer(t, w)
    mo = Motion.from_angles(rig, t, [Stage.IN_AIR] * n, np.tile(q, (n, 1)),
                            np.tile(rp, (n, 1)), rr)
    vel = mm.motion_velocities(mo)
    assert_allclose(vel.root_angular_velocity, np.tile(w, (n, 1)), atol=1e-9)
    got = mm.motion_momentum(mo).angular
    want = mm.locked_inertia(rig, q, rp, rr) @ w[:, None]
    assert_allclose(got, want[..., 0], atol=1e-8)


def test_point_masses_and_bad_input():
    pts = Rig((Joint("a", None, (0.0, 1.0), mass=1.0, tip=(0.0, -0.5)),))
    with pytest.raises(jl.JumpLabError, match="locked inertia"):
        mm.root_rate_for_momentum(pts, 1.0, np.zeros(0))
    two = Rig((Joint("a", None, (0.0, 1.0), mass=1.0),
               Joint("b", "a", (0.0, -1.0), mass=1.0, dofs=((0, 0, 1),), tip=(0.0, -0.5))))
    w = mm.root_rate_for_momentum(two, 1.0, [0.0])   # point masses: L = 2 m (1/2)² ω
    assert_allclose(w, 2.0)
    rig = jl.humanoid_2d()
    with pytest.raises(jl.JumpLabError, match="angle_rates"):
        mm.momentum(rig, angle_rates=np.zeros(3))
    with pytest.raises(jl.JumpLabError, match="not both"):
        mm.momentum(rig, root_rotation_rate=1.0, root_angular_velocity=1.0)
    with pytest.raises(jl.JumpLabError, match="finite"):
        mm.momentum(rig, root_velocity=[np.nan, 0.0])
    with pytest.raises(jl.JumpLabError, match="Motion"):
        mm.motion_momentum("not a motion")
    t = np.arange(2) / 60
    q, rp, rr = rig.rest_pose()
    short = Motion.from_angles(rig, t, [Stage.IN_AIR] * 2, np.tile(q, (2, 1)),
                               np.tile(rp, (2, 1)), np.zeros(2))
    with pytest.raises(jl.JumpLabError, match="at least 3 frames"):
        mm.motion_velocities(short)


def test_midpoint_momentum_matches_the_exact_momentum_halfway(rig):
    rng = np.random.default_rng(7)
    n, fps = 30, 120.0
    amp = rng.uniform(0.0, 0.4, rig.n_dof)
    freq = rng.uniform(1.0, 4.0, rig.n_dof)
    w = 1.5 if rig.dim == 2 else np.array([0.4, 1.5, -0.7])
    v = np.zeros(rig.dim)
    v[0] = 1.0

    def pose(t):
        t = np.asarray(t)[..., None]
        q = amp * np.sin(freq * t)
        qd = amp * freq * np.cos(freq * t)
        rr = (w * t[..., 0]) if rig.dim == 2 else t * w
        return q, rig.root.offset + t * v, rr, qd

    t = np.arange(n) / fps
    q, rp, rr, _ = pose(t)
    mo = Motion.from_angles(rig, t, [Stage.IN_AIR] * n, q, rp, rr)
    mid = mm.motion_midpoint_momentum(mo)
    tm = t[:-1] + 0.5 / fps
    qm, rpm, rrm, qdm = pose(tm)
    wm = np.full(n - 1, w) if rig.dim == 2 else np.tile(w, (n - 1, 1))  # constant axis: ω = ṙ
    exact = mm.momentum(rig, qm, rpm, rrm, qdm, np.tile(v, (n - 1, 1)),
                        root_angular_velocity=wm)
    scale = np.abs(exact.angular).max()
    assert_allclose(mid.angular, exact.angular, atol=2e-3 * scale)
    assert_allclose(mid.linear, exact.linear, atol=2e-3 * np.abs(exact.linear).max())
    # stride 2 is stride 1 on every other frame
    wide = mm.motion_midpoint_momentum(mo, stride=2)
    for off in (0, 1):
        sub = Motion.from_angles(rig, t[off::2], [Stage.IN_AIR] * len(t[off::2]), q[off::2],
                                 rp[off::2], rr[off::2])
        assert_allclose(wide.angular[off::2], mm.motion_midpoint_momentum(sub).angular,
                        rtol=1e-9, atol=1e-9)
    for bad in (0, n, 1.5, True):
        with pytest.raises(jl.JumpLabError, match="stride"):
            mm.motion_midpoint_momentum(mo, stride=bad)
