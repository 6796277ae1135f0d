"""cmaes: CMA-ES on the fixed network's real genes really evaluates on the body and beats random search."""

from __future__ import annotations

import numpy as np
import torch

from tests.baselines.conftest import counted
from torchgrow.baselines import run_cmaes
from torchgrow.baselines.cmaes import _scaling
from torchgrow.baselines.fixed import fixed_spec
from torchgrow.engine import evaluate


def test_cmaes_evaluates_on_the_body_within_budget_and_beats_random_genomes(small_biped):
    task, body = counted(small_biped)
    np.random.seed(7)
    before = np.random.get_state()[1].copy()
    r = run_cmaes(task, seed=0, budget=2000, n=4, popsize=20)
    assert (np.random.get_state()[1] == before).all()  # cma's use of numpy's global generator is isolated
    assert body.evaluated == r.evaluations == 2000 and body.calls == r.generations == 100
    spec = fixed_spec(small_biped, 4)
    gen = torch.Generator().manual_seed(123)
    random = spec.sample(2000, gen, status_p=1.0, device=torch.device("cpu"))  # same genes, every connection on
    random_best = float(evaluate(spec, random, small_biped.body).max())
    assert r.best_fitness > random_best
    assert r.best_fitness > r.curve[0][1]
    assert r.connections == spec.n_status and r.extra["genes"] == spec.n_real
    assert run_cmaes(small_biped, seed=0, budget=200, n=4, popsize=20).curve == r.curve[:10]  # seeded


def test_cmaes_scaling_maps_the_initial_range_to_unit_coordinates_and_bounds_outside(small_biped):
    spec = fixed_spec(small_biped, 4)
    mid, half, z_lo, z_hi = _scaling(spec)
    lo, hi = spec.init_lower.double().numpy(), spec.init_upper.double().numpy()
    assert np.allclose(mid - half, lo) and np.allclose(mid + half, hi)
    assert (z_lo <= -1 + 1e-9).all() and (z_hi >= 1 - 1e-9).all()
    assert np.allclose(mid + half * z_lo, spec.lower.double().numpy())  # z bounds are the genes' hard bounds
    assert np.allclose(mid + half * z_hi, spec.upper.double().numpy())
