"""docs/tutorial.md runs as written: its Python blocks are executed in order, in one namespace."""

from __future__ import annotations

import re
from pathlib import Path

import pytest

from torchgrow.bodies import registry

TUTORIAL = Path(__file__).resolve().parents[2] / "docs" / "tutorial.md"


def _shown_output() -> list[str]:
    """The output block the tutorial shows after its growth run (the first plain fenced block)."""
    block = re.search(r"\n```\n(module 1:.*?)```", TUTORIAL.read_text(), re.S)
    assert block is not None, "docs/tutorial.md shows no growth output"
    return block.group(1).strip().splitlines()


def _growth_lines(printed: str) -> list[str]:
    """The printed module lines and the final best line of the tutorial's growth run."""
    lines = printed.splitlines()
    end = next(k for k, line in enumerate(lines) if line.startswith("best "))
    return [line for line in lines[: end + 1] if line.startswith(("module ", "best "))]


def _timeless(lines: list[str]) -> list[str]:
    """Lines with their wall times (``0.4 s``) masked: only they vary from machine to machine."""
    return [re.sub(r"\d+\.\d s$", "_ s", line) for line in lines]


@pytest.fixture
def namespace(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    monkeypatch.setattr(registry, "BODIES", dict(registry.BODIES))  # the tutorial registers its body:
    monkeypatch.setattr(registry, "PARAMS", dict(registry.PARAMS))  # leave the registry as it was
    yield {"__name__": "tutorial"}


def test_tutorial_code_blocks_run_and_grow_a_controller_for_the_new_body(namespace, tmp_path, capsys):
    blocks = re.findall(r"```python\n(.*?)```", TUTORIAL.read_text(), re.S)
    assert len(blocks) >= 4
    for k, block in enumerate(blocks):
        exec(compile(block, f"{TUTORIAL.name}, block {k + 1}", "exec", dont_inherit=True), namespace)
    assert registry.BODIES["hopper"] is namespace["Hopper"] and registry.PARAMS["hopper"] is namespace["HopperParams"]
    result = namespace["result"]
    fitness = [m.best_fitness for m in result.modules]
    assert 0 < result.best_fitness <= result.max_fitness == 102 and fitness == sorted(fitness)
    printed = capsys.readouterr().out
    assert "Table 2  Evolved connections" in printed
    assert _timeless(_growth_lines(printed)) == _timeless(_shown_output()), "the tutorial shows what torch prints"
    for name in ("hopper.json", "hopper_legs.png", "hopper_graph.png"):
        assert (tmp_path / name).stat().st_size > 1000, name
    assert list((tmp_path / "tb" / "hopper").glob("events.out.tfevents.*"))
