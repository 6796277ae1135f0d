"""The modular network (thesis 5.2-5.3, 6.2): its neurons, modules, placement, file format and tables.

* ``neurons``: the spiking neuron models (SADM, MMM, MP) and their parameters;
* ``module``: ``GrowthModule``, one module's masked recurrent weights and buffers;
* ``modular``: ``ModularNetwork``, the frozen modules and the newest;
* ``placement``: where a new module may connect (free, rear, front);
* ``file``: the network file (``save_network``, ``load_network``);
* ``tables``: the thesis' module, parameter and connection tables, and a graph export.
"""

from torchgrow.network.file import NetworkFileError, load_network, save_network
from torchgrow.network.modular import ModularNetwork
from torchgrow.network.module import GrowthModule
from torchgrow.network.neurons import NEURONS, NeuronModel, get_neuron
from torchgrow.network.placement import PLACEMENTS, Placement

__all__ = [
    "NEURONS",
    "PLACEMENTS",
    "GrowthModule",
    "ModularNetwork",
    "NetworkFileError",
    "NeuronModel",
    "Placement",
    "get_neuron",
    "load_network",
    "save_network",
]
