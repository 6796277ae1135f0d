"""torchgrow: incremental modular growth of spiking neural controllers on PyTorch.

Implements the method of "The Evolution of Modular Artificial Neural Networks"
(chapters 5-8): modules of recurrent spiking neurons are added one at a time,
only the newest evolved by a (mu + lambda) ES, earlier ones frozen.
"""

from torchgrow.bodies import BODIES, Biped, Body, BodySpec, make_body, register_body
from torchgrow.config.validation import ConfigError, Settings, Stage, validate
from torchgrow.engine import FitnessError, evaluate, simulate, simulate_network
from torchgrow.evolve.es import ESState, MuPlusLambda
from torchgrow.evolve.genome import GenomeSpec, Population
from torchgrow.growth import GrowthObserver, GrowthState, Hooks, grow_network
from torchgrow.network.file import NetworkFileError, load_network, save_network
from torchgrow.network.modular import ModularNetwork
from torchgrow.network.module import GrowthModule
from torchgrow.network.neurons import NEURONS, get_neuron
from torchgrow.network.placement import PLACEMENTS, Placement
from torchgrow.run.runner import grow

__version__ = "0.1.0"

__all__ = [
    "BODIES",
    "NEURONS",
    "PLACEMENTS",
    "Biped",
    "Body",
    "BodySpec",
    "ConfigError",
    "ESState",
    "FitnessError",
    "GenomeSpec",
    "GrowthModule",
    "GrowthObserver",
    "GrowthState",
    "Hooks",
    "ModularNetwork",
    "MuPlusLambda",
    "NetworkFileError",
    "Placement",
    "Population",
    "Settings",
    "Stage",
    "evaluate",
    "get_neuron",
    "grow",
    "grow_network",
    "load_network",
    "make_body",
    "register_body",
    "save_network",
    "simulate",
    "simulate_network",
    "validate",
]
