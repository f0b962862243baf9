"""Tests of jumplab.motion on a small synthetic chain rig (independent of the real rigs)."""

from __future__ import annotations

from types import SimpleNamespace

import numpy as np
import pytest
from numpy.testing import assert_allclose
from scipy.spatial.transform import Rotation

from jumplab.errors import JumpLabError
from jumplab.motion import Motion
from jumplab.stages import Stage


def _rz(a: np.ndarray, dim: int) -> np.ndarray:
    c, s = np.cos(a), np.sin(a)
    out = np.zeros(a.shape + (dim, dim))
    out[..., 0, 0], out[..., 0, 1], out[..., 1, 0], out[..., 1, 1] = c, -s, s, c
    if dim == 3:
        out[..., 2, 2] = 1.0
    return out


class ChainRig:
    """pelvis -> hip -> knee -> ankle, one hinge about z per non-root joint."""

    def __init__(self, dim: int = 2):
        self.dim = dim
        self.names = ("pelvis", "hip", "knee", "ankle")
        self.joints = tuple(SimpleNamespace(name=n) for n in self.names)
        self.parent_index = np.array([-1, 0, 1, 2])
        self.offsets = np.zeros((4, dim))
        self.offsets[1:, 1] = [-0.1, -0.45, -0.45]
        self.n_dof = 3
        self.masses = np.array([40.0, 10.0, 5.0, 1.0])
        self.contacts = (SimpleNamespace(joint="ankle"),)
        self.muscles = ()

    def _root(self, root_rotation):
        rr = np.asarray(root_rotation, dtype=float)
        if self.dim == 2:
            return _rz(rr, 2)
        return Rotation.from_rotvec(rr.reshape(-1, 3)).as_matrix().reshape(rr.shape[:-1] + (3, 3))

    def fk(self, angles, root_position, root_rotation):
        angles = np.asarray(angles, dtype=float)
        batch = angles.shape[:-1]
        pos = np.zeros(batch + (4, self.dim))
        rot = np.zeros(batch + (4, self.dim, self.dim))
        pos[..., 0, :] = root_position
        rot[..., 0, :, :] = self._root(root_rotation)
        for j in range(1, 4):
            p = self.parent_index[j]
            pos[..., j, :] = pos[..., p, :] + np.einsum("...ij,j->...i", rot[..., p, :, :],
                                                         self.offsets[j])
            rot[..., j, :, :] = rot[..., p, :, :] @ _rz(angles[..., j - 1], self.dim)
        return SimpleNamespace(positions=pos, rotations=rot, tips=pos[..., -1:, :])

    def com(self, angles, root_position, root_rotation):
        pos = self.fk(angles, root_position, root_rotation).positions
        return np.einsum("...jd,j->...d", pos, self.masses) / self.masses.sum()

    def contact_points(self, angles, root_position, root_rotation):
        return self.fk(angles, root_position, root_rotation).positions[..., 3:4, :]


def make_motion(dim: int = 2, n: int = 31, fps: float = 60.0) -> Motion:
    rig = ChainRig(dim)
    t = np.arange(n) / fps
    u = t / t[-1]
    angles = np.stack([0.8 * np.sin(np.pi * u), 1.2 * np.sin(np.pi * u), 0.3 * u], axis=-1)
    root = np.zeros((n, dim))
    root[:, 0] = 1.2 * u
    root[:, 1] = 1.0 + 0.4 * np.sin(np.pi * u)
    rr = 0.2 * u if dim == 2 else np.stack([0.1 * u, 0.3 * u, 0.2 * u], axis=-1)
    stages = [Stage.WINDUP] * (n // 4) + [Stage.THRUST] * (n // 4)
    stages += [Stage.IN_AIR] * (n // 4)
    stages += [Stage.LANDING] * (n - len(stages))
    return Motion.from_angles(rig, t, stages, angles, root, rr, fps=fps)


@pytest.mark.parametrize("dim", [2, 3])
def test_from_angles_matches_fk_and_derivatives(dim):
    m = make_motion(dim)
    assert m.n_frames == 31 and m.dim == dim
    assert m.positions.shape == (31, 4, dim)
    assert m.rotations.shape == (31, 4, dim, dim)
    kin = m.rig.fk(m.angles[7], m.root_position[7], m.root_rotation[7])
    assert_allclose(m.positions[7], kin.positions)
    # CoM velocity is the central difference of the CoM
    assert_allclose(m.com_velocity[10], (m.com[11] - m.com[9]) * m.fps / 2)
    assert_allclose(m.com_acceleration[10], (m.com_velocity[11] - m.com_velocity[9]) * m.fps / 2)
    # in-air frames are off the ground, the rest on it
    assert not m.on_ground[m.stage_frames(Stage.IN_AIR)].any()
    assert m.on_ground[m.stage_frames(Stage.WINDUP)].all()
    assert m.muscle_forces.shape == (31, 0)


def test_stage_frames_and_spans():
    m = make_motion()
    idx = m.stage_frames(Stage.THRUST)
    assert list(idx) == list(range(7, 14))
    assert len(m.stage_frames(Stage.PATH_ESTIMATION)) == 0
    spans = m.stage_spans()
    assert [s for s, _, _ in spans] == [Stage.WINDUP, Stage.THRUST, Stage.IN_AIR, Stage.LANDING]
    assert spans[-1][2] == m.n_frames
    with pytest.raises(JumpLabError, match="Stage"):
        m.stage_frames("thrust")


def test_frame_at():
    m = make_motion()
    assert m.frame_at(0.0) == 0
    assert m.frame_at(10 / 60 + 0.001) == 10
    assert m.frame_at(99.0) == m.n_frames - 1


@pytest.mark.parametrize(
    ("field", "bad"),
    [
        ("angles", np.zeros((31, 2))),
        ("positions", np.zeros((31, 3, 2))),
        ("com", np.zeros((30, 2))),
        ("root_rotation", np.zeros((31, 3))),
        ("on_ground", np.zeros(5, dtype=bool)),
        ("muscle_forces", np.zeros((31, 2))),
    ],
)
def test_bad_shape_names_field(field, bad):
    m = make_motion()
    with pytest.raises(JumpLabError, match=field):
        m.replace(**{field: bad})


def test_rejects_nan_uneven_times_and_stages():
    m = make_motion()
    com = m.com.copy()
    com[3, 1] = np.nan
    with pytest.raises(JumpLabError, match="'com'.*non-finite"):
        m.replace(com=com)
    times = m.times.copy()
    times[5] += 0.004
    with pytest.raises(JumpLabError, match="evenly spaced"):
        m.replace(times=times)
    with pytest.raises(JumpLabError, match="stages"):
        m.replace(stages=m.stages[:-1])
    with pytest.raises(JumpLabError, match=r"stages\[0\]"):
        m.replace(stages=("windup",) + m.stages[1:])
    with pytest.raises(JumpLabError, match="fps"):
        m.replace(fps=0.0)


@pytest.mark.parametrize("dim", [2, 3])
def test_resample_keeps_shared_frames_and_interpolates(dim):
    m = make_motion(dim, n=31, fps=60.0)
    r = m.resample(30.0)
    assert r.fps == 30.0 and r.n_frames == 16
    assert_allclose(r.times, m.times[::2])
    assert_allclose(r.positions, m.positions[::2], atol=1e-12)
    assert_allclose(r.rotations, m.rotations[::2], atol=1e-12)
    assert r.stages == m.stages[::2]
    up = m.resample(120.0)
    assert up.n_frames == 61
    assert_allclose(up.angles[1], 0.5 * (m.angles[0] + m.angles[1]))
    assert_allclose(up.positions[::2], m.positions, atol=1e-12)
    if dim == 3:
        # slerp midpoint lies between its neighbours on the rotation manifold
        a = Rotation.from_rotvec(m.root_rotation[3])
        b = Rotation.from_rotvec(m.root_rotation[4])
        mid = Rotation.from_rotvec(up.root_rotation[7])
        assert_allclose((a.inv() * mid).magnitude(), (mid.inv() * b).magnitude(), rtol=1e-9)
    with pytest.raises(JumpLabError, match="fps"):
        m.resample(-1)


def test_single_frame_motion():
    rig = ChainRig(3)
    m = Motion.from_angles(rig, [0.0], [Stage.WINDUP], np.zeros((1, 3)), np.ones((1, 3)),
                           np.zeros((1, 3)))
    assert m.fps == 60.0 and m.n_frames == 1
    assert_allclose(m.com_velocity, 0.0)
    assert m.resample(24).n_frames == 1


def test_from_angles_checks_shapes():
    rig = ChainRig(2)
    with pytest.raises(JumpLabError, match="angles"):
        Motion.from_angles(rig, [0.0, 0.1], [Stage.WINDUP] * 2, np.zeros((2, 4)),
                           np.zeros((2, 2)), np.zeros(2))


@pytest.mark.parametrize("dim", [2, 3])
def test_support_polygon_of_a_standing_humanoid(dim):
    import jumplab as jl

    rig = jl.humanoid_2d() if dim == 2 else jl.humanoid_3d()
    pose = rig.rest_pose()
    m = Motion.from_angles(rig, [0.0, 1 / 60], [Stage.WINDUP] * 2,
                           np.stack([pose.angles] * 2), np.stack([pose.root_position] * 2),
                           np.stack([pose.root_rotation] * 2))
    poly = m.support_polygon(0)
    cp = m.contact_points[0]
    assert poly.shape[1] == dim
    assert_allclose(poly[:, 1], cp[:, 1].min(), atol=0.02)
    if dim == 2:
        assert poly.shape == (2, 2)
        assert_allclose(sorted(poly[:, 0]), [cp[:, 0].min(), cp[:, 0].max()])
    else:
        assert len(poly) == 4  # the hull of both feet side by side: their outer corners
        area = 0.5 * abs(np.dot(poly[:, 0], np.roll(poly[:, 2], 1))
                         - np.dot(poly[:, 2], np.roll(poly[:, 0], 1)))
        assert area > 0.01
    with pytest.raises(JumpLabError, match="outside"):
        m.support_polygon(5)
