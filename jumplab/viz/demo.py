"""A made-up jump for drawing without the controller (docs, tests, quick looks).

:func:`demo_motion` crouches the rig, extends it, flies its pelvis on a ballistic arc to the
target and crouches it again on landing, keeping the feet on the ground by shifting the whole
body. It is kinematics only — no muscles or balance — so use
:func:`jumplab.plan_jump` for a real jump.

>>> import jumplab as jl
>>> m = demo_motion(jl.humanoid_2d(), target=(1.0, 0.0))
>>> m.n_frames > 30, m.stages[0].label, m.stages[-1].label
(True, 'windup', 'landing')
"""

from __future__ import annotations

from typing import Any

import numpy as np

from .. import equations as eq
from ..errors import JumpLabError
from ..stages import Stage

#: peak crouch flexion (rad) by joint kind
CROUCH = {"hip": 0.95, "knee": 1.6, "ankle": 0.55, "spine": 0.25, "shoulder": -0.5}


def _crouch_vector(rig: Any) -> np.ndarray:
    """Angles (n_dof,) of the deepest crouch: flexion of hips, knees, ankles, spine."""
    v = np.zeros(int(rig.n_dof))
    for d, name in enumerate(rig.dof_names):
        joint, _, label = name.partition(".")
        kind = joint.rsplit("_", 1)[0] if joint.endswith(("_l", "_r")) else joint
        if label in ("", "flex") and kind in CROUCH:
            v[d] = CROUCH[kind]
    return v


def _smooth(u: np.ndarray) -> np.ndarray:
    u = np.clip(u, 0.0, 1.0)
    return u * u * (3 - 2 * u)


def demo_motion(rig: Any, target: Any = (1.0, 0.0), *, t_air: float = 0.5, fps: float = 60.0,
                t_windup: float = 0.45, t_thrust: float = 0.15, t_landing: float = 0.35):
    """A plausible-looking jump of ``rig`` onto ``target`` (dim,), as a Motion at ``fps``.

    Parameters
    ----------
    rig : Rig
    target : sequence of float, shape (dim,)
        Where the feet land (y is the ground height there).
    t_air, t_windup, t_thrust, t_landing : float
        Stage durations, seconds.
    fps : float

    Returns
    -------
    Motion
    """
    from ..motion import Motion

    dim = int(rig.dim)
    target = np.asarray(target, dtype=float).ravel()
    if target.shape != (dim,) or not np.all(np.isfinite(target)):
        raise JumpLabError(f"target must be {dim} finite numbers, got {target.tolist()}")
    dt = 1.0 / fps
    n_w, n_t = round(t_windup * fps), round(t_thrust * fps)
    n_a, n_l = max(round(t_air * fps), 2), round(t_landing * fps)
    n = n_w + n_t + n_a + n_l
    stages = ([Stage.WINDUP] * n_w + [Stage.THRUST] * n_t + [Stage.IN_AIR] * n_a
              + [Stage.LANDING] * n_l)
    k = np.arange(n)
    crouch = np.zeros(n)
    crouch[:n_w] = _smooth(k[:n_w] / max(n_w - 1, 1))
    crouch[n_w:n_w + n_t] = 1 - _smooth((k[n_w:n_w + n_t] - n_w + 1) / n_t)
    air = np.arange(n_a)
    crouch[n_w + n_t:n_w + n_t + n_a] = 0.35 * np.sin(np.pi * air / (n_a - 1))
    land = np.arange(n_l)
    crouch[n - n_l:] = 0.6 * np.sin(np.pi * (land + 1) / (n_l + 1)) ** 1.2
    angles = crouch[:, None] * _crouch_vector(rig)[None]

    rest = rig.rest_pose()
    rr = np.zeros(n) if dim == 2 else np.zeros((n, 3))
    root = np.broadcast_to(np.asarray(rest.root_position, dtype=float), (n, dim)).copy()
    feet0 = rig.contact_points(*rest).mean(axis=0)
    contacts = rig.contact_points(angles, root, rr)  # (n, k, dim)
    # plant the feet: shift the body so the contacts' centre sits at the start or the target
    ground = np.array([s is not Stage.IN_AIR for s in stages])
    anchor = np.where((k < n_w + n_t)[:, None], feet0, target)
    shift = anchor - contacts.mean(axis=1)
    shift[:, 1] = anchor[:, 1] - contacts[:, :, 1].min(axis=1)
    root[ground] += shift[ground]
    # ballistic pelvis between takeoff and touchdown
    i0, i1 = n_w + n_t - 1, n - n_l
    p0, p1 = root[i0], root[i1]
    T = (i1 - i0) * dt
    v0 = eq.takeoff_velocity(p0, p1, T)
    t = (np.arange(i0 + 1, i1) - i0) * dt
    root[i0 + 1:i1] = eq.ballistic_position(p0, v0, t)
    times = np.arange(n) * dt
    return Motion.from_angles(rig, times, stages, angles, root, rr, fps=fps, on_ground=ground)
