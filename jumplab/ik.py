"""Inverse kinematics: batched CCD, the analytic two-bone leg, and planting the feet.

- :func:`ccd` is cyclic coordinate descent as the seed uses it (Lander's "Kine"): from the
  joint nearest the end to the root, rotate each hinge by the angle between ``end - joint``
  and ``target - joint`` (in 3D both projected on the plane normal to the hinge axis), clamp
  to the joint limits, and repeat until the end is within tolerance or an iteration cap.
  A whole batch of targets iterates together; converged ones drop out.
- :func:`two_bone` solves a planar two-bone limb in closed form (law of cosines).
- :func:`plant_feet` is the windup sampler's inner call: for many pelvis positions at once,
  the hip, knee and ankle angles (and in 3D hip abduction / rotation and ankle inversion) that
  keep both feet flat on their rest ground contacts. It is analytic.

Angles follow the rig's convention: 0 for the straight limb, positive flexion.

>>> import numpy as np, jumplab as jl
>>> rig = jl.humanoid_2d()
>>> res = plant_feet(rig, rig.root.offset - np.array([[0.0, 0.2]]))   # crouch 20 cm
>>> bool(res.reached[0]), bool(res.residual[0] < 1e-9)
(True, True)
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import NamedTuple

import numpy as np

from .errors import JumpLabError, RigError
from .skeleton import Rig, axis_angle_matrix, rotvec_to_matrix

__all__ = ["IKResult", "ccd", "two_bone", "plant_feet", "leg_chain"]


class IKResult(NamedTuple):
    """Result of a batched IK solve.

    Attributes
    ----------
    angles : ndarray, shape (B, n_dof)
        Full rig angle vectors (dofs outside the solved chain keep their starting value).
    residual : ndarray, shape (B,)
        Distance left between end and target, m (for :func:`plant_feet` the largest
        distance of any foot contact from its planted place).
    iterations : ndarray, shape (B,) int
        Iterations used per solve (CCD sweeps; 1 for the analytic solvers).
    reached : ndarray, shape (B,) bool
        True when the residual is within tolerance and the angles within limits; False for
        unreachable targets, which get the limb stretched toward the target.
    """

    angles: np.ndarray
    residual: np.ndarray
    iterations: np.ndarray
    reached: np.ndarray


def leg_chain(rig: Rig, side: str = "l", bones: int = 2) -> tuple[str, ...]:
    """Joint names of a leg chain for :func:`ccd`: 2 bones hip-knee-ankle, 3 adds the toe.

    >>> import jumplab as jl
    >>> leg_chain(jl.humanoid_2d(), "r", 3)
    ('hip_r', 'knee_r', 'ankle_r', 'toe_r')
    """
    leg = rig.leg(side)
    names = (leg.hip, leg.knee, leg.ankle, leg.toe)
    if bones not in (2, 3):
        raise JumpLabError(f"a leg chain has 2 or 3 bones, got {bones}")
    return names[: bones + 1]


def _rotate(v: np.ndarray, axis: np.ndarray, angle: np.ndarray) -> np.ndarray:
    """Rotate vectors ``v (B, k, 3)`` about unit axes ``axis (B, 3)`` by ``angle (B,)``."""
    c = np.cos(angle)[:, None, None]
    s = np.sin(angle)[:, None, None]
    a = axis[:, None, :]
    dot = np.einsum("bkj,bj->bk", v, axis)[..., None]
    return v * c + _cross(a, v) * s + a * dot * (1.0 - c)


def _cross(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Cross product over the last axis (3,), broadcasting; faster than np.cross here."""
    a0, a1, a2 = a[..., 0], a[..., 1], a[..., 2]
    b0, b1, b2 = b[..., 0], b[..., 1], b[..., 2]
    return np.stack([a1 * b2 - a2 * b1, a2 * b0 - a0 * b2, a0 * b1 - a1 * b0], axis=-1)


def ccd(
    rig: Rig,
    chain: Sequence[str],
    targets,
    angles0=None,
    *,
    root_position=None,
    root_rotation=None,
    tol: float = 1e-4,
    max_iter: int = 200,
) -> IKResult:
    """Cyclic coordinate descent for many targets at once.

    Parameters
    ----------
    rig : Rig
    chain : sequence of str
        Joint names from the root side to the end, each the ancestor of the next; all but the
        last are rotated, the last is the end effector (e.g. ``("hip_l", "knee_l",
        "ankle_l")``; see :func:`leg_chain`).
    targets : array_like, shape (B, dim) or (dim,)
        World targets for the end joint, m.
    angles0 : array_like, shape (B, n_dof) or (n_dof,), optional
        Starting angles. Default: the rest pose with each chain joint's first (flexion) dof
        at 0.3 rad (clipped to limits), because a perfectly straight limb is a fixed point
        of CCD.
    root_position, root_rotation : array_like, optional
        Root pose as in :meth:`Rig.fk` (rest by default).
    tol : float
        Stop when ``|end - target| <= tol``, m.
    max_iter : int
        Cap on sweeps; a solve also stops once a sweep no longer moves the end.

    Returns
    -------
    IKResult
        ``reached`` is False where the target was not reached within ``tol`` (unreachable
        targets end with the chain stretched toward them).

    >>> import jumplab as jl
    >>> rig = jl.humanoid_2d()
    >>> hip = rig.fk().positions[rig.index("hip_l")]
    >>> res = ccd(rig, leg_chain(rig), hip + np.array([[0.2, -0.7], [0.0, -2.0]]))
    >>> res.reached.tolist(), bool(res.residual[0] < 1e-4)
    ([True, False], True)
    """
    chain = tuple(chain)
    if len(chain) < 2:
        raise JumpLabError(f"a CCD chain needs at least 2 joints, got {chain}")
    idx = [rig.index(n) for n in chain]
    for a, b in zip(idx[:-1], idx[1:], strict=True):
        p = rig.parent_index[b]
        while p >= 0 and p != a:
            p = rig.parent_index[p]
        if p != a:
            raise JumpLabError(f"CCD chain {chain}: {rig.names[a]!r} is not an ancestor of "
                               f"{rig.names[b]!r}")
    if not (np.isfinite(tol) and tol > 0):
        raise JumpLabError(f"tol must be positive, got {tol}")
    if int(max_iter) < 1:
        raise JumpLabError(f"max_iter must be >= 1, got {max_iter}")
    dim = rig.dim
    t = np.asarray(targets, dtype=float)
    if t.ndim == 1:
        t = t[None]
    if t.ndim != 2 or t.shape[1] != dim:
        raise JumpLabError(f"targets must have shape (B, {dim}), got {np.shape(targets)}")
    if not np.all(np.isfinite(t)):
        raise JumpLabError("targets must be finite, got NaN or inf")
    b = t.shape[0]
    dofs = [d for i in idx[:-1] for d in range(rig.dof_start[i],
                                                 rig.dof_start[i] + rig.joints[i].n_dof)]
    if not dofs:
        raise JumpLabError(f"CCD chain {chain} has no degrees of freedom")
    if angles0 is None:
        q = np.zeros(rig.n_dof)
        for i in idx[:-1]:
            if rig.joints[i].n_dof:
                d = rig.dof_start[i]
                q[d] = np.clip(0.3, *rig.limits[d])
    else:
        q = np.asarray(angles0, dtype=float)
    q = np.array(np.broadcast_to(q, (b, rig.n_dof)))
    if not np.all(np.isfinite(q)):
        raise JumpLabError("angles0 must be finite")
    lo, hi = rig.limits[dofs, 0], rig.limits[dofs, 1]
    q[:, dofs] = np.clip(q[:, dofs], lo, hi)

    rp = np.array(np.broadcast_to(
        np.asarray(rig.root.offset if root_position is None else root_position, float),
        (b, dim)))
    rr_shape = (b,) if dim == 2 else (b, 3)
    rr = np.array(np.broadcast_to(
        np.asarray(0.0 if root_rotation is None else root_rotation, float), rr_shape))
    pos3, axes = _chain_state_of(rig, idx, dofs, q, rp, rr)
    t3 = np.concatenate([t, np.zeros((b, 1))], -1) if dim == 2 else t
    owner = []
    for ci, i in enumerate(idx[:-1]):
        owner += [ci] * rig.joints[i].n_dof
    dofs_arr = np.array(dofs)[None, :]
    mid = 0.5 * (lo + hi)
    max_kicks = 3
    kicks = np.zeros(b, dtype=int)
    if dim == 2:
        iters = np.zeros(b, dtype=int)
        res = np.zeros(b)
        q[:, dofs] = _ccd_planar(pos3, rig.axes[dofs, 2], np.array(owner), q[:, dofs], t,
                                 lo, hi, tol, int(max_iter), iters, res)
        return IKResult(q, res, iters, res <= tol)
    qc = q[:, dofs].copy()
    iterations = np.zeros(b, dtype=int)
    residual = np.linalg.norm(pos3[:, -1] - t3, axis=-1)
    active = np.flatnonzero(residual > tol)
    owner_arr = np.array(owner)
    for it in range(1, int(max_iter) + 1):
        if active.size == 0:
            break
        P = pos3[active]
        A = axes[active]
        Q = qc[active]
        T = t3[active]
        before = np.linalg.norm(P[:, -1] - T, axis=-1)
        for k in range(len(dofs) - 1, -1, -1):
            _ccd_step(P, A, Q, T, k, owner_arr[k], lo[k], hi[k])
        after = np.linalg.norm(P[:, -1] - T, axis=-1)
        pos3[active], axes[active], qc[active] = P, A, Q
        iterations[active] = it
        residual[active] = after
        stalled = (np.abs(before - after) <= 1e-3 * tol) & (after > tol)
        # A straight limb pointing at a nearer target is a fixed point of CCD (every
        # rotation is zero); so is a joint held at a limit. Kick such solves toward the
        # middle of their ranges a few times before giving up.
        kick = stalled & (kicks[active] < max_kicks)
        if kick.any():
            ka = active[kick]
            qk = qc[ka]
            qk = qk + 0.5 * (mid - qk)
            qc[ka] = qk
            kicks[ka] += 1
            q[ka[:, None], dofs_arr] = qk
            pos_k, axes_k = _chain_state_of(rig, idx, dofs, q[ka], rp[ka], rr[ka])
            # then turn the root-most hinges to point the bent chain at the target
            for k in range(min(len(dofs), rig.joints[idx[0]].n_dof)):
                _ccd_step(pos_k, axes_k, qk, t3[ka], k, 0, lo[k], hi[k])
            qc[ka] = qk
            pos3[ka] = pos_k
            axes[ka] = axes_k
            residual[ka] = np.linalg.norm(pos_k[:, -1] - t3[ka], axis=-1)
        active = active[(after > tol) & (~stalled | kick)]
    q[:, dofs] = qc
    reached = residual <= tol
    return IKResult(q, residual, iterations, reached)


def _ccd_planar(pos3, signs, owner, q, t, lo, hi, tol, max_iter, iterations, residual):
    """CCD in the plane with complex numbers (the 2D fast path of :func:`ccd`).

    Fills ``iterations`` and ``residual`` in place and returns the chain angles (B, n).
    """
    b, nd = q.shape
    P = pos3[..., 0] + 1j * pos3[..., 1]  # (B, n_chain)
    T = t[:, 0] + 1j * t[:, 1]
    Q = q.copy()
    mid = 0.5 * (lo + hi)
    kicks = np.zeros(b, dtype=int)
    res = np.abs(P[:, -1] - T)
    residual[:] = res
    active = np.flatnonzero(res > tol)

    def sweep(Pa, Qa, Ta, ks):
        for k in ks:
            ci = owner[k]
            pj = Pa[:, ci]
            # angle from (end - joint) to (target - joint): arg of v2 * conj(v1)
            ang = np.angle((Ta - pj) * np.conj(Pa[:, -1] - pj)) * signs[k]
            new = np.minimum(np.maximum(Qa[:, k] + ang, lo[k]), hi[k])
            delta = (new - Qa[:, k]) * signs[k]
            Qa[:, k] = new
            Pa[:, ci + 1:] = pj[:, None] + (Pa[:, ci + 1:] - pj[:, None]) * np.exp(
                1j * delta)[:, None]

    order = list(range(nd - 1, -1, -1))
    first_joint = [k for k in range(nd) if owner[k] == 0]
    for it in range(1, max_iter + 1):
        if active.size == 0:
            break
        Pa, Qa, Ta = P[active], Q[active], T[active]
        before = residual[active]
        sweep(Pa, Qa, Ta, order)
        after = np.abs(Pa[:, -1] - Ta)
        stalled = (np.abs(before - after) <= 1e-3 * tol) & (after > tol)
        kick = stalled & (kicks[active] < 3)
        if kick.any():
            # straight limb or a joint at its limit: bend toward mid-range, re-aim the root
            sub = np.flatnonzero(kick)
            Pk, Qk, Tk = Pa[sub], Qa[sub], Ta[sub]
            target_q = Qk + 0.5 * (mid - Qk)
            for k in range(nd):
                ci = owner[k]
                delta = (target_q[:, k] - Qk[:, k]) * signs[k]
                Qk[:, k] = target_q[:, k]
                pj = Pk[:, ci]
                Pk[:, ci + 1:] = pj[:, None] + (Pk[:, ci + 1:] - pj[:, None]) * np.exp(
                    1j * delta)[:, None]
            sweep(Pk, Qk, Tk, first_joint)
            Pa[sub], Qa[sub] = Pk, Qk
            after[sub] = np.abs(Pk[:, -1] - Tk)
            kicks[active[sub]] += 1
        P[active], Q[active] = Pa, Qa
        iterations[active] = it
        residual[active] = after
        active = active[(after > tol) & (~stalled | kick)]
    return Q


def _ccd_step(P, A, Q, T, k, ci, lo, hi) -> None:
    """One CCD rotation of dof ``k`` (of chain joint ``ci``), in place.

    ``P (B, n_chain, 3)`` chain joint positions (last = end), ``A (B, n_dofs, 3)`` world hinge
    axes, ``Q (B, n_dofs)`` angles, ``T (B, 3)`` targets. The angle between ``end - joint``
    and ``target - joint`` (both projected normal to the axis; the dot product gives its
    cosine, the cross product its sign) is added, clamped to ``[lo, hi]``.
    """
    a = A[:, k]
    pj = P[:, ci]
    v1 = P[:, -1] - pj
    v2 = T - pj
    v1 = v1 - a * np.einsum("bj,bj->b", v1, a)[:, None]
    v2 = v2 - a * np.einsum("bj,bj->b", v2, a)[:, None]
    ang = np.arctan2(np.einsum("bj,bj->b", _cross(v1, v2), a), np.einsum("bj,bj->b", v1, v2))
    new = np.clip(Q[:, k] + ang, lo, hi)
    delta = new - Q[:, k]
    Q[:, k] = new
    down = P[:, ci + 1:] - pj[:, None]
    P[:, ci + 1:] = pj[:, None] + _rotate(down, a, delta)
    if k + 1 < A.shape[1]:
        A[:, k + 1:] = _rotate(A[:, k + 1:], a, delta)


def _chain_state_of(rig, idx, dofs, q, rp, rr):
    """:func:`_chain_state` of poses ``(q, rp, rr)``; when every row is the same pose (the
    usual start), FK runs once and is broadcast."""
    if len(q) > 1 and np.all(q == q[0]) and np.all(rp == rp[0]) and np.all(rr == rr[0]):
        kin = rig.fk(q[:1], rp[:1], rr[:1])
        pos, axes = _chain_state(rig, kin, idx, dofs, q[:1], rr[:1])
        b = len(q)
        return (np.repeat(pos, b, axis=0), np.repeat(axes, b, axis=0))
    return _chain_state(rig, rig.fk(q, rp, rr), idx, dofs, q, rr)


def _chain_state(rig, kin, idx, dofs, q, root_rotation):
    """Chain joint positions (B, P, 3) and world hinge axes (B, n_dofs, 3) of a pose."""
    b = q.shape[0]
    pos = kin.positions[:, idx]
    if rig.dim == 2:
        pos3 = np.concatenate([pos, np.zeros(pos.shape[:-1] + (1,))], -1)
        axes = np.zeros((b, len(dofs), 3))
        axes[:, :, 2] = rig.axes[dofs, 2]
        return pos3, axes
    axes = np.empty((b, len(dofs), 3))
    k = 0
    for i in idx[:-1]:
        j = rig.joints[i]
        p = rig.parent_index[i]
        r = kin.rotations[:, p] if p >= 0 else rotvec_to_matrix(root_rotation)
        if j.rotation:
            r = r @ rotvec_to_matrix(np.array(j.rotation))
        for ax in j.dofs:
            axes[:, k] = r @ np.array(ax)
            r = r @ axis_angle_matrix(np.array(ax), q[:, dofs[k]])
            k += 1
    return pos.copy(), axes


def two_bone(l1, l2, targets) -> tuple[np.ndarray, np.ndarray]:
    """Closed-form planar two-bone limb (law of cosines).

    The limb hangs along -y when straight; the hip angle turns the first bone toward +x and
    the knee angle (≥ 0) folds the second bone back, so the knee points forward (+x) of the
    hip-to-target line. Unreachable targets (too far or too close) get the nearest
    configuration: straight toward the target, or fully folded.

    Parameters
    ----------
    l1, l2 : float
        Bone lengths, m.
    targets : array_like, shape (..., 2)
        Target of the end relative to the first joint, m.

    Returns
    -------
    hip, knee : ndarray, shape (...,)
        Angles in rad: ``|target|² = l1² + l2² + 2 l1 l2 cos(knee)``.

    >>> hip, knee = two_bone(0.5, 0.5, [[0.0, -1.0], [0.0, -np.sqrt(2) / 2]])
    >>> np.round(hip, 6).tolist(), np.round(knee, 6).tolist()
    ([0.0, 0.785398], [0.0, 1.570796])
    """
    t = np.asarray(targets, dtype=float)
    if t.shape[-1:] != (2,):
        raise JumpLabError(f"targets must have shape (..., 2), got {t.shape}")
    l1, l2 = float(l1), float(l2)
    if not (l1 > 0 and l2 > 0):
        raise JumpLabError(f"bone lengths must be positive, got {l1}, {l2}")
    d2 = np.sum(t * t, axis=-1)
    cosk = np.clip((d2 - l1 * l1 - l2 * l2) / (2 * l1 * l2), -1.0, 1.0)
    knee = np.arccos(cosk)
    delta = -knee
    psi_d = np.arctan2(t[..., 0], -t[..., 1])
    hip = psi_d - np.arctan2(l2 * np.sin(delta), l1 + l2 * np.cos(delta))
    return hip, knee


def _down_angle(v: np.ndarray) -> float:
    """Angle of a 2D vector measured from -y, positive toward +x (rotation about +z)."""
    return float(np.arctan2(v[0], -v[1]))


def _leg_check(rig: Rig, leg) -> None:
    for name, want in ((leg.knee, 1), (leg.ankle, 1 if rig.dim == 2 else 2)):
        if rig.joint(name).n_dof != want:
            raise RigError(f"joints[{name!r}].dofs",
                           f"plant_feet needs {want} dof(s) here, got {rig.joint(name).n_dof}")
    if rig.joint(leg.hip).n_dof != (1 if rig.dim == 2 else 3):
        raise RigError(f"joints[{leg.hip!r}].dofs", "plant_feet needs a 1-dof (2D) or "
                       "3-dof (3D: flex, abd, rot) hip")
    if rig.joint(leg.knee).parent != leg.hip or rig.joint(leg.ankle).parent != leg.knee:
        raise RigError("legs", f"leg {leg.side!r} must be a hip-knee-ankle chain")


def plant_feet(
    rig: Rig,
    pelvis_positions,
    trunk_lean=None,
    *,
    root_rotation=None,
    angles=None,
    tol: float = 1e-6,
) -> IKResult:
    """Leg angles that keep both feet flat on their rest ground contacts, for many pelvis
    positions at once (analytic).

    Each ankle stays at its rest place and each foot keeps its rest orientation (flat, toes
    straight); the knee bends forward. In 3D the knee axis is chosen perpendicular to both the
    hip-ankle line and the foot's long axis, which fixes hip flexion, abduction and rotation,
    and the ankle's dorsiflexion and inversion.

    Parameters
    ----------
    rig : Rig
        A rig with :attr:`Rig.legs` (hip 1 dof in 2D / 3 in 3D, knee 1, ankle 1 / 2).
    pelvis_positions : array_like, shape (B, dim) or (dim,)
        World positions of the root (pelvis), m.
    trunk_lean : array_like, shape (B,) or scalar, optional
        Forward lean of the pelvis and everything above it, rad (a rotation about -z).
    root_rotation : array_like, optional
        Full root rotation instead of ``trunk_lean`` ((B,) in 2D, (B, 3) in 3D).
    angles : array_like, shape (n_dof,) or (B, n_dof), optional
        Angles for the dofs outside the legs (spine, arms, ...); default 0.
    tol : float
        Contact residual (m) under which a pose counts as reached.

    Returns
    -------
    IKResult
        ``residual`` is the largest distance of any foot contact from its planted place;
        ``reached`` is False (and the legs stretched toward the ankle targets) for pelvis
        positions too high or too far, and False where a joint limit had to clip.

    >>> import jumplab as jl
    >>> rig = jl.humanoid_3d()
    >>> p = rig.root.offset + np.array([[0.0, -0.15, 0.06], [0.0, 0.3, 0.0]])
    >>> res = plant_feet(rig, p)
    >>> res.reached.tolist(), bool(res.residual[0] < 1e-9)
    ([True, False], True)
    """
    dim = rig.dim
    if not rig.legs:
        raise RigError("legs", "plant_feet needs a rig with legs")
    pp = np.asarray(pelvis_positions, dtype=float)
    if pp.ndim == 1:
        pp = pp[None]
    if pp.ndim != 2 or pp.shape[1] != dim:
        raise JumpLabError(f"pelvis_positions must have shape (B, {dim}), got "
                           f"{np.shape(pelvis_positions)}")
    if not np.all(np.isfinite(pp)):
        raise JumpLabError("pelvis_positions must be finite, got NaN or inf")
    b = pp.shape[0]
    if trunk_lean is not None and root_rotation is not None:
        raise JumpLabError("give trunk_lean or root_rotation, not both")
    if root_rotation is not None:
        rr = np.asarray(root_rotation, dtype=float)
        rr = np.broadcast_to(rr, (b,) if dim == 2 else (b, 3)).copy()
    else:
        lean = np.zeros(b) if trunk_lean is None else np.broadcast_to(
            np.asarray(trunk_lean, dtype=float), (b,)).copy()
        if dim == 2:
            rr = -lean
        else:
            rr = np.zeros((b, 3))
            rr[:, 2] = -lean
    if not np.all(np.isfinite(rr)):
        raise JumpLabError("trunk_lean / root_rotation must be finite")
    q = np.zeros(rig.n_dof) if angles is None else np.asarray(angles, dtype=float)
    q = np.array(np.broadcast_to(q, (b, rig.n_dof)))
    rest = rig.fk()
    for leg in rig.legs:
        _leg_check(rig, leg)
        ih, ik_, ia, it = (rig.index(n) for n in (leg.hip, leg.knee, leg.ankle, leg.toe))
        dh, dk, da, dt = (int(rig.dof_start[i]) for i in (ih, ik_, ia, it))
        for d in range(rig.joints[ih].n_dof):
            q[:, dh + d] = 0.0
        q[:, dk] = 0.0
        for d in range(rig.joints[ia].n_dof):
            q[:, da + d] = 0.0
        if rig.joints[it].n_dof:
            q[:, dt] = 0.0
        # world pose of the hip's parent frame for these pelvis poses (legs straight)
        kin = rig.fk(q, pp, rr)
        hipw = kin.positions[:, ih]
        target = rest.positions[ia]
        d = target - hipw  # (B, dim)
        o_k = np.array(rig.joints[ik_].offset) * rig._parent_scale[ik_]
        o_a = np.array(rig.joints[ia].offset) * rig._parent_scale[ia]
        l1, l2 = float(np.linalg.norm(o_k)), float(np.linalg.norm(o_a))
        dist = np.linalg.norm(d, axis=-1)
        cos_delta = np.clip((dist**2 - l1 * l1 - l2 * l2) / (2 * l1 * l2), -1.0, 1.0)
        mag = np.arccos(cos_delta)
        sk = float(rig.axes[dk, 2])
        if dim == 2:
            parent_angle = np.arctan2(kin.rotations[:, rig.parent_index[ih], 1, 0],
                                      kin.rotations[:, rig.parent_index[ih], 0, 0])
            r_h = rig.joints[ih].rotation[0] if rig.joints[ih].rotation else 0.0
            r_k = rig.joints[ik_].rotation[0] if rig.joints[ik_].rotation else 0.0
            r_a = rig.joints[ia].rotation[0] if rig.joints[ia].rotation else 0.0
            base = r_k + _down_angle(o_a) - _down_angle(o_k)
            # relative bone angle delta = base + sk * knee; choose the sign giving knee >= 0
            delta = np.where(sk < 0, -mag, mag)
            knee = (delta - base) / sk
            psi_d = np.arctan2(d[:, 0], -d[:, 1])
            psi1 = psi_d - np.arctan2(l2 * np.sin(delta), l1 + l2 * np.cos(delta))
            hip_frame = psi1 - _down_angle(o_k)
            sh = float(rig.axes[dh, 2])
            hip = (hip_frame - parent_angle - r_h) / sh
            knee_frame = hip_frame + r_k + sk * knee
            ankle_rest = np.arctan2(rest.rotations[ia, 1, 0], rest.rotations[ia, 0, 0])
            sa = float(rig.axes[da, 2])
            ankle = (ankle_rest - knee_frame - r_a) / sa
            ankle = (ankle + np.pi) % (2 * np.pi) - np.pi
            q[:, dh], q[:, dk], q[:, da] = hip, knee, ankle
        else:
            _plant_leg_3d(rig, q, kin, rest, leg, d, mag, l1, l2)
    lim = rig.limits
    clipped = np.clip(q, lim[:, 0], lim[:, 1])
    within = np.all(np.abs(clipped - q) <= 1e-12, axis=-1)
    q = clipped
    planted = rig.contact_points()
    now = rig.contact_points(q, pp, rr)
    residual = np.linalg.norm(now - planted, axis=-1).max(axis=-1)
    reached = within & (residual <= tol)
    return IKResult(q, residual, np.ones(b, dtype=int), reached)


def _frame(u: np.ndarray, w: np.ndarray) -> np.ndarray:
    """Orthonormal frames (B, 3, 3) with columns u, w', u x w' (w' = w made normal to u)."""
    u = u / np.linalg.norm(u, axis=-1, keepdims=True)
    w = w - u * np.sum(u * w, -1, keepdims=True)
    w = w / np.linalg.norm(w, axis=-1, keepdims=True)
    return np.stack([u, w, np.cross(u, w)], axis=-1)


def _euler_zxy(r: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Angles (a, b, c) with r = Rz(a) Rx(b) Ry(c)."""
    b = np.arcsin(np.clip(r[:, 2, 1], -1.0, 1.0))
    a = np.arctan2(-r[:, 0, 1], r[:, 1, 1])
    c = np.arctan2(-r[:, 2, 0], r[:, 2, 2])
    return a, b, c


def _euler_zx(r: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Angles (a, b) with r ≈ Rz(a) Rx(b)."""
    return np.arctan2(r[:, 1, 0], r[:, 0, 0]), np.arctan2(r[:, 2, 1], r[:, 2, 2])


def _signed_axis(ax: np.ndarray, want: int) -> float:
    """Sign s with ax = s * e_want, or raise."""
    e = np.zeros(3)
    e[want] = 1.0
    s = float(np.dot(ax, e))
    if abs(abs(s) - 1.0) > 1e-9:
        raise RigError("dofs", f"plant_feet needs hinge axes along the coordinate axes, got {ax}")
    return s


def _plant_leg_3d(rig, q, kin, rest, leg, d, mag, l1, l2) -> None:
    ih, ik_, ia = rig.index(leg.hip), rig.index(leg.knee), rig.index(leg.ankle)
    dh, dk, da = (int(rig.dof_start[i]) for i in (ih, ik_, ia))
    for i in (ih, ik_, ia):
        if rig.joints[i].rotation and np.any(rig.joints[i].rotation):
            raise RigError(f"joints[{rig.names[i]!r}].rotation",
                           "plant_feet in 3D needs legs without rest rotations")
    sh = [_signed_axis(rig.axes[dh + m], w) for m, w in enumerate((2, 0, 1))]
    sk = _signed_axis(rig.axes[dk], 2)
    sa = [_signed_axis(rig.axes[da + m], w) for m, w in enumerate((2, 0))]
    b = d.shape[0]
    kaxis = np.array([0.0, 0.0, sk])
    r_parent = kin.rotations[:, rig.parent_index[ih]]  # (B, 3, 3)
    r_foot = rest.rotations[ia]  # ankle frame at rest (3, 3)
    f = r_foot @ np.array([1.0, 0.0, 0.0])  # the foot's inversion axis in the world
    # knee axis n ⊥ d and ⊥ f, signed to match the rest pose
    n = np.cross(f, d)
    n_rest = rest.rotations[ih] @ kaxis
    d_rest = rest.positions[ia] - rest.positions[ih]
    sign = np.sign(np.dot(np.cross(f, d_rest), n_rest)) or 1.0
    n = sign * n
    bad = np.linalg.norm(n, axis=-1) < 1e-12
    n[bad] = n_rest
    o_k = np.array(rig.joints[ik_].offset) * rig._parent_scale[ik_]
    o_a = np.array(rig.joints[ia].offset) * rig._parent_scale[ia]
    if np.linalg.norm(np.cross(o_k, o_a)) > 1e-9 * l1 * l2:
        raise RigError(f"joints[{leg.ankle!r}].offset",
                       "plant_feet in 3D needs thigh and shank in line when the knee is straight")
    knee = mag  # the bones' relative angle; 0 is straight, the knee bends forward
    rk = axis_angle_matrix(kaxis, knee)  # (B, 3, 3)
    w = o_k + rk @ o_a  # hip-frame vector hip -> ankle
    fa = _frame(w, np.broadcast_to(kaxis, (b, 3)))
    fb = _frame(d, n)
    r_hipw = fb @ np.swapaxes(fa, -1, -2)
    r_hip = np.swapaxes(r_parent, -1, -2) @ r_hipw
    a, bb, c = _euler_zxy(r_hip)
    q[:, dh], q[:, dh + 1], q[:, dh + 2] = a / sh[0], bb / sh[1], c / sh[2]
    q[:, dk] = knee
    r_knee = r_hipw @ rk
    r_ank = np.swapaxes(r_knee, -1, -2) @ r_foot
    a1, a2 = _euler_zx(r_ank)
    q[:, da], q[:, da + 1] = a1 / sa[0], a2 / sa[1]
