"""Foundation benchmark: FK + CoM throughput, batched CCD against ikpy, import time.

Rows:

- FK + CoM for 10,000 random poses of the 2D and 3D humanoids (poses per second);
- batched CCD on the leg, many reachable targets in one call: the 2D leg (hip-knee-ankle
  and hip-knee-ankle-toe) and the 3D leg (3-dof hip + knee), at two tolerances;
- ikpy (a scipy least-squares solver, a benchmark-only extra) solving the same 2D and 3D
  chains one target at a time from the same start: once with its default tolerance, and
  once with the loosest of its ``tol`` settings whose every residual is within CCD's
  tolerance, so the speed ratio compares the two at equal residual;
- ``import jumplab`` cost on top of ``import numpy, sympy, matplotlib``, timed in fresh
  subprocesses (median of several).

Goals (issue 2): batched CCD >= 100,000 leg solves/s on one core (for the 2-bone leg at
tol 1e-4 m, inside the issue's 1 mm) and >= 100x ikpy's rate at equal residual; ``import
jumplab`` adds <= 0.3 s. The ``goal`` column says for each row whether it is met.
"""

from __future__ import annotations

import statistics
import subprocess
import sys
import time
import warnings

import numpy as np

from benchmarks.table import format_table

CCD_GOAL = 1e5  # leg solves per second
RATIO_GOAL = 100.0  # CCD / ikpy
IMPORT_GOAL = 0.3  # s added by import jumplab


def _median_time(fn, repeats: int) -> float:
    times = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return statistics.median(times)


def _verdict(value: float, goal: float, at_least: bool = True) -> str:
    ok = value >= goal if at_least else value <= goal
    return f"{'>=' if at_least else '<='} {goal:g}: {'met' if ok else 'NOT met'}"


def _targets(rig, n: int, seed: int = 0) -> np.ndarray:
    """Reachable leg targets in the hip's sagittal plane, 55-97 % of the leg's length."""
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


def _leg_dofs(rig) -> list[str]:
    hip = rig.joint("hip_l")
    return [f"hip_l.{lab}" for lab in hip.dof_labels[: hip.n_dof]] + ["knee_l.flex"]


def _ikpy_chain(rig, l1: float, l2: float):
    """The rig's left leg (hip dofs at one point, then the knee) as an ikpy chain."""
    from ikpy.chain import Chain
    from ikpy.link import OriginLink, URDFLink

    names = _leg_dofs(rig)
    links = [OriginLink()]
    for name in names:
        d = rig.dof_index(name)
        offset = [0.0, -l1, 0.0] if name.startswith("knee") else [0.0, 0.0, 0.0]
        links.append(URDFLink(name, origin_translation=offset, origin_orientation=[0, 0, 0],
                              rotation=[float(x) for x in rig.axes[d]],
                              bounds=tuple(float(x) for x in rig.limits[d])))
    links.append(URDFLink("ankle", origin_translation=[0, -l2, 0],
                          origin_orientation=[0, 0, 0], joint_type="fixed"))
    mask = [False] + [True] * len(names) + [False]
    return Chain(links, active_links_mask=mask), names


def _ikpy_solve(chain, names, rel: np.ndarray, tol: float | None) -> tuple[float, np.ndarray]:
    """Solve every target of ``rel (n, dim)`` (relative to the hip) one call at a time from
    the CCD start (flexions 0.3 rad); returns (solves/s, residuals (n,))."""
    start = [0.0] + [0.3 if n.endswith("flex") else 0.0 for n in names] + [0.0]
    kw = {} if tol is None else {"tol": tol}
    residuals = []
    t0 = time.perf_counter()
    for p in rel:
        tgt = [float(p[0]), float(p[1]), float(p[2]) if len(p) > 2 else 0.0]
        sol = chain.inverse_kinematics(tgt, initial_position=start, **kw)
        residuals.append(float(np.linalg.norm(chain.forward_kinematics(sol)[:3, 3] - tgt)))
    return len(rel) / (time.perf_counter() - t0), np.array(residuals)


def _import_time(code: str, repeats: int) -> float:
    prog = ("import time; t0 = time.perf_counter(); " + code +
            "; print(time.perf_counter() - t0)")
    times = []
    for _ in range(repeats):
        out = subprocess.run([sys.executable, "-c", prog], capture_output=True, text=True,
                             check=True)
        times.append(float(out.stdout.strip().splitlines()[-1]))
    return statistics.median(times)


def _ccd_rows(rig, targets, n_t, repeats, rows, label, cases):
    """Time batched CCD for ``cases [(bones, tol, goal?)]``; returns {tol: rate} for 2 bones."""
    from jumplab import ik

    rates = {}
    toe = np.array(rig.joint("toe_l").offset)
    for bones, tol, goal in cases:
        chain = ik.leg_chain(rig, bones=bones)
        tg = targets if bones == 2 else targets + toe
        ik.ccd(rig, chain, tg[:10], tol=tol)
        holder = {}

        def solve(chain=chain, tg=tg, tol=tol, holder=holder):
            holder["res"] = ik.ccd(rig, chain, tg, tol=tol, max_iter=500)

        t = _median_time(solve, repeats)
        res = holder["res"]
        rate = n_t / t
        if bones == 2:
            rates[tol] = rate
        what = f"{bones}-bone {label}" if rig.dim == 2 else label
        rows.append([f"batched CCD, {what}, tol {tol:g} m", f"{n_t} targets", rate,
                     "solves/s",
                     f"median {np.median(res.residual):.1e}, max {res.residual.max():.1e}, "
                     f"reached {res.reached.mean():.1%}",
                     _verdict(rate, CCD_GOAL) if goal else "- (goal row: tol 1e-4)"])
    return rates


def _ikpy_rows(rig, targets, l1, l2, n_ik, rows, ccd_rates, label):
    """ikpy on the same chain: default tolerance, then matched to each CCD tolerance."""
    hip = rig.fk().positions[rig.index("hip_l")]
    rel = targets[:n_ik] - hip
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        chain, names = _ikpy_chain(rig, l1, l2)
        rate, res = _ikpy_solve(chain, names, rel, None)
        rows.append([f"ikpy, {label}, default tol, one target per call", f"{n_ik} targets",
                     rate, "solves/s", f"median {np.median(res):.1e}, max {res.max():.1e}",
                     "-"])
        runs = {None: (rate, res)}
        for ccd_tol, ccd_rate in sorted(ccd_rates.items(), reverse=True):
            # the loosest ikpy tolerance whose every residual is within CCD's tolerance
            for tol in (1e-3, 1e-4, 1e-5, 1e-6, 1e-7, 1e-8, 1e-9, None):
                if tol not in runs:
                    runs[tol] = _ikpy_solve(chain, names, rel, tol)
                rate, res = runs[tol]
                if res.max() <= ccd_tol:
                    break
            tag = "default" if tol is None else f"{tol:g}"
            rows.append([f"ikpy, {label}, tol={tag} (all residuals <= {ccd_tol:g} m)",
                         f"{n_ik} targets", rate, "solves/s",
                         f"median {np.median(res):.1e}, max {res.max():.1e}", "-"])
            ratio = ccd_rate / rate
            rows.append([f"CCD / ikpy speed, {label}, residual <= {ccd_tol:g} m", "", ratio,
                         "x", "", _verdict(ratio, RATIO_GOAL)])


def run(quick: bool = False) -> str:
    import jumplab as jl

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
                     "poses/s", "-", "- (none set)"])

    n_t = 5_000 if quick else 50_000
    n_ik = 20 if quick else 200
    ccd_repeats = max(1, repeats // 2)
    rig2 = jl.humanoid_2d()
    t2, (l1, l2) = _targets(rig2, n_t)
    rates2 = _ccd_rows(rig2, t2, n_t, ccd_repeats, rows, "2D leg",
                       [(2, 1e-4, True), (2, 1e-6, False), (3, 1e-4, False)])
    rig3 = jl.humanoid_3d()
    t3, (m1, m2) = _targets(rig3, n_t)
    rates3 = _ccd_rows(rig3, t3, n_t, ccd_repeats, rows, "3D leg (hip 3 dofs + knee)",
                       [(2, 1e-4, True), (2, 1e-6, False)])
    _ikpy_rows(rig2, t2, l1, l2, n_ik, rows, rates2, "2D leg (hip + knee)")
    _ikpy_rows(rig3, t3, m1, m2, n_ik, rows, rates3, "3D leg (hip 3 dofs + knee)")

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
    extra = statistics.median(added)
    rows.append(["import numpy + sympy + matplotlib", f"median of {rep}", base, "s", "", "-"])
    rows.append(["... then import jumplab (added)", f"median of {rep} pairs", extra, "s", "",
                 _verdict(extra, IMPORT_GOAL, at_least=False)])
    rows.append(["import jumplab alone", f"median of {rep}", alone, "s", "", "-"])
    return format_table(["measure", "size", "value", "unit", "residual", "goal"], rows)


if __name__ == "__main__":
    print(run(quick="--quick" in sys.argv))
