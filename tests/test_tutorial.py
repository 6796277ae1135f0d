"""docs/tutorial.md runs as written: its Python blocks are executed in order, in one namespace."""

from __future__ import annotations

import re
from pathlib import Path

import pytest

import torchgrow

TUTORIAL = Path(__file__).resolve().parents[1] / "docs" / "tutorial.md"


@pytest.fixture
def namespace(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    bodies = dict(torchgrow.BODIES)
    yield {"__name__": "tutorial"}
    torchgrow.BODIES.clear()  # the tutorial registers its body: leave the registry as it was
    torchgrow.BODIES.update(bodies)


def test_tutorial_code_blocks_run_and_grow_a_controller_for_the_new_body(namespace, tmp_path, capsys):
    blocks = re.findall(r"```python\n(.*?)```", TUTORIAL.read_text(), re.S)
    assert len(blocks) >= 4
    for k, block in enumerate(blocks):
        exec(compile(block, f"{TUTORIAL.name}, block {k + 1}", "exec"), namespace)
    assert torchgrow.BODIES["hopper"] is namespace["Hopper"]
    result = namespace["result"]
    fitness = [m.best_fitness for m in result.modules]
    assert 0 < result.best_fitness <= result.max_fitness == 102 and fitness == sorted(fitness)
    printed = capsys.readouterr().out
    assert "module 1: 2 neurons" in printed and "Table 2  Evolved connections" in printed
    for name in ("hopper.json", "hopper_legs.png", "hopper_graph.png"):
        assert (tmp_path / name).stat().st_size > 1000, name
    assert list((tmp_path / "tb" / "hopper").glob("events.out.tfevents.*"))
