"""The jump controller: path estimation, windup, thrust, in-air and landing.

``plan_jump(rig, target, ...)`` walks the five stages of :class:`jumplab.stages.Stage` as an
explicit state machine and returns a :class:`Jump`. Each stage is a small module with a typed
result: :mod:`.path`, :mod:`.windup`, :mod:`.thrust`, :mod:`.flight`, :mod:`.landing`; the reach
check is in :mod:`.reach`, the energy budget in :mod:`.budget` and the stiffness calibration in
:mod:`.calibrate`.
"""

from __future__ import annotations

import importlib
from typing import Any

_LAZY = {
    "plan_jump": ("plan", "plan_jump"),
    "Jump": ("plan", "Jump"),
    "METHODS": ("plan", "METHODS"),
    "calibrate_stiffness": ("calibrate", "calibrate_stiffness"),
    "Calibration": ("calibrate", "Calibration"),
    "EnergyBudget": ("budget", "EnergyBudget"),
    "PathEstimate": ("path", "PathEstimate"),
    "estimate_path": ("path", "estimate_path"),
    "WindupResult": ("windup", "WindupResult"),
    "ThrustResult": ("thrust", "ThrustResult"),
    "FlightResult": ("flight", "FlightResult"),
    "LandingResult": ("landing", "LandingResult"),
    "max_takeoff_speed": ("reach", "max_takeoff_speed"),
    "check_reach": ("reach", "check_reach"),
    "farthest_reachable": ("reach", "farthest_reachable"),
}

__all__ = sorted(_LAZY)


def __getattr__(name: str) -> Any:
    try:
        mod, attr = _LAZY[name]
    except KeyError:
        raise AttributeError(f"module 'jumplab.controller' has no attribute {name!r}") from None
    value = getattr(importlib.import_module(f"{__name__}.{mod}"), attr)
    globals()[name] = value
    return value


def __dir__() -> list[str]:
    return sorted(set(globals()) | set(__all__))
