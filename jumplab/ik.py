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


def _batch(label: str, value, shape: tuple[int, ...]) -> np.ndarray:
    """``value`` broadcast to ``shape`` (a writable copy), or a JumpLabError naming it."""
    a = np.asarray(value, dtype=float)
    if a.shape not in (shape[1:], shape):
        want = " or ".join(str(x) for x in dict.fromkeys([shape[1:], shape]))
        raise JumpLabError(f"{label} must have shape {want}, got {a.shape}")
    if not np.all(np.isfinite(a)):
        raise JumpLabError(f"{label} must be finite, got NaN or inf")
    return np.array(np.broadcast_to(a, shape))


def _broadcast(label: str, value, shape: tuple[int, ...]) -> np.ndarray:
    """``value`` broadcast to ``shape`` (a writable copy), or a JumpLabError naming it."""
    a = np.asarray(value, dtype=float)
    try:
        return np.array(np.broadcast_to(a, shape))
    except ValueError:
        raise JumpLabError(f"{label} must broadcast to shape {shape}, got {a.shape}") from None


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
        Cap on sweeps. A sweep that no longer moves the end (a straight limb aimed at a
        nearer target, or joints held at their limits) bends every chain dof halfway to the
        middle of its range and re-aims the root joint, at most three times; then the solve
        stops.

    Returns
    -------
    IKResult
        ``iterations`` counts sweeps per solve, ``residual`` is ``|end - target|`` after the
        last one; ``reached`` is False where the target was not reached within ``tol``
        (unreachable targets end with the chain stretched toward them).

    Notes
    -----
    One sweep turns the dofs from the end toward the root, each by Lander's angle between
    ``end - joint`` and ``target - joint`` about its hinge axis, clipped to its limits. A dof
    whose axis passes through the end (within ``1e-9 tol``) cannot move it and is left as
    it is. The 2D solver works with complex numbers; the 3D one works each dof in its own
    frame (see ``_ccd_spatial``). Solves in a batch are independent: each gets the same
    answer, to round-off, alone or among others.

    >>> import jumplab as jl
    >>> rig = jl.humanoid_2d()
    >>> hip = rig.fk().positions[rig.index("hip_l")]
    >>> res = ccd(rig, leg_chain(rig), hip + np.array([[0.2, -0.7], [0.0, -2.0]]))
    >>> res.reached.tolist(), bool(res.residual[0] < 1e-4)
    ([True, False], True)
    >>> rig3 = jl.humanoid_3d()
    >>> hip3 = rig3.fk().positions[rig3.index("hip_l")]
    >>> res3 = ccd(rig3, leg_chain(rig3), hip3 + np.array([[0.2, -0.6, -0.15]]))
    >>> bool(res3.reached[0]), bool(res3.residual[0] <= 1e-4), bool(res3.iterations[0] > 0)
    (True, True, True)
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
    q = _batch("angles0", q, (b, rig.n_dof))
    lo, hi = rig.limits[dofs, 0], rig.limits[dofs, 1]
    q[:, dofs] = np.clip(q[:, dofs], lo, hi)
    rp = _batch("root_position", rig.root.offset if root_position is None else root_position,
                (b, dim))
    if root_rotation is None:
        root_rotation = 0.0 if dim == 2 else np.zeros(3)
    rr = _batch("root_rotation", root_rotation, (b,) if dim == 2 else (b, 3))
    owner = []
    for ci, i in enumerate(idx[:-1]):
        owner += [ci] * rig.joints[i].n_dof
    if dim == 2:
        pos3 = _chain_points(rig, idx, q, rp, rr)
        iters = np.zeros(b, dtype=int)
        res = np.zeros(b)
        q[:, dofs] = _ccd_planar(pos3, rig.axes[dofs, 2], np.array(owner), q[:, dofs], t,
                                 lo, hi, tol, int(max_iter), iters, res)
        return IKResult(q, res, iters, res <= tol)

    holder_owner, links, w_end, (b0, w0, p0) = _chain_frames(rig, idx, dofs, q, rp, rr)
    g0 = np.einsum("ij,bkj,bk->ib", b0, np.broadcast_to(w0, (b, 3, 3)), t - p0)
    root_dofs = [k for k in range(len(dofs)) if owner[k] == 0]
    qc, iterations, residual = _ccd_spatial(holder_owner, links, w_end, g0, q[:, dofs], lo, hi,
                                            tol, int(max_iter), root_dofs)
    q[:, dofs] = qc
    return IKResult(q, residual, iterations, residual <= tol)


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


_CHUNK = 8192  # solves per numpy call in the 3D CCD sweeps (keeps temporaries in cache)
_SNAP = 1e-14  # shared transform entries this close to 0 or ±1 are taken as exact


def _entry(x):
    """A transform entry: an exact float when every solve shares it, else an array (W,)."""
    x = np.asarray(x, dtype=float)
    if x.ndim == 0 or np.all(np.abs(x - x[0]) <= 1e-12):
        v = float(x if x.ndim == 0 else x[0])
        for exact in (0.0, 1.0, -1.0):
            if abs(v - exact) <= _SNAP:
                return exact
        return v
    return np.ascontiguousarray(x)


def _axis_basis(u: np.ndarray) -> np.ndarray:
    """Rotation B (3, 3) with ``B @ u = e_z`` (a signed permutation for a coordinate axis)."""
    u = u / np.linalg.norm(u)
    i = int(np.argmax(np.abs(u)))
    if abs(abs(u[i]) - 1.0) <= 1e-12:
        s = float(np.sign(u[i]))
        b = np.zeros((3, 3))
        b[0, (i + 1) % 3] = 1.0
        b[1, (i + 2) % 3] = s
        b[2, i] = s
        return b
    b1 = np.cross(u, np.eye(3)[int(np.argmin(np.abs(u)))])
    b1 /= np.linalg.norm(b1)
    return np.stack([b1, np.cross(u, b1), u])


def _chain_frames(rig, idx, dofs, q, rp, rr):
    """The frame-to-frame transforms of a 3D CCD chain (see :func:`_ccd_spatial`), from the
    starting poses ``q (B, n_dof)``, ``rp``, ``rr``.

    Returns ``(owner, links, w_end, (b0, w0, p0))``: ``owner[k]`` the index, among the chain
    joints that have dofs, of dof ``k``'s joint; ``links[k] = (N_k, o_k)`` the rotation
    (3x3 nested list) and offset (triple) taking dof ``k + 1``'s frame to dof ``k``'s,
    ``o_k`` the bone to the next joint when ``k`` is its joint's last dof, else 0; ``w_end``
    the end in the last dof's frame; ``b0`` dof 0's axis basis, ``w0 (b, 3, 3)`` and ``p0
    (b, 3)`` the world frame (before its dofs) and position of dof 0's joint. Entries are
    floats when every solve shares them.
    """
    same = len(q) > 1 and np.all(q == q[0]) and np.all(rp == rp[0]) and np.all(rr == rr[0])
    kin = rig.fk(q[:1], rp[:1], rr[:1]) if same else rig.fk(q, rp, rr)
    pos, rot = kin.positions, kin.rotations  # (b, n, 3), (b, n, 3, 3)
    holders = [i for i in idx[:-1] if rig.joints[i].n_dof]
    owner, bases = [], []
    for ci, i in enumerate(holders):
        for d in range(rig.joints[i].n_dof):
            owner.append(ci)
            bases.append(_axis_basis(rig.axes[rig.dof_start[i] + d]))

    def pre(i):
        """World frame of joint i before its own dofs (b, 3, 3)."""
        p = rig.parent_index[i]
        r = rot[:, p] if p >= 0 else rotvec_to_matrix(rr[:1] if same else rr)
        if rig.joints[i].rotation:
            r = r @ rotvec_to_matrix(np.array(rig.joints[i].rotation))
        return r

    links = []
    for k in range(len(owner) - 1):
        bk, bn = bases[k], bases[k + 1]
        if owner[k + 1] == owner[k]:
            n = (bk @ bn.T)[None]
            o = np.zeros((1, 3))
        else:
            ja, jb = holders[owner[k]], holders[owner[k + 1]]
            ft = np.swapaxes(rot[:, ja], -1, -2)
            n = bk @ (ft @ pre(jb)) @ bn.T
            o = np.einsum("ij,bjk,bk->bi", bk, ft, pos[:, jb] - pos[:, ja])
        links.append(([[_entry(n[:, a, c]) for c in range(3)] for a in range(3)],
                      [_entry(o[:, a]) for a in range(3)]))
    jl = holders[-1]
    w = np.einsum("ij,bkj,bk->bi", bases[-1], rot[:, jl], pos[:, idx[-1]] - pos[:, jl])
    return owner, links, [_entry(w[:, a]) for a in range(3)], (bases[0], pre(holders[0]),
                                                               pos[:, holders[0]])


def _zero(x) -> bool:
    return isinstance(x, float) and x == 0.0


def _lin(terms):
    """Σ c·v over ``terms [(c, v)]``, skipping exact zeros and multiplications by ±1."""
    acc = 0.0
    for c, v in terms:
        if _zero(v) or _zero(c):
            continue
        if isinstance(c, float) and c in (1.0, -1.0):
            if _zero(acc):
                acc = v if c == 1.0 else -v
            else:
                acc = acc + v if c == 1.0 else acc - v
        else:
            acc = c * v if _zero(acc) else acc + c * v
    return acc


class _Links:
    """The 3D CCD chain's transforms as calls on triples of arrays (or exact floats)."""

    def __init__(self, links, w_end):
        self.links, self.w_end = links, w_end
        self.per_row = any(isinstance(x, np.ndarray) for m, o in links
                           for x in [*(y for r in m for y in r), *o]) or any(
            isinstance(x, np.ndarray) for x in w_end)
        # nonzero terms of N_k (up) and N_kᵀ (down), row by row
        self.up = [[[(m[i][j], j) for j in range(3) if not _zero(m[i][j])] for i in range(3)]
                   for m, _ in links]
        self.down = [[[(m[j][i], j) for j in range(3) if not _zero(m[j][i])] for i in range(3)]
                     for m, _ in links]

    def select(self, rows) -> _Links:
        """The transforms of the solves ``rows`` (an index array or slice)."""
        if not self.per_row:
            return self

        def pick(x):
            return x[rows] if isinstance(x, np.ndarray) else x

        links = [([[pick(y) for y in r] for r in m], [pick(y) for y in o])
                 for m, o in self.links]
        return _Links(links, [pick(x) for x in self.w_end])

    def end(self, c, s):
        """The end in the last dof's frame, turned by that dof."""
        x, y, z = self.w_end
        return [_lin([(c, x), (-1.0, _lin([(s, y)]))]), _lin([(s, x), (c, y)]), z]

    def carry_up(self, c, s, k, e):
        """``e`` from dof ``k + 1``'s frame to dof ``k``'s (dof ``k`` at cos ``c``, sin
        ``s``): ``Rz(q_k) (o_k + N_k e)``."""
        o = self.links[k][1]
        x, y, z = (_lin([*((cf, e[j]) for cf, j in row), (1.0, oi)])
                   for row, oi in zip(self.up[k], o, strict=True))
        return [_lin([(c, x), (-1.0, _lin([(s, y)]))]), _lin([(s, x), (c, y)]), z]

    def carry_down(self, c, s, k, g):
        """``g`` from dof ``k``'s frame to dof ``k + 1``'s: ``N_kᵀ (Rz(-q_k) g - o_k)``."""
        o = self.links[k][1]
        x = _lin([(c, g[0]), (s, g[1]), (-1.0, o[0])])
        y = _lin([(c, g[1]), (-1.0, _lin([(s, g[0])])), (-1.0, o[1])])
        v = (x, y, _lin([(1.0, g[2]), (-1.0, o[2])]))
        return [_lin([(cf, v[j]) for cf, j in row]) for row in self.down[k]]


def _full(x, shape) -> np.ndarray:
    return x if isinstance(x, np.ndarray) and x.shape == shape else np.full(shape, x)


def _ccd_spatial(owner, links, w_end, g0, q, lo, hi, tol, max_iter, root_dofs):
    """CCD in 3D, each hinge worked in its own frame (the 3D fast path of :func:`ccd`).

    Dof ``k``'s frame is its joint's frame before the dof turns, re-based so that the hinge
    axis is +z. In it the end of the chain relative to the joint, ``e``, and the target
    relative to the joint, ``g``, give Lander's CCD angle in closed form,
    ``atan2(e_x g_y - e_y g_x, e_x g_x + e_y g_y)`` (the angle between their projections
    normal to the axis); its cosine and sine are those two terms over their norm (trig runs
    only where a limit clipped the turn), and turning the dof rotates ``e`` in the x-y plane.
    A sweep carries ``g`` from the root toward the end through the constant frame-to-frame
    transforms, then goes from the end toward the root turning each dof and carrying ``e``
    up, so nothing is rebuilt between sweeps and coordinate-axis hinges cost no matrix
    products. Frames are rotations, so ``|e - g|`` in dof 0's frame is the world residual.
    The working set goes through numpy in cache-sized chunks; solves that converge or give
    up leave it.

    ``q (B, n_dofs)`` chain angles, ``g0 (3, B)`` targets in dof 0's frame, ``lo, hi
    (n_dofs,)`` limits, ``root_dofs`` the dofs a kick re-aims; ``owner``, ``links``,
    ``w_end`` from :func:`_chain_frames`. Returns ``(q, iterations, residual)``.
    """
    b, nd = q.shape
    on_axis = (1e-9 * tol) ** 2  # squared distance of the end from a hinge axis, m²
    ops = _Links(links, w_end)

    def step(Q, C, S, e, g, k):
        """Turn dof k toward the target (within its limits); returns the turned e."""
        qk = Q[k]
        ex, ey, ez = _full(e[0], qk.shape), _full(e[1], qk.shape), e[2]
        gx, gy = _full(g[0], qk.shape), _full(g[1], qk.shape)
        crs = ex * gy - ey * gx
        dot = ex * gx + ey * gy
        ang = np.arctan2(crs, dot)
        h = np.hypot(crs, dot)
        # the end (or the target) on the hinge axis: no turn moves the end, so none is made
        # (the angle would be round-off)
        flat = np.flatnonzero((ex * ex + ey * ey <= on_axis) | (h == 0.0))
        if flat.size:
            ang[flat], h[flat], crs[flat], dot[flat] = 0.0, 1.0, 0.0, 1.0
        free = qk + ang
        new = np.minimum(np.maximum(free, lo[k]), hi[k])
        c = dot / h
        s = crs / h
        ck, sk = C[k], S[k]
        cn = ck * c - sk * s
        sn = sk * c + ck * s
        clipped = np.flatnonzero(new != free)
        if clipped.size:
            delta = new[clipped] - qk[clipped]
            c[clipped], s[clipped] = np.cos(delta), np.sin(delta)
            cn[clipped], sn[clipped] = np.cos(new[clipped]), np.sin(new[clipped])
        Q[k], C[k], S[k] = new, cn, sn
        return [c * ex - s * ey, s * ex + c * ey, ez]

    def ends(ops, C, S):
        """``e`` in every dof's frame, from the end toward the root."""
        es = [None] * nd
        es[-1] = ops.end(C[-1], S[-1])
        for k in range(nd - 2, -1, -1):
            es[k] = ops.carry_up(C[k], S[k], k, es[k + 1])
        return es

    def sweep(ops, Q, C, S, G0):
        """One CCD pass from the end to the root; returns the residual (W,)."""
        gs = [G0]
        for k in range(nd - 1):
            gs.append(ops.carry_down(C[k], S[k], k, gs[k]))
        e = ops.end(C[-1], S[-1])
        for k in range(nd - 1, -1, -1):
            e = step(Q, C, S, e, gs[k], k)
            if k:
                e = ops.carry_up(C[k - 1], S[k - 1], k - 1, e)
        return distance(e, G0)

    def distance(e, g):
        d = [_lin([(1.0, a), (-1.0, b_)]) for a, b_ in zip(e, g, strict=True)]
        return np.sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2])

    Q = np.ascontiguousarray(q.T)  # (nd, W)
    C, S = np.cos(Q), np.sin(Q)
    G0 = np.ascontiguousarray(g0)  # (3, W)
    ids = np.arange(b)
    res = distance(ends(ops, C, S)[0], G0)
    kicks = np.zeros(b, dtype=int)
    q_out = q.copy()
    iterations = np.zeros(b, dtype=int)
    residual = res.copy()
    live = res > tol
    mid = (0.5 * (lo + hi))[:, None]
    it = 0
    for it in range(1, max_iter + 1):
        if not live.any():
            it -= 1
            break
        before = res
        w = Q.shape[1]
        after = np.empty(w)
        for c0 in range(0, w, _CHUNK):
            sl = slice(c0, c0 + _CHUNK)
            after[sl] = sweep(ops.select(sl), Q[:, sl], C[:, sl], S[:, sl], G0[:, sl])
        stalled = (np.abs(before - after) <= 1e-3 * tol) & (after > tol) & live
        kick = stalled & (kicks < 3)
        res = after.copy()
        if kick.any():
            # a straight limb pointing at a nearer target, or a joint held at a limit, is a
            # fixed point of CCD: bend every dof halfway to mid-range, re-aim the root joint
            sub = np.flatnonzero(kick)
            ok = ops.select(sub)
            Qk = Q[:, sub]
            Qk += 0.5 * (mid - Qk)
            Ck, Sk = np.cos(Qk), np.sin(Qk)
            es = ends(ok, Ck, Sk)
            gs = [G0[:, sub]]
            for k in root_dofs:
                es[k] = step(Qk, Ck, Sk, es[k], gs[k], k)
                if k < nd - 1:
                    gs.append(ok.carry_down(Ck[k], Sk[k], k, gs[k]))
            for k in range(root_dofs[-1] - 1 if root_dofs else -1, -1, -1):
                es[k] = ok.carry_up(Ck[k], Sk[k], k, es[k + 1])
            Q[:, sub], C[:, sub], S[:, sub] = Qk, Ck, Sk
            res[sub] = distance(es[0], gs[0])
            kicks[sub] += 1
        done = live & ((after <= tol) | (stalled & ~kick))
        if done.any():
            di = np.flatnonzero(done)
            q_out[ids[di]] = Q[:, di].T
            residual[ids[di]] = after[di]
            iterations[ids[di]] = it
            live[di] = False
            if np.count_nonzero(live) < 0.9 * live.size:
                Q, C, S, G0 = Q[:, live], C[:, live], S[:, live], G0[:, live]
                ops = ops.select(live)
                ids, res, kicks = ids[live], res[live], kicks[live]
                live = live[live]
    if live.any():
        li = np.flatnonzero(live)
        q_out[ids[li]] = Q[:, li].T
        residual[ids[li]] = res[li]
        iterations[ids[li]] = it
    return q_out, iterations, residual


def _chain_points(rig, idx, q, rp, rr) -> np.ndarray:
    """Chain joint positions (B, P, 3) of poses ``(q, rp, rr)`` (2D points get z = 0); when
    every row is the same pose (the usual start), FK runs once and is broadcast."""
    if len(q) > 1 and np.all(q == q[0]) and np.all(rp == rp[0]) and np.all(rr == rr[0]):
        pos = np.repeat(rig.fk(q[:1], rp[:1], rr[:1]).positions[:, idx], len(q), axis=0)
    else:
        pos = rig.fk(q, rp, rr).positions[:, idx]
    if rig.dim == 2:
        pos = np.concatenate([pos, np.zeros(pos.shape[:-1] + (1,))], -1)
    return pos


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
    if not (np.isfinite(l1) and np.isfinite(l2) and l1 > 0 and l2 > 0):
        raise JumpLabError(f"bone lengths must be positive and finite, got {l1}, {l2}")
    if not np.all(np.isfinite(t)):
        raise JumpLabError("targets must be finite, got NaN or inf")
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
        rr = _broadcast("root_rotation", root_rotation, (b,) if dim == 2 else (b, 3))
    else:
        lean = np.zeros(b) if trunk_lean is None else _broadcast("trunk_lean", trunk_lean, (b,))
        if dim == 2:
            rr = -lean
        else:
            rr = np.zeros((b, 3))
            rr[:, 2] = -lean
    if not np.all(np.isfinite(rr)):
        raise JumpLabError("trunk_lean / root_rotation must be finite")
    q = _broadcast("angles", np.zeros(rig.n_dof) if angles is None else angles,
                   (b, rig.n_dof))
    if not np.all(np.isfinite(q)):
        raise JumpLabError("angles must be finite, got NaN or inf")
    rest, planted = _rest_state(rig)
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
    # world pose of each hip's parent frame for these pelvis poses (legs straight): one FK
    # serves every leg, since no leg's angles move another leg's hip
    kin = rig.fk(q, pp, rr)
    for leg in rig.legs:
        ih, ik_, ia, it = (rig.index(n) for n in (leg.hip, leg.knee, leg.ankle, leg.toe))
        dh, dk, da, dt = (int(rig.dof_start[i]) for i in (ih, ik_, ia, it))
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
    now = rig.contact_points(q, pp, rr)
    residual = np.linalg.norm(now - planted, axis=-1).max(axis=-1)
    reached = within & (residual <= tol)
    return IKResult(q, residual, np.ones(b, dtype=int), reached)


_REST: dict[int, tuple[object, object, np.ndarray]] = {}


def _rest_state(rig) -> tuple[object, np.ndarray]:
    """The rest-pose kinematics and ground contacts of ``rig`` (cached per rig object; rigs
    are immutable, and a changed rig is a new object)."""
    hit = _REST.get(id(rig))
    if hit is not None and hit[0] is rig:
        return hit[1], hit[2]
    rest = rig.fk()
    planted = rig.contact_points()
    if len(_REST) > 64:
        _REST.clear()
    _REST[id(rig)] = (rig, rest, planted)
    return rest, planted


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
