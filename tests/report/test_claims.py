"""One table of the thesis' claims (torchgrow/report/claims.py) that the page, the tests and the configs agree on."""

from __future__ import annotations

import re
from pathlib import Path

import pytest

from torchgrow.report.claims import CLAIMS, COMMAND_LINE, Claim, claim
from torchgrow.report.gaits import gait_section
from torchgrow.report.modules import module_table

EXPERIMENTS = Path(__file__).resolve().parents[2] / "conf" / "experiment"
CONFIGS = sorted(p.stem for p in EXPERIMENTS.glob("*.yaml"))
THESIS_CONFIGS = [n for n in CONFIGS if not n.startswith(("mujoco_", "gym_"))]  # physics, Gymnasium: no claim


def header_comment(name: str) -> str:
    """The comment lines at the top of ``conf/experiment/<name>.yaml``, joined (``# @package`` left out)."""
    lines = []
    for line in (EXPERIMENTS / f"{name}.yaml").read_text().splitlines():
        if not line.startswith("#"):
            break
        if not line.startswith("# @package"):
            lines.append(line.lstrip("#").strip())
    return " ".join(lines)


def states(text: str, number: str) -> bool:
    """Whether ``text`` states ``number`` ("440", "2:2:3", "7 neurons") whole, not as part of a longer one."""
    return re.search(rf"(?<![\w.+-])(?<!\d[,:]){re.escape(number)}(?!\w|[.,:]\d)", text) is not None


def test_states_matches_whole_numbers_only():
    assert states("modules 2:2:3 (thesis: 261, 350, 440).", "440") and states("x 2:2:3, y", "2:2:3")
    assert not states("2:2:3:2:1", "2:2:3:2") and not states("4400", "440") and not states("14.25", "25")
    assert not states("1,997", "997") and states("7 neurons)", "7 neurons") and not states("17 neurons", "7 neurons")


@pytest.mark.parametrize("name", THESIS_CONFIGS)
def test_every_thesis_experiment_config_has_a_claim(name):
    assert isinstance(claim(name), Claim), f"conf/experiment/{name}.yaml has no entry in torchgrow.report.claims"


def test_every_claim_names_an_experiment_config_or_a_command_line_run():
    assert set(CLAIMS) - set(CONFIGS) == COMMAND_LINE


@pytest.mark.parametrize("name", [n for n in THESIS_CONFIGS if n in CLAIMS])
def test_the_config_comment_states_the_claims_numbers(name):
    comment = header_comment(name)
    missing = [n for n in CLAIMS[name].numbers if not states(comment, n)]
    assert not missing, f"conf/experiment/{name}.yaml's header comment does not state {missing}: {comment!r}"


@pytest.mark.parametrize("name", sorted(CLAIMS))
def test_the_page_words_state_every_figure_of_the_claim(name):
    found = CLAIMS[name]
    missing = [n for n in found.figures if not states(found.text, n)]
    assert not missing, f"{name}: the page's claim {found.text!r} does not state {missing}"
    assert found.where and found.text and not found.text.endswith(".")  # the page adds the full stop


def test_numbers_gather_figures_module_fitness_and_an_absolute_target():
    assert CLAIMS["biped_walk_mmm_2"].numbers == ("358", "389", "396", "394")
    assert "450" in CLAIMS["placement_rear_then_front"].numbers  # a figure, though its target is a share
    assert CLAIMS["biped_walk_stride"].numbers == ()


def test_required_scales_a_figure_to_our_maximum_only_where_the_thesis_maximum_differed():
    assert CLAIMS["biped_walk_mmm_1"].required(417.0) == 377.0
    assert CLAIMS["placement_rear_then_front"].required(436.0) == pytest.approx(450 * 436 / 480)
    assert CLAIMS["biped_walk_front"].required(480.0) is None
    assert CLAIMS["vision_sadm"].stalls == 1 and CLAIMS["vision"].every_stage


def test_the_module_table_reads_the_claims_figures():
    runs = [{"module_fitness": [350.0, 389.0, 390.0, 391.0]}]
    rows = [line for line in module_table("biped_walk_mmm_2", runs) if line[:3] in {"| 1", "| 3"}]
    assert rows == ["| 1 | 350 (350-350) | 1 | 358 |", "| 3 | 390 (390-390) | 1 | 394 |"]


def test_the_gait_table_stands_beside_the_thesis_table_2():
    rows = [("2", {"walk": 880.0, "jump": 750.0}), ("2:4", {"walk": 990.0, "jump": 1000.0})]
    lines = gait_section("integration", {"_dir": Path("."), "seed": 3}, rows)
    assert lines[2] == "| modules | walk | jump | total | thesis (walk, jump, total) |"
    assert lines[4:6] == ["| 2 | 880 | 750 | 1630 | 882, 755, 1637 |", "| 2:4 | 990 | 1000 | 1990 | 910, 840, 1750 |"]
    assert gait_section("dual_gait", {"_dir": Path("."), "seed": 0}, rows)[2] == "| modules | walk | jump | total |"
