"""Tests of jumplab.viz: the same calls on 2D matplotlib, 3D matplotlib and 3D pyvista scenes."""

from __future__ import annotations

import importlib.util
import sys
from types import SimpleNamespace

import numpy as np
import pytest

import jumplab as jl
from jumplab import viz
from jumplab.errors import JumpLabError
from jumplab.stages import STAGE_COLOURS, Stage
from jumplab.viz.demo import demo_motion


@pytest.fixture(scope="module")
def m2():
    return demo_motion(jl.humanoid_2d(), (1.0, 0.0))


@pytest.fixture(scope="module")
def m3():
    return demo_motion(jl.humanoid_3d(), (0.9, 0.0, 0.3))


def _nonblank(img: np.ndarray, background=255) -> float:
    """Fraction of pixels that differ from the background."""
    return float(np.mean(np.any(img != background, axis=-1)))


SCENES = [(2, "mpl"), (3, "mpl"), (3, "pyvista")]


def _motion(dim, m2, m3):
    return m2 if dim == 2 else m3


@pytest.mark.parametrize(("dim", "backend"), SCENES)
def test_same_calls_draw_every_visualisation(dim, backend, m2, m3):
    m = _motion(dim, m2, m3)
    target = np.zeros(dim)
    target[0] = 0.9
    with viz.make_scene(dim, backend, size=(240, 180)) as s:
        empty = s.image()
        viz.draw_ghosts(s, m, every=10)
        viz.draw_trail(s, m, every=3)
        viz.draw_trail(s, m, com=True)
        viz.draw_composite(s, m, labels=False)
        viz.draw_vector(s, m, 40, "velocity")
        viz.draw_vector(s, m, 40, "acceleration")
        viz.draw_muscle_forces(s, m, 20)
        if importlib.util.find_spec("jumplab.balance"):
            viz.draw_support(s, m, 10)
        viz.draw_target(s, target)
        viz.draw_path(s, m.com[m.stage_frames(Stage.IN_AIR)])
        windup = SimpleNamespace(samples=m.root_position[:20], scores=np.arange(20.0), chosen=3)
        viz.draw_windup_cloud(s, windup)
        viz.draw_limits(s, m.rig)
        s.fit()
        img = s.image()
    assert img.shape == (180, 240, 3) and img.dtype == np.uint8
    assert _nonblank(img) > 0.05
    assert np.any(img != empty)


def test_pyvista_scene_renders_off_screen(m3):
    with viz.make_scene(3, "pyvista", size=(200, 160)) as s:
        viz.draw_character(s, m3, 0)
        s.fit()
        img = s.image()
    assert img.shape == (160, 200, 3)
    assert _nonblank(img) > 0.02
    # the character is drawn in its colour, darker than the white background
    assert img.min() < 120


def test_trail_colours_follow_stages(m2):
    s = viz.make_scene(2)
    h = viz.draw_trail(s, m2, joints="pelvis", every=1)
    colours = h.obj.get_facecolors()
    assert len(colours) == m2.n_frames
    from matplotlib.colors import to_rgba

    first_air = int(m2.stage_frames(Stage.IN_AIR)[0])
    assert np.allclose(colours[first_air], to_rgba(STAGE_COLOURS[Stage.IN_AIR], 0.9))
    assert np.allclose(colours[0], to_rgba(STAGE_COLOURS[Stage.WINDUP], 0.9))
    with pytest.raises(JumpLabError, match="no joint named"):
        viz.draw_trail(s, m2, joints="tail")
    with pytest.raises(JumpLabError, match="every"):
        viz.draw_trail(s, m2, every=0)


def test_ghosts_fade_in(m2):
    s = viz.make_scene(2)
    ghosts = viz.draw_ghosts(s, m2, every=10, alpha=(0.1, 0.9))
    alphas = [float(g.bone_handle.obj.get_colors()[0, 3]) for g in ghosts]
    assert alphas[0] == pytest.approx(0.1) and alphas[-1] == pytest.approx(0.9)
    assert np.all(np.diff(alphas) > 0)
    assert len(ghosts) == len(range(0, m2.n_frames, 10)) + (1 if (m2.n_frames - 1) % 10 else 0)


def test_key_frames_cover_the_stages(m2):
    keys = viz.key_frames(m2, 6)
    assert keys == sorted(keys) and len(keys) == 6
    assert keys[0] == 0 and keys[-1] == m2.n_frames - 1
    assert {m2.stages[i] for i in keys} == {Stage.WINDUP, Stage.THRUST, Stage.IN_AIR,
                                            Stage.LANDING}


def test_character_update_moves_artists_in_place(m2):
    s = viz.make_scene(2)
    c = viz.draw_character(s, m2, 0)
    coll = c.bone_handle.obj
    before = np.array(coll.get_segments()).copy()
    c.update(m2.positions[50], m2.tips[50])
    assert c.bone_handle.obj is coll
    after = np.array(coll.get_segments())
    assert not np.allclose(before, after)
    # bones end at joints and tips
    assert np.allclose(after[:, 1][: len(c.children)], m2.positions[50][c.children])


@pytest.mark.parametrize("backend", ["mpl", "pyvista"])
def test_frame_sequence_labels_time_and_stage(backend, m2, m3):
    m = m2 if backend == "mpl" else m3
    fig = viz.frame_sequence(m, n=4, backend=backend, cell=(100, 140))
    titles = [ax.get_title() for ax in fig.axes]
    assert len(titles) == 4
    assert titles[0].startswith("t = 0.00 s")
    assert any("in-air" in t for t in titles)
    w, h = fig.canvas.get_width_height()
    assert (w, h) == (400, 140 + 34)


def test_animation_to_jshtml_and_gifs(tmp_path, m2, m3):
    anim = viz.animate(m2, fps=10, size=(160, 120))
    html = anim.to_jshtml()
    assert "<img" in html or "img id" in html
    anim.view.close()
    p = viz.write_gif(m2, tmp_path / "a.gif", fps=10, size=(160, 120))
    from PIL import Image

    with Image.open(p) as im:
        assert im.size == (160, 120)
        assert im.n_frames == len(viz.gif_frames(m2, 10))
    q = viz.write_gif(m3, tmp_path / "b.gif", backend="pyvista", fps=8, size=(120, 100))
    with Image.open(q) as im:
        assert im.size == (120, 100) and im.n_frames == len(viz.gif_frames(m3, 8))


def test_jump_view_show_changes_the_image(m2):
    jv = viz.JumpView(m2, size=(200, 150))
    a = jv.image()
    b = jv.show(60).image()
    assert a.shape == b.shape and np.any(a != b)
    assert "in-air" in jv.scene.ax.get_title() or "landing" in jv.scene.ax.get_title()


def test_limit_arcs_span_the_limits():
    rig = jl.humanoid_2d()
    arcs = viz.limit_arcs(rig, radius=0.1)
    knee = arcs["knee_l.flex"]
    kj = rig.index("knee_l")
    centre = rig.fk().positions[kj]
    assert np.allclose(np.linalg.norm(knee - centre, axis=1), 0.1)
    lo, hi = rig.limits[rig.dof_index("knee_l.flex")]
    v0, v1 = knee[0] - centre, knee[-1] - centre
    swept = np.arccos(np.clip(v0 @ v1 / 0.01, -1, 1))
    assert swept == pytest.approx(min(hi - lo, 2 * np.pi - (hi - lo)), abs=1e-6)


def test_limit_editor_updates_rig_and_arc():
    rig = jl.humanoid_2d()
    ed = viz.limit_editor(rig, dofs=["knee_l.flex"], size=(200, 200))
    h = ed.handles["knee_l.flex"]
    before = np.array(h.obj.get_xydata()).copy()
    png = ed.image.value
    ed.sliders["knee_l.flex"].value = (0.0, 45.0)
    lo, hi = ed.rig.limits[rig.dof_index("knee_l.flex")]
    assert (lo, hi) == pytest.approx((0.0, np.radians(45.0)))
    assert not np.allclose(before, h.obj.get_xydata())
    assert ed.image.value != png


def test_bad_input_is_refused(m2):
    s = viz.make_scene(2)
    with pytest.raises(JumpLabError, match=r"\(k, 2\)"):
        s.points(np.zeros((3, 3)))
    with pytest.raises(JumpLabError, match="non-finite"):
        s.points([[0.0, np.nan]])
    with pytest.raises(JumpLabError, match="backend"):
        viz.make_scene(2, "pyvista")
    with pytest.raises(JumpLabError, match="backend"):
        viz.make_scene(3, "vtk")
    with pytest.raises(JumpLabError, match="2 coordinates"):
        viz.draw_target(s, [1.0, 0.0, 0.0])
    with pytest.raises(JumpLabError, match="kind"):
        viz.draw_vector(s, m2, 0, "jerk")


def test_viz_import_does_not_load_pyvista():
    import subprocess

    code = ("import jumplab.viz, jumplab.viz.demo, sys; "
            "print('pyvista' in sys.modules, 'vtk' in sys.modules)")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         check=True)
    assert out.stdout.split() == ["False", "False"]


def test_limit_editor_clamps_the_pose_into_new_limits():
    rig = jl.humanoid_2d()
    q = np.zeros(rig.n_dof)
    knee = rig.dof_index("knee_l.flex")
    q[knee] = np.radians(90.0)
    pose = (q, np.asarray(rig.root.offset, float), np.asarray(0.0))
    ed = viz.limit_editor(rig, pose, dofs=["knee_l.flex"], size=(200, 200))
    before = np.array(ed.character.joint_handle.obj.get_offsets()).copy()
    ed.sliders["knee_l.flex"].value = (0.0, 30.0)
    assert ed.pose[0][knee] == pytest.approx(np.radians(30.0))
    after = np.array(ed.character.joint_handle.obj.get_offsets())
    assert not np.allclose(before, after)          # the shank moved with the clamped knee


def test_limit_editor_shows_its_image_at_the_scene_size():
    ed = viz.limit_editor(jl.humanoid_2d(), dofs=["knee_l.flex", "hip_l.flex"], size=(220, 240))
    assert ed.image.layout.width == "220px" and ed.image.layout.height == "240px"
    widths = {s.style.description_width for s in ed.sliders.values()}
    assert len(widths) == 1                         # the tracks line up
    assert all(s.readout_format == ".0f" for s in ed.sliders.values())


def test_jupyter_backend_is_static_under_test_and_trame_in_a_lab_kernel(monkeypatch):
    from jumplab.viz import pv as jpv

    assert jpv.jupyter_backend() == "static"          # pytest sets PYTEST_CURRENT_TEST
    monkeypatch.delenv("PYTEST_CURRENT_TEST", raising=False)
    monkeypatch.delenv("JUMPLAB_QUICK", raising=False)
    monkeypatch.delenv("JUMPLAB_3D_BACKEND", raising=False)
    monkeypatch.delenv("JPY_SESSION_NAME", raising=False)
    assert jpv.jupyter_backend() == "static"          # a script, not a Jupyter kernel
    monkeypatch.setenv("JPY_SESSION_NAME", "/tmp/x.ipynb")
    monkeypatch.setattr(jpv, "_in_jupyter_server_kernel", lambda: True)
    monkeypatch.setattr(jpv, "_installed", lambda *m: True)
    assert jpv.jupyter_backend() == "trame"           # JupyterLab, trame installed
    monkeypatch.setenv("JUMPLAB_QUICK", "1")
    assert jpv.jupyter_backend() == "static"          # the notebooks under nbval
    monkeypatch.setenv("JUMPLAB_3D_BACKEND", "trame")
    assert jpv.jupyter_backend() == "trame"           # the switch decides
    monkeypatch.setenv("JUMPLAB_3D_BACKEND", "vtk")
    with pytest.raises(JumpLabError, match="static"):
        jpv.jupyter_backend()


def test_kernel_detection_needs_a_jupyter_server_kernel(monkeypatch):
    from jumplab.viz import pv as jpv

    monkeypatch.delenv("JPY_SESSION_NAME", raising=False)
    assert not jpv._in_jupyter_server_kernel()
    monkeypatch.setenv("JPY_SESSION_NAME", "/tmp/x.ipynb")
    assert not jpv._in_jupyter_server_kernel()        # no IPython kernel in pytest


def test_trame_setup_drops_only_the_failed_wasm_download_message():
    import logging

    from jumplab.viz import pv as jpv

    def record(msg):
        return logging.LogRecord("asyncio", logging.ERROR, __file__, 1, msg, None, None)

    assert not jpv._wasm_download_failed(record("Task exception was never retrieved\n"
                                                "future: <Task coro=<setup_wasm_directory()>"))
    assert jpv._wasm_download_failed(record("Task exception was never retrieved: other"))


@pytest.mark.parametrize("marker, drawn", [("x", True), ("+", True), ("o", False)])
def test_a_line_marker_is_drawn_with_a_line(marker, drawn):
    # a cross is all lines: with no line width (what filled markers get) it does not show
    import matplotlib.pyplot as plt

    scene = viz.make_scene(2, "mpl")
    h = scene.points([[0.5, 0.0]], marker=marker, size=80.0)
    assert (float(h.obj.get_linewidths()[0]) > 0) == drawn
    plt.close(scene.ax.figure)
