"""Balance: the support polygon, the CoM's ground projection and the balance error, batched.

The support polygon is the convex hull of the feet's ground contacts (the seed uses the
rectangle around them; ``method="rectangle"``). The CoM is projected on the ground plane and
the **balance error** is the 2D distance of that projection from the polygon's centroid; the
character is balanced when the projection lies inside the polygon (design notes, item 9).

Ground coordinates: 2D rigs have one, ``x`` (the polygon is an interval, vertices shape
``(2, 1)``: low, high); 3D rigs have two, ``(x, z)`` (a polygon, vertices counter-clockwise in
the (x, z) coordinates). Batched polygons have a fixed vertex count: a hull with fewer
vertices than contacts repeats its last vertex, which changes neither its area, centroid nor
inside test.

>>> import numpy as np, jumplab as jl
>>> rig = jl.humanoid_3d()
>>> cp = rig.contact_points()
>>> poly = support_polygon(cp)
>>> poly.shape, np.round(polygon_centroid(poly), 12).tolist()
((8, 2), [0.0, 0.0])
>>> bool(is_balanced(rig.com(), cp))
True
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

import numpy as np

from .errors import JumpLabError

__all__ = [
    "ground_projection",
    "ground_contacts",
    "support_polygon",
    "polygon_centroid",
    "polygon_area",
    "inside_polygon",
    "balance_error",
    "balance_margin",
    "capture_point",
    "is_balanced",
    "BalancePrism",
    "balance_prism",
]

Method = Literal["hull", "rectangle"]


def _ground(points: np.ndarray) -> np.ndarray:
    dim = points.shape[-1]
    if dim == 2:
        return points[..., :1]
    if dim == 3:
        return points[..., [0, 2]]
    raise JumpLabError(f"points must have 2 or 3 coordinates, got {dim}")


def ground_projection(com) -> np.ndarray:
    """Projection of points on the ground plane, ``(..., dim)`` → ``(..., dim - 1)``.

    2D keeps ``x``; 3D keeps ``(x, z)``.

    >>> ground_projection([0.1, 0.9, -0.2]).tolist()
    [0.1, -0.2]
    """
    c = np.asarray(com, dtype=float)
    if c.ndim == 0:
        raise JumpLabError(f"points must have shape (..., 2|3), got {c.shape}")
    if not np.all(np.isfinite(c)):
        raise JumpLabError("points to project must be finite, got NaN or inf")
    return _ground(c)


def _com_for(com, contact_points) -> np.ndarray:
    """The CoM's ground projection, checked against the contacts' dimension."""
    c = np.asarray(com, dtype=float)
    dim = np.shape(contact_points)[-1]
    if c.ndim == 0 or c.shape[-1] != dim:
        raise JumpLabError(f"com must have shape (..., {dim}) like the contact points, got "
                           f"{c.shape}")
    return ground_projection(c)


def ground_contacts(points, ground: float = 0.0, tol: float = 1e-3) -> np.ndarray:
    """Which contact points touch the ground: ``y <= ground + tol``, shape ``(..., k)`` bool."""
    p = np.asarray(points, dtype=float)
    return p[..., 1] <= ground + tol


def _apply_mask(g: np.ndarray, mask) -> np.ndarray:
    if mask is None:
        return g
    m = np.broadcast_to(np.asarray(mask, dtype=bool), g.shape[:-1])
    if not np.all(m.any(axis=-1)):
        raise JumpLabError("a pose has no contact on the ground: no support polygon")
    first = np.argmax(m, axis=-1)
    fill = np.take_along_axis(g, first[..., None, None], axis=-2)
    return np.where(m[..., None], g, fill)


def _hull_2d(pts: np.ndarray) -> np.ndarray:
    """Counter-clockwise hull vertices of ``pts (k, 2)``, padded to ``k`` rows."""
    k = pts.shape[0]
    from scipy.spatial import ConvexHull, QhullError

    try:
        verts = pts[ConvexHull(pts).vertices]
    except (QhullError, ValueError):
        # collinear or coincident contacts: the hull is a segment (or a point)
        c = pts.mean(axis=0)
        u, s, vt = np.linalg.svd(pts - c)
        axis = vt[0]
        t = (pts - c) @ axis
        verts = np.stack([pts[np.argmin(t)], pts[np.argmax(t)]])
    if len(verts) < k:
        verts = np.concatenate([verts, np.repeat(verts[-1:], k - len(verts), axis=0)])
    return verts


def support_polygon(contact_points, method: Method = "hull", mask=None) -> np.ndarray:
    """Support polygon of ground contacts, in ground coordinates.

    Parameters
    ----------
    contact_points : array_like, shape (..., k, dim)
        World positions of the contacts touching the ground (e.g.
        :meth:`jumplab.skeleton.Rig.contact_points`).
    method : {"hull", "rectangle"}
        Convex hull (default), or the seed's axis-aligned rectangle around the contacts.
    mask : array_like of bool, shape (..., k), optional
        Which contacts count (e.g. :func:`ground_contacts`); others are ignored.

    Returns
    -------
    ndarray
        2D rigs: ``(..., 2, 1)``, the interval ``[x_min, x_max]``. 3D rigs: ``(..., k, 2)``
        for the hull (counter-clockwise (x, z) vertices, the last repeated to pad) or
        ``(..., 4, 2)`` for the rectangle.

    >>> cp = np.array([[-0.1, 0.0], [0.2, 0.0], [0.15, 0.0]])
    >>> support_polygon(cp)[:, 0].tolist()
    [-0.1, 0.2]
    """
    p = np.asarray(contact_points, dtype=float)
    if p.ndim < 2 or p.shape[-1] not in (2, 3) or p.shape[-2] < 1:
        raise JumpLabError(f"contact_points must have shape (..., k, 2|3), got {p.shape}")
    if not np.all(np.isfinite(p)):
        raise JumpLabError("contact_points must be finite")
    g = _apply_mask(_ground(p), mask)
    if method not in ("hull", "rectangle"):
        raise JumpLabError(f"method must be 'hull' or 'rectangle', got {method!r}")
    lo, hi = g.min(axis=-2), g.max(axis=-2)
    if g.shape[-1] == 1:
        return np.stack([lo, hi], axis=-2)
    if method == "rectangle":
        return np.stack([lo, np.stack([hi[..., 0], lo[..., 1]], -1), hi,
                         np.stack([lo[..., 0], hi[..., 1]], -1)], axis=-2)
    batch = g.shape[:-2]
    flat = g.reshape((-1,) + g.shape[-2:])
    out = np.empty_like(flat)
    if flat.shape[0] and np.all(flat == flat[0]):
        out[:] = _hull_2d(flat[0])
    else:
        for i in range(flat.shape[0]):
            out[i] = _hull_2d(flat[i])
    return out.reshape(batch + g.shape[-2:])


def polygon_area(polygon) -> np.ndarray:
    """Area of polygons ``(..., m, 2)`` (shoelace; length for 2D intervals ``(..., 2, 1)``)."""
    v = np.asarray(polygon, dtype=float)
    if v.shape[-1] == 1:
        return v[..., 1, 0] - v[..., 0, 0]
    x, z = v[..., 0], v[..., 1]
    return 0.5 * np.sum(x * np.roll(z, -1, axis=-1) - np.roll(x, -1, axis=-1) * z, axis=-1)


def polygon_centroid(polygon) -> np.ndarray:
    """Area centroid of polygons ``(..., m, 2)`` → ``(..., 2)``; interval midpoint in 2D.

    Degenerate (zero-area) polygons give the centre of their bounding box.

    >>> polygon_centroid([[0, 0], [2, 0], [2, 1], [0, 1]]).tolist()
    [1.0, 0.5]
    """
    v = np.asarray(polygon, dtype=float)
    if v.shape[-1] == 1:
        return 0.5 * (v[..., 0, :] + v[..., 1, :])
    x, z = v[..., 0], v[..., 1]
    xn, zn = np.roll(x, -1, axis=-1), np.roll(z, -1, axis=-1)
    cross = x * zn - xn * z
    a = 0.5 * cross.sum(-1)
    span = np.ptp(v, axis=-2).max(-1)
    ok = np.abs(a) > 1e-12 * np.maximum(span, 1e-300) ** 2
    safe = np.where(ok, a, 1.0)
    cx = np.sum((x + xn) * cross, -1) / (6 * safe)
    cz = np.sum((z + zn) * cross, -1) / (6 * safe)
    box = 0.5 * (v.min(-2) + v.max(-2))
    return np.where(ok[..., None], np.stack([cx, cz], -1), box)


def _edge_distances(polygon: np.ndarray, q: np.ndarray) -> np.ndarray:
    """Signed distance of ground points ``q (..., 2)`` to each edge line (> 0 inside)."""
    v = polygon
    e = np.roll(v, -1, axis=-2) - v
    length = np.linalg.norm(e, axis=-1)
    rel = q[..., None, :] - v
    cross = e[..., 0] * rel[..., 1] - e[..., 1] * rel[..., 0]
    sign = np.where(polygon_area(v) < 0, -1.0, 1.0)[..., None]
    return np.where(length > 0, sign * cross / np.where(length > 0, length, 1.0), np.inf)


def balance_margin(com, contact_points, method: Method = "hull", mask=None) -> np.ndarray:
    """Signed distance of the CoM's ground projection inside the support polygon, m.

    Positive inside (the distance to the nearest edge), negative outside (for 3D, the most
    violated edge's distance; a lower bound on the true outside distance). Shape ``(...,)``.
    """
    poly = support_polygon(contact_points, method, mask)
    q = _com_for(com, contact_points)
    if poly.shape[-1] == 1:
        return np.minimum(q[..., 0] - poly[..., 0, 0], poly[..., 1, 0] - q[..., 0])
    d = _edge_distances(poly, np.broadcast_to(q, poly.shape[:-2] + (2,)))
    if np.any(np.abs(polygon_area(poly)) <= 1e-12):
        lo, hi = poly.min(-2), poly.max(-2)
        box = np.minimum(q - lo, hi - q).min(-1)
        d = np.minimum(d.min(-1), box)
        return d
    return d.min(-1)


def capture_point(x, v, h, g: float = 9.81) -> np.ndarray:
    """The inverted pendulum's capture point ξ = x + v √(h / g), m: where a CoM at height ``h``
    (m) moving at ``v`` (m/s) along the ground from ``x`` (m) comes to rest when the ground
    force passes through ξ. Any matching shapes ``(...)``.

    >>> round(float(capture_point(0.5, 1.0, 0.981)), 6)
    0.816228
    """
    h = np.asarray(h, dtype=float)
    if np.any(h <= 0) or not g > 0:
        raise JumpLabError(f"the capture point needs a CoM height above the ground and g > 0, "
                           f"got h = {np.min(h)!r} m, g = {g!r} m/s^2")
    return np.asarray(x, dtype=float) + np.asarray(v, dtype=float) * np.sqrt(h / g)


def inside_polygon(polygon, points, tol: float = 1e-9) -> np.ndarray:
    """Whether ground points ``(..., g)`` lie inside polygons ``(..., m, g)`` (within tol)."""
    poly = np.asarray(polygon, dtype=float)
    q = np.asarray(points, dtype=float)
    if poly.ndim < 2 or poly.shape[-1] not in (1, 2) or q.ndim == 0 or q.shape[-1] != \
            poly.shape[-1]:
        raise JumpLabError(f"polygon (..., m, g) and points (..., g) need the same ground "
                           f"dimension g (1 or 2), got {poly.shape} and {q.shape}")
    if not (np.all(np.isfinite(poly)) and np.all(np.isfinite(q))):
        raise JumpLabError("polygon and points must be finite, got NaN or inf")
    lo, hi = poly.min(-2), poly.max(-2)
    in_box = np.all((q >= lo - tol) & (q <= hi + tol), axis=-1)
    if poly.shape[-1] == 1:
        return in_box
    d = _edge_distances(poly, np.broadcast_to(q, np.broadcast_shapes(poly.shape[:-2],
                                                                    q.shape[:-1]) + (2,)))
    return in_box & np.all(d >= -tol, axis=-1)


def balance_error(com, contact_points, method: Method = "hull", mask=None) -> np.ndarray:
    """Balance error: distance of the CoM's ground projection from the polygon's centroid.

    Parameters
    ----------
    com : array_like, shape (..., dim)
        Centre of mass, m.
    contact_points : array_like, shape (..., k, dim)
        Ground contacts, m.
    method, mask
        As in :func:`support_polygon`.

    Returns
    -------
    ndarray, shape (...,)
        Metres.

    >>> cp = np.array([[-0.1, 0.0], [0.2, 0.0]])
    >>> round(float(balance_error([0.0, 1.0], cp)), 12)
    0.05
    """
    poly = support_polygon(contact_points, method, mask)
    d = _com_for(com, contact_points) - polygon_centroid(poly)
    return np.linalg.norm(d, axis=-1)


def is_balanced(com, contact_points, method: Method = "hull", mask=None,
                tol: float = 1e-9) -> np.ndarray:
    """True where the CoM's ground projection lies inside the support polygon, ``(...,)``."""
    poly = support_polygon(contact_points, method, mask)
    return inside_polygon(poly, _com_for(com, contact_points), tol)


@dataclass(frozen=True)
class BalancePrism:
    """The region where the windup samples pelvis positions: the support polygon extruded
    from the deepest crouch pelvis height ``y_low`` up to the standing height ``y_high``.

    Attributes
    ----------
    polygon : ndarray, shape (m, dim - 1)
        Support polygon in ground coordinates (see :func:`support_polygon`).
    y_low, y_high : float
        Pelvis heights, m.
    dim : int
    """

    polygon: np.ndarray
    y_low: float
    y_high: float
    dim: int

    def contains(self, points) -> np.ndarray:
        """Whether pelvis positions ``(..., dim)`` lie in the prism, ``(...,)`` bool."""
        p = np.asarray(points, dtype=float)
        y = p[..., 1]
        return inside_polygon(self.polygon, ground_projection(p)) & (y >= self.y_low) & (
            y <= self.y_high)

    def sample(self, n: int, seed: int | np.random.Generator = 0) -> np.ndarray:
        """``n`` pelvis positions uniform in the prism, shape (n, dim) (rejection sampling)."""
        rng = np.random.default_rng(seed)
        n = int(n)
        if n < 0:
            raise JumpLabError(f"n must be >= 0, got {n}")
        lo, hi = self.polygon.min(0), self.polygon.max(0)
        out = np.empty((0, self.polygon.shape[1]))
        while len(out) < n:
            g = rng.uniform(lo, hi, (max(2 * (n - len(out)), 16), len(lo)))
            out = np.concatenate([out, g[inside_polygon(self.polygon, g)]])
        g = out[:n]
        y = rng.uniform(self.y_low, self.y_high, n)
        if self.dim == 2:
            return np.stack([g[:, 0], y], -1)
        return np.stack([g[:, 0], y, g[:, 1]], -1)


def balance_prism(rig, method: Method = "hull", trunk_lean: float = 0.0,
                  n_heights: int = 400) -> BalancePrism:
    """The balance prism of a rig standing in its rest pose.

    ``y_high`` is the standing pelvis height; ``y_low`` the lowest pelvis height, straight
    above the rest pelvis, at which :func:`jumplab.ik.plant_feet` still plants both feet
    within the joint limits (searched over ``n_heights`` heights).

    >>> import jumplab as jl
    >>> prism = balance_prism(jl.humanoid_2d())
    >>> bool(0.3 < prism.y_low < prism.y_high), prism.polygon.shape
    (True, (2, 1))
    """
    from .ik import plant_feet

    poly = support_polygon(rig.contact_points(), method)
    rest = np.array(rig.root.offset)
    y_high = float(rest[1])
    heights = np.linspace(0.1 * y_high, y_high, int(n_heights))
    p = np.repeat(rest[None], len(heights), axis=0)
    p[:, 1] = heights
    res = plant_feet(rig, p, trunk_lean=trunk_lean)
    if not res.reached.any():
        raise JumpLabError("the rig cannot stand with its feet planted (plant_feet failed)")
    y_low = float(heights[np.argmax(res.reached)])
    return BalancePrism(poly, y_low, y_high, rig.dim)
