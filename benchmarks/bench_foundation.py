"""Foundation benchmark: FK + CoM throughput, batched CCD against ikpy, import time.

Rows:

- FK + CoM for 10,000 random poses of the 2D and 3D humanoids (poses per second);
- batched CCD on the 2D leg chain (hip-knee-ankle and hip-knee-ankle-toe), many reachable
  targets in one call, at two tolerances; beside it ikpy (a scipy least-squares solver)
  solving the same 2-bone chain one target at a time from the same start, with the residual
  each reaches (ikpy's default optimiser goes far below CCD's tolerance);
- ``import jumplab`` cost on top of ``import numpy, sympy, matplotlib``, timed in fresh
  subprocesses (median of several).

Goals: batched CCD >= 100,000 leg solves/s on one core and >= 100x ikpy's rate; ``import
jumplab`` adds <= 0.3 s.
"""

from __future__ import annotations

import statistics
import subprocess
import sys
import time

import numpy as np

from benchmarks.table import format_table


def _median_time(fn, repeats: int) -> float:
    times = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return statistics.median(times)


def _targets(rig, n: int, seed: int = 0) -> np.ndarray:
    rng = np.random.default_rng(seed)
    leg = rig.leg("l")
    l1 = float(np.linalg.norm(rig.joint(leg.knee).offset))
    l2 = float(np.linalg.norm(rig.joint(leg.ankle).offset))
    r = rng.uniform(0.55, 0.97, n) * (l1 + l2)
    a = rng.uniform(-0.6, 0.9, n)
    hip = rig.fk().positions[rig.index(leg.hip)]
    rel = np.zeros((n, rig.dim))
    rel[:, 0], rel[:, 1] = r * np.sin(a), -r * np.cos(a)
    return hip + rel, (l1, l2)


def _ikpy_chain(rig, l1: float, l2: float):
    from ikpy.chain import Chain
    from ikpy.link import OriginLink, URDFLink

    lim_h = rig.limits[rig.dof_index("hip_l")]
    lim_k = rig.limits[rig.dof_index("knee_l")]
    links = [
        OriginLink(),
        URDFLink("hip", origin_translation=[0, 0, 0], origin_orientation=[0, 0, 0],
                 rotation=[0, 0, 1], bounds=tuple(lim_h)),
        URDFLink("knee", origin_translation=[0, -l1, 0], origin_orientation=[0, 0, 0],
                 rotation=[0, 0, -1], bounds=tuple(lim_k)),
        URDFLink("ankle", origin_translation=[0, -l2, 0], origin_orientation=[0, 0, 0],
                 joint_type="fixed"),
    ]
    return Chain(links, active_links_mask=[False, True, True, False])


def _import_time(code: str, repeats: int) -> float:
    prog = ("import time; t0 = time.perf_counter(); " + code +
            "; print(time.perf_counter() - t0)")
    times = []
    for _ in range(repeats):
        out = subprocess.run([sys.executable, "-c", prog], capture_output=True, text=True,
                             check=True)
        times.append(float(out.stdout.strip().splitlines()[-1]))
    return statistics.median(times)


def run(quick: bool = False) -> str:
    import warnings

    import jumplab as jl
    from jumplab import ik

    rows: list[list[object]] = []
    repeats = 3 if quick else 7
    n_poses = 10_000
    for rig in (jl.humanoid_2d(), jl.humanoid_3d()):
        rng = np.random.default_rng(1)
        q = rng.uniform(rig.limits[:, 0], rig.limits[:, 1], (n_poses, rig.n_dof))
        rig.fk(q[:2])
        rig.com(q[:2])

        def fk_com(rig=rig, q=q):
            rig.fk(q)
            rig.com(q)

        t = _median_time(fk_com, repeats)
        rows.append([f"FK + CoM, {rig.dim}D humanoid", f"{n_poses} poses", n_poses / t,
                     "poses/s", "-", "goal >= 1e5 (2D)"])

    rig = jl.humanoid_2d()
    n_t = 5_000 if quick else 50_000
    targets, (l1, l2) = _targets(rig, n_t)
    toe = np.array(rig.joint("toe_l").offset)
    ccd_rates = {}
    for bones, tol in ((2, 1e-4), (2, 1e-6), (3, 1e-4)):
        chain = ik.leg_chain(rig, bones=bones)
        tg = targets if bones == 2 else targets + toe
        ik.ccd(rig, chain, tg[:10], tol=tol)
        holder = {}

        def solve(chain=chain, tg=tg, tol=tol, holder=holder):
            holder["res"] = ik.ccd(rig, chain, tg, tol=tol, max_iter=500)

        t = _median_time(solve, max(1, repeats // 2))
        res = holder["res"]
        rate = n_t / t
        ccd_rates[(bones, tol)] = rate
        rows.append([f"batched CCD, {bones}-bone 2D leg, tol {tol:g} m", f"{n_t} targets",
                     rate, "solves/s",
                     f"median {np.median(res.residual):.1e}, reached {res.reached.mean():.1%}",
                     "goal >= 1e5" if (bones, tol) == (2, 1e-4) else ""])

    rig3 = jl.humanoid_3d()
    t3, _ = _targets(rig3, n_t)
    ik.ccd(rig3, ik.leg_chain(rig3), t3[:10])
    holder3 = {}

    def solve3():
        holder3["res"] = ik.ccd(rig3, ik.leg_chain(rig3), t3, tol=1e-4, max_iter=500)

    t = _median_time(solve3, max(1, repeats // 2))
    res = holder3["res"]
    rows.append(["batched CCD, 3D leg (hip 3 dofs + knee), tol 0.0001 m", f"{n_t} targets",
                 n_t / t, "solves/s",
                 f"median {np.median(res.residual):.1e}, reached {res.reached.mean():.1%}", ""])

    n_ik = 20 if quick else 200
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        chain = _ikpy_chain(rig, l1, l2)
        hip = rig.fk().positions[rig.index("hip_l")]
        rel = targets[:n_ik] - hip
        residuals = []
        t0 = time.perf_counter()
        for p in rel:
            tgt = [p[0], p[1], 0.0]
            sol = chain.inverse_kinematics(tgt, initial_position=[0.0, 0.3, 0.3, 0.0])
            end = chain.forward_kinematics(sol)[:3, 3]
            residuals.append(float(np.linalg.norm(end - tgt)))
        t_ikpy = time.perf_counter() - t0
    ikpy_rate = n_ik / t_ikpy
    rows.append(["ikpy, 2-bone chain, one target per call", f"{n_ik} targets", ikpy_rate,
                 "solves/s", f"median {np.median(residuals):.1e}, max {max(residuals):.1e}",
                 ""])
    for key in ((2, 1e-4), (2, 1e-6)):
        ratio = ccd_rates[key] / ikpy_rate
        rows.append([f"CCD / ikpy speed, tol {key[1]:g} m", "", ratio, "x", "",
                     "goal >= 100"])

    rep = 3 if quick else 9
    # interleave the two runs so a busy machine slows both alike; median of the differences
    bases, added = [], []
    for _ in range(rep):
        b = _import_time("import numpy, sympy, matplotlib", 1)
        both = _import_time("import numpy, sympy, matplotlib; import jumplab", 1)
        bases.append(b)
        added.append(both - b)
    base = statistics.median(bases)
    alone = _import_time("import jumplab", rep)
    rows.append(["import numpy + sympy + matplotlib", f"median of {rep}", base, "s", "", ""])
    rows.append(["... then import jumplab (added)", f"median of {rep} pairs",
                 statistics.median(added), "s", "", "goal <= 0.3"])
    rows.append(["import jumplab alone", f"median of {rep}", alone, "s", "", ""])
    return format_table(["measure", "size", "value", "unit", "residual", "goal"], rows)


if __name__ == "__main__":
    print(run(quick="--quick" in sys.argv))
