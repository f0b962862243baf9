"""The skeleton explorer: sliders move the figure, the CoM and the balance readout."""

from __future__ import annotations

import numpy as np
import pytest

import jumplab as jl
from jumplab.widgets.skeleton import skeleton_explorer
from jumplab.widgets.testing import move_every_slider


@pytest.mark.parametrize("build", [jl.humanoid_2d, jl.humanoid_3d], ids=["2d", "3d"])
def test_every_slider_moves_the_drawing(build):
    ex = skeleton_explorer(build(), render=False)
    changed = move_every_slider(ex)
    assert set(changed) == set(ex.sliders)


def test_sliders_in_degrees_angles_in_radians():
    rig = jl.humanoid_2d()
    ex = skeleton_explorer(rig, render=False)
    assert {"hip_l", "knee_l", "ankle_l", "toe_l", "hip_r", "knee_r"} <= set(ex.sliders)
    assert "deg" in ex.sliders["knee_l"].description
    ex.sliders["knee_l"].value = 90.0
    assert ex.result["angles"][rig.dof_index("knee_l")] == pytest.approx(np.pi / 2)
    assert ex.sliders["knee_l"].max == pytest.approx(np.degrees(rig.limits[
        rig.dof_index("knee_l"), 1]), abs=1)


def test_com_follows_the_pose_and_balance_flags():
    rig = jl.humanoid_2d()
    ex = skeleton_explorer(rig, render=False)
    com0 = ex.result["com"].copy()
    np.testing.assert_allclose(com0, rig.com(), atol=1e-12)  # rest pose stands on the ground
    assert ex.result["balanced"]
    pixels = ex.snapshot()
    ex.set(hip_l=100.0, hip_r=100.0)  # both legs forward: body tips, CoM leaves the feet
    assert not np.allclose(ex.result["com"], com0)
    assert ex.result["balance_error"] > 0.05
    assert not np.array_equal(ex.snapshot(), pixels)
    # the lowest contact always stays on the ground
    cp = rig.contact_points(ex.result["angles"], ex.result["root_position"])
    assert cp[:, 1].min() == pytest.approx(0.0, abs=1e-12)


def test_3d_top_view_has_polygon():
    ex = skeleton_explorer(jl.humanoid_3d(), render=False)
    assert ex.result["polygon"].shape[1] == 2
    assert ex.ax_top is not None
    ex.sliders["hip_l.abd"].value = 30.0  # left foot lifts off: the polygon shrinks to one foot
    assert ex.result["centroid"][1] > 0.0
    assert ex.updates >= 2


def test_rendered_output():
    ex = skeleton_explorer(render=True)
    assert len(ex.output.outputs) == 1
