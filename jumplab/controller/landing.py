"""Stage 5, landing: the feet touch down on the target and the legs absorb the impact.

At touchdown the character is in the landing pose with the feet flat on the target's ground;
from then on the feet stay planted. The pelvis, carrying the touchdown velocity, is driven back
to its standing place above the feet by two things: the leg springs, which the crouch
compresses, push it up with the force -dE/dy of their elastic energy E(y) along the crouch
(the same springs that stored the windup energy; :func:`spring_push`), and a discrete PD
controller pulls it toward standing (critically damped on its own, so the crouch deepens,
stops and rises back). The legs follow by planted-feet IK. The character ends standing, and
``balanced`` says whether its CoM is then over the support polygon.

Vertically, with M the body mass, e the pelvis offset from standing and Δt the step,

    ë = ω² (-e) + k_d (-(ė)) + F_spring(e) / M,    F_spring = -dE/de ≥ 0 in a crouch,

stepped explicitly (the PD in its discrete form, k_d = 2ω / Δt per step); horizontally the PD
alone stops the body.

>>> round(settle_time(10.0), 3)
0.8
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .. import balance

__all__ = ["LandingResult", "settle_time", "land", "spring_push", "OMEGA"]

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


def spring_push(model, n: int = 48) -> tuple[np.ndarray, np.ndarray]:
    """The leg springs' upward push on the body along a straight crouch (feet planted).

    Returns ``(drop, force)``, each shape (n,): pelvis drops below standing, evenly spaced
    from 0 to the balance prism's deepest crouch, m, and the springs' upward push
    dE/d(drop) ≥ 0, N (the energy grows as the crouch deepens; central differences of the
    elastic energy of the planted poses; one batched IK call, cached per rig).

    >>> import jumplab as jl
    >>> from jumplab.controller.model import rig_model
    >>> drop, force = spring_push(rig_model(jl.humanoid_2d()))
    >>> bool(force[0] == 0.0 and force[-1] > 0.0 and np.all(np.diff(drop) > 0))
    True
    """
    key = ("landing_push", int(n))
    hit = model.cache.get(key)
    if hit is not None:
        return hit
    from .. import muscles as mus

    depth = float(model.standing_pelvis[1] - model.crouch_low)
    drop = np.linspace(0.0, depth, n)
    rows = np.repeat(model.standing_pelvis[None], n, axis=0)
    rows[:, 1] -= drop
    q, _, _ = model.plant(rows)
    energy = mus.total_energy(model.rig, q)
    force = np.maximum(np.gradient(energy, drop), 0.0)
    force[0] = 0.0                               # no compression, no push at standing
    out = (drop, force)
    model.cache[key] = out
    return out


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
    # vertical: the PD together with the leg springs' push (module docstring)
    track[:, 1] = root_td[1] + _vertical_crouch(model, float(v[1]), omega, dt, n_steps)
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


def _vertical_crouch(model, v0: float, omega: float, dt: float, n_steps: int) -> np.ndarray:
    """Pelvis offset from standing (≤ 0 in a crouch) after each of ``n_steps`` explicit steps,
    shape (n_steps + 1,), from e = 0 with vertical speed ``v0`` (module docstring).

    The PD is the seed's discrete law u = kp e + kd (e - e_prev) of :mod:`jumplab.control`,
    written out in floats here because it runs once per step of every plan."""
    from ..control import kd_discrete

    drop_tab, force_tab = spring_push(model)
    h = float(drop_tab[1] - drop_tab[0])
    deepest = float(drop_tab[-1])
    kp, kd = omega**2, kd_discrete(2.0 * omega, dt)
    inv_m = 1.0 / model.mass
    e, ev, prev = 0.0, float(v0), 0.0
    out = np.empty(int(n_steps) + 1)
    out[0] = e
    last = len(force_tab) - 1
    for i in range(int(n_steps)):
        err = -e
        u = kp * err + kd * (err - prev)
        prev = err
        push = 0.0
        if e < 0.0:                                   # linear interpolation of the push
            x = -e / h
            j = min(int(x), last - 1)
            w = x - j
            push = (1.0 - w) * force_tab[j] + w * force_tab[j + 1]
        ev += (u + push * inv_m) * dt
        e = min(e + ev * dt, 0.0)
        if e == 0.0 and ev > 0.0:
            ev = 0.0                                  # back at standing: the legs stop
        e = max(e, -deepest)                          # no deeper than the deepest crouch
        out[i + 1] = e
    return out
