"""The fixed-topology network of the baselines: one module of N neurons on an empty network (thesis 6.5).

McMinn's controllers (6.5) are fixed, fully recurrent networks whose weights and
neuron parameters are all evolved at once.  In torchgrow's terms that is the
*first* module of an empty ``ModularNetwork``: ``GenomeSpec`` then permits every
connection among its N neurons (and from every sensor), its first
``n_actuators`` neurons drive the actuators, and its genome holds every neuron
parameter, every weight and one status gene per connection.
"""

from __future__ import annotations

from torchgrow.baselines.task import Task
from torchgrow.evolve.genome import GenomeSpec
from torchgrow.network.modular import ModularNetwork


def fixed_spec(task: Task, n: int) -> GenomeSpec:
    """The gene layout of a fixed, fully recurrent network of ``n`` neurons for ``task`` (6.5)."""
    settings = task.settings
    body = settings.body
    if n < body.n_actuators:
        need = body.n_actuators
        raise ValueError(f"a fixed network for {task.name} needs >= {need} neurons (one per actuator), got {n}")
    network = ModularNetwork(neuron=settings.neuron.name, n_sensors=body.n_sensors)
    return GenomeSpec(network, settings.placement, n, body.n_actuators).with_init(settings.init_ranges)


def twice_the_legs(task: Task) -> int:
    """Golubitsky's 2 x n processing units for n legs (joints, with more DOF per leg), as McMinn used (6.5)."""
    return 2 * task.body.n_actuators
