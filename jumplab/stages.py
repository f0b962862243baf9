"""The five stages of a jump and the state machine that walks them.

The seed names five stages: path estimation (before the jump), windup, thrust, in-air and
landing. The controller moves through them in this order only; :func:`advance` refuses any
other transition.

>>> Stage.WINDUP.next()
<Stage.THRUST: 'thrust'>
>>> [s.label for s in Stage]
['path estimation', 'windup', 'thrust', 'in-air', 'landing']
"""

from __future__ import annotations

import enum

from .errors import JumpLabError


class Stage(enum.Enum):
    """One stage of a jump; the value is its short name."""

    PATH_ESTIMATION = "path_estimation"
    WINDUP = "windup"
    THRUST = "thrust"
    IN_AIR = "in_air"
    LANDING = "landing"

    @property
    def label(self) -> str:
        """Human-readable name, for plots and tables."""
        return _LABELS[self]

    @property
    def index(self) -> int:
        """Position of the stage in the jump, 0 for path estimation."""
        return _ORDER.index(self)

    def next(self) -> Stage | None:
        """The stage that follows this one, or None after landing."""
        return _NEXT[self]

    def __repr__(self) -> str:  # keep doctest output short
        return f"<Stage.{self.name}: {self.value!r}>"


_ORDER = list(Stage)
_LABELS = {
    Stage.PATH_ESTIMATION: "path estimation",
    Stage.WINDUP: "windup",
    Stage.THRUST: "thrust",
    Stage.IN_AIR: "in-air",
    Stage.LANDING: "landing",
}
_NEXT = {s: (_ORDER[i + 1] if i + 1 < len(_ORDER) else None) for i, s in enumerate(_ORDER)}

#: Stages that have frames in a motion (path estimation happens before the first frame).
FRAME_STAGES = (Stage.WINDUP, Stage.THRUST, Stage.IN_AIR, Stage.LANDING)

#: A colour per stage, shared by every plot.
STAGE_COLOURS = {
    Stage.PATH_ESTIMATION: "#7f7f7f",
    Stage.WINDUP: "#1f77b4",
    Stage.THRUST: "#d62728",
    Stage.IN_AIR: "#2ca02c",
    Stage.LANDING: "#9467bd",
}


def advance(current: Stage, requested: Stage) -> Stage:
    """Move the state machine from ``current`` to ``requested``.

    Raises
    ------
    JumpLabError
        If ``requested`` is not the stage that follows ``current``.

    >>> advance(Stage.THRUST, Stage.IN_AIR)
    <Stage.IN_AIR: 'in_air'>
    >>> advance(Stage.WINDUP, Stage.LANDING)
    Traceback (most recent call last):
    ...
    jumplab.errors.JumpLabError: cannot go from stage 'windup' to 'landing'; the next ...
    """
    nxt = current.next()
    if requested is not nxt:
        raise JumpLabError(
            f"cannot go from stage {current.value!r} to {requested.value!r}; "
            f"the next stage is {nxt.value if nxt else None!r}"
        )
    return requested
