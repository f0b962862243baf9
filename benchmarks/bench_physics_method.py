"""The physics method (``plan_jump(..., method="physics")``): landing, balance, physics check,
energy ledger, ground force and planning time over targets across the reachable range.

Targets: seeded uniform draws of the distance on the flat floor (y = 0: the engine has no
platforms), from the start to 95 % of the farthest point the method plans
(:func:`jumplab.controller.engine_plan.farthest_physics`), 200 (8 with ``--quick``). In 3D
(:mod:`benchmarks.bench_physics_method_3d`) each target also has a seeded uniform direction
on the floor, and the character faces it (``face_target=True``).
Each plan is timed warm (the rig's engine model, reach and command table built once before).
``check_physics`` is run with the engine's friction coefficient
(:data:`jumplab.physics.mjcf.DEFAULT_FRICTION`): the motion is the engine's, and its feet may
use that much friction.

The peak ground force is given for the push (from SETTLE after the start, when the feet have
settled on the floor, to takeoff), for the landing, and for the whole run (the Simulation's
``peak_grf_bw``, which includes the first contact's spike), each from the engine's steps
(impact spikes one or two steps wide, set by the contact's stiffness, included) and from the
frames (``Simulation.grf``, the force averaged over about a frame, as a force plate at the
frame rate reads it).
The end of the run (``SETTLE_TIME`` after the touchdown) is judged three ways: balanced (up,
the CoM over the feet touching), fallen (a body part down at any frame) or neither (up, the
CoM outside the feet: still moving, a fall or a recovery the run does not see), and balanced
with the CoM slower than :data:`AT_REST`.
How far below the floor the character's lowest joint or limb tip goes
(``Simulation.floor_depth``) is given over the run and at its end: the feet meet the floor
through their heel and toe-tip spheres alone, so a foot that folds at the ball puts the
ball's joint below the floor (a contact sphere sinks only millimetres into the soft contact).
Human reference for the peak ground force: about 2-3 body weights in a standing jump's push
(Linthorne 2001, Am. J. Phys. 69, 1198), and several body weights more in a stiff landing.
"""

from __future__ import annotations

import time

import numpy as np

import jumplab as jl
from benchmarks.table import format_table
from jumplab.controller import engine_plan as ep
from jumplab.physics.mjcf import DEFAULT_FRICTION

#: The engine's first contact (the feet settling on the floor from rest) is left out of the
#: push's peak force, s.
SETTLE = 0.05
#: CoM speed (m/s) below which the body counts as at rest at the end of the run.
AT_REST = 0.1


def _targets(rig, n: int, seed: int = 0) -> list[np.ndarray]:
    rng = np.random.default_rng(seed)
    out = []
    ahead = np.zeros(rig.dim)
    ahead[0] = 3.0
    far = ep.farthest_physics(rig, ahead)
    for _ in range(n):
        x = float(rng.uniform(0.0, 0.95 * max(far[0], 0.0)))
        if rig.dim == 2:
            out.append(np.array([x, 0.0]))
        else:
            psi = float(rng.uniform(-np.pi, np.pi))
            out.append(np.array([x * np.cos(psi), 0.0, -x * np.sin(psi)]))
    return out


def _where(tgt) -> str:
    return "(" + ", ".join(f"{float(c):.3f}" for c in tgt) + ")"


def _pct(a, q) -> float:
    return float(np.percentile(a, q)) if len(a) else float("nan")


def run(quick: bool = False) -> str:
    return measure(jl.humanoid_2d(), quick)


def measure(rig, quick: bool = False) -> str:
    """The table for ``rig`` (2D or 3D)."""
    n = 8 if quick else 200
    targets = _targets(rig, n)
    face = rig.dim == 3
    warm = np.zeros(rig.dim)
    warm[0] = 0.3
    ep.plan_physics(rig, warm)                          # warm: model, reach, command table
    rows = []
    err, bal, ok, resid, peak, times, fell, push, land = [], [], [], [], [], [], [], [], []
    push_f, land_f, still, stepped, tries, sink, sink_end = [], [], [], [], [], [], []
    steps = []                       # each plan's EngineSteps
    refused = 0
    for tgt in targets:
        t0 = time.perf_counter()
        try:
            jump = jl.plan_jump(rig, tgt, method="physics", face_target=face)
        except jl.JumpLabError as exc:
            refused += 1
            rows.append([_where(tgt), "refused", str(exc)[:160], "", "", "", ""])
            continue
        times.append(time.perf_counter() - t0)
        sim = jump.options["simulation"]
        rep = jl.check_physics(jump.motion, mu=DEFAULT_FRICTION)
        err.append(jump.landing_error)
        bal.append(jump.balanced)
        fell.append(sim.fell)
        stepped.append(jump.landed.step != 0)
        tries.append(int(jump.options["windup_tries"]))
        steps.append(jump.options["engine_steps"])
        still.append(float(np.linalg.norm(sim.motion.com_velocity[-1])) < AT_REST)
        ok.append(rep.ok)
        depth = sim.floor_depth
        sink.append(float(depth.max()))
        sink_end.append(float(depth[-1]))
        resid.append(sim.energy.relative_residual)
        peak.append(sim.peak_grf_bw)
        k0 = int(round(SETTLE / sim.timestep))
        k_off = int(round(jump.t_takeoff / sim.timestep))
        k_td = int(round(jump.t_touchdown / sim.timestep))
        weight = rig.mass * 9.81
        push.append(float(sim.step_grf[k0:k_off, 1].max() / weight))
        land.append(float(sim.step_grf[k_td:, 1].max() / weight))
        # the same over the frames (the force averaged over about a frame: no impact spikes)
        fr = sim.motion.times
        f_off, f_td = np.searchsorted(fr, jump.t_takeoff), np.searchsorted(fr, jump.t_touchdown)
        f0 = np.searchsorted(fr, SETTLE)
        push_f.append(float(sim.grf[f0:max(f_off, f0 + 1), 1].max() / weight))
        land_f.append(float(sim.grf[f_td:, 1].max() / weight) if f_td < fr.size else np.nan)
        if quick:
            rows.append([_where(tgt), f"{jump.landing_error * 100:.1f}",
                         str(jump.balanced), str(rep.ok), f"{sim.energy.relative_residual:.3f}",
                         f"{push[-1]:.1f} / {land[-1]:.1f}", f"{times[-1]:.2f}"])
    err_cm = np.array(err) * 100
    med = float(np.median(times)) if times else float("nan")
    total = np.array([s.total for s in steps], float) / 1e3
    med_k = _pct(total, 50)
    by_part = " / ".join(f"{_pct([getattr(s, f) / 1e3 for s in steps], 50):.0f}"
                         for f in ("aim", "choice", "feedback", "official"))
    summary = [
        ["landing error p95 (cm)", _pct(err_cm, 95), "<= 3" if rig.dim == 2 else "<= 5"],
        ["landing error max (cm)", float(err_cm.max()) if err else float("nan"),
         "<= 10" if rig.dim == 2 else ""],
        ["landing error median (cm)", _pct(err_cm, 50), ""],
        ["ends standing balanced (%)", 100.0 * float(np.mean(bal)) if bal else float("nan"),
         ">= 95"],
        ["fell (%)", 100.0 * float(np.mean(fell)) if fell else float("nan"), ""],
        ["neither: up, but the CoM outside the feet at the end (%)",
         100.0 * float(np.mean(~np.array(bal) & ~np.array(fell))) if bal else float("nan"),
         ""],
        [f"balanced and at rest (CoM slower than {AT_REST:g} m/s) at the end (%)",
         100.0 * float(np.mean(np.array(bal) & np.array(still))) if bal else float("nan"),
         ""],
        ["landed with a recovery step (%)",
         100.0 * float(np.mean(stepped)) if stepped else float("nan"), ""],
        ["balanced of those that stepped (%)",
         100.0 * float(np.mean(np.array(bal)[np.array(stepped, bool)]))
         if any(stepped) else float("nan"), ""],
        ["crouches tried: 1 / 2 / 3 or more (% of jumps)",
         " / ".join(f"{100.0 * float(np.mean(np.minimum(tries, 3) == k)):.1f}" for k in (1, 2, 3))
         if tries else "", f"at most {ep.WINDUP_TRIES}"],
        ["check_physics ok (%)", 100.0 * float(np.mean(ok)) if ok else float("nan"), "100"],
        ["energy residual max (of the largest term or peak kinetic energy)",
         float(np.max(resid)) if resid else float("nan"), "small"],
        ["lowest point below the floor over the run, median / max (cm)",
         f"{100 * _pct(sink, 50):.2f} / {100 * max(sink, default=np.nan):.2f}",
         "spheres: millimetres"],
        ["the same at the end of the run, median / max (cm)",
         f"{100 * _pct(sink_end, 50):.2f} / {100 * max(sink_end, default=np.nan):.2f}", ""],
        ["peak ground force in the push, median (body weights)", _pct(push, 50),
         "people about 2-3"],
        ["peak ground force of the landing, median (body weights)", _pct(land, 50), ""],
        ["the same over the frames, push / landing, median (body weights)",
         f"{_pct(push_f, 50):.2f} / {_pct(land_f, 50):.2f}", "without impact spikes"],
        ["peak ground force of the whole run, median (body weights)", _pct(peak, 50),
         "incl. the first contact"],
        ["planning time median (s)", med, "<= 1" if rig.dim == 2 else "<= 3"],
        ["planning time p95 (s)", _pct(times, 95), f"<= {2 * med:.2f} (2x median)"],
        ["engine steps per plan, median / p95 (thousands; the machine's speed aside)",
         f"{med_k:.0f} / {_pct(total, 95):.0f} ({_pct(total, 95) / med_k:.2f}x)",
         "p95 <= 2x median"],
        ["each part's median: aim / landing choice / feedback / official runs (thousands)",
         by_part, ""],
        ["plans above 2x the median's steps (%)",
         100.0 * float(np.mean(total > 2 * med_k)) if steps else float("nan"), "<= 5"],
        ["targets planned / refused", f"{len(err)} / {refused}", f"{n} drawn"],
    ]
    out = (f"{rig.dim}D, {rig.name}, targets up to 95 % of the physics method's reach"
           + (" in every direction, facing the target" if face else "") + "\n\n")
    out += format_table(["measure", "value", "goal"], summary)
    if not quick:           # the full run lists only the refused targets, and why
        rows = [r for r in rows if r[1] == "refused"]
    if rows:
        out += "\n\n" + format_table(["target", "error cm", "balanced", "check", "ledger",
                                      "peak BW push / landing", "time s"], rows)
    return out
