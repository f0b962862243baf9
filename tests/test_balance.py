"""Balance: support polygon, CoM projection, balance error, inside test."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays

import jumplab as jl
from jumplab import balance as bal
from jumplab import ik

RIG2 = jl.humanoid_2d()
RIG3 = jl.humanoid_3d()


def test_rest_polygons():
    p2 = bal.support_polygon(RIG2.contact_points())
    assert p2.shape == (2, 1)
    np.testing.assert_allclose(bal.polygon_centroid(p2), [0.0], atol=1e-12)
    cp3 = RIG3.contact_points()
    hull = bal.support_polygon(cp3)
    rect = bal.support_polygon(cp3, method="rectangle")
    assert rect.shape == (4, 2)
    # the two feet side by side: hull and rectangle coincide here
    np.testing.assert_allclose(bal.polygon_area(hull), bal.polygon_area(rect), rtol=1e-12)
    assert bal.polygon_area(hull) > 0.05
    assert bool(bal.is_balanced(RIG3.com(), cp3)) and bool(bal.is_balanced(RIG2.com(),
                                                                           RIG2.contact_points()))


@settings(max_examples=50, deadline=None)
@given(pts=arrays(np.float64, (7, 2), elements=st.floats(-1, 1)))
def test_hull_matches_scipy(pts):
    from scipy.spatial import ConvexHull, QhullError

    cp = np.stack([pts[:, 0], np.zeros(7), pts[:, 1]], -1)
    poly = bal.support_polygon(cp)
    try:
        hull = ConvexHull(pts)
    except QhullError:
        return
    np.testing.assert_allclose(bal.polygon_area(poly), hull.volume, rtol=1e-9, atol=1e-12)
    # every contact is inside its own hull; the centroid too
    assert np.all(bal.inside_polygon(poly, pts, tol=1e-9))
    assert bal.inside_polygon(poly, bal.polygon_centroid(poly), tol=1e-9)


def test_rectangle_contains_hull():
    rng = np.random.default_rng(0)
    cp = np.zeros((20, 6, 3))
    cp[..., [0, 2]] = rng.uniform(-0.3, 0.3, (20, 6, 2))
    hull = bal.support_polygon(cp)
    rect = bal.support_polygon(cp, method="rectangle")
    assert hull.shape == (20, 6, 2)
    assert np.all(bal.polygon_area(rect) >= bal.polygon_area(hull) - 1e-12)
    assert np.all(bal.inside_polygon(rect[:, None], hull, tol=1e-12))


def test_degenerate_and_masked():
    # one foot's heel and toe only: a segment
    seg = np.array([[-0.1, 0.0, 0.0], [0.2, 0.0, 0.0], [0.05, 0.0, 0.0]])
    poly = bal.support_polygon(seg)
    np.testing.assert_allclose(bal.polygon_centroid(poly), [0.05, 0.0], atol=1e-12)
    assert bal.is_balanced([0.0, 1.0, 0.0], seg)
    assert not bal.is_balanced([0.0, 1.0, 0.1], seg)
    cp = RIG3.contact_points()
    lifted = cp.copy()
    lifted[4:, 1] = 0.2  # right foot in the air
    m = bal.ground_contacts(lifted)
    poly = bal.support_polygon(lifted, mask=m)
    np.testing.assert_allclose(bal.polygon_centroid(poly)[1], cp[:4, 2].mean(), atol=1e-12)
    with pytest.raises(jl.JumpLabError, match="no contact"):
        bal.support_polygon(lifted, mask=np.zeros(8, bool))


def test_batched_balance_over_poses():
    rng = np.random.default_rng(1)
    n = 300
    p = np.array(RIG3.root.offset) + rng.uniform(-1, 1, (n, 3)) * [0.15, 0.1, 0.12]
    p[:, 1] -= 0.15
    res = ik.plant_feet(RIG3, p)
    q = res.angles
    com = RIG3.com(q, p)
    cp = RIG3.contact_points(q, p)
    err = bal.balance_error(com, cp)
    inside = bal.is_balanced(com, cp)
    margin = bal.balance_margin(com, cp)
    assert err.shape == inside.shape == margin.shape == (n,)
    np.testing.assert_array_equal(inside, margin >= -1e-9)
    # projection distance from the centroid matches a direct computation
    cen = bal.polygon_centroid(bal.support_polygon(cp))
    np.testing.assert_allclose(err, np.linalg.norm(com[:, [0, 2]] - cen, axis=-1))
    assert inside.any() and (~inside).any()


def _mirror(rig, q):
    """Mirror a 3D pose left-right: swap sides and negate the out-of-plane dofs."""
    out = np.zeros_like(q)
    for i, name in enumerate(rig.dof_names):
        joint, label = name.split(".")
        other = joint[:-1] + ("r" if joint.endswith("_l") else "l") if joint[-2:] in (
            "_l", "_r") else joint
        sign = -1.0 if label in ("bend", "twist") else 1.0
        out[..., rig.dof_index(f"{other}.{label}")] = sign * q[..., i]
    return out


@settings(max_examples=40, deadline=None)
@given(u=arrays(np.float64, (RIG3.n_dof,), elements=st.floats(0, 1)),
       shift=arrays(np.float64, (3,), elements=st.floats(-0.1, 0.1)))
def test_balance_symmetry(u, shift):
    rig = RIG3
    q = rig.limits[:, 0] + u * (rig.limits[:, 1] - rig.limits[:, 0])
    root = np.array(rig.root.offset) + shift
    qm = _mirror(rig, q)
    rootm = root * [1, 1, -1]
    com, comm = rig.com(q, root), rig.com(qm, rootm)
    np.testing.assert_allclose(comm, com * [1, 1, -1], atol=1e-12)
    cp, cpm = rig.contact_points(q, root), rig.contact_points(qm, rootm)
    proj, projm = bal.ground_projection(com), bal.ground_projection(comm)
    np.testing.assert_allclose(projm, proj * [1, -1], atol=1e-12)
    np.testing.assert_allclose(bal.balance_error(comm, cpm), bal.balance_error(com, cp),
                               atol=1e-9)
    assert bool(bal.is_balanced(comm, cpm, tol=1e-7)) == bool(bal.is_balanced(com, cp,
                                                                                tol=1e-7))


def test_2d_interval_error():
    cp = RIG2.contact_points()
    com = np.array([[0.0, 1.0], [0.05, 1.0], [0.5, 1.0]])
    np.testing.assert_allclose(bal.balance_error(com, cp), [0.0, 0.05, 0.5], atol=1e-12)
    np.testing.assert_array_equal(bal.is_balanced(com, cp), [True, True, False])


@pytest.mark.parametrize("rig", [RIG2, RIG3], ids=["2d", "3d"])
def test_balance_prism(rig):
    prism = bal.balance_prism(rig)
    assert prism.y_low < prism.y_high == pytest.approx(rig.root.offset[1])
    assert prism.y_high - prism.y_low > 0.25  # a real crouch is possible
    s = prism.sample(500, seed=3)
    assert s.shape == (500, rig.dim)
    assert np.all(prism.contains(s))
    assert np.all(s[:, 1] >= prism.y_low) and np.all(s[:, 1] <= prism.y_high)
    np.testing.assert_array_equal(prism.sample(10, seed=3), prism.sample(10, seed=3))


def test_bad_input():
    with pytest.raises(jl.JumpLabError):
        bal.support_polygon(np.zeros((3, 4)))
    with pytest.raises(jl.JumpLabError, match="finite"):
        bal.support_polygon(np.full((3, 2), np.nan))
    with pytest.raises(jl.JumpLabError, match="method"):
        bal.support_polygon(np.zeros((3, 2)), method="circle")


def test_com_must_match_the_contacts():
    cp3 = RIG3.contact_points()
    for f in (bal.balance_error, bal.is_balanced, bal.balance_margin):
        with pytest.raises(jl.JumpLabError, match="com must have shape"):
            f([0.0, 1.0], cp3)  # a 2D CoM against 3D contacts
        with pytest.raises(jl.JumpLabError, match="finite"):
            f([np.nan, 1.0, 0.0], cp3)
    poly = bal.support_polygon(cp3)
    with pytest.raises(jl.JumpLabError, match="ground dimension"):
        bal.inside_polygon(poly, [0.0, 1.0, 0.0])
    with pytest.raises(jl.JumpLabError, match="finite"):
        bal.inside_polygon(poly, [np.nan, 0.0])
    with pytest.raises(jl.JumpLabError, match="finite"):
        bal.ground_projection([0.0, np.inf])


def test_capture_point_stops_the_linear_inverted_pendulum():
    # x'' = (g / h) (x - p) with the ground force through p = xi: x - xi decays, so the CoM
    # comes to rest over xi; any other p sends it away
    g, h, x0, v0 = 9.81, 0.9, 0.1, 0.8
    xi = float(bal.capture_point(x0, v0, h, g))
    w = np.sqrt(g / h)
    t = np.linspace(0.0, 3.0, 7)
    x = xi + (x0 - xi) * np.exp(-w * t)            # the solution with p = xi
    v = -w * (x0 - xi) * np.exp(-w * t)
    assert v[0] == pytest.approx(v0) and x[-1] == pytest.approx(xi, abs=1e-3)
    np.testing.assert_allclose(bal.capture_point(x, v, h, g), xi)


def test_capture_point_refuses_a_com_on_the_floor():
    with pytest.raises(jl.JumpLabError, match="height above the ground"):
        bal.capture_point(0.0, 1.0, 0.0)
