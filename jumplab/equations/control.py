"""The seed's discrete PD law and how its derivative gain relates to a continuous one."""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike

from . import _checks as ck
from ._core import Derived, equation

__all__ = ["pd_output", "discrete_derivative_gain"]


def _pd():
    import sympy as sp

    t = sp.Symbol("t")
    e_fn = sp.Function("e")(t)
    Kp, Kd = sp.symbols("K_p K_d", nonnegative=True)
    kp, kd = sp.symbols("k_p k_d", nonnegative=True)
    dt = sp.Symbol("Delta_t", positive=True)
    e, e_prev = sp.symbols("e_t e_{t-1}", real=True)
    u = sp.Symbol("u")
    discrete = Kp * e + Kd * (e - e_prev) / dt
    matched = sp.solve(sp.Eq(Kd * (e - e_prev) / dt, kd * (e - e_prev)), kd)[0]
    seed = discrete.subs(Kd, kd * dt).subs(Kp, kp)
    seed = sp.collect(sp.expand(seed), kd)
    steps = [
        ("Continuous PD control", sp.Eq(u, Kp * e_fn + Kd * sp.Derivative(e_fn, t))),
        ("Sampled every Δt, with the backward difference for the derivative",
         sp.Eq(sp.Derivative(e_fn, t), (e - e_prev) / dt, evaluate=False)),
        ("gives", sp.Eq(u, discrete)),
        ("The seed's law u = kp e(t) + kd (e(t) - e(t-1)) is this with",
         sp.Eq(kd, matched)),
        ("so, with kp = Kp", sp.Eq(u, seed)),
    ]
    return {"kp": kp, "kd": kd, "Kd": Kd, "dt": dt, "e": e, "e_prev": e_prev, "u": u,
            "seed": kp * e + kd * (e - e_prev), "matched": matched, "steps": steps}


def _derive_pd() -> Derived:
    p = _pd()
    return Derived(lhs=p["u"], expr=p["seed"],
                   symbols={"kp": p["kp"], "kd": p["kd"], "e": p["e"], "e_prev": p["e_prev"]},
                   steps=p["steps"])


def _derive_gain() -> Derived:
    p = _pd()
    return Derived(lhs=p["kd"], expr=p["matched"], symbols={"Kd": p["Kd"], "dt": p["dt"]},
                   steps=p["steps"][:4])


@equation(description="discrete PD output u = kp e + kd (e - e_prev)", derive=_derive_pd)
def pd_output(kp: ArrayLike, kd: ArrayLike, e: ArrayLike, e_prev: ArrayLike) -> np.ndarray:
    r"""The seed's discrete PD law :math:`u(t) = k_p e(t) + k_d (e(t) - e(t-1))`.

    The discrete kd is the continuous derivative gain divided by the step,
    kd = Kd / Δt (:func:`discrete_derivative_gain`).

    Parameters
    ----------
    kp, kd : array_like, shape (...)
        Proportional and (discrete) derivative gains, >= 0.
    e, e_prev : array_like, shape (...)
        Error now and one step before (any shape that broadcasts, e.g. (..., dim)).

    Returns
    -------
    ndarray, shape (...)
        Control output.

    Examples
    --------
    >>> float(pd_output(2.0, 10.0, 0.5, 0.6))
    0.0
    """
    kp = ck.nonnegative("kp", kp)
    kd = ck.nonnegative("kd", kd)
    e = ck.finite("e", e)
    e_prev = ck.finite("e_prev", e_prev)
    return kp * e + kd * (e - e_prev)


@equation(description="discrete derivative gain kd = Kd / Δt of a continuous gain Kd",
          derive=_derive_gain)
def discrete_derivative_gain(Kd: ArrayLike, dt: ArrayLike) -> np.ndarray:
    r"""The seed's discrete derivative gain for a continuous gain, :math:`k_d = K_d / \Delta t`.

    Parameters
    ----------
    Kd : array_like, shape (...)
        Continuous derivative gain (output per unit error rate), >= 0.
    dt : array_like, shape (...)
        Control step, s, > 0.

    Returns
    -------
    ndarray, shape (...)
        Discrete gain kd.

    Examples
    --------
    >>> float(discrete_derivative_gain(0.5, 1 / 60))
    30.0
    """
    Kd = ck.nonnegative("Kd", Kd)
    dt = ck.positive("dt", dt, "s")
    return Kd / dt
