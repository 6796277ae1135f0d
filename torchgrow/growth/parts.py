"""Earlier stages' frozen networks as the parts a body is built on (thesis 8.3: system integration).

A body that names ``parts`` (the integration body, ``bodies/integration.py``)
receives each network as a ``bodies.base.Part``: its shape, its record, and
``play``, which runs it with the engine.  This module makes the parts, so the
bodies import neither the engine nor the network file format; it also registers
the ``integration`` body, whose ``networks`` setting (network files, their dicts
or networks) it turns into parts.
"""

from __future__ import annotations

import json
from dataclasses import replace
from pathlib import Path
from typing import Any

import torch

from torchgrow.bodies.base import Body, Curriculum, Part
from torchgrow.bodies.integration import IntegrationBody, IntegrationParams
from torchgrow.bodies.registry import register_body
from torchgrow.engine import network_candidates, run_network, simulate_network
from torchgrow.network.file import load_network, network_from_dict, network_to_dict
from torchgrow.network.modular import ModularNetwork


def as_part(network: ModularNetwork) -> Part:
    """``network`` as a part: played on a body (its one simulation's positions) or free running (its outputs)."""

    def play(body: Body | None, steps: int) -> torch.Tensor:
        if body is not None:
            return simulate_network(network, body, steps=steps).positions[:, 0]
        return run_network(network_candidates(network), network.model, steps, None)[:, 0][:, network.outputs] > 0.5

    return Part(network, network.n_sensors, len(network.outputs), play, network_to_dict(network))


def part_of(value: Any, name: str) -> Part:
    """A part from a network file, a network dict, a network or a part (``networks.<name>`` of a body)."""
    if isinstance(value, Part):
        return value
    if isinstance(value, ModularNetwork):
        return as_part(value)
    if isinstance(value, (str, Path)):
        return as_part(load_network(value)[0])
    if isinstance(value, dict):
        return as_part(network_from_dict(json.loads(json.dumps(value)), source=f"integration network {name!r}"))
    raise ValueError(f"networks.{name}={value!r}: expected a network file, a network dict or a network")


def bind_parts(body: Curriculum, networks: dict[str, ModularNetwork]) -> None:
    """Build ``body`` on the networks of earlier stages (stage name -> network), as its stage starts (8.3)."""
    body.bind({k: as_part(v) for k, v in networks.items()})


def integration_body(params: IntegrationParams) -> IntegrationBody:
    """``body=integration`` (8.3) of ``params``, its ``networks`` (files, dicts, networks by stage name) made parts."""
    if params.networks is None:
        return IntegrationBody(params)
    return IntegrationBody(replace(params, networks={k: part_of(v, k) for k, v in params.networks.items()}))


register_body("integration", integration_body, IntegrationParams, replace=True)
