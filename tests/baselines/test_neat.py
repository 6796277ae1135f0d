"""neat: the adapter runs neat-python's genomes exactly as neat.nn.RecurrentNetwork would, and evolution improves."""

from __future__ import annotations

import random

import neat
import pytest
import torch

from tests.baselines.conftest import counted
from torchgrow.baselines import run_neat
from torchgrow.baselines.neat_adapter import neat_config
from torchgrow.baselines.neat_units import NEAT_SIGMOID, sigmoid_candidates
from torchgrow.engine import run_network, simulate


@pytest.fixture(scope="module")
def evolved(small_biped):
    """A neat-python population after a few generations scored through the adapter (hidden nodes, recurrence)."""
    body = small_biped.body
    config = neat_config(pop_size=40, n_sensors=0, n_actuators=body.n_actuators, max_fitness=body.max_fitness)

    def fitness_function(genomes, cfg):
        batch = [g for _, g in genomes]
        fitness = simulate(sigmoid_candidates(batch, cfg), NEAT_SIGMOID, body).fitness
        for g, f in zip(batch, fitness.tolist(), strict=True):
            g.fitness = f

    state = random.getstate()
    random.seed(3)
    population = neat.Population(config)
    population.run(fitness_function, 15)
    random.setstate(state)
    return config, list(population.population.values())


def test_adapter_reproduces_neat_recurrent_network_outputs_step_by_step(evolved, small_biped):
    config, genomes = evolved
    steps = small_biped.body.steps
    assert any(len(g.nodes) > config.genome_config.num_outputs for g in genomes)  # hidden nodes were added
    ours = run_network(sigmoid_candidates(genomes, config), NEAT_SIGMOID, steps, None)  # (T, P, N)
    fired = 0
    for c, g in enumerate(genomes):
        net = neat.nn.RecurrentNetwork.create(g, config)
        theirs = torch.tensor([net.activate([1.0]) for _ in range(steps)], dtype=torch.float64)  # tonic input 1
        assert torch.allclose(ours[:, c, : config.genome_config.num_outputs], theirs, atol=1e-9), f"genome {g.key}"
        fired += int((theirs > 0.5).any())
    assert 0 < fired  # some outputs really fire: the comparison is not of constant zeros


def test_neat_evaluates_on_the_body_within_budget_and_improves_on_its_first_generation(small_biped):
    task, body = counted(small_biped)
    before = random.getstate()
    r = run_neat(task, seed=3, budget=3000, pop_size=50)
    assert random.getstate() == before  # neat-python's use of the random module is isolated
    assert body.evaluated == r.evaluations and body.calls == r.generations
    assert 3000 - 60 < r.evaluations <= 3000
    # sigmoid NEAT climbs slowly on the walk (its first plateau: one leg sweeping the band once); this seed
    # leaves it within the small budget, by a clear margin
    assert r.best_fitness >= 1.5 * r.curve[0][1] > 0
    assert r.neurons >= small_biped.body.n_actuators and r.connections >= 1
    again = run_neat(small_biped, seed=3, budget=600, pop_size=50)
    assert again.curve == r.curve[: len(again.curve)]  # seeded


def test_neat_config_is_filled_in_for_the_body():
    config = neat_config(pop_size=12, n_sensors=3, n_actuators=4, max_fitness=99.5)
    gc = config.genome_config
    assert (config.pop_size, gc.num_inputs, gc.num_outputs, config.fitness_threshold) == (12, 4, 4, 99.5)
    assert gc.feed_forward is False


def test_neat_sadm_runs_sadm_nodes_on_the_body_and_improves_on_its_first_generation(small_biped):
    task, body = counted(small_biped)
    r = run_neat(task, seed=0, budget=3000, pop_size=50, kind="sadm", method="neat_sadm")
    assert body.evaluated == r.evaluations and r.extra["units"] == "sadm"
    assert r.best_fitness >= 2 * r.curve[0][1]
