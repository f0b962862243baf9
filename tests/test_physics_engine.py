"""The physics engine: a rig as a MuJoCo model, and planned jumps simulated in it."""

from __future__ import annotations

import builtins
import dataclasses
import sys

import numpy as np
import pytest

import jumplab as jl
from jumplab import muscles as mu
from jumplab.errors import JumpLabError, RigError
from jumplab.physics import mjcf
from jumplab.physics.simulation import CONTROLS, drop, simulate
from jumplab.stages import Stage

mujoco = pytest.importorskip("mujoco")

RIG2 = jl.humanoid_2d()
RIG3 = jl.humanoid_3d()
JUMP2 = jl.plan_jump(RIG2, (1.0, 0.0), method="energy", n_samples=32)
JUMP3 = jl.plan_jump(RIG3, (1.0, 0.0, 0.0), method="energy", n_samples=32)
RIGS = pytest.mark.parametrize("rig", [RIG2, RIG3], ids=["2d", "3d"])


def random_poses(rig, n, seed=0):
    rng = np.random.default_rng(seed)
    lo, hi = rig.limits.T
    q = rng.uniform(lo, hi, size=(n, rig.n_dof))
    rp = rng.normal(size=(n, rig.dim)) + np.eye(rig.dim)[1]
    rr = rng.normal(size=n) if rig.dim == 2 else rng.normal(size=(n, 3))
    return q, rp, rr


def forward(em, q, rp, rr, qvel=None):
    d = mujoco.MjData(em.model)
    d.qpos[:] = em.qpos(q, rp, rr)
    if qvel is not None:
        d.qvel[:] = qvel
    mujoco.mj_forward(em.model, d)
    return d


# ----------------------------------------------------------------- the model matches the rig
@RIGS
def test_masses_coms_and_inertias_match_the_rig(rig):
    em = mjcf.engine_model(rig)
    m = em.model
    assert m.body_mass.sum() == pytest.approx(rig.mass, abs=1e-9)
    d = forward(em, *rig.rest_pose())
    for i, j in enumerate(rig.joints):
        # the chain of bodies of joint i: its final body and any intermediate (speck) bodies
        sub = [b for b in range(1, m.nbody)
               if mujoco.mj_id2name(m, mujoco.mjtObj.mjOBJ_BODY, b) in
               {j.name} | {f"{j.name}#{lab}" for lab in j.dof_labels}]
        mass = m.body_mass[sub].sum()
        assert mass == pytest.approx(j.mass, abs=1e-12)
        # CoM and inertia about the CoM, world frame (rest pose: body frames = joint frames)
        c = sum(m.body_mass[b] * d.xipos[b] for b in sub) / mass
        com_rig = em.to_world(rig.segment_coms()[i])
        np.testing.assert_allclose(c, com_rig, atol=1e-9)
        inertia = np.zeros((3, 3))
        for b in sub:
            r = d.ximat[b].reshape(3, 3)
            ib = r @ np.diag(m.body_inertia[b]) @ r.T
            off = d.xipos[b] - c
            inertia += ib + m.body_mass[b] * (off @ off * np.eye(3) - np.outer(off, off))
        want = np.asarray(j.inertia) * (np.eye(3) if rig.dim == 2 else 1.0)
        want_world = mjcf.Y_UP_TO_Z_UP @ want @ mjcf.Y_UP_TO_Z_UP.T
        if rig.dim == 2:  # a planar model: only the moment about the hinge axis (z) counts
            np.testing.assert_allclose(inertia[1, 1], want_world[1, 1], rtol=1e-9, atol=1e-12)
        else:
            np.testing.assert_allclose(inertia, want_world, rtol=1e-9, atol=1e-12)


@RIGS
def test_fk_axes_and_limits_match_the_rig(rig):
    em = mjcf.engine_model(rig)
    m = em.model
    np.testing.assert_allclose(m.jnt_range[m.dof_jntid[em.dof_qvel]], rig.limits)
    np.testing.assert_allclose(m.jnt_axis[m.dof_jntid[em.dof_qvel]], rig.axes)
    for q, rp, rr in zip(*random_poses(rig, 20), strict=True):
        d = forward(em, q, rp, rr)
        kin = rig.fk(q, rp, rr)
        np.testing.assert_allclose(em.from_world(d.xpos[em.body]), kin.positions, atol=1e-9)
        rot = mjcf.Y_UP_TO_Z_UP.T @ d.xmat[em.body].reshape(-1, 3, 3)
        np.testing.assert_allclose(rot[:, :rig.dim, :rig.dim], kin.rotations, atol=1e-9)
        np.testing.assert_allclose(em.from_world(d.subtree_com[em.body[0]]),
                                   rig.com(q, rp, rr), atol=1e-9)
        # contact spheres: lowest point at the rig's contact point (rest orientation)
        back = em.pose(d.qpos)
        np.testing.assert_allclose(back[0], q, atol=1e-12)
        np.testing.assert_allclose(back[1], rp, atol=1e-12)
        np.testing.assert_allclose(back[2], rr, atol=1e-9)


@RIGS
def test_contact_spheres_touch_at_the_rig_contacts(rig):
    em = mjcf.engine_model(rig)
    d = forward(em, *rig.rest_pose())
    r = em.options.contact_radius
    lowest = em.from_world(d.geom_xpos[em.contact_geom] - [0.0, 0.0, r])
    np.testing.assert_allclose(lowest, rig.contact_points(), atol=1e-12)
    assert np.all(em.model.geom_friction[em.contact_geom, 0] == mjcf.DEFAULT_FRICTION)


@RIGS
def test_every_geom_that_meets_the_floor_slides_with_one_friction(rig):
    # the engine takes the larger coefficient of two touching geoms, and its default is 1: a
    # limb capsule left at the default would let a fallen body's contacts leave the cone
    # that check_physics holds the motion to
    em = mjcf.engine_model(rig, friction=0.6)
    m = em.model
    floor = em.floor_geom
    touching = ((m.geom_contype & m.geom_conaffinity[floor])
                | (m.geom_conaffinity & m.geom_contype[floor])) != 0
    assert np.count_nonzero(touching) > len(em.contact_geom) + 1    # limbs as well as feet
    assert np.all(m.geom_friction[touching, 0] == 0.6)


@RIGS
def test_tendon_length_and_force_equal_the_muscles(rig):
    em = mjcf.engine_model(rig)
    m = em.model
    q, rp, rr = random_poses(rig, 30, seed=1)
    for qi, rpi, rri in zip(q, rp, rr, strict=True):
        d = forward(em, qi, rpi, rri)
        length = d.ten_length[em.tendon]
        np.testing.assert_allclose(length, mu.lengths(rig, qi), atol=1e-9)
        force = m.tendon_stiffness[em.tendon] * (m.tendon_lengthspring[em.tendon, 0] - length)
        np.testing.assert_allclose(force, mu.forces(rig, qi), rtol=1e-9, atol=1e-9)
        # the tendons' generalised force is the true muscle torque -dE/dq
        np.testing.assert_allclose(d.qfrc_spring[em.dof_qvel], mu.joint_torques(rig, qi),
                                   rtol=1e-9, atol=1e-8)
        assert np.abs(d.qfrc_spring[em.root_qvel]).max() < 1e-8   # internal: no net force


def test_qvel_and_pd_control_mapping():
    em = mjcf.engine_model(RIG3)
    q, rp, rr = (a[0] for a in random_poses(RIG3, 1, seed=3))
    rng = np.random.default_rng(4)
    qd, v, w = rng.normal(size=RIG3.n_dof), rng.normal(size=3), rng.normal(size=3)
    d = forward(em, q, rp, rr, em.qvel(qd, v, w, root_rotation=rr))
    # pelvis linear and angular velocity in the world
    vel = np.zeros(6)
    mujoco.mj_objectVelocity(em.model, d, mujoco.mjtObj.mjOBJ_XBODY, int(em.body[0]), vel, 0)
    np.testing.assert_allclose(em.from_world(vel[3:]), v, atol=1e-12)
    np.testing.assert_allclose(em.from_world(vel[:3]), w, atol=1e-12)
    # the PD actuator: force = kp e + kv de/dt with ctrl from EngineModel.control
    qref, qdref = q + 0.01, qd + 0.1
    d.ctrl[em.actuator] = em.control(qref, qdref)
    mujoco.mj_forward(em.model, d)
    want = em.kp * (qref - q) + em.kv * (qdref - qd)
    want = np.clip(want, -em.torque_limit, em.torque_limit)
    np.testing.assert_allclose(d.actuator_force[em.actuator], want, rtol=1e-9, atol=1e-9)
    np.testing.assert_allclose(em.kd_discrete, em.kv / em.options.timestep)
    assert np.all(em.torque_limit > 0)


@pytest.mark.parametrize("dim", [2, 3])
def test_rates_invert_qvel(dim):
    rig = jl.humanoid_2d() if dim == 2 else RIG3
    em = mjcf.engine_model(rig)
    q, rp, rr = (a[0] for a in random_poses(rig, 1, seed=5))
    rng = np.random.default_rng(6)
    qd, v = rng.normal(size=rig.n_dof), rng.normal(size=dim)
    w = rng.normal() if dim == 2 else rng.normal(size=3)
    qv = em.qvel(qd, v, w, root_rotation=None if dim == 2 else rr)
    qd2, v2, w2 = em.rates(em.qpos(q, rp, rr), qv)
    np.testing.assert_allclose(qd2, qd, atol=1e-12)
    np.testing.assert_allclose(v2, v, atol=1e-12)
    np.testing.assert_allclose(w2, w, atol=1e-12)


def test_engine_model_is_cached_per_rig():
    assert mjcf.engine_model(RIG2) is mjcf.engine_model(RIG2)
    assert mjcf.engine_model(RIG2, friction=0.5) is not mjcf.engine_model(RIG2)
    assert mjcf.engine_model(RIG2, friction=0.5).model.geom_friction[0, 0] == 0.5


@RIGS
def test_the_aims_light_sensor_set_steps_the_same_states(rig):
    # sensors do not act on the dynamics: a jump's push, stepped in the full model and in the
    # aim's ("aim": CoM, its velocity and the feet's contacts only), gives the same states
    from mujoco import rollout

    full, aim = mjcf.engine_model(rig), mjcf.engine_model(rig, sensors="aim")
    assert aim.model.nsensordata < full.model.nsensordata / 3
    assert set(aim.sensor) == {"com", "com_velocity", *full.contact_sensors}
    n = 600
    t = np.arange(n) * full.options.timestep
    lo, hi = rig.limits.T
    ref = rig.rest_pose()[0] + 0.5 * np.sin(4.0 * t)[:, None] * (hi - lo) / 4
    ctrl = np.zeros((1, n, full.model.nu))
    ctrl[0][:, full.actuator] = full.control(np.clip(ref, lo, hi), np.zeros_like(ref))
    states, sens = [], []
    for em in (full, aim):
        d = mujoco.MjData(em.model)
        d.qpos[:] = em.qpos(*rig.rest_pose())
        s0 = np.empty(mujoco.mj_stateSize(em.model, mujoco.mjtState.mjSTATE_FULLPHYSICS))
        mujoco.mj_getState(em.model, d, s0, mujoco.mjtState.mjSTATE_FULLPHYSICS)
        st, se = rollout.rollout(em.model, d, s0[None], ctrl)
        states.append(st[0])
        sens.append(se[0][:, np.r_[em.sensor["com"], em.sensor["com_velocity"]]])
    np.testing.assert_allclose(states[1], states[0], rtol=0, atol=1e-12)
    np.testing.assert_allclose(sens[1], sens[0], rtol=0, atol=1e-12)
    with pytest.raises(JumpLabError, match="sensors must be one of"):
        mjcf.build_model(rig, sensors="some")


# ----------------------------------------------------------------- bad input
def test_zero_inertia_is_a_rig_error_naming_the_field():
    joints = tuple(dataclasses.replace(j, inertia=0.0) if j.name == "knee_l" else j
                   for j in RIG2.joints)
    rig = dataclasses.replace(RIG2, joints=joints)
    with pytest.raises(RigError, match=r"joints\['knee_l'\]\.inertia") as info:
        mjcf.build_model(rig)
    assert info.value.field == "joints['knee_l'].inertia"


def test_root_hinges_and_missing_contacts_are_rig_errors():
    joints = list(RIG2.joints)
    joints[0] = dataclasses.replace(joints[0], dofs=((0.0, 0.0, 1.0),), limits=((-1.0, 1.0),),
                                    dof_labels=("flex",))
    with pytest.raises(RigError, match=r"joints\['pelvis'\]\.dofs"):
        mjcf.build_model(dataclasses.replace(RIG2, joints=tuple(joints)))
    with pytest.raises(RigError, match="contacts"):
        mjcf.build_model(dataclasses.replace(RIG2, contacts=()))


def test_bad_engine_options():
    with pytest.raises(JumpLabError, match="friction"):
        mjcf.build_model(RIG2, friction=-1.0)
    with pytest.raises(JumpLabError, match="timestep"):
        mjcf.build_model(RIG2, timestep=0.5)


def test_without_mujoco_building_raises_how_to_install(monkeypatch):
    real_import = builtins.__import__

    def no_mujoco(name, *args, **kwargs):
        if name == "mujoco" or name.startswith("mujoco."):
            raise ImportError("No module named 'mujoco'")
        return real_import(name, *args, **kwargs)

    for mod in [m for m in sys.modules if m == "mujoco" or m.startswith("mujoco.")]:
        monkeypatch.delitem(sys.modules, mod)
    monkeypatch.setattr(builtins, "__import__", no_mujoco)
    with pytest.raises(JumpLabError, match="pip install mujoco"):
        mjcf.build_model(RIG2)
    with pytest.raises(JumpLabError, match="pip install mujoco"):
        simulate(JUMP2)
    with pytest.raises(JumpLabError, match="pip install mujoco"):
        jl.physics.simulate(JUMP2)
    # the MJCF text needs no engine, and the rest of jumplab still works
    assert "<mujoco" in mjcf.rig_to_mjcf(RIG2)
    jump = jl.plan_jump(RIG2, (0.8, 0.0), method="energy", n_samples=16)
    assert np.all(np.isfinite(jump.landing))


# ----------------------------------------------------------------- simulation
def _check_simulation(sim, jump):
    m, plan = sim.motion, jump.motion
    i0 = int(plan.stage_frames(Stage.THRUST)[0])
    assert m.n_frames == plan.n_frames - i0
    np.testing.assert_allclose(m.times, plan.times[i0:], atol=1e-9)
    assert m.rig is plan.rig and m.fps == plan.fps
    for arr in (m.angles, m.root_position, m.positions, m.com, m.com_velocity, sim.grf):
        assert np.all(np.isfinite(arr))
    assert sim.grf.shape == sim.cop.shape == (m.n_frames, m.dim)
    # stages from contact, in the state machine's order
    order = [Stage.THRUST, Stage.IN_AIR, Stage.LANDING]
    idx = [order.index(s) for s in m.stages]
    assert idx == sorted(idx) and m.stages[0] is Stage.THRUST
    assert sim.takeoff_time is not None and sim.takeoff_time > m.times[0]
    assert sim.takeoff_velocity.shape == (m.dim,) and sim.takeoff_velocity[1] > 1.0
    air = m.stage_frames(Stage.IN_AIR)
    assert air.size and not m.on_ground[air].any()
    inner = air[1:-1]          # the frames next to takeoff and touchdown average in ground steps
    assert np.all(sim.grf[inner] == 0.0) and np.all(np.isnan(sim.cop[inner]))
    loaded = ~np.isnan(sim.cop[:, 0])
    assert loaded[0] and np.all(sim.cop[loaded, 1] == 0.0)
    assert sim.peak_grf_bw > 1.0
    assert sim.energy.relative_residual < 0.1       # integration error (test_energy_ledger_...)
    assert isinstance(sim.summary(), str) and "energy residual" in sim.summary()


@pytest.mark.parametrize("control", CONTROLS)
def test_simulate_2d(control):
    _check_simulation(simulate(JUMP2, control=control), JUMP2)


def test_simulate_3d():
    sim = simulate(JUMP3, control="track")
    _check_simulation(sim, JUMP3)
    assert abs(sim.takeoff_velocity[2]) < 0.05      # a jump straight ahead stays in its plane


@RIGS
def test_a_dropped_rig_settles_on_its_feet(rig):
    sim = drop(rig, height=0.05, duration=1.2)
    m = sim.motion
    assert not sim.fell and sim.balanced
    assert np.abs(m.com_velocity[-1]).max() < 0.05
    np.testing.assert_allclose(sim.grf[-1][1], rig.mass * 9.81, rtol=0.03)
    assert m.stages[0] is Stage.THRUST and m.on_ground[-1]
    assert sim.landing_error < 0.01
    assert jl.check_physics(m).ok


@RIGS
def test_floor_depth_is_how_far_the_lowest_point_lies_below_the_floor(rig):
    sim = drop(rig, height=0.0, duration=0.5)
    depth = sim.floor_depth
    assert depth.shape == (sim.motion.n_frames,) and depth.min() >= 0.0
    assert depth.max() < 0.005             # standing: the contact spheres' soft contact alone
    m = sim.motion
    down = np.array(m.positions, float)
    down[-1, :, 1] -= 0.03 + down[-1, :, 1].min()        # the last frame's lowest joint 3 cm down
    sunk = dataclasses.replace(sim, motion=m.replace(positions=down)).floor_depth
    assert sunk[-1] == pytest.approx(0.03, abs=1e-12)
    np.testing.assert_array_equal(sunk[:-1], depth[:-1])


def test_energy_ledger_closes_to_integration_error():
    sim = drop(RIG2, height=0.05, duration=0.8)
    e = sim.energy
    total = (e.spring_work + e.gravity_work + e.actuator_work + e.contact_work + e.limit_work
             + e.damping_work)
    assert e.kinetic_change - total == pytest.approx(e.residual, abs=1e-9)
    assert e.relative_residual < 1e-3
    assert e.gravity_work > 0 and e.contact_work < 0     # it falls; the floor stops it
    # a jump: the residual is the engine's integration error, shrinking with the step
    coarse = simulate(JUMP2, control="track", timestep=1e-3).energy
    fine = simulate(JUMP2, control="track", timestep=2.5e-4).energy
    assert coarse.relative_residual < 0.1
    assert fine.relative_residual < 0.02
    assert abs(fine.residual) < abs(coarse.residual) + 0.005 * coarse.scale
    with_damping = drop(RIG2, height=0.05, duration=0.5, damping=2.0).energy
    assert with_damping.damping_work < 0 and with_damping.relative_residual < 1e-2


def test_simulated_flight_passes_the_physics_check():
    sim = simulate(JUMP2, control="track")
    m = sim.motion
    n = int(np.searchsorted(m.times, sim.touchdown_time))
    head = jl.Motion.from_angles(m.rig, m.times[:n], m.stages[:n], m.angles[:n],
                                 m.root_position[:n], m.root_rotation[:n], fps=m.fps,
                                 com_velocity=m.com_velocity[:n], on_ground=m.on_ground[:n])
    rep = jl.check_physics(head)
    assert rep.checks["com_acceleration_ballistic_in_flight"]
    assert rep.checks["angular_momentum_constant_in_flight"]
    assert rep.checks["vertical_force_nonnegative"]


def test_the_engines_force_is_the_frames_force_to_the_checks_resolution():
    # the engine's contact force, averaged over each frame's stencil with the weights of the
    # second difference, against the frames' M (c'' - g): what DEFAULT_FORCE_TOL stands for
    from jumplab.physics.check import DEFAULT_FORCE_TOL

    sim = simulate(JUMP2, control="track")
    m = sim.motion
    rep = jl.check_physics(m)
    per = int(round(1.0 / (m.fps * sim.timestep)))
    assert sim.step_grf.shape[0] == (m.n_frames - 1) * per + 1
    hat = np.r_[np.arange(1, per + 1), np.arange(per - 1, 0, -1)] / per ** 2
    inner = np.arange(1, m.n_frames - 1)
    stencils = sim.step_grf[(inner - 1)[:, None] * per + 1 + np.arange(2 * per - 1)]
    engine = np.einsum("s,ksd->kd", hat, stencils)
    gap = np.linalg.norm(engine - rep.force[inner], axis=-1) / rep.weight
    light = rep.loaded[inner] & (rep.force[inner, 1] < 0.5 * rep.weight)
    assert light.any()
    assert np.median(gap) < 1e-3
    assert gap[light].max() < DEFAULT_FORCE_TOL, gap[light].max()
    assert gap.max() < 5 * DEFAULT_FORCE_TOL, gap.max()


def _lowest_outside_the_feet(motion) -> float:
    feet = motion.rig.feet
    return float(min(motion.positions[:, ~feet, 1].min(), motion.tips[:, ~feet, 1].min()))


def test_a_fallen_body_lies_on_the_floor_and_still_passes_the_check():
    # the torque method's 1.2 m jump: the engine's body takes off steeply and comes down on
    # its back; its limbs' capsules meet the floor (body_contact, the default)
    jump = jl.plan_jump(RIG2, (1.2, 0.0), method="torque", n_samples=64)
    sim = simulate(jump)
    assert sim.fell
    assert _lowest_outside_the_feet(sim.motion) > -0.02     # on the floor, not through it
    # every check holds, the friction cone too: the limbs slide with the feet's coefficient
    # (when they kept the engine's default of 1, one frame read 1.00 against the 0.84 limit)
    rep = jl.check_physics(sim.motion)
    assert rep.ok, rep.summary()
    assert np.nanmax(rep.friction_ratio[rep.loaded]) <= mjcf.DEFAULT_FRICTION + 1e-3
    # the reported ground force counts the limbs' contacts: it is M (c'' - g) of the frames,
    # on the frames inside the run (the check gives the first and last frame their
    # neighbour's second difference; the engine's force there is the frame's own)
    inner = rep.loaded.copy()
    inner[[0, -1]] = False
    assert inner.sum() >= 3
    gap = np.abs(sim.grf - rep.force)[inner] / rep.weight
    assert np.median(gap) < 0.01 and np.percentile(gap, 90) < 0.1, gap
    # without limb contacts the fallen body sinks through the floor, and the check sees
    # its CoP where nothing supports it
    sunk = simulate(jump, body_contact=False)
    assert _lowest_outside_the_feet(sunk.motion) < -0.5
    assert not jl.check_physics(sunk.motion).checks["cop_inside_support"]


def test_bad_control_and_input():
    with pytest.raises(JumpLabError, match=r"control must be one of \('track', 'springs'\)"):
        simulate(JUMP2, control="pd")
    with pytest.raises(JumpLabError, match="control must be one of"):
        simulate(JUMP2, control=None)
    with pytest.raises(JumpLabError, match="needs a jumplab Jump"):
        simulate("jump")
    with pytest.raises(JumpLabError, match="fps"):
        simulate(JUMP2, fps=0.0)
    with pytest.raises(JumpLabError, match="timestep"):
        simulate(JUMP2, timestep=-1.0)
    with pytest.raises(JumpLabError, match="duration"):
        simulate(JUMP2, duration=float("nan"))


def test_a_diverged_engine_raises_naming_time_and_body(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)  # MuJoCo logs its warning to MUJOCO_LOG.TXT in the cwd
    # springs a hundred thousand times too stiff explode within a step or two
    rig = JUMP2.motion.rig.with_stiffness(1e5)
    bad = dataclasses.replace(JUMP2, motion=JUMP2.motion.replace(rig=rig))
    with pytest.raises(JumpLabError, match=r"diverged at t = \d+\.\d+ s in body '\w+'"):
        simulate(bad)


def test_engine_modules_import_without_mujoco():
    code = ("import sys; sys.modules['mujoco'] = None\n"
            "import jumplab as jl\n"
            "import jumplab.physics.mjcf as m, jumplab.physics.simulation as s\n"
            "assert '<mujoco' in m.rig_to_mjcf(jl.humanoid_2d())\n"
            "try:\n"
            "    s.drop(jl.humanoid_2d())\n"
            "except jl.JumpLabError as e:\n"
            "    assert 'pip install mujoco' in str(e)\n"
            "else:\n"
            "    raise SystemExit('no error')\n")
    import subprocess

    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         timeout=120)
    assert out.returncode == 0, out.stdout + out.stderr


def test_step_peak_force_is_the_contacts_spike_the_frames_peak_is_not():
    jump = jl.plan_jump(RIG2, (1.0, 0.0), method="energy", n_samples=64)
    stiff, soft = (simulate(jump, contact_timeconst=c) for c in (0.005, 0.02))
    # the one-step impact spike scales with the contact's stiffness ...
    assert stiff.peak_grf_bw > 2.0 * soft.peak_grf_bw
    # ... the force over a frame much less, and it never exceeds the step peak
    assert stiff.peak_grf_frames_bw < 1.3 * soft.peak_grf_frames_bw
    for s in (stiff, soft):
        assert 1.0 < s.peak_grf_frames_bw <= s.peak_grf_bw
        assert s.peak_grf_frames_bw == pytest.approx(s.grf[:, 1].max() / (RIG2.mass * 9.81))
