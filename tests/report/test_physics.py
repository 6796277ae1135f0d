"""The generated physics tables: every run listed, medians, stages, and the page block kept in place."""

from __future__ import annotations

import json
from pathlib import Path

from torchgrow.report.physics import BEGIN, END, load_runs, physics_block, replace_block, run_table


def _summary(seed: int, best: float, stages: list[float] | None = None, strides: bool = True) -> dict:
    return {
        "seed": seed,
        "best_fitness": best,
        "module_fitness": [best / 2, best],
        "neurons": 6,
        "generations": 80,
        "evaluations": 11200,
        "wall_s": 120.0 + seed,
        "stages": [{"name": f"s{k}", "best_fitness": b} for k, b in enumerate(stages or [best])],
        "gait": {
            "speed_m_s": best / 5,
            "flipped": seed == 1,
            "strokes": {"FL": 4, "FR": 3},
            "mean_stroke": 40.0,
            "strides": strides,
        },
    }


def test_every_run_is_a_row_with_the_median_and_stage_gain(tmp_path: Path) -> None:
    for seed, best in ((0, 0.5), (1, 0.9), (2, 0.7)):
        run = tmp_path / f"mujoco_trot_2dof_s{seed}"
        run.mkdir()
        (run / "summary.json").write_text(json.dumps(_summary(seed, best, [best / 2, best], strides=seed != 2)))
    runs = load_runs(tmp_path, "mujoco_trot_2dof")
    assert [r["seed"] for r in runs] == [0, 1, 2]
    text = "\n".join(run_table("mujoco_trot_2dof", runs))
    assert text.count("\n| ") == 4  # header + 3 runs (the rule line starts with |---)
    assert "Median 0.700 m (0.500-0.900)" in text and "2 of 3 best gaits stride, 1 flipped" in text
    assert "median +100%" in text and "0.250 -> 0.500" in text


def test_the_block_is_replaced_in_place_and_can_be_read_back(tmp_path: Path) -> None:
    page = tmp_path / "page.md"
    page.write_text("# Title\n\nintro\n")
    replace_block(page, ["one"])
    replace_block(page, ["two", "lines"])
    text = page.read_text()
    assert text.count(BEGIN) == 1 and text.count(END) == 1 and "one" not in text
    assert text.startswith("# Title\n\nintro\n") and physics_block(text) == ["two", "lines"]
    assert physics_block("no block") is None


def test_equal_evaluations_reads_each_method_at_growths_spend(tmp_path: Path) -> None:
    from torchgrow.report.physics import equal_evaluations

    rows = [
        "method,seed,evaluations,best_fitness",
        "grow,0,100,0.2",
        "grow,0,200,0.4",
        "cpg,0,150,0.3",
        "cpg,0,250,0.9",
        "fixed_es,0,300,1.0",
    ]
    path = tmp_path / "curves.csv"
    path.write_text("\n".join(rows) + "\n")
    lines = equal_evaluations(path)
    assert lines[0] == "| seed | grow evaluations | grow (m) | cpg (m) | fixed_es (m) |"
    assert lines[2] == "| 0 | 200 | 0.400 | 0.300 | - |"  # cpg's 0.9 came after 200 evaluations


def _csv(path: Path, header: str, rows: list[str]) -> Path:
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text("\n".join([header, *rows]) + "\n")
    return path


def test_comparisons_run_apart_combine_with_a_rerun_method_replacing_its_rows(tmp_path):
    from torchgrow.report.physics import combined_table, equal_evaluations

    head = "task,method,seed,budget,evaluations,generations,best_fitness,max_fitness"
    first = _csv(tmp_path / "a" / "compare.csv", head, ["t,grow,0,100,90,1,0.5,n/a", "t,peer,0,100,100,1,0.85,n/a"])
    again = _csv(tmp_path / "b" / "compare.csv", head, ["t,grow,0,100,100,1,0.9,n/a", "t,grow,1,100,80,1,0.7,n/a"])
    table = combined_table([first, again])
    assert table[2] == "| peer | 1 | 0.850 (0.850-0.850) | 0: 0.850 | 100 |" and len(table) == 4  # best first
    assert table[3] == "| grow | 2 | 0.800 (0.700-0.900) | 0: 0.900, 1: 0.700 | 90 |"  # b's seed 0 replaced a's
    curve = "method,seed,evaluations,best_fitness"
    a = _csv(tmp_path / "a" / "curves.csv", curve, ["grow,0,50,0.1", "peer,0,40,0.6", "peer,0,100,0.8"])
    b = _csv(tmp_path / "b" / "curves.csv", curve, ["grow,0,60,0.9"])
    rows = equal_evaluations([a, b])
    assert rows[2] == "| 0 | 60 | 0.900 | 0.600 |"  # the peer's best within growth's 60 evaluations of b


def test_each_run_shows_its_share_of_the_ceiling_and_a_rough_run_its_held_out_distances() -> None:
    runs = []
    for seed, best in ((0, 0.6), (1, 0.9)):
        run = _summary(seed, best)
        run["gait"] |= {"ceiling_m": 1.2, "distance_m": best / 2, "terrain_distances_m": [best / 4, best]}
        runs.append(run)
    text = "\n".join(run_table("mujoco_trot_rough", runs))
    assert "| 0 | 0.600 | 0.120 | 50% | 0.300 (0.150-0.600) |" in text
    assert "| 1 | 0.900 | 0.180 | 75% | 0.450 (0.225-0.900) |" in text
    assert "Kinematic ceiling 1.200 m" in text and "median 0.375 m" in text


def test_the_combined_table_gives_each_median_as_a_share_of_the_ceiling(tmp_path: Path) -> None:
    from torchgrow.report.physics import combined_table

    head = "task,method,seed,budget,evaluations,generations,best_fitness,max_fitness"
    rows = [head, "t,grow,0,10,10,1,2.0,n/a", "t,grow,1,10,10,1,3.0,n/a", "t,cpg,0,10,10,1,1.0,n/a"]
    (tmp_path / "compare.csv").write_text("\n".join(rows) + "\n")
    text = "\n".join(combined_table([tmp_path / "compare.csv"], ceiling=5.0))
    assert "| grow | 2 | 2.500 (2.000-3.000) | 50% |" in text and "| cpg | 1 | 1.000 (1.000-1.000) | 20% |" in text


def test_the_combined_table_ranks_a_held_out_task_by_its_held_out_scores(tmp_path: Path) -> None:
    from torchgrow.report.physics import combined_table

    head = "task,method,seed,budget,evaluations,generations,best_fitness,max_fitness,held_out"
    rows = [head, "t,grow,0,10,10,1,0.9,n/a,0.5", "t,cpg,0,10,10,1,0.8,n/a,0.6"]
    (tmp_path / "compare.csv").write_text("\n".join(rows) + "\n")
    table = combined_table([tmp_path / "compare.csv"], ceiling=1.0)
    assert table[0].startswith("| method | seeds | final: held-out (m), median (range) |")
    assert table[2] == "| cpg | 1 | 0.600 (0.600-0.600) | 60% | 0: 0.600 | 10 |"  # drawn best 0.8 unused
    assert table[3] == "| grow | 1 | 0.500 (0.500-0.500) | 50% | 0: 0.500 | 10 |"
