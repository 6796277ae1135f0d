"""The thesis' claims, one table read by the results page, the reproduction tests and the config comments.

``CLAIMS`` maps an experiment (a config name in ``conf/experiment/``, or an
experiment grown from the command line, ``COMMAND_LINE``) to what the thesis
reports for it: the section and figures (``where``), the claim in words as the
results page states it (``text``), the figures that the claim and the config's
header comment must both state (``figures``), the fitness after each module
(``modules``), the final fitness a reproduction must reach (``target``),
per-gait fitness per module (``gaits``, 8.3's Table 2), the stage where the
thesis' search stalled (``stalls``), and what a fixed network needed for the
baseline comparison (``baseline``, 6.5, 8.2).
"""

from __future__ import annotations

from dataclasses import dataclass, field


@dataclass(frozen=True)
class Claim:
    """What the thesis reports for one experiment (its section, words and numbers)."""

    where: str
    text: str
    figures: tuple[str, ...] = ()
    modules: dict[int, float] = field(default_factory=dict)
    target: float | None = None
    thesis_max: float | None = None
    gaits: tuple[tuple[int, int, int], ...] = ()
    every_stage: bool = False
    stalls: int | None = None
    baseline: str = ""

    @property
    def numbers(self) -> tuple[str, ...]:
        """Every number the config comment must state: the figures, module fitnesses and an absolute target."""
        extra = [f"{v:g}" for v in self.modules.values()]
        if self.target is not None and self.thesis_max is None:
            extra.append(f"{self.target:g}")
        return tuple(dict.fromkeys([*self.figures, *extra]))

    def required(self, top: float) -> float | None:
        """The final best a reproduction must reach on a body of maximum ``top``: the thesis' figure, scaled
        to ``top`` where the thesis' maximum (``thesis_max``) differed; None without a figure."""
        if self.target is None:
            return None
        return self.target * top / self.thesis_max if self.thesis_max else self.target


COMMAND_LINE = {"legged_hexapod"}
"""Experiments on the results page grown from the command line (docs/strides.md), with no config file."""

_JUMP = "the jump of C.2 grew 2:2:2, 6 neurons"
_PRONK = "the pronk of C.2 grew 4:1:1:1, 7 neurons"
_PASTE = 'copy and paste "may be useful" for a {} (no figure); {}'

CLAIMS: dict[str, Claim] = {
    "biped_walk": Claim(
        "6.2, Fig. 6-10",
        "261, 350, 440 after 2, 2:2, 2:2:3; 7 neurons, < 100 generations",
        ("261", "350", "440", "2:2:3", "7 neurons", "100 generations"),
        modules={1: 261, 2: 350, 3: 440},
        target=440.0,
        baseline="6.2, 6.5: growth walked in under 100 generations; McMinn's fixed network needed 1000",
    ),
    "biped_walk_mmm_1": Claim(
        "6.2, Figs. 6-1 to 6-3",
        "MMM, knee-lock reset, 2 then modules of 1: 341 after module 1, 373 after module 3, 377 with six modules "
        '(of its maximum 430, "14.25 complete strides"); legs between 0 and 40',
        ("341", "373", "377", "430", "14.25"),
        modules={1: 341, 3: 373, 6: 377},
        target=377.0,
    ),
    "biped_walk_mmm_2": Claim(
        "6.2, Fig. 6-4",
        "MMM, knee-lock reset, modules of 2: 358 after module 1, 389 after module 2, then +5, +2: 396 at most",
        ("358", "389", "396"),
        modules={1: 358, 2: 389, 3: 394, 4: 396},
        target=396.0,
    ),
    "biped_walk_stride": Claim("beyond 6.2", "no figure: the thesis' SADM walk (biped_walk) under the knee-lock reset"),
    "quadruped_trot_stride": Claim(
        "beyond 6.3", "no figure: the thesis' trot (quadruped_trot) under the knee-lock reset"
    ),
    "biped_2dof_stride": Claim("beyond 7.3", "no figure: the 2-DOF deconstraint (biped_2dof) under the stride rules"),
    "legged_hexapod": Claim(
        "beyond 6.3",
        "no figure: `body=legged` (a hexapod, tripod gait) grown from the command line with the plan of "
        "docs/strides.md, the thesis' rule, hearing its hips",
    ),
    "biped_walk_full": Claim("6.2, Figs. 6-6, 6-7", "fully connected growth slows or stops; fitness fell with modules"),
    "biped_walk_front": Claim(
        "6.4, Fig. 6-16",
        "240, 450, 480 (the maximum) after 2, 2:2, 2:2:2; 6 neurons",
        ("240", "450", "480", "2:2:2", "6 neurons"),
        modules={1: 240, 2: 450, 3: 480},
    ),
    "placement_rear_then_front": Claim(
        "6.4, Figs. 6-17, 6-18",
        "rear 2:2:4, then front 2:5: 450 of 480; 15 neurons",
        ("2:2:4", "2:5", "450", "480", "15 neurons"),
        target=450.0,
        thesis_max=480.0,
    ),
    "biped_2dof": Claim(
        "7.3, C.3", "2:2:3, then 2:1:1 (2:2:3:2:1 shown); 11 neurons", ("2:2:3", "2:1:1", "11 neurons")
    ),
    "quadruped_trot": Claim(
        "6.3, Fig. 6-13, C.1",
        "5:3:2:4:4:5, 23 neurons, maximum after 104 generations",
        ("5:3:2:4:4:5", "23 neurons", "104 generations"),
        baseline="6.3, 6.5: growth trotted at the maximum after 104 generations; McMinn's needed 1500",
    ),
    "quadruped_trot_2dof": Claim(
        "7.3, C.4", "+ 4:3:2:1:2: 35 neurons in 11 modules", ("4:3:2:1:2", "35 neurons", "11 modules")
    ),
    "biped_jump": Claim("C.2", "2:2:2, 6 neurons", ("2:2:2", "6 neurons")),
    "quadruped_pronk": Claim("C.2", "4:1:1:1, 7 neurons", ("4:1:1:1", "7 neurons")),
    "biped_jump_paste": Claim("7.4 on C.2", _PASTE.format("jump", _JUMP), ("2:2:2", "6 neurons")),
    "quadruped_pronk_paste": Claim("7.4 on C.2", _PASTE.format("pronk", _PRONK), ("4:1:1:1", "7 neurons")),
    "vision_sadm": Claim(
        "8.2, Figs. 8-3 to 8-5",
        "SADM, free placement: 1x1 mastered with 4:2 (20 of 20); 3x3 reached 20 of 40 with 4:3 (go right, go left) "
        "and stalled there through modules of 2, 3, 4 and 5 neurons",
        ("4:2", "20 of 20", "20 of 40", "4:3"),
        stalls=1,
    ),
    "vision_sadm_drift": Claim(
        "8.2, Figs. 8-3 to 8-5",
        "the thesis' SADM run (vision_sadm) stalled at 20 of 40 in 3x3; this one changes only the search "
        "(sigma 0.5, neutral drift)",
        ("20 of 40",),
    ),
    "vision_3x3": Claim(
        "8.2, Fig. 8-8",
        "McCulloch-Pitts neurons, front placement: all 4 patterns with 4 modules of 4",
        ("4 patterns", "4 modules of 4"),
        baseline="8.2: Reddipogu's fixed network (EARL) needed more than 13,000 generations for the patterns",
    ),
    "vision": Claim(
        "8.2, Figs. 8-6 to 8-9",
        "McCulloch-Pitts neurons, front placement: 3x3 mastered (all 4 patterns) with 4 modules of 4 neurons; "
        "stages 1 and 3 mastered",
        ("4 modules of 4 neurons",),
        every_stage=True,
    ),
    "dual_gait": Claim(
        "7.5, Fig. 7-12",
        "a first module of 4 neurons failed to switch gaits, 5 succeeded; 5:3:2:1",
        ("4 neurons", "5:3:2:1"),
    ),
    "copy_paste": Claim(
        "7.4, Fig. 7-10",
        "hop 2:3, then translation modules 2:2:3: 17 neurons (the direct walk needs 7)",
        ("2:3", "2:2:3", "17 neurons"),
    ),
    "integration": Claim(
        "8.3, Figs. 8-11, 8-12, Table 2",
        "interface 2:4:3:5:2 reached 1997 of 2000 (walk 998, jump 999) with 1500 generations per module",
        ("2:4:3:5:2", "1997", "2000", "998", "999", "1500 generations"),
        target=1997.0,
        gaits=((882, 755, 1637), (910, 840, 1750), (903, 900, 1803), (953, 948, 1901), (998, 999, 1997)),
    ),
}


def claim(name: str) -> Claim | None:
    """The thesis' claim for experiment ``name`` (a config name), or None if the table has none."""
    return CLAIMS.get(name)
