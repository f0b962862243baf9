"""Bad input to the equations is refused with a JumpLabError naming the value and the limit."""

from __future__ import annotations

import numpy as np
import pytest

import jumplab.equations as eq
from jumplab.errors import JumpLabError


@pytest.mark.parametrize(
    "call, words",
    [
        (lambda: eq.takeoff_velocity([0, 0], [1, 0], 0.0), ["t_air", "> 0", "got 0"]),
        (lambda: eq.takeoff_velocity([0, 0], [1, 0], -0.3), ["t_air", "> 0", "-0.3"]),
        (lambda: eq.takeoff_velocity([0, 0], [1, 0], [0.4, -1.0]),
         ["t_air", "> 0", "-1", "index (1,)"]),
        (lambda: eq.windup_acceleration([1, 2], None, 0.0), ["t_windup", "> 0"]),
        (lambda: eq.windup_acceleration([1, 2], [0, 0], -1), ["t_windup", "> 0", "-1"]),
        (lambda: eq.takeoff_velocity([0, np.nan], [1, 0], 0.5), ["x0", "finite", "nan"]),
        (lambda: eq.takeoff_velocity([0, 0], [np.inf, 0], 0.5), ["x", "finite", "inf"]),
        (lambda: eq.spring_length(0.2, np.nan), ["theta", "finite"]),
        (lambda: eq.spring_length(0.2, 4.0), ["theta", "[-pi, pi]", "4"]),
        (lambda: eq.spring_length(-0.2, 0.5), ["r", "> 0", "-0.2"]),
        (lambda: eq.elastic_energy(-5.0, 0.1), ["k", ">= 0", "-5"]),
        (lambda: eq.hooke_force(-1.0, 0.1), ["k", ">= 0"]),
        (lambda: eq.muscle_torque(-1.0, 0.2, 0.5, 0.4), ["k", ">= 0"]),
        (lambda: eq.kinetic_energy(-70.0, 3.0), ["m", "> 0", "-70"]),
        (lambda: eq.angular_acceleration(1.0, 0.0, 0.5), ["m", "> 0"]),
        (lambda: eq.angular_acceleration(1.0, 3.0, 0.0), ["r", "> 0"]),
        (lambda: eq.moment_of_inertia(-1.0, 0.5), ["m", "> 0"]),
        (lambda: eq.required_elastic_energy(-1.0, 3.0, 0.1), ["M", "> 0"]),
        (lambda: eq.takeoff_velocity([0, 0], [1, 0, 0], 0.5), ["x0 has 2", "x has 3"]),
        (lambda: eq.windup_acceleration([1, 2, 3], [0, 0], 0.5), ["v0 has 3", "v_initial has 2"]),
        (lambda: eq.min_speed_air_time([0, 0, 0, 0], [1, 0, 0, 0]), ["x0", "length 2 or 3"]),
        (lambda: eq.min_speed_air_time(0.0, 1.0), ["x0", "shape ()"]),
        (lambda: eq.takeoff_velocity([0, 0], [1, 0], 0.5, g=0.0), ["g", "> 0"]),
        (lambda: eq.takeoff_velocity([0, 0], [1, 0], "soon"), ["t_air", "real number"]),
        (lambda: eq.apex_air_time(0.2, 0.5), ["H = 0.2", "dy = 0.5", "below"]),
        (lambda: eq.apex_air_time(-0.2, -0.5), ["apex height H", "> 0"]),
        (lambda: eq.apex_takeoff_velocity([0, 0], [1, 0.8], 0.5), ["H = 0.5", "dy = 0.8"]),
        (lambda: eq.reach_height(1.0, 0.0), ["v", "> 0"]),
        (lambda: eq.pd_output(-1.0, 0.0, 0.1, 0.0), ["kp", ">= 0"]),
        (lambda: eq.discrete_derivative_gain(1.0, 0.0), ["dt", "> 0"]),
        (lambda: eq.balance_error([0, 1, 0], [0]), ["centroid", "length 2 or 3"]),
        (lambda: eq.flight_energy(1.0, [0, 1], [1, 0, 0]), ["x has 2", "v has 3"]),
        (lambda: eq.compression(0.4, -0.1), ["s", ">= 0"]),
    ],
)
def test_bad_input_raises_naming_value_and_limit(call, words):
    with pytest.raises(JumpLabError) as info:
        call()
    msg = str(info.value)
    for w in words:
        assert w in msg, f"{w!r} missing from {msg!r}"
    assert isinstance(info.value, ValueError)


def test_zero_displacement_least_speed_time_is_zero_then_refused():
    assert float(eq.min_speed_air_time([0, 0], [0, 0])) == 0.0
    assert float(eq.min_takeoff_speed([0, 0], [0, 0])) == 0.0
    with pytest.raises(JumpLabError, match="t_air"):
        eq.takeoff_velocity([0, 0], [0, 0], eq.min_speed_air_time([0, 0], [0, 0]))


def test_edges_give_no_nan_or_warnings():
    with np.errstate(all="raise"):
        assert float(eq.spring_length(0.2, np.pi)) == pytest.approx(0.0, abs=1e-15)
        assert float(eq.spring_length_general(0.2, 0.2, np.pi)) == pytest.approx(0.0, abs=1e-7)
        assert float(eq.apex_air_time(0.5, 0.5)) == pytest.approx(np.sqrt(2 * 0.5 / 9.81))
        assert float(eq.min_takeoff_speed([0, 0], [0, -1.0])) == 0.0   # a straight drop
        assert float(eq.max_flat_distance(0.0)) == 0.0
