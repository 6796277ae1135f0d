"""The (mu + lambda) evolution strategy of thesis 5.3, on explicit tensor state.

The ``mu`` best genomes are the parents; ``lambda`` children are bred from two of them
by uniform crossover (or copied), their real genes mutated by Gaussian noise and clamped
to their bounds, their status genes flipped; parents and children compete for the next
``mu`` places.  ``ties`` says who wins a tie (``elders``, the default, or ``children``).
Neuron parameters and connections are two gene blocks of one genome, bred together.

API: ``init`` draws the first population (the all-connections-off genome first, so
growth never loses fitness), ``tell`` selects, ``ask`` breeds; every random draw comes
from the ``torch.Generator`` passed in.  Rates, ties, defaults: docs/architecture.md.
"""

from __future__ import annotations

from dataclasses import dataclass

import torch

from torchgrow.evolve.genome import GenomeSpec, Population

TIES = ("elders", "children")
"""Who wins a tie in the plus selection: the older genome, or the child."""


@dataclass(frozen=True)
class ESState:
    """The elite after a generation: genomes sorted best first, and their fitness."""

    parents: Population
    fitness: torch.Tensor
    generation: int

    @property
    def best_fitness(self) -> float:
        """Fitness of the best genome so far."""
        return float(self.fitness[0])


@dataclass(frozen=True)
class MuPlusLambda:
    """(mu + lambda) ES with the thesis' operators and defaults (5.3)."""

    mu: int = 100
    lam: int = 600
    crossover_p: float = 0.85
    mutation_p: float = 0.25
    sigma: float = 0.05
    status_flip_p: float = 0.05
    status_init_p: float = 0.2
    ties: str = "elders"

    def __post_init__(self) -> None:
        if self.mu < 1 or self.lam < 1:
            raise ValueError(f"mu and lambda must be >= 1, got mu={self.mu}, lambda={self.lam}")
        for name in ("crossover_p", "mutation_p", "status_flip_p", "status_init_p"):
            v = getattr(self, name)
            if not 0.0 <= v <= 1.0:
                raise ValueError(f"{name} must be in [0, 1], got {v}")
        if not self.sigma >= 0:  # also rejects NaN
            raise ValueError(f"sigma must be >= 0, got {self.sigma}")
        if self.ties not in TIES:
            raise ValueError(f"ties={self.ties!r}: expected one of {', '.join(TIES)}")

    def init(self, spec: GenomeSpec, generator: torch.Generator, device: torch.device) -> Population:
        """The first population of mu + lambda genomes; genome 0 has every connection off."""
        pop = spec.sample(self.mu + self.lam, generator, status_p=self.status_init_p, device=device)
        pop.status[0] = False
        return pop

    def tell(self, state: ESState | None, pop: Population, fitness: torch.Tensor) -> ESState:
        """Select the mu best of the current parents plus ``pop`` (5.3); ``ties`` says who wins a tie."""
        if fitness.shape != (len(pop),):
            raise ValueError(f"fitness has shape {tuple(fitness.shape)}, expected {(len(pop),)}")
        if state is not None:
            older_first = self.ties == "elders"
            pops = [state.parents, pop] if older_first else [pop, state.parents]
            fits = [state.fitness, fitness] if older_first else [fitness, state.fitness]
            pop, fitness = Population.cat(pops), torch.cat(fits)
        order = torch.sort(fitness, descending=True, stable=True).indices[: self.mu]
        generation = 0 if state is None else state.generation + 1
        return ESState(pop.take(order), fitness[order], generation)

    def ask(self, state: ESState, spec: GenomeSpec, generator: torch.Generator) -> Population:
        """Breed lambda children from the elite: crossover, Gaussian mutation, status flips."""
        parents = state.parents
        dev = parents.real.device
        mu = len(parents)
        pick = torch.randint(0, mu, (2, self.lam), generator=generator, device=dev)
        a, b = parents.take(pick[0]), parents.take(pick[1])
        cross = torch.rand(self.lam, 1, generator=generator, device=dev) < self.crossover_p
        real_mask = cross & (torch.rand(a.real.shape, generator=generator, device=dev) < 0.5)
        stat_mask = cross & (torch.rand(a.status.shape, generator=generator, device=dev) < 0.5)
        real = torch.where(real_mask, b.real, a.real)
        status = torch.where(stat_mask, b.status, a.status)
        mutate = torch.rand(real.shape, generator=generator, device=dev) < self.mutation_p
        noise = torch.randn(real.shape, generator=generator, device=dev) * self.sigma
        real = spec.clamp(torch.where(mutate, real + noise, real))
        flip = torch.rand(status.shape, generator=generator, device=dev) < self.status_flip_p
        return Population(real, status ^ flip)
