"""Balance: the distance of the centre of mass's ground projection from the support polygon's
centroid (the seed's balance error). The polygon itself is built by :mod:`jumplab.balance`.

Ground coordinates drop the vertical axis y: (x,) in 2D, (x, z) in 3D.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike

from . import _checks as ck
from ._core import Derived, equation

__all__ = ["balance_error"]


def _derive_balance_error(dim: int) -> Derived:
    import sympy as sp

    from ._symbols import col, vec

    com, c = vec("c", dim), vec("p", dim)
    ground = [i for i in range(dim) if i != 1]
    proj = col(com[i] for i in ground)
    cen = col(c[i] for i in ground)
    err = sp.sqrt(sum((com[i] - c[i]) ** 2 for i in ground))
    e, P, C = sp.symbols("e P C")
    return Derived(
        lhs=e,
        expr=err,
        symbols={"com": com, "centroid": c},
        steps=[
            ("Project the CoM onto the ground along the vertical (drop y)",
             sp.Eq(P, proj, evaluate=False)),
            ("and the support polygon's centroid likewise", sp.Eq(C, cen, evaluate=False)),
            ("The balance error is their distance in the ground plane",
             sp.Eq(e, sp.Abs(P - C), evaluate=False)),
            ("so", sp.Eq(e, err)),
        ],
    )


@equation(description="balance error: ground distance of the CoM projection from the centroid",
          derive=_derive_balance_error, vectors=("com", "centroid"))
def balance_error(com: ArrayLike, centroid: ArrayLike) -> np.ndarray:
    r"""Balance error :math:`e = \lVert P(c) - P(p) \rVert`, P dropping the vertical axis.

    Parameters
    ----------
    com : array_like, shape (..., dim)
        Centre of mass, m; dim is 2 (x, y) or 3 (x, y, z), y up.
    centroid : array_like, shape (..., dim) or (..., dim - 1)
        Support polygon centroid, as a world point (its y is ignored) or already in ground
        coordinates ((x,) in 2D, (x, z) in 3D).

    Returns
    -------
    ndarray, shape (...)
        Distance in the ground plane, m.

    Examples
    --------
    >>> float(balance_error([0.03, 0.9, 0.04], [0.0, 0.0, 0.0]))
    0.05
    >>> float(balance_error([0.03, 0.9, 0.04], [0.0, 0.0]))     # centroid as ground (x, z)
    0.05
    """
    com = ck.vector("com", com, "m")
    dim = com.shape[-1]
    c = ck.vector("centroid", centroid, "m", dims=(dim - 1, dim))
    ground = [i for i in range(dim) if i != 1]
    p = com[..., ground]
    if c.shape[-1] == dim:
        c = c[..., ground]
    return np.sqrt(np.sum((p - c) ** 2, axis=-1))
