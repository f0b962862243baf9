"""Every exercise checker, with a right and a wrong answer (and the unanswered case)."""

from __future__ import annotations

from types import SimpleNamespace

import numpy as np
import pytest

from jumplab.errors import JumpLabError
from jumplab.exercises import EXERCISES, CheckResult, check, exercise, for_notebook
from jumplab.rigs import humanoid_2d
from jumplab.stages import Stage

G = 9.81


def _jump(landing, target, stages=()):
    landing, target = np.asarray(landing, float), np.asarray(target, float)
    return SimpleNamespace(landing=landing, target=target,
                           landing_error=float(np.linalg.norm(landing - target)),
                           motion=SimpleNamespace(stages=tuple(stages), fps=60))


JUMP_T = _jump([1.03, 0.0], [1.0, 0.0],
               [Stage.WINDUP] * 10 + [Stage.THRUST] * 5 + [Stage.IN_AIR] * 27
               + [Stage.LANDING] * 8)
JUMP_E = _jump([0.99, 0.0], [1.0, 0.0])
ERR = SimpleNamespace(max_speed=3.6)
JUMP_B = SimpleNamespace(budget=SimpleNamespace(elastic=2800.0, kinetic=240.0, potential=80.0,
                                                remaining=300.0))

DELTA = 2 * 0.12 - 2 * 0.12 * np.cos(np.pi / 4)   # compression of the 02/03 muscle
V07 = np.array([2.4, 2.4525])
E07 = 0.5 * 70 * (V07 @ V07) + 70 * G * 0.25


def _crouch_drop(rig, drop=0.20):
    """The CoM's drop when the pelvis is lowered ``drop`` with the feet planted, by hand."""
    from jumplab.ik import plant_feet

    pelvis = np.array(rig.root.offset, float) - [0.0, drop]
    planted = plant_feet(rig, pelvis[None])
    assert planted.reached[0]
    return float(rig.com()[1] - rig.com(planted.angles[0], pelvis)[1])


RIG = humanoid_2d()
THIGH = float(np.linalg.norm(np.subtract(*RIG.fk().positions[[RIG.index("knee_l"),
                                                              RIG.index("hip_l")]])))
DROP = _crouch_drop(RIG)

def _thigh_energy_by_hand(spin=True):
    """The thigh's kinetic energy, ½ m |v_G|² + ½ I ω², from the chain's symbols."""
    from jumplab.physics.chain import derive_chain

    d = derive_chain()
    S = d.symbols
    q_a, q_k = d.q[0], d.q[1]
    import sympy as sp

    r = sp.Matrix([S["x_A"] + S["l_s"] * sp.sin(q_a) + S["d_t"] * sp.sin(q_a - q_k),
                   S["y_A"] + S["l_s"] * sp.cos(q_a) + S["d_t"] * sp.cos(q_a - q_k)])
    v = r.diff(d.t)
    w = d.u[1] - d.u[0]
    return S["m_t"] * v.dot(v) / 2 + (S["I_t"] * w**2 / 2 if spin else 0)


THIGH_T = _thigh_energy_by_hand()
THIGH_T_NO_SPIN = _thigh_energy_by_hand(spin=False)
PLAN_SLOW = SimpleNamespace(takeoff_velocity=np.array([1.9, 2.5]))
SIM_FAST = SimpleNamespace(takeoff_speed=4.1)


# -- notebook 13: the takeoff event by hand, and stand-ins for its two panels ----------------
def _takeoff_step_by_hand(fy, start, min_steps):
    fy = np.asarray(fy, float)
    for k in range(int(start), len(fy) - int(min_steps) + 1):
        if np.all(fy[k:k + int(min_steps)] <= 0):
            return k
    return -1


def _takeoff_first_zero(fy, start, min_steps):
    return _takeoff_step_by_hand(fy, start, 1)


class _AirPanel:
    """A stand-in for notebook 13's replan panel: planned air time by target distance."""

    air = {0.5: 0.42, 0.75: 0.49}

    def __init__(self):
        self.result = {}

    def set(self, x):
        self.result = {"planned_t_air": self.air[round(x, 2)]}


def _leg_panel():
    from jumplab.widgets.landing import LegSpringPanel

    return LegSpringPanel(speed=2.1, render=False)


# -- the code and predict-then-slide exercises of notebooks 00-05, answered by hand ----------
def _jump_00():
    import jumplab as jl

    return jl.plan_jump(RIG, (1.0, 0.0), method="energy")


JUMP_00 = _jump_00()
MIDDLE_00 = JUMP_00.motion.stages[JUMP_00.motion.n_frames // 2].label


def _air_time(stages, fps):
    return sum(s is Stage.IN_AIR for s in stages) / fps


def _air_frames(stages, fps):
    return sum(s is Stage.IN_AIR for s in stages)


def _ankle_by_fk(l1, l2, hip, knee):
    """The ankle relative to the hip, by the rig's forward kinematics when l1, l2 are its own
    bone lengths, else by the planar formula."""
    knee_pt = np.stack([l1 * np.sin(hip), -l1 * np.cos(hip)], -1)
    return knee_pt + np.stack([l2 * np.sin(hip - knee), -l2 * np.cos(hip - knee)], -1)


def _ankle_knee_forward(l1, l2, hip, knee):
    return _ankle_by_fk(l1, l2, hip, -np.asarray(knee))


def _spring(r, theta):
    return 2 * np.asarray(r) * np.cos(np.asarray(theta) / 2)


def _seed_spring(r, theta):
    return np.asarray(r) * np.sin(np.pi - np.asarray(theta)) / np.sin(np.asarray(theta) / 2)


def _torque_sympy(sign=-1):
    import sympy as sp

    k, r, theta, s_rest = sp.symbols("k r theta s_rest")   # plain symbols, matched by name
    energy = k * (s_rest - 2 * r * sp.cos(theta / 2)) ** 2 / 2
    return sign * sp.diff(energy, theta)


def _takeoff_by_hand(x0, x, t_air, g=9.81):
    gv = np.zeros(len(x))
    gv[1] = -g
    return (np.asarray(x, float) - np.asarray(x0, float)) / t_air - gv * t_air / 2


def _takeoff_wrong_sign(x0, x, t_air, g=9.81):
    return _takeoff_by_hand(x0, x, t_air, -g)


def _pd_by_step_response(kp, kd, dt, n):
    from jumplab.control import step_response

    return step_response(kp, kd, dt, duration=(n - 1) * dt).position[:n]


def _pd_explicit(kp, kd, dt, n):
    x, v, prev = np.zeros(n), 0.0, None
    for i in range(n - 1):
        e = 1.0 - x[i]
        u = kp * e + kd * (e - (e if prev is None else prev))
        prev = e
        x[i + 1] = x[i] + v * dt
        v += u * dt
    return x


E_RATIO = ((1 - np.cos(np.pi / 3)) / (1 - np.cos(np.pi / 6))) ** 2

# key -> (context, right answer computed by hand here, a wrong answer)
CASES = {
    "00.1": ({}, "in-air", "thrust"),
    "00.2": ({}, (2 / G) ** 0.5, 0.5),
    "01.1": ({}, np.degrees(np.arccos(0.10 / THIGH)), 90.0),
    "01.2": ({"rig": RIG}, DROP, 0.20),
    "02.1": ({}, 0.24 * np.cos(np.pi / 4), 0.24),
    "02.2": ({}, 4000 * DELTA**2, 8000 * DELTA**2),
    "02.3": ({}, (G * 1.5) ** 0.5, (2 * G * 1.5) ** 0.5),
    "03.1": ({}, 8000 * DELTA * 0.12 * np.sin(np.pi / 4), 8000 * DELTA * 0.12),
    "03.2": ({}, 60.0, 30.0),
    "03.3": ({}, 40 / (3.26 * 0.1849), 40 / 3.26),
    "04.1": ({}, [2.4, 2.4525], [2.4, -2.4525]),
    "04.2": ({}, (2 * 5**0.5 / 2 / G) ** 0.5, (2 / G) ** 0.5),
    "04.3": ({}, (G * (5**0.5 / 2 + 0.5)) ** 0.5, 3.0),
    "04.4": ({}, 12.25 / G, 12.25 / (2 * G)),
    "05.1": ({}, np.degrees(np.arccos((0.49 - 2 * 0.1849) / (2 * 0.1849))), 109.0),
    "05.2": ({}, 0.075, 0.15),
    "05.3": ({}, 0.17, 0.23),
    "05.4": ({}, 3.0, 0.05 / 60),
    "00.3": ({"jump": JUMP_00}, MIDDLE_00, "thrust"),
    "00.4": ({}, _air_time, _air_frames),
    "01.3": ({}, _ankle_by_fk, _ankle_knee_forward),
    "01.4": ({"rig": RIG}, "backward", "forward"),
    "02.4": ({}, _spring, _seed_spring),
    "02.5": ({}, E_RATIO, 4.0),
    "03.4": ({}, _torque_sympy(), _torque_sympy(+1)),
    "03.5": ({}, 0.25, 0.5),
    "04.5": ({}, _takeoff_by_hand, _takeoff_wrong_sign),
    "04.6": ({}, "up", "down"),
    "05.5": ({}, _pd_by_step_response, _pd_explicit),
    "05.6": ({}, "unstable", "stable"),
    "06.1": ({"jump": JUMP_T}, 0.03, 0.3),
    "06.2": ({}, [1.9 / 0.3, 2.45 / 0.3], [8.0, 2.45 / 0.3]),
    "07.1": ({}, 35 * (V07 @ V07), 70 * (V07 @ V07)),
    "07.2": ({}, E07, 35 * (V07 @ V07)),
    "07.5": ({}, E07 / 0.0049, 2 * E07 / 0.0049),
    "08.1": ({"torque": JUMP_T, "energy": JUMP_E}, "energy", "torque"),
    "08.2": ({"torque": JUMP_T, "energy": JUMP_E}, 3.0, 1 / 3),
    "08.3": ({"torque": JUMP_B}, (240.0 + 80.0) / (2800.0 - 300.0), (240.0 + 80.0) / 2800.0),
    "09.1": ({"err": ERR}, 3.6**2 / G, 3.6**2 / (2 * G)),
    "09.2": ({}, 0.175, 5.7),
    "10.1": ({}, "trails", "ghosts"),
    "10.2": ({}, "ghosts", "strip"),
    "10.3": ({"jump": JUMP_T}, 27, 30),
    "11.1": ({}, (G) ** 0.5, (G / 2) ** 0.5),
    "11.2": ({}, 2 * (1 / G) ** 0.5, (1 / G) ** 0.5),
    "11.4": ({}, (0.8 / (G * 0.25)) ** 0.5, 0.3),
    "11.6": ({}, 1 / 60, 60.0),
    "12.1": ({}, THIGH_T, THIGH_T_NO_SPIN),
    "12.2": ({"jump": PLAN_SLOW, "sim": SIM_FAST}, "yes", "no"),
    "13.1": ({}, _takeoff_step_by_hand, _takeoff_first_zero),
    "13.2": ({"panel": _leg_panel()}, "double", "quadruple"),
    "13.3": ({"panel": _AirPanel()}, "longer", "shorter"),
}


def test_every_exercise_has_a_case():
    assert set(CASES) == set(EXERCISES)


@pytest.mark.parametrize("key", sorted(EXERCISES))
def test_right_answer_passes(key):
    context, right, _ = CASES[key]
    result = check(key, right, **context)
    assert isinstance(result, CheckResult)
    assert result.correct, result.message
    assert result.status == "correct" and bool(result)


@pytest.mark.parametrize("key", sorted(EXERCISES))
def test_wrong_answer_fails_with_a_hint(key):
    context, _, wrong = CASES[key]
    result = check(key, wrong, **context)
    assert not result.correct
    assert result.status == "wrong"
    assert result.message.startswith("Not yet:") and len(result.message) > 20


@pytest.mark.parametrize("key", sorted(EXERCISES))
def test_unanswered_reports_and_does_not_raise(key):
    for blank in (..., None):
        result = check(key, blank)  # no context needed before an answer exists
        assert result.status == "not answered" and not result.answered
        assert "not answered yet" in result.message


@pytest.mark.parametrize("key", sorted(EXERCISES))
def test_solution_is_right(key):
    context, right, _ = CASES[key]
    ex = exercise(key)
    sol = ex.solution(**context)
    assert check(key, sol, **context).correct
    if ex.kind in ("number", "vector"):
        assert np.allclose(np.asarray(sol, float), np.asarray(right, float), rtol=1e-3)


def test_known_mistakes_get_their_own_hint():
    assert "½ I_t ω²" in check("12.1", THIGH_T_NO_SPIN).message
    assert "seed's τ = r F" in check("03.1", 8000 * DELTA * 0.12).message
    assert "vertical reach" in check("04.4", 12.25 / (2 * G)).message
    assert "sign of g" in check("04.1", [2.4, -2.4525]).message
    assert "seed's budget" in check("07.2", 35 * (V07 @ V07)).message
    assert "budget.remaining" in check("08.3", 320.0 / 2800.0, torque=JUMP_B).message
    assert "potential" in check("08.3", 240.0 / 2500.0, torque=JUMP_B).message


def test_unit_mistakes_are_recognised():
    assert "radians" in check("03.2", np.radians(60.0)).message
    assert "centimetres" in check("04.4", 100 * 12.25 / G).message


def test_badly_shaped_answers_are_wrong_not_errors():
    assert "shape" in check("04.1", 2.4).message
    assert "shape" in check("02.1", [0.1, 0.2]).message
    assert not check("02.1", "a lot").correct
    assert not check("02.1", float("nan")).correct
    assert "not one of the options" in check("00.1", "flying").message


def test_choice_accepts_stages_and_aliases():
    assert check("00.1", Stage.IN_AIR).correct
    assert check("00.1", "In air").correct
    assert check("10.1", "Trail").correct


def test_missing_context_and_unknown_keys_raise():
    with pytest.raises(JumpLabError, match="needs jump"):
        check("06.1", 0.03)
    with pytest.raises(JumpLabError, match="no exercise"):
        check("99.9", 1.0)


def test_each_notebook_has_at_least_two_exercises():
    for number in (0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11):
        assert len(for_notebook(number)) >= 2, number


def test_results_render_as_html():
    html = check("02.1", 0.1).__repr__() + check("02.1", 0.1)._repr_html_()
    assert "Exercise 02.1" in html


def test_skeleton_exercises_check_against_the_rig():
    # 01.1: the knee ends up 10 cm below the hip in forward kinematics
    q = np.zeros(RIG.n_dof)
    q[RIG.dof_index("hip_l")] = np.radians(exercise("01.1").solution())
    kin = RIG.fk(q)
    below = kin.positions[RIG.index("hip_l"), 1] - kin.positions[RIG.index("knee_l"), 1]
    assert abs(below - 0.10) < 1e-3
    assert "horizontal" in check("01.1", np.degrees(np.arcsin(0.10 / THIGH))).message
    assert "radians" in check("01.1", np.arccos(0.10 / THIGH)).message
    leg = THIGH + 0.246 * 1.75
    assert "thigh length alone" in check("01.1", np.degrees(np.arccos(0.10 / leg))).message
    # 01.2: the CoM falls less than the pelvis, and the common slips get their own hints
    assert 0.10 < DROP < 0.20
    assert "pelvis's drop" in check("01.2", 0.20, rig=RIG).message
    assert "positive" in check("01.2", -DROP, rig=RIG).message
    assert "centimetres" in check("01.2", 100 * DROP, rig=RIG).message
    # a taller rig gives its own answer: the check reads the rig it is given
    tall = humanoid_2d(height=2.0)
    assert check("01.2", _crouch_drop(tall), rig=tall).correct
    with pytest.raises(JumpLabError, match="needs rig"):
        check("01.2", DROP)


def test_code_and_prediction_exercises_give_their_hints():
    # 00-05: a function or a sympy expression the check runs, and predictions checked against
    # what the notebook's slider panel shows
    assert MIDDLE_00 == "in-air"
    assert "number of frames" in check("00.4", _air_frames).message
    assert "h - k" in check("01.3", _ankle_knee_forward).message
    assert "lower leg swings" in check("01.4", "forward", rig=RIG).message
    assert "0/0" in check("02.4", _seed_spring).message
    assert "arrays" in check("02.4", lambda r, theta: 2 * r * np.cos(theta / 2)
                             if np.ndim(theta) == 0 else float(theta[0])).message
    assert "θ⁴" in check("02.5", 4.0).message
    assert "The sign" in check("03.4", _torque_sympy(+1)).message
    assert "symbol the equation does not" in check("03.4", _torque_sympy() * sympy_x()).message
    assert "four times the inertia" in check("03.5", 0.5).message
    assert "sign" in check("04.5", _takeoff_wrong_sign).message
    assert "past t*" in check("04.6", "down").message
    assert "velocity first" in check("05.5", _pd_explicit).message
    assert "Kd Δt / m" in check("05.6", "stable").message
    assert "expected a function" in check("05.5", 3.0).message


def sympy_x():
    import sympy as sp

    return sp.Symbol("x")


# -- the code and predict-then-slide exercises of notebooks 06-11, answered by hand ----------
class _Panel611:
    """A slider panel stand-in: ``set(**values)`` recomputes ``result`` from every value."""

    def __init__(self, compute, **values):
        self.compute, self.values = compute, dict(values)
        self.result = compute(**self.values)

    def set(self, **values):
        self.values.update(values)
        self.result = self.compute(**self.values)


def _takeoff_by_hand_611(fy, start):
    for i in range(start, len(fy)):
        if fy[i] <= 0:
            return i
    return -1


def _takeoff_from_zero_611(fy, start):
    return _takeoff_by_hand_611(fy, 0)


def _budget_by_hand_611(M, v0, dh, g=9.81):
    return 0.5 * M * sum(c * c for c in v0) + M * g * dh


def _budget_seed_611(M, v0, dh, g=9.81):
    return 0.5 * M * sum(c * c for c in v0)


def _exponent_by_hand_611(k, reach):
    lk, lr = np.log(k), np.log(reach)
    return float(((lk - lk.mean()) * (lr - lr.mean())).sum() / ((lk - lk.mean()) ** 2).sum())


def _exponent_linear_611(k, reach):
    return float(np.polyfit(k, reach, 1)[0])


def _force_by_hand_611(com, dt, mass, g=9.81):
    com = np.asarray(com, float)
    acc = np.diff(com, 2, axis=0) / dt**2
    acc[:, 1] += g
    return mass * acc


def _force_no_gravity_611(com, dt, mass, g=9.81):
    return mass * np.diff(np.asarray(com, float), 2, axis=0) / dt**2


def _trail_by_hand_611(stages, stage, every):
    return np.array([i for i, s in enumerate(stages) if s is stage][::every])


def _trail_global_611(stages, stage, every):
    return np.array([i for i in range(0, len(stages), every) if stages[i] is stage])


def _time_above_by_hand_611(v0y, h, g=9.81):
    d = v0y**2 - 2 * g * h
    return 2 * d**0.5 / g if d > 0 else 0.0


def _time_to_apex_above_611(v0y, h, g=9.81):
    return _time_above_by_hand_611(v0y, h, g) / 2


_STAGES_06 = [Stage.WINDUP] * 4 + [Stage.THRUST] * 5 + [Stage.IN_AIR] * 20 + [Stage.LANDING] * 6
_COM_06 = np.array([[0.0, 0.99]] * 4 + [[0.05 * i, 0.80 + 0.02 * i] for i in range(5)]
                   + [[0.3 + 0.04 * i, 0.92 + 0.3 * np.sin(np.pi * i / 19)] for i in range(20)]
                   + [[1.1, 0.85]] * 6)
JUMP_06 = SimpleNamespace(motion=SimpleNamespace(stages=tuple(_STAGES_06), com=_COM_06, fps=60))
FRAMES_06 = _Panel611(lambda frame: {"com": _COM_06[frame], "stage": _STAGES_06[frame].label},
                       frame=0)
BUDGET_07 = _Panel611(lambda x, budget: {"elastic": 167.0, "kinetic": 180.0, "potential": 37.0,
                                          "remaining": 16.0}, x=1.0, budget="full")
SENS_08 = _Panel611(lambda k_scale, x, t_windup=0.3: {
    "energy_error": 1e-9 if 1.24 * k_scale >= x else float("nan"),
    "energy_windup_acceleration": 2.776 / t_windup}, k_scale=1.0, x=0.8)
HURDLE_11 = _Panel611(lambda x_obstacle: {"t_min": (2 * 0.3 / (G * x_obstacle
                                                                 * (1 - x_obstacle))) ** 0.5},
                       x_obstacle=0.5)

CASES.update({
    "06.3": ({"panel": FRAMES_06, "jump": JUMP_06}, "below", "above"),
    "06.4": ({}, _takeoff_by_hand_611, _takeoff_from_zero_611),
    "07.3": ({}, _budget_by_hand_611, _budget_seed_611),
    "07.4": ({"panel": BUDGET_07}, "more", "less"),
    "08.4": ({}, _exponent_by_hand_611, _exponent_linear_611),
    "08.5": ({"panel": SENS_08}, "no", "yes"),
    "09.3": ({"panel": SENS_08}, 3.0, 1 / 3),
    "09.4": ({}, _force_by_hand_611, _force_no_gravity_611),
    "10.4": ({}, _trail_by_hand_611, _trail_global_611),
    "10.5": ({"panel": FRAMES_06, "jump": JUMP_06}, "same", "takeoff"),
    "11.5": ({}, _time_above_by_hand_611, _time_to_apex_above_611),
    "11.3": ({"panel": HURDLE_11}, "longer", "shorter"),
})


def test_code_and_prediction_exercises_06_11_give_their_hints():
    assert "before start" in check("06.4", _takeoff_from_zero_611).message
    assert "still pushes" in check("06.4", lambda fy, s: _takeoff_by_hand_611(fy, s) - 1).message
    assert "seed's budget" in check("07.3", _budget_seed_611).message
    assert "the ½ is missing" in check("07.3", lambda M, v0, dh, g=9.81:
                                       2 * _budget_by_hand_611(M, v0, dh, g)
                                       - 2 * M * g * dh + M * g * dh).message
    assert "logarithms" in check("08.4", _exponent_linear_611).message
    assert "Upside down" in check("08.4", lambda k, r: 1 / _exponent_by_hand_611(k, r)).message
    assert "carries the weight" in check("09.4", _force_no_gravity_611).message
    assert "sign of g" in check("09.4", lambda c, dt, m, g=9.81:
                                _force_by_hand_611(c, dt, m, -g)).message
    assert "grows as the windup" in check("09.3", 1 / 3, panel=SENS_08).message
    assert "stage's first frame" in check("10.4", _trail_global_611).message
    assert "no force along it" in check("10.5", "takeoff", panel=FRAMES_06,
                                        jump=JUMP_06).message
    assert "on the way down" in check("11.5", _time_to_apex_above_611).message
    assert "expected a function" in check("11.5", 0.3).message
    # the prediction checks move the panel the student sees
    check("08.5", "no", panel=SENS_08)
    assert SENS_08.values["k_scale"] == 0.6
    check("11.3", "longer", panel=HURDLE_11)
    assert HURDLE_11.values["x_obstacle"] == 0.8

