"""Project-wide pytest set-up.

nbval waits only 5 s for each output message of a cell by default; some notebook cells plan
several jumps or render a 3D scene, so give them longer.
"""

from __future__ import annotations

import os

os.environ.setdefault("MPLBACKEND", "Agg")
os.environ.setdefault("VTK_DEFAULT_OPENGL_WINDOW", "vtkEGLRenderWindow")

NOTEBOOK_OUTPUT_TIMEOUT = 120  # seconds


def pytest_collection_modifyitems(session, config, items):
    for item in items:
        if hasattr(item, "output_timeout"):
            item.output_timeout = NOTEBOOK_OUTPUT_TIMEOUT
