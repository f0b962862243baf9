"""The command line: ``python -m jumplab figures ...`` and ``python -m jumplab jump ...``.

``figures`` regenerates the files in ``figures/``; ``jump`` plans one jump, prints the plan and
writes a GIF and/or a BVH file. Bad arguments print one line to stderr and exit with status 2
(usage) or 1 (a jump that cannot be planned, e.g. an unreachable target).

>>> main(["jump", "--target", "nan", "0"])
2
"""

from __future__ import annotations

import argparse
import math
import sys
from collections.abc import Sequence
from pathlib import Path

PROG = "python -m jumplab"


class _Parser(argparse.ArgumentParser):
    """An ArgumentParser whose errors are one line on stderr and exit status 2."""

    def error(self, message: str):  # type: ignore[override]
        self.exit(2, f"{self.prog}: error: {message}\n")


def build_parser() -> argparse.ArgumentParser:
    """The argument parser of ``python -m jumplab``."""
    parser = _Parser(prog=PROG, description="jumplab: plan jumps and draw them.")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", parser_class=_Parser)

    fig = sub.add_parser(
        "figures", help="regenerate the figures in figures/",
        description="Regenerate the named figures (all by default), one progress line each. "
                    "Output is deterministic: two runs give identical files.")
    fig.add_argument("--only", nargs="+", metavar="NAME",
                     help="only these figures (see --list for the names)")
    fig.add_argument("--out", default="figures", metavar="DIR",
                     help="output folder (default: figures)")
    fig.add_argument("--format", default="png", choices=("png", "svg", "pdf"),
                     help="format of the matplotlib figures (3D renders are always png, "
                          "animations gif; default png)")
    fig.add_argument("--list", action="store_true", help="list the figure names and exit")

    jump = sub.add_parser(
        "jump", help="plan one jump, print the plan, write GIF/BVH files",
        description="Plan a jump of the default humanoid onto TARGET, print the takeoff "
                    "velocity, air time, landing point and error and the energy budget, and "
                    "write the files asked for.")
    jump.add_argument("--target", nargs="+", type=float, required=True, metavar="COORD",
                      help="where the feet should land: x y (2D) or x y z (3D), metres; "
                           "y is the ground height there")
    jump.add_argument("--method", default="energy", choices=("torque", "energy"),
                      help="controller: torque-based or energy-based windup (default energy)")
    jump.add_argument("--dim", type=int, choices=(2, 3),
                      help="2 or 3 (default: the number of target coordinates)")
    timing = jump.add_mutually_exclusive_group()
    timing.add_argument("--t-air", type=float, metavar="S",
                        help="air time in seconds (default: the least-speed air time)")
    timing.add_argument("--apex-height", type=float, metavar="M",
                        help="choose the air time by the apex height above takeoff, metres")
    jump.add_argument("--t-windup", type=float, metavar="S",
                      help="windup duration in seconds (default: the controller's)")
    jump.add_argument("--height", type=float, default=1.75, metavar="M",
                      help="character height in metres (default 1.75)")
    jump.add_argument("--mass", type=float, default=70.0, metavar="KG",
                      help="character mass in kg (default 70)")
    jump.add_argument("--seed", type=int, default=0, help="random seed of the windup sampling")
    jump.add_argument("--fps", type=float, default=60.0, help="frame rate of the motion")
    jump.add_argument("--gif", type=Path, metavar="FILE", help="write an animated GIF")
    jump.add_argument("--gif-fps", type=float, default=20.0, metavar="FPS",
                      help="frame rate of the GIF (default 20)")
    jump.add_argument("--backend", choices=("mpl", "pyvista"),
                      help="renderer of the GIF (default: mpl in 2D, pyvista in 3D)")
    jump.add_argument("--bvh", type=Path, metavar="FILE",
                      help="write the motion as BVH (Y up, metres, degrees) for Blender, Maya, "
                           "MotionBuilder")
    return parser


def _finite(name: str, value: float | None, positive: bool = False) -> str | None:
    if value is None:
        return None
    if not math.isfinite(value):
        return f"{name} must be a finite number, got {value}"
    if positive and value <= 0:
        return f"{name} must be positive, got {value}"
    return None


def _check_jump_args(args: argparse.Namespace) -> str | None:
    """A one-line complaint about the jump arguments, or None when they are fine."""
    target = args.target
    if len(target) not in (2, 3):
        return (f"--target takes 2 coordinates (x y) or 3 (x y z), got {len(target)}: "
                f"{' '.join(str(v) for v in target)}")
    for v in target:
        if not math.isfinite(v):
            return f"--target coordinates must be finite numbers, got {v}"
    dim = args.dim or len(target)
    if len(target) != dim:
        return f"--dim {dim} needs {dim} target coordinates, got {len(target)}"
    for name, value in (("--t-air", args.t_air), ("--apex-height", args.apex_height),
                        ("--t-windup", args.t_windup), ("--height", args.height),
                        ("--mass", args.mass), ("--fps", args.fps),
                        ("--gif-fps", args.gif_fps)):
        msg = _finite(name, value, positive=True)
        if msg:
            return msg
    if args.backend == "pyvista" and dim == 2:
        return "--backend pyvista draws 3D jumps only; use --dim 3 or --backend mpl"
    for name, path in (("--gif", args.gif), ("--bvh", args.bvh)):
        if path is not None and not path.parent.exists():
            return f"{name}: folder {str(path.parent)!r} does not exist"
    return None


def format_plan(jump) -> str:
    """The plan of a jump as text: takeoff velocity, air time, landing and energy budget."""
    import numpy as np

    def vec(v) -> str:
        return "(" + ", ".join(f"{x:.3f}" for x in np.ravel(v)) + ")"

    lines = [
        f"method            {jump.method}",
        f"target            {vec(jump.target)} m",
        f"takeoff velocity  {vec(jump.takeoff_velocity)} m/s  "
        f"(|v| = {float(np.linalg.norm(jump.takeoff_velocity)):.3f} m/s)",
        f"planned velocity  {vec(jump.planned_velocity)} m/s",
        f"windup / thrust   {float(jump.t_windup):.3f} s / {float(jump.t_thrust):.3f} s",
        f"air time          {float(jump.t_air):.3f} s",
        f"landing point     {vec(jump.landing)} m",
        f"landing error     {float(jump.landing_error) * 100:.2f} cm",
        f"balanced          {'yes' if jump.balanced else 'no'}",
        f"frames            {jump.motion.n_frames} at {jump.motion.fps:g} fps",
        "energy budget",
    ]
    budget = jump.budget
    fields = getattr(budget, "__dataclass_fields__", None)
    names = list(fields) if fields else [n for n in ("elastic", "kinetic", "potential")
                                         if hasattr(budget, n)]
    for name in names:
        value = getattr(budget, name)
        if isinstance(value, (int, float, np.floating)):
            lines.append(f"  {name:<16}{float(value):10.2f} J")
    return "\n".join(lines)


def run_jump(args: argparse.Namespace) -> int:
    from . import rigs
    from .controller import plan_jump

    dim = args.dim or len(args.target)
    rig = (rigs.humanoid_2d if dim == 2 else rigs.humanoid_3d)(height=args.height,
                                                                mass=args.mass)
    jump = plan_jump(rig, tuple(args.target), method=args.method, t_air=args.t_air,
                     apex_height=args.apex_height, t_windup=args.t_windup, seed=args.seed,
                     fps=args.fps)
    print(format_plan(jump))
    if args.gif is not None:
        from .viz import write_gif

        backend = args.backend or ("mpl" if dim == 2 else "pyvista")
        path = write_gif(jump.motion, args.gif, backend=backend, fps=args.gif_fps, jump=jump)
        print(f"wrote {path}")
    if args.bvh is not None:
        from .bvh import write_bvh

        path = write_bvh(jump.motion, args.bvh)
        print(f"wrote {path}")
    return 0


def run_figures(args: argparse.Namespace) -> int:
    from . import figures

    if args.list:
        for spec in figures.REGISTRY.values():
            print(f"{spec.name:<24} {spec.shows}")
        return 0
    figures.make_figures(args.out, args.only, args.format)
    return 0


def main(argv: Sequence[str] | None = None) -> int:
    """Run the command line with ``argv`` (default ``sys.argv[1:]``); returns the exit status."""
    from .errors import JumpLabError

    parser = build_parser()
    try:
        args = parser.parse_args(argv)
    except SystemExit as exc:  # argparse already printed its one line (or --help)
        return int(exc.code or 0)
    if args.command is None:
        parser.print_help()
        return 2
    try:
        if args.command == "jump":
            msg = _check_jump_args(args)
            if msg:
                print(f"{PROG} jump: error: {msg}", file=sys.stderr)
                return 2
            return run_jump(args)
        return run_figures(args)
    except JumpLabError as exc:
        print(f"{PROG} {args.command}: error: {exc}", file=sys.stderr)
        return 1
    except OSError as exc:
        print(f"{PROG} {args.command}: error: {exc}", file=sys.stderr)
        return 1


if __name__ == "__main__":
    raise SystemExit(main())
