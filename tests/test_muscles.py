"""Muscles: spring length, compression, forces, torques and energy, batched."""

from __future__ import annotations

import importlib.util

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import jumplab as jl
from jumplab import muscles as mu

RIG = jl.humanoid_2d()
RIG3 = jl.humanoid_3d()


def test_equal_anchor_length_matches_closed_form():
    theta = np.linspace(0, np.pi, 101)
    np.testing.assert_allclose(mu.spring_length(0.1, 0.1, theta), 0.2 * np.cos(theta / 2),
                               atol=1e-15)
    assert mu.spring_length(0.1, 0.1, 0.0) == pytest.approx(0.2)


@settings(max_examples=100, deadline=None)
@given(r1=st.floats(0.01, 1), r2=st.floats(0.01, 1), theta=st.floats(0, np.pi))
def test_law_of_cosines_and_seed_form(r1, r2, theta):
    s = mu.spring_length(r1, r2, theta)
    np.testing.assert_allclose(s**2, r1**2 + r2**2 + 2 * r1 * r2 * np.cos(theta), atol=1e-12)
    if 1e-3 < theta < np.pi - 1e-3:
        # the seed's form r sin(π-θ)/sin(θ/2) equals 2 r cos(θ/2) away from its 0/0 at θ = 0
        seed = r1 * np.sin(np.pi - theta) / np.sin(theta / 2)
        np.testing.assert_allclose(mu.spring_length(r1, r1, theta), seed, rtol=1e-9)


@settings(max_examples=100, deadline=None)
@given(r1=st.floats(0.02, 1), r2=st.floats(0.02, 1), theta=st.floats(0.01, 3.0),
       k=st.floats(10, 1e5))
def test_true_torque_is_minus_energy_gradient(r1, r2, theta, k):
    # τ = -dE/dθ, E = ½ k (s_rest - s)², checked by central differences
    rest = 2.0 * min(r1, r2)
    h = 1e-6

    def energy(t):
        d = rest - mu.spring_length(r1, r2, t)
        return 0.5 * k * d * d

    num = -(energy(theta + h) - energy(theta - h)) / (2 * h)
    tau = -k * (rest - mu.spring_length(r1, r2, theta)) * mu.moment_arm(r1, r2, theta)
    np.testing.assert_allclose(tau, num, rtol=1e-5, atol=1e-7 * k)


def test_moment_arm_equal_anchors_and_limits():
    theta = np.linspace(0, np.pi, 50)
    np.testing.assert_allclose(mu.moment_arm(0.1, 0.1, theta), 0.1 * np.sin(theta / 2),
                               atol=1e-15)
    assert mu.moment_arm(0.1, 0.1, 0.0) == 0.0
    assert np.isfinite(mu.moment_arm(0.1, 0.1, np.pi))


@pytest.mark.parametrize("rig", [RIG, RIG3], ids=["2d", "3d"])
def test_batched_shapes_and_rest(rig):
    q = np.random.default_rng(0).uniform(rig.limits[:, 0], rig.limits[:, 1], (4, 5, rig.n_dof))
    n = len(rig.muscles)
    for f in (mu.lengths, mu.compressions, mu.forces, mu.energies):
        assert f(rig, q).shape == (4, 5, n)
    assert mu.torques(rig, q, form="seed").shape == (4, 5, n)
    assert mu.total_energy(rig, q).shape == (4, 5)
    assert mu.joint_torques(rig, q).shape == (4, 5, rig.n_dof)
    z = np.zeros(rig.n_dof)
    np.testing.assert_allclose(mu.compressions(rig, z), 0.0, atol=1e-15)
    assert mu.total_energy(rig, z) == 0.0


def test_bending_compresses_and_stores_energy():
    q = np.zeros((20, RIG.n_dof))
    bend = np.linspace(0, 2.0, 20)
    for name in ("hip_l", "knee_l", "ankle_l"):
        q[:, RIG.dof_index(name)] = bend * (0.35 if name == "ankle_l" else 1.0)
    comp = mu.compressions(RIG, q)
    names = [m.name for m in RIG.muscles]
    for name in ("hip_l", "knee_l", "ankle_l"):
        c = comp[:, names.index(name)]
        assert np.all(np.diff(c) > 0)  # compression grows as the joint bends
    e = mu.total_energy(RIG, q)
    assert np.all(np.diff(e) > 0)
    tau = mu.torques(RIG, q)
    assert np.all(tau[1:, names.index("knee_l")] < 0)  # pushes toward straight
    seed = mu.torques(RIG, q, form="seed")
    # the seed's constant lever exceeds the true moment arm, which vanishes when straight
    assert np.all(np.abs(seed[1:]) >= np.abs(tau[1:]) - 1e-12)


def test_joint_torques_sum_onto_dofs():
    q = np.zeros(RIG.n_dof)
    q[RIG.dof_index("knee_r")] = 1.2
    jt = mu.joint_torques(RIG, q)
    tau = mu.torques(RIG, q)
    names = [m.name for m in RIG.muscles]
    assert jt[RIG.dof_index("knee_r")] == pytest.approx(tau[names.index("knee_r")])
    assert jt[RIG.dof_index("elbow_l")] == 0.0


def test_energy_matches_generalised_torque():
    q = np.zeros(RIG.n_dof)
    q[RIG.dof_index("knee_l")] = 1.0
    d = RIG.dof_index("knee_l")
    h = 1e-6
    qp, qm = q.copy(), q.copy()
    qp[d] += h
    qm[d] -= h
    num = -(mu.total_energy(RIG, qp) - mu.total_energy(RIG, qm)) / (2 * h)
    assert mu.joint_torques(RIG, q)[d] == pytest.approx(num, rel=1e-6)


def test_bad_form():
    with pytest.raises(jl.JumpLabError, match="form"):
        mu.torques(RIG, np.zeros(RIG.n_dof), form="magic")


@pytest.mark.skipif(importlib.util.find_spec("jumplab.equations") is None,
                    reason="jumplab.equations not present")
def test_agrees_with_equations_module():
    eq = pytest.importorskip("jumplab.equations")
    rng = np.random.default_rng(7)
    r = rng.uniform(0.01, 0.5, 200)
    theta = rng.uniform(0, np.pi, 200)
    np.testing.assert_allclose(mu.spring_length(r, r, theta), eq.spring_length(r, theta),
                               rtol=1e-12, atol=1e-15)
    np.testing.assert_allclose(mu.moment_arm(r, r, theta), eq.moment_arm(r, theta),
                               rtol=1e-12, atol=1e-15)
    k = rng.uniform(1, 1e5, 200)
    d = rng.uniform(0, 0.1, 200)
    np.testing.assert_allclose(0.5 * k * d * d, eq.elastic_energy(k, d), rtol=1e-12)
    r2 = rng.uniform(0.01, 0.5, 200)
    np.testing.assert_allclose(mu.spring_length(r, r2, theta),
                               eq.spring_length_general(r, r2, theta), rtol=1e-12, atol=1e-15)
    # the muscle torque (τ = -∂E/∂θ) and energy of a rig muscle against the equations
    rest = 2 * r
    delta = rest - mu.spring_length(r, r, theta)
    np.testing.assert_allclose(-k * delta * mu.moment_arm(r, r, theta),
                               eq.muscle_torque(k, r, theta, rest), rtol=1e-9, atol=1e-9)
    np.testing.assert_allclose(0.5 * k * delta**2, eq.muscle_energy(k, r, theta, rest),
                               rtol=1e-9, atol=1e-12)


@pytest.mark.skipif(importlib.util.find_spec("jumplab.equations") is None,
                    reason="jumplab.equations not present")
def test_rig_muscles_agree_with_equations():
    eq = pytest.importorskip("jumplab.equations")
    rig = RIG3
    rng = np.random.default_rng(8)
    q = rng.uniform(rig.limits[:, 0], rig.limits[:, 1], (150, rig.n_dof))
    t = rig.muscle_table
    theta = mu.muscle_angles(rig, q)
    np.testing.assert_allclose(mu.lengths(rig, q), eq.spring_length_general(t.r1, t.r2, theta),
                               rtol=1e-12, atol=1e-15)
    np.testing.assert_allclose(mu.energies(rig, q),
                               eq.elastic_energy(t.k, mu.compressions(rig, q)), rtol=1e-12)
    np.testing.assert_allclose(mu.torques(rig, q, form="seed"),
                               -eq.seed_torque(0.5 * (t.r1 + t.r2), mu.forces(rig, q)),
                               rtol=1e-12, atol=1e-12)


@pytest.mark.parametrize("rig", [RIG, RIG3], ids=["2d", "3d"])
def test_default_extensors_at_hip_knee_ankle_of_each_leg(rig):
    names = [m.name for m in rig.muscles]
    for side in "lr":
        for joint in ("hip", "knee", "ankle"):
            name = f"{joint}_{side}"
            m = rig.muscles[names.index(name)]
            assert m.joints[1] == name and m.dof == 0
            q = np.zeros((2, rig.n_dof))
            q[1, rig.dof_index(name)] = 0.4  # bend that joint only
            i = names.index(name)
            # bending compresses it, stores energy and it pushes back toward straight
            assert mu.compressions(rig, q)[1, i] > 0 and mu.energies(rig, q)[1, i] > 0
            assert mu.forces(rig, q)[1, i] > 0
            assert mu.torques(rig, q)[1, i] < 0 and mu.torques(rig, q, form="seed")[1, i] < 0
            others = [j for j in range(len(names)) if j != i]
            np.testing.assert_allclose(mu.compressions(rig, q)[1, others], 0.0, atol=1e-15)


@pytest.mark.parametrize("f", [mu.lengths, mu.compressions, mu.forces, mu.energies,
                               mu.torques, mu.joint_torques, mu.total_energy])
def test_bad_angles_refused(f):
    with pytest.raises(jl.JumpLabError, match="shape"):
        f(RIG, np.zeros(RIG3.n_dof))  # a 3D pose for the 2D rig
    with pytest.raises(jl.JumpLabError, match="finite"):
        f(RIG, np.full(RIG.n_dof, np.nan))
