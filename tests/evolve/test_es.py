"""The (mu + lambda) ES operators (thesis 5.3): init, tell (selection) and ask (breeding)."""

from __future__ import annotations

import dataclasses
import math

import pytest
import torch

from torchgrow.evolve.es import ESState, MuPlusLambda
from torchgrow.evolve.genome import GenomeSpec, Population
from torchgrow.network.modular import ModularNetwork
from torchgrow.network.placement import Placement

CPU = torch.device("cpu")


@pytest.fixture
def spec() -> GenomeSpec:
    net = ModularNetwork(neuron="sadm")
    return GenomeSpec(net, Placement("free"), 2, 2)  # 3*2 params + 4 weights = 10 real, 4 status


def _gen(seed: int = 0) -> torch.Generator:
    return torch.Generator().manual_seed(seed)


def _state(pop: Population, fitness: torch.Tensor | None = None) -> ESState:
    if fitness is None:
        fitness = torch.arange(len(pop), 0, -1, dtype=torch.float32)
    return ESState(pop, fitness, 0)


def _identical_parents(spec: GenomeSpec, mu: int = 5, status: bool = True) -> Population:
    """``mu`` copies of one genome, every real gene mid-way between its bounds."""
    mid = (spec.lower + spec.upper) / 2
    return Population(mid.repeat(mu, 1), torch.full((mu, spec.n_status), status))


# --------------------------------------------------------------------------- construction


def test_defaults_are_the_thesis_values():
    es = MuPlusLambda()
    assert (es.mu, es.lam) == (100, 600)
    assert es.crossover_p == 0.85
    assert es.mutation_p == 0.25
    assert es.sigma == 0.05


@pytest.mark.parametrize(
    "kwargs",
    [
        {"mu": 0},
        {"lam": 0},
        {"mu": -3},
        {"crossover_p": 1.5},
        {"crossover_p": -0.01},
        {"mutation_p": 2.0},
        {"status_flip_p": -0.5},
        {"status_init_p": 1.01},
        {"mutation_p": math.nan},
        {"sigma": -0.1},
    ],
)
def test_invalid_hyper_parameters_raise(kwargs):
    with pytest.raises(ValueError, match=rf"^es\.{next(iter(kwargs))}="):  # the config key, as validate reports it
        MuPlusLambda(**kwargs)


def test_boundary_hyper_parameters_accepted():
    es = MuPlusLambda(mu=1, lam=1, crossover_p=0.0, mutation_p=1.0, sigma=0.0, status_flip_p=1.0, status_init_p=0.0)
    assert (es.mu, es.lam, es.sigma) == (1, 1, 0.0)


def test_nan_sigma_rejected():
    with pytest.raises(ValueError, match="sigma"):
        MuPlusLambda(sigma=math.nan)


# --------------------------------------------------------------------------- init


def test_init_size_and_all_off_genome_first(spec):
    es = MuPlusLambda()
    pop = es.init(spec, _gen(), CPU)
    assert len(pop) == 700
    assert pop.real.shape == (700, spec.n_real)
    assert pop.status.shape == (700, spec.n_status)
    assert pop.status.dtype == torch.bool
    assert not bool(pop.status[0].any())
    # the others are drawn with the default status_init_p = 0.2 (the share used by conf/es/default.yaml)
    share = float(pop.status[1:].float().mean())
    assert 0.17 < share < 0.23
    # real genes lie in their initial ranges
    assert bool((pop.real >= spec.init_lower).all()) and bool((pop.real <= spec.init_upper).all())


def test_init_status_share_follows_status_init_p(spec):
    pop = MuPlusLambda(mu=50, lam=950, status_init_p=0.2).init(spec, _gen(3), CPU)
    share = float(pop.status[1:].float().mean())
    assert 0.17 < share < 0.23


def test_init_is_seeded(spec):
    es = MuPlusLambda(mu=4, lam=8)
    a, b, c = es.init(spec, _gen(1), CPU), es.init(spec, _gen(1), CPU), es.init(spec, _gen(2), CPU)
    assert torch.equal(a.real, b.real) and torch.equal(a.status, b.status)
    assert not torch.equal(a.real, c.real)


# --------------------------------------------------------------------------- tell


def _tagged(n: int, n_real: int = 3, offset: int = 0) -> Population:
    """Genomes whose first real gene is their identity."""
    real = torch.zeros(n, n_real)
    real[:, 0] = torch.arange(offset, offset + n, dtype=torch.float32)
    return Population(real, torch.zeros(n, 2, dtype=torch.bool))


def test_tell_keeps_mu_best_sorted_descending():
    es = MuPlusLambda(mu=3, lam=4)
    pop = _tagged(7)
    fitness = torch.tensor([0.5, 4.0, -1.0, 2.0, 3.0, 1.0, 0.0])
    state = es.tell(None, pop, fitness)
    assert state.generation == 0
    assert state.fitness.tolist() == [4.0, 3.0, 2.0]
    assert state.parents.real[:, 0].tolist() == [1.0, 4.0, 3.0]
    assert state.best_fitness == 4.0
    assert len(state.parents) == 3


def test_tell_ties_keep_the_earlier_genome():
    es = MuPlusLambda(mu=3, lam=2)
    fitness = torch.tensor([1.0, 3.0, 3.0, 2.0, 3.0])
    state = es.tell(None, _tagged(5), fitness)
    assert state.parents.real[:, 0].tolist() == [1.0, 2.0, 4.0]
    assert state.fitness.tolist() == [3.0, 3.0, 3.0]


def test_tell_plus_selection_elders_win_ties():
    es = MuPlusLambda(mu=2, lam=3)
    old = es.tell(None, _tagged(2), torch.tensor([5.0, 3.0]))  # elite: genome 0 (5), genome 1 (3)
    children = _tagged(3, offset=10)  # genomes 10, 11, 12
    new = es.tell(old, children, torch.tensor([5.0, 4.0, 6.0]))
    assert new.generation == 1
    assert new.fitness.tolist() == [6.0, 5.0]
    # 12 is best; the tie at 5 goes to the old genome 0, not child 10
    assert new.parents.real[:, 0].tolist() == [12.0, 0.0]
    newer = es.tell(new, _tagged(3, offset=20), torch.tensor([6.0, 6.0, 1.0]))
    assert newer.generation == 2
    assert newer.parents.real[:, 0].tolist() == [12.0, 20.0]


def test_tell_with_children_ties_a_child_takes_the_place_of_an_equal_elder():
    es = MuPlusLambda(mu=2, lam=3, ties="children")
    old = es.tell(None, _tagged(2), torch.tensor([5.0, 3.0]))
    new = es.tell(old, _tagged(3, offset=10), torch.tensor([5.0, 4.0, 6.0]))
    # 12 is best; the tie at 5 goes to child 10 (neutral drift), not the old genome 0
    assert new.parents.real[:, 0].tolist() == [12.0, 10.0]
    assert new.fitness.tolist() == [6.0, 5.0]
    # a whole plateau: every child equals the elite, the children replace it
    flat = es.tell(new, _tagged(3, offset=20), torch.tensor([6.0, 6.0, 5.0]))
    assert flat.parents.real[:, 0].tolist() == [20.0, 21.0]
    # a worse child never gets in
    worse = es.tell(flat, _tagged(3, offset=30), torch.tensor([1.0, 2.0, 3.0]))
    assert worse.parents.real[:, 0].tolist() == [20.0, 21.0]


def test_unknown_ties_rule_is_refused():
    with pytest.raises(ValueError, match="ties='oldest': expected one of elders, children"):
        MuPlusLambda(ties="oldest")


def test_tell_elite_never_gets_worse():
    es = MuPlusLambda(mu=2, lam=2)
    state = es.tell(None, _tagged(2), torch.tensor([2.0, 1.0]))
    state = es.tell(state, _tagged(2, offset=5), torch.tensor([0.0, -1.0]))
    assert state.fitness.tolist() == [2.0, 1.0]
    assert state.parents.real[:, 0].tolist() == [0.0, 1.0]


@pytest.mark.parametrize("shape", [(4,), (6,), (5, 1), ()])
def test_tell_rejects_wrong_fitness_shape(shape):
    es = MuPlusLambda(mu=2, lam=3)
    with pytest.raises(ValueError, match="fitness has shape"):
        es.tell(None, _tagged(5), torch.zeros(shape))


# --------------------------------------------------------------------------- ask


def test_ask_shapes_and_dtypes(spec):
    es = MuPlusLambda(mu=10, lam=60)
    pop = es.init(spec, _gen(), CPU)
    state = es.tell(None, pop, torch.rand(len(pop), generator=_gen(1)))
    kids = es.ask(state, spec, _gen(2))
    assert kids.real.shape == (60, spec.n_real)
    assert kids.status.shape == (60, spec.n_status)
    assert kids.real.dtype == torch.float32 and kids.status.dtype == torch.bool


def test_ask_clamps_to_bounds_with_large_sigma(spec):
    es = MuPlusLambda(mu=5, lam=2000, mutation_p=1.0, sigma=50.0)
    parents = spec.sample(5, _gen(0), status_p=0.5, device=CPU)
    kids = es.ask(_state(parents), spec, _gen(1))
    assert bool((kids.real >= spec.lower).all())
    assert bool((kids.real <= spec.upper).all())
    # with sigma = 50 most genes are pushed against a bound
    at_bound = (kids.real == spec.lower) | (kids.real == spec.upper)
    assert float(at_bound.float().mean()) > 0.5
    # alpha (genes 4, 5) stays strictly below 1, at the largest value allowed
    alpha = kids.real[:, 4:6]
    assert float(alpha.max()) < 1.0
    assert float(alpha.max()) == pytest.approx(spec.upper[4].item(), abs=0)


def test_mutation_rate_matches_mutation_p(spec):
    es = MuPlusLambda(mu=5, lam=4000, crossover_p=0.0, mutation_p=0.25, status_flip_p=0.0)
    parents = _identical_parents(spec)
    kids = es.ask(_state(parents), spec, _gen(5))
    changed = kids.real != parents.real[0]
    rate = float(changed.float().mean())  # 40000 genes: std of the rate ~ 0.0022
    assert 0.235 < rate < 0.265
    # every gene is mutated at about the same rate
    per_gene = changed.float().mean(0)
    assert bool((per_gene > 0.2).all()) and bool((per_gene < 0.3).all())
    assert torch.equal(kids.status, parents.status[:1].expand_as(kids.status))


def test_mutation_step_size_is_sigma(spec):
    es = MuPlusLambda(mu=2, lam=4000, crossover_p=0.0, mutation_p=1.0, sigma=0.05, status_flip_p=0.0)
    parents = _identical_parents(spec, mu=2)
    kids = es.ask(_state(parents), spec, _gen(6))
    delta = kids.real - parents.real[0]  # mid-range genes: no clamping for steps this small
    assert abs(float(delta.mean())) < 0.002
    assert float(delta.std()) == pytest.approx(0.05, rel=0.03)


def test_no_operators_gives_exact_copies_of_parents(spec):
    es = MuPlusLambda(mu=6, lam=200, crossover_p=0.0, mutation_p=0.0, status_flip_p=0.0)
    parents = spec.sample(6, _gen(0), status_p=0.5, device=CPU)
    kids = es.ask(_state(parents), spec, _gen(1))
    # each child is one parent, real and status genes from the same parent
    match_real = (kids.real[:, None, :] == parents.real[None, :, :]).all(-1)  # (lam, mu)
    match_status = (kids.status[:, None, :] == parents.status[None, :, :]).all(-1)
    assert bool((match_real & match_status).any(1).all())
    # parents are picked uniformly: with 200 children every one of the 6 is used
    assert bool(match_real.any(0).all())


def test_crossover_mixes_genes_of_two_parents(spec):
    es = MuPlusLambda(mu=2, lam=500, crossover_p=1.0, mutation_p=0.0, status_flip_p=0.0)
    parents = Population(
        torch.stack([spec.lower + 0.25 * (spec.upper - spec.lower), spec.lower + 0.75 * (spec.upper - spec.lower)]),
        torch.tensor([[True] * spec.n_status, [False] * spec.n_status]),
    )
    kids = es.ask(_state(parents), spec, _gen(2))
    from_a = kids.real == parents.real[0]
    from_b = kids.real == parents.real[1]
    assert bool((from_a | from_b).all())  # uniform crossover: each gene comes from a parent
    mixed = from_a.any(1) & from_b.any(1)
    # a child of two different parents mixes genes with probability 1 - 2^-9; picks are
    # different parents half the time, so about half the children are mixed
    assert 0.4 < float(mixed.float().mean()) < 0.6
    # gene share of parent b is about one half
    assert 0.45 < float(from_b.float().mean()) < 0.55
    assert 0.4 < float(kids.status.float().mean()) < 0.6


def test_status_flip_rate(spec):
    es = MuPlusLambda(mu=3, lam=5000, crossover_p=0.0, mutation_p=0.0, status_flip_p=0.1)
    parents = _identical_parents(spec, mu=3, status=True)
    kids = es.ask(_state(parents), spec, _gen(9))
    flipped = float((~kids.status).float().mean())  # 20000 genes: std ~ 0.0021
    assert 0.09 < flipped < 0.11
    assert torch.equal(kids.real, parents.real[:1].expand_as(kids.real))


def test_ask_same_seed_same_children_different_seed_different(spec):
    es = MuPlusLambda(mu=10, lam=50)
    pop = es.init(spec, _gen(0), CPU)
    state = es.tell(None, pop, torch.rand(len(pop), generator=_gen(1)))
    a = es.ask(state, spec, _gen(42))
    b = es.ask(state, spec, _gen(42))
    c = es.ask(state, spec, _gen(43))
    assert torch.equal(a.real, b.real) and torch.equal(a.status, b.status)
    assert not torch.equal(a.real, c.real)


def test_ask_does_not_modify_parents(spec):
    es = MuPlusLambda(mu=4, lam=40, mutation_p=1.0, status_flip_p=0.5)
    parents = spec.sample(4, _gen(0), status_p=0.5, device=CPU)
    real0, status0 = parents.real.clone(), parents.status.clone()
    es.ask(_state(parents), spec, _gen(1))
    assert torch.equal(parents.real, real0) and torch.equal(parents.status, status0)


def test_generation_loop_never_loses_the_best(spec):
    # a few generations on a toy fitness: the elite's best fitness is monotone
    es = MuPlusLambda(mu=5, lam=30, sigma=0.5)
    g = _gen(11)
    pop = es.init(spec, g, CPU)
    state = None
    best = []
    for _ in range(5):
        fitness = -(pop.real[:, 6:] - 1.0).pow(2).sum(1)  # weights towards 1
        state = es.tell(state, pop, fitness)
        best.append(state.best_fitness)
        pop = es.ask(state, spec, g)
    assert best == sorted(best)
    assert state.generation == 4
    assert torch.equal(state.fitness, torch.sort(state.fitness, descending=True).values)


def test_es_config_is_frozen():
    es = MuPlusLambda()
    with pytest.raises(dataclasses.FrozenInstanceError):
        es.mu = 3  # type: ignore[misc]
