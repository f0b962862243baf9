"""The physics method in 3D: the table of :mod:`benchmarks.bench_physics_method` for
``humanoid_3d``, with targets in every direction on the floor and the character facing each
(``face_target=True``).
"""

from __future__ import annotations

import jumplab as jl
from benchmarks.bench_physics_method import measure


def run(quick: bool = False) -> str:
    return measure(jl.humanoid_3d(), quick)
