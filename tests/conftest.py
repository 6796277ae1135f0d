"""Shared fixtures: small seeded settings for fast growth runs."""

from __future__ import annotations

import pytest
import torch
from omegaconf import OmegaConf

from torchgrow.config import validate

torch.set_num_threads(min(2, torch.get_num_threads()))


def tiny_config(**over) -> dict:
    """A composed config with a tiny budget (a few generations of a small population)."""
    cfg = {
        "body": {"name": "biped", "actuator": 180, "steps": 500},
        "neuron": {"name": "sadm"},
        "placement": {"name": "free"},
        "es": {"mu": 10, "lam": 40},
        "growth": {"module_sizes": [2, 2], "generations": 3},
        "seed": 0,
        "device": "cpu",
        "quiet": True,
    }
    for key, value in over.items():
        node = cfg
        *path, last = key.split(".")
        for p in path:
            node = node[p]
        node[last] = value
    return cfg


@pytest.fixture
def tiny_settings():
    """Validated settings of ``tiny_config`` (a factory taking dotted overrides)."""

    def make(**over):
        return validate(OmegaConf.create(tiny_config(**over)))

    return make
