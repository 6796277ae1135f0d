"""A legged body's legs as its figures and reports read them (thesis 5.4, 6.3, 7.3).

``Body.legs`` is one ``LegLayout`` or None (a body without legs): the leg names
(the order of the hip outputs), the gait groups (legs that move in phase, the
leg traces' colours), which output level lifts a foot, the hip band in which a
foot pushes on the ground and the hips' full range of positions.
"""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class LegLayout:
    """The legs of a body: names, gait groups, lift pulse, contact band and range (thesis 5.4, 6.3, 7.3).

    ``names``: one per leg, in the order of the hip outputs.  ``groups``: the gait
    groups, legs that move in phase (5.4, 6.3), or () for none.  ``lift_pulse``: the
    output level that lifts a foot of a leg with a lift joint (1 fired, 0 silent, 7.3).
    ``leg_range``: the hip positions (lo, hi) in which a foot pushes on the ground, or
    None where the ground decides (physics).  ``full_range``: the largest hip position
    (the leg traces' scale), or None.
    """

    names: tuple[str, ...]
    groups: tuple[tuple[str, ...], ...] = ()
    lift_pulse: int = 1
    leg_range: tuple[int, int] | None = None
    full_range: int | None = None

    def __post_init__(self) -> None:
        """Check that every group names legs of ``names`` and that ``lift_pulse`` is 0 or 1 (7.3)."""
        unknown = sorted({leg for group in self.groups for leg in group} - set(self.names))
        if unknown:
            groups = [list(g) for g in self.groups]
            raise ValueError(f"groups {groups} name legs {unknown} not among {list(self.names)}")
        if self.lift_pulse not in (0, 1):
            raise ValueError(f"lift_pulse={self.lift_pulse}: expected 1 (a fired output lifts) or 0 (a silent one)")
