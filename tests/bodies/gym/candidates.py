"""The same random candidates scored on a gym body, for tests that compare two vectorizations."""

from __future__ import annotations

import torch

from torchgrow.bodies import make_body
from torchgrow.engine import simulate
from torchgrow.evolve.es import MuPlusLambda
from torchgrow.evolve.genome import GenomeSpec
from torchgrow.network.modular import ModularNetwork
from torchgrow.network.placement import Placement


def scores(env_id: str, mode: str, neurons: int = 0, **settings) -> tuple[torch.Tensor, torch.Tensor]:
    """Returns and lengths of the same 6 random candidates (one module of ``neurons``, default a neuron per
    actuator and one more) in ``mode``."""
    body = make_body("gym", env_id=env_id, vectorization=mode, **settings)
    g = torch.Generator().manual_seed(3)
    net = ModularNetwork(neuron="sadm", n_sensors=body.n_sensors)
    spec = GenomeSpec(net, Placement("free"), neurons or body.n_actuators + 1, body.n_actuators)
    pop = MuPlusLambda(mu=1, lam=5, status_init_p=0.5).init(spec, g, torch.device("cpu"))
    sim = simulate(spec.decode(pop), spec.model, body)
    return sim.fitness, sim.extras["length"]
