"""Discrete PD control."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

import jumplab as jl
from jumplab import control as ctl


@given(e=st.floats(-10, 10), e0=st.floats(-10, 10), kp=st.floats(0, 100), kd=st.floats(0, 100))
def test_pd_law(e, e0, kp, kd):
    assert float(ctl.pd_output(kp, kd, e, e0)) == pytest.approx(kp * e + kd * (e - e0))


def test_controller_is_stateful_and_batched():
    pd = ctl.PDController(kp=[1.0, 2.0], kd=0.5)
    u0 = pd(np.array([1.0, 1.0]))
    np.testing.assert_allclose(u0, [1.0, 2.0])  # no derivative kick on the first step
    u1 = pd(np.array([0.0, 2.0]))
    np.testing.assert_allclose(u1, [0.0 + 0.5 * -1.0, 4.0 + 0.5 * 1.0])
    pd.reset()
    np.testing.assert_allclose(pd(np.array([3.0, 3.0])), [3.0, 6.0])
    with pytest.raises(jl.JumpLabError):
        ctl.PDController(kp=np.nan, kd=1.0)


def test_discrete_and_continuous_gains_agree():
    # a continuous PD law Kp, Kd sampled at two rates gives the same settled response
    kp, kd_c = 30.0, 8.0
    fast = ctl.step_response(kp, ctl.kd_discrete(kd_c, 1 / 240), dt=1 / 240, duration=3)
    slow = ctl.step_response(kp, ctl.kd_discrete(kd_c, 1 / 60), dt=1 / 60, duration=3)
    x_slow_on_fast = np.interp(fast.times, slow.times, slow.position)
    assert np.max(np.abs(fast.position - x_slow_on_fast)) < 0.05
    assert ctl.kd_continuous(ctl.kd_discrete(kd_c, 0.01), 0.01) == pytest.approx(kd_c)


def test_step_response_damping():
    dt = 1 / 60
    under = ctl.step_response(40.0, ctl.kd_discrete(2.0, dt), dt=dt, duration=5)
    over = ctl.step_response(40.0, ctl.kd_discrete(2 * np.sqrt(40.0) * 1.5, dt), dt=dt,
                             duration=5)
    assert under.position.max() > 1.2  # overshoot when lightly damped
    assert over.position.max() <= 1.0 + 1e-9  # none when overdamped
    assert abs(under.position[-1] - 1.0) < 0.1 and abs(over.position[-1] - 1.0) < 0.05
    assert under.times.shape == under.control.shape == (301,)


def test_step_response_refuses_bad_input():
    with pytest.raises(jl.JumpLabError, match="dt"):
        ctl.step_response(1.0, 1.0, dt=0.0)
    with pytest.raises(jl.JumpLabError, match="diverged"):
        ctl.step_response(1e7, 0.0, dt=0.1, duration=100)


def test_agrees_with_equations_module():
    eq = pytest.importorskip("jumplab.equations")
    rng = np.random.default_rng(2)
    e, e0 = rng.normal(size=(2, 200))
    kp, kd = rng.uniform(0, 50, (2, 200))
    # one PD law, one argument order: the control module's is the derived equation itself
    assert ctl.pd_output is eq.pd_output
    np.testing.assert_allclose(ctl.PDController(kp, kd, initial_error=e0)(e),
                               eq.pd_output(kp, kd, e, e0), rtol=1e-12, atol=1e-12)
    dt = rng.uniform(1e-3, 0.1, 200)
    kd_c = rng.uniform(0, 10, 200)
    np.testing.assert_allclose([ctl.kd_discrete(a, b) for a, b in zip(kd_c, dt, strict=True)],
                               eq.discrete_derivative_gain(kd_c, dt), rtol=1e-12)


def test_nan_refused():
    with pytest.raises(jl.JumpLabError, match="e must be finite"):
        ctl.pd_output(1.0, 1.0, np.nan, 0.0)
    with pytest.raises(jl.JumpLabError, match="kd must be finite"):
        ctl.pd_output(1.0, np.inf, 1.0, 0.0)
    pd = ctl.PDController(kp=1.0, kd=1.0)
    with pytest.raises(jl.JumpLabError, match="finite"):
        pd(np.array([1.0, np.nan]))
