"""The symbolic identities behind the equations, and the physics they imply."""

from __future__ import annotations

import numpy as np
import pytest
import sympy as sp
from hypothesis import example, given, settings
from hypothesis import strategies as st
from numpy.testing import assert_allclose

import jumplab.equations as eq


def sym(e, name, dim=None):
    return e.derive(dim).symbols[name]


# -- muscle geometry -----------------------------------------------------------------------
def test_seed_form_equals_two_r_cos_half_theta():
    r, theta = sym(eq.seed_spring_length, "r"), sym(eq.seed_spring_length, "theta")
    seed = eq.seed_spring_length.expr
    assert sp.simplify(seed - 2 * r * sp.cos(theta / 2)) == 0
    assert sp.simplify(eq.spring_length.expr - 2 * r * sp.cos(theta / 2)) == 0
    # the seed's form is 0/0 at a straight limb; its limit is 2r
    assert seed.subs(theta, 0) is sp.nan
    assert sp.limit(seed, theta, 0) == 2 * r


def test_straight_limb_is_finite_and_two_r():
    r = np.array([0.1, 0.2, 0.35])
    with np.errstate(all="raise"):
        assert_allclose(eq.seed_spring_length(r, 0.0), 2 * r, rtol=0, atol=0)
        assert_allclose(eq.spring_length(r, 0.0), 2 * r, rtol=0, atol=0)
        assert_allclose(eq.spring_length_general(r, r, 0.0), 2 * r, rtol=1e-15)
        assert np.all(eq.moment_arm(r, 0.0) == 0)
        assert np.all(eq.muscle_torque(1e4, r, 0.0, 2 * r) == 0)


def test_general_length_reduces_to_isosceles_on_0_pi():
    d = eq.spring_length_general
    r1, r2, theta = (sym(d, n) for n in ("r1", "r2", "theta"))
    equal = d.expr.subs(r2, r1)
    refined = d.derivation[-1][1].rhs  # written with equal anchors r
    assert sp.simplify(refined - eq.spring_length.expr) == 0
    # and numerically that the refined step is right on [0, pi]
    th = np.linspace(0, np.pi, 101)
    f = sp.lambdify((r1, theta), equal)
    assert_allclose(f(0.3, th), eq.spring_length(0.3, th), atol=1e-15)
    # the law of cosines: a right angle at b (theta = pi/2) is Pythagoras
    assert sp.simplify(d.expr.subs(theta, sp.pi / 2) - sp.sqrt(r1**2 + r2**2)) == 0


def test_rest_length_is_sum_of_anchors():
    r1, r2 = sym(eq.rest_length, "r1"), sym(eq.rest_length, "r2")
    assert sp.simplify(eq.rest_length.expr - (r1 + r2)) == 0


# -- torque ----------------------------------------------------------------------------------
def test_true_torque_is_minus_energy_gradient():
    tq, en = eq.muscle_torque, eq.muscle_energy
    theta = sym(tq, "theta")
    assert sym(en, "theta") == theta
    assert sp.simplify(tq.expr - (-sp.diff(en.expr, theta))) == 0


def test_true_torque_is_hooke_force_times_moment_arm():
    k, r, theta, s_rest = (sym(eq.muscle_torque, n) for n in ("k", "r", "theta", "s_rest"))
    delta = s_rest - eq.spring_length.expr
    force = eq.hooke_force.expr.subs(sym(eq.hooke_force, "displacement"), delta)
    arm = eq.moment_arm.expr
    assert sp.simplify(eq.muscle_torque.expr - force * arm) == 0
    # the moment arm is the rate the chord shortens (virtual work)
    assert sp.simplify(arm + sp.diff(eq.spring_length.expr, theta)) == 0
    # the seed's r F overstates it by 1 / sin(theta / 2)
    seed = eq.seed_torque.expr.subs(sym(eq.seed_torque, "F"), force)
    assert sp.simplify(seed / eq.muscle_torque.expr - 1 / sp.sin(theta / 2)) == 0


def test_numeric_torque_matches_finite_difference_of_energy():
    th = np.linspace(0.1, 2.5, 50)
    h = 1e-6
    num = -(eq.muscle_energy(5e3, 0.2, th + h, 0.4) - eq.muscle_energy(5e3, 0.2, th - h, 0.4))
    assert_allclose(eq.muscle_torque(5e3, 0.2, th, 0.4), num / (2 * h), rtol=1e-6)
    assert np.all(eq.muscle_torque(5e3, 0.2, th, 0.4) < 0), "a compressed muscle extends"


# -- dynamics ---------------------------------------------------------------------------------
def test_impulse_momentum_acceleration_chain():
    tau, dt, m, r = 12.0, 0.01, 3.0, 0.4
    L = eq.angular_impulse(tau, dt)
    p = eq.tangential_momentum(L, r)
    a = eq.linear_acceleration(m, p, dt)
    # the tangential acceleration of the limb's end: r a_theta
    assert_allclose(a, r * eq.angular_acceleration(tau, m, r), rtol=1e-14)
    assert_allclose(eq.angular_acceleration(tau, m, r), tau / eq.moment_of_inertia(m, r))


# -- path -------------------------------------------------------------------------------------
@pytest.mark.parametrize("dim", [2, 3])
def test_takeoff_velocity_lands_on_target(dim):
    d = eq.takeoff_velocity.derive(dim)
    x0, x, t, g = d.symbols["x0"], d.symbols["x"], d.symbols["t_air"], d.symbols["g"]
    grav = [0, -g, 0][:dim]
    for i in range(dim):
        landed = x0[i] + d.expr[i] * t + grav[i] * t**2 / 2
        assert sp.simplify(landed - x[i]) == 0
    rng = np.random.default_rng(1)
    a, b = rng.uniform(-2, 2, (50, dim)), rng.uniform(-2, 2, (50, dim))
    ta = rng.uniform(0.2, 1.5, 50)
    assert_allclose(eq.ballistic_position(a, eq.takeoff_velocity(a, b, ta), ta), b, atol=1e-12)


@pytest.mark.parametrize("dim", [2, 3])
def test_least_speed_air_time_is_stationary_minimum(dim):
    tv, ts = eq.takeoff_velocity.derive(dim), eq.min_speed_air_time.derive(dim)
    x0, x, g = ts.symbols["x0"], ts.symbols["x"], ts.symbols["g"]
    assert tv.symbols["x0"] == x0 and tv.symbols["x"] == x
    t = tv.symbols["t_air"]
    speed2 = sum(c**2 for c in tv.expr)
    t_star = ts.expr
    assert sp.simplify(sp.diff(speed2, t).subs(t, t_star)) == 0
    assert sp.simplify(sp.diff(speed2, t, 2).subs(t, t_star)).is_positive
    # |v0|^2 at t* is g (|Delta| + Delta_y)
    norm = sp.sqrt(sum((x[i] - x0[i]) ** 2 for i in range(dim)))
    least = g * (norm + x[1] - x0[1])
    assert sp.simplify(speed2.subs(t, t_star) - least) == 0
    assert sp.simplify(eq.min_takeoff_speed.derive(dim).expr ** 2 - least) == 0


@settings(max_examples=60, deadline=None)
@given(
    dx=st.floats(-3, 3), dy=st.floats(-1.5, 1.5), dz=st.floats(-2, 2),
    factor=st.floats(0.3, 3.0),
)
# a drop almost straight down: |Δ| + Δy cancels unless written h² / (|Δ| − Δy)
@example(dx=1.192092896e-07, dy=-0.75, dz=0.0, factor=2.0)
def test_least_speed_beats_any_other_air_time(dx, dy, dz, factor):
    target = np.array([dx, dy, dz])
    if np.linalg.norm(target) < 1e-3 or abs(factor - 1) < 1e-6:
        return
    t_star = eq.min_speed_air_time([0, 0, 0], target)
    best = np.linalg.norm(eq.takeoff_velocity([0, 0, 0], target, t_star))
    other = np.linalg.norm(eq.takeoff_velocity([0, 0, 0], target, factor * t_star))
    assert best <= other * (1 + 1e-12)
    assert best == pytest.approx(float(eq.min_takeoff_speed([0, 0, 0], target)), rel=1e-12)


def test_windup_acceleration_reaches_takeoff_velocity():
    v0, vi, tw = np.array([2.0, 3.0, -0.5]), np.array([0.3, 0.0, 0.1]), 0.4
    a = eq.windup_acceleration(v0, vi, tw)
    assert_allclose(vi + a * tw, v0)
    assert_allclose(eq.windup_acceleration(v0, None, tw), v0 / tw)


# -- reach ------------------------------------------------------------------------------------
def test_seed_calibration_ranges_are_one_speed_range():
    flat = eq.speed_for_flat_distance([1.0, 1.5])
    vertical = eq.speed_for_vertical_height([0.5, 0.75])
    assert_allclose(flat, vertical, rtol=1e-15)
    assert_allclose(flat, [3.13, 3.84], atol=0.005)
    # symbolically: a flat range d and a vertical height d/2 need the same speed
    d, g = sym(eq.speed_for_flat_distance, "d"), sym(eq.speed_for_flat_distance, "g")
    h = sym(eq.speed_for_vertical_height, "h")
    assert sp.simplify(eq.speed_for_flat_distance.expr
                       - eq.speed_for_vertical_height.expr.subs(h, d / 2)) == 0
    v = sym(eq.max_flat_distance, "v")
    assert sp.simplify(eq.max_flat_distance.expr - 2 * eq.max_vertical_height.expr) == 0
    assert sp.simplify(eq.max_flat_distance.expr.subs(v, eq.speed_for_flat_distance.expr)
                       - d) == 0
    assert g in eq.max_flat_distance.expr.free_symbols


def test_safety_parabola_is_the_least_speed_boundary():
    rng = np.random.default_rng(2)
    v = rng.uniform(1, 6, 100)
    dx = rng.uniform(0, 1, 100) * eq.max_flat_distance(v) * 1.5
    dy = eq.reach_height(dx, v)
    assert_allclose(eq.min_takeoff_speed(np.zeros((100, 2)), np.stack([dx, dy], -1)), v,
                    rtol=1e-10)
    # below the parabola needs less speed, above more
    below = eq.min_takeoff_speed(np.zeros((100, 2)), np.stack([dx, dy - 0.1], -1))
    above = eq.min_takeoff_speed(np.zeros((100, 2)), np.stack([dx, dy + 0.1], -1))
    assert np.all(below < v) and np.all(above > v)


@pytest.mark.parametrize("dim", [2, 3])
def test_apex_plan_reaches_apex_and_lands(dim):
    rng = np.random.default_rng(3)
    x0 = rng.uniform(-1, 1, (40, dim))
    x = rng.uniform(-1, 1, (40, dim))
    H = np.maximum(x[:, 1] - x0[:, 1], 0) + rng.uniform(0.05, 1.0, 40)
    v0 = eq.apex_takeoff_velocity(x0, x, H)
    t_air = eq.apex_air_time(H, x[:, 1] - x0[:, 1])
    assert_allclose(eq.ballistic_position(x0, v0, t_air), x, atol=1e-12)
    t_apex = v0[:, 1] / 9.81
    assert_allclose(eq.ballistic_position(x0, v0, t_apex)[:, 1] - x0[:, 1], H, rtol=1e-12)
    assert np.all(t_air >= t_apex), "the landing is the later root"
    # symbolically, t_air solves the vertical kinematics with v0y = sqrt(2 g H)
    Hs, dy, g = (sym(eq.apex_air_time, n) for n in ("H", "dy", "g"))
    t = eq.apex_air_time.expr
    vy = eq.apex_vertical_speed.expr
    assert sp.simplify(vy * t - g * t**2 / 2 - dy) == 0


# -- energy, balance, control, flight ---------------------------------------------------------
def test_energy_budget_adds_thrust_rise():
    M, v, dh = 70.0, np.array([1.5, 2.0, 0.3]), 0.25
    full = eq.required_elastic_energy(M, v, dh)
    assert_allclose(full - eq.kinetic_energy(M, v), eq.potential_energy(M, dh), rtol=1e-14)
    assert_allclose(eq.kinetic_energy(M, v), eq.kinetic_energy(M, np.linalg.norm(v)))
    # the elastic energy of a muscle is the Hooke work
    assert_allclose(eq.muscle_energy(1e4, 0.2, 1.0, 0.4),
                    eq.elastic_energy(1e4, eq.compression(0.4, eq.spring_length(0.2, 1.0))))


def test_kinetic_energy_axis_rule():
    v = np.array([[3.0, 4.0], [0.0, 1.0]])
    assert_allclose(eq.kinetic_energy(2.0, v), [25.0, 1.0])                # vectors
    assert_allclose(eq.kinetic_energy(np.array([2.0, 2.0]), v[:, 0]), [9.0, 0.0])  # speeds
    assert_allclose(eq.kinetic_energy(2.0, [3.0, 4.0], vector=False), [9.0, 16.0])


@settings(max_examples=50, deadline=None)
@given(cx=st.floats(-1, 1), cy=st.floats(0, 2), cz=st.floats(-1, 1),
       px=st.floats(-1, 1), pz=st.floats(-1, 1))
def test_balance_error_symmetric_and_ignores_height(cx, cy, cz, px, pz):
    a = eq.balance_error([cx, cy, cz], [px, 5.0, pz])
    assert a == pytest.approx(float(eq.balance_error([px, 0.0, pz], [cx, cy, cz])), abs=1e-15)
    assert a == pytest.approx(float(eq.balance_error([cx, cy, cz], [px, pz])), abs=1e-15)
    assert a == pytest.approx(np.hypot(cx - px, cz - pz), abs=1e-15)


def test_discrete_pd_converges_to_continuous():
    Kp, Kd, t = 3.0, 0.7, 1.1
    exact = Kp * np.sin(t) + Kd * np.cos(t)
    errors = []
    for dt in (1e-2, 1e-3, 1e-4):
        kd = eq.discrete_derivative_gain(Kd, dt)
        errors.append(abs(eq.pd_output(Kp, kd, np.sin(t), np.sin(t - dt)) - exact))
    assert errors[0] > errors[1] > errors[2] and errors[2] < 1e-4
    u, kp, kd = (eq.pd_output.lhs, *(sym(eq.pd_output, n) for n in ("kp", "kd")))
    assert u.name == "u" and {kp, kd} <= eq.pd_output.expr.free_symbols


@pytest.mark.parametrize("dim", [2, 3])
def test_flight_conserves_energy_and_horizontal_momentum(dim):
    rng = np.random.default_rng(4)
    x0, v0 = rng.uniform(-1, 1, dim), rng.uniform(-3, 3, dim)
    t = np.linspace(0, 1.2, 61)
    x = eq.ballistic_position(x0, v0, t)
    v = eq.ballistic_velocity(v0, t)
    E = eq.flight_energy(70.0, x, v)
    assert np.ptp(E) <= 1e-12 * abs(E[0]) + 1e-10
    p = eq.horizontal_momentum(70.0, v)
    assert p.shape == (61, dim - 1)
    assert np.ptp(p, axis=0).max() <= 1e-12
    steps = dict(eq.flight_energy.derive(dim).steps)
    assert steps["so it keeps its takeoff value"].rhs == 0
