"""Discrete PD control, as in the seed: ``u(t) = kp e(t) + kd (e(t) - e(t-1))``.

The seed's derivative term uses the change of error per *step*, not per second. A continuous
PD law ``u = Kp e + Kd de/dt`` sampled every ``dt`` seconds has
``de/dt ≈ (e(t) - e(t-1)) / dt``, so the two agree when::

    kp = Kp,    kd (discrete) = Kd (continuous) / dt

Halving the time step therefore doubles the discrete ``kd`` needed for the same damping
(:func:`kd_discrete`, :func:`kd_continuous`). The law itself, :func:`pd_output`, is the
derived equation :func:`jumplab.equations.pd_output` (argument order ``kp, kd, e, e_prev``),
not a second copy of it.

>>> float(pd_output(2.0, 4.0, 1.0, 0.5))    # kp, kd, e, e_prev: 2*1 + 4*(1 - 0.5)
4.0
>>> kd_discrete(0.2, dt=1 / 60)
12.0
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

from .equations.control import pd_output
from .errors import JumpLabError

__all__ = ["pd_output", "kd_discrete", "kd_continuous", "PDController", "StepResponse",
           "step_response"]


def _dt(dt: float) -> float:
    dt = float(dt)
    if not (np.isfinite(dt) and dt > 0):
        raise JumpLabError(f"dt must be a positive number of seconds, got {dt}")
    return dt


def kd_discrete(kd_continuous_gain: float, dt: float) -> float:
    """Per-step derivative gain equal to a continuous ``Kd`` at time step ``dt``: ``Kd / dt``."""
    return float(kd_continuous_gain) / _dt(dt)


def kd_continuous(kd_discrete_gain: float, dt: float) -> float:
    """Continuous ``Kd`` equal to a per-step gain at time step ``dt``: ``kd dt``.

    >>> kd_continuous(12.0, dt=1 / 60)
    0.2
    """
    return float(kd_discrete_gain) * _dt(dt)


class PDController:
    """A stateful, batched discrete PD controller.

    Parameters
    ----------
    kp, kd : float or array_like
        Gains (``kd`` per step, as in the seed); arrays broadcast against the error.
    initial_error : array_like, optional
        ``e(-1)``. Default: the first error seen, so the first output has no derivative
        kick.

    >>> pd = PDController(kp=1.0, kd=2.0)
    >>> pd(1.0), pd(0.5)        # 1*1 + 2*0, then 0.5 + 2*(0.5 - 1)
    (1.0, -0.5)
    """

    def __init__(self, kp, kd, initial_error=None):
        self.kp = np.asarray(kp, dtype=float)
        self.kd = np.asarray(kd, dtype=float)
        if not (np.all(np.isfinite(self.kp)) and np.all(np.isfinite(self.kd))):
            raise JumpLabError(f"PD gains must be finite, got kp={kp}, kd={kd}")
        self.previous = None if initial_error is None else np.asarray(initial_error, float)

    def reset(self, initial_error=None) -> None:
        """Forget the previous error."""
        self.previous = None if initial_error is None else np.asarray(initial_error, float)

    def __call__(self, error):
        """Output for the error ``e(t)``; remembers it as the next ``e(t-1)``."""
        e = np.asarray(error, dtype=float)
        prev = e if self.previous is None else self.previous
        u = pd_output(self.kp, self.kd, e, prev)
        self.previous = e
        return float(u) if np.ndim(u) == 0 else u


class StepResponse(NamedTuple):
    """A PD-driven unit mass following a step: ``times (n,)``, ``position (n,)``,
    ``velocity (n,)``, ``control (n,)``."""

    times: np.ndarray
    position: np.ndarray
    velocity: np.ndarray
    control: np.ndarray


def step_response(kp: float, kd: float, dt: float = 1 / 60, duration: float = 3.0,
                  setpoint: float = 1.0, mass: float = 1.0) -> StepResponse:
    """Step response of a point mass driven by the discrete PD law.

    The mass starts at rest at 0; every step ``u = pd(setpoint - x)`` is applied as a force
    for ``dt`` (semi-implicit Euler: ``v += u/m dt``, ``x += v dt``).

    Parameters
    ----------
    kp, kd : float
        Gains; ``kd`` per step (see :func:`kd_discrete`).
    dt, duration : float
        Time step and length, s.
    setpoint, mass : float

    Returns
    -------
    StepResponse

    >>> r = step_response(kp=40.0, kd=kd_discrete(10.0, 1 / 60), duration=4.0)
    >>> bool(abs(r.position[-1] - 1.0) < 1e-2)
    True
    """
    dt = _dt(dt)
    if not (np.isfinite(duration) and duration > 0):
        raise JumpLabError(f"duration must be positive, got {duration}")
    if not (np.isfinite(mass) and mass > 0):
        raise JumpLabError(f"mass must be positive, got {mass}")
    n = int(round(duration / dt)) + 1
    if n > 10_000_000:
        raise JumpLabError(f"duration / dt = {n} steps is too many (limit 1e7)")
    t = np.arange(n) * dt
    x = np.zeros(n)
    v = np.zeros(n)
    u = np.zeros(n)
    pd = PDController(kp, kd)
    for i in range(n):
        u[i] = pd(setpoint - x[i])
        if i + 1 < n:
            v[i + 1] = v[i] + u[i] / mass * dt
            x[i + 1] = x[i] + v[i + 1] * dt
            if not np.isfinite(x[i + 1]) or abs(x[i + 1]) > 1e12:
                raise JumpLabError(
                    f"the PD loop diverged (kp={kp}, kd={kd}, dt={dt}): the gains are too "
                    "high for this time step"
                )
    return StepResponse(t, x, v, u)
