"""The physics method's control schedule and its batched engine runs.

The ``"physics"`` method of :func:`jumplab.plan_jump` does not move the character: it chooses
the set points of the engine's PD actuators (:func:`jumplab.physics.mjcf.engine_model`) over
time, and MuJoCo moves the body. The springs (the seed's muscles as tendons), the actuators,
gravity and the ground are the only forces. The set points follow the seed's stages:

- **windup** (``0 <= t < t_windup``): from standing to the crouch chosen by the windup
  sampling (pelvis height and place, trunk lean over the feet), the legs from the seed's IK
  (:meth:`~.model.RigModel.plant`); the arms swing back (:data:`ARM_BACK`).
- **thrust** (``t_windup <= t``): the pelvis set point moves along a line at the elevation
  ``alpha`` with constant acceleration, reaching the speed ``speed`` where the legs extend
  (:meth:`~.model.RigModel.extension_distance`); the legs follow by the same IK, the trunk
  keeps its lean over the feet and the arms swing forward (:data:`ARM_FORWARD`). The PD
  torques saturate at the joints' limits (:data:`jumplab.physics.mjcf.TORQUE_LIMIT_PER_KG`),
  so the set point's speed is a command, not the body's speed: the aim
  (:mod:`.engine_plan`) finds the commands that give the takeoff it needs; the trunk may turn
  to ``lean_end`` during the push, which sets the body's angular momentum at takeoff.
- **in-air** (from the takeoff the engine reports): the legs come forward to the touchdown
  pose (:func:`flight_pose`) over :data:`AIR_BLEND`. The root is free, so what the legs do
  turns the trunk (the engine keeps the whole-body angular momentum).
- **landing** (from the predicted touchdown): the legs give to an absorbing crouch over
  ``absorb`` seconds, then stand up over :data:`STAND_TIME`.

Every schedule is built for a batch of candidates at once, and :class:`EngineRunner` runs a
batch through ``mujoco.rollout`` (multithreaded, no Python per step), from the same initial
state as :func:`jumplab.physics.simulation.simulate` uses, so a candidate and the final
simulation of the chosen one are the same engine run.
"""

from __future__ import annotations

import contextlib
import dataclasses
import functools
import math
import os
from dataclasses import dataclass

import numpy as np

from .. import balance
from ..errors import JumpLabError
from ..physics import mjcf

__all__ = [
    "ARM_BACK", "ARM_FORWARD", "EXTRA_LEAN", "AIR_BLEND", "STAND_TIME", "ABSORB_TIME",
    "Schedule", "EngineRunner", "engine_runner", "flight_pose", "absorb_pose", "smoothstep",
    "flexion_dofs", "one_blas_thread", "push_time", "push_direction",
]

#: Shoulder flexion of the arms' back swing in the windup, rad (flexion 0 = arm down).
ARM_BACK = -0.6
#: Shoulder flexion the arms swing forward to during the thrust, rad.
ARM_FORWARD = 1.2
#: Trunk lean added to the balancing lean of the crouch, rad (forward positive): the trunk
#: leans into the jump, so the push starts with the CoM over the front of the feet.
EXTRA_LEAN = 0.4
#: Time over which the legs come forward after takeoff, s.
AIR_BLEND = 0.15
#: Time of the absorbing crouch after touchdown, s (default).
ABSORB_TIME = 0.18
#: Time to stand up from the absorbing crouch, s.
STAND_TIME = 0.6
#: Clock of the set points' IK, s (linear interpolation in between).
IK_STEP = 0.005
#: Threads of the batched rollouts (the machine's cores, at most 8).
THREADS = max(1, min(8, os.cpu_count() or 1))
#: Fewest first steps (about 0.1 s) two candidates' controls must share to be simulated once
#: (:meth:`EngineRunner.run` with ``share=True``).
SHARED_STEPS = 100


def smoothstep(u) -> np.ndarray:
    """3u² - 2u³ on u clipped to [0, 1]."""
    u = np.clip(np.asarray(u, dtype=float), 0.0, 1.0)
    return u * u * (3.0 - 2.0 * u)


def flexion_dofs(rig, kind: str) -> np.ndarray:
    """Indices (k,) of the flexion dofs of the joints named ``kind`` on either side
    (``"hip"`` → ``hip_l.flex``, ``hip_r.flex``; ``"knee"``, ``"ankle"``, ``"shoulder"``).

    >>> from jumplab.rigs import humanoid_2d
    >>> rig = humanoid_2d()
    >>> [rig.dof_names[i] for i in flexion_dofs(rig, "knee")]
    ['knee_l.flex', 'knee_r.flex']
    """
    return np.array([i for i, n in enumerate(rig.dof_names)
                     if n.split(".")[0].rsplit("_", 1)[0] == kind
                     and n.endswith(".flex")], dtype=int)


def flight_pose(rig, hip: float = 0.45, knee: float = 0.6, ankle: float = 0.15,
                arms: float = 0.9) -> np.ndarray:
    """The touchdown pose the legs reach in the air, angles (n_dof,): hips flexed ``hip``,
    knees ``knee``, ankles ``ankle`` (rad; flexion 0 = straight, positive bending), arms
    forward. The feet then touch down ahead of the CoM, which lets the landing stop the
    body's forward speed."""
    q = np.zeros(rig.n_dof)
    q[flexion_dofs(rig, "hip")] = hip
    q[flexion_dofs(rig, "knee")] = knee
    q[flexion_dofs(rig, "ankle")] = ankle
    q[flexion_dofs(rig, "shoulder")] = arms
    return np.clip(q, rig.limits[:, 0], rig.limits[:, 1])


#: Extra reach of the feet ahead of the CoM at touchdown beyond the capture point, m. The
#: capture point is where an inverted pendulum's CoM comes to rest over its feet: feet placed
#: beyond it throw the body back (with 0.15 m, none of the benchmark's 8 quick targets ended
#: standing and all fell; with 0, 3 of 8 stood and 5 fell).
CAPTURE_MARGIN = 0.0
#: Horizontal speed (m/s) from which the whole margin applies (a slower jump gets its share:
#: a vertical jump lands with the feet under the CoM).
CAPTURE_SPEED = 1.0


def capture_pose(model, vx: float, g: float = 9.81) -> np.ndarray:
    """Touchdown pose for a horizontal speed ``vx`` (m/s): the legs forward so that the feet's
    centroid lands ``vx sqrt(h / g) + CAPTURE_MARGIN min(vx / CAPTURE_SPEED, 1)`` ahead of
    the CoM (h the CoM height),
    the capture point of an inverted pendulum, where the landing can stop the body.
    Angles (n_dof,) from :func:`flight_pose` (hip flexion searched, knees ``0.3 + 0.5 hip``).
    """
    rig = model.rig
    h = float(model.standing_com[1])
    v = max(float(vx), 0.0)
    want = float(balance.capture_point(0.0, v, h, g)) + CAPTURE_MARGIN * min(v / CAPTURE_SPEED,
                                                                         1.0)
    hips = np.linspace(0.1, 1.4, 27)
    poses = np.array([flight_pose(rig, hip=a, knee=0.3 + 0.5 * a) for a in hips])
    root = np.broadcast_to(model.standing_pelvis, (hips.size, model.dim))
    rot = model.rotation(np.zeros(hips.size))
    com = rig.com(poses, root, rot)
    pts = rig.contact_points(poses, root, rot)
    ahead = pts[..., 0].mean(-1) - com[:, 0]
    i = int(np.argmin(np.abs(ahead - want)))
    return poses[i]


def absorb_pose(model, depth, lean) -> np.ndarray:
    """The absorbing crouch after touchdown, angles (n_dof,), or (B, n_dof) for ``depth`` and
    ``lean`` of shape (B,): the balanced crouch (seed IK, trunk over the feet) with the pelvis
    ``depth`` m below standing, and ``lean`` rad more trunk lean (forward positive) against
    the body's forward speed.

    >>> import jumplab as jl
    >>> from jumplab.controller.model import rig_model
    >>> model = rig_model(jl.humanoid_2d())
    >>> both = absorb_pose(model, [0.12, 0.25], [0.0, -0.3])
    >>> both.shape, bool(np.array_equal(both[1], absorb_pose(model, 0.25, -0.3)))
    ((2, 14), True)
    """
    from . import windup as wu

    depth, lean = np.broadcast_arrays(np.asarray(depth, float), np.asarray(lean, float))
    p = np.repeat(model.standing_pelvis[None], max(depth.size, 1), axis=0)
    p[:, 1] = np.maximum(model.extended_height - depth.ravel(), model.crouch_low)
    q, _, _ = wu.balanced_pose(model, p)
    q, _ = model.lean_angles(q, lean.ravel())
    q = np.clip(q, model.rig.limits[:, 0], model.rig.limits[:, 1])
    return q[0] if depth.ndim == 0 else q


@dataclass(frozen=True)
class Schedule:
    """Set points of one batch of candidates.

    Attributes
    ----------
    times : ndarray, shape (n,)
        Step times from the start of the windup, s.
    angles : ndarray, shape (B, n, n_dof)
        PD set points per step (flexion angles, rad).
    t_push : ndarray, shape (B,)
        Duration of the set point's push to leg extension, s.
    """

    times: np.ndarray
    angles: np.ndarray
    t_push: np.ndarray


def push_direction(alpha, dim: int) -> np.ndarray:
    """Unit directions (B, dim) of push lines at elevations ``alpha`` (B,) above +x, in the
    sagittal plane."""
    alpha = np.atleast_1d(np.asarray(alpha, dtype=float))
    d = np.zeros((alpha.shape[0], dim))
    d[:, 0] = np.cos(alpha)
    d[:, 1] = np.sin(alpha)
    return d


def push_time(model, crouch, alpha, speed) -> np.ndarray:
    """Duration of the set point's push (B,), s: from the pelvis ``crouch`` (dim,) along the
    line at elevation ``alpha`` with constant acceleration to ``speed`` where the legs extend
    (:meth:`~.model.RigModel.extension_distance` e): t = 2 e / v. ``alpha`` and ``speed``
    are scalars or (B,).

    >>> import jumplab as jl
    >>> from jumplab.controller.model import rig_model
    >>> model = rig_model(jl.humanoid_2d())
    >>> t = push_time(model, model.standing_pelvis - [0.0, 0.15], 1.2, [2.0, 4.0])
    >>> bool(np.isclose(t[0], 2.0 * t[1]))
    True
    """
    alpha, speed = np.broadcast_arrays(np.atleast_1d(np.asarray(alpha, dtype=float)),
                                       np.atleast_1d(np.asarray(speed, dtype=float)))
    crouch = np.asarray(crouch, dtype=float)
    d = push_direction(alpha, crouch.shape[0])
    ext = model.extension_distance(np.broadcast_to(crouch, d.shape), d)
    return 2.0 * ext / np.maximum(speed, 1e-3)


def build_schedule(model, times, *, crouch, lean, t_windup: float, alpha, speed,
                   lean_end=None, t_takeoff=None, t_touchdown=None, air=None, absorb=None,
                   absorb_time=ABSORB_TIME, rows=None) -> Schedule:
    """Set points at step ``times`` (n,) for a batch of B candidates.

    Every per-candidate argument is a scalar (the same for all) or has shape (B,) (poses
    (B, n_dof)); B is their broadcast length.

    Parameters
    ----------
    model : RigModel
    crouch : ndarray, shape (dim,)
        Pelvis of the windup pose, m.
    lean : float or array_like, shape (B,)
        Trunk lean of the windup pose, rad (forward positive).
    alpha, speed : float or array_like, shape (B,)
        Elevation of the push line (rad above +x, in the sagittal plane) and the set point's
        speed at leg extension (m/s).
    lean_end : float or array_like, shape (B,), optional
        Trunk lean the push turns to by leg extension, rad (default ``lean``, held): how the
        trunk turns in the push sets the body's angular momentum at takeoff.
    t_takeoff, t_touchdown : float or array_like, shape (B,), optional
        When the legs come forward and when the landing starts, s (default: never).
    air : ndarray, shape (n_dof,) or (B, n_dof), optional
        Touchdown pose (default :func:`flight_pose`).
    absorb : ndarray, shape (n_dof,) or (B, n_dof), optional
        Absorbing crouch (default :func:`absorb_pose` at 0.15 m).
    absorb_time : float or array_like, shape (B,)
        Time over which the landing blends into the absorbing crouch, s.
    rows : slice, optional
        Only these steps of ``times`` (the schedule's ``times`` and ``angles`` are theirs):
        the same rows as the whole schedule's, bit for bit (the seed's IK still runs on the
        whole clock's coarse steps; everything after it is a function of the step's time).

    Each candidate's seed IK runs on its own coarse clock (every :data:`IK_STEP` to the end
    of its push), once per distinct push: a batch gives each candidate the set points it
    gets alone (bit for bit in 2D; in 3D the batched IK's products round differently, by
    about 1e-16 rad).

    >>> import jumplab as jl
    >>> from jumplab.controller.model import rig_model
    >>> model = rig_model(jl.humanoid_2d())
    >>> t = np.arange(0.0, 1.0, 0.001)
    >>> kw = dict(crouch=model.standing_pelvis - [0.0, 0.15], t_windup=0.4, speed=1.5)
    >>> both = build_schedule(model, t, lean=[0.1, 0.3], alpha=[1.2, 1.3], **kw)
    >>> one = build_schedule(model, t, lean=0.3, alpha=1.3, **kw)
    >>> both.angles.shape, bool(np.array_equal(both.angles[1], one.angles[0]))
    ((2, 1000, 14), True)
    """
    rig = model.rig
    t = np.asarray(times, dtype=float)
    n = t.shape[0]
    dim = model.dim
    crouch = np.asarray(crouch, dtype=float)
    per = {"lean": lean, "alpha": alpha, "speed": speed,
           "lean_end": lean if lean_end is None else lean_end,
           "t_takeoff": np.inf if t_takeoff is None else t_takeoff,
           "t_touchdown": np.inf if t_touchdown is None else t_touchdown,
           "absorb_time": absorb_time}
    per = {k: np.atleast_1d(np.asarray(v, dtype=float)) for k, v in per.items()}
    poses = {k: np.asarray(v, dtype=float) for k, v in (("air", air), ("absorb", absorb))
             if v is not None}
    sizes = [v.shape[0] for v in per.values()] + [v.shape[0] for v in poses.values()
                                                  if v.ndim == 2]
    try:
        b = int(np.broadcast_shapes(*[(s,) for s in sizes])[0])
    except ValueError as exc:
        raise JumpLabError(f"the candidates' arguments must have one length B (or 1), got "
                           f"lengths {sorted(set(sizes))}") from exc
    per = {k: np.broadcast_to(v, (b,)) for k, v in per.items()}
    lean, alpha, speed, lean_end = (per[k] for k in ("lean", "alpha", "speed", "lean_end"))
    d = push_direction(alpha, dim)
    t_push = push_time(model, crouch, alpha, speed)
    w = smoothstep(t / t_windup)                                     # (n,)
    pel = model.standing_pelvis + w[:, None] * (crouch - model.standing_pelvis)
    u = np.clip(t[None, :] - t_windup, 0.0, t_push[:, None])         # (B, n)
    s = 0.5 * (speed / np.maximum(t_push, 1e-6))[:, None] * u * u
    pel = pel[None] + s[..., None] * d[:, None, :]
    up0 = smoothstep((t[None, :] - t_windup) / np.maximum(t_push[:, None], 1e-6))
    lean_t = w[None, :] * lean[:, None] + up0 * (lean_end - lean)[:, None]
    # the seed's IK on a coarse clock (every IK_STEP to the end of each push, linear in
    # between), once per distinct push
    stride = max(1, int(round(IK_STEP / max(float(t[1] - t[0]), 1e-9)))) if n > 1 else 1
    last = np.minimum(n - 1, np.searchsorted(t, float(t_windup) + t_push) + stride)
    key = np.stack([lean, alpha, speed, lean_end, last], axis=1)
    _, first, inverse = np.unique(key, axis=0, return_index=True, return_inverse=True)
    coarse = [np.unique(np.concatenate([np.arange(0, last[i] + 1, stride), [last[i]]]))
              for i in first]
    nodes = list(zip(first, coarse, strict=True))
    qc, _, _ = model.plant(np.concatenate([pel[i, c] for i, c in nodes]),
                           np.concatenate([lean_t[i, c] for i, c in nodes]))
    ends = np.cumsum([c.size for c in coarse])[:-1]
    rows = slice(None) if rows is None else rows
    steps = np.arange(n)[rows]
    t, w, up0 = t[rows], w[rows], up0[:, rows]
    q_push = np.empty((first.size, steps.size, rig.n_dof))
    for r, (c, qr) in enumerate(zip(coarse, np.split(qc, ends), strict=True)):
        for j in range(rig.n_dof):
            q_push[r, :, j] = np.interp(steps, c, qr[:, j])
    q = q_push[np.ravel(inverse)]
    sh = flexion_dofs(rig, "shoulder")
    arm = ARM_BACK * w[None, :] + (ARM_FORWARD - ARM_BACK) * up0
    q[:, :, sh] = arm[..., None]
    if t_takeoff is not None:
        air = flight_pose(rig) if air is None else poses["air"]
        air = np.broadcast_to(air, (b, rig.n_dof))
        wa = smoothstep((t[None, :] - per["t_takeoff"][:, None]) / AIR_BLEND)[..., None]
        q = (1.0 - wa) * q + wa * air[:, None, :]
        if t_touchdown is not None:
            absorb = absorb_pose(model, 0.15, 0.2) if absorb is None else poses["absorb"]
            absorb = np.broadcast_to(absorb, (b, rig.n_dof))
            t_td = per["t_touchdown"][:, None]
            ta = per["absorb_time"][:, None]
            wl = smoothstep((t[None, :] - t_td) / ta)[..., None]
            q = (1.0 - wl) * q + wl * absorb[:, None, :]
            ws = smoothstep((t[None, :] - t_td - ta) / STAND_TIME)[..., None]
            q = (1.0 - ws) * q
    q = np.clip(q, rig.limits[:, 0], rig.limits[:, 1])
    return Schedule(t, q, t_push)


# ------------------------------------------------------------------ engine runs
@dataclass(frozen=True)
class Run:
    """What a batch of engine runs recorded (per candidate, per step).

    Attributes
    ----------
    state : ndarray, shape (B, n, nstate)
        Full physics state x_1 .. x_n after each step.
    touching : ndarray of bool, shape (B, n)
        A foot touches the floor at x_0 .. x_(n-1).
    com, com_velocity : ndarray, shape (B, n, dim)
        CoM and its velocity (jumplab frame) at x_0 .. x_(n-1).
    grf_y : ndarray, shape (B, n)
        Vertical ground force on the feet, N.
    """

    state: np.ndarray
    touching: np.ndarray
    com: np.ndarray
    com_velocity: np.ndarray
    grf_y: np.ndarray

    def take(self, rows, start: int = 0) -> Run:
        """The candidates ``rows`` (a list of indices) from step ``start`` on."""
        return Run(*(getattr(self, f.name)[rows, start:] for f in dataclasses.fields(self)))

    def joined(self, other: Run, axis: int) -> Run:
        """This run and ``other``: more candidates (``axis=0``), or the same candidates run
        on from where this one ends (``axis=1``)."""
        return Run(*(np.concatenate([getattr(self, f.name), getattr(other, f.name)], axis)
                     for f in dataclasses.fields(self)))


@contextlib.contextmanager
def one_blas_thread():
    """Numpy's and scipy's BLAS on one thread while the block (or decorated function) runs.

    The rollouts' threads need every core. OpenBLAS's workers keep spinning for a while after
    a multithreaded call, and the aim's small fits run between its rollouts, so one core was
    taken by an idle BLAS worker: on a two-core machine a batch of two takeoff runs in a 2D
    plan went at 12.4 µs a step, against 6.4 µs for the same batch run alone, and ten 2D
    plans took 16.3 s with one BLAS thread against 19.7 s without. The fits are 3x3 and
    12x4: one BLAS thread loses nothing there."""
    import scipy.linalg  # noqa: F401  (scipy's own BLAS, loaded now so that it is limited too)
    from threadpoolctl import threadpool_limits

    with threadpool_limits(limits=1, user_api="blas"):
        yield


class EngineRunner:
    """Batched engine runs of one rig (the model :func:`jumplab.simulate` builds for
    the same gravity and frame rate: the engine step divides the frame interval)."""

    def __init__(self, rig, g: float, fps: float):
        mujoco = mjcf.import_mujoco()
        self.rig = rig
        self.per_frame = max(int(math.ceil(1.0 / (fps * mjcf.DEFAULT_TIMESTEP) - 1e-9)), 1)
        self.fps = float(fps)
        # the aim reads the CoM and the feet's contacts only: a model without the energy
        # ledger's sensors steps the same states, faster
        self.em = mjcf.engine_model(rig, g=float(g), timestep=1.0 / (fps * self.per_frame),
                                    sensors="aim")
        self.model = self.em.model
        self.dt = float(self.em.options.timestep)
        self.datas = [mujoco.MjData(self.model) for _ in range(THREADS)]
        self._mujoco = mujoco
        s = self.em.sensor
        self._found = np.array([s[c].start for c in self.em.contact_sensors], int)
        self._fy = np.array([s[c].start + 1 for c in self.em.contact_sensors], int)
        up = mjcf.Y_UP_TO_Z_UP[:, 1]                 # jumplab +y in world components
        self._up = int(np.argmax(np.abs(up)))
        self._up_sign = float(up[self._up])
        self._com = np.arange(s["com"].start, s["com"].stop)
        self._vel = np.arange(s["com_velocity"].start, s["com_velocity"].stop)
        self.nstate = mujoco.mj_stateSize(self.model, mujoco.mjtState.mjSTATE_FULLPHYSICS)
        #: Engine steps this runner has rolled out (candidates x steps), from its making on:
        #: only :meth:`run` adds to it; a plan reads how much its parts cost by difference.
        self.steps_run = 0

    def initial_state(self, pose) -> np.ndarray:
        """The state at rest in ``pose`` at t = 0 (as :func:`jumplab.simulate` starts)."""
        mujoco = self._mujoco
        data = self.datas[0]
        mujoco.mj_resetData(self.model, data)
        data.qpos[:] = self.em.qpos(*pose)
        data.time = 0.0
        out = np.empty(self.nstate)
        mujoco.mj_getState(self.model, data, out, mujoco.mjtState.mjSTATE_FULLPHYSICS)
        return out

    def controls(self, angles: np.ndarray, times: np.ndarray, t_end: float, start: int = 0,
                 stop: int | None = None) -> np.ndarray:
        """Actuator controls (B, n, nu) tracking set points (B, n, n_dof) at step ``times``
        with their forward-difference rates, 0 from ``t_end`` on, exactly as
        :func:`jumplab.physics.simulation.simulate` builds them from a reference; of steps
        ``start`` to ``stop`` only when given (the same rows, computed from those steps and
        the next)."""
        n = angles.shape[1]
        stop = n if stop is None else min(int(stop), n)
        if start > 0 or stop < n:
            upto = min(stop + 1, n)
            return self.controls(angles[:, start:upto], times[start:upto], t_end)[
                :, :stop - start]
        rate = np.zeros_like(angles)
        rate[:, :-1] = np.diff(angles, axis=1) / np.diff(times)[None, :, None]
        rate[:, -1] = rate[:, -2] if angles.shape[1] > 1 else 0.0
        rate[:, times >= t_end] = 0.0
        out = np.zeros(angles.shape[:2] + (self.model.nu,))
        out[..., self.em.actuator] = self.em.control(angles, rate)
        return out

    def run(self, state0: np.ndarray, control: np.ndarray, *, share: bool = False) -> Run:
        """Roll a batch out: ``state0`` (B, nstate) or (nstate,), ``control`` (B, n, nu).

        ``share``: candidates that start from one state with the same controls for their
        first :data:`SHARED_STEPS` steps or more (a windup that differs only in its push) are
        simulated once over the part they share (:func:`shared_prefix`); the others continue
        from that run's state. The solver's warm start is not carried over the split, so the
        continued runs differ from whole ones by round-off (about 1e-9 in the state): use it
        where a run is a prediction, not the jump's record."""
        b = control.shape[0]
        s0 = np.broadcast_to(state0, (b, self.nstate)).copy()
        lead, split = shared_prefix(s0, control, SHARED_STEPS) if share else (None, 0)
        if lead is None:
            state, sens = self._rollout(s0, control)
        else:
            heads = np.unique(lead)
            st_h, se_h = self._rollout(s0[heads], control[heads])
            where = np.searchsorted(heads, lead)
            tails = np.setdiff1d(np.arange(b), heads)
            st_t, se_t = self._rollout(st_h[where[tails], split - 1], control[tails, split:])
            state = np.empty((b,) + st_h.shape[1:])
            sens = np.empty((b,) + se_h.shape[1:])
            state[heads], sens[heads] = st_h, se_h
            state[tails, :split] = st_h[where[tails], :split]
            sens[tails, :split] = se_h[where[tails], :split]
            state[tails, split:], sens[tails, split:] = st_t, se_t
        return self._record(state, sens)

    def run_until(self, state0: np.ndarray, control: np.ndarray, first: int, chunk: int,
                  done, *, share: bool = False) -> list[Run]:
        """Runs that stop once they have what they are for: the batch is rolled out for its
        ``first`` steps (:meth:`run`, ``share`` as there), then the candidates for which
        ``done(run)`` (a one-candidate :class:`Run` from the start) is false run on from
        their last state, ``chunk`` steps at a time, to the end of ``control`` at most.
        Returns one one-candidate :class:`Run` per candidate, each of its own length.

        A continued run starts without the solver's warm start: in the air (no contact) it
        is the whole run bit for bit, in contact the same to round-off."""
        n = control.shape[1]
        m = min(n, max(int(first), 1))
        run = self.run(state0, control[:, :m], share=share)
        runs = [run.take([i]) for i in range(control.shape[0])]
        while m < n and (todo := [i for i, r in enumerate(runs) if not done(r)]):
            more = self.run(np.array([runs[i].state[0, -1] for i in todo]),
                            control[todo, m:m + chunk])
            for j, i in enumerate(todo):
                runs[i] = runs[i].joined(more.take([j]), axis=1)
            m += chunk
        return runs

    def _rollout(self, s0: np.ndarray, control: np.ndarray):
        from mujoco import rollout

        self.steps_run += int(control.shape[0]) * int(control.shape[1])
        # one thread pool for every batch of the process (a new pool per call costs about a
        # millisecond; the aim makes some 40 calls per jump)
        state, sens = rollout.rollout(self.model, self.datas, np.ascontiguousarray(s0),
                                      np.ascontiguousarray(control), persistent_pool=True)
        return state, sens

    def _record(self, state: np.ndarray, sens: np.ndarray) -> Run:
        if not (np.isfinite(state).all() and np.isfinite(sens).all()):
            raise JumpLabError("the engine diverged while aiming the jump (a non-finite "
                               "state); try another target or a smaller fps")
        em = self.em
        touching = (sens[..., self._found] > 0).any(-1)
        com = em.from_world(sens[..., self._com])
        vel = em.from_world(sens[..., self._vel])
        # the feet's vertical forces alone: jumplab's +y is one world axis (from_world)
        fy = self._up_sign * sens[..., self._fy + self._up].sum(-1)
        return Run(state, touching, com, vel, fy)


def shared_prefix(state0: np.ndarray, control: np.ndarray, min_steps: int):
    """Which candidates of a batch can share the first part of one run.

    ``state0`` (B, nstate), ``control`` (B, n, nu). Returns (lead (B,), split): candidate i
    continues from candidate ``lead[i]``'s run after step ``split`` (``lead[i] == i`` for the
    runs that are simulated whole), or (None, 0) when no two candidates start from the same
    state with the same controls for ``min_steps`` steps or more.

    >>> c = np.zeros((3, 10, 1)); c[1, 6:] = 1.0; c[2, 2:] = 1.0
    >>> shared_prefix(np.zeros((3, 4)), c, 5)
    (array([0, 0, 2]), 6)
    """
    b, n = control.shape[:2]
    lead = np.arange(b)
    split = n
    for i in range(1, b):
        for j in np.unique(lead[:i]):
            if not np.array_equal(state0[i], state0[j]):
                continue
            diff = np.flatnonzero(np.any(control[i] != control[j], axis=-1))
            p = int(diff[0]) if diff.size else n
            if p >= min_steps and p < n:
                lead[i] = j
                split = min(split, p)
                break
    if (lead == np.arange(b)).all():
        return None, 0
    return lead, int(split)


@functools.lru_cache(maxsize=16)
def engine_runner(rig, g: float, fps: float) -> EngineRunner:
    """The cached :class:`EngineRunner` of a rig, gravity and frame rate."""
    return EngineRunner(rig, float(g), float(fps))
