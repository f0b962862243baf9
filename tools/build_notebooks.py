"""Write the workbook's numbered notebooks and their solution notebooks.

Usage: ``python tools/build_notebooks.py [NN ...]`` (all notebooks when no number is given).

Each notebook is described here as a list of Markdown and code cells, so the notebooks can be
regenerated and reviewed as Python. Notebooks are written with their outputs stripped (nbval
executes them afresh). A student notebook leaves every exercise answer as ``...``, which the
self-check reports as "not answered yet"; its solutions notebook in ``notebooks/solutions/``
fills in the answers and asserts that the checks pass.
"""

# ruff: noqa: E501  (notebook cell sources below keep their natural line length)
from __future__ import annotations

import sys
import textwrap
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

import nbformat
from nbformat.v4 import new_code_cell, new_markdown_cell, new_notebook

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from jumplab.exercises import exercise as _exercise  # noqa: E402

NOTEBOOKS_DIR = ROOT / "notebooks"
SOLUTIONS_DIR = NOTEBOOKS_DIR / "solutions"

#: number -> (file stem, title); the order of the workbook.
ORDER: dict[int, tuple[str, str]] = {
    0: ("00-start-here", "Start here: a jump in five stages"),
    1: ("01-skeleton", "The skeleton"),
    2: ("02-muscles-as-springs", "Muscles as springs"),
    3: ("03-torque-and-motion", "Torque and motion"),
    4: ("04-path-estimation", "Path estimation"),
    5: ("05-windup", "The windup: IK, balance, sampling and PD control"),
    6: ("06-torque-jump", "The torque-based jump"),
    7: ("07-energy-jump", "The energy-based jump"),
    8: ("08-torque-vs-energy", "Torque against energy"),
    9: ("09-limitations", "Limitations, shown"),
    10: ("10-visualisation", "Seeing the jump: every visualisation"),
    11: ("11-beyond-the-seed", "Beyond the seed: apex height, obstacles and BVH"),
}

SETUP = """\
%matplotlib inline
import numpy as np
import matplotlib.pyplot as plt
from IPython.display import display, Markdown

import jumplab as jl
from jumplab import equations as eq
from jumplab.config import quick, scaled
from jumplab.exercises import check
from jumplab.widgets.derivation import derivation, equation_table
"""


def md(text: str) -> tuple[str, str]:
    return ("markdown", textwrap.dedent(text).strip("\n"))


def code(src: str) -> tuple[str, str]:
    return ("code", textwrap.dedent(src).strip("\n"))


@dataclass
class Ex:
    """An exercise's cells: the student's blank answer and the instructor's solution.

    ``context`` is code the solution notebook needs before the answer (objects the exercise
    checks against, already built in the student notebook).
    """

    key: str
    solution: str
    context: str = ""
    check_args: str = ""
    lead: str = ""

    @property
    def var(self) -> str:
        return "answer_" + self.key.replace(".", "_")

    def prompt(self) -> tuple[str, str]:
        e = _exercise(self.key)
        unit = f" *(answer in {e.unit})*" if e.unit and e.unit != "-" else ""
        lead = f"{self.lead}\n\n" if self.lead else ""
        return md(f"### Exercise {e.key}: {e.title}\n\n{lead}{e.prompt}{unit}")

    def student(self) -> list[tuple[str, str]]:
        args = f", {self.check_args}" if self.check_args else ""
        return [self.prompt(), code(f"""
            {self.var} = ...  # your answer here
            check("{self.key}", {self.var}{args})
            """)]

    def solved(self) -> list[tuple[str, str]]:
        args = f", {self.check_args}" if self.check_args else ""
        sol = textwrap.dedent(self.solution).strip("\n")
        cells = [self.prompt()]
        if self.context:
            cells.append(code(self.context))
        cells.append(code(f"""{sol}
result = check("{self.key}", {self.var}{args})
assert result.correct, result
result"""))
        return cells


@dataclass
class Book:
    number: int
    objectives: list[str]
    cells: list = field(default_factory=list)
    summary: list[str] = field(default_factory=list)
    next_steps: list[str] = field(default_factory=list)
    solution_setup: str = ""

    @property
    def stem(self) -> str:
        return ORDER[self.number][0]

    @property
    def title(self) -> str:
        return ORDER[self.number][1]

    def _links(self, prefix: str = "") -> str:
        parts = []
        if self.number - 1 in ORDER:
            s, t = ORDER[self.number - 1]
            parts.append(f"← previous: [{self.number - 1:02d} {t}]({prefix}{s}.ipynb)")
        if self.number + 1 in ORDER:
            s, t = ORDER[self.number + 1]
            parts.append(f"next: [{self.number + 1:02d} {t}]({prefix}{s}.ipynb) →")
        return " · ".join(parts)

    def header(self) -> tuple[str, str]:
        obj = "\n".join(f"- {o}" for o in self.objectives)
        return md(f"# {self.number:02d} · {self.title}\n\n{self._links()}\n\n"
                  f"**In this notebook you will**\n\n{obj}\n\n"
                  "Sliders update their plots when released. Exercises end with a self-check: "
                  "replace the `...` with your answer and run the cell. Under "
                  "`JUMPLAB_QUICK=1` (the tests) sample counts and grids are smaller.")

    def footer(self) -> tuple[str, str]:
        summ = "\n".join(f"- {s}" for s in self.summary)
        nxt = "\n".join(f"- {s}" for s in self.next_steps)
        return md(f"## Summary\n\n{summ}\n\n## What to try next\n\n{nxt}\n\n{self._links()}")

    def student_cells(self) -> list[tuple[str, str]]:
        out = [self.header(), code(SETUP)]
        for c in self.cells:
            out.extend(c.student() if isinstance(c, Ex) else [c])
        out.append(self.footer())
        return out

    def solution_cells(self) -> list[tuple[str, str]]:
        out = [md(f"# {self.number:02d} · {self.title}: solutions\n\nFor instructors: the "
                  f"exercises of [{self.stem}](../{self.stem}.ipynb) answered, each "
                  "asserted against its self-check."), code(SETUP)]
        if self.solution_setup:
            out.append(code(self.solution_setup))
        for c in self.cells:
            if isinstance(c, Ex):
                out.extend(c.solved())
        return out


def _write(cells: list[tuple[str, str]], path: Path) -> None:
    nb = new_notebook()
    nb.metadata["kernelspec"] = {"name": "python3", "display_name": "Python 3 (jumplab)",
                                 "language": "python"}
    nb.metadata["language_info"] = {"name": "python"}
    for kind, src in cells:
        nb.cells.append(new_markdown_cell(src) if kind == "markdown" else new_code_cell(src))
    for i, cell in enumerate(nb.cells):
        cell["id"] = f"c{i:03d}"
        if cell.cell_type == "code":
            cell.outputs = []
            cell.execution_count = None
    path.parent.mkdir(parents=True, exist_ok=True)
    nbformat.validate(nb)
    nbformat.write(nb, str(path))


BOOKS: dict[int, Callable[[], Book]] = {}


def book(number: int):
    def wrap(fn: Callable[[], Book]) -> Callable[[], Book]:
        BOOKS[number] = fn
        return fn

    return wrap


# ==========================================================================================
# 02 muscles as springs
# ==========================================================================================
@book(2)
def _nb02() -> Book:
    b = Book(2, objectives=[
        "model a muscle as a linear spring, F = -k s (Hooke's law), spanning three joints",
        "derive the spring length from the law of sines, see the seed's form "
        "s = r sin(π-θ)/sin(θ/2) fail (0/0) for a straight limb, and use its fix 2r cos(θ/2)",
        "plot length, compression, force and energy against the joint angle with sliders",
        "choose the stiffness k: why the seed's two calibration ranges are one takeoff speed, "
        "and how the character compares with people",
    ])
    b.cells += [
        md("""
        ## 1. Hooke's law

        The seed models each muscle as a linear spring, $F = -k s$. We write the displacement
        from rest as $\\Delta$ and derive the force from the spring's energy. Each equation of
        the workbook lives in `jumplab.equations` with its sympy derivation, its LaTeX and a
        vectorised numpy call; `derivation(...)` shows the steps and evaluates an example.
        """),
        code("derivation(eq.hooke_force, k=8000.0, displacement=0.05)"),
        md("""
        ## 2. The three-joint muscle and its length

        A muscle spans three joints a-b-c: it crosses the centre joint b (the knee) and is
        anchored on the two limbs at distance r from b. The anchors and b form an isosceles
        triangle with legs r and apex angle π - θ, where θ is the flexion angle (0 for a
        straight limb). The law of sines gives the seed's formula; sympy shows it is 0/0 at
        θ = 0 and simplifies it:
        """),
        code("derivation(eq.seed_spring_length)"),
        md("""
        The seed's form is mathematically the same as $2r\\cos(\\theta/2)$ everywhere except at
        θ = 0, where it is undefined (sympy's `nan` above). Evaluated literally in floating point
        it is not even NaN: π is rounded, so sin(π) is 1.2e-16 instead of 0 and the straight
        limb (the standing pose!) gets an infinite spring; near straight the same rounding
        spoils the digits. The package only ever evaluates the simplified form.
        """),
        code("""
        r = 0.12
        theta = np.array([0.0, 1e-12, 1e-8, 1e-4, 0.5, 1.0])
        with np.errstate(invalid="ignore", divide="ignore"):
            literal = r * np.sin(np.pi - theta) / np.sin(theta / 2)   # the seed's form, as written
        fixed = eq.spring_length(r, theta)
        for t, a, f in zip(theta, literal, fixed):
            print(f"theta = {t:8.1e} rad   seed's form = {a:.12f}   2r cos(theta/2) = {f:.12f}")
        """),
        code("""
        assert not np.isfinite(literal[0]), "the seed's form is 0/0 at a straight limb"
        assert np.isfinite(fixed).all() and np.isclose(fixed[0], 2 * r)
        assert abs(literal[1] - fixed[1]) / fixed[1] > 1e-6   # rounding near θ = 0
        # the numeric call agrees with sympy's expression at random angles away from 0
        rng = np.random.default_rng(0)
        th = rng.uniform(0.01, 3.0, 50)
        assert np.allclose(eq.spring_length(r, th), eq.seed_spring_length.lambdified(r, th))
        """),
        code("""
        th = np.logspace(-14, 0, 200)
        with np.errstate(invalid="ignore", divide="ignore"):
            lit = r * np.sin(np.pi - th) / np.sin(th / 2)
        fig, ax = plt.subplots(figsize=(6, 3))
        ax.loglog(th, np.abs(lit - eq.spring_length(r, th)) / (2 * r) + 1e-18)
        ax.set_xlabel("flexion θ (rad)")
        ax.set_ylabel("relative error of the seed's form")
        ax.set_title("the seed's form loses accuracy as the limb straightens")
        plt.show()
        """),
        md("""
        With unequal anchors r1 ≠ r2 the triangle is no longer isosceles; the law of cosines
        gives the general length (sympy needs 0 ≤ θ ≤ π to simplify it back to the isosceles
        form). The rest length is the straight limb's, and the compression Δ = s_rest - s grows
        as the joint bends:
        """),
        code("derivation(eq.spring_length_general, r1=0.3, r2=0.4, theta=np.pi / 2)"),
        code("derivation(eq.compression, s_rest=0.24, s=float(eq.spring_length(0.12, np.pi / 2)))"),
        code("derivation(eq.elastic_energy, k=8000.0, displacement=0.0703)"),
        md("""
        **The patella.** A straight-line spring between the anchors gets *shorter* as the knee
        bends, so to push the knee straight it must push, like a compressed spring. A real knee
        extensor (the quadriceps) pulls, and it can only extend the knee because its tendon
        wraps over the kneecap (patella). The seed's model has no patella; notebook 09 comes
        back to it.

        ## 3. Length, compression, force and energy against the angle

        Move θ, r and k. The left panel draws the muscle; the spring (red) is the chord
        between the anchors and the dotted line its moment arm (notebook 03).
        """),
        code("""
        from jumplab.widgets.muscles import spring_panel, muscle_geometry
        spring = spring_panel(theta_deg=60.0, r=0.12, k=8000.0)
        spring
        """),
        code("""
        before = spring.result["energy"]
        spring.set(theta=90.0)
        assert spring.result["energy"] > before          # bending further stores more energy
        assert np.isclose(spring.result["length"], 2 * 0.12 * np.cos(np.pi / 4))
        spring.set(theta=0.0)
        assert spring.result["seed_undefined"] and spring.result["compression"] == 0.0
        spring.set(theta=60.0)
        """),
    ]
    b.cells += [
        Ex("02.1", "answer_02_1 = float(eq.spring_length(0.12, np.radians(90)))"),
        Ex("02.2", """
            s = eq.spring_length(0.12, np.radians(90))
            answer_02_2 = float(eq.elastic_energy(8000.0, eq.compression(0.24, s)))
            """),
    ]
    b.cells += [
        md("""
        ## 4. The character's muscles

        The default rig (`jl.humanoid_2d()`, 1.75 m and 70 kg from Winter's tables) has one
        muscle across each hip, knee and ankle. `jl.muscles` evaluates all of them at once over
        a batch of poses; here the knee is bent from straight to 120° with the other joints
        straight.
        """),
        code("""
        rig = jl.humanoid_2d()
        rows = ["| muscle | joints a-b-c | r1 (m) | r2 (m) | k (N/m) | rest length (m) |",
                "|---|---|---|---|---|---|"]
        for m in rig.muscles:
            rows.append(f"| {m.name} | {'-'.join(m.joints)} | {m.r1:.3f} | {m.r2:.3f} | "
                        f"{m.k:.0f} | {m.rest_length:.3f} |")
        display(Markdown("\\n".join(rows)))

        knee = rig.dof_index("knee_l")
        angles = np.zeros((121, rig.n_dof))
        angles[:, knee] = np.radians(np.arange(121))
        names = [m.name for m in rig.muscles]
        E = jl.muscles.energies(rig, angles)[:, names.index("knee_l")]
        s = jl.muscles.lengths(rig, angles)[:, names.index("knee_l")]
        fig, ax = plt.subplots(1, 2, figsize=(9, 3))
        ax[0].plot(np.arange(121), s); ax[0].set_ylabel("knee muscle length (m)")
        ax[1].plot(np.arange(121), E); ax[1].set_ylabel("knee muscle energy (J)")
        for a in ax:
            a.set_xlabel("knee flexion (deg)")
        plt.show()
        m_knee = rig.muscles[names.index("knee_l")]
        assert np.allclose(s, eq.spring_length(m_knee.r1, angles[:, knee]))
        assert np.all(np.diff(E) >= 0)
        """),
        md("""
        ## 5. Choosing k: the seed's two ranges are one takeoff speed

        The seed found its stiffness empirically so that the character reaches a **1-1.5 m
        long jump** and a **0.5-0.75 m vertical jump**. A flat jump with takeoff speed v goes
        at most $v^2/g$ far (at 45°), and a vertical one rises $v^2/(2g)$ (notebook 04 derives
        both from the reach envelope). Inverting each:
        """),
        code("""
        display(derivation(eq.speed_for_flat_distance, d=1.5))
        display(derivation(eq.speed_for_vertical_height, h=0.75))
        long_speeds = eq.speed_for_flat_distance(np.array([1.0, 1.5]))
        vertical_speeds = eq.speed_for_vertical_height(np.array([0.5, 0.75]))
        print("long jump 1-1.5 m needs", np.round(long_speeds, 3), "m/s")
        print("vertical 0.5-0.75 m needs", np.round(vertical_speeds, 3), "m/s")
        assert np.allclose(long_speeds, vertical_speeds)        # the same range of speed
        assert np.allclose(long_speeds, [3.13, 3.84], atol=0.005)
        """),
        md("""
        Both ranges ask for the same takeoff speed, **3.13-3.84 m/s**: a ballistic point mass
        with speed v always jumps twice as far as it jumps high. So the seed's calibration is
        really one number, the greatest takeoff speed the muscles give, and k is chosen to
        produce it. The energy of the muscles at the bottom of the windup becomes kinetic
        energy, so v grows like √k. The panel scales every muscle of the default rig by the
        slider's factor and asks the controller for the greatest takeoff speed by the energy
        method (`jl.controller.max_takeoff_speed`, the seed's budget); it starts at the factor
        `jl.calibrate_stiffness` picks (the middle of the seed's range).
        """),
        code("""
        from jumplab.controller.model import rig_model
        from jumplab.widgets.muscles import calibration_panel
        rig = jl.humanoid_2d()
        cal = jl.calibrate_stiffness(rig, method="energy")
        speed_of_scale = lambda s: jl.controller.max_takeoff_speed(
            rig_model(rig.with_stiffness(s)), "energy")
        calib = calibration_panel(speed_of_k=speed_of_scale, k=cal.scale,
                                  k_range=(0.2 * cal.scale, 3.0 * cal.scale), k_unit="× default")
        print(f"calibrated scale {cal.scale:.3g}: k = " +
              ", ".join(f"{j} {v / 1000:.1f} kN/m" for j, v in cal.stiffness.items()))
        calib
        """),
        code("""
        calib.set(k=cal.scale)
        assert calib.result["in_seed_long"] and calib.result["in_seed_vertical"]
        calib.set(k=0.4 * cal.scale)
        assert not calib.result["in_seed_long"]
        v1 = calib.result["speed"]
        calib.set(k=1.6 * cal.scale)
        assert np.isclose(calib.result["speed"] / v1, 2.0, rtol=0.05)     # v grows like √k
        calib.set(k=cal.scale)
        """),
        md("""
        The scale comes out as 1: the rig's default stiffness (`jumplab.rigs.DEFAULT_STIFFNESS`)
        *is* this calibration, made on the energy budget. The torque method runs the same
        springs `TORQUE_METHOD_GAIN` times stiffer, because the seed's torque chain
        (notebook 03) turns only a small share of the springs' work into motion of the body;
        notebooks 06 and 08 measure that share.
        """),
        code("""
        from jumplab.controller.model import TORQUE_METHOD_GAIN, method_rig
        print(f"torque method: springs {TORQUE_METHOD_GAIN:.1f} x stiffer, k = " +
              ", ".join(f"{m.name} {m.k / 1000:.0f} kN/m" for m in method_rig(rig, "torque").muscles[:3]))
        assert np.isclose(cal.scale, 1.0, rtol=0.01)
        assert np.isclose(method_rig(rig, "torque").muscles[0].k, TORQUE_METHOD_GAIN * rig.muscles[0].k)
        """),
        Ex("02.3", "answer_02_3 = float(eq.speed_for_flat_distance(1.5))"),
        md("""
        ## 6. The character against people

        Human reference figures: a standing vertical jump raises the CoM about **0.25-0.55 m**
        (takeoff about 2.2-3.3 m/s); a standing long jump is about **2-2.5 m** for young adults
        (world best 3.71 m); leg stiffness in hopping and running is about **7-16 kN/m**
        (Farley & Gonzalez 1996).
        """),
        code("""
        rows = [("vertical jump (m)", "0.5-0.75", "0.25-0.55"),
                ("long jump (m)", "1-1.5", "2-2.5 (best 3.71)"),
                ("takeoff speed (m/s)", "3.13-3.84", "2.2-3.3 (vertical)")]
        table = ["| | seed's character | people |", "|---|---|---|"]
        table += [f"| {a} | {b} | {c} |" for a, b, c in rows]
        display(Markdown("\\n".join(table)))
        # a person's vertical takeoff speed gives this ballistic long jump:
        v_people = eq.speed_for_vertical_height(np.array([0.25, 0.55]))
        print("people's vertical speeds", np.round(v_people, 2), "m/s -> ballistic long jump",
              np.round(eq.max_flat_distance(v_people), 2), "m")
        assert (eq.max_flat_distance(v_people) < 2.0).all()
        """),
        md("""
        The character jumps **higher** than most people (0.5-0.75 m against 0.25-0.55 m) but
        **shorter** (1-1.5 m against 2-2.5 m). A point mass cannot do both like a person: a
        person's long jump is measured from toes at takeoff to heels at landing, so it adds the
        forward lean at takeoff and the legs thrown forward at landing (together near a metre)
        to the CoM's ballistic flight, and the arm swing adds speed. The character's muscles
        are not the same quantity as a person's *leg* stiffness: leg stiffness is the force on
        the whole leg per metre of leg shortening, while k belongs to one spring crossing one
        joint on a short lever. Notebook 07 works out the character's leg stiffness and
        compares it with 7-16 kN/m.
        """),
    ]
    b.summary = [
        "A muscle is a linear spring across three joints; its length is 2r cos(θ/2), "
        "the seed's law-of-sines form simplified — the literal form is 0/0 at a straight limb.",
        "Compression Δ = s_rest - s grows as the joint bends; force kΔ and energy ½kΔ² grow "
        "with it.",
        "The seed's two calibration ranges are one takeoff speed, 3.13-3.84 m/s; k is "
        "chosen to produce it (v grows like √k).",
        "The character jumps higher and shorter than people: a point mass's long jump is "
        "twice its vertical jump.",
    ]
    b.next_steps = [
        "Set r1 ≠ r2 in `eq.spring_length_general` and see how the length curve changes.",
        "Find the k in the calibration panel that reaches a human 0.4 m vertical jump.",
        "Notebook 03 turns the spring force into a torque and the torque into motion.",
    ]
    return b


# ==========================================================================================
# 03 torque and motion
# ==========================================================================================
@book(3)
def _nb03() -> Book:
    b = Book(3, objectives=[
        "turn a muscle's force into a torque on its joint: the seed's τ = rF against the true "
        "moment arm r sin(θ/2)",
        "see why the torque dies as the leg straightens, and what that means for the thrust",
        "follow the seed's chain torque → angular impulse → momentum → acceleration",
        "compute a limb's angular acceleration a_θ = τ / (m r²)",
    ])
    b.cells += [
        md("""
        ## 1. From force to torque

        The muscles cannot simply be summed as forces: each one turns its joint. The seed
        writes $\\tau = rF$, which is right only if the force acts at right angles to the lever
        r. The spring acts along the chord between its anchors; the perpendicular distance from
        the joint to that chord, the **moment arm**, is the altitude of the isosceles triangle:
        """),
        code("derivation(eq.moment_arm, r=0.12, theta=np.pi / 2)"),
        code("derivation(eq.seed_torque, r=0.12, F=-500.0)"),
        md("""
        The true torque is the force times the moment arm. Sympy derives it a second way, as
        minus the derivative of the spring's energy with respect to the joint angle (virtual
        work), and checks the two agree. Negative torques extend the joint.
        """),
        code("derivation(eq.muscle_torque, k=8000.0, r=0.12, theta=np.pi / 2, s_rest=0.24)"),
        code("""
        import sympy as sp
        k, r, th, s_rest = (eq.muscle_torque.symbols[n] for n in ("k", "r", "theta", "s_rest"))
        energy = k * (s_rest - 2 * r * sp.cos(th / 2)) ** 2 / 2
        assert sp.simplify(eq.muscle_torque.expr + sp.diff(energy, th)) == 0   # τ = -dE/dθ
        # numeric call against sympy at random points
        rng = np.random.default_rng(1)
        args = (rng.uniform(1e3, 4e4, 40), rng.uniform(0.05, 0.2, 40),
                rng.uniform(0.0, 3.0, 40))
        assert np.allclose(eq.muscle_torque(*args, 2 * args[1]),
                           eq.muscle_torque.lambdified(*args, 2 * args[1]))
        """),
        md("""
        ## 2. The seed's torque against the true one

        Move the sliders. The ratio true / seed is exactly sin(θ/2): the seed overstates the
        torque everywhere except when the limb is folded flat, and most of all near straight.
        """),
        code("""
        from jumplab.widgets.muscles import torque_panel
        torque = torque_panel(theta_deg=60.0, r=0.12, k=8000.0, mass=3.26, length=0.43)
        torque
        """),
        code("""
        for angle in (20.0, 60.0, 120.0):
            torque.set(theta=angle)
            assert np.isclose(torque.result["ratio"], np.sin(np.radians(angle) / 2))
            assert torque.result["true_torque"] < torque.result["seed_torque"]
        torque.set(theta=60.0)
        """),
        md("""
        **Why the torque dies as the leg straightens.** Two factors vanish together at θ = 0:
        the compression Δ (the spring is back at its rest length) and the moment arm r sin(θ/2)
        (the chord passes through the joint). Near straight the true torque falls like θ³
        while the seed's falls like θ². During the thrust the leg extends toward straight, so
        the push fades out at the end of the thrust rather than stopping abruptly, and the
        last few degrees of extension add almost nothing to the takeoff speed.
        """),
        code("""
        small = np.array([0.05, 0.1, 0.2])
        true_small = -eq.muscle_torque(8000.0, 0.12, small, 0.24)
        seed_small = eq.seed_torque(0.12, -eq.hooke_force(8000.0, eq.compression(0.24, eq.spring_length(0.12, small))))
        slope_true = np.polyfit(np.log(small), np.log(true_small), 1)[0]
        slope_seed = np.polyfit(np.log(small), np.log(seed_small), 1)[0]
        print(f"near straight: true torque ~ theta^{slope_true:.2f}, seed's ~ theta^{slope_seed:.2f}")
        assert abs(slope_true - 3) < 0.05 and abs(slope_seed - 2) < 0.05
        """),
        Ex("03.1", """
            answer_03_1 = float(-eq.muscle_torque(8000.0, 0.12, np.radians(90), 0.24))
            """),
        Ex("03.3", """
            # true / seed = sin(θ/2) = 1/2
            answer_03_3 = float(np.degrees(2 * np.arcsin(0.5)))
            """),
        md("""
        ## 3. From torque to motion (the seed's chain)

        The seed turns torque into motion in four steps: a torque over a time step is an
        angular impulse, $L = \\tau\\,dt$; the angular momentum gives a tangential linear
        momentum $p = L/r$ at the end of a lever r; the change of momentum is an acceleration
        $a = \\frac{1}{m}\\frac{dp}{dt}$; and summed over the muscles this gives the body's
        acceleration.
        """),
        code("""
        display(derivation(eq.angular_impulse, tau=40.0, dt=1 / 60))
        display(derivation(eq.tangential_momentum, L=40.0 / 60, r=0.43))
        display(derivation(eq.linear_acceleration, m=3.26, dp=40.0 / 60 / 0.43, dt=1 / 60))
        """),
        code("""
        tau, dt, r_limb, m_limb = 40.0, 1 / 60, 0.43, 3.26
        L = eq.angular_impulse(tau, dt)
        p = eq.tangential_momentum(L, r_limb)
        a = eq.linear_acceleration(m_limb, p, dt)
        print(f"L = {float(L):.4f} N m s, p = {float(p):.4f} kg m/s, a = {float(a):.2f} m/s^2")
        assert np.isclose(a, tau / (m_limb * r_limb))     # the chain is F = τ / r, a = F / m
        """),
        md("""
        Each muscle's push $p = L/r$ points along its own limb, tangent to its own joint's
        circle: at the hip, the knee and the ankle these directions differ, so when the seed
        sums them for the body most of the pushes cancel. Only a small share of the work the
        springs do ends up as motion of the body. This is why the torque method (notebook 06)
        runs the same springs `TORQUE_METHOD_GAIN` times stiffer than the energy method, whose
        springs are calibrated on the energy budget (notebook 02):
        """),
        code("""
        from jumplab.controller.model import TORQUE_METHOD_GAIN
        from jumplab.rigs import DEFAULT_STIFFNESS
        print(f"energy method k: " + ", ".join(f"{j} {v / 1000:.1f} kN/m" for j, v in DEFAULT_STIFFNESS.items()))
        print(f"torque method k: " + ", ".join(f"{j} {v * TORQUE_METHOD_GAIN / 1000:.0f} kN/m"
                                              for j, v in DEFAULT_STIFFNESS.items())
              + f"  ({TORQUE_METHOD_GAIN:.1f} x)")
        assert TORQUE_METHOD_GAIN > 1
        """),
        md("""
        ## 4. Angular acceleration

        For the thrust the seed uses the rotational form directly: with the limb's mass m at
        its length r, $I = m r^2$ and $\\tau = I a_\\theta$. The right panel of the torque
        widget above plots it; the mass and length sliders change it.
        """),
        code("""
        display(derivation(eq.moment_of_inertia, m=3.26, r=0.43))
        display(derivation(eq.angular_acceleration, tau=40.0, m=3.26, r=0.43))
        a_theta = eq.angular_acceleration(tau, m_limb, r_limb)
        assert np.isclose(a_theta, a / r_limb)         # tangential a = r a_θ
        torque.set(mass=6.5)
        heavy = torque.result["angular_acceleration"]
        torque.set(mass=3.26)
        assert np.isclose(heavy * 6.5, torque.result["angular_acceleration"] * 3.26)
        """),
        Ex("03.2", "answer_03_2 = float(eq.angular_acceleration(40.0, 3.26, 0.43))"),
        md("""
        ## 5. The whole rig

        `jl.muscles.torques` gives every muscle's torque on its joint for a batch of poses,
        in either form (`jl.muscles.joint_torques` sums them onto the rig's dofs). A crouch (hips, knees and ankles bent) shows how much larger
        the seed's torques are than the true ones.
        """),
        code("""
        rig = jl.humanoid_2d()
        pose = np.zeros(rig.n_dof)
        for name, deg in (("hip_l.flex", 70), ("hip_r.flex", 70), ("knee_l.flex", 100),
                          ("knee_r.flex", 100), ("ankle_l.flex", 30), ("ankle_r.flex", 30)):
            pose[rig.dof_names.index(name)] = np.radians(deg)
        true_t = jl.muscles.torques(rig, pose, form="true")
        seed_t = jl.muscles.torques(rig, pose, form="seed")
        rows = ["| muscle | true τ (N·m) | seed τ (N·m) | seed / true |", "|---|---|---|---|"]
        for m, t, s in zip(rig.muscles, true_t, seed_t):
            rows.append(f"| {m.name} | {t:.1f} | {s:.1f} | {s / t:.2f} |")
        display(Markdown("\\n".join(rows)))
        assert np.all(np.abs(seed_t) >= np.abs(true_t) - 1e-9)
        """),
    ]
    b.summary = [
        "The seed's τ = rF assumes a perpendicular force; the true moment arm of the chord is "
        "r sin(θ/2), so the true torque is sin(θ/2) times the seed's.",
        "τ = -dE/dθ: sympy derives the true torque from the energy and checks it.",
        "Compression and moment arm both vanish at full extension: the torque dies like θ³ as "
        "the leg straightens.",
        "Torque → impulse → momentum → acceleration, and a_θ = τ / (m r²).",
    ]
    b.next_steps = [
        "Change r in the torque panel: how do both torques scale with it?",
        "Compare `form=\"seed\"` and `form=\"true\"` jumps in notebook 06.",
        "Notebook 04 finds the takeoff velocity these torques must produce.",
    ]
    return b


# ==========================================================================================
# 04 path estimation
# ==========================================================================================
@book(4)
def _nb04() -> Book:
    b = Book(4, objectives=[
        "derive the takeoff velocity that lands the CoM on a target after an air time",
        "derive the windup acceleration, from rest and from a moving start",
        "find the air time that needs the least takeoff speed, t* = sqrt(2|Δ|/g)",
        "draw the reach envelope (safety parabola) of a character with a greatest speed",
        "plan a jump by its apex height instead of its air time",
    ])
    b.cells += [
        md("""
        ## 1. The takeoff velocity

        In the air the CoM is a projectile: $x = x_0 + v_0 t + \\tfrac12 a t^2$ with
        $a = (0, -g)$. Landing on the target after $t_{air}$ fixes the takeoff velocity:
        """),
        code("derivation(eq.takeoff_velocity, x0=[0.0, 1.0], x=[1.2, 1.0], t_air=0.5)"),
        code("""
        v0 = eq.takeoff_velocity([0.0, 1.0], [1.2, 1.0], 0.5)
        landing = eq.ballistic_position([0.0, 1.0], v0, 0.5)
        assert np.allclose(landing, [1.2, 1.0])
        # 3D works the same, with z to the character's right
        v3 = eq.takeoff_velocity([0.0, 1.0, 0.0], [1.0, 1.0, 0.4], 0.5)
        assert np.allclose(eq.ballistic_position([0.0, 1.0, 0.0], v3, 0.5), [1.0, 1.0, 0.4])
        """),
        Ex("04.1", "answer_04_1 = eq.takeoff_velocity([0.0, 1.0], [1.2, 1.0], 0.5)"),
        md("""
        ## 2. The windup acceleration

        The windup and thrust must bring the CoM from its initial velocity to $v_0$ within
        $t_{windup}$:
        """),
        code("derivation(eq.windup_acceleration, v0=[2.4, 2.45], v_initial=[0.5, 0.0], t_windup=0.3)"),
        code("""
        a_rest = eq.windup_acceleration([2.4, 2.45], None, 0.3)
        a_moving = eq.windup_acceleration([2.4, 2.45], [0.5, 0.0], 0.3)
        assert np.allclose(a_rest, np.array([2.4, 2.45]) / 0.3)
        assert a_moving[0] < a_rest[0]     # a running start needs less horizontal push
        """),
        md("""
        ## 3. Choosing the air time: the least-speed jump

        Any air time lands on the target, but a short one needs a fast, flat takeoff and a long
        one a fast, steep one. In between lies the air time that needs the least speed. Setting
        $d|v_0|^2/dt = 0$:
        """),
        code("""
        display(derivation(eq.min_speed_air_time, x0=[0.0, 0.0], x=[1.0, 0.5]))
        display(derivation(eq.min_takeoff_speed, x0=[0.0, 0.0], x=[1.0, 0.5]))
        """),
        code("""
        dx = np.array([1.0, 0.5])
        ts = np.linspace(0.2, 1.0, 801)
        speeds = np.linalg.norm(eq.takeoff_velocity(np.zeros(2), dx, ts), axis=-1)
        t_star = float(eq.min_speed_air_time(np.zeros(2), dx))
        assert abs(ts[np.argmin(speeds)] - t_star) < 2e-3          # the brute-force minimum
        assert np.isclose(speeds.min(), eq.min_takeoff_speed(np.zeros(2), dx), rtol=1e-5)
        """),
        Ex("04.2", "answer_04_2 = float(eq.min_speed_air_time([0.0, 0.0], [1.0, 0.5]))"),
        Ex("04.4", "answer_04_4 = float(eq.min_takeoff_speed([0.0, 0.0], [1.0, 0.5]))"),
        md("""
        ## 4. The reach envelope

        Turn the question round: with at most speed v, which targets can the character reach?
        Eliminating the air time gives the *safety parabola*. Step by step: on the edge of the
        reachable region the least speed equals the available speed v,

        $$v^2 = g\\left(\\Delta_y + \\sqrt{\\Delta_x^2 + \\Delta_y^2}\\right)
        \\;\\Rightarrow\\; \\frac{v^2}{g} - \\Delta_y = \\sqrt{\\Delta_x^2 + \\Delta_y^2}.$$

        Squaring both sides,

        $$\\frac{v^4}{g^2} - \\frac{2 v^2}{g}\\Delta_y + \\Delta_y^2 = \\Delta_x^2 + \\Delta_y^2
        \\;\\Rightarrow\\; \\Delta_y = \\frac{v^2}{2g} - \\frac{g\\,\\Delta_x^2}{2 v^2}.$$

        The flat and vertical limits are where it meets $\\Delta_y = 0$
        ($\\Delta_x = v^2/g$) and $\\Delta_x = 0$ ($\\Delta_y = v^2/(2g)$):
        """),
        code("""
        display(derivation(eq.reach_height, dx=1.0, v=3.5))
        display(derivation(eq.max_flat_distance, steps=False, v=3.5))
        display(derivation(eq.max_vertical_height, steps=False, v=3.5))
        """),
        md("""
        The panel puts it together. Move the target and the air time: the solid flight uses
        your air time, the dashed one the least-speed t*. The grey region is what a character
        with the greatest speed on the last slider can reach; on the right, the takeoff speed
        against the air time has its minimum at t*.
        """),
        code("""
        from jumplab.widgets.path import path_panel
        path = path_panel(dx=1.2, dy=0.0, t_air=0.5, v_max=3.8)
        path
        """),
        code("""
        path.set(dx=1.2, dy=0.0, t_air=0.3)
        fast = path.result["speed"]
        path.set(t_air=path.result["t_star"])
        assert path.result["speed"] < fast
        assert np.isclose(path.result["speed"], path.result["min_speed"])
        path.set(dx=2.0, dy=0.5, v_max=3.8)
        assert not path.result["reachable"]       # beyond the envelope of 3.8 m/s
        path.set(dx=1.2, dy=0.0, t_air=0.5)
        """),
        md("""
        The character's greatest speed comes from its muscles (notebooks 02 and 07).
        `jl.controller.max_takeoff_speed` estimates it from the rig; put it on the last slider
        to see the default character's own envelope. `plan_jump` refuses a target outside the
        envelope with an `UnreachableTargetError` that says how far the character can reach
        (notebook 09).
        """),
        code("""
        v_char = jl.controller.max_takeoff_speed(jl.humanoid_2d(), "torque")
        print(f"the default character's greatest takeoff speed (torque method): {v_char:.2f} m/s")
        print(f"flat reach {float(eq.max_flat_distance(v_char)):.2f} m, "
              f"vertical reach {float(eq.max_vertical_height(v_char)):.2f} m")
        path.set(v_max=float(np.clip(v_char, 2.0, 6.0)))
        v = path.values
        assert np.isclose(path.result["reach_height"], eq.reach_height(v["dx"], v["v_max"]))
        """),
        Ex("04.3", "answer_04_3 = float(eq.max_flat_distance(3.5))"),
        md("""
        ## 5. Planning by apex height

        The seed's future work suggests giving the height instead of the time. The vertical
        speed follows from the apex, $v_{0y} = \\sqrt{2gH}$, the air time is the later root of
        $\\Delta y = v_{0y} t - \\tfrac12 g t^2$ and the horizontal speed covers the distance in
        that time. Notebook 11 uses it to jump over obstacles.
        """),
        code("""
        display(derivation(eq.apex_air_time, H=0.5, dy=0.0))
        display(derivation(eq.apex_takeoff_velocity, steps=False, x0=[0.0, 0.0], x=[1.2, 0.0], H=0.5))
        """),
        code("""
        from jumplab.widgets.path import apex_panel
        apex = apex_panel(dx=1.2, dy=0.0, H=0.5)
        apex
        """),
        code("""
        apex.set(H=0.8)
        assert abs(apex.result["apex"] - 0.8) < 0.01
        assert apex.result["speed"] >= apex.result["min_speed"]   # no apex beats the least speed
        apex.set(H=0.5)
        """),
    ]
    b.summary = [
        "v0 = (x - x0)/t_air - g t_air/2 lands the CoM on the target; a = (v0 - v_initial)/t_windup.",
        "The least-speed air time is t* = sqrt(2|Δ|/g), with |v0|² = g(|Δ| + Δy) there.",
        "A character with greatest speed v reaches the points under the safety parabola: v²/g "
        "flat, v²/(2g) straight up.",
        "By apex height: v0y = sqrt(2gH) and t_air the later root of the flight.",
    ]
    b.next_steps = [
        "Find the target up a step that needs exactly the speed of a flat 1.5 m jump.",
        "In the path panel, shorten the air time until the jump needs more than the greatest speed.",
        "Notebook 05 finds the crouch that produces this takeoff velocity.",
    ]
    return b


# ==========================================================================================
# 05 windup
# ==========================================================================================
@book(5)
def _nb05() -> Book:
    b = Book(5, objectives=[
        "solve the leg's inverse kinematics with cyclic coordinate descent (CCD), one sweep at "
        "a time, and compare it with the analytic two-bone solution",
        "compute the support polygon, the CoM's ground projection and the balance error",
        "see the sampling prism the windup draws pelvis positions from, and the sample cloud "
        "coloured by score with the chosen pose",
        "tune the seed's discrete PD controller with sliders and read its step response",
    ])
    b.cells += [
        md("""
        ## 1. CCD, sweep by sweep

        To crouch, the controller moves the pelvis and must find leg angles that keep the feet
        where they are: inverse kinematics. The seed uses cyclic coordinate descent (Jeff
        Lander's "Kine"): from the joint nearest the end to the root, rotate each joint by the
        angle between *joint → end* and *joint → target* (found with a dot product), clamp it
        to the joint's limits, and repeat. `jumplab.ik.ccd` does this for a whole batch of
        targets at once; `ccd_history` stops it after 0, 1, 2, ... sweeps so each can be drawn.
        Sweep 0 is the solver's start, hip and knee bent 0.3 rad: a straight limb is a fixed
        point of CCD (once it points at the target, each joint's rotation toward the target is
        zero and the leg can never fold), so it never starts there.
        """),
        code("""
        from jumplab import ik
        from jumplab.widgets.windup import ccd_history, ccd_panel

        rig = jl.humanoid_2d()
        chain = ik.leg_chain(rig, "l")
        rest = rig.fk().positions
        hip = rest[rig.index("hip_l")]
        target = hip + np.array([0.25, -0.6])
        hist = ccd_history(rig, chain, target, sweeps=6)

        fig, axes = plt.subplots(1, 7, figsize=(12, 3.4), sharex=True, sharey=True)
        for i, ax in enumerate(axes):
            for j in range(i):
                ax.plot(*hist["positions"][j].T, "-", color="C0", alpha=0.2)
            ax.plot(*hist["positions"][i].T, "-o", color="C0", lw=2)
            ax.plot(*target, "*", color="C3", ms=12)
            ax.set_title(f"sweep {i}\\n{hist['residual'][i] * 100:.1f} cm")
            ax.set_aspect("equal"); ax.set_xlim(hip[0] - 0.15, hip[0] + 0.4)
            ax.set_xlabel("x (m)")
        axes[0].set_ylabel("y (m)")
        plt.show()
        assert np.all(np.diff(hist["residual"]) <= 1e-12)      # each sweep gets closer
        ratio = hist["residual"][1:] / hist["residual"][:-1]
        print("share of the gap left after each sweep:", np.round(ratio, 2))
        assert 0.4 < ratio.mean() < 0.95
        """),
        md("""
        Move the target and step through the sweeps. The dashed leg is the analytic solution
        (law of cosines); the right panel shows how fast CCD closes in. Each sweep leaves a
        roughly constant share of the gap (printed above), so the error falls geometrically:
        steady, but the leg needs a few dozen sweeps to come within a millimetre, while the
        analytic solution is exact in one step.
        """),
        code("""
        ccd = ccd_panel(rig, dx=0.25, dy=-0.6, sweep=1)
        ccd
        """),
        code("""
        ccd.set(sweep=ccd.max_sweeps)
        assert ccd.result["residual"] < 2e-3 and ccd.result["analytic_residual"] < 1e-9
        assert abs(ccd.result["knee_ccd"] - ccd.result["knee_analytic"]) < 2.0   # degrees
        ccd.set(dx=0.0, dy=-0.95)       # beyond the leg's reach: both stretch toward it
        assert not ccd.result["reachable"] and ccd.result["residual"] > 0.05
        ccd.set(dx=0.25, dy=-0.6, sweep=1)
        """),
        md("""
        ## 2. The analytic leg, and what each costs

        A planar hip-knee-ankle chain has a closed form: the law of cosines gives the knee
        from the hip-ankle distance, $d^2 = l_1^2 + l_2^2 + 2 l_1 l_2\\cos\\theta$ (θ the knee
        flexion), and the hip angle follows. The windup plants the feet for thousands of
        pelvis positions with `ik.plant_feet`, which uses it.
        """),
        code("""
        import time
        n = scaled(2000, 200)
        rng = np.random.default_rng(0)
        targets = hip + np.column_stack([rng.uniform(-0.2, 0.4, n), rng.uniform(-0.8, -0.45, n)])
        l1 = float(np.linalg.norm(rest[rig.index("knee_l")] - hip))
        l2 = float(np.linalg.norm(rest[rig.index("ankle_l")] - rest[rig.index("knee_l")]))
        t0 = time.perf_counter(); res = ik.ccd(rig, chain, targets); t_ccd = time.perf_counter() - t0
        t0 = time.perf_counter(); h, k = ik.two_bone(l1, l2, targets - hip); t_an = time.perf_counter() - t0
        print(f"{n} targets: CCD {t_ccd * 1e3:.1f} ms (mean {res.iterations.mean():.0f} sweeps, "
              f"{res.reached.mean():.0%} reached), analytic {t_an * 1e3:.2f} ms")
        assert res.reached.mean() > 0.9 and t_an < t_ccd
        """),
        Ex("05.1", """
            l1, l2, d = 0.43, 0.43, 0.70
            answer_05_1 = float(np.degrees(ik.two_bone(l1, l2, [0.0, -d])[1]))
            """, context="from jumplab import ik"),
        md("""
        ## 3. Support polygon and balance

        The character is balanced when its CoM lies over the support polygon: the convex hull
        of the feet's ground contacts (the seed uses the rectangle around them). The balance
        error is the ground distance of the CoM's projection from the polygon's centroid.
        """),
        code("derivation(eq.balance_error, com=[0.05, 0.95, 0.02], centroid=[0.0, 0.0, 0.0])"),
        code("""
        from jumplab import balance
        rig3 = jl.humanoid_3d()
        cp = rig3.contact_points()
        hull = balance.support_polygon(cp, "hull")
        rect = balance.support_polygon(cp, "rectangle")
        pelvis = np.array(rig3.root.offset, dtype=float)
        shifts = np.linspace(-0.25, 0.25, 11)
        pelvis_batch = pelvis + np.column_stack([shifts, np.zeros_like(shifts) - 0.1,
                                                 np.zeros_like(shifts)])
        planted = ik.plant_feet(rig3, pelvis_batch)
        com = rig3.com(planted.angles, pelvis_batch)
        err = balance.balance_error(com, rig3.contact_points(planted.angles, pelvis_batch))
        ok = balance.is_balanced(com, rig3.contact_points(planted.angles, pelvis_batch))

        fig, ax = plt.subplots(1, 2, figsize=(10, 3.5))
        closed = np.vstack([hull, hull[:1]])
        ax[0].plot(closed[:, 0], closed[:, 1], "-", label="hull")
        r_closed = np.vstack([rect, rect[:1]])
        ax[0].plot(r_closed[:, 0], r_closed[:, 1], "--", label="seed's rectangle")
        ax[0].plot(cp[:, 0], cp[:, 2], "k.", label="contacts")
        ax[0].plot(com[ok, 0], com[ok, 2], "o", color="tab:blue", zorder=3, label="CoM projection, balanced")
        ax[0].plot(com[~ok, 0], com[~ok, 2], "o", color="tab:red", zorder=3, label="CoM projection, not balanced")
        ax[0].set_xlabel("x (m)"); ax[0].set_ylabel("z (m)"); ax[0].set_aspect("equal")
        ax[0].legend(fontsize=7, loc="upper center", bbox_to_anchor=(0.5, -0.22), ncol=2)
        ax[0].set_title("support polygon (3D rig, ground plane)")
        ax[1].plot(shifts, err, "-o")
        ax[1].set_xlabel("pelvis shift forward (m)"); ax[1].set_ylabel("balance error (m)")
        ax[1].set_title("shifting the pelvis with the feet planted")
        plt.show()
        print("pelvis shift (m): " + " ".join(f"{x:+.2f}" for x in shifts))
        print("balanced:         " + " ".join(f"{'yes' if b else 'no':>5s}" for b in ok))
        assert ok[len(shifts) // 2] and not ok[0] and not ok[-1]
        """),
        Ex("05.4", """
            cp2 = np.array([[-0.05, 0.0], [0.20, 0.0]])
            answer_05_4 = float(balance.balance_error([0.15, 0.9], cp2))
            """, context="from jumplab import balance"),
        md("""
        ## 4. The sampling prism and the sample cloud

        Most pelvis positions are useless: the character would fall over. The seed samples
        only inside the prism where it is balanced: the support polygon extruded from the
        deepest crouch up to the standing pelvis height. For each sample the feet are planted
        (IK; near the prism's low front and back corners the joint limits forbid it), the
        muscles' torques give an acceleration (torque method) or their energy a
        kinetic energy (energy method), and the samples are ordered by how far that is from
        what the path estimate asked for; among the best, balance picks the pose.
        """),
        code("""
        prism = balance.balance_prism(rig)
        samples = prism.sample(scaled(1500, 300), seed=0)
        planted = ik.plant_feet(rig, samples)
        com2 = rig.com(planted.angles, samples)
        err2 = balance.balance_error(com2, rig.contact_points(planted.angles, samples))
        ok2 = planted.reached
        fig, ax = plt.subplots(figsize=(6, 3.5))
        sc = ax.scatter(samples[ok2, 0], samples[ok2, 1], c=err2[ok2], s=8, cmap="viridis_r")
        ax.plot(samples[~ok2, 0], samples[~ok2, 1], "x", color="0.6", ms=4,
                label="feet cannot stay planted")
        ax.legend(fontsize=7)
        fig.colorbar(sc, label="balance error (m)")
        ax.axhline(prism.y_low, ls=":", color="0.5"); ax.axhline(prism.y_high, ls=":", color="0.5")
        ax.set_xlabel("pelvis x (m)"); ax.set_ylabel("pelvis y (m)")
        ax.set_title("the balance prism, samples coloured by balance error")
        plt.show()
        print(f"{ok2.mean():.0%} of the samples can plant both feet within the joint limits")
        assert prism.contains(samples).all() and ok2.mean() > 0.5
        """),
        md("""
        Now the controller's own samples for a jump: `jl.plan_jump` keeps the windup's samples,
        their scores and the chosen one in `jump.windup`. The panel plans a torque jump to the
        distance on the slider and colours the cloud by score; the red circles are the best
        samples, the star the chosen pelvis position.
        """),
        code("""
        from functools import partial
        from jumplab.widgets.windup import sampling_panel
        n_samples = scaled(1000, 200)
        plan = lambda d: jl.plan_jump(rig, (d, 0.0), method="torque", n_samples=n_samples)
        cloud = sampling_panel(plan, distance=1.2, best=10, standing_pelvis=rig.root.offset)
        cloud
        """),
        code("""
        assert cloud.result["n_samples"] > 0 and cloud.result["depth"] > 0
        assert cloud.result["chosen_score"] <= np.min(cloud.result["best_scores"]) + 1e-9 or \\
            cloud.result["chosen_score"] in cloud.result["best_scores"]
        cloud.set(best=30)
        assert len(cloud.result["best_scores"]) == 30
        """),
        md("""
        ## 5. PD control

        The seed uses proportional-derivative control for positional adjustments (moving the
        pelvis to the chosen windup position) and upper-body balance. Its discrete form uses
        the change of error per step, so its kd depends on the control rate:
        """),
        code("""
        display(derivation(eq.pd_output, kp=2.0, kd=0.5, e=0.10, e_prev=0.16))
        display(derivation(eq.discrete_derivative_gain, Kd=0.05, dt=1 / 60))
        """),
        md("""
        The panel drives a unit point mass to a set point of 1 with `jl.control.step_response`.
        Critical damping for this plant is at Kd = 2√kp; less overshoots, more creeps. Lower
        the control rate with high gains and the discrete loop goes unstable, although the
        same continuous gains are fine: the discrete derivative kd = Kd/Δt grows too large.
        """),
        code("""
        from jumplab.widgets.windup import pd_panel
        pd = pd_panel(kp=100.0, Kd=10.0, rate=60.0)
        pd
        """),
        code("""
        pd.set(kp=100.0, Kd=5.0, rate=60.0)
        under = pd.result["overshoot"]
        pd.set(Kd=pd.result["critical_Kd"])
        assert pd.result["overshoot"] < 0.02 < under             # critical damping: no overshoot
        pd.set(kp=400.0, Kd=40.0, rate=10.0)
        assert not pd.result["stable"]                           # too slow a loop for these gains
        pd.set(kp=100.0, Kd=10.0, rate=60.0)
        """),
        Ex("05.2", "answer_05_2 = float(eq.pd_output(2.0, 0.5, 0.10, 0.16))"),
        Ex("05.3", "answer_05_3 = float(eq.discrete_derivative_gain(0.05, 1 / 60))"),
    ]
    b.summary = [
        "CCD rotates one joint at a time toward the target; it is simple and greedy, closing "
        "most of the gap in a few sweeps and the last millimetres slowly.",
        "The analytic two-bone solver (law of cosines) is exact and far faster; planting the "
        "feet for thousands of samples uses it.",
        "Balanced means the CoM's ground projection is inside the support polygon; the error "
        "is its distance from the centroid.",
        "The windup samples pelvis positions inside the balance prism and scores each; the "
        "discrete PD's kd is the continuous gain over the time step.",
    ]
    b.next_steps = [
        "Put the CCD target out of reach and watch the leg stretch toward it.",
        "Find the lowest control rate at which kp = 200 with critical damping stays stable.",
        "Notebook 06 runs the whole torque-based jump stage by stage.",
    ]
    return b


# ==========================================================================================
# 00 start here
# ==========================================================================================
@book(0)
def _nb00() -> Book:
    b = Book(0, objectives=[
        "name the five stages of a jump and what the controller does in each",
        "plan one complete jump in a few lines and watch it",
        "learn how the workbook works: sliders, derivations, exercises and their self-checks",
    ])
    rows = "\n".join(f"| [{n:02d}]({s}.ipynb) | {t} |" for n, (s, t) in ORDER.items())
    b.cells += [
        md("""
        ## 1. A jump in five stages

        The seed (a talk, "Controller for Jumping Animations to Achieve Target Positions")
        makes a character jump and land on a target by simulating its muscles as springs. A
        jump has five stages (the seed's controller covers the first four and names a
        landing; this package adds a simple landing that absorbs the impact):

        1. **path estimation** (before the jump): the takeoff velocity that lands the CoM on
           the target after an air time;
        2. **windup** (crouch): a pelvis position chosen by sampling, whose bent legs store
           the energy (or give the acceleration) the takeoff needs;
        3. **thrust**: the legs extend and push the CoM to the takeoff velocity;
        4. **in-air**: a ballistic flight;
        5. **landing**: the feet touch down on the target and the legs absorb the impact.
        """),
        code("""
        from jumplab.stages import STAGE_COLOURS
        for stage in jl.Stage:
            print(f"{stage.index}  {stage.label:16s} colour {STAGE_COLOURS[stage]}")
        assert [s.label for s in jl.Stage][2] == "thrust"
        """),
        Ex("00.1", "answer_00_1 = jl.Stage.IN_AIR"),
        md("""
        ## 2. One jump in a few lines

        Two controllers are built side by side: **torque-based** (the muscles' torques are
        integrated into joint motion) and **energy-based** (the stored elastic energy is
        compared with the kinetic energy the jump needs). Here is an energy-based jump of the
        default 1.75 m, 70 kg character to a target 1 m ahead:
        """),
        code("""
        rig = jl.humanoid_2d()
        jump = jl.plan_jump(rig, (1.0, 0.0), method="energy")
        print(jump.summary())
        assert jump.landing_error < 0.01
        """),
        md("""
        Two lines of the summary differ on purpose. The *planned* takeoff velocity is path
        estimation's: the velocity that would carry the **standing** CoM to the target. By the
        time the feet leave the ground the windup and thrust have moved the CoM, mostly
        forward (printed below), so the controller aims the *actual* takeoff from where the
        CoM really is, in the same air time: it needs less forward speed, and the landing
        still hits the target.
        """),
        code("""
        air = np.array([s is jl.Stage.IN_AIR for s in jump.motion.stages])
        takeoff = int(np.argmax(air))
        moved = jump.motion.com[takeoff] - jump.motion.com[0]
        print(f"the CoM moved {np.round(moved, 3)} m between standing and takeoff")
        print(f"planned velocity {np.round(jump.planned_velocity, 3)} m/s, actual "
              f"{np.round(jump.takeoff_velocity, 3)} m/s, air time {jump.t_air:.3f} s")
        assert moved[0] > 0 and jump.takeoff_velocity[0] < jump.planned_velocity[0]
        """),
        code("""
        from IPython.display import HTML
        anim = jl.viz.animate(jump.motion, jump=jump, fps=scaled(30, 6), size=(480, 300))
        HTML(anim.to_jshtml())
        """),
        code("""
        strip = jl.viz.frame_sequence(jump.motion, n=6, jump=jump)
        display(strip)
        stages = [s.label for s in jump.motion.stages]
        assert stages[0] == "windup" and stages[-1] == "landing" and "in-air" in stages
        """),
        md("""
        ## 3. How to use the workbook

        - **Derivations.** Each equation lives in `jumplab.equations` with its sympy
          derivation, its LaTeX and a fast numpy call; `derivation(eq.NAME, ...)` shows the
          steps and the numbers. Try one:
        """),
        code("derivation(eq.min_speed_air_time, x0=[0.0, 0.0], x=[1.0, 0.0])"),
        md("""
        - **Sliders.** Panels from `jumplab.widgets` hold sliders and a plot; moving a slider
          (and releasing it) recomputes and moves the plot. Every panel keeps its numbers in
          `.result`, and `.set(name=value)` moves a slider from code. Step through the jump
          above frame by frame:
        """),
        code("""
        from jumplab.widgets.compare import frame_panel
        frames = frame_panel(jump)
        frames
        """),
        code("""
        frames.set(frame=0)
        assert frames.result["stage"] == "windup"
        frames.set(frame=jump.motion.n_frames - 1)
        assert frames.result["stage"] == "landing"
        frames.set(frame=0)
        """),
        md("""
        - **Exercises.** Each notebook has exercises. Replace the `...` with your answer and
          run the cell: the self-check says whether it is right and, if not, what to look at.
          Instructors find every answer in `notebooks/solutions/`.
        - **Quick runs.** Tests set `JUMPLAB_QUICK=1`, which shrinks sample counts and grids
          (`jumplab.config.scaled`), so every notebook also runs in seconds.
        """),
        Ex("00.2", "answer_00_2 = float(eq.min_speed_air_time([0.0, 0.0], [1.0, 0.0]))"),
        md("## 4. Contents\n\n| notebook | topic |\n|---|---|\n" + rows
           + "\n\nSolutions to every exercise are in `notebooks/solutions/`."),
    ]
    b.summary = [
        "A jump has five stages: path estimation, windup, thrust, in-air and landing.",
        "`jl.plan_jump(rig, target, method=...)` plans all of them and returns a `Jump` with "
        "every frame in `jump.motion`.",
        "Derivations, slider panels and self-checked exercises are the workbook's three tools.",
    ]
    b.next_steps = [
        "Plan a torque-based jump to the same target and compare `summary()`s.",
        "Try a target on a platform, `(1.0, 0.2)`, or a drop, `(1.0, -0.3)`.",
        "Notebook 01 builds the skeleton the jump moves.",
    ]
    return b


# ==========================================================================================
# 01 skeleton
# ==========================================================================================
@book(1)
def _nb01() -> Book:
    b = Book(1, objectives=[
        "read the character's rig as the seed describes it: a tree of joints, each with a "
        "position, a rotation, a scale and the mass of the limb it drives",
        "compute forward kinematics (FK) for one pose and for ten thousand poses at once",
        "find the centre of mass (CoM) from the limb masses, and check it against anthropometry",
        "build the support polygon from the feet's ground contacts and measure the balance error",
        "compare the 2D (sagittal) rig with the 3D rig, and move the leg joints with sliders",
    ])
    b.solution_setup = """\
        from jumplab import balance, ik
        rig = jl.humanoid_2d()
        """
    b.cells += [
        code("""
        import time
        from jumplab import balance, ik
        from jumplab.widgets.skeleton import bones, skeleton_explorer
        """),
        md("""
        ## 1. The joint tree

        The default rigs are built from Winter's anthropometric tables for a 1.75 m, 70 kg
        person (`height=` and `mass=` change both). Each joint drives one limb and stores that
        limb's mass; the root is the pelvis. Every hinge angle is a **flexion angle: 0 when the
        limb is straight (the standing pose), positive as it bends**.
        """),
        code("""
        rig = jl.humanoid_2d()
        print(rig)
        print(rig.tree())
        """),
        code("""
        for j in rig.joints[:4]:
            print(f"{j.name:10s} parent={str(j.parent):8s} offset={np.round(j.offset, 3)} "
                  f"mass={j.mass:.2f} kg dofs={j.dof_labels}")
        # the limb masses add up to the body mass
        assert abs(rig.masses.sum() - 70.0) < 1e-9
        rig.dof_names
        """),
        md("""
        ## 2. Forward kinematics

        Walking the tree from the root, each joint's world rotation is its parent's rotation
        times its own rest rotation and hinge rotations, and its position is the parent's
        position plus the parent's rotation applied to the joint's offset:

        $$R_j = R_p\\,R^{\\rm rest}_j\\,R(a_j, q_j), \\qquad x_j = x_p + R_p\\,\\text{offset}_j .$$

        **One step by hand.** In the sagittal plane a hinge is a rotation about +z,
        $R(\\theta) = \\begin{pmatrix}\\cos\\theta & -\\sin\\theta\\\\ \\sin\\theta & \\cos\\theta\\end{pmatrix}$.
        Standing, the knee hangs a thigh length $l$ below the hip, $\\text{offset}_{knee} = (0, -l)$.
        Flex the hip by θ (the pelvis upright, $R_p = I$):

        $$x_{knee} - x_{hip} = R(\\theta)\\begin{pmatrix}0\\\\-l\\end{pmatrix}
          = \\begin{pmatrix}\\cos\\theta\\cdot 0 - \\sin\\theta\\cdot(-l)\\\\
                             \\sin\\theta\\cdot 0 + \\cos\\theta\\cdot(-l)\\end{pmatrix}
          = \\begin{pmatrix} l\\sin\\theta\\\\ -l\\cos\\theta\\end{pmatrix}.$$

        So flexing the hip swings the knee forward by $l\\sin\\theta$ and leaves it
        $l\\cos\\theta$ below the hip. Sympy does the same product, and the rig agrees:
        """),
        code("""
        import sympy as sp
        theta, l = sp.symbols("theta l", positive=True)
        R = sp.Matrix([[sp.cos(theta), -sp.sin(theta)], [sp.sin(theta), sp.cos(theta)]])
        knee_rel = R * sp.Matrix([0, -l])
        display(Markdown(f"$$x_{{knee}} - x_{{hip}} = {sp.latex(knee_rel)}$$"))
        f_knee = sp.lambdify((theta, l), knee_rel, "numpy")
        """),
        code("""
        def draw(ax, rig, kin, **style):
            pos, tips = kin.positions, kin.tips
            for a, b in bones(rig):
                end = tips[a] if b < 0 else pos[b]
                ax.plot([pos[a, 0], end[0]], [pos[a, 1], end[1]], "-", **style)
            ax.set_aspect("equal")

        q = np.zeros(rig.n_dof)
        q[rig.dof_index("hip_l")] = np.radians(60)
        q[rig.dof_index("knee_l")] = np.radians(70)
        q[rig.dof_index("elbow_r")] = np.radians(90)

        fig, axes = plt.subplots(1, 2, figsize=(6.5, 5), sharex=True, sharey=True)
        for ax, pose, title in zip(axes, (None, q), ("rest pose", "left hip 60°, knee 70°,\\nright elbow 90°")):
            draw(ax, rig, rig.fk(pose), color="tab:blue", lw=2)
            com_pose = rig.com(pose)
            ax.plot(*com_pose, "o", color="tab:red", label="CoM")
            ax.axhline(0, color="0.5", lw=1)
            ax.set_xlabel("x (m), forward")
            ax.set_title(title)
            ax.set_xlim(-0.4, 0.55)
        axes[0].set_ylabel("y (m), up")
        axes[0].legend(fontsize=8, loc="upper right")
        plt.show()
        """),
        code("""
        kin = rig.fk(q)
        knee, hip = kin.positions[rig.index("knee_l")], kin.positions[rig.index("hip_l")]
        # bone lengths do not change with the pose
        thigh = np.linalg.norm(knee - hip)
        assert abs(thigh - 0.245 * 1.75) < 1e-12
        # 60° of hip flexion swings the knee forward by thigh * sin(60°), as derived above
        assert abs((knee - hip)[0] - thigh * np.sin(np.radians(60))) < 1e-12
        assert np.allclose(knee - hip, np.ravel(f_knee(np.radians(60), thigh)))
        print(f"thigh {thigh:.4f} m; knee - hip = {np.round(knee - hip, 4)} m")
        """),
        code("""
        n = scaled(10_000, 2_000)
        rng = np.random.default_rng(0)
        poses = rng.uniform(rig.limits[:, 0], rig.limits[:, 1], (n, rig.n_dof))
        t0 = time.perf_counter()
        batch = rig.fk(poses)
        coms = rig.com(poses)
        dt = time.perf_counter() - t0
        print(f"{n} poses: positions {batch.positions.shape}, CoMs {coms.shape}, "
              f"{n / dt:,.0f} poses/s")
        """),
        Ex("01.1", """
            kin0 = rig.fk()
            thigh = np.linalg.norm(kin0.positions[rig.index("knee_l")] - kin0.positions[rig.index("hip_l")])
            # the knee is l cos θ below the hip: solve l cos θ = 0.10
            answer_01_1 = float(np.degrees(np.arccos(0.10 / thigh)))
            q_ex = np.zeros(rig.n_dof)
            q_ex[rig.dof_index("hip_l")] = np.radians(answer_01_1)
            k_ex = rig.fk(q_ex).positions
            assert abs(k_ex[rig.index("hip_l"), 1] - k_ex[rig.index("knee_l"), 1] - 0.10) < 1e-9
            """),
        md("""
        ## 3. The centre of mass

        The CoM is the mass-weighted mean of the limb centres of mass,

        $$c = \\frac{\\sum_i m_i c_i}{\\sum_i m_i},$$

        where $c_i$ is limb i's own CoM (from FK: a fraction of the way along its bone, by
        Winter's tables). For a standing adult it sits at about 55-57 % of the height.
        """),
        code("""
        com = rig.com()
        print("standing CoM", np.round(com, 3), f"= {com[1] / rig.height:.3f} of the height")
        assert 0.53 < com[1] / rig.height < 0.58
        # the formula by hand from the limb CoMs
        seg = rig.segment_coms()
        assert np.allclose(com, (rig.masses[:, None] * seg).sum(0) / rig.masses.sum())
        # the CoM of every pose lies inside the box around its joints and limb tips
        pts = np.concatenate([batch.positions, batch.tips], axis=1)
        assert np.all(coms >= pts.min(axis=1) - 1e-12) and np.all(coms <= pts.max(axis=1) + 1e-12)
        """),
        md("""
        ## 4. The support polygon and the balance error

        The character is balanced while its CoM, projected on the ground, lies over the
        **support polygon**: the convex hull of the feet's ground contacts (the seed uses the
        rectangle around them). The **balance error** is the distance of the projection from
        the polygon's centroid. In 2D the polygon is an interval on the x axis.
        """),
        code("derivation(eq.balance_error, com=[0.05, 0.95], centroid=[0.0, 0.0])"),
        code("""
        cp = rig.contact_points()
        poly = balance.support_polygon(cp)
        print("contacts\\n", np.round(cp, 3))
        print("support interval", poly.ravel().round(3),
              "balance error", round(float(balance.balance_error(com, cp)), 3), "m")
        assert balance.is_balanced(com, cp)
        """),
        code("""
        # lean the whole body forward about the ankles' line: the CoM leaves the feet
        lean = np.radians(np.arange(0, 21, 2))
        root = np.array(rig.root.offset)
        pelvis = np.stack([root[0] + root[1] * np.sin(lean), root[1] * np.cos(lean)], -1)
        q_lean = np.zeros((len(lean), rig.n_dof))
        q_lean[:, rig.dof_index("ankle_l")] = q_lean[:, rig.dof_index("ankle_r")] = lean
        c = rig.com(q_lean, pelvis, -lean)
        ok = balance.is_balanced(c, rig.contact_points(q_lean, pelvis, -lean))
        for a, e, b in zip(np.degrees(lean), balance.balance_error(c, cp), ok, strict=True):
            print(f"lean {a:4.0f}°  balance error {e:.3f} m  balanced {b}")
        assert ok[0] and not ok[-1]
        """),
        md("""
        Standing, the CoM is above the ankles, which sit behind the middle of the foot, so the
        balance error starts at about 7 cm with the CoM behind the centroid. Leaning forward
        first brings the projection over the centroid (the error falls to almost 0 near 4°),
        then past it, until it leaves the support interval at the toes between 12° and 14°:
        the balance error measures how centred the CoM is, *balanced* whether it is inside.
        """),
        code("""
        err_lean = balance.balance_error(c, cp)
        assert abs(err_lean[0] - 0.07) < 0.01 and np.degrees(lean[np.argmin(err_lean)]) == 4
        assert ok[lean <= np.radians(12.01)].all() and not ok[lean >= np.radians(13.99)].any()
        """),
        Ex("01.2", """
            crouch = np.array(rig.root.offset) - [0.0, 0.20]
            sol = ik.plant_feet(rig, crouch[None])
            assert sol.reached[0]
            answer_01_2 = float(rig.com()[1] - rig.com(sol.angles[0], crouch)[1])
            # the legs fold, so the CoM falls less than the pelvis; the crouch is still balanced
            assert 0.10 < answer_01_2 < 0.20
            assert balance.is_balanced(rig.com(sol.angles[0], crouch),
                                       rig.contact_points(sol.angles[0], crouch))
            """, check_args="rig=rig"),
        md("""
        ## 5. The 3D rig

        `humanoid_3d()` has the same tree with z to the character's right. Hips have three
        dofs (flexion, abduction, rotation), ankles two (flexion, inversion), the spine and
        shoulders three. Every flexion axis is ±z, so a pose that only flexes moves the 3D
        joints exactly as the 2D rig does in the x-y plane. Each foot has four contacts, so
        the support polygon is a real region of the ground.
        """),
        code("""
        rig3 = jl.humanoid_3d()
        print(rig3)
        q3 = np.zeros(rig3.n_dof)
        for i, name in enumerate(rig.dof_names):
            q3[rig3.dof_index(name)] = q[i]
        same = np.abs(rig3.fk(q3).positions[:, :2] - rig.fk(q).positions).max()
        print("largest 2D/3D difference for a pure flexion pose:", same, "m")
        assert same < 1e-12
        """),
        code("""
        # plant the feet and shift the pelvis 8 cm to the right and 15 cm down
        shift = np.array(rig3.root.offset) + [0.0, -0.15, 0.08]
        res = ik.plant_feet(rig3, shift[None])
        assert res.reached[0] and res.residual[0] < 1e-6
        q_shift = res.angles[0]
        cp3 = rig3.contact_points(q_shift, shift)
        poly3 = balance.support_polygon(cp3)
        com3 = rig3.com(q_shift, shift)

        fig, (a1, a2) = plt.subplots(1, 2, figsize=(9, 4))
        kin3 = rig3.fk(q_shift, shift)
        for a, b in bones(rig3):
            end = kin3.tips[a] if b < 0 else kin3.positions[b]
            a1.plot([kin3.positions[a, 2], end[2]], [kin3.positions[a, 1], end[1]], "-",
                    color="tab:blue")
        a1.plot(com3[2], com3[1], "o", color="tab:red", label="CoM")
        a1.set_aspect("equal")
        a1.set_xlabel("z (m), right")
        a1.set_ylabel("y (m), up")
        a1.legend(fontsize=7)
        a1.set_title("front view")
        a2.fill(poly3[:, 0], poly3[:, 1], color="tab:green", alpha=0.3, label="support polygon")
        a2.plot(cp3[:, 0], cp3[:, 2], "s", color="tab:green", label="contacts")
        proj = balance.ground_projection(com3)
        a2.plot(*proj, "x", color="tab:red", ms=10, mew=2, label="CoM on ground")
        cen = balance.polygon_centroid(poly3)
        a2.plot(*cen, "+", color="k", ms=10, label="centroid")
        a2.set_aspect("equal")
        a2.invert_yaxis()
        a2.set_xlabel("x (m), forward")
        a2.set_ylabel("z (m), right")
        a2.legend(fontsize=7)
        a2.set_title("ground, from above")
        plt.show()
        print("balance error", round(float(balance.balance_error(com3, cp3)), 3), "m, balanced:",
              bool(balance.is_balanced(com3, cp3)))
        assert proj[1] > 0.03  # the CoM moved right with the pelvis
        """),
        md("""
        ## 6. Move the legs yourself

        One slider per leg joint (degrees; the rig works in radians). The body is lowered or
        raised so that its lowest foot contact stays on the ground; the contacts on the ground
        make the support polygon (green), the red dot is the CoM and the cross its ground
        projection. Try the angle of exercise 01.1 on `hip_l`.
        """),
        code("""
        explorer = skeleton_explorer(rig)
        explorer
        """),
        code("""
        # the sliders drive the same numbers a test can read
        explorer.set(hip_l=45.0, knee_l=60.0)
        print(explorer.result["com_text"], "balance error", round(explorer.result["balance_error"], 3))
        assert abs(explorer.result["angles"][rig.dof_index("knee_l")] - np.radians(60)) < 1e-12
        x_bent = explorer.result["com"][0]
        explorer.set(hip_l=0.0, knee_l=0.0)
        assert explorer.result["balanced"] and explorer.result["com"][0] < x_bent
        """),
        md("""
        The 3D rig gets the same panel, with sliders for abduction, rotation and inversion as
        well; its ground view shows the support polygon from above.
        """),
        code("""
        explorer3 = skeleton_explorer(rig3)
        explorer3
        """),
        code("""
        explorer3.set(**{"hip_l.abd": 20.0})
        assert explorer3.result["polygon"].shape[-1] == 2
        explorer3.set(**{"hip_l.abd": 0.0})
        assert explorer3.result["balanced"]
        """),
    ]
    b.summary = [
        "The rig is a typed tree of joints; each stores offset, rotation, scale, hinge axes "
        "with limits and the mass of its limb. Angles are flexion angles: 0 straight, positive "
        "bent.",
        "Forward kinematics composes rotations down the tree (one planar step: the knee is "
        "(l sin θ, -l cos θ) from the hip); `rig.fk` and `rig.com` evaluate thousands of poses "
        "in one call.",
        "The CoM is the mass-weighted mean of the limb CoMs, at about 0.57 of the height "
        "standing; in a crouch it falls less than the pelvis.",
        "Balance compares the CoM's ground projection with the support polygon of the ground "
        "contacts: inside means balanced, the distance from the centroid is the balance error.",
    ]
    b.next_steps = [
        "Predict the lean at which the CoM passes the toes, arctan(d / h) with d the distance "
        "from the CoM's projection to the toes and h the CoM height, and compare it with the "
        "table in section 4.",
        "Build `jl.humanoid_2d(height=1.5, mass=45)` and check that the CoM stays at the same "
        "fraction of the height.",
        "In the 3D explorer, abduct one hip and watch the support polygon shrink to one foot.",
        "Notebook 02 puts springs across the hip, knee and ankle and asks how much energy a "
        "crouch stores.",
    ]
    return b


# ==========================================================================================
# 06 the torque-based jump
# ==========================================================================================
@book(6)
def _nb06() -> Book:
    b = Book(6, objectives=[
        "run the torque-based controller and follow the jump stage by stage",
        "measure the landing error and how it converges as the windup samples grow",
        "see the one-sided bias of a naive variant, why it happens, and how it is fixed",
    ])
    b.cells += [
        md("""
        ## 1. The pipeline, stage by stage

        `plan_jump(..., method="torque")` walks the five stages as a state machine. Each stage
        leaves its result on the `Jump`: `estimate` (path estimation), `windup`, `thrust`,
        `flight` and `landed`.
        """),
        code("""
        rig = jl.humanoid_2d()
        n_samples = scaled(256, 48)
        target = (0.8, 0.0)
        jump = jl.plan_jump(rig, target, method="torque", n_samples=n_samples)
        print(jump.summary())
        """),
        code("""
        est = jump.estimate
        print("1. path estimation: t_air =", round(jump.t_air, 3), "s, planned v0 =",
              np.round(jump.planned_velocity, 3))
        w = jump.windup
        print("2. windup: chose sample", w.chosen, "of", len(w.samples), "at pelvis",
              np.round(w.pelvis, 3))
        print("3. thrust: takeoff velocity", np.round(jump.takeoff_velocity, 3), "after",
              round(jump.t_thrust, 3), "s")
        print("4. in-air: ballistic for", round(jump.t_air, 3), "s")
        print("5. landing: error", f"{jump.landing_error * 1000:.2f} mm, balanced:", jump.balanced)
        b = jump.budget
        print(f"budget: the push released {b.elastic - b.remaining:.0f} J of spring energy for "
              f"{b.required_full:.0f} J of kinetic + potential energy")
        assert jump.stages[0] == jl.Stage.PATH_ESTIMATION and jump.stages[-1] == jl.Stage.LANDING
        assert jump.landing_error < 1e-3 and b.required_full < 0.5 * (b.elastic - b.remaining)
        """),
        md("""
        Two things in that summary come from the torque method's springs. The torque method
        runs the rig's springs `jumplab.controller.model.TORQUE_METHOD_GAIN` times stiffer
        (printed below), so the "elastic energy" is thousands of joules, and the push turns
        only a small share of it into motion. That is not a physical loss: the seed's torque
        chain (each muscle's torque pushes the mass it supports tangentially, and the pushes
        are summed) lets the hip, knee and ankle pushes cancel. Notebook 08 measures the share
        and puts it next to the energy method, whose budget closes on the rig's own springs.
        """),
        code("""
        from jumplab.controller.model import TORQUE_METHOD_GAIN, method_rig
        k_rig = {m.name: m.k for m in rig.muscles}
        k_run = {m.name: m.k for m in method_rig(rig, "torque").muscles}
        print(f"TORQUE_METHOD_GAIN = {TORQUE_METHOD_GAIN}: knee k {k_rig['knee_l'] / 1000:.1f} kN/m "
              f"on the rig, {k_run['knee_l'] / 1000:.0f} kN/m in the torque method")
        assert np.isclose(k_run["knee_l"] / k_rig["knee_l"], TORQUE_METHOD_GAIN)
        """),
        code("""
        from jumplab.stages import STAGE_COLOURS
        m = jump.motion
        fig, ax = plt.subplots(1, 2, figsize=(11, 3.2))
        for stage in (jl.Stage.WINDUP, jl.Stage.THRUST, jl.Stage.IN_AIR, jl.Stage.LANDING):
            sel = np.array([s is stage for s in m.stages])
            ax[0].plot(m.times[sel], m.com[sel, 1], ".", color=STAGE_COLOURS[stage], label=stage.label)
            ax[1].plot(m.com[sel, 0], m.com[sel, 1], ".", color=STAGE_COLOURS[stage])
        ax[1].plot(*np.asarray(jump.path)[:, :2].T, "k:", lw=1, label="predicted path")
        ax[0].set_xlabel("time (s)"); ax[0].set_ylabel("CoM height (m)"); ax[0].legend(fontsize=7)
        ax[1].set_xlabel("x (m)"); ax[1].set_ylabel("y (m)"); ax[1].set_aspect("equal")
        ax[1].legend(fontsize=7)
        plt.show()
        """),
        Ex("06.2", """
            answer_06_2 = float(np.linalg.norm(jump.landing - jump.target))
            """, context="""
            rig = jl.humanoid_2d()
            jump = jl.plan_jump(rig, (0.8, 0.0), method="torque", n_samples=scaled(256, 48))
            """, check_args="jump=jump"),
        md("""
        The windup's job is the seed's acceleration from path estimation:
        """),
        code("""
        display(derivation(eq.windup_acceleration, steps=False, v0=list(jump.planned_velocity),
                           v_initial=[0.0, 0.0], t_windup=jump.t_windup))
        """),
        Ex("06.1", "answer_06_1 = eq.windup_acceleration([2.4, 2.45], [0.5, 0.0], 0.3)"),
        md("""
        Step through the frames:
        """),
        code("""
        from jumplab.widgets.compare import frame_panel
        frames = frame_panel(jump)
        frames
        """),
        code("""
        frames.set(frame=int(np.argmax(m.com[:, 1])))
        assert frames.result["stage"] == "in-air"
        frames.set(frame=0)
        """),
        md("""
        ## 2. Convergence against the number of samples

        The seed reports "inconsistent convergence". The windup picks its pose from random
        samples, so with few samples the chosen crouch, and the push it gives, vary with the
        random seed. The thrust then refines the push. Below: the chosen sample's acceleration
        error and the final landing error against the sample count, over several seeds.
        """),
        code("""
        counts = [8, 16, 32, 64] + ([128, 256] if not quick() else [])
        seeds = range(scaled(4, 2))
        acc_err = np.zeros((len(counts), len(seeds)))
        land_err = np.zeros_like(acc_err)
        for i, n in enumerate(counts):
            for j, s in enumerate(seeds):
                jj = jl.plan_jump(rig, target, method="torque", n_samples=n, seed=s)
                acc_err[i, j] = jj.windup.acceleration_error[jj.windup.chosen]
                land_err[i, j] = jj.landing_error
        fig, ax = plt.subplots(1, 2, figsize=(10, 3))
        ax[0].loglog(counts, acc_err, "o", color="C0", alpha=0.5)
        ax[0].loglog(counts, acc_err.mean(1), "-", color="C0")
        ax[0].set_xlabel("windup samples"); ax[0].set_ylabel("chosen sample's acceleration error (m/s²)")
        ax[1].semilogx(counts, 1000 * land_err, "o", color="C1", alpha=0.5)
        ax[1].set_xlabel("windup samples"); ax[1].set_ylabel("landing error (mm)")
        plt.show()
        print("spread of the chosen sample's error over seeds (m/s²):", np.round(acc_err.std(1), 4))
        print("largest landing error:", f"{1000 * land_err.max():.4f} mm")
        assert acc_err.mean(1)[-1] <= acc_err.mean(1)[0] + 1e-9   # more samples, better pick
        assert land_err.max() < 0.05                              # the thrust refines the rest
        """),
        md("""
        ## 3. The one-sided bias of a naive variant

        The seed's torque jump "favours one side for a straight long jump". A bias with one
        sign comes from an error with one sign, and path estimation has one built in: it
        plans the flight from the **standing** CoM, but the CoM leaves the ground later, from
        where the thrust ends, higher and further forward. A naive controller that flies the
        planned velocity from the real takeoff point lands **long, every time**. The fix is
        what the controller's thrust does: it solves for the takeoff velocity that lands on
        the target from the point where the push actually ends.
        """),
        code("""
        def naive_landing(j):
            # CoM flight from the real takeoff point with the path estimate's velocity,
            # down to the touchdown CoM height
            m = j.motion
            air = np.array([s is jl.Stage.IN_AIR for s in m.stages])
            i0 = int(np.argmax(air)) - 1           # last frame on the ground
            i1 = len(air) - 1 - int(np.argmax(air[::-1])) + 1   # first frame after the flight
            start, end_y = m.com[i0], m.com[i1, 1]
            v = np.asarray(j.planned_velocity)
            g = 9.81
            # solve start_y + v_y t - g t^2 / 2 = end_y for the later root
            t = (v[1] + np.sqrt(v[1] ** 2 + 2 * g * (start[1] - end_y))) / g
            return start[0] + v[0] * t - (m.com[i1, 0] - j.landing[0])

        distances = np.linspace(0.5, 1.0, scaled(6, 3))
        naive, fixed = [], []
        for d in distances:
            jj = jl.plan_jump(rig, (float(d), 0.0), method="torque", n_samples=n_samples)
            naive.append(naive_landing(jj) - d)
            fixed.append(jj.landing[0] - d)
        naive, fixed = np.array(naive), np.array(fixed)
        fig, ax = plt.subplots(figsize=(6, 3))
        ax.axhline(0, color="0.5", lw=1)
        ax.plot(distances, 100 * naive, "o-", label="naive: planned v0 from the real takeoff")
        ax.plot(distances, 100 * fixed, "s-", label="controller: thrust solved for the target")
        ax.set_xlabel("target distance (m)"); ax.set_ylabel("landing x - target x (cm)")
        ax.legend(fontsize=7)
        plt.show()
        print("naive errors (cm):", np.round(100 * naive, 1))
        assert np.all(naive > 0.01)                                 # one-sided: long
        assert np.abs(fixed).max() < 0.01
        """),
        md("""
        The other half of the seed's complaint, a *sideways* drift on a straight jump, cannot
        happen here by construction: the 3D rig and its windup samples are mirror-symmetric,
        so a straight jump lands with no lateral error.
        """),
        code("""
        jump3 = jl.plan_jump(jl.humanoid_3d(), (0.8, 0.0, 0.0), method="torque",
                             n_samples=scaled(128, 32))
        print("lateral landing error:", jump3.landing[2], "m")
        assert abs(jump3.landing[2]) < 1e-6
        """),
    ]
    b.summary = [
        "The torque controller runs path estimation, windup, thrust, in-air and landing, "
        "each leaving its result on the Jump.",
        "With few windup samples the chosen crouch varies with the seed; more samples pick "
        "better, and the thrust refines the rest.",
        "Planning the flight from the standing CoM biases a naive jump one way (long); "
        "solving the push for the target from the real takeoff point removes it.",
    ]
    b.next_steps = [
        "Plan with `form=\"seed\"` (the seed's τ = rF) and compare the windup depths.",
        "Try a platform target `(0.8, 0.2)`: does the bias keep its sign?",
        "Notebook 07 builds the energy-based jump.",
    ]
    return b


# ==========================================================================================
# 07 the energy-based jump
# ==========================================================================================
@book(7)
def _nb07() -> Book:
    b = Book(7, objectives=[
        "derive the energy method's budget: elastic energy into kinetic and potential energy",
        "plan an energy-based jump and read its windup, thrust and budget",
        "compare the seed's budget (kinetic only) with the fuller one, and what the gap costs",
        "calibrate the stiffness and compare the character's leg stiffness with people's",
    ])
    b.cells += [
        md("""
        ## 1. The budget

        Energies sum without the vector bookkeeping torques need. The muscles store
        $\\sum \\tfrac12 k \\Delta^2$ in the crouch; the takeoff needs $\\tfrac12 M |v_0|^2$. The
        seed compares these two; but the legs also lift the CoM while they extend, so a fuller
        budget adds $M g \\Delta h$. The numbers below are one knee muscle of the default rig
        (k from `jumplab.rigs.DEFAULT_STIFFNESS`) compressed 7 cm, and a 70 kg body leaving
        at 3 m/s after its CoM rose 0.2 m in the push:
        """),
        code("""
        from jumplab.rigs import DEFAULT_STIFFNESS
        display(derivation(eq.elastic_energy, steps=False, k=DEFAULT_STIFFNESS["knee"],
                           displacement=0.07))
        display(derivation(eq.kinetic_energy, m=70.0, v=3.0))
        display(derivation(eq.potential_energy, steps=False, m=70.0, h=0.2))
        display(derivation(eq.required_elastic_energy, M=70.0, v0=3.0, dh=0.2))
        """),
        Ex("07.1", "answer_07_1 = float(eq.kinetic_energy(70.0, [2.4, 2.4525]))"),
        Ex("07.2", "answer_07_2 = float(eq.required_elastic_energy(70.0, [2.4, 2.4525], 0.25))"),
        md("""
        ## 2. An energy-based jump

        The energy method samples crouches for one that stores at least the needed energy,
        then extends the legs in the desired direction, accelerating the pelvis to the target
        velocity at full extension. It runs the rig's own springs, the ones
        `jumplab.rigs.DEFAULT_STIFFNESS` calibrates on this very budget (section 4).
        """),
        code("""
        rig = jl.humanoid_2d()
        n_samples = scaled(256, 48)
        jump = jl.plan_jump(rig, (1.0, 0.0), method="energy", n_samples=n_samples)
        print(jump.summary())
        print()
        print(jump.budget.table())
        assert jump.budget.covers_kinetic and jump.landing_error < 0.01
        """),
        code("""
        w = jump.windup
        fig, ax = plt.subplots(figsize=(6, 3.5))
        ok = np.isfinite(w.scores)
        sc = ax.scatter(w.samples[ok, 0], w.samples[ok, 1], c=w.stored_energy[ok], s=10)
        fig.colorbar(sc, label="stored elastic energy (J)")
        ax.plot(*w.samples[w.chosen, :2], "r*", ms=15, label="chosen sample")
        ax.plot(*w.pelvis[:2], "kv", ms=9, label="windup pose after the depth search")
        ax.set_xlabel("pelvis x (m)"); ax.set_ylabel("pelvis y (m)"); ax.legend(fontsize=7)
        ax.set_title(f"windup by energy: needs {w.required:.0f} J")
        plt.show()
        print(f"chosen sample stores {w.stored_energy[w.chosen]:.0f} J; the windup pose "
              f"{w.elastic_energy:.0f} J of the {w.required:.0f} J needed")
        assert w.elastic_energy >= w.required * (1 - 1e-6)
        """),
        md("""
        The sample cloud chooses *where* to stand (the best few scores, then the best
        balance); the chosen sample need not store enough by itself. The controller then
        keeps that ground position (or, when a joint limit would clip the push from there,
        one of a few fallbacks a little further back) and searches the pelvis height whose
        balanced pose stores what the jump needs (`jumplab.controller.windup.energy_depth`),
        a little more when the solved takeoff turns out to cost more than planned. Notebook
        05 draws the cloud in detail.
        """),
        md("""
        ## 3. The seed's budget against the fuller one

        With `energy_budget="kinetic"` (the seed) the crouch only has to store the kinetic
        energy; with `"full"` it must also pay for the CoM's rise during the push. The
        springs are calibrated on the seed's budget, so asking them to pay for the rise too
        costs reach:
        """),
        code("""
        from jumplab.controller import max_takeoff_speed
        from jumplab.controller.model import rig_model
        v_seed = max_takeoff_speed(rig_model(rig), "energy", budget="kinetic")
        v_full = max_takeoff_speed(rig_model(rig), "energy", budget="full")
        for name, v in (("seed's budget", v_seed), ("fuller budget", v_full)):
            print(f"{name}: greatest takeoff speed {v:.2f} m/s, "
                  f"flat reach {float(eq.max_flat_distance(v)):.2f} m")
        assert v_full < v_seed
        """),
        md("""
        Move the target and switch the budget: the bars are what the jump stores, what the
        takeoff has as kinetic and potential energy, and what is still in the springs at
        takeoff (the legs leave the ground at 98 % extension); the lines are what each budget
        asks for. A target beyond the fuller budget's reach says so in the panel's message.
        """),
        code("""
        from jumplab.widgets.compare import budget_panel
        budget = budget_panel(rig, x=0.5, budget="kinetic", n_samples=n_samples)
        budget
        """),
        code("""
        budget.set(x=0.5, budget="kinetic")
        seed_run = dict(budget.result)
        budget.set(budget="full")
        full_run = dict(budget.result)
        for name, r in (("seed's budget", seed_run), ("fuller budget", full_run)):
            out = r["kinetic"] + r["potential"] + r["remaining"]
            print(f"{name}: stores {r['elastic']:.0f} J (crouch {100 * r['depth']:.1f} cm); at takeoff "
                  f"kinetic {r['kinetic']:.0f} + potential {r['potential']:.0f} + left in the "
                  f"springs {r['remaining']:.0f} = {out:.0f} J ({out / r['elastic']:.2f} of the store)")
        seed_out = seed_run["kinetic"] + seed_run["potential"] + seed_run["remaining"]
        full_out = full_run["kinetic"] + full_run["potential"] + full_run["remaining"]
        assert full_run["covers_full"] and not seed_run["covers_full"]
        assert full_run["elastic"] > seed_run["elastic"] and full_run["depth"] > seed_run["depth"]
        assert abs(full_out - full_run["elastic"]) < 0.2 * full_run["elastic"]   # closes
        assert seed_out - seed_run["elastic"] > 0.5 * seed_run["potential"]       # does not
        budget.set(x=1.0, budget="full")
        print(budget.result["message"])
        assert np.isnan(budget.result["elastic"])
        budget.set(x=0.5, budget="kinetic")
        """),
        md("""
        Under the fuller budget the books close: what the springs stored comes out as kinetic
        energy, potential energy and what is left in them at takeoff, to within the slack of
        the crouch search (the check is stored ≥ kinetic + potential, so the store runs a
        little over). Under the seed's budget the takeoff spends more than was ever stored,
        by about the potential energy: the seed's check lets the CoM rise for free. A real
        spring-legged body that stored only the kinetic energy would leave the ground too
        slowly. The controller still lands on target because the thrust is solved for the
        takeoff velocity; the fuller budget is what makes the crouch *physically* able to
        provide it, and on these springs it can do so only for the shorter jumps printed
        above.

        ## 4. Calibrating the stiffness, and the character against people

        `jl.calibrate_stiffness` scales every muscle's k until the greatest takeoff speed sits
        in the seed's range (3.13-3.84 m/s, notebook 02). The default rig's springs *are*
        this calibration for the energy method, so its scale is 1. The same call for the
        torque method finds how much stiffer the seed's torque chain needs the same springs
        to reach the same speed (notebook 08 explains why).
        """),
        code("""
        from jumplab.controller.model import TORQUE_METHOD_GAIN
        cal = jl.calibrate_stiffness(rig, method="energy")
        print(f"energy method: scale {cal.scale:.3f}: k = " +
              ", ".join(f"{k} {v / 1000:.1f} kN/m" for k, v in cal.stiffness.items()))
        print(f"greatest speed {cal.max_speed:.2f} m/s: long jump {cal.long_jump:.2f} m, "
              f"vertical {cal.vertical_jump:.2f} m")
        cal_t = jl.calibrate_stiffness(rig, method="torque")
        print(f"torque method: scale {cal_t.scale:.2f} (TORQUE_METHOD_GAIN = {TORQUE_METHOD_GAIN})")
        assert 3.12 <= cal.max_speed <= 3.85 and abs(cal.scale - 1) < 1e-3
        assert abs(cal_t.scale / TORQUE_METHOD_GAIN - 1) < 1e-3
        """),
        md("""
        Against people: a standing long jump is about 2-2.5 m for young adults and a standing
        vertical jump lifts the CoM 0.25-0.55 m. The seed's character, calibrated to its own
        ranges, jumps like a modest person vertically and short of one in length.
        """),
        md("""
        Leg stiffness, as measured in people (7-16 kN/m in hopping and running, Farley &
        Gonzalez 1996), is the vertical force on the whole leg per metre it shortens. For the
        character: plant the feet, lower the pelvis by h, and the secant stiffness of the
        crouch is $2E/h^2$ with E the elastic energy stored (both legs together).
        """),
        code("""
        from jumplab import ik
        crig = cal.rig
        pelvis = np.array(crig.root.offset, dtype=float)
        drops = np.linspace(0.02, 0.25, 12)
        p = np.repeat(pelvis[None], len(drops), 0)
        p[:, 1] -= drops
        planted = ik.plant_feet(crig, p)
        E = jl.muscles.total_energy(crig, planted.angles)
        k_leg = 2 * E / drops**2 / 2         # per leg
        fig, ax = plt.subplots(figsize=(6, 3))
        ax.plot(100 * drops, k_leg / 1000, "o-", label="character, per leg (secant)")
        ax.axhspan(7, 16, color="C2", alpha=0.2, label="people, 7-16 kN/m")
        ax.set_xlabel("crouch depth (cm)"); ax.set_ylabel("leg stiffness (kN/m)")
        ax.legend(fontsize=7)
        plt.show()
        lo, hi = k_leg.min() / 1000, k_leg.max() / 1000
        verdict = ("inside" if 7 <= lo and hi <= 16 else "overlapping" if lo <= 16 and hi >= 7
                   else "outside")
        print(f"per-leg secant stiffness {lo:.1f}-{hi:.1f} kN/m: {verdict} the human 7-16 kN/m")
        assert planted.reached.all() and np.all(k_leg > 0) and np.all(np.isfinite(k_leg))
        """),
        md("""
        A person's leg in hopping behaves close to one linear spring; the character's is a
        chain of joint springs whose moment arms change with the bend (notebook 03), so its
        secant stiffness changes with the crouch depth. The calibration sets only the
        greatest takeoff speed, not the leg stiffness: matching both would need a second
        constraint, on the anchor distances r.
        """),
        Ex("07.3", """
            E_need = float(eq.required_elastic_energy(70.0, [2.4, 2.4525], 0.25))
            answer_07_3 = 2 * E_need / (2 * 0.07**2)
            """),
    ]
    b.summary = [
        "The energy method compares stored elastic energy Σ ½kΔ² with the takeoff's needs.",
        "The seed's budget counts only ½Mv² and lets the CoM rise for free; the fuller one "
        "adds MgΔh, needs a deeper crouch and closes (stored ≈ kinetic + potential + left at "
        "takeoff), but on springs calibrated on the seed's budget it reaches less far.",
        "Calibration scales k to the seed's speed range; the character's leg stiffens as it "
        "bends, unlike a person's near-linear leg.",
    ]
    b.next_steps = [
        "Plan to a platform `(1.0, 0.3)` with both budgets and compare the crouch depths.",
        "Calibrate to a person's vertical jump speed (about 2.8 m/s) and replan.",
        "Notebook 08 puts the torque and energy methods side by side.",
    ]
    return b


# ==========================================================================================
# 08 torque against energy
# ==========================================================================================
@book(8)
def _nb08() -> Book:
    b = Book(8, objectives=[
        "plan the same targets with both methods and compare landing error, compute time, "
        "windup depth and energy used",
        "measure how sensitive each method is to the stiffness k and the windup time",
        "map the landing error over a grid of targets",
        "drive one target with sliders and see both jumps at once",
    ])
    b.cells += [
        md("""
        ## 1. The same targets, both methods
        """),
        code("""
        import time
        from jumplab.widgets.compare import windup_depth
        rig = jl.humanoid_2d()
        n_samples = scaled(256, 32)
        targets = [(0.4, 0.0), (0.8, 0.0), (0.6, 0.2), (0.8, -0.2)]
        rows = ["| target | method | landing error (mm) | plan time (s) | windup depth (cm) | elastic (J) |",
                "|---|---|---|---|---|---|"]
        results = {}
        for t in targets:
            for method in ("torque", "energy"):
                t0 = time.perf_counter()
                j = jl.plan_jump(rig, t, method=method, n_samples=n_samples)
                dt = time.perf_counter() - t0
                results[t, method] = (j, dt)
                rows.append(f"| {t} | {method} | {1000 * j.landing_error:.2f} | {dt:.3f} | "
                            f"{100 * windup_depth(j.motion):.1f} | {j.budget.elastic:.0f} |")
        display(Markdown("\\n".join(rows)))
        assert all(j.landing_error < 0.05 for j, _ in results.values())
        """),
        md("""
        Both land within a fraction of a millimetre. The elastic column differs tenfold, and
        not because the torque jump crouches deeper: the torque method runs the same springs
        `TORQUE_METHOD_GAIN` times stiffer. Section 2 says why.
        """),
        code("""
        torque, energy = results[(0.8, 0.0), "torque"][0], results[(0.8, 0.0), "energy"][0]
        fig, ax = plt.subplots(figsize=(7, 3))
        for j, c in ((torque, "C0"), (energy, "C1")):
            ax.plot(j.motion.com[:, 0], j.motion.com[:, 1], color=c, label=f"{j.method} CoM")
            ax.plot(j.motion.root_position[:, 0], j.motion.root_position[:, 1], ":", color=c,
                    label=f"{j.method} pelvis")
        ax.plot(0.8, 0.0, "r*", ms=12); ax.set_aspect("equal"); ax.legend(fontsize=7)
        ax.set_xlabel("x (m)"); ax.set_ylabel("y (m)")
        plt.show()
        """),
        Ex("08.1", """
            answer_08_1 = "torque" if torque.landing_error <= energy.landing_error else "energy"
            """, context="""
            rig = jl.humanoid_2d()
            torque = jl.plan_jump(rig, (0.8, 0.0), method="torque", n_samples=scaled(256, 32))
            energy = jl.plan_jump(rig, (0.8, 0.0), method="energy", n_samples=scaled(256, 32))
            """, check_args="torque=torque, energy=energy"),
        Ex("08.2", """
            answer_08_2 = torque.landing_error / max(energy.landing_error, 1e-12)
            """, check_args="torque=torque, energy=energy"),
        md("""
        ## 2. Energy used: where the torque chain's work goes

        Put both methods on the same springs, the rig's own (calibrated on the energy budget,
        notebook 07), and the torque method cannot jump at all:
        """),
        code("""
        from jumplab.controller import max_takeoff_speed
        from jumplab.controller.model import TORQUE_METHOD_GAIN, method_rig, rig_model
        v_energy = max_takeoff_speed(rig_model(rig), "energy")
        v_torque_same = max_takeoff_speed(rig_model(rig), "torque")
        v_torque = max_takeoff_speed(rig_model(method_rig(rig, "torque")), "torque")
        print(f"greatest takeoff speed on the rig's springs: energy {v_energy:.2f} m/s, "
              f"torque {v_torque_same:.2f} m/s")
        print(f"torque method on springs {TORQUE_METHOD_GAIN:.2f}× stiffer: {v_torque:.2f} m/s")
        assert v_torque_same < 0.5 * v_energy and abs(v_torque - v_energy) < 0.01
        """),
        md("""
        The seed's torque chain turns torque into motion muscle by muscle: a muscle's torque
        τ gives the mass m it supports an angular acceleration τ/(m r²), i.e. a tangential
        push F = τ/r, and the pushes of all muscles are summed into the body's acceleration
        (notebook 03). The pushes at the hip, knee and ankle point different ways (each is
        tangent to a different circle, about a different joint), so most of them cancel in
        the sum, and the springs' work, Σ τ dθ, is far more than the body receives. A body
        of linked segments obeying Newton's laws cannot do that: the work of its springs
        reappears as kinetic and potential energy. So this is an inconsistency of the seed's
        chain, like its 0/0 at a straight limb (notebook 02), not a physical loss. The seed
        found k by hand for each simulation; `jumplab` does the same once, with the factor
        `calibrate_stiffness(rig, method="torque")` finds (notebook 07), and the torque method
        runs its springs that much stiffer.

        Measure the share directly from each jump's budget: kinetic plus potential energy at
        takeoff over the elastic energy the springs released in the push (stored at the
        windup minus what is left at takeoff). The energy method is shown with the fuller
        budget, the one that pays for the rise, on targets it can reach with it:
        """),
        code("""
        budget_targets = [(0.3, 0.0), (0.5, 0.0), (0.4, 0.1), (0.5, -0.2)]
        variants = (("torque", "torque", {}), ("energy, fuller budget", "energy", {"energy_budget": "full"}),
                    ("energy, seed's budget", "energy", {}))
        rows = ["| target | method | stored (J) | released (J) | kinetic + potential (J) | share |",
                "|---|---|---|---|---|---|"]
        share = {}
        for t in budget_targets:
            for name, method, opts in variants:
                b_ = jl.plan_jump(rig, t, method=method, n_samples=n_samples, **opts).budget
                released = b_.elastic - b_.remaining
                share[t, name] = b_.required_full / released
                rows.append(f"| {t} | {name} | {b_.elastic:.0f} | {released:.0f} | "
                            f"{b_.required_full:.0f} | {share[t, name]:.2f} |")
        display(Markdown("\\n".join(rows)))
        s_t = np.array([share[t, "torque"] for t in budget_targets])
        s_f = np.array([share[t, "energy, fuller budget"] for t in budget_targets])
        s_s = np.array([share[t, "energy, seed's budget"] for t in budget_targets])
        print(f"torque chain: {100 * s_t.min():.0f}-{100 * s_t.max():.0f} % of the released work "
              "becomes kinetic + potential energy")
        print(f"energy method, fuller budget: {100 * s_f.min():.0f}-{100 * s_f.max():.0f} %")
        print(f"energy method, seed's budget: {100 * s_s.min():.0f}-{100 * s_s.max():.0f} %")
        assert np.all(s_t < 0.25)                        # most of the work is lost in the chain
        assert np.all((s_f > 0.75) & (s_f < 1.1))        # the budget closes
        assert np.all(s_s > 1.1)                         # the seed's budget: rise for free
        """),
        md("""
        Read the three rows of each target together. The torque chain keeps only the
        fraction printed above of the work its springs do; the rest vanishes in the
        cancelling pushes. The energy method with the fuller budget closes its books to
        within the slack of its crouch search. With the seed's budget it spends *more* than
        the springs released, by about the potential energy of the rise (notebook 07): the
        energy method has a gap of its own, just a smaller and opposite one.
        """),
        Ex("08.3", """
            answer_08_3 = (torque.budget.kinetic + torque.budget.potential) / (torque.budget.elastic - torque.budget.remaining)
            """, check_args="torque=torque"),
        md("""
        ## 3. Sensitivity to k and to the windup time

        Both methods need constants: the muscle stiffness and the windup time. Scale every k,
        or change the windup time, and replan. The panel keeps every setting you try on the
        right.
        """),
        code("""
        scales = [0.8, 1.0, 1.25] if quick() else [0.6, 0.8, 1.0, 1.25, 1.5, 2.0]
        windups = [0.2, 0.3, 0.45] if quick() else [0.15, 0.2, 0.3, 0.45, 0.6]
        sens_k = {m: [] for m in ("torque", "energy")}
        sens_t = {m: [] for m in ("torque", "energy")}
        for m in sens_k:
            for s in scales:
                try:
                    sens_k[m].append(jl.plan_jump(rig.with_stiffness(s), (0.8, 0.0), method=m,
                                                  n_samples=n_samples).landing_error)
                except jl.JumpLabError:
                    sens_k[m].append(np.nan)
            for tw in windups:
                try:
                    sens_t[m].append(jl.plan_jump(rig, (0.8, 0.0), method=m, t_windup=tw,
                                                  n_samples=n_samples).landing_error)
                except jl.JumpLabError:
                    sens_t[m].append(np.nan)
        fig, ax = plt.subplots(1, 2, figsize=(10, 3))
        for m, c in (("torque", "C0"), ("energy", "C1")):
            ax[0].plot(scales, 1000 * np.array(sens_k[m]), "o-", color=c, label=m)
            ax[1].plot(windups, 1000 * np.array(sens_t[m]), "o-", color=c, label=m)
        ax[0].set_xlabel("stiffness × default"); ax[1].set_xlabel("windup time (s)")
        for a in ax:
            a.set_ylabel("landing error (mm)"); a.legend(fontsize=7)
        plt.show()
        for m in sens_k:
            lost = [s for s, e in zip(scales, sens_k[m]) if not np.isfinite(e)]
            print(f"{m}: out of reach at k × {lost}" if lost else f"{m}: every stiffness reaches 0.8 m")
        stiff = np.array(scales) >= 1.0
        assert all(np.isfinite(np.array(sens_k[m])[stiff]).all() for m in sens_k)
        assert all(np.nanmax(sens_k[m]) < 1e-3 for m in sens_k)
        """),
        md("""
        Where a method can reach the target at all, the landing error stays below a
        millimetre: the thrust is solved for the target, whatever k and the windup time are.
        What k changes is whether the target is reachable (reach grows like √k, notebook
        09) and how deep the crouch must be.
        """),
        code("""
        from jumplab.widgets.compare import sensitivity_panel
        sens = sensitivity_panel(rig, k_scale=1.0, t_windup=0.3, x=0.8, n_samples=n_samples)
        sens
        """),
        code("""
        sens.set(k_scale=1.5)
        assert np.isfinite(sens.result["energy_error"])
        sens.set(k_scale=1.0)
        """),
        md("""
        ## 4. Landing error over a grid of targets
        """),
        code("""
        xs = np.linspace(0.3, 1.2, scaled(10, 4))
        ys = np.linspace(-0.3, 0.3, scaled(7, 3))
        maps = {m: np.full((len(ys), len(xs)), np.nan) for m in ("torque", "energy")}
        for m in maps:
            for i, y in enumerate(ys):
                for j, x in enumerate(xs):
                    try:
                        maps[m][i, j] = jl.plan_jump(rig, (float(x), float(y)), method=m,
                                                     n_samples=scaled(128, 16)).landing_error
                    except jl.JumpLabError:
                        pass
        fig, ax = plt.subplots(1, 2, figsize=(10, 3.2), sharey=True)
        for a, m in zip(ax, maps):
            im = a.pcolormesh(xs, ys, 1000 * maps[m], shading="nearest", cmap="magma_r")
            fig.colorbar(im, ax=a, label="landing error (mm)")
            a.set_title(m); a.set_xlabel("target x (m)")
        ax[0].set_ylabel("target y (m)")
        plt.show()
        print("reachable share:", {m: float(np.isfinite(v).mean()) for m, v in maps.items()})
        assert np.isfinite(maps["energy"]).any()
        """),
        md("""
        ## 5. One target, both jumps
        """),
        code("""
        from jumplab.widgets.compare import compare_panel
        both = compare_panel(rig, x=0.8, y=0.0, n_samples=n_samples)
        both
        """),
        code("""
        both.set(x=0.6, y=0.1)
        assert both.result["torque_error"] < 0.05 and both.result["energy_error"] < 0.05
        both.set(x=0.8, y=0.0)
        """),
    ]
    b.summary = [
        "Both methods land on target; the thrust solve refines whatever the windup chose.",
        "They differ in what they sample for (acceleration against energy), hence in windup "
        "depth, stored energy and planning time.",
        "On the same springs the energy method's budget closes (with the fuller budget), while "
        "the seed's torque chain turns only a small share of its springs' work into motion and "
        "needs them TORQUE_METHOD_GAIN ≈ 16.9× stiffer: an inconsistency of the chain, not a "
        "physical loss.",
        "The stiffness and the windup time change what is reachable and how deep the crouch is.",
    ]
    b.next_steps = [
        "Repeat the grid with `form=\"seed\"` for the torque method.",
        "Map the error for the 3D rig with targets to the side.",
        "Notebook 09 shows the limitations of both.",
    ]
    return b


# ==========================================================================================
# 09 limitations
# ==========================================================================================
@book(9)
def _nb09() -> Book:
    b = Book(9, objectives=[
        "see what per-frame keying can do that the controller cannot",
        "see which constants the controller needs and how sensitive it is to them",
        "see the missing upper body and the missing patella in the model",
        "see what happens at the edges: unreachable targets and very short windups",
    ])
    b.cells += [
        md("""
        ## 1. Per-frame keying against the controller

        An animator keying every frame can make the character hang at the top of a jump, as
        cartoons do. The controller cannot: in the air the CoM is ballistic, so its energy and
        horizontal momentum are conserved, and the flight is a parabola fixed at takeoff.
        """),
        code("""
        rig = jl.humanoid_2d()
        n_samples = scaled(256, 32)
        jump = jl.plan_jump(rig, (1.0, 0.0), method="energy", n_samples=n_samples)
        m = jump.motion
        air = np.array([s is jl.Stage.IN_AIR for s in m.stages])
        E = eq.flight_energy(rig.mass, m.com[air], m.com_velocity[air])
        px = eq.horizontal_momentum(rig.mass, m.com_velocity[air])
        print(f"in the air: energy varies by {np.ptp(E):.2e} J, horizontal momentum by {np.ptp(px):.2e}")

        # a keyed 'hang time' jump: the same start and end, but the CoM pauses at the top
        t = np.linspace(0, 1, 60)
        ease = t - 0.12 * np.sin(2 * np.pi * t)                  # slow in the middle
        keyed_x = m.com[air][0, 0] + (m.com[air][-1, 0] - m.com[air][0, 0]) * ease
        keyed_y = m.com[air][0, 1] + 4 * (m.com[air][:, 1].max() - m.com[air][0, 1]) * ease * (1 - ease)
        fig, ax = plt.subplots(figsize=(6, 3))
        ax.plot(m.com[air, 0], m.com[air, 1], "o", ms=3, label="controller (ballistic)")
        ax.plot(keyed_x, keyed_y, "x", ms=4, label="keyed hang (evenly timed frames)")
        ax.legend(fontsize=7); ax.set_aspect("equal"); plt.show()
        dt = t[1] * jump.t_air
        vx = np.gradient(keyed_x, dt)
        print(f"the keyed jump's horizontal speed varies by {np.ptp(vx):.2f} m/s: no ballistic body does that")
        assert np.ptp(E) < 1e-6 * E.mean() and np.ptp(px) < 1e-6 and np.ptp(vx) > 0.5
        """),
        md("""
        ## 2. The constants it needs, and how sensitive it is

        The controller needs the muscle stiffness, the anchor distances, the windup time, the
        body's masses and g. Change one and what the character can reach changes with it.
        """),
        code("""
        from jumplab.controller import max_takeoff_speed
        from jumplab.controller.model import rig_model
        cal = jl.calibrate_stiffness(rig, method="energy")     # the seed's range, notebook 07
        scales = np.array([0.5, 0.75, 1.0, 1.5, 2.0])
        v_energy = [max_takeoff_speed(rig_model(cal.rig.with_stiffness(s)), "energy")
                    for s in scales]
        reach = eq.max_flat_distance(np.array(v_energy))
        for s, v, r in zip(scales, v_energy, reach):
            print(f"calibrated k × {s:4.2f}: greatest speed {v:.2f} m/s, flat reach {r:.2f} m")
        assert np.allclose(np.array(v_energy) / v_energy[2], np.sqrt(scales), rtol=1e-6)
        """),
        md("""
        Reach grows like √k. The panel replans one target as you scale k, change the windup
        time or move the target; watch which numbers move. The landing error hardly does,
        because the thrust is solved for the target; the crouch depth follows k, and the
        acceleration the seed's formula asks of the windup follows 1/t_windup.
        """),
        code("""
        from jumplab.widgets.compare import sensitivity_panel
        sens = sensitivity_panel(rig, k_scale=1.0, t_windup=0.3, x=1.0, n_samples=n_samples)
        sens
        """),
        code("""
        sens.set(k_scale=0.5, x=1.6)
        print(sens.result["message"] or "reachable")
        sens.set(k_scale=1.0, x=1.0)
        assert np.isfinite(sens.result["energy_error"])
        """),
        md("""
        ## 3. No upper body

        The rig has a spine, a head and arms, but muscles only across the hips, knees and
        ankles. The arms do not swing (people gain about a tenth of their jump from the arm
        swing) and the upper body only leans for balance.
        """),
        code("""
        muscled = {rig.dof_names[rig.dof_index(m.joints[1] + ".flex")] for m in rig.muscles}
        unmuscled = [d for d in rig.dof_names if d not in muscled]
        print("dofs with a muscle:", sorted(muscled))
        print("dofs without:", unmuscled)
        arms = [rig.dof_index(d) for d in rig.dof_names if d.startswith(("shoulder", "elbow"))]
        print("arm angles move by", np.ptp(jump.motion.angles[:, arms], axis=0), "rad")
        assert np.allclose(np.ptp(jump.motion.angles[:, arms], axis=0), 0.0)
        """),
        md("""
        ## 4. No patella

        The seed's muscle is a straight spring between its anchors; as the knee bends the
        anchors come closer, so to extend the knee the spring must **push**. Real extensors
        only pull: the quadriceps' tendon wraps over the kneecap (patella), which keeps its
        line of action in front of the knee, so pulling extends it.
        """),
        code("""
        from jumplab.widgets.muscles import muscle_geometry
        fig, ax = plt.subplots(1, 2, figsize=(9, 3.2))
        for deg, c in ((0, "0.6"), (60, "C0"), (110, "C1")):
            g = muscle_geometry(0.12, np.radians(deg))
            ax[0].plot(*g["joints"].T, "-o", color=c, lw=2, label=f"{deg}°")
            ax[0].plot(*g["anchors"].T, "-", color="C3")
        ax[0].set_aspect("equal"); ax[0].legend(fontsize=7); ax[0].set_title("the spring (red) shortens")
        knee = rig.muscles[[mm.name for mm in rig.muscles].index("knee_l")]
        th = np.radians(np.arange(0, 121))
        q = np.zeros((len(th), rig.n_dof)); q[:, rig.dof_index("knee_l.flex")] = th
        F = jl.muscles.forces(rig, q)[:, [mm.name for mm in rig.muscles].index("knee_l")]
        ax[1].plot(np.degrees(th), F / 1000)
        ax[1].set_xlabel("knee flexion (deg)"); ax[1].set_ylabel("spring force (kN, + = pushing)")
        plt.show()
        assert np.all(F[1:] > 0)       # compressed: the model's knee muscle pushes
        """),
        md("""
        ## 5. What breaks at the edges

        **Unreachable targets** raise `UnreachableTargetError`, which says how far the
        character can reach in that direction instead of returning a wrong jump:
        """),
        code("""
        from jumplab.controller.model import rig_model
        v_max = jl.controller.max_takeoff_speed(rig_model(rig), "energy")
        too_far = 1.5 * float(eq.max_flat_distance(v_max))      # half as far again as it can
        try:
            jl.plan_jump(rig, (too_far, 0.0), method="energy")
            raise AssertionError(f"a {too_far:.1f} m jump should be out of reach")
        except jl.UnreachableTargetError as error:
            err = error
            print(err)
        assert err.max_speed > 0 and err.farthest[0] < too_far
        """),
        Ex("09.1", "answer_09_1 = err.max_speed**2 / 9.81", context="""
            from jumplab.controller.model import rig_model
            rig = jl.humanoid_2d()
            v_max = jl.controller.max_takeoff_speed(rig_model(rig), "energy")
            try:
                jl.plan_jump(rig, (1.5 * float(eq.max_flat_distance(v_max)), 0.0), method="energy")
            except jl.UnreachableTargetError as error:
                err = error
            """, check_args="err=err"),
        md("""
        **Very short windups.** The seed's windup acceleration is $(v_0 - v_{initial})/t_{windup}$:
        halve the windup time and the acceleration doubles. Nothing in the model limits how fast
        the crouch itself may happen, so the controller plans even a 10 ms windup: the same
        deep crouch, reached within a single frame at a speed no body has (the pelvis jumps
        down between two frames at 60 fps). The landing is still on target, because the push
        after the crouch is the same; only a windup time of zero or less is refused.
        """),
        code("""
        v0 = jump.planned_velocity
        steps = []
        for tw in (0.3, 0.1, 0.05, 0.01):
            a = eq.windup_acceleration(v0, None, tw)
            j = jl.plan_jump(rig, (1.0, 0.0), method="energy", t_windup=tw, n_samples=n_samples)
            mw = j.motion
            wind = np.array([s is jl.Stage.WINDUP for s in mw.stages])
            drop = mw.root_position[0, 1] - j.windup.pelvis[1]     # standing to the crouch
            step = np.abs(np.diff(mw.root_position[:wind.sum() + 1, 1])).max()
            steps.append(step / drop)
            assert mw.root_position[wind, 1].max() <= mw.root_position[0, 1] + 1e-9
            print(f"t_windup = {tw:5.2f} s: seed's |a| = {np.linalg.norm(a):6.1f} m/s^2 "
                  f"({np.linalg.norm(a) / 9.81:4.1f} g), {wind.sum():2d} windup frames, "
                  f"crouch {100 * drop:.1f} cm at {drop / tw:5.2f} m/s on average, the pelvis "
                  f"drops up to {100 * step:.1f} cm in one frame; landing error {j.landing_error:.1e} m")
        assert steps[0] < 0.5 and steps[-1] > 0.9      # the whole crouch in one frame
        try:
            jl.plan_jump(rig, (1.0, 0.0), t_windup=0.0)
            raise AssertionError("a zero windup time should be refused")
        except jl.JumpLabError as e:
            print("t_windup = 0:", e)
        """),
        Ex("09.2", "answer_09_2 = 3.5 / 20.0"),
    ]
    b.summary = [
        "In the air the controller's CoM is ballistic: no hang time or mid-air changes that "
        "per-frame keying can give.",
        "Reach scales as √k: the constants decide what is possible.",
        "Only the legs have muscles; the straight-line knee muscle pushes, where a real one "
        "pulls over the patella.",
        "Unreachable targets and impossible windup times raise errors that say why.",
    ]
    b.next_steps = [
        "Find the shortest windup time the controller accepts for a 1 m jump.",
        "Give the arms a muscle in a copy of the rig and see whether the windup uses it.",
        "Notebook 10 shows every way of seeing the jump.",
    ]
    return b


# ==========================================================================================
# 10 visualisation
# ==========================================================================================
@book(10)
def _nb10() -> Book:
    b = Book(10, objectives=[
        "draw every visualisation of the seed (trails, ghosts, composites, frame strips, "
        "animations, gizmos and handles) in 2D and in 3D",
        "know when each one helps, with the seed's own judgements",
    ])
    b.cells += [
        md("""
        One drawing interface serves 2D and 3D: `jl.viz.make_scene(dim)` makes a scene and the
        same calls draw on it. The pyvista backend (`backend="pyvista"`) renders the same
        calls in 3D off screen; most cells here use matplotlib for both dimensions, and the
        ghosts are drawn once more with pyvista.
        """),
        code("""
        from jumplab import viz
        n_samples = scaled(256, 32)
        jump2 = jl.plan_jump(jl.humanoid_2d(), (1.0, 0.0), method="energy", n_samples=n_samples)
        jump3 = jl.plan_jump(jl.humanoid_3d(), (0.9, 0.0, 0.3), method="energy", n_samples=n_samples)

        def pair(draw, title):
            images = []
            for j in (jump2, jump3):
                scene = viz.make_scene(j.motion.dim, size=(420, 300))
                box = viz.view.world_box(j.motion, j.target)
                viz.view.draw_ground(scene, box)
                draw(scene, j)
                scene.fit(box)
                images.append(scene.image())
                scene.close()
            fig, ax = plt.subplots(1, 2, figsize=(10, 3.4))
            for a, im, d in zip(ax, images, ("2D", "3D")):
                a.imshow(im); a.set_axis_off(); a.set_title(f"{title} ({d})")
            plt.show()
            return images
        """),
        md("""
        ## Trails

        Marker particles dropped at a joint at a fixed rate. The seed: questionably useful for
        the windup and thrust, **good for tracing the in-air path**, and it shows IK twisting.
        """),
        code("""
        imgs = pair(lambda s, j: viz.draw_trail(s, j.motion, com=True), "trails")
        assert all(im.std() > 0 for im in imgs)
        """),
        Ex("10.1", 'answer_10_1 = "trails"'),
        md("""
        ## Ghosts

        A copy of the whole character every few frames. Messy and busy, but it **shows issues
        in timing and positioning**: bunched ghosts are slow frames, spread ones fast.
        """),
        code("""
        imgs = pair(lambda s, j: viz.draw_ghosts(s, j.motion, every=6), "ghosts")
        """),
        md("""
        The same calls on the pyvista backend draw the 3D ghosts as tubes, rendered off screen
        (in JupyterLab, `scene.show()` opens it interactively when trame is installed).
        """),
        code("""
        scene = viz.make_scene(3, backend="pyvista", size=(480, 360))
        box = viz.view.world_box(jump3.motion, jump3.target)
        viz.view.draw_ground(scene, box)
        viz.draw_ghosts(scene, jump3.motion, every=6)
        scene.fit(box)
        tubes = scene.image()
        scene.close()
        fig, ax = plt.subplots(figsize=(5, 3.8))
        ax.imshow(tubes); ax.set_axis_off(); ax.set_title("ghosts (3D, pyvista)")
        plt.show()
        assert tubes.shape[:2] == (360, 480) and tubes.std() > 5     # rendered, not blank
        """),
        Ex("10.2", 'answer_10_2 = "ghosts"'),
        md("""
        ## Composites

        A few key frames composited into one picture, with similar strengths and weaknesses
        to ghosts but less clutter.
        """),
        code("""
        imgs = pair(lambda s, j: viz.draw_composite(s, j.motion), "composite")
        """),
        md("""
        ## Frame sequences (strips), for print

        Animated GIFs only work in digital formats; for print the seed uses sequences of
        frames, which take space and make the reader glance between frames.
        """),
        code("""
        display(viz.frame_sequence(jump2.motion, n=6, jump=jump2))
        display(viz.frame_sequence(jump3.motion, n=6, jump=jump3))
        """),
        md("""
        ## Animations

        `viz.animate` returns a matplotlib animation (`.to_jshtml()` plays it in the notebook);
        `viz.write_gif` writes a GIF.
        """),
        code("""
        from IPython.display import HTML
        anim = viz.animate(jump3.motion, jump=jump3, fps=scaled(30, 5), size=(420, 300))
        HTML(anim.to_jshtml())
        """),
        Ex("10.3", """
            answer_10_3 = sum(1 for s in jump2.motion.stages if s is jl.Stage.IN_AIR)
            """, context="""
            jump2 = jl.plan_jump(jl.humanoid_2d(), (1.0, 0.0), method="energy",
                                 n_samples=scaled(256, 32))
            """, check_args="jump=jump2"),
        md("""
        ## Gizmos

        Unity's gizmos drew vectors and samples for debugging: here the CoM velocity and
        acceleration, the muscle forces, the support polygon and the windup's sample cloud.
        """),
        code("""
        def gizmos(s, j):
            k = int(np.argmax([st is jl.Stage.THRUST for st in j.motion.stages])) + 2
            viz.draw_character(s, j.motion, k)
            viz.draw_vector(s, j.motion, k, "velocity")
            viz.draw_vector(s, j.motion, k, "acceleration")
            viz.draw_muscle_forces(s, j.motion, k)
            viz.draw_support(s, j.motion, k)
            viz.draw_windup_cloud(s, j.windup)
            viz.draw_target(s, j.target)
            viz.draw_path(s, j.path)
        imgs = pair(gizmos, "gizmos")
        """),
        md("""
        ## Handles

        Unity's handles showed and edited the joint constraints. `draw_limits` draws each
        joint's limits as an arc; `limit_editor` gives sliders that rebuild the rig with new
        limits.
        """),
        code("""
        imgs = pair(lambda s, j: (viz.draw_character(s, j.motion, 0),
                                  viz.draw_limits(s, j.motion.rig)), "handles: joint limits")
        editor = viz.limit_editor(jl.humanoid_2d(), dofs=["knee_l.flex", "hip_l.flex"])
        editor.widget
        """),
        md("""
        ## Which one when

        | visualisation | good for | the seed's judgement |
        |---|---|---|
        | trails | the in-air path, IK twisting | questionable for windup and thrust |
        | ghosts | timing and positioning | messy and busy |
        | composites | a few key poses in one picture | like ghosts |
        | frame strips | print | space-consuming, the eye must jump between frames |
        | animations | screens, the whole motion | digital formats only |
        | gizmos | vectors, samples, support: debugging | - |
        | handles | joint limits, editing them | - |

        Step through a jump with the frame panel to combine them:
        """),
        code("""
        from jumplab.widgets.compare import frame_panel
        frames = frame_panel(jump3)
        frames
        """),
        code("""
        frames.set(frame=jump3.motion.n_frames // 2)
        assert frames.result["frame"] == jump3.motion.n_frames // 2
        """),
    ]
    b.summary = [
        "Trails trace flight; ghosts and composites show timing; strips are for print; "
        "animations for screens; gizmos and handles for debugging and editing.",
        "The same calls draw 2D and 3D scenes (matplotlib, or pyvista in 3D).",
    ]
    b.next_steps = [
        "Draw a trail of the ankles (`joints=[\"ankle_l\", \"ankle_r\"]`) to see IK twisting.",
        "Write a GIF of a jump with `viz.write_gif`.",
        "Notebook 11 goes beyond the seed.",
    ]
    return b


# ==========================================================================================
# 11 beyond the seed
# ==========================================================================================
@book(11)
def _nb11() -> Book:
    b = Book(11, objectives=[
        "plan a jump by its apex height (the seed's future work)",
        "jump over an obstacle by changing the air time",
        "export a jump as BVH for Blender, Maya or MotionBuilder",
    ])
    b.cells += [
        md("""
        ## 1. Jumping by apex height

        Give the height of the CoM's apex above takeoff instead of the air time:
        $v_{0y} = \\sqrt{2 g H}$, the air time is the later root of the flight to the landing
        height, and the horizontal speed covers the distance in that time.
        """),
        code("""
        display(derivation(eq.apex_vertical_speed, H=0.5))
        display(derivation(eq.apex_air_time, steps=False, H=0.5, dy=0.0))
        """),
        Ex("11.1", "answer_11_1 = float(eq.apex_vertical_speed(0.5))"),
        Ex("11.2", "answer_11_2 = float(eq.apex_air_time(0.5, 0.0))"),
        code("""
        rig = jl.humanoid_2d()
        n_samples = scaled(256, 32)
        heights = [0.25, 0.35, 0.45]
        fig, ax = plt.subplots(figsize=(7, 3))
        for H in heights:
            j = jl.plan_jump(rig, (0.8, 0.0), method="energy", apex_height=H, n_samples=n_samples)
            air = np.array([s is jl.Stage.IN_AIR for s in j.motion.stages])
            rise = j.motion.com[air, 1].max() - j.motion.com[np.argmax(air), 1]
            ax.plot(j.motion.com[:, 0], j.motion.com[:, 1], label=f"H = {H} m (t_air {j.t_air:.2f} s)")
            print(f"apex {H} m: air time {j.t_air:.3f} s, CoM rise over takeoff {rise:.3f} m, "
                  f"landing error {j.landing_error:.1e} m")
            assert j.landing_error < 0.01 and abs(rise - H) < 0.03
        ax.set_aspect("equal"); ax.legend(fontsize=7); ax.set_xlabel("x (m)"); ax.set_ylabel("CoM y (m)")
        ax.set_title("CoM paths of apex-height jumps to 0.8 m")
        plt.show()
        """),
        md("""
        The CoM's rise over its takeoff height comes within a few centimetres of H, not
        exactly H: H fixes the planned air time, and the thrust, which leaves the ground from
        a different point than the standing CoM the plan started from, aims the real takeoff
        to land on the target in that air time (notebook 00 shows the same for the least-speed
        jump).
        """),
        code("""
        from jumplab.widgets.path import apex_panel
        apex = apex_panel(dx=0.8, dy=0.0, H=0.35)
        apex
        """),
        code("""
        apex.set(H=0.6)
        assert abs(apex.result["apex"] - 0.6) < 0.01
        apex.set(H=0.35)
        """),
        md("""
        ## 2. Jumping over an obstacle

        The seed jumps over things "by changing times". On a flat jump of air time T the CoM
        is $g T^2 u(1-u)/2$ above its takeoff height at the fraction u of the way, so an
        obstacle of height h at u needs $T \\ge \\sqrt{2h / (g u (1-u))}$.
        """),
        code("""
        from jumplab.widgets.path import obstacle_panel, clearance_air_time
        hurdle = obstacle_panel(length=1.0, x_obstacle=0.5, height=0.3, t_air=0.45)
        hurdle
        """),
        code("""
        hurdle.set(t_air=hurdle.result["t_star"])
        assert not hurdle.result["clears"]            # the least-speed flight hits it
        hurdle.set(t_air=hurdle.result["t_min"] + 0.01)
        assert hurdle.result["clears"]
        """),
        md("""
        Plan the real jump with the clearing air time and check the CoM in its motion clears
        the obstacle (here measured on the CoM, as the panel does):
        """),
        code("""
        h_obstacle, x_obstacle, length = 0.3, 0.5, 1.0
        T = clearance_air_time(length, x_obstacle, h_obstacle) * 1.02
        j_low = jl.plan_jump(rig, (length, 0.0), method="energy", n_samples=n_samples)
        try:
            j_high = jl.plan_jump(rig, (length, 0.0), method="energy", t_air=T, n_samples=n_samples)
        except jl.UnreachableTargetError as e:
            print("out of reach with this air time:", e)
            raise
        def height_over(j):
            m = j.motion
            air = np.array([s is jl.Stage.IN_AIR for s in m.stages])
            takeoff_y = m.com[np.argmax(air), 1]
            x0 = m.com[np.argmax(air), 0]
            return float(np.interp(x0 + x_obstacle, m.com[air, 0], m.com[air, 1]) - takeoff_y)
        print(f"least-speed jump (t_air {j_low.t_air:.2f} s): CoM {height_over(j_low):.2f} m over takeoff at the obstacle")
        print(f"clearing jump    (t_air {j_high.t_air:.2f} s): CoM {height_over(j_high):.2f} m")
        assert height_over(j_high) >= h_obstacle - 0.01 > height_over(j_low)
        """),
        Ex("11.3", """
            from jumplab.widgets.path import clearance_air_time
            answer_11_3 = clearance_air_time(1.2, 0.6, 0.4)
            """),
        md("""
        ## 3. Exporting to Blender as BVH

        `jl.bvh.write_bvh` writes the motion as BVH (Y up, metres, three rotation channels
        per joint in degrees, `{` on its own line, which Blender's line-based importer
        needs). Reading it back gives the same joint positions.
        """),
        code("""
        import tempfile, pathlib
        out = pathlib.Path(tempfile.mkdtemp()) / "jump.bvh"
        jl.bvh.write_bvh(j_high.motion, out)
        text = out.read_text()
        print("\\n".join(text.splitlines()[:12]))
        print("...")
        print("\\n".join(l for l in text.splitlines() if l.startswith(("MOTION", "Frames", "Frame Time"))))
        back = jl.bvh.read_bvh(out)
        frame_time = float([l for l in text.splitlines() if l.startswith("Frame Time")][0].split()[-1])
        assert abs(frame_time - 1 / j_high.motion.fps) < 1e-6
        # the file's own forward kinematics gives back the jump's joint positions
        bvh_positions, _ = back.fk()
        order = [back.names.index(n) for n in j_high.motion.rig.names]
        gap = np.abs(bvh_positions[:, order, :2] - j_high.motion.positions).max()
        print(f"{back.n_frames} frames read back; largest joint-position difference {gap:.1e} m")
        assert back.n_frames == j_high.motion.n_frames and gap < 1e-6
        """),
        md("""
        In Blender: *File → Import → Motion Capture (.bvh)*, scale 1, forward -Z or X to taste,
        up Y.
        """),
        Ex("11.4", "answer_11_4 = 1 / 60"),
    ]
    b.summary = [
        "By apex height: v0y = sqrt(2gH), air time the later root; the controller takes "
        "`apex_height=`.",
        "An obstacle of height h at fraction u of a flat jump needs T ≥ sqrt(2h/(g u (1-u))).",
        "`jl.bvh.write_bvh` exports any jump for Blender, Maya or MotionBuilder.",
    ]
    b.next_steps = [
        "Plan a 3D jump over an obstacle to the side and export it.",
        "Add a flip: what would the in-air stage need that it does not have?",
        "Back to [00 start here](00-start-here.ipynb) for the contents.",
    ]
    return b


# ==========================================================================================
def build(numbers: list[int] | None = None) -> list[Path]:
    """Write the notebooks ``numbers`` (all by default); return the paths written."""
    written = []
    for n in sorted(numbers or BOOKS):
        if n not in BOOKS:
            raise SystemExit(f"no notebook {n:02d} here (known: {sorted(BOOKS)})")
        b = BOOKS[n]()
        path = NOTEBOOKS_DIR / f"{b.stem}.ipynb"
        _write(b.student_cells(), path)
        written.append(path)
        if any(isinstance(c, Ex) for c in b.cells):
            spath = SOLUTIONS_DIR / f"{b.stem}-solutions.ipynb"
            _write(b.solution_cells(), spath)
            written.append(spath)
    return written


def main(argv: list[str]) -> int:
    numbers = [int(a) for a in argv] or None
    for p in build(numbers):
        print(f"wrote {p.relative_to(ROOT)}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main(sys.argv[1:]))
