"""The physics method (``plan_jump(..., method="physics")``): landing, balance, physics check,
energy ledger, ground force and planning time over targets across the reachable range.

Targets: seeded uniform draws of the distance on the flat floor (y = 0: the engine has no
platforms), from the start to 95 % of the farthest point the method plans
(:func:`jumplab.controller.engine_plan.farthest_physics`), 200 in 2D (8 with ``--quick``).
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
    far = ep.farthest_physics(rig, np.array([3.0, 0.0]))
    for _ in range(n):
        y = 0.0
        x = float(rng.uniform(0.0, 0.95 * max(far[0], 0.0)))
        out.append(np.array([x, y]))
    return out


def _pct(a, q) -> float:
    return float(np.percentile(a, q)) if len(a) else float("nan")


def run(quick: bool = False) -> str:
    rig = jl.humanoid_2d()
    n = 8 if quick else 200
    targets = _targets(rig, n)
    ep.plan_physics(rig, (0.3, 0.0))                    # warm: model, reach, command table
    rows = []
    err, bal, ok, resid, peak, times, fell, push, land = [], [], [], [], [], [], [], [], []
    push_f, land_f, still = [], [], []
    refused = 0
    for tgt in targets:
        t0 = time.perf_counter()
        try:
            jump = jl.plan_jump(rig, tgt, method="physics")
        except jl.JumpLabError as exc:
            refused += 1
            rows.append([f"({tgt[0]:.3f}, {tgt[1]:.2f})", "refused", str(exc)[:160], "", "", "",
                         ""])
            continue
        times.append(time.perf_counter() - t0)
        sim = jump.options["simulation"]
        rep = jl.check_physics(jump.motion, mu=DEFAULT_FRICTION)
        err.append(jump.landing_error)
        bal.append(jump.balanced)
        fell.append(sim.fell)
        still.append(float(np.linalg.norm(sim.motion.com_velocity[-1])) < AT_REST)
        ok.append(rep.ok)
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
            rows.append([f"({tgt[0]:.2f}, {tgt[1]:.2f})", f"{jump.landing_error * 100:.1f}",
                         str(jump.balanced), str(rep.ok), f"{sim.energy.relative_residual:.3f}",
                         f"{push[-1]:.1f} / {land[-1]:.1f}", f"{times[-1]:.2f}"])
    err_cm = np.array(err) * 100
    med = float(np.median(times)) if times else float("nan")
    summary = [
        ["landing error p95 (cm)", _pct(err_cm, 95), "<= 3"],
        ["landing error max (cm)", float(err_cm.max()) if err else float("nan"), "<= 10"],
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
        ["check_physics ok (%)", 100.0 * float(np.mean(ok)) if ok else float("nan"), "100"],
        ["energy residual max (of the largest term or peak kinetic energy)",
         float(np.max(resid)) if resid else float("nan"), "small"],
        ["peak ground force in the push, median (body weights)", _pct(push, 50),
         "people about 2-3"],
        ["peak ground force of the landing, median (body weights)", _pct(land, 50), ""],
        ["the same over the frames, push / landing, median (body weights)",
         f"{_pct(push_f, 50):.2f} / {_pct(land_f, 50):.2f}", "without impact spikes"],
        ["peak ground force of the whole run, median (body weights)", _pct(peak, 50),
         "incl. the first contact"],
        ["planning time median (s)", med, "<= 1"],
        ["planning time p95 (s)", _pct(times, 95), f"<= {2 * med:.2f} (2x median)"],
        ["targets planned / refused", f"{len(err)} / {refused}", f"{n} drawn"],
    ]
    out = "2D, humanoid_2d, targets up to 95 % of the physics method's reach\n\n"
    out += format_table(["measure", "value", "goal"], summary)
    if not quick:           # the full run lists only the refused targets, and why
        rows = [r for r in rows if r[1] == "refused"]
    if rows:
        out += "\n\n" + format_table(["target", "error cm", "balanced", "check", "ledger",
                                      "peak BW push / landing", "time s"], rows)
    return out
