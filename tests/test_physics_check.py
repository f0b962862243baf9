"""check_physics: Newton-Euler from a motion's frames, on motions whose physics we know."""

from __future__ import annotations

import numpy as np
import pytest
from numpy.testing import assert_allclose

import jumplab as jl
from jumplab.errors import JumpLabError
from jumplab.motion import Motion
from jumplab.physics import momentum as mm
from jumplab.physics.check import CHECKS, DEFAULT_FORCE_TOL, PhysicsReport, check_physics
from jumplab.skeleton import Joint, Rig
from jumplab.stages import Stage

FPS = 60.0


@pytest.fixture(scope="module", params=[2, 3], ids=["2d", "3d"])
def rig(request):
    return jl.humanoid_2d() if request.param == 2 else jl.humanoid_3d()


def _rot0(rig, n):
    return np.zeros(n) if rig.dim == 2 else np.zeros((n, 3))


def standing(rig, n=30, stage=Stage.WINDUP, root=None, root_rotation=None, angles=None):
    q, rp, _ = rig.rest_pose()
    t = np.arange(n) / FPS
    rp = np.tile(rp, (n, 1)) if root is None else root
    rr = _rot0(rig, n) if root_rotation is None else root_rotation
    qq = np.tile(q, (n, 1)) if angles is None else angles
    return Motion.from_angles(rig, t, [stage] * n, qq, rp, rr)


_THROWN: dict[int, tuple] = {}


def thrown(rig, n=50):
    """A body in flight: the legs and arms swing, the root turns so that L stays L0
    (integrated with RK4, 2 sub-steps per frame), the CoM flies a parabola. The first ``n``
    of 50 frames (integrated once per rig)."""
    if rig.dim not in _THROWN:
        _THROWN[rig.dim] = _integrate_throw(rig, 50)
    angles, root, rr, L0 = _THROWN[rig.dim]
    t = np.arange(n) / FPS
    return Motion.from_angles(rig, t, [Stage.IN_AIR] * n, angles[:n], root[:n], rr[:n]), L0


def _integrate_throw(rig, n, swing=2.0):
    rng = np.random.default_rng(0)
    dt = 1.0 / FPS
    sub = 2
    h = dt / sub
    base = rng.uniform(0.0, 0.4, rig.n_dof)
    amp = rng.uniform(0.0, 0.3, rig.n_dof)
    freq = rng.uniform(1.0, 3.0, rig.n_dof)

    def q(t):
        return base + amp * np.sin(swing * freq * t)

    def qd(t):
        return amp * swing * freq * np.cos(swing * freq * t)

    L0 = 20.0 if rig.dim == 2 else np.array([3.0, -2.0, 20.0])

    def f(t, r):
        w = mm.root_rate_for_momentum(rig, L0, q(t), None, r, qd(t))
        return w if rig.dim == 2 else mm.rotvec_rate_from_angular_velocity(r, w)

    r = np.zeros(()) if rig.dim == 2 else np.zeros(3)
    rots = []
    for i in range(n):
        rots.append(np.array(r))
        t = i * dt
        for k in range(sub):
            s = t + k * h
            k1 = f(s, r)
            k2 = f(s + h / 2, r + h / 2 * k1)
            k3 = f(s + h / 2, r + h / 2 * k2)
            k4 = f(s + h, r + h * k3)
            r = r + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
    times = np.arange(n) * dt
    rr = np.array(rots)
    angles = np.array([q(t) for t in times])
    g = np.zeros(rig.dim)
    g[1] = -9.81
    v0 = np.zeros(rig.dim)
    v0[:2] = [2.0, 3.0]
    c = np.array([0.0, 1.0] + [0.0] * (rig.dim - 2)) + times[:, None] * v0 \
        + 0.5 * times[:, None] ** 2 * g
    offset = rig.com(angles, np.zeros(rig.dim), rr)     # CoM relative to the root
    return angles, c - offset, rr, L0


# ---------------------------------------------------------------------- passing motions


def test_a_thrown_body_with_constant_momentum_passes(rig):
    motion, L0 = thrown(rig)
    report = check_physics(motion)
    assert report.ok, report.summary()
    assert isinstance(report, PhysicsReport)
    assert set(report.checks) == set(CHECKS)
    assert_allclose(report.angular_momentum, np.broadcast_to(L0, report.angular_momentum.shape),
                    atol=0.05)
    assert_allclose(report.force, 0.0, atol=1e-6 * report.weight)
    assert report.results["angular_momentum_constant_in_flight"].frames_checked == motion.n_frames
    assert report.results["angular_momentum_constant_in_flight"].worst < 0.05
    assert not report.loaded.any() and np.all(np.isnan(report.cop))


def test_standing_still_passes(rig):
    report = check_physics(standing(rig))
    assert report.ok, report.summary()
    assert_allclose(report.vertical_force_bw, 1.0, atol=1e-9)
    assert report.loaded.all()
    assert_allclose(report.cop[:, 0], report.com[:, 0], atol=1e-9)   # under the CoM
    assert np.all(report.cop_margin > 0)
    assert_allclose(report.friction_ratio, 0.0, atol=1e-9)
    assert_allclose(report.angular_momentum, 0.0, atol=1e-9)
    assert report.results["cop_inside_support"].frames_checked == 30
    assert report.results["angular_momentum_constant_in_flight"].frame == -1


def test_accelerating_sideways_moves_the_cop_behind_the_com(rig):
    n = 30
    t = np.arange(n) / FPS
    a = np.zeros(rig.dim)
    a[0] = 1.5
    if rig.dim == 3:
        a[2] = -0.8
    root = rig.root.offset + 0.5 * t[:, None] ** 2 * a
    report = check_physics(standing(rig, root=root), mu=0.2, force_tol=0.0)
    ground = report.ground_height[0]
    lever = report.com[:, 1] - ground
    # no angular momentum: p = c - (c_y - h) a / g along each ground axis
    assert_allclose(report.cop[:, 0], report.com[:, 0] - lever * a[0] / 9.81, atol=1e-6)
    if rig.dim == 3:
        assert_allclose(report.cop[:, 2], report.com[:, 2] - lever * a[2] / 9.81, atol=1e-6)
        assert_allclose(report.free_moment, 0.0, atol=1e-6)
    assert_allclose(report.friction_ratio, np.linalg.norm(a) / 9.81, atol=1e-9)
    assert report.checks["friction_within_cone"]
    tight = check_physics(standing(rig, root=root), mu=0.1, force_tol=0.0)
    assert not tight.checks["friction_within_cone"]
    assert tight.results["friction_within_cone"].worst == pytest.approx(np.linalg.norm(a) / 9.81)
    assert_allclose(tight.friction_least, tight.friction_ratio, atol=1e-12)


def test_friction_has_the_tolerance_of_the_frames(rig):
    # the cone is judged within tol of mu: a slide in the engine reads 0.80-0.81 at mu 0.8
    n = 30
    t = np.arange(n) / FPS
    a = np.zeros(rig.dim)
    a[0] = 2.0
    root = rig.root.offset + 0.5 * t[:, None] ** 2 * a
    ratio = 2.0 / 9.81
    assert check_physics(standing(rig, root=root), mu=ratio / 1.04, force_tol=0.0).checks[
        "friction_within_cone"]
    tight = check_physics(standing(rig, root=root), mu=ratio / 1.06, force_tol=0.0)
    assert not tight.checks["friction_within_cone"]
    assert tight.results["friction_within_cone"].limit == pytest.approx(1.05 * ratio / 1.06)


def test_a_light_load_is_judged_within_the_frames_force_resolution(rig):
    # a body sinking at 0.9 g while it slides: a load of 0.1 body weights, where the frames'
    # force is known to DEFAULT_FORCE_TOL body weights (the engine's own force differs from
    # theirs by up to 0.009 there); the least ratio of a force that close is judged
    n = 30
    t = np.arange(n) / FPS
    a = np.zeros(rig.dim)
    a[0], a[1] = -0.087 * 9.81, -0.9 * 9.81
    root = rig.root.offset + 0.5 * t[:, None] ** 2 * a
    rep = check_physics(standing(rig, root=root), mu=0.8)
    assert rep.loaded[1:-1].all()
    assert_allclose(rep.friction_ratio[rep.loaded], 0.87, rtol=1e-6)
    delta = DEFAULT_FORCE_TOL
    assert_allclose(rep.friction_least[rep.loaded], (0.087 - delta) / (0.1 + delta),
                    rtol=1e-6)
    assert rep.checks["friction_within_cone"]
    exact = check_physics(standing(rig, root=root), mu=0.8, force_tol=0.0)
    assert not exact.checks["friction_within_cone"]
    # the same ratio under a body weight: the resolution moves it by 2 %, and it fails
    b = a.copy()
    b[0], b[1] = -0.87 * 9.81, 0.0
    heavy = check_physics(standing(rig, root=rig.root.offset + 0.5 * t[:, None] ** 2 * b),
                          mu=0.8)
    assert not heavy.checks["friction_within_cone"]
    # the CoP's reach: a force error of delta moves p by (|h - c_y| + |p - c|) delta / F_y
    k = int(np.flatnonzero(rep.loaded)[3])
    lever = rep.com[k, 1] - rep.ground_height[k]
    axes = [abs(rep.cop[k, 0] - rep.com[k, 0])]
    if rig.dim == 3:
        axes.append(abs(rep.cop[k, 2] - rep.com[k, 2]))
    want = np.linalg.norm([lever + d for d in axes]) * delta / 0.1
    assert rep.cop_reach[k] == pytest.approx(want, rel=1e-6)
    with pytest.raises(JumpLabError, match="force_tol"):
        check_physics(standing(rig), force_tol=-0.1)


def test_the_frames_truncation_error_joins_their_resolution(rig):
    # a body bobbing at 3 Hz: the second difference's error, M (c''_dt - c''), against
    # Richardson's estimate from the frames alone, (c''_2dt - c''_dt) / 3
    n = 40
    t = np.arange(n) / FPS
    w, amp = 2 * np.pi * 3.0, 0.02
    root = np.tile(rig.root.offset, (n, 1))
    root[:, 1] += amp * np.sin(w * t)
    rep = check_physics(standing(rig, n, root=root))
    weight = rep.weight
    err = rep.mass * np.abs(rep.com_acceleration[:, 1] + amp * w * w * np.sin(w * t))
    est = rep.force_resolution - DEFAULT_FORCE_TOL * weight
    sel = np.zeros(n, bool)
    sel[2:-2] = np.abs(np.sin(w * t[2:-2])) > 0.3
    assert sel.sum() > 20
    assert_allclose(est[sel], err[sel], rtol=0.02)
    assert est.max() > 0.004 * weight   # not nothing: 0.5 % of body weight at the peaks
    assert rep.loaded.all()
    # the CoP's reach takes it in: ((|h - c_y| + |p - c|) delta + moment error) / F_y
    k = int(np.flatnonzero(sel)[3])
    lever = rep.com[k, 1] - rep.ground_height[k]
    d, e = rep.force_resolution[k], rep.moment_resolution[k]
    axes = [abs(rep.cop[k, 0] - rep.com[k, 0])]
    if rig.dim == 3:
        axes.append(abs(rep.cop[k, 2] - rep.com[k, 2]))
    want = np.linalg.norm([(lever + a) * d + e for a in axes]) / rep.force[k, 1]
    assert rep.cop_reach[k] == pytest.approx(want, rel=1e-9)
    # without it, force_tol alone; standing still there is nothing to add
    off = check_physics(standing(rig, n, root=root), truncation=False)
    assert_allclose(off.force_resolution, DEFAULT_FORCE_TOL * weight, rtol=1e-12)
    assert_allclose(off.moment_resolution, 0.0, atol=0)
    still = check_physics(standing(rig))
    assert_allclose(still.force_resolution, DEFAULT_FORCE_TOL * weight, rtol=1e-9)
    assert_allclose(still.moment_resolution, 0.0, atol=1e-9)
    with pytest.raises(JumpLabError, match="truncation"):
        check_physics(standing(rig), truncation="yes")


def test_the_moment_truncation_error_matches_richardson():
    # 2D, the standing body rocked about the pelvis, theta = A sin(w t): about its CoM
    # L = I theta' with the locked inertia I, so the frames' dL/dt errs by its
    # difference from I theta''
    rig = jl.humanoid_2d()
    n = 40
    t = np.arange(n) / FPS
    w, amp = 2 * np.pi * 2.5, 0.2
    rep = check_physics(standing(rig, n, root_rotation=amp * np.sin(w * t)))
    inertia = float(mm.locked_inertia(rig))
    err = np.abs(rep.angular_momentum_rate + inertia * amp * w * w * np.sin(w * t))
    sel = np.zeros(n, bool)
    sel[2:-2] = np.abs(np.sin(w * t[2:-2])) > 0.3
    assert_allclose(rep.moment_resolution[sel], err[sel], rtol=0.02)
    assert rep.moment_resolution.max() > 1.0   # N m


def test_a_yaw_spin_up_needs_a_free_moment():
    rig = jl.humanoid_3d()
    n, alpha = 30, 2.0
    t = np.arange(n) / FPS
    q, rp, _ = rig.rest_pose()
    rr = np.zeros((n, 3))
    rr[:, 1] = 0.5 * alpha * t**2               # turning about the vertical, speeding up
    c0 = rig.com(q, rp, np.zeros(3))
    root = c0 - rig.com(q, np.zeros(3), rr)      # the CoM stays put
    report = check_physics(standing(rig, root=root, root_rotation=rr))
    iyy = mm.locked_inertia(rig, q, rp, np.zeros(3))[1, 1]
    assert_allclose(report.vertical_force_bw, 1.0, atol=1e-6)
    assert_allclose(report.free_moment[2:-2], alpha * iyy, rtol=1e-3)


def test_point_masses_are_physics_too():
    two = Rig((Joint("a", None, (0.0, 1.0), mass=1.0),
               Joint("b", "a", (0.0, -1.0), mass=1.0, dofs=((0, 0, 1),), tip=(0.0, -0.5))))
    n = 20
    t = np.arange(n) / FPS
    rr = 3.0 * t                                 # a spinning dumbbell: L = 0.5 * 3
    com = two.com(np.zeros((n, 1)), np.zeros((n, 2)), rr)
    c = np.c_[t, 2.0 - 4.905 * t**2]
    motion = Motion.from_angles(two, t, [Stage.IN_AIR] * n, np.zeros((n, 1)), c - com, rr)
    report = check_physics(motion)
    assert report.ok, report.summary()
    assert_allclose(report.angular_momentum, 1.5, atol=1e-3)


# ---------------------------------------------------------------------- failing motions


def test_falling_faster_than_g_on_the_ground_fails(rig):
    n = 20
    t = np.arange(n) / FPS
    root = np.tile(np.asarray(rig.root.offset), (n, 1))
    root[:, 1] -= 0.5 * 1.5 * 9.81 * t**2          # the CoM drops at 1.5 g, feet "on the ground"
    report = check_physics(standing(rig, n, root=root))
    assert not report.checks["vertical_force_nonnegative"]
    assert not report.ok
    worst = report.results["vertical_force_nonnegative"]
    assert worst.worst == pytest.approx(-0.5, abs=1e-6)   # F_y = M (g - 1.5 g)
    assert "vertical_force_nonnegative" in report.failed
    assert "FAIL" in report.summary()


def test_a_ballistic_motion_marked_on_the_ground_is_not_judged_as_flight(rig):
    motion, _ = thrown(rig, n=20)
    grounded = motion.replace(on_ground=np.ones(20, bool))
    report = check_physics(grounded)
    # no load on the feet: neither CoP nor friction is judged, and there is no flight
    assert not report.loaded.any()
    assert report.results["com_acceleration_ballistic_in_flight"].frames_checked == 0


def test_a_flight_that_swings_without_turning_fails(rig):
    motion, _ = thrown(rig, n=40)
    frozen = Motion.from_angles(rig, motion.times, motion.stages, motion.angles,
                                motion.root_position, np.zeros_like(motion.root_rotation))
    # the root does not answer the limbs' swing: L is not constant, and the CoM (placed for
    # the turning root) is no longer ballistic either
    report = check_physics(frozen)
    assert not report.checks["angular_momentum_constant_in_flight"]


@pytest.mark.parametrize("dim", [2, 3])
def test_the_seed_torque_push_makes_the_ground_pull(dim):
    rig = jl.humanoid_2d() if dim == 2 else jl.humanoid_3d()
    target = (1.2, 0.0) if dim == 2 else (1.2, 0.0, 0.0)
    jump = jl.plan_jump(rig, target, method="torque")
    report = check_physics(jump.motion)
    takeoff = int(report.contact_changes[0])
    assert not report.on_ground[takeoff]
    # the kinematic push: the ground would have to pull the feet before takeoff ...
    assert not report.checks["vertical_force_nonnegative"]
    before = report.vertical_force_bw[:takeoff]
    assert before.min() < -0.5
    # ... and the CoP leaves the feet during the push
    assert not report.checks["cop_inside_support"]
    push = np.asarray(report.loaded[:takeoff])
    assert np.any(report.cop_margin[:takeoff][push] < -0.2)
    assert report.results["cop_inside_support"].frame < takeoff or \
        report.results["cop_inside_support"].worst > 0.2
    text = report.summary()
    for name in CHECKS:
        assert name in text
    assert "takeoff" in text


# ---------------------------------------------------------------------- shapes, errors


def test_report_shapes(rig):
    motion, _ = thrown(rig, n=12)
    r = check_physics(motion)
    n, d = 12, rig.dim
    lshape = (n,) if d == 2 else (n, 3)
    assert r.force.shape == (n, d) and r.cop.shape == (n, d) and r.com.shape == (n, d)
    assert r.angular_momentum.shape == lshape and r.angular_momentum_rate.shape == lshape
    for a in (r.friction_ratio, r.cop_margin, r.free_moment, r.ground_height, r.loaded,
              r.flight, r.on_ground, r.times):
        assert a.shape == (n,)
    assert r.support.shape == (n, 2)
    assert r.contact_changes.shape == (0,)
    assert r.momentum_jumps.shape == (0,) if d == 2 else (0, 3)
    assert set(r.worst) == set(CHECKS)
    assert "PhysicsReport" in repr(r)


def test_contact_changes_skip_boundary_frames():
    rig = jl.humanoid_2d()
    motion = standing(rig, 30)
    on = np.ones(30, bool)
    on[10:20] = False
    r = check_physics(motion.replace(on_ground=on), boundary=2)
    assert r.contact_changes.tolist() == [10, 20]
    assert np.flatnonzero(r.flight).tolist() == list(range(12, 18))
    # standing still "in the air" is not ballistic
    assert not r.checks["com_acceleration_ballistic_in_flight"]


def test_bad_input():
    rig = jl.humanoid_2d()
    motion = standing(rig, 10)
    with pytest.raises(jl.JumpLabError, match="Motion"):
        check_physics("a motion")
    with pytest.raises(jl.JumpLabError, match="at least 3 frames"):
        check_physics(standing(rig, 2))
    with pytest.raises(jl.JumpLabError, match=r"mu must be .*> 0, got 0"):
        check_physics(motion, mu=0.0)
    with pytest.raises(jl.JumpLabError, match=r"mu .* got -1"):
        check_physics(motion, mu=-1)
    with pytest.raises(jl.JumpLabError, match="tol"):
        check_physics(motion, tol=float("nan"))
    with pytest.raises(jl.JumpLabError, match="g must"):
        check_physics(motion, g=0)
    with pytest.raises(jl.JumpLabError, match="boundary"):
        check_physics(motion, boundary=-1)
    one = Rig((Joint("a", None, (0.0, 1.0), mass=1.0, tip=(0.0, -0.5)),))
    lone = Motion.from_angles(one, np.arange(5) / FPS, [Stage.IN_AIR] * 5, np.zeros((5, 0)),
                              np.zeros((5, 2)), np.zeros(5))
    with pytest.raises(jl.JumpLabError, match=r"locked inertia .* 0 kg m\^2 \(limit > 0\)"):
        check_physics(lone)
    two = Rig((Joint("a", None, (0.0, 1.0), mass=1.0),
               Joint("b", "a", (0.0, -1.0), mass=1.0, dofs=((0, 0, 1),), tip=(0.0, -0.5))))
    grounded = Motion.from_angles(two, np.arange(5) / FPS, [Stage.WINDUP] * 5, np.zeros((5, 1)),
                                  np.zeros((5, 2)), np.zeros(5))
    with pytest.raises(jl.JumpLabError, match="no ground contacts"):
        check_physics(grounded)


def test_g_parameter_and_public_names():
    rig = jl.humanoid_2d()
    moon = check_physics(standing(rig, 10), g=1.62)
    assert moon.g == 1.62 and moon.weight == pytest.approx(rig.mass * 1.62)
    assert_allclose(moon.vertical_force_bw, 1.0)
    assert jl.check_physics is check_physics and jl.PhysicsReport is PhysicsReport


def test_plot_physics_is_deterministic(tmp_path):
    import matplotlib.pyplot as plt

    from jumplab.physics.plots import plot_physics

    jump = jl.plan_jump(jl.humanoid_2d(), (1.2, 0.0), method="torque")
    report = check_physics(jump.motion)
    out = []
    for k in range(2):
        fax, cax = plot_physics(report)
        path = tmp_path / f"p{k}.png"
        fax.figure.savefig(path, metadata={"Software": None})
        out.append(path.read_bytes())
        plt.close(fax.figure)
    assert out[0] == out[1]
    fig, ax = plt.subplots()
    fax, cax = plot_physics(report, ax=ax)
    assert fax is ax and cax is not ax
    plt.close(fig)
    with pytest.raises(jl.JumpLabError, match="PhysicsReport"):
        plot_physics(jump)
