"""BVH export/import: our own round trip, an independent reader, malformed files."""

from __future__ import annotations

import numpy as np
import pytest
from numpy.testing import assert_allclose

import jumplab as jl
from jumplab import bvh as jbvh
from jumplab.errors import JumpLabError
from jumplab.viz.demo import demo_motion


@pytest.fixture(scope="module", params=[2, 3], ids=["2d", "3d"])
def motion(request):
    if request.param == 2:
        return demo_motion(jl.humanoid_2d(), (1.1, 0.0))
    rig = jl.humanoid_3d()
    m = demo_motion(rig, (0.9, 0.0, 0.25))
    # add some abduction, twist and a turning root so every rotation channel is exercised
    rng = np.random.default_rng(3)
    angles = m.angles + 0.2 * np.sin(np.linspace(0, 3, m.n_frames))[:, None] * rng.uniform(
        -1, 1, rig.n_dof)
    rr = np.stack([0.1 * np.sin(m.times * 3), 0.6 * m.times, 0.05 * m.times], axis=-1)
    return jl.Motion.from_angles(rig, m.times, m.stages, angles, m.root_position, rr)


def test_file_layout_is_line_based(motion, tmp_path):
    path = jbvh.write_bvh(motion, tmp_path / "jump.bvh")
    lines = path.read_text().splitlines()
    assert lines[0] == "HIERARCHY"
    assert lines[1] == "ROOT pelvis"
    for line in lines:
        if "{" in line or "}" in line:
            assert line.strip() in ("{", "}")
    assert lines[3].split()[:2] == ["OFFSET", "0"]
    chan = [ln.split() for ln in lines if ln.strip().startswith("CHANNELS")]
    assert chan[0][1] == "6" and all(c[1] == "3" for c in chan[1:])
    assert all(c[-3:] == ["Zrotation", "Xrotation", "Yrotation"] for c in chan)
    assert sum(1 for ln in lines if ln.strip().startswith(("ROOT", "JOINT"))) == 15
    i = lines.index("MOTION")
    assert lines[i + 1] == f"Frames: {motion.n_frames}"
    assert float(lines[i + 2].split(":")[1]) == pytest.approx(1 / motion.fps)
    assert len(lines) == i + 3 + motion.n_frames
    assert all(len(ln.split()) == 6 + 3 * 14 for ln in lines[i + 3:])


def test_round_trip_positions_and_rig_structure(motion, tmp_path):
    path = jbvh.write_bvh(motion, tmp_path / "jump.bvh")
    b = jbvh.read_bvh(path)
    rig = motion.rig
    assert b.names == rig.names
    assert list(b.parents) == list(rig.parent_index)
    assert b.n_frames == motion.n_frames and b.fps == pytest.approx(motion.fps)
    pos = b.positions()[..., : rig.dim]
    assert np.max(np.abs(pos - motion.positions)) < 1e-6
    back = jbvh.motion_from_bvh(b, rig, stages=motion.stages)
    assert np.max(np.abs(back.positions - motion.positions)) < 1e-6
    assert_allclose(back.angles, motion.angles, atol=1e-6)
    assert np.max(np.abs(back.tips - motion.tips)) < 1e-6
    # leaves end in an End Site at the limb tip
    ends = b.end_positions()[..., : rig.dim]
    toe = rig.index("toe_l")
    assert np.max(np.abs(ends[:, toe] - motion.tips[:, toe])) < 1e-6


def test_independent_reader_agrees(motion, tmp_path):
    from bvh import Bvh

    path = jbvh.write_bvh(motion, tmp_path / "jump.bvh")
    mocap = Bvh(path.read_text())
    rig = motion.rig
    assert mocap.get_joints_names() == list(rig.names)
    assert mocap.nframes == motion.n_frames
    assert mocap.frame_time == pytest.approx(1 / motion.fps, rel=1e-6)
    for name in rig.names[1:]:
        parent = rig.joints[rig.index(name)].parent
        assert mocap.joint_parent(name).name == parent
    knee = rig.index("knee_l")
    hip = rig.index("hip_l")
    off = mocap.joint_offset("knee_l")
    assert np.linalg.norm(off) == pytest.approx(
        np.linalg.norm(motion.positions[0, knee] - motion.positions[0, hip]), abs=1e-6)
    root = np.array(mocap.frames_joint_channels("pelvis", ["Xposition", "Yposition",
                                                           "Zposition"]), dtype=float)
    assert_allclose(root[:, : rig.dim], motion.root_position, atol=1e-6)
    # the pelvis' Z rotation channel matches its world rotation in 2D
    if rig.dim == 2:
        zr = np.array(mocap.frames_joint_channels("pelvis", ["Zrotation"]), dtype=float)[:, 0]
        assert_allclose(np.radians(zr), motion.root_rotation, atol=1e-6)


GOOD = """HIERARCHY
ROOT hips
{
  OFFSET 0 0 0
  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation
  JOINT knee
  {
    OFFSET 0 -0.5 0
    CHANNELS 3 Zrotation Xrotation Yrotation
    End Site
    {
      OFFSET 0 -0.5 0
    }
  }
}
MOTION
Frames: 2
Frame Time: 0.1
0 1 0 0 0 0 90 0 0
0 1 0 0 0 0 0 0 0
"""


def test_reads_a_hand_written_file():
    b = jbvh.parse_bvh(GOOD)
    assert b.names == ("hips", "knee") and b.n_frames == 2
    pos = b.end_positions()
    assert_allclose(pos[0, 1], [0.5, 0.5, 0.0], atol=1e-12)  # knee bent 90° about z
    assert_allclose(pos[1, 1], [0.0, 0.0, 0.0], atol=1e-12)
    assert_allclose(b.channel("knee", "Zrotation"), [90.0, 0.0])


@pytest.mark.parametrize(
    ("edit", "line"),
    [
        (lambda t: t.replace("HIERARCHY", "HIERARCHIE"), 1),
        (lambda t: t.replace("  OFFSET 0 -0.5 0\n    CHANNELS", "  OFFSET 0 x 0\n    CHANNELS"),
         8),
        (lambda t: t.replace("CHANNELS 3 Zrotation", "CHANNELS 4 Zrotation"), 9),
        (lambda t: t.replace("Frames: 2", "Frames: 3"), 20),
        (lambda t: t.replace("0 1 0 0 0 0 0 0 0", "0 1 0 0 0 0 0 0"), 20),
        (lambda t: t.replace("JOINT knee\n  {", "JOINT knee\n  JOINT x"), 7),
        (lambda t: t.replace("Zrotation Xrotation Yrotation\n    End", "Zrot Xrotation Yrotation\n"
                             "    End"), 9),
        (lambda t: t.replace("MOTION", "MOTON"), 16),
        (lambda t: t.replace("Frame Time: 0.1", "Frame Time: -1"), 18),
    ],
)
def test_malformed_file_names_the_line(edit, line):
    with pytest.raises(JumpLabError, match=rf"line {line}\b"):
        jbvh.parse_bvh(edit(GOOD))


def test_motion_from_bvh_refuses_another_rig(motion, tmp_path):
    b = jbvh.parse_bvh(GOOD)
    with pytest.raises(JumpLabError, match="not the rig's"):
        jbvh.motion_from_bvh(b, motion.rig)
