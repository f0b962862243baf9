"""Run-time switches read from the environment.

``JUMPLAB_QUICK=1`` shortens heavy runs (sample counts, grid sizes, animation lengths) so that
tests and CI stay fast; notebooks and figures read it through :func:`quick`, never by tests
changing module globals.

>>> isinstance(quick(), bool)
True
"""

from __future__ import annotations

import os


def quick() -> bool:
    """True when ``JUMPLAB_QUICK`` is set to a true value (``1``, ``true``, ``yes``)."""
    return os.environ.get("JUMPLAB_QUICK", "").strip().lower() in {"1", "true", "yes", "on"}


def scaled(full: int, short: int) -> int:
    """``full`` normally, ``short`` under :func:`quick` (for sample counts and grid sizes).

    >>> scaled(1000, 10) in (1000, 10)
    True
    """
    return short if quick() else full
