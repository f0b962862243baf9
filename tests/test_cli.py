"""The command line: python -m jumplab jump / figures."""

from __future__ import annotations

import importlib.util
import subprocess
import sys

import pytest

from jumplab.__main__ import main

HAVE_PLANNER = importlib.util.find_spec("jumplab.controller.plan") is not None
needs_planner = pytest.mark.skipif(not HAVE_PLANNER, reason="jumplab.controller.plan missing")


def _run(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "jumplab", *args], capture_output=True,
                          text=True, timeout=300)


@pytest.mark.parametrize(
    ("argv", "needle"),
    [
        (["jump", "--target", "nan", "0"], "finite"),
        (["jump", "--target", "1.2"], "2 coordinates"),
        (["jump", "--target", "1", "0", "0", "0"], "got 4"),
        (["jump", "--target", "1.2", "0", "--dim", "3"], "--dim 3 needs 3"),
        (["jump", "--target", "1.2", "0", "--method", "magic"], "invalid choice"),
        (["jump", "--target", "1.2", "0", "--t-air", "-1"], "--t-air must be positive"),
        (["jump", "--target", "1.2", "0", "--t-air", "0.5", "--apex-height", "0.3"],
         "not allowed with"),
        (["jump", "--target", "1.2", "x"], "invalid float"),
        (["jump", "--target", "1.2", "0", "--gif", "no/such/dir/a.gif"], "does not exist"),
        (["jump", "--target", "1.2", "0", "--backend", "pyvista"], "3D jumps only"),
        (["figures", "--format", "jpg"], "invalid choice"),
    ],
)
def test_bad_arguments_give_one_line_and_non_zero(argv, needle, capsys):
    code = main(argv)
    err = capsys.readouterr().err.strip()
    assert code != 0
    assert needle in err
    assert "Traceback" not in err
    assert len(err.splitlines()) <= 3  # argparse adds its usage line


def test_subprocess_error_has_no_traceback():
    out = _run("jump", "--target", "nan", "0")
    assert out.returncode == 2
    assert "Traceback" not in out.stderr
    assert out.stderr.strip().splitlines()[-1].startswith("python -m jumplab jump: error:")


def test_help_explains_every_option():
    out = _run("jump", "--help")
    assert out.returncode == 0
    for opt in ("--target", "--method", "--dim", "--t-air", "--apex-height", "--gif", "--bvh",
                "--backend", "--seed"):
        assert opt in out.stdout
    assert "figures" in _run("--help").stdout


def test_unknown_figure_is_refused(capsys):
    assert main(["figures", "--only", "no_such_figure", "--out", "unused"]) == 1
    assert "unknown figure" in capsys.readouterr().err


def test_figures_list(capsys):
    assert main(["figures", "--list"]) == 0
    out = capsys.readouterr().out
    assert "spring_length" in out and "animation_3d" in out


def test_entry_does_not_import_pyvista_for_2d_figures(tmp_path):
    code = (
        "import sys; from jumplab.__main__ import main; "
        f"main(['figures', '--only', 'spring_length', '--out', {str(tmp_path)!r}]); "
        "print('PV', 'pyvista' in sys.modules)"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         check=True, timeout=300)
    assert "PV False" in out.stdout
    assert (tmp_path / "spring_length.png").exists()


@needs_planner
def test_jump_prints_plan_and_writes_files(tmp_path):
    gif, bvh = tmp_path / "jump.gif", tmp_path / "jump.bvh"
    out = _run("jump", "--target", "1.2", "0", "--method", "torque", "--gif", str(gif),
               "--bvh", str(bvh), "--gif-fps", "8")
    assert out.returncode == 0, out.stderr
    for word in ("takeoff velocity", "air time", "landing point", "landing error",
                 "energy budget"):
        assert word in out.stdout
    assert gif.stat().st_size > 1000
    from jumplab.bvh import read_bvh

    assert read_bvh(bvh).n_frames > 10


@needs_planner
def test_unreachable_target_is_a_clear_error(capsys):
    code = main(["jump", "--target", "25", "0"])
    err = capsys.readouterr().err
    assert code == 1
    assert "out of reach" in err and "Traceback" not in err
