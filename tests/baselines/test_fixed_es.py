"""fixed_es: the thesis' ES on a whole fixed network really evaluates on the body and beats random search."""

from __future__ import annotations

import torch

from tests.baselines.conftest import counted
from torchgrow.baselines import METHODS, run_fixed_es
from torchgrow.baselines.fixed import fixed_spec
from torchgrow.engine import evaluate


def test_fixed_es_evaluates_on_the_body_within_budget_and_beats_random_genomes(small_biped):
    task, body = counted(small_biped)
    r = run_fixed_es(task, seed=0, budget=2000, n=4)
    assert body.evaluated == r.evaluations and body.calls == r.generations
    assert 2000 - 40 < r.evaluations <= 2000  # whole generations: 50 first, then 40 a generation
    spec = fixed_spec(small_biped, 4)
    gen = torch.Generator().manual_seed(123)
    random = spec.sample(r.evaluations, gen, status_p=small_biped.settings.es.status_init_p, device=torch.device("cpu"))
    random_best = float(evaluate(spec, random, small_biped.body).max())
    assert r.best_fitness > random_best
    assert r.best_fitness > r.curve[0][1]
    assert [f for _, f in r.curve] == sorted(f for _, f in r.curve)
    assert r.neurons == 4 and 0 < r.connections <= spec.n_status


def test_fixed_es_sizes_are_the_grown_size_and_twice_the_legs(small_biped):
    a = METHODS["fixed_es"](small_biped, seed=1, budget=100)
    b = METHODS["fixed_es_2n"](small_biped, seed=1, budget=100)
    assert (a.neurons, b.neurons) == (small_biped.grown_size, 4) == (7, 4)
    again = METHODS["fixed_es"](small_biped, seed=1, budget=100)
    assert again.curve == a.curve  # seeded
