"""Evolving the newest module (thesis 5.3, 5.6): its genome and the (mu + lambda) evolution strategy.

* ``genome``: ``GenomeSpec`` (the genes of one module on its network), ``Population``, ``Candidates``;
* ``es``: ``MuPlusLambda`` and its ``ESState``.
"""

from torchgrow.evolve.es import ESState, MuPlusLambda
from torchgrow.evolve.genome import Candidates, GenomeSpec, Population

__all__ = ["Candidates", "ESState", "GenomeSpec", "MuPlusLambda", "Population"]
