"""Project-wide pytest set-up.

nbval waits only 5 s for each output message of a cell by default; some notebook cells plan
several jumps or render a 3D scene, so give them longer.

The property tests draw their examples from a fixed seed (hypothesis's ``derandomize``), so a
run on a fresh clone tries the same cases as the last one and a failure repeats. Set
``HYPOTHESIS_PROFILE=explore`` to draw new cases (a failure found that way is pinned with
``@example``).
"""

from __future__ import annotations

import os

os.environ.setdefault("MPLBACKEND", "Agg")
os.environ.setdefault("VTK_DEFAULT_OPENGL_WINDOW", "vtkEGLRenderWindow")

NOTEBOOK_OUTPUT_TIMEOUT = 120  # seconds

try:
    from hypothesis import settings
except ImportError:          # the notebooks' run needs no hypothesis
    pass
else:
    settings.register_profile("repeatable", derandomize=True, database=None)
    settings.register_profile("explore", derandomize=False)
    settings.load_profile(os.environ.get("HYPOTHESIS_PROFILE", "repeatable"))


def pytest_collection_modifyitems(session, config, items):
    for item in items:
        if hasattr(item, "output_timeout"):
            item.output_timeout = NOTEBOOK_OUTPUT_TIMEOUT
