"""Physics benchmark: the engine's speed, and the seed's jumps replayed under Newton's laws.

Table 1, speed: the median wall time of :func:`jumplab.simulate` of one jump (2D and
3D, the energy method's plan of a 1 m jump) beside the engine's raw stepping of the same model
for the same simulated time (``mujoco.rollout`` from the same start state, with no Python work
around it), their ratio, the same in CPU time, and the engine's cost per step. The two are
timed alternately, so a shared machine's load falls on both alike. A calibration row gives
this machine's cost of one ``mj_step`` of a lone free sphere (about 1 µs on a desktop), so the
absolute times can be read against other machines.

Table 2, plan against simulation: for the seed's torque and energy methods on the targets of
the controller benchmark's grid (``bench_controller.grid``: forward, backward, lateral,
platforms and drops within the torque method's reach; 200 per dimension, 8 with ``--quick``),
each jump planned and then simulated with both controls (``track``: PD on the planned angles;
``springs``: the springs alone). Columns: the planned and simulated takeoff speed and the
simulated takeoff direction (degrees above the horizontal), the share of jumps that left the
ground, the landing error of the plan and of the simulation (the support centroid at touchdown
against the target), the peak vertical ground force in body weights (of any engine step,
impact spikes included, and of the frames: ``Simulation.peak_grf_frames_bw``), how often the
character fell, and the energy ledger's median residual.
"""

from __future__ import annotations

import time

import numpy as np

import jumplab as jl
from benchmarks.bench_controller import grid
from benchmarks.table import format_table
from jumplab.controller.reach import max_takeoff_speed


def _paired_times(fa, fb, repeat: int) -> tuple[float, float, float, float]:
    """Median wall and CPU times of two calls, timed alternately (a shared machine's load
    then falls on both alike): (wall a, wall b, cpu a, cpu b), seconds."""
    fa(), fb()
    wall: list[list[float]] = [[], []]
    cpu: list[list[float]] = [[], []]
    for _ in range(repeat):
        for k, fn in enumerate((fa, fb)):
            t0, c0 = time.perf_counter(), time.process_time()
            fn()
            wall[k].append(time.perf_counter() - t0)
            cpu[k].append(time.process_time() - c0)
    return (float(np.median(wall[0])), float(np.median(wall[1])), float(np.median(cpu[0])),
            float(np.median(cpu[1])))


def _sphere_step_us(n: int = 20000) -> float:
    import mujoco

    model = mujoco.MjModel.from_xml_string(
        '<mujoco><worldbody><geom type="plane" size="0 0 1"/><body pos="0 0 1"><freejoint/>'
        '<geom type="sphere" size="0.1"/></body></worldbody></mujoco>')
    data = mujoco.MjData(model)
    t0 = time.perf_counter()
    for _ in range(n):
        mujoco.mj_step(model, data)
    return (time.perf_counter() - t0) / n * 1e6


def speed_rows(repeat: int) -> list[list[object]]:
    import mujoco
    from mujoco import rollout

    from jumplab.physics.simulation import interp_weights, simulate

    rows: list[list[object]] = []
    for dim, make, target in ((2, jl.humanoid_2d, (1.0, 0.0)),
                              (3, jl.humanoid_3d, (1.0, 0.0, 0.0))):
        jump = jl.plan_jump(make(), target, method="energy", n_samples=64)
        sim = simulate(jump)
        em, n = sim.engine, sim.n_steps
        data = mujoco.MjData(em.model)
        i0 = int(jump.motion.stage_frames(jl.Stage.THRUST)[0])
        m = jump.motion
        data.qpos[:] = em.qpos(m.angles[i0], m.root_position[i0], m.root_rotation[i0])
        spec = mujoco.mjtState.mjSTATE_FULLPHYSICS
        state0 = np.empty(mujoco.mj_stateSize(em.model, spec))
        mujoco.mj_getState(em.model, data, state0, spec)
        # the same control sequence simulate runs: the planned angles and rates per step
        step_t = m.times[i0] + sim.timestep * np.arange(n)
        i, w = interp_weights(m.times, step_t)
        ref = m.angles[i] * (1.0 - w)[:, None] + m.angles[i + 1] * w[:, None]
        rate = (np.diff(m.angles, axis=0) / np.diff(m.times)[:, None])[
            np.minimum(i, m.n_frames - 2)]
        rate[step_t >= m.times[-1]] = 0.0
        ctrl = np.zeros((1, n, em.model.nu))
        ctrl[0][:, em.actuator] = em.control(ref, rate)
        t_sim, t_raw, c_sim, c_raw = _paired_times(
            lambda j=jump: simulate(j),
            lambda a=(em.model, data, state0[None], ctrl): rollout.rollout(*a), repeat)
        goal = 20.0 if dim == 2 else 50.0
        rows.append([f"{dim}D", n, f"{sim.timestep * 1e3:.3f}", f"{t_sim * 1e3:.1f}",
                     f"{goal:.0f}", f"{t_raw * 1e3:.1f}", f"{t_sim / t_raw:.2f}",
                     f"{c_sim * 1e3:.1f}", f"{c_raw * 1e3:.1f}", f"{c_sim / c_raw:.2f}",
                     f"{c_raw / n * 1e6:.1f}"])
    rows.append(["sphere", 20000, "2.000", "-", "-", "-", "-", "-", "-", "-",
                 f"{_sphere_step_us():.2f}"])
    return rows


def replay_rows(n_target: int, n_samples: int) -> list[list[object]]:
    from jumplab.physics.simulation import simulate

    rows: list[list[object]] = []
    for dim, make in ((2, jl.humanoid_2d), (3, jl.humanoid_3d)):
        rig = make()
        targets = grid(dim, max_takeoff_speed(rig, "torque"), n_target)
        for method in ("torque", "energy"):
            jumps = []
            for t in targets:
                try:
                    jumps.append(jl.plan_jump(rig, t, method=method, n_samples=n_samples))
                except jl.JumpLabError:
                    continue
            for control in ("track", "springs"):
                plan_v, sim_v, angle, plan_err, sim_err, peak, fell, res, fpeak = (
                    [] for _ in range(9))
                failed = 0
                for jump in jumps:
                    try:
                        sim = simulate(jump, control=control)
                    except jl.JumpLabError:
                        failed += 1
                        continue
                    plan_v.append(float(np.linalg.norm(jump.takeoff_velocity)))
                    plan_err.append(jump.landing_error)
                    if sim.takeoff_velocity is not None:
                        v = sim.takeoff_velocity
                        sim_v.append(float(np.linalg.norm(v)))
                        horiz = float(np.hypot(v[0], v[2]) if dim == 3 else abs(v[0]))
                        angle.append(float(np.degrees(np.arctan2(v[1], horiz))))
                    if sim.touchdown_time is not None:
                        sim_err.append(sim.landing_error)
                    peak.append(sim.peak_grf_bw)
                    fpeak.append(sim.peak_grf_frames_bw)
                    fell.append(sim.fell)
                    res.append(sim.energy.relative_residual)
                k = len(peak)

                def med(a):
                    return f"{np.median(a):.2f}" if len(a) else "-"

                rows.append([
                    f"{dim}D", method, control, f"{k}/{len(targets)}", med(plan_v), med(sim_v),
                    med(angle), f"{len(sim_v) / max(k, 1):.0%}", med(plan_err), med(sim_err),
                    med(peak), f"{np.max(peak):.1f}" if peak else "-", med(fpeak),
                    f"{np.mean(fell):.0%}" if fell else "-",
                    f"{np.median(res):.1%}" if res else "-", failed,
                ])
    return rows


def run(quick: bool) -> str:
    n_target = 8 if quick else 200
    n_samples = 32 if quick else 64
    a = format_table(["dim", "steps", "dt ms", "simulate ms", "goal ms", "raw engine ms",
                      "ratio", "simulate cpu ms", "raw cpu ms", "cpu ratio", "cpu µs/step"],
                     speed_rows(3 if quick else 15))
    b = format_table(["dim", "method", "control", "simulated", "plan |v0| m/s",
                      "sim |v0| m/s", "sim angle deg", "took off", "plan landing err m",
                      "sim landing err m", "peak GRF bw (median)", "peak GRF bw (max)",
                      "frames' peak GRF bw (median)", "fell",
                      "ledger residual", "engine errors"], replay_rows(n_target, n_samples))
    return (a + "\n\nthe seed's jumps replayed in the engine (medians over the targets; "
            f"windup samples {n_samples})\n\n" + b)
