"""Self-checks for the notebook exercises.

Every exercise has a key ``"NN.i"`` (notebook NN, exercise i) and a checker. Its text lives
once, in the notebook's source ``notebooks/source/NN-name.py``: the cell tagged ``exercise``,
headed ``### Exercise NN.i: title``. A student writes an answer and calls :func:`check`; the
result says whether it is right and, if not, what to look at (a targeted hint when the answer
matches a common mistake, such as the seed's torque instead of the true one, degrees for
radians or the vertical reach for the long jump). An answer left as ``...`` (or ``None``)
reports "not answered yet" and never raises, so a student copy of a notebook runs top to
bottom before anything is filled in.

Expected values are computed when checked, from the numbers in the exercise's text or from
objects the notebook passes in (``check("08.1", answer, torque=jump_t, energy=jump_e)``),
never stored.

>>> r = check("02.1", ...)
>>> r.status, r.correct
('not answered', False)
>>> check("02.1", 2 * 0.12 * np.cos(np.pi / 4)).correct
True
>>> print(check("02.1", 0.12 * np.cos(np.pi / 4)).message)
Not yet: You seem to have left out the factor 2 in s = 2 r cos(θ/2).
"""

from __future__ import annotations

import html
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from .errors import JumpLabError

__all__ = ["NOT_ANSWERED", "Exercise", "CheckResult", "EXERCISES", "check", "exercise",
           "for_notebook"]

#: What an unanswered exercise holds: ``answer = ...``.
NOT_ANSWERED = Ellipsis

G = 9.81


@dataclass(frozen=True)
class CheckResult:
    """The outcome of :func:`check`.

    Attributes
    ----------
    key : str
        The exercise, ``"NN.i"``.
    status : str
        ``"correct"``, ``"wrong"`` or ``"not answered"``.
    message : str
        What to tell the student.
    """

    key: str
    status: str
    message: str

    @property
    def correct(self) -> bool:
        """True when the answer is right."""
        return self.status == "correct"

    @property
    def answered(self) -> bool:
        """False while the answer is still ``...`` or ``None``."""
        return self.status != "not answered"

    def __bool__(self) -> bool:
        return self.correct

    def __str__(self) -> str:
        return f"Exercise {self.key}: {self.message}"

    def _repr_html_(self) -> str:
        colour = {"correct": "#1a7f37", "wrong": "#b35900", "not answered": "#57606a"}[self.status]
        mark = {"correct": "&#10004;", "wrong": "&#10008;", "not answered": "&#8230;"}[self.status]
        return (f'<div style="border-left:4px solid {colour};padding:4px 8px">'
                f'<b style="color:{colour}">{mark} Exercise {html.escape(self.key)}</b>: '
                f"{html.escape(self.message)}</div>")


@dataclass(frozen=True)
class Exercise:
    """One exercise and how to check it.

    Attributes
    ----------
    key : str
        ``"NN.i"``.
    kind : str
        ``"number"`` (a scalar), ``"vector"`` (an array), ``"choice"`` (one of ``choices``).
    expected : callable
        ``expected(**context)`` -> the right answer.
    hint : str
        What to look at when the answer is wrong and matches no known mistake.
    unit : str
        Unit the answer is asked in ("m", "J", "deg", ...), for the messages.
    rtol, atol : float
        Tolerances for numbers and vectors.
    mistakes : tuple of (callable, str)
        Common wrong answers: ``value(**context)`` and the hint to give when the answer is
        close to it.
    choices : tuple of str
        The options of a choice exercise (compared case-insensitively).
    needs : tuple of str
        Names of the context objects :func:`check` must be given.
    """

    key: str
    kind: str
    expected: Callable[..., Any]
    hint: str
    unit: str = ""
    rtol: float = 0.01
    atol: float = 0.0
    mistakes: tuple[tuple[Callable[..., Any], str], ...] = ()
    choices: tuple[str, ...] = ()
    needs: tuple[str, ...] = ()
    aliases: dict[str, str] = field(default_factory=dict)

    def solution(self, **context: Any) -> Any:
        """The right answer (for instructors and tests)."""
        self._require(context)
        return self.expected(**context)

    def _require(self, context: dict[str, Any]) -> None:
        missing = [n for n in self.needs if n not in context]
        if missing:
            raise JumpLabError(
                f"exercise {self.key} needs {', '.join(self.needs)} passed to check(); "
                f"missing: {', '.join(missing)}")

    # -- checking ---------------------------------------------------------------------------
    def check(self, answer: Any, **context: Any) -> CheckResult:
        if answer is NOT_ANSWERED or answer is None:
            return CheckResult(self.key, "not answered",
                               "not answered yet - replace the ... with your answer"
                               + (f" (in {self.unit})" if self.unit else "") + ".")
        self._require(context)
        want = self.expected(**context)
        if self.kind == "choice":
            return self._check_choice(answer, want, context)
        try:
            got = np.asarray(answer, dtype=float)
        except (TypeError, ValueError):
            return self._wrong(f"expected a number{self._in_unit()}, got {answer!r}.")
        want_a = np.asarray(want, dtype=float)
        if got.shape != want_a.shape:
            what = "a single number" if want_a.ndim == 0 else f"an array of shape {want_a.shape}"
            return self._wrong(f"expected {what}{self._in_unit()}, got shape {got.shape}.")
        if not np.all(np.isfinite(got)):
            return self._wrong("the answer holds NaN or inf. " + self.hint)
        if self._close(got, want_a):
            return CheckResult(self.key, "correct", f"correct{self._value_text(got)}.")
        for value, hint in self._all_mistakes():
            try:
                wrong = np.asarray(value(**context), dtype=float)
            except (JumpLabError, ValueError, ZeroDivisionError, FloatingPointError):
                continue
            if wrong.shape == got.shape and self._close(got, wrong):
                return self._wrong(hint)
        return self._wrong(self.hint)

    def _close(self, got: np.ndarray, want: np.ndarray) -> bool:
        return bool(np.allclose(got, want, rtol=self.rtol, atol=self.atol))

    def _all_mistakes(self):
        yield from self.mistakes
        if self.unit == "deg":
            yield (lambda **c: np.radians(self.expected(**c)),
                   "You gave radians; this exercise asks for degrees (np.degrees converts).")
        if self.unit == "m":
            yield (lambda **c: 100.0 * np.asarray(self.expected(**c)),
                   "That looks like centimetres; give the answer in metres.")

    def _in_unit(self) -> str:
        return f" (in {self.unit})" if self.unit else ""

    def _value_text(self, got: np.ndarray) -> str:
        unit = f" {self.unit}" if self.unit and self.unit != "-" else ""
        if got.ndim == 0:
            return f": {float(got):.4g}{unit}"
        return ": " + np.array2string(got, precision=4, separator=", ") + unit

    def _wrong(self, text: str) -> CheckResult:
        return CheckResult(self.key, "wrong", f"Not yet: {text}")

    def _check_choice(self, answer: Any, want: Any, context: dict[str, Any]) -> CheckResult:
        got = _choice_text(answer)
        options = [c.lower() for c in self.choices]
        got = self.aliases.get(got, got)
        if got not in options:
            return self._wrong(f"{answer!r} is not one of the options: "
                               f"{', '.join(self.choices)}.")
        if got == _choice_text(want):
            return CheckResult(self.key, "correct", f"correct: {got}.")
        for value, hint in self.mistakes:
            if got == _choice_text(value(**context)):
                return self._wrong(hint)
        return self._wrong(self.hint)


def _choice_text(value: Any) -> str:
    label = getattr(value, "label", None)  # a jumplab Stage
    return str(label if label is not None else value).strip().lower()


#: key -> Exercise, in notebook order.
EXERCISES: dict[str, Exercise] = {}


def _add(ex: Exercise) -> Exercise:
    if ex.key in EXERCISES:
        raise TypeError(f"exercise {ex.key} defined twice")
    EXERCISES[ex.key] = ex
    return ex


def exercise(key: str) -> Exercise:
    """The exercise ``key``.

    >>> exercise("04.4").unit
    'm'
    """
    try:
        return EXERCISES[key]
    except KeyError:
        raise JumpLabError(f"no exercise {key!r}; known: {', '.join(EXERCISES)}") from None


def for_notebook(number: int | str) -> list[Exercise]:
    """The exercises of notebook ``number``, in order.

    >>> [e.key for e in for_notebook(0)]
    ['00.1', '00.2', '00.3', '00.4']
    """
    prefix = f"{int(number):02d}."
    return [e for k, e in EXERCISES.items() if k.startswith(prefix)]


def check(key: str, answer: Any, **context: Any) -> CheckResult:
    """Check ``answer`` to exercise ``key``; pass the objects the exercise ``needs``.

    Returns a :class:`CheckResult` (shown in colour in a notebook). Never raises for an
    unanswered (``...``) or wrongly shaped answer; raises :class:`~jumplab.errors.JumpLabError`
    for an unknown key or a missing context object, which are mistakes in the notebook.

    >>> check("04.4", 3.5**2 / 9.81).status
    'correct'
    >>> print(check("04.4", 3.5**2 / (2 * 9.81)).message)
    Not yet: That is the vertical reach v²/(2g); the flat reach is twice it, v²/g.
    """
    return exercise(key).check(answer, **context)


# ============================================================================================
# The checkers; each exercise's text is in its notebook's source. Angles in those texts are
# degrees; answers are SI unless the unit says otherwise.
# ============================================================================================

def _run(f: Callable[..., Any], args: tuple) -> Any:
    with np.errstate(all="ignore"):
        return np.asarray(f(*args), dtype=float)


def _same_values(f: Callable[..., Any], g: Callable[..., Any], cases: list[tuple],
                 rtol: float, atol: float) -> bool:
    """Whether ``f`` and ``g`` give the same numbers (NaN where the other has NaN) on every
    case; False if ``g`` raises or gives another shape."""
    for args in cases:
        want = _run(f, args)
        try:
            got = _run(g, args)
        except Exception:  # noqa: BLE001 - a mistake's function may fail where the answer does not
            return False
        if got.shape != want.shape or not np.allclose(got, want, rtol=rtol, atol=atol,
                                                      equal_nan=True):
            return False
    return True


def _sympy_values(expr: Any, names: dict[str, tuple[float, float]], n: int = 6) -> Any:
    """``expr`` evaluated at ``n`` random points, each symbol drawn from the range its name
    has in ``names``; None when it holds a symbol ``names`` does not know."""
    import sympy as sp

    free = sorted(sp.sympify(expr).free_symbols, key=lambda s: s.name)
    if any(s.name not in names for s in free):
        return None
    f = sp.lambdify(free, expr, modules="numpy")
    rng = np.random.default_rng(7)
    points = [[rng.uniform(*names[s.name]) for s in free] for _ in range(n)]
    with np.errstate(all="ignore"):
        return np.array([complex(f(*p)) for p in points])


@dataclass(frozen=True)
class _CodeExercise(Exercise):
    """An exercise answered with code the check runs.

    ``kind="function"``: the answer is a function; ``expected()`` is the reference function
    and ``cases()`` the argument tuples both are called with (fixed random inputs, arrays
    among them). ``kind="sympy"``: the answer is a sympy expression; ``expected()`` is the
    package's, and both are compared by value at random points, symbols matched by name
    (``names``: name -> range). A mistake's ``value()`` is a function or an expression of the
    same kind.
    """

    cases: Callable[[], list[tuple]] | None = None
    names: dict[str, tuple[float, float]] = field(default_factory=dict)

    def check(self, answer: Any, **context: Any) -> CheckResult:
        if answer is NOT_ANSWERED or answer is None:
            return super().check(answer, **context)
        self._require(context)
        if self.kind == "function":
            return self._check_function(answer, context)
        return self._check_sympy(answer, context)

    def _check_function(self, answer: Any, context: dict[str, Any]) -> CheckResult:
        if not callable(answer):
            return self._wrong(f"expected a function (def ...), got {type(answer).__name__}. "
                               + self.hint)
        want = self.expected(**context)
        cases = self.cases()
        for args in cases:
            try:
                _run(answer, args)
            except Exception as exc:  # noqa: BLE001 - the student's code may raise anything
                shown = ", ".join(np.array2string(np.asarray(a), precision=3) for a in args)
                return self._wrong(f"your function raised {type(exc).__name__}: {exc} on the "
                                   f"inputs ({shown}). It must take numbers and numpy arrays.")
        if _same_values(want, answer, cases, self.rtol, self.atol):
            return CheckResult(self.key, "correct",
                               f"correct: your function agrees at {len(cases)} test inputs.")
        for value, hint in self.mistakes:
            if _same_values(value(**context), answer, cases, self.rtol, self.atol):
                return self._wrong(hint)
        return self._wrong(self.hint)

    def _check_sympy(self, answer: Any, context: dict[str, Any]) -> CheckResult:
        import sympy as sp

        if not isinstance(answer, sp.Basic):
            return self._wrong(f"expected a sympy expression, got {type(answer).__name__}. "
                               + self.hint)
        got = _sympy_values(answer, self.names)
        if got is None:
            return self._wrong("the expression holds a symbol the equation does not; use only "
                               + ", ".join(self.names) + ".")
        want = _sympy_values(self.expected(**context), self.names)
        if np.allclose(got, want, rtol=1e-9, atol=1e-12):
            return CheckResult(self.key, "correct", "correct: it is the package's expression.")
        for value, hint in self.mistakes:
            wrong = _sympy_values(value(**context), self.names)
            if wrong is not None and np.allclose(got, wrong, rtol=1e-9, atol=1e-12):
                return self._wrong(hint)
        return self._wrong(self.hint)


_STAGES = ("path estimation", "windup", "thrust", "in-air", "landing")

# -- 00 start here ---------------------------------------------------------------------------
_add(Exercise(
    key="00.1",
    kind="choice", choices=_STAGES, aliases={"in air": "in-air", "in_air": "in-air",
                                             "path_estimation": "path estimation"},
    expected=lambda: "in-air",
    hint="Look at the stage colours in the phase strip: which stage starts at takeoff and ends "
         "at touchdown?",
    mistakes=((lambda: "thrust",
               "Thrust pushes the character off while the feet are still on the ground; it "
               "ends at takeoff."),),
))
_add(Exercise(
    key="00.2",
    kind="number", unit="s", rtol=0.005,
    expected=lambda: np.sqrt(2 * 1.0 / G),
    hint="The least-speed air time is t* = sqrt(2 |Δ| / g), with |Δ| the distance to the "
         "target (here 1.0 m).",
    mistakes=((lambda: np.sqrt(1.0 / G), "You seem to have dropped the 2 in sqrt(2 |Δ| / g)."),),
))


def _middle_stage(jump: Any) -> str:
    """The stage the frame panel shows at the middle frame of ``jump``."""
    from .widgets.compare import FramePanel

    panel = FramePanel(jump, render=False)
    panel.set(frame=jump.motion.n_frames // 2)
    return str(panel.result["stage"])


_add(Exercise(
    key="00.3",
    kind="choice", choices=_STAGES, needs=("jump",),
    aliases={"in air": "in-air", "in_air": "in-air", "path_estimation": "path estimation"},
    expected=_middle_stage,
    hint="The windup and thrust take t_windup, the flight t_air and the landing a little "
         "more: print jump.t_windup and jump.t_air, and see which stage holds the middle of "
         "the frames. Then move the slider to the middle frame.",
    mistakes=((lambda jump: "thrust",
               "The thrust is short: it ends at takeoff, a few tenths of a second in. Compare "
               "jump.t_air with the whole motion's length, then move the slider to the middle "
               "frame."),),
))


def _stage_cases() -> list[tuple]:
    from .stages import Stage

    rng = np.random.default_rng(0)
    out = []
    for fps in (24, 30, 60):
        counts = rng.integers(3, 40, 5)
        stages = [s for s, n in zip(Stage, counts, strict=True) for _ in range(n)]
        out.append((stages, float(fps)))
    return out


def _count_time(*labels: str, per_frame: bool = True) -> Callable[..., float]:
    def f(stages: Any, fps: float) -> float:
        n = sum(1 for s in stages if _choice_text(s) in labels)
        return n / fps if per_frame else float(n)
    return f


_add(_CodeExercise(
    key="00.4",
    kind="function", unit="s", rtol=1e-9,
    expected=lambda: _count_time("in-air"),
    cases=_stage_cases,
    hint="Count the frames whose stage is jl.Stage.IN_AIR (s is jl.Stage.IN_AIR) and divide "
         "by the frame rate fps: frames are 1/fps apart.",
    mistakes=((lambda: _count_time("in-air", per_frame=False),
               "That is the number of frames; divide by fps to get seconds."),
              (lambda: _count_time("thrust", "in-air"),
               "The thrust still has the feet on the ground: count only the in-air frames."),
              (lambda: (lambda stages, fps: len(stages) / fps),
               "That is the whole motion's length; count only the in-air frames.")),
))

# -- 01 skeleton -----------------------------------------------------------------------------
_THIGH = 0.245 * 1.75   # Winter's thigh fraction of the default 1.75 m height
_KNEE_DROP = 0.10


def _crouch_com_drop(rig: Any, drop: float = 0.20) -> tuple[float, float]:
    """(standing CoM height, crouched CoM height) for the pelvis lowered ``drop`` m."""
    from .ik import plant_feet

    pelvis = np.asarray(rig.root.offset, dtype=float).copy()
    pelvis[1] -= drop
    planted = plant_feet(rig, pelvis[None])
    if not planted.reached[0]:
        raise JumpLabError(f"the pelvis cannot be lowered {drop} m with the feet planted")
    return (float(rig.com()[1]), float(rig.com(planted.angles[0], pelvis)[1]))


_add(Exercise(
    key="01.1",
    kind="number", unit="deg", rtol=0.003,
    expected=lambda: np.degrees(np.arccos(_KNEE_DROP / _THIGH)),
    hint="At θ = 0 the thigh hangs straight down, so the knee is l cos θ below the hip "
         "(l the thigh length). Solve l cos θ = 0.10 m for θ.",
    mistakes=(
        (lambda: np.degrees(np.arcsin(_KNEE_DROP / _THIGH)),
         "That angle is measured from the horizontal. The flexion angle is 0 with the thigh "
         "hanging straight down, so the knee is l cos θ below the hip, not l sin θ."),
        (lambda: np.degrees(np.arccos(_KNEE_DROP / (_THIGH + 0.246 * 1.75))),
         "The knee sits at the end of the thigh: use the thigh length alone, not the leg's."),
        (lambda: 90.0, "At 90° the thigh is horizontal and the knee is level with the hip; "
                       "it should be 10 cm lower."),
    ),
))
_add(Exercise(
    key="01.2",
    kind="number", unit="m", rtol=0.005, needs=("rig",),
    expected=lambda rig: float(np.subtract(*_crouch_com_drop(rig))),
    hint="Plant the feet with ik.plant_feet(rig, pelvis[None]), then subtract the crouched "
         "CoM height rig.com(angles, pelvis)[1] from the standing one rig.com()[1].",
    mistakes=(
        (lambda rig: 0.20,
         "That is the pelvis's drop. The feet and shanks hardly move while the legs fold, so "
         "the CoM falls less than the pelvis: compute it with rig.com."),
        (lambda rig: -float(np.subtract(*_crouch_com_drop(rig))),
         "A drop is positive: standing CoM height minus crouched."),
        (lambda rig: _crouch_com_drop(rig)[1],
         "That is the crouched CoM's height above the ground; the drop is the standing height "
         "minus it."),
    ),
))


def _ankle(knee_sign: float = -1.0, degrees: bool = False) -> Callable[..., np.ndarray]:
    """The ankle relative to the hip of a planar two-link leg (hip and knee flexion)."""
    def f(l1: Any, l2: Any, hip: Any, knee: Any) -> np.ndarray:
        l1, l2, hip, knee = np.broadcast_arrays(*(np.asarray(a, float)
                                                  for a in (l1, l2, hip, knee)))
        if degrees:
            hip, knee = np.radians(hip), np.radians(knee)
        shank = hip + knee_sign * knee
        return np.stack([l1 * np.sin(hip) + l2 * np.sin(shank),
                         -l1 * np.cos(hip) - l2 * np.cos(shank)], axis=-1)
    return f


def _leg_cases() -> list[tuple]:
    rng = np.random.default_rng(1)
    scalar = [(0.43, 0.43, 0.0, 0.0), (0.43, 0.43, 0.5, 0.8), (0.40, 0.45, 1.2, 1.9)]
    batch = (0.43, 0.43, rng.uniform(-0.3, 1.5, 6), rng.uniform(0.0, 2.2, 6))
    return [*scalar, batch]


_add(_CodeExercise(
    key="01.3",
    kind="function", unit="m", rtol=1e-9, atol=1e-12,
    expected=lambda: _ankle(),
    cases=_leg_cases,
    hint="Chain the planar step of section 2 twice: the knee is l1 (sin h, -cos h) from the hip; "
         "the shank's own angle from straight down is h - k (knee flexion folds it back), so "
         "the ankle is the knee plus l2 (sin(h - k), -cos(h - k)). Return an array whose last "
         "axis is (x, y).",
    mistakes=((lambda: _ankle(knee_sign=1.0),
               "The knee flexes backward: the shank's angle is h - k, not h + k (check with "
               "rig.fk at hip 0.5, knee 0.8)."),
              (lambda: _ankle(degrees=True),
               "The angles are radians already: do not convert them with np.radians.")),
))


def _knee_com_shift(rig: Any) -> str:
    """Which way the explorer's CoM moves when the left knee is bent to 90°."""
    from .widgets.skeleton import SkeletonExplorer

    panel = SkeletonExplorer(rig, render=False)
    panel.set(hip_l=0.0, knee_l=0.0)
    x0 = float(panel.result["com"][0])
    panel.set(knee_l=90.0)
    x1 = float(panel.result["com"][0])
    panel.set(knee_l=0.0)
    return "forward" if x1 > x0 else "backward"


_add(Exercise(
    key="01.4",
    kind="choice", choices=("forward", "backward"), needs=("rig",),
    aliases={"front": "forward", "back": "backward", "+x": "forward", "-x": "backward"},
    expected=_knee_com_shift,
    hint="Flexing the knee swings the shank and foot about the knee; with the hip straight, "
         "which way does the lower leg go? The CoM follows its mass.",
    mistakes=((lambda rig: "forward" if _knee_com_shift(rig) == "backward" else "backward",
               "The knee flexes backward (the shank's angle is h - k): the lower leg swings "
               "behind the body and takes its share of the CoM with it. Move knee_l to 90° "
               "and watch the red dot."),),
))

# -- 02 muscles as springs -------------------------------------------------------------------
_R, _K, _THETA = 0.12, 8000.0, np.pi / 2


def _delta(r: float = _R, theta: float = _THETA) -> float:
    return 2 * r - 2 * r * np.cos(theta / 2)


_add(Exercise(
    key="02.1",
    kind="number", unit="m", rtol=0.002,
    expected=lambda: 2 * _R * np.cos(_THETA / 2),
    hint="Use the simplified form s = 2 r cos(θ/2) with θ in radians (np.radians(90)).",
    mistakes=(
        (lambda: _R * np.cos(_THETA / 2), "You seem to have left out the factor 2 in "
                                          "s = 2 r cos(θ/2)."),
        (lambda: 2 * _R * np.cos(45.0),
         "numpy's cos takes radians: convert θ with np.radians first."),
        (lambda: 2 * _R * np.cos(_THETA), "The half angle: s = 2 r cos(θ/2), not cos θ."),
    ),
))
_add(Exercise(
    key="02.2",
    kind="number", unit="J", rtol=0.005,
    expected=lambda: 0.5 * _K * _delta() ** 2,
    hint="The energy is in the compression Δ = s_rest - s = 2r - 2r cos(θ/2): E = ½ k Δ².",
    mistakes=(
        (lambda: 0.5 * _K * (2 * _R * np.cos(_THETA / 2)) ** 2,
         "You used the spring length s itself (the seed calls it the displacement). The "
         "spring stores energy in its compression Δ = 2r - s."),
        (lambda: _K * _delta() ** 2, "E = ½ k Δ²: the ½ is missing."),
        (lambda: 0.5 * _K * _delta(),
         "Square the compression: E = ½ k Δ²."),
    ),
))
_add(Exercise(
    key="02.3",
    kind="number", unit="m/s", rtol=0.005,
    expected=lambda: np.sqrt(G * 1.5),
    hint="On flat ground the least speed for a jump of length d is v = sqrt(g d); a vertical "
         "jump of height h needs sqrt(2 g h).",
    mistakes=((lambda: np.sqrt(2 * G * 1.5),
               "sqrt(2 g d) is the vertical formula applied to the long jump; a flat jump "
               "at its best angle needs v = sqrt(g d)."),),
))


def _spring_cases() -> list[tuple]:
    rng = np.random.default_rng(2)
    return [(0.12, 0.0), (0.12, np.pi / 2), (0.1, 1e-9),
            (rng.uniform(0.05, 0.2, 8), np.concatenate([[0.0], rng.uniform(0.0, 3.0, 7)]))]


def _seed_length(r: Any, theta: Any) -> Any:
    return r * np.sin(np.pi - np.asarray(theta, float)) / np.sin(np.asarray(theta, float) / 2)


_add(_CodeExercise(
    key="02.4",
    kind="function", unit="m", rtol=1e-9, atol=1e-12,
    expected=lambda: (lambda r, theta: 2 * np.asarray(r, float)
                      * np.cos(np.asarray(theta, float) / 2)),
    cases=_spring_cases,
    hint="Return 2 r cos(θ/2) with numpy (np.cos works on arrays), θ in radians: it must be "
         "2r at θ = 0 and take arrays of r and θ.",
    mistakes=((lambda: _seed_length,
               "That is the seed's form r sin(π - θ)/sin(θ/2): it is 0/0 at θ = 0 (NaN or "
               "inf for a straight limb, the standing pose). Use the simplified form."),
              (lambda: (lambda r, theta: 2 * np.asarray(r) * np.cos(np.asarray(theta))),
               "The half angle: s = 2 r cos(θ/2), not cos θ."),
              (lambda: (lambda r, theta: 2 * np.asarray(r) * np.cos(np.radians(theta) / 2)),
               "θ is in radians already: do not convert it with np.radians."),
              (lambda: (lambda r, theta: np.asarray(r) * np.cos(np.asarray(theta) / 2)),
               "The factor 2 is missing: s = 2 r cos(θ/2).")),
))


def _energy_ratio() -> float:
    """E(120°) / E(60°) as the spring panel shows it (r = 0.12 m, k = 8000 N/m)."""
    from .widgets.muscles import SpringPanel

    panel = SpringPanel(theta_deg=60.0, r=0.12, k=8000.0, render=False)
    low = panel.result["energy"]
    panel.set(theta=120.0)
    return float(panel.result["energy"] / low)


_add(Exercise(
    key="02.5",
    kind="number", unit="-", rtol=0.1,
    expected=_energy_ratio,
    hint="E = ½ k Δ² with Δ = 2r (1 - cos(θ/2)): work out 1 - cos 30° and 1 - cos 60°, take "
         "the ratio and square it. Then move θ from 60° to 120° and read the energy.",
    mistakes=((lambda: 4.0,
               "Twice the angle is not twice the compression: near straight Δ = 2r(1 - cos(θ/2)) "
               "grows like θ², so the energy grows like θ⁴, nearly 16 times here."),
              (lambda: 2.0,
               "The energy is not proportional to the angle: Δ grows like θ² and E like Δ²."),
              (lambda: 1.0 / _energy_ratio(),
               "Upside down: the more bent spring (120°) stores more, E(120°)/E(60°) > 1.")),
))

# -- 03 torque and motion --------------------------------------------------------------------
_add(Exercise(
    key="03.1",
    kind="number", unit="N·m", rtol=0.005,
    expected=lambda: _K * _delta() * _R * np.sin(_THETA / 2),
    hint="τ = F d with F = k Δ and the moment arm d = r sin(θ/2) (the distance from the knee "
         "to the chord between the anchors).",
    mistakes=(
        (lambda: _R * _K * _delta(),
         "That is the seed's τ = r F, which treats the force as if it acted at right angles "
         "to r. Use the moment arm r sin(θ/2)."),
        (lambda: _K * _delta() * _R * np.cos(_THETA / 2),
         "The moment arm is r sin(θ/2), not r cos(θ/2): it vanishes for a straight limb."),
    ),
))
_add(Exercise(
    key="03.2",
    kind="number", unit="deg", rtol=0.005,
    expected=lambda: 60.0,
    hint="The ratio true / seed is the moment arm over r: sin(θ/2). Solve sin(θ/2) = ½.",
    mistakes=((lambda: 30.0, "You solved sin θ = ½; the ratio is sin(θ/2)."),),
))
_add(Exercise(
    key="03.3",
    kind="number", unit="rad/s²", rtol=0.005,
    expected=lambda: 40.0 / (3.26 * 0.43**2),
    hint="a_θ = τ / I with I = m r².",
    mistakes=((lambda: 40.0 / (3.26 * 0.43), "I = m r²: square the length."),
              (lambda: 40.0 / (3.26 * 0.43**2 / 3),
               "m r²/3 is a uniform rod's inertia about its end; the seed's model uses "
               "I = m r² (all the mass at the tip).")),
))


def _torque_symbols() -> tuple[Any, Any, Any, Any]:
    from .equations import muscle_torque

    return tuple(muscle_torque.symbols[n] for n in ("k", "r", "theta", "s_rest"))


def _spring_energy() -> Any:
    import sympy as sp

    k, r, th, s_rest = _torque_symbols()
    return k * (s_rest - 2 * r * sp.cos(th / 2)) ** 2 / 2


def _torque_mistake(which: str) -> Any:
    """The package's torque (``"true"``), +∂E/∂θ (``"plus"``) or the seed's r F (``"seed"``)."""
    import sympy as sp

    from .equations import muscle_torque

    k, r, th, s_rest = _torque_symbols()
    return {"true": lambda: muscle_torque.expr,
            "plus": lambda: sp.diff(_spring_energy(), th),
            "seed": lambda: -r * k * (s_rest - 2 * r * sp.cos(th / 2))}[which]()


_TORQUE_NAMES = {"k": (1e3, 5e4), "r": (0.05, 0.2), "theta": (0.05, 3.0),
                 "s_rest": (0.1, 0.4)}

_add(_CodeExercise(
    key="03.4",
    kind="sympy", unit="N·m", names=_TORQUE_NAMES,
    expected=lambda: _torque_mistake("true"),
    hint="Write E = k (s_rest - 2 r cos(θ/2))² / 2 with sympy symbols named k, r, theta, "
         "s_rest, and take τ = -sp.diff(E, theta).",
    mistakes=((lambda: _torque_mistake("plus"),
               "The sign: τ = -∂E/∂θ. The energy grows as the joint bends, so the spring's "
               "torque pushes back toward straight (negative)."),
              (lambda: _torque_mistake("seed"),
               "That is the seed's τ = r F (with F = -k Δ). Differentiate the energy: the "
               "chain rule brings in ds/dθ = -r sin(θ/2), the true moment arm."),
              (lambda: _spring_energy(),
               "That is the energy itself; the torque is minus its derivative, "
               "-sp.diff(E, theta).")),
))


def _length_factor() -> float:
    """The torque panel's angular acceleration with the limb 0.6 m long over 0.3 m."""
    from .widgets.muscles import TorquePanel

    panel = TorquePanel(theta_deg=60.0, r=0.12, k=8000.0, mass=3.26, length=0.30,
                        render=False)
    short = panel.result["angular_acceleration"]
    panel.set(length=0.60)
    return float(panel.result["angular_acceleration"] / short)


_add(Exercise(
    key="03.5",
    kind="number", unit="-", rtol=0.02,
    expected=_length_factor,
    hint="The torque comes from the muscle (θ, r, k), not from the limb's length; the limb's "
         "length enters only a_θ = τ / (m L²). Then move the length slider from 0.30 to 0.60 m.",
    mistakes=((lambda: 0.5,
               "The inertia I = m L² grows with the square of the length: twice as long is "
               "four times the inertia."),
              (lambda: 1.0,
               "The torque stays the same, but the inertia I = m L² does not."),
              (lambda: 4.0,
               "Upside down: a longer limb is harder to turn, so a_θ falls.")),
))

# -- 04 path estimation ----------------------------------------------------------------------
_add(Exercise(
    key="04.1",
    kind="vector", unit="m/s", rtol=0.005,
    expected=lambda: np.array([1.2 / 0.5, G * 0.5 / 2]),
    hint="v0 = (x - x0)/t_air - g t_air/2 with g = (0, -9.81).",
    mistakes=((lambda: np.array([1.2 / 0.5, -G * 0.5 / 2]),
               "Check the sign of g: gravity is (0, -9.81), so -g t/2 points up."),
              (lambda: np.array([1.2 / 0.5, G * 0.5]),
               "The gravity term is g t/2, not g t: the average velocity over the flight is "
               "the velocity at half time.")),
))
_DELTA4 = np.array([1.0, 0.5])
_add(Exercise(
    key="04.2",
    kind="number", unit="s", rtol=0.005,
    expected=lambda: np.sqrt(2 * np.linalg.norm(_DELTA4) / G),
    hint="t* = sqrt(2 |Δ| / g) with |Δ| the straight-line distance to the target, "
         "sqrt(Δx² + Δy²).",
    mistakes=((lambda: np.sqrt(2 * _DELTA4[0] / G),
               "|Δ| is the full distance sqrt(Δx² + Δy²), not Δx alone."),),
))
_add(Exercise(
    key="04.3",
    kind="number", unit="m/s", rtol=0.005,
    expected=lambda: np.sqrt(G * (np.linalg.norm(_DELTA4) + _DELTA4[1])),
    hint="At t* the speed is |v0|² = g (|Δ| + Δy).",
    mistakes=((lambda: np.sqrt(G * np.linalg.norm(_DELTA4)),
               "You left out Δy: |v0|² = g (|Δ| + Δy)."),),
))
_add(Exercise(
    key="04.4",
    kind="number", unit="m", rtol=0.005,
    expected=lambda: 3.5**2 / G,
    hint="Set Δy = 0 in the reach envelope Δy ≤ v²/(2g) - g Δx²/(2v²) and solve for Δx.",
    mistakes=((lambda: 3.5**2 / (2 * G),
               "That is the vertical reach v²/(2g); the flat reach is twice it, v²/g."),),
))


def _takeoff(sign: float = 1.0, factor: float = 0.5) -> Callable[..., np.ndarray]:
    """v0 = (x - x0)/t + sign * factor * g t along +y (y up); the right one is (1, ½)."""
    def f(x0: Any, x: Any, t_air: Any, g: Any = G) -> np.ndarray:
        x0, x = np.asarray(x0, float), np.asarray(x, float)
        t = np.asarray(t_air, float)[..., None]
        up = np.zeros(x.shape[-1])
        up[1] = 1.0
        return (x - x0) / t + sign * factor * np.asarray(g, float)[..., None] * t * up
    return f


def _takeoff_cases() -> list[tuple]:
    rng = np.random.default_rng(4)
    out = []
    for dim in (2, 3, 2, 3):
        out.append((rng.uniform(-1, 1, dim), rng.uniform(-1, 2, dim), float(rng.uniform(0.2, 1.2)),
                    float(rng.choice([9.81, 1.62, 3.71]))))
    out.append((np.zeros(2), np.array([1.2, 0.0]), 0.5, 9.81))
    return out


_add(_CodeExercise(
    key="04.5",
    kind="function", unit="m/s", rtol=1e-9, atol=1e-12,
    expected=lambda: _takeoff(),
    cases=_takeoff_cases,
    hint="v0 = (x - x0)/t_air - g⃗ t_air/2 with g⃗ = (0, -g) in 2D and (0, -g, 0) in 3D: only "
         "the y component gets + g t_air/2. Use the length of x to build g⃗.",
    mistakes=((lambda: _takeoff(sign=-1.0),
               "Check the sign: gravity is (0, -g), so -g⃗ t/2 adds +g t/2 to vy (the jump must "
               "start upward to come back down)."),
              (lambda: _takeoff(factor=1.0),
               "The gravity term is g t/2, not g t: x = x0 + v0 t + ½ g⃗ t²."),
              (lambda: _takeoff(factor=0.0),
               "Gravity is missing: (x - x0)/t_air alone lands below the target.")),
))


def _longer_flight() -> str:
    """Whether the path panel's speed goes up, down or stays when t_air goes from t* to
    1.5 t* (flat target 1.2 m ahead)."""
    from .widgets.path import PathPanel

    panel = PathPanel(dx=1.2, dy=0.0, t_air=0.5, render=False)
    t_star = panel.result["t_star"]
    panel.set(t_air=t_star)
    at_star = panel.result["speed"]
    panel.set(t_air=1.5 * t_star)
    longer = panel.result["speed"]
    if abs(longer - at_star) < 1e-3 * at_star:
        return "same"
    return "up" if longer > at_star else "down"


_add(Exercise(
    key="04.6",
    kind="choice", choices=("up", "down", "same"),
    aliases={"higher": "up", "faster": "up", "lower": "down", "slower": "down",
             "stays the same": "same", "unchanged": "same"},
    expected=_longer_flight,
    hint="t* is where |v0| is least: any other air time, longer or shorter, needs more speed. "
         "Then set t_air to 1.5 t* on the slider and read the speed.",
    mistakes=((lambda: "down",
               "A longer flight is slower horizontally, but the vertical speed must grow as "
               "g t/2 to stay up that long; past t* the vertical part wins. Move t_air and "
               "watch the speed curve on the right."),
              (lambda: "same",
               "Only at t* itself is the curve flat; half as long again is far from it.")),
))

# -- 05 windup -------------------------------------------------------------------------------
_L1, _L2, _D = 0.43, 0.43, 0.70
_add(Exercise(
    key="05.1",
    kind="number", unit="deg", rtol=0.003,
    expected=lambda: np.degrees(np.arccos((_D**2 - _L1**2 - _L2**2) / (2 * _L1 * _L2))),
    hint="Law of cosines with the flexion angle: d² = l1² + l2² + 2 l1 l2 cos θ.",
    mistakes=((lambda: 180.0 - np.degrees(np.arccos((_D**2 - _L1**2 - _L2**2)
                                                    / (2 * _L1 * _L2))),
               "That is the interior angle at the knee. The flexion angle is 0 when the leg "
               "is straight: θ = 180° - interior."),),
))
_add(Exercise(
    key="05.2",
    kind="number", unit="m", rtol=0.005,
    expected=lambda: abs(0.15 - (-0.05 + 0.20) / 2),
    hint="The balance error is the distance of the CoM's ground projection from the support "
         "polygon's centroid (here the midpoint of heel and toe).",
    mistakes=((lambda: 0.15, "Measure from the polygon's centroid, not from the origin."),),
))
_add(Exercise(
    key="05.3",
    kind="number", unit="-", rtol=0.005,
    expected=lambda: 2.0 * 0.10 + 0.5 * (0.10 - 0.16),
    hint="u(t) = kp e(t) + kd (e(t) - e(t-1)).",
    mistakes=((lambda: 2.0 * 0.10 + 0.5 * (0.16 - 0.10),
               "The difference is e(t) - e(t-1): the error is shrinking, so the D term "
               "brakes (it is negative)."),),
))
_add(Exercise(
    key="05.4",
    kind="number", unit="-", rtol=0.005,
    expected=lambda: 0.05 * 60.0,
    hint="e(t) - e(t-1) ≈ Δt de/dt, so kd (e(t) - e(t-1)) ≈ kd Δt de/dt: kd = Kd / Δt.",
    mistakes=((lambda: 0.05 / 60.0, "kd = Kd / Δt, and Δt = 1/60 s, so divide by 1/60."),),
))


def _pd_loop(explicit: bool = False, kick: bool = False) -> Callable[..., np.ndarray]:
    """Positions of a unit mass driven from 0 to 1 by u = kp e + kd (e - e_prev), n steps."""
    def f(kp: float, kd: float, dt: float, n: int) -> np.ndarray:
        x = np.zeros(int(n))
        v, e_prev = 0.0, (0.0 if kick else None)
        for i in range(int(n) - 1):
            e = 1.0 - x[i]
            u = kp * e + kd * (e - (e if e_prev is None else e_prev))
            e_prev = e
            if explicit:
                x[i + 1] = x[i] + v * dt
                v += u * dt
            else:
                v += u * dt
                x[i + 1] = x[i] + v * dt
        return x
    return f


def _pd_cases() -> list[tuple]:
    return [(100.0, 10.0 * 60, 1 / 60, 60), (40.0, 3.0 * 30, 1 / 30, 45),
            (400.0, 40.0 * 120, 1 / 120, 100), (10.0, 0.0, 0.05, 30)]


_add(_CodeExercise(
    key="05.5",
    kind="function", unit="m", rtol=1e-9, atol=1e-12,
    expected=lambda: _pd_loop(),
    cases=_pd_cases,
    hint="Start at x = 0, v = 0 and e_prev = e of the first step (no kick). Each step: e = 1 - x, "
         "u = kp e + kd (e - e_prev), then v += u dt and x += v dt (velocity first), as "
         "jl.control.step_response does. Return the n positions.",
    mistakes=((lambda: _pd_loop(explicit=True),
               "Update the velocity first, then move with the new velocity (semi-implicit "
               "Euler, as step_response does): v += u dt, then x += v dt."),
              (lambda: _pd_loop(kick=True),
               "With e_prev = 0 the first step sees a jump of the whole error and kicks the "
               "mass: start e_prev at the first error.")),
))


def _pd_slow_loop() -> str:
    """Whether the PD panel's loop with kp = 400, Kd = 40 is stable at 20 Hz."""
    from .widgets.windup import PDPanel

    panel = PDPanel(kp=400.0, Kd=40.0, rate=60.0, render=False)
    panel.set(rate=20.0)
    return "stable" if panel.result["stable"] else "unstable"


_add(Exercise(
    key="05.6",
    kind="choice", choices=("stable", "unstable"),
    aliases={"diverges": "unstable", "converges": "stable"},
    expected=_pd_slow_loop,
    hint="Work out ω Δt = sqrt(kp) Δt and Kd Δt / m at 20 Hz (m = 1) and compare them with the "
         "boundary (ω Δt)² + 2 Kd Δt / m < 4. Then set the rate slider to 20 Hz.",
    mistakes=((lambda: "stable",
               "At 20 Hz kd = Kd/Δt is three times smaller than at 60 Hz, yet the loop "
               "diverges: what decides is the gain per step, (ω Δt)² + 2 Kd Δt / m = 1 + 4 = 5, "
               "above 4. Set the rate slider to 20 Hz."),),
))

# -- 06 the torque-based jump ----------------------------------------------------------------
_add(Exercise(
    key="06.1",
    kind="number", unit="m", rtol=1e-6, atol=1e-9, needs=("jump",),
    expected=lambda jump: float(np.linalg.norm(np.asarray(jump.landing)
                                               - np.asarray(jump.target))),
    hint="The landing error is the length of landing - target: np.linalg.norm(...).",
    mistakes=((lambda jump: float(np.sum(np.abs(np.asarray(jump.landing)
                                                - np.asarray(jump.target)))),
               "That is the sum of the absolute differences; the error is the Euclidean "
               "length (np.linalg.norm)."),),
))
_add(Exercise(
    key="06.2",
    kind="vector", unit="m/s²", rtol=0.005,
    expected=lambda: (np.array([2.4, 2.45]) - np.array([0.5, 0.0])) / 0.3,
    hint="a = (v0 - v_initial) / t_windup.",
    mistakes=((lambda: np.array([2.4, 2.45]) / 0.3,
               "That is the start from rest; subtract the initial velocity first."),),
))


def _panel_result(panel: Any, **values: Any) -> dict[str, Any]:
    """Move the panel's sliders to ``values`` (the panel the student sees moves too) and
    return what it shows."""
    panel.set(**values)
    return dict(panel.result)


def _takeoff_height_side(panel: Any, jump: Any) -> str:
    """Move the frame panel to the push's last frame; is the CoM above or below standing?"""
    last = int(np.flatnonzero([_choice_text(s) == "thrust" for s in jump.motion.stages])[-1])
    shown = _panel_result(panel, frame=last)
    return "above" if float(shown["com"][1]) > float(jump.motion.com[0, 1]) else "below"


_add(Exercise(
    key="06.3",
    kind="choice", choices=("above", "below"), needs=("panel", "jump"),
    aliases={"higher": "above", "lower": "below"},
    expected=_takeoff_height_side,
    hint="The panel now shows the push's last frame: read the CoM height there and compare "
         "it with frame 0's (standing). The legs leave the ground still a little bent, "
         "leaning toward the target, and the feet flat.",
))



def _takeoff_frame(fy: Any, start: int) -> int:
    """The first frame from ``start`` on whose vertical ground force is zero or less."""
    after = np.asarray(fy, dtype=float)[int(start):] <= 0
    return int(start + np.argmax(after)) if after.any() else -1


def _takeoff_force_cases() -> list[tuple[Any, ...]]:
    w = 686.7
    rise = np.concatenate([[-1.7 * w, 0.3 * w, 2 * w], np.linspace(3 * w, 0.2 * w, 8),
                           [-0.0, -w, -w]])
    late = np.concatenate([[w] * 5, [-0.5 * w], [w] * 3, np.linspace(2.5 * w, w, 6),
                           [0.4 * w, 0.0, -w]])
    return [(rise, 2), (late, 6), (np.array([w, 2 * w, 3 * w, 1.0, -2.0, -w]), 0)]


_add(_CodeExercise(
    key="06.4",
    kind="function",
    expected=lambda: _takeoff_frame,
    cases=lambda: _takeoff_force_cases(),
    hint="Look at the frames from start on (fy[start:]), find the first whose force is <= 0 "
         "(np.argmax of a boolean array gives the first True) and add start back.",
    mistakes=((lambda: lambda fy, start: _takeoff_frame(fy, 0),
               "Your function finds a frame before start: the crouch's first frames can ask "
               "the ground to pull (F_y < 0) long before the push. Search from start on."),
              (lambda: lambda fy, start: _takeoff_frame(fy, start) - 1,
               "That is the last frame that still pushes; takeoff is the first frame whose "
               "force has reached zero."),
              (lambda: lambda fy, start: int(start + np.argmin(np.asarray(fy)[start:])),
               "The most negative force is not the takeoff: find the first frame at or below "
               "zero.")),
))


# -- 07 the energy-based jump ----------------------------------------------------------------
_V07 = np.array([2.4, 2.4525])
_add(Exercise(
    key="07.1",
    kind="number", unit="J", rtol=0.005,
    expected=lambda: 0.5 * 70.0 * float(_V07 @ _V07),
    hint="E = ½ m |v|², with |v|² = vx² + vy².",
    mistakes=((lambda: 70.0 * float(_V07 @ _V07), "E = ½ m v²: the ½ is missing."),
              (lambda: 0.5 * 70.0 * float(np.sum(_V07)) ** 2,
               "|v|² is vx² + vy², not (vx + vy)².")),
))
_add(Exercise(
    key="07.2",
    kind="number", unit="J", rtol=0.005,
    expected=lambda: 0.5 * 70.0 * float(_V07 @ _V07) + 70.0 * G * 0.25,
    hint="E_elastic ≥ ½ M |v0|² + M g Δh_thrust: the kinetic energy plus the potential energy "
         "gained while the legs extend.",
    mistakes=((lambda: 0.5 * 70.0 * float(_V07 @ _V07),
               "That is the seed's budget (kinetic only). Add the potential energy M g Δh "
               "the CoM gains during the thrust."),),
))
def _required_energy(M: float, v0: Any, dh: float, g: float = G) -> float:
    """The fuller budget: ½ M |v0|² + M g Δh."""
    v = np.asarray(v0, dtype=float)
    return float(0.5 * M * (v @ v) + M * g * dh)


_add(_CodeExercise(
    key="07.3",
    kind="function", unit="J",
    expected=lambda: _required_energy,
    cases=lambda: [(70.0, [2.4, 2.4525], 0.25), (55.0, [0.0, 3.1], 0.3),
                   (82.0, [1.5, 2.0, 0.4], 0.18), (70.0, [3.0, 0.5], 0.0)],
    hint="Return 0.5 * M * |v0|² + M * g * dh, with |v0|² = v0 @ v0 (v0 may be 2D or 3D).",
    mistakes=((lambda: lambda M, v0, dh, g=G: 0.5 * M * float(np.dot(v0, v0)),
               "That is the seed's budget, kinetic energy only: add M g Δh, the rise of the CoM "
               "while the legs extend."),
              (lambda: lambda M, v0, dh, g=G: 0.5 * M * float(np.sum(v0)) ** 2 + M * g * dh,
               "|v0|² is the sum of the squared components, not the square of their sum."),
              (lambda: lambda M, v0, dh, g=G: M * float(np.dot(v0, v0)) + M * g * dh,
               "The kinetic energy is ½ M |v0|²: the ½ is missing.")),
))


def _seed_budget_spends(panel: Any) -> str:
    shown = _panel_result(panel, x=0.5, budget="kinetic")
    out = shown["kinetic"] + shown["potential"] + shown["remaining"]
    return "more" if out > shown["elastic"] else "less"


_add(Exercise(
    key="07.4",
    kind="choice", choices=("more", "less"), needs=("panel",),
    expected=_seed_budget_spends,
    hint="The panel now shows x = 0.5 m under the seed's budget: add the kinetic, potential "
         "and left-at-takeoff bars and compare them with the stored one. The seed's check pays "
         "for the kinetic energy only: who pays for the rise?",
))
_add(Exercise(
    key="07.5",
    kind="number", unit="N/m", rtol=0.005,
    expected=lambda: 2 * (0.5 * 70.0 * float(_V07 @ _V07) + 70.0 * G * 0.25) / (2 * 0.07**2),
    hint="Two springs store 2 × ½ k Δ² = k Δ²; set that equal to the budget and solve for k.",
    mistakes=((lambda: 2 * (0.5 * 70.0 * float(_V07 @ _V07) + 70.0 * G * 0.25) / 0.07**2,
               "There are two muscles sharing the energy: divide by the number of muscles."),),
))

# -- 08 torque against energy ----------------------------------------------------------------
_add(Exercise(
    key="08.1",
    kind="choice", choices=("torque", "energy"), needs=("torque", "energy"),
    expected=lambda torque, energy: ("torque" if torque.landing_error <= energy.landing_error
                                     else "energy"),
    hint="Compare the two jumps' landing_error attributes.",
))
_add(Exercise(
    key="08.2",
    kind="number", unit="-", rtol=0.01, atol=1e-9, needs=("torque", "energy"),
    expected=lambda torque, energy: float(torque.landing_error
                                          / max(energy.landing_error, 1e-12)),
    hint="Divide torque.landing_error by energy.landing_error.",
    mistakes=((lambda torque, energy: float(energy.landing_error
                                            / max(torque.landing_error, 1e-12)),
               "That is energy / torque; the exercise asks for torque / energy."),),
))

def _share(torque) -> float:
    """(kinetic + potential) / elastic energy released, of a jump's budget."""
    b = torque.budget
    return float((b.kinetic + b.potential) / (b.elastic - b.remaining))


_add(Exercise(
    key="08.3",
    kind="number", unit="-", rtol=0.01, needs=("torque",),
    expected=_share,
    hint="(budget.kinetic + budget.potential) / (budget.elastic - budget.remaining).",
    mistakes=((lambda torque: float((torque.budget.kinetic + torque.budget.potential)
                                    / torque.budget.elastic),
               "That divides by everything stored; only the energy released counts: subtract "
               "budget.remaining, what is still stored at takeoff."),
              (lambda torque: float(torque.budget.kinetic
                                    / (torque.budget.elastic - torque.budget.remaining)),
               "The CoM also rises during the push: add budget.potential to the kinetic "
               "energy.")),
))


def _exponent(k: Any, reach: Any) -> float:
    """The exponent p of reach ∝ k^p: the slope of log(reach) against log(k)."""
    return float(np.polyfit(np.log(np.asarray(k, float)), np.log(np.asarray(reach, float)),
                            1)[0])


def _exponent_cases() -> list[tuple[Any, ...]]:
    k = np.array([0.5, 0.75, 1.0, 1.5, 2.0])
    return [(k, 1.24 * k), (k, 3.48 * np.sqrt(k)), (2000 * k, 0.3 * k**2),
            (np.array([0.6, 1.0, 1.7]), 0.9 * np.array([0.6, 1.0, 1.7]) ** 1.5)]


_add(_CodeExercise(
    key="08.4",
    kind="function", unit="-",
    expected=lambda: _exponent,
    cases=lambda: _exponent_cases(),
    hint="If reach = C k^p then log(reach) = log(C) + p log(k): fit a straight line to the logs "
         "(np.polyfit(np.log(k), np.log(reach), 1)[0]).",
    mistakes=((lambda: lambda k, reach: float(np.polyfit(np.asarray(k, float),
                                                 np.asarray(reach, float), 1)[0]),
               "That is the slope of reach against k itself; an exponent is the slope of the "
               "logarithms."),
              (lambda: lambda k, reach: 1.0 / _exponent(k, reach),
               "Upside down: fit log(reach) against log(k), not log(k) against log(reach).")),
))


def _still_reaches(panel: Any) -> str:
    return "yes" if np.isfinite(_panel_result(panel, k_scale=0.6, x=0.8)["energy_error"]) \
        else "no"


_add(Exercise(
    key="08.5",
    kind="choice", choices=("yes", "no"), needs=("panel",),
    expected=_still_reaches,
    hint="If reach grew like √k, 0.6 k would keep √0.6 ≈ 77 % of the 1.24 m reach, enough "
         "for 0.8 m. But v² ∝ k and the flat reach is v²/g: it keeps 60 %. The panel now "
         "shows k × 0.6: read its message.",
))

# -- 09 limitations --------------------------------------------------------------------------
_add(Exercise(
    key="09.1",
    kind="number", unit="m", rtol=0.005, needs=("err",),
    expected=lambda err: err.max_speed**2 / G,
    hint="err.max_speed is the greatest takeoff speed; the flat reach is v²/g.",
    mistakes=((lambda err: err.max_speed**2 / (2 * G),
               "v²/(2g) is the vertical reach; the flat reach is v²/g."),),
))
_add(Exercise(
    key="09.2",
    kind="number", unit="s", rtol=0.005,
    expected=lambda: 3.5 / 20.0,
    hint="a = v0 / t_windup, so t_windup ≥ |v0| / a_max.",
    mistakes=((lambda: 20.0 / 3.5, "Upside down: t = v / a."),),
))


def _windup_factor(panel: Any) -> float:
    slow = _panel_result(panel, t_windup=0.3)["energy_windup_acceleration"]
    fast = _panel_result(panel, t_windup=0.1)["energy_windup_acceleration"]
    return float(fast / slow)


_add(Exercise(
    key="09.3",
    kind="number", unit="-", rtol=0.02, needs=("panel",),
    expected=_windup_factor,
    hint="The seed's windup acceleration is (v0 - v_initial) / t_windup, and v0 does not "
         "depend on the windup time. The panel now shows t_windup = 0.1 s.",
    mistakes=((lambda panel: 1.0 / 3.0,
               "The acceleration grows as the windup gets shorter: a = v0 / t_windup."),
              (lambda panel: 9.0,
               "a = v0 / t_windup is one power of 1/t, not 1/t² (the distance would be)."),),
))

def _ground_force(com: Any, dt: float, mass: float, g: float = G) -> np.ndarray:
    """M (c'' − g) on the interior frames, c'' the CoM's compact second difference."""
    c = np.asarray(com, dtype=float)
    acc = (c[2:] - 2 * c[1:-1] + c[:-2]) / dt**2
    gv = np.zeros(c.shape[-1])
    gv[1] = -g
    return mass * (acc - gv)


def _ground_force_cases() -> list[tuple[Any, ...]]:
    t = np.arange(12) / 60
    still = np.tile([0.0, 1.0], (12, 1))
    fall = np.stack([1.5 * t, 1.0 + 2.5 * t - 0.5 * G * t**2], axis=1)
    push = np.stack([0.4 * t**2, 0.8 + 3.0 * t**2, 0.05 * np.sin(9 * t)], axis=1)
    return [(still, 1 / 60, 70.0), (fall, 1 / 60, 70.0), (push, 1 / 60, 62.0)]


_add(_CodeExercise(
    key="09.4",
    kind="function", unit="N", rtol=1e-6, atol=1e-6,
    expected=lambda: _ground_force,
    cases=lambda: _ground_force_cases(),
    hint="c''_i = (c_{i+1} - 2 c_i + c_{i-1}) / dt² on frames 1..n-2 (shape (n-2, dim)), then "
         "F = M (c'' - g) with g = (0, -g) in 2D, (0, -g, 0) in 3D.",
    mistakes=((lambda: lambda com, dt, mass, g=G: mass * (np.asarray(com, float)[2:]
                                                  - 2 * np.asarray(com, float)[1:-1]
                                                  + np.asarray(com, float)[:-2]) / dt**2,
               "M c'' is the net force; the ground also carries the weight: F = M (c'' - g), "
               "so a body standing still needs M g upward."),
              (lambda: lambda com, dt, mass, g=G: _ground_force(com, dt, mass, -g),
               "Mind the sign of g: gravity points down, g = (0, -9.81), so F_y = M (c''_y + "
               "9.81); standing still it is + M g.")),
))

# -- 10 visualisation ------------------------------------------------------------------------
_VIEWS = ("trails", "ghosts", "composite", "strip", "animation", "gizmos")
_add(Exercise(
    key="10.1",
    kind="choice", choices=_VIEWS, aliases={"trail": "trails", "ghost": "ghosts"},
    expected=lambda: "trails",
    hint="Marker particles dropped at a joint at a fixed rate trace a curve through the air.",
    mistakes=((lambda: "ghosts", "Ghosts show timing and positioning; the seed calls them busy. "
                                 "Which one leaves only dots along the path?"),),
))
_add(Exercise(
    key="10.2",
    kind="choice", choices=_VIEWS, aliases={"trail": "trails", "ghost": "ghosts"},
    expected=lambda: "ghosts",
    hint="It leaves a copy of the whole character, not a dot, at each sample.",
))
_add(Exercise(
    key="10.3",
    kind="number", unit="frames", rtol=0.0, atol=0.5, needs=("jump",),
    expected=lambda jump: int(sum(1 for s in jump.motion.stages if _choice_text(s) == "in-air")),
    hint="Count the entries of jump.motion.stages equal to jl.Stage.IN_AIR; it is close to "
         "t_air × fps.",
))


def _trail_frames(stages: Any, stage: Any, every: int) -> np.ndarray:
    """Every ``every``-th frame of ``stage``, from the stage's first frame."""
    want = _choice_text(stage)
    return np.array([i for i, s in enumerate(stages) if _choice_text(s) == want][::int(every)])


def _trail_cases() -> list[tuple[Any, ...]]:
    from .stages import Stage

    a = [Stage.WINDUP] * 7 + [Stage.THRUST] * 5 + [Stage.IN_AIR] * 23 + [Stage.LANDING] * 9
    b = [Stage.WINDUP] * 3 + [Stage.THRUST] * 4 + [Stage.IN_AIR] * 10 + [Stage.LANDING] * 4
    return [(a, Stage.IN_AIR, 4), (a, Stage.THRUST, 2), (b, Stage.IN_AIR, 3),
            (b, Stage.LANDING, 1)]


_add(_CodeExercise(
    key="10.4",
    kind="function", unit="frames", rtol=0.0, atol=0.0,
    expected=lambda: _trail_frames,
    cases=lambda: _trail_cases(),
    hint="List the indices i whose stages[i] is the stage, then keep every every-th of them, "
         "starting with the first: np.flatnonzero([s is stage for s in stages])[::every].",
    mistakes=((lambda: lambda stages, stage, every: np.array(
                  [i for i in range(0, len(stages), int(every))
                   if _choice_text(stages[i]) == _choice_text(stage)]),
               "You took every every-th frame of the whole motion and then kept those in the "
               "stage: the trail should start at the stage's first frame."),),
))


def _flight_speeds(panel: Any, jump: Any) -> str:
    air = np.flatnonzero([_choice_text(s) == "in-air" for s in jump.motion.stages])
    top = int(air[np.argmax(jump.motion.com[air, 1])])
    fps = float(jump.motion.fps)

    def vx(i: int) -> float:
        a = _panel_result(panel, frame=i)["com"][0]
        b = _panel_result(panel, frame=i + 1)["com"][0]
        return float((b - a) * fps)

    start, apex = vx(int(air[0])), vx(top)
    panel.set(frame=top)
    if abs(apex - start) <= 0.02 * max(abs(start), 1e-9):
        return "same"
    return "top" if apex > start else "takeoff"


_add(Exercise(
    key="10.5",
    kind="choice", choices=("top", "takeoff", "same"), needs=("panel", "jump"),
    expected=_flight_speeds,
    hint="In the air only gravity acts, and it is vertical. The panel now shows the top of the "
         "flight; step one frame on and compare the CoM's x.",
    mistakes=((lambda panel, jump: "takeoff",
               "Slower at the top holds for the vertical speed (zero there); the horizontal "
               "speed has no force along it in the air."),
              (lambda panel, jump: "top",
               "Nothing pushes the CoM forward in the air: no horizontal force, no change of "
               "horizontal speed.")),
))

# -- 11 beyond the seed ----------------------------------------------------------------------
_add(Exercise(
    key="11.1",
    kind="number", unit="m/s", rtol=0.005,
    expected=lambda: np.sqrt(2 * G * 0.5),
    hint="At the apex the vertical speed is zero: ½ v0y² = g H.",
    mistakes=((lambda: np.sqrt(G * 0.5), "v0y = sqrt(2 g H): the 2 is missing."),),
))
_add(Exercise(
    key="11.2",
    kind="number", unit="s", rtol=0.005,
    expected=lambda: 2 * np.sqrt(2 * 0.5 / G),
    hint="The flight is the later root of Δy = v0y t - ½ g t² with Δy = 0: t = 2 v0y / g.",
    mistakes=((lambda: np.sqrt(2 * 0.5 / G),
               "That is the time to the apex; the fall takes as long again."),),
))


def _obstacle_later(panel: Any) -> str:
    middle = _panel_result(panel, x_obstacle=0.5)["t_min"]
    late = _panel_result(panel, x_obstacle=0.8)["t_min"]
    return "longer" if late > middle else "shorter"


_add(Exercise(
    key="11.3",
    kind="choice", choices=("longer", "shorter"), needs=("panel",),
    expected=_obstacle_later,
    hint="At the fraction u of the way the CoM is g T² u (1 - u) / 2 up, and u (1 - u) is "
         "largest at the middle. The panel now shows x_obstacle = 0.8 m: read the shortest "
         "air time that clears.",
))


_add(Exercise(
    key="11.4",
    kind="number", unit="s", rtol=0.005,
    expected=lambda: np.sqrt(2 * 0.4 / (G * 0.5 * 0.5)),
    hint="At the fraction u = x/d of a flat jump of air time T the CoM is g T² u (1 - u) / 2 "
         "above takeoff height. Solve for T at u = ½.",
    mistakes=((lambda: np.sqrt(2 * 0.4 / G),
               "That is the rise time of a vertical jump; the obstacle is crossed at the "
               "middle of the flight, so use g T² u (1 - u)/2 with u = ½."),),
))

def _time_above(v0y: float, h: float, g: float = G) -> float:
    """How long a CoM leaving at vertical speed v0y stays more than h above its takeoff."""
    disc = v0y**2 - 2 * g * h
    return float(2 * np.sqrt(disc) / g) if disc > 0 else 0.0


_add(_CodeExercise(
    key="11.5",
    kind="function", unit="s", rtol=1e-6, atol=1e-9,
    expected=lambda: _time_above,
    cases=lambda: [(3.0, 0.2), (2.4525, 0.0), (2.0, 0.5), (3.5, 0.3), (2.0, 0.2)],
    hint="Solve h = v0y t - ½ g t² for its two roots; the CoM is above h between them, for "
         "2 sqrt(v0y² - 2 g h) / g. Return 0 when v0y² < 2 g h (it never gets that high).",
    mistakes=((lambda: lambda v0y, h, g=G: _time_above(v0y, h, g) / 2,
               "That is the time from crossing h to the apex; the CoM stays above h on the way "
               "down as long again."),
              (lambda: lambda v0y, h, g=G: 2 * v0y / g,
               "That is the whole flight (h = 0); the CoM is above h only between the two "
               "roots of h = v0y t - ½ g t²."),),
))


_add(Exercise(
    key="11.6",
    kind="number", unit="s", rtol=1e-3,
    expected=lambda: 1.0 / 60.0,
    hint="The frame time is the time between frames: 1 / fps.",
    mistakes=((lambda: 60.0, "That is the frame rate; BVH stores its inverse."),),
))

# -- 12 true dynamics ------------------------------------------------------------------------
def _chain() -> Any:
    from .physics.chain import derive_chain

    return derive_chain()


def _same_expression(a: Any, b: Any) -> bool:
    """Whether two sympy expressions in the chain's symbols, coordinates and speeds are equal
    (compared at random states and parameters, as :func:`kinetic_energy_matches` does)."""
    import sympy as sp

    d = _chain()
    try:
        diff = sp.sympify(a) - sp.sympify(b)
    except (sp.SympifyError, TypeError):
        return False
    plain = {**{u: sp.Symbol(f"_u{i}", real=True) for i, u in enumerate(d.u)}}
    diff = diff.xreplace(plain)
    diff = diff.xreplace({q: sp.Symbol(f"_q{i}", real=True) for i, q in enumerate(d.q)})
    free = sorted(diff.free_symbols, key=lambda s: s.name)
    if diff.atoms(sp.Function, sp.Derivative) - diff.atoms(sp.sin, sp.cos):
        return False
    f = sp.lambdify(free, diff, modules="numpy")
    rng = np.random.default_rng(12)
    for _ in range(4):
        with np.errstate(all="ignore"):
            value = complex(f(*rng.uniform(0.3, 1.5, len(free))))
        if not (np.isfinite(value) and abs(value) < 1e-9):
            return False
    return True


def _thigh_energy(*, inertia: bool = True, half: bool = True, omega: str = "absolute") -> Any:
    """The thigh's kinetic energy, right or with one of the common mistakes."""
    d = _chain()
    S = d.symbols
    v = d.com_positions["thigh"].diff(d.t)
    w = {"absolute": d.u[1] - d.u[0], "knee": d.u[1], "sum": d.u[1] + d.u[0]}[omega]
    factor = 2 if half else 1
    spin = S["I_t"] * w**2 / factor if inertia else 0
    return S["m_t"] * (v[0] ** 2 + v[1] ** 2) / factor + spin


def _thigh_matches(answer: Any) -> bool:
    from .physics.chain import kinetic_energy_matches

    return kinetic_energy_matches("thigh", answer)


@dataclass(frozen=True)
class _ExpressionExercise(Exercise):
    """An exercise whose answer is a sympy expression: ``matches(answer)`` says whether it is
    right; known mistakes are compared by value at random points."""

    matches: Callable[[Any], bool] | None = None

    def check(self, answer: Any, **context: Any) -> CheckResult:
        if answer is NOT_ANSWERED or answer is None:
            return super().check(answer, **context)
        import sympy as sp

        if not isinstance(answer, sp.Expr):
            return self._wrong(f"expected a sympy expression, got {type(answer).__name__}. "
                               + self.hint)
        right = (self.matches(answer) if self.matches is not None
                 else _same_expression(answer, self.expected(**context)))
        if right:
            return CheckResult(self.key, "correct", "correct: the package's expression.")
        for value, hint in self.mistakes:
            if _same_expression(answer, value(**context)):
                return self._wrong(hint)
        return self._wrong(self.hint)


_add(_ExpressionExercise(
    key="12.1",
    kind="expression",
    expected=lambda: _chain().segment_kinetic_energies["thigh"],
    matches=lambda answer: _thigh_matches(answer),
    hint="T = ½ m_t |v_G|² + ½ I_t ω², with v_G = d.com_positions['thigh'].diff(d.t) and the "
         "thigh's angular velocity ω = q̇_k - q̇_a.",
    mistakes=((lambda: _thigh_energy(inertia=False),
               "Only the CoM's motion: add the spin about the CoM, ½ I_t ω²."),
              (lambda: _thigh_energy(omega="knee"),
               "ω is the thigh's angular velocity in the world, not the knee's rate alone: the "
               "shank under it turns too, ω = q̇_k - q̇_a."),
              (lambda: _thigh_energy(omega="sum"),
               "Mind the signs: the shank turns about -z, so ω = q̇_k - q̇_a."),
              (lambda: _thigh_energy(half=False), "Both terms carry a ½.")),
))
_add(Exercise(
    key="12.2",
    kind="choice", choices=("yes", "no"), needs=("jump", "sim"),
    aliases={"true": "yes", "false": "no", "faster": "yes", "slower": "no"},
    expected=lambda jump, sim: ("yes" if (sim.takeoff_speed or 0.0)
                                > float(np.linalg.norm(jump.takeoff_velocity)) else "no"),
    hint="Compare sim.takeoff_speed with the norm of jump.takeoff_velocity (the panel shows "
         "both).",
))


# -- 13 jumping in physics -------------------------------------------------------------------
def _takeoff_step(fy: Any, start: int, min_steps: int) -> int:
    """First step k >= start that opens a run of ``min_steps`` steps without contact force
    (fy <= 0); -1 if there is none."""
    free = np.asarray(fy, dtype=float)[int(start):] <= 0.0
    n = int(min_steps)
    for k in range(free.size - n + 1):
        if free[k:k + n].all():
            return int(start) + k
    return -1


def _takeoff_step_cases() -> list[tuple[Any, ...]]:
    w = 686.7
    settle_skip = np.array([w, 0, 0, 0, 0, 0, 0, 0, w, 2 * w, 3 * w, 0, 0, w, 4 * w, 2 * w]
                           + [0.0] * 10)
    rng = np.random.default_rng(13)
    push = np.concatenate([w * rng.uniform(0.5, 3.0, 40), [0.0] * 3, w * rng.uniform(1, 5, 6),
                           [0.0] * 25, w * rng.uniform(2, 9, 10)])
    return [(settle_skip, 8, 5), (list(settle_skip), 8, 2), (np.array([w] * 6 + [0.0] * 3), 0, 4),
            (np.array([0.0] * 10 + [w] * 5 + [0.0] * 8), 2, 3), (push, 20, 20), (push, 20, 3)]


_add(_CodeExercise(
    key="13.1",
    kind="function", unit="steps", rtol=0.0, atol=0.0,
    expected=lambda: _takeoff_step,
    cases=lambda: _takeoff_step_cases(),
    hint="From start on, find the first step k where fy[k:k + min_steps] holds no force at all "
         "(every value <= 0) and return that k as an index into the whole array (start + the "
         "offset); return -1 when no such run exists.",
    mistakes=((lambda: lambda fy, start, min_steps: _takeoff_step(fy, start, 1),
               "Your function stops at a foot skipping during the push: the flight must last "
               "min_steps steps with no force, not one."),
              (lambda: lambda fy, start, min_steps: _takeoff_step(fy, 0, min_steps),
               "Your function finds a gap before start: in the engine the standing feet settle "
               "on the floor in the first steps, long before the push. Search from start on."),
              (lambda: lambda fy, start, min_steps: _takeoff_step(fy, start, min_steps) - 1,
               "That is the last step with contact; takeoff is the first step without."),
              (lambda: lambda fy, start, min_steps: _takeoff_step(
                  np.where(np.asarray(fy, dtype=float) <= 0.0, 1.0, np.asarray(fy, float)),
                  start, min_steps),
               "A foot off the ground has a contact force of exactly 0, never below: test "
               "fy <= 0 (or fy == 0), not fy < 0."),
              (lambda: lambda fy, start, min_steps: (lambda k: k - int(start) if k >= 0 else k)(
                  _takeoff_step(fy, start, min_steps)),
               "You returned the step counted from start; return the index into the whole "
               "array (add start back).")),
))


def _stiffer_peak(panel: Any) -> str:
    """Move the leg-spring panel from 10 to 40 kN/m at its speed: how does the peak change?"""
    speed = float(panel.values["speed"])
    peak = []
    for k in (10.0, 40.0):
        peak.append(float(_panel_result(panel, stiffness=k, speed=speed)["peak_bw"]))
    ratio = peak[1] / peak[0]
    options = {"same": 1.0, "double": 2.0, "quadruple": 4.0}
    return min(options, key=lambda name: abs(np.log(ratio / options[name])))


_add(Exercise(
    key="13.2",
    kind="choice", choices=("same", "double", "quadruple"), needs=("panel",),
    aliases={"twice": "double", "2": "double", "x2": "double", "2x": "double",
             "four times": "quadruple", "4": "quadruple", "x4": "quadruple",
             "4x": "quadruple", "1": "same", "unchanged": "same"},
    expected=_stiffer_peak,
    hint="The peak is k d, and the depth d is not fixed: by energy ½ k d² ≈ ½ M v² (plus "
         "M g d), so d shrinks as k grows. Move the slider from 10 to 40 kN/m and read the "
         "peak.",
    mistakes=((lambda panel: "quadruple",
               "The peak is k d, and d shrinks as k grows: with ½ k d² ≈ ½ M v², d = v sqrt(M/k) "
               "and k d = v sqrt(k M), so four times k gives about twice the force (a little "
               "less, since the body weight adds the same to both). Move the slider to see it."),
              (lambda panel: "same",
               "A stiffer leg stops the body over a shorter crouch, and a shorter stop takes a "
               "larger force: ½ M v² = F̄ d. Move the slider from 10 to 40 kN/m.")),
))


def _air_time_longer(panel: Any) -> str:
    """Replan the physics jump at 0.5 m and at 0.75 m: is the farther one's planned air time
    longer?"""
    times = [float(_panel_result(panel, x=x)["planned_t_air"]) for x in (0.5, 0.75)]
    if not np.all(np.isfinite(times)):
        raise JumpLabError(f"the panel could not plan 0.5 m and 0.75 m: {panel.result}")
    return "longer" if times[1] > times[0] else "shorter"


_add(Exercise(
    key="13.3",
    kind="choice", choices=("longer", "shorter"), needs=("panel",),
    aliases={"more": "longer", "less": "shorter"},
    expected=_air_time_longer,
    hint="Read the panel's planned air time at 0.5 m and at 0.75 m. A faster takeoff does not "
         "mean a shorter flight: both take off at least 66° steep, and at a fixed elevation "
         "θ the flight over Δx takes t = sqrt(2 (tan θ Δx - Δy) / g).",
))
