"""Stage 3, thrust: the legs push the body from the windup pose to takeoff.

The feet stay planted; the pelvis moves along a *thrust line* from the windup pelvis position
in direction d̂ while the legs follow by planted-feet IK, and takeoff comes when the legs are
extended (hip-ankle distance :data:`~jumplab.controller.model.LEG_EXTENSION` of the leg
length). Along the line:

- **torque method**: the acceleration is the seed's torque chain evaluated at every pose of
  the path (:meth:`RigModel.muscle_acceleration`: a_θ = τ/(m r²) per muscle, summed into the
  body's acceleration), of which the legs deliver the magnitude along the line, minus gravity's
  component: s̈ = |a_muscle(s)| + g·d̂. The spring torques depend on the pose only, and the
  pose on s only, so the equation of motion is integrated exactly over a fixed grid of path
  steps: ṡ² = ṡ_0² + 2 ∫ s̈ ds (trapezoids), and the time of each step is 2 Δs / (ṡ_k + ṡ_k+1).
  The takeoff CoM velocity is the *result*: dc/ds (central differences of the whole-body CoM
  from FK of the planted poses) times ṡ at takeoff.
- **energy method** (the seed's): the pelvis accelerates uniformly along the line so that the
  CoM reaches the wanted takeoff velocity exactly at extension.

The trunk holds the windup's lean during the push, unless the push is *shaped*: with a bend
b (rad per metre of path) the lean changes over the last :data:`SHAPE_FRACTION` of the line as
lean(s) = lean_0 + b (s - s_a)² / (2 (s_to - s_a)), so the trunk turns at db/ds = b at takeoff.
That is how a jump chooses the angular momentum it takes off with (:mod:`.plan`).

Landing on the target: :func:`solve_thrust` adjusts the line's direction (elevation, and
azimuth in 3D) and the crouch depth (torque) or the takeoff speed (energy) by Newton steps on
the actual takeoff state, so that the ballistic flight from the *simulated* takeoff point
reaches the touchdown point in the planned air time (lengthened where the CoM would still be
rising there, :meth:`PathEstimate.air_time_from`). The point and its finite-difference
perturbations of a step are evaluated in one batched path integration (one IK call); the plan
tries further crouches when a joint limit clips the line (:mod:`.plan`).

>>> direction([0.0, np.pi / 2]).round(6).tolist()
[[1.0, 0.0], [0.0, 1.0]]
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..errors import JumpLabError

__all__ = ["ThrustTable", "ThrustResult", "direction", "line_angles", "thrust_paths",
           "solve_thrust", "lean_profile", "N_STEPS", "SHAPE_FRACTION"]

#: Path steps of the thrust integration (fixed grid in the path coordinate s).
N_STEPS = 24

#: Share of the thrust line, at its end, over which a shaped push turns the trunk.
SHAPE_FRACTION = 0.5


def lean_profile(s, s_to, bend):
    """Extra trunk lean (rad) of a shaped push at path coordinates ``s`` (..., k) for takeoff
    coordinates ``s_to`` (...) and bends ``bend`` (..., rad/m): 0 before the last
    :data:`SHAPE_FRACTION` of the line, then b (s - s_a)² / (2 (s_to - s_a)), whose slope is b
    at takeoff. Returns (lean, d lean / ds), shapes (..., k).

    >>> lean, slope = lean_profile(np.array([0.0, 0.5, 1.0]), np.array(1.0), np.array(2.0))
    >>> lean.tolist(), slope.tolist()
    ([0.0, 0.0, 0.5], [0.0, 0.0, 2.0])
    """
    s = np.asarray(s, dtype=float)
    s_to = np.asarray(s_to, dtype=float)[..., None]
    b = np.asarray(bend, dtype=float)[..., None]
    span = np.maximum(SHAPE_FRACTION * s_to, 1e-12)
    x = np.maximum(s - (s_to - span), 0.0)
    return b * x * x / (2.0 * span), b * x / span


def direction(elevation, azimuth=None) -> np.ndarray:
    """Unit thrust directions, shape (B, dim): (cos e, sin e) in 2D,
    (cos e cos ψ, sin e, cos e sin ψ) in 3D (ψ toward +z, the character's right)."""
    e = np.atleast_1d(np.asarray(elevation, dtype=float))
    if azimuth is None:
        return np.stack([np.cos(e), np.sin(e)], axis=-1)
    a = np.atleast_1d(np.asarray(azimuth, dtype=float))
    return np.stack([np.cos(e) * np.cos(a), np.sin(e), np.cos(e) * np.sin(a)], axis=-1)


def line_angles(v) -> tuple[float, float | None]:
    """Elevation and (3D) azimuth of vector ``v`` (dim,), inverse of :func:`direction`.

    >>> e, a = line_angles([1.0, 1.0])
    >>> round(e, 6), a
    (0.785398, None)
    """
    v = np.asarray(v, dtype=float)
    if v.shape[0] == 2:
        return float(np.arctan2(v[1], v[0])), None
    h = float(np.hypot(v[0], v[2]))
    az = float(np.arctan2(v[2], v[0])) if h > 0 else 0.0
    return float(np.arctan2(v[1], h)), az


@dataclass(frozen=True)
class ThrustTable:
    """Batched thrust integrations over C candidates and n path steps.

    Attributes
    ----------
    s : ndarray, shape (C, n)
        Path coordinate, m (0 at the windup pelvis, ``s[:, -1]`` at takeoff).
    pelvis : ndarray, shape (C, n, dim)
    angles : ndarray, shape (C, n, n_dof)
    com : ndarray, shape (C, n, dim)
    accel : ndarray, shape (C, n)
        s̈ along the line, m/s².
    speed : ndarray, shape (C, n)
        ṡ, m/s.
    time : ndarray, shape (C, n)
        Time since the push started, s.
    ok : ndarray of bool, shape (C,)
        The feet stayed planted and the push did not stall.
    takeoff_com, takeoff_velocity : ndarray, shape (C, dim)
    direction : ndarray, shape (C, dim)
    lean : ndarray, shape (C,)
        The windup's lean, rad (the push starts with it).
    muscle_accel : ndarray, shape (C, n, dim)
        Torque method: the torque chain's acceleration at each step (zeros otherwise).
    bend : ndarray, shape (C,)
        Bend of the shaped push, rad/m (0: the lean is held).
    takeoff_rates : ndarray, shape (C, n_dof)
        Joint angle rates dθ/dt at takeoff, rad/s (dθ/ds times ṡ).
    takeoff_lean, takeoff_lean_rate : ndarray, shape (C,)
        Trunk lean (rad) and its rate (rad/s) at takeoff.
    """

    s: np.ndarray
    pelvis: np.ndarray
    angles: np.ndarray
    com: np.ndarray
    accel: np.ndarray
    speed: np.ndarray
    time: np.ndarray
    ok: np.ndarray
    takeoff_com: np.ndarray
    takeoff_velocity: np.ndarray
    direction: np.ndarray
    lean: np.ndarray
    muscle_accel: np.ndarray
    bend: np.ndarray = None
    takeoff_rates: np.ndarray = None
    takeoff_lean: np.ndarray = None
    takeoff_lean_rate: np.ndarray = None


def thrust_paths(model, pelvis0, lean, d, *, method: str = "torque", takeoff_speed=None,
                 v_initial=None, n_steps: int = N_STEPS, form: str = "true",
                 inertia: str = "supported", g: float = 9.81, bend=None) -> ThrustTable:
    """Integrate C thrusts at once (one IK call for every step of every candidate).

    Parameters
    ----------
    model : RigModel
    pelvis0 : ndarray, shape (C, dim)
        Windup pelvis positions.
    lean : ndarray, shape (C,)
        Forward trunk leans, rad, held during the push.
    d : ndarray, shape (C, dim)
        Unit thrust directions.
    method : ``"torque"`` or ``"energy"``
    takeoff_speed : ndarray, shape (C,)
        Energy method: ṡ at takeoff (uniform acceleration from ṡ_0 to it).
    v_initial : ndarray, shape (C, dim), optional
        CoM velocity when the push starts; its component along d̂ is ṡ_0.
    n_steps : int
        Path steps.
    form, inertia : str
        Torque form and inertia reading of the torque chain (torque method).
    g : float
        Gravitational acceleration, m/s²: its component along d̂ slows the torque push.
    bend : ndarray, shape (C,), optional
        Bend of a shaped push, rad/m (:func:`lean_profile`); default 0, the lean held.
    """
    p0 = np.asarray(pelvis0, dtype=float)
    c, dim = p0.shape
    d = np.asarray(d, dtype=float)
    lean = np.broadcast_to(np.asarray(lean, dtype=float), (c,))
    n = int(n_steps)
    s_to = model.extension_distance(p0, d)                          # (C,)
    h = np.maximum(1e-4 * s_to, 1e-7)
    u = np.linspace(0.0, 1.0, n)
    s = s_to[:, None] * u[None, :]                                   # (C, n)
    s_all = np.concatenate([s, (s_to - h)[:, None], (s_to + h)[:, None]], axis=1)
    pts = p0[:, None, :] + s_all[..., None] * d[:, None, :]         # (C, n+2, dim)
    m = n + 2
    b = np.zeros(c) if bend is None else np.broadcast_to(np.asarray(bend, float), (c,))
    extra, slope = lean_profile(s_all, s_to, b)
    leans = lean[:, None] + extra                                    # (C, n+2)
    q, rot, reached = model.plant(pts.reshape(-1, dim), leans.reshape(-1))
    flat = pts.reshape(-1, dim)
    kin, seg = model.kinematics(q, flat, rot)                        # seg (C m, n_joints, dim)
    com = np.einsum("bnd,n->bd", seg, model.masses / model.mass).reshape(c, m, dim)
    q = q.reshape(c, m, -1)
    reached = reached.reshape(c, m)[:, :n + 1].all(axis=1) & (s_to > 1e-6)
    vi = np.zeros((c, dim)) if v_initial is None else np.broadcast_to(v_initial, (c, dim))
    s0dot = np.maximum(np.sum(vi * d, axis=-1), 0.0)
    gpar = -float(g) * d[:, 1]
    am = np.zeros((c, n, dim))
    if method == "torque":
        rot_b = rot.reshape((c, m) + rot.shape[1:])[:, :n].reshape((c * n,) + rot.shape[1:])
        def first(a):
            return a.reshape((c, m) + a.shape[1:])[:, :n].reshape((c * n,) + a.shape[1:])

        seg_b = first(seg)
        kin_b = type(kin)(*(first(a) for a in kin))
        am = model.muscle_acceleration(q[:, :n].reshape(c * n, -1), pts[:, :n].reshape(-1, dim),
                                       rot_b, form=form, inertia=inertia, kin=kin_b,
                                       seg=seg_b).reshape(c, n, dim)
        acc = np.linalg.norm(am, axis=-1) + gpar[:, None]
        ds = np.diff(s, axis=1)
        work = np.concatenate([np.zeros((c, 1)), np.cumsum(0.5 * (acc[:, 1:] + acc[:, :-1]) * ds,
                                                           axis=1)], axis=1)
        v2 = s0dot[:, None] ** 2 + 2.0 * work
        stalled = np.any(v2[:, 1:] <= 0.0, axis=1)
        speed = np.sqrt(np.maximum(v2, 0.0))
    elif method == "energy":
        if takeoff_speed is None:
            raise JumpLabError("the energy thrust needs takeoff_speed")
        vt = np.broadcast_to(np.asarray(takeoff_speed, dtype=float), (c,))
        a = (vt**2 - s0dot**2) / (2.0 * np.maximum(s_to, 1e-9))
        acc = np.repeat(a[:, None], n, axis=1)
        v2 = s0dot[:, None] ** 2 + 2.0 * a[:, None] * s
        stalled = (vt <= 0) | np.any(v2[:, 1:] <= 0.0, axis=1)
        speed = np.sqrt(np.maximum(v2, 0.0))
    else:
        raise JumpLabError(f"thrust method must be 'torque' or 'energy', got {method!r}")
    ds = np.diff(s, axis=1)
    denom = speed[:, 1:] + speed[:, :-1]
    dt = np.divide(2.0 * ds, denom, out=np.full_like(ds, np.inf), where=denom > 0)
    time = np.concatenate([np.zeros((c, 1)), np.cumsum(dt, axis=1)], axis=1)
    dcds = (com[:, n + 1] - com[:, n]) / (2.0 * h[:, None])
    v_to = dcds * speed[:, -1:]
    rates = (q[:, n + 1] - q[:, n]) / (2.0 * h[:, None]) * speed[:, -1:]
    ok = reached & ~stalled & np.all(np.isfinite(time), axis=1)
    return ThrustTable(s=s, pelvis=pts[:, :n], angles=q[:, :n], com=com[:, :n], accel=acc,
                       speed=speed, time=time, ok=ok, takeoff_com=com[:, n - 1],
                       takeoff_velocity=v_to, direction=d, lean=np.array(lean),
                       muscle_accel=am, bend=np.array(b), takeoff_rates=rates,
                       takeoff_lean=leans[:, n - 1],
                       takeoff_lean_rate=slope[:, n - 1] * speed[:, -1])


@dataclass(frozen=True)
class ThrustResult:
    """Result of stage 3.

    Attributes
    ----------
    method : str
    pelvis0 : ndarray, shape (dim,)
        Windup pelvis position the push starts from.
    lean : float
        Forward trunk lean held during the push, rad.
    direction : ndarray, shape (dim,)
        Thrust line direction.
    t_thrust : float
        Push duration, s.
    takeoff_com, takeoff_velocity : ndarray, shape (dim,)
        CoM and its velocity at takeoff (from the integration).
    wanted_velocity : ndarray, shape (dim,)
        Velocity that lands on the target from this takeoff point in the planned air time.
    residual : float
        |takeoff_velocity - wanted_velocity|, m/s.
    iterations : int
        Newton steps taken.
    converged : bool
    table : ThrustTable
        The integration of the final candidate (C = 1).
    history : list of float
        Residual after each Newton step.
    takeoff_speed : float
        ṡ at takeoff, m/s.
    bend : float
        Bend of the shaped push, rad/m (0: the lean is held; :func:`lean_profile`).
    """

    method: str
    pelvis0: np.ndarray
    lean: float
    direction: np.ndarray
    t_thrust: float
    takeoff_com: np.ndarray
    takeoff_velocity: np.ndarray
    wanted_velocity: np.ndarray
    residual: float
    iterations: int
    converged: bool
    table: ThrustTable
    history: list
    takeoff_speed: float
    bend: float = 0.0

    def leans_at(self, s) -> np.ndarray:
        """Trunk lean (rad) at path coordinates ``s`` (k,), shape (k,)."""
        extra, _ = lean_profile(np.asarray(s, dtype=float), self.table.s[0, -1], self.bend)
        return self.lean + extra

    def pose_at(self, model, times) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Pelvis (k, dim), angles (k, n_dof) and root rotations at push times (k,)."""
        tb = self.table
        t = np.clip(np.asarray(times, dtype=float), 0.0, float(tb.time[0, -1]))
        s = np.interp(t, tb.time[0], tb.s[0])
        p = self.pelvis0 + s[:, None] * self.direction
        q, rot, _ = model.plant(p, self.leans_at(s))
        return p, q, rot

    def state_at(self, model, times, h: float = 1e-6):
        """Pose and its velocities at push times (k,): the path coordinate s and its rate ṡ
        interpolated in the integration's table, the angles' dθ/ds by central differences of
        the planted poses at s ± ``h`` m. Returns (pelvis (k, dim), angles (k, n_dof), root
        rotation, pelvis velocity (k, dim), angle rates (k, n_dof), root rotation rate)."""
        tb = self.table
        t = np.clip(np.asarray(times, dtype=float), 0.0, float(tb.time[0, -1]))
        s = np.interp(t, tb.time[0], tb.s[0])
        sd = np.interp(t, tb.time[0], tb.speed[0])
        rows = np.concatenate([s, s - h, s + h])
        lean = self.leans_at(rows)
        p_all = self.pelvis0 + rows[:, None] * self.direction
        q_all, rot_all, _ = model.plant(p_all, lean)
        k = t.shape[0]
        p, q, rot = p_all[:k], q_all[:k], rot_all[:k]
        qd = (q_all[2 * k:] - q_all[k:2 * k]) / (2 * h) * sd[:, None]
        rd = (rot_all[2 * k:] - rot_all[k:2 * k]) / (2 * h) * (sd if rot.ndim == 1
                                                              else sd[:, None])
        return p, q, rot, sd[:, None] * self.direction, qd, rd

    @property
    def takeoff_state(self) -> tuple[np.ndarray, np.ndarray, float, float]:
        """(angles (n_dof,), angle rates (n_dof,) rad/s, trunk lean rad, lean rate rad/s) at
        takeoff."""
        tb = self.table
        return (tb.angles[0, -1], tb.takeoff_rates[0], float(tb.takeoff_lean[0]),
                float(tb.takeoff_lean_rate[0]))


def _unpack(model, x, dim, method, fixed):
    """Parameters -> (pelvis0, direction, takeoff_speed) for candidate rows x (C, dim)."""
    c = x.shape[0]
    if dim == 2:
        d = direction(x[:, 0])
    else:
        d = direction(x[:, 0], x[:, 1])
    p0 = np.repeat(fixed["pelvis0"][None], c, axis=0)
    vt = None
    if method == "torque":
        p0[:, 1] = x[:, -1]
    else:
        vt = x[:, -1]
    return p0, d, vt


def solve_thrust(model, path, pelvis0, lean, *, method: str = "torque", takeoff_speed=None,
                 max_iter: int = 10, tol: float = 1e-6, n_steps: int = N_STEPS,
                 form: str = "true", inertia: str = "supported", aim=None,
                 bend: float = 0.0, corrections: int | None = None) -> ThrustResult:
    """Newton on the thrust line (and depth or speed) so the simulated takeoff lands on target.

    Unknowns: elevation (and azimuth in 3D) of the thrust line, and the windup pelvis height
    (torque method) or the takeoff speed along the line (energy method). Residual: takeoff
    CoM velocity minus the velocity that reaches the touchdown CoM from the *simulated*
    takeoff point in the planned air time (``path.velocity_from``). Forward differences, the
    point and all its perturbations in one batched :func:`thrust_paths` call per step; the
    step is damped and the depth kept inside the balance prism, above a push of
    :data:`~.model.MIN_PUSH`. Stops when the residual is below ``tol`` (m/s) or after
    ``max_iter`` steps.

    With ``corrections = n`` the starting guess gets at most n Newton corrections: the loop
    evaluates at most n + 1 points (``max_iter`` is then n + 1) and keeps the best of them, so
    ``corrections=0`` is the seed's single open-loop pass, the push from the starting guess
    as it is (a stalled start still crouches deeper, which is feasibility, not aim).

    Parameters
    ----------
    model : RigModel
    path : PathEstimate
    pelvis0 : array_like, shape (dim,)
        Windup pelvis position (its height is the torque method's starting depth).
    lean : float
        Forward trunk lean, rad.
    takeoff_speed : float, optional
        Energy method: starting guess of the speed along the line at takeoff.
    aim : array_like, shape (dim,), optional
        Starting direction of the thrust line (default: the planned velocity's).
    bend : float
        Bend of a shaped push, rad/m (:func:`lean_profile`), held fixed.
    corrections : int, optional
        Newton corrections at most, >= 0 (default: up to ``max_iter`` steps).

    Raises
    ------
    JumpLabError
        A bad ``method`` or ``corrections``, or no feasible push.
    """
    if corrections is not None:
        if (isinstance(corrections, bool) or not isinstance(corrections, (int, np.integer))
                or corrections < 0):
            raise JumpLabError(f"corrections must be a whole number >= 0, got {corrections!r}")
        max_iter = int(corrections) + 1
    dim = model.dim
    p0 = np.asarray(pelvis0, dtype=float).copy()
    aim = path.v0 if aim is None else np.asarray(aim, dtype=float)
    e0, a0 = line_angles(aim)
    vi = path.v_initial
    if method == "torque":
        last = float(p0[1])
        lo, hi = model.crouch_low, model.extended_height - 0.02
        step_lim = 0.04
    elif method == "energy":
        last = float(takeoff_speed if takeoff_speed is not None else path.speed)
        lo, hi = 1e-3, 50.0
        step_lim = 0.5
    else:
        raise JumpLabError(f"method must be 'torque' or 'energy', got {method!r}")
    x = np.array([e0, last] if dim == 2 else [e0, a0, last], dtype=float)
    fixed = {"pelvis0": p0}
    hs = np.full(dim, 3e-5)
    if dim == 3 and a0 < 0:
        hs[1] = -hs[1]       # perturb the azimuth toward the jump's side: mirror-symmetric
    history: list[float] = []
    best = None

    def evaluate(rows):
        pp, dd, vt = _unpack(model, rows, dim, method, fixed)
        tb = thrust_paths(model, pp, np.full(rows.shape[0], lean), dd, method=method,
                          takeoff_speed=vt, v_initial=vi, n_steps=n_steps, form=form,
                          inertia=inertia, g=path.g, bend=np.full(rows.shape[0], bend))
        want = path.velocity_from(tb.takeoff_com)
        return tb, tb.takeoff_velocity - want

    def top(xr):
        # the torque method's shallowest crouch: a push of MIN_PUSH along the current line
        if method != "torque":
            return hi
        _, dd, _ = _unpack(model, xr[None], dim, method, fixed)
        return float(model.top_height(p0[None], dd)[0])

    it = 0
    good = None                      # last feasible parameters
    final = None                     # (table, residuals) of x when the loop stops on it
    for it in range(1, max_iter + 1):  # noqa: B007
        # forward differences: the point and one perturbation per unknown in one batch
        rows = np.repeat(x[None], 1 + dim, axis=0)
        rows[1:] += np.diag(hs)
        tb, res = evaluate(rows)
        f = res[0]
        err = float(np.linalg.norm(f)) if tb.ok[0] else np.inf
        history.append(err)
        if tb.ok[0] and (best is None or err < best[0]):
            best = (err, x.copy(), tb, res)
        if err < tol:
            final = (tb, res)
            break
        if not tb.ok[0]:
            if good is not None:
                x = 0.5 * (x + good)                       # backtrack toward feasibility
            elif method == "torque":
                x[-1] = max(x[-1] - 0.03, lo)              # stalled: crouch deeper
            else:
                x[-1] = x[-1] * 1.2 + 0.1
            continue
        good = x.copy()
        jac = np.zeros((dim, dim))
        back = [i for i in range(dim) if not tb.ok[1 + i]]
        for i in range(dim):
            if tb.ok[1 + i]:
                jac[:, i] = (res[1 + i] - f) / hs[i]
        if back:                                           # a limit ahead: step back instead
            rows_b = np.repeat(x[None], len(back), axis=0)
            for k, i in enumerate(back):
                rows_b[k, i] -= hs[i]
            tb_b, res_b = evaluate(rows_b)
            for k, i in enumerate(back):
                if tb_b.ok[k]:
                    jac[:, i] = (f - res_b[k]) / hs[i]
        try:
            dx = -np.linalg.solve(jac, f)
        except np.linalg.LinAlgError:
            dx = -np.linalg.lstsq(jac, f, rcond=None)[0]
        if not np.all(np.isfinite(dx)):
            dx = -np.linalg.lstsq(np.nan_to_num(jac), f, rcond=None)[0]
        scale = 1.0
        lim = np.array([0.3] * (dim - 1) + [step_lim])
        big = np.max(np.abs(dx) / lim)
        if big > 1:
            scale = 1.0 / big
        x = x + scale * dx
        x[-1] = min(max(x[-1], lo), top(x))
    if final is None and best is not None:
        x, final = best[1], (best[2], best[3])
    if final is None:
        final = evaluate(x[None])
    final_tb, final_res = _row(final[0], 0), final[1][:1]
    pp, dd, vt = _unpack(model, x[None], dim, method, fixed)
    if not final_tb.ok[0]:
        raise JumpLabError(
            f"the {method} thrust found no feasible push for this target (residual "
            f"{history[-1] if history else float('nan'):.3g} m/s after {it} steps)"
        )
    want = path.velocity_from(final_tb.takeoff_com)[0]
    err = float(np.linalg.norm(final_res[0]))
    return ThrustResult(
        method=method, pelvis0=pp[0], lean=float(lean), direction=dd[0],
        t_thrust=float(final_tb.time[0, -1]), takeoff_com=final_tb.takeoff_com[0],
        takeoff_velocity=final_tb.takeoff_velocity[0], wanted_velocity=want, residual=err,
        iterations=it, converged=err < tol, table=final_tb,
        history=history, takeoff_speed=float(final_tb.speed[0, -1]), bend=float(bend),
    )


def _row(tb: ThrustTable, i: int) -> ThrustTable:
    return ThrustTable(**{k: (v[i:i + 1] if isinstance(v, np.ndarray) else v)
                          for k, v in tb.__dict__.items()})
