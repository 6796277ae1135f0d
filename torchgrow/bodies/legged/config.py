"""The legged body's config as data, checked: legs, gaits and actuator models (thesis 5.4, 6.3, 7.3).

A legged body (``body.py``) is its legs (names), its gait (groups of legs
that move in phase, the groups in anti-phase) and its actuator model (the hip's
positions and ground-contact range, 5.4).  The known ones are the tables here;
a new leg count or gait is a config entry.  Each checker raises the
``ValueError`` that names the setting and what it expects.
"""

from __future__ import annotations

from dataclasses import dataclass

from torchgrow.bodies.legged.episode import SENSORS


@dataclass(frozen=True)
class Actuator:
    """A hip joint: positions 0..``positions`` and the ground-contact range (5.4)."""

    positions: int
    contact: tuple[int, int]

    def __post_init__(self) -> None:
        lo, hi = self.contact
        if not 0 <= lo < hi <= self.positions:
            raise ValueError(f"ground contact {self.contact} must satisfy 0 <= lo < hi <= {self.positions}")


ACTUATORS: dict[tuple[int, int], Actuator] = {
    (50, 1): Actuator(positions=50, contact=(10, 40)),
    (180, 1): Actuator(positions=180, contact=(45, 135)),
    (180, 2): Actuator(positions=180, contact=(63, 117)),
}

LEGS = {2: ("left", "right"), 4: ("FL", "FR", "RL", "RR")}
GAITS: dict[str, tuple[tuple[str, ...], ...]] = {
    "walk": (("left",), ("right",)),
    "jump": (("left", "right"),),
    "trot": (("FL", "RR"), ("FR", "RL")),
    "pronk": (("FL", "FR", "RL", "RR"),),
    "hop": (("leg",),),
}

Groups = tuple[tuple[str, ...], ...]


def leg_names(legs: list[str] | tuple[str, ...] | int) -> tuple[str, ...]:
    """The body's distinct leg names: given, or the known names of a leg count (5.4, 6.3)."""
    if isinstance(legs, int):
        if legs not in LEGS:
            raise ValueError(f"legs={legs}: name the legs for a body of {legs} legs (known counts: 2, 4)")
        legs = LEGS[legs]
    names = tuple(str(leg) for leg in legs)
    if len(set(names)) != len(names) or not names:
        raise ValueError(f"legs={list(names)}: expected distinct leg names")
    return names


def gait_groups(gait: str | list[list[str]], legs: tuple[str, ...]) -> tuple[str, Groups]:
    """``(gait name, groups)`` of a named gait or a list of leg groups, each leg in one group (5.4, 6.3)."""
    if isinstance(gait, str):
        if gait not in GAITS:
            raise ValueError(f"unknown gait {gait!r}; expected one of: {', '.join(GAITS)} or a list of leg groups")
        name, groups = gait, GAITS[gait]
    else:
        name, groups = "custom", tuple(tuple(g) for g in gait)
    flat = [leg for g in groups for leg in g]
    if sorted(flat) != sorted(legs):
        raise ValueError(
            f"gait {name!r} groups {[list(g) for g in groups]} must use each of the legs {list(legs)} exactly once"
        )
    return name, groups


def actuator_model(actuator: int, range_: int, dof: int, lift_pulse: int) -> Actuator:
    """The actuator model ``actuator``, ``range`` (5.4), checked with ``dof`` and ``lift_pulse`` (7.3)."""
    if (actuator, range_) not in ACTUATORS:
        known = ", ".join(f"actuator={a} range={r}" for a, r in ACTUATORS)
        raise ValueError(f"unknown actuator model actuator={actuator} range={range_}; expected one of: {known}")
    if dof not in (1, 2):
        raise ValueError(f"dof={dof}: expected 1 (active hip, passive knee) or 2 (active hip and lift)")
    if lift_pulse not in (0, 1):
        raise ValueError(
            f"lift_pulse={lift_pulse}: expected 1 (a +1 pulse lifts the foot, the biped of 7.3) "
            "or 0 (a zero pulse lifts it, the quadruped of 7.3)"
        )
    return ACTUATORS[(actuator, range_)]


def sensor_names(sensors: list[str] | tuple[str, ...]) -> tuple[str, ...]:
    """The body's distinct sensor names (``legged_episode.SENSORS``), or none: open loop as in the thesis."""
    names = tuple(str(x) for x in sensors)
    if any(x not in SENSORS for x in names) or len(set(names)) != len(names):
        raise ValueError(f"sensors={list(names)}: expected distinct names from {', '.join(SENSORS)}, or none")
    return names


def check_max_fitness(max_fitness: float | None, gait_name: str, groups: Groups) -> None:
    """A given ``max_fitness`` is >= 0; without one the gait must have 1 or 2 equal groups (its exact maximum)."""
    if max_fitness is not None and max_fitness < 0:
        raise ValueError(f"max_fitness={max_fitness}: must be >= 0")
    if max_fitness is None and (len(groups) > 2 or len({len(g) for g in groups}) > 1):
        raise ValueError(
            f"gait {gait_name!r} has {len(groups)} groups of sizes "
            f"{[len(g) for g in groups]}: give its max_fitness in the config (the exact maximum "
            "is computed for 1 or 2 groups of equal size)"
        )
