"""Stage 5, landing: the feet touch down on the target and the legs absorb the impact.

At touchdown the character is in the landing pose with the feet flat on the target's ground;
from then on the feet stay planted. The pelvis, carrying the touchdown velocity, is pulled back
to its standing place above the feet by a discrete PD controller (the legs acting as a
spring-damper: critically damped, so the crouch deepens, stops and rises without overshoot),
the legs following by planted-feet IK. The character ends standing, and ``balanced`` says
whether its CoM is then over the support polygon.

>>> round(settle_time(10.0), 3)
0.8
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .. import balance

__all__ = ["LandingResult", "settle_time", "land", "OMEGA"]

#: Natural frequency of the landing spring-damper, rad/s.
OMEGA = 10.0


def settle_time(omega: float = OMEGA) -> float:
    """Landing duration: 8 / ω, after which a critically damped crouch has settled to well
    under 1 mm (its envelope (1 + ωt) e^(-ωt) is 0.3 % there)."""
    return 8.0 / float(omega)


@dataclass(frozen=True)
class LandingResult:
    """Result of stage 5.

    Attributes
    ----------
    landing : ndarray, shape (dim,)
        Support-polygon centroid at touchdown.
    shift : ndarray, shape (dim,)
        Translation of the planted feet from the start to the landing place.
    times : ndarray, shape (k,)
        Frame times after touchdown.
    pelvis, angles, root_rotation : ndarray
        The landing frames.
    depth : float
        Deepest crouch of the absorption (pelvis drop below standing), m.
    balanced : bool
        The final CoM's ground projection is inside the support polygon.
    final_com : ndarray, shape (dim,)
    """

    landing: np.ndarray
    shift: np.ndarray
    times: np.ndarray
    pelvis: np.ndarray
    angles: np.ndarray
    root_rotation: np.ndarray
    depth: float
    balanced: bool
    final_com: np.ndarray


def land(model, touchdown_root, touchdown_velocity, landing, times,
         omega: float = OMEGA) -> LandingResult:
    """Stage 5 frames at ``times`` (k,) after touchdown.

    Parameters
    ----------
    model : RigModel
    touchdown_root : array_like, shape (dim,)
        Pelvis at touchdown (landing pose = standing pose translated).
    touchdown_velocity : array_like, shape (dim,)
        CoM velocity at touchdown.
    landing : array_like, shape (dim,)
        Support centroid at touchdown.
    """
    rig = model.rig
    root_td = np.asarray(touchdown_root, dtype=float)
    v = np.asarray(touchdown_velocity, dtype=float).copy()
    shift = root_td - model.standing_pelvis
    times = np.asarray(times, dtype=float)
    k = times.shape[0]
    sub = 4
    dt = (times[1] - times[0]) / sub if k > 1 else 1.0 / 240.0
    n_steps = int(np.ceil((times[-1] if k else 0.0) / dt)) + 1
    track = root_td + model.pd_response(omega, dt, n_steps)[:, 1:] * v
    # the legs cannot lengthen past standing: keep the pelvis at or below its standing height
    track[:, 1] = np.minimum(track[:, 1], root_td[1])
    idx = np.clip(np.rint(times / dt).astype(int), 0, n_steps)
    pelvis = track[idx]
    if k:
        q, rot, _ = model.plant(pelvis - shift)
        com = rig.com(q[-1], pelvis[-1], rot[-1])
        pts = rig.contact_points(q[-1], pelvis[-1], rot[-1])
        ok = bool(balance.is_balanced(com, pts))
    else:
        q = np.zeros((0, rig.n_dof))
        rot = model.rotation(np.zeros(0))
        com = rig.com(np.zeros(rig.n_dof), root_td, model.rotation(0.0))
        pts = rig.contact_points(np.zeros(rig.n_dof), root_td, model.rotation(0.0))
        ok = bool(balance.is_balanced(com, pts))
    depth = float(root_td[1] - track[:, 1].min())
    return LandingResult(landing=np.asarray(landing, float), shift=shift, times=times,
                         pelvis=pelvis, angles=q, root_rotation=rot, depth=depth,
                         balanced=ok, final_com=np.asarray(com, float))
