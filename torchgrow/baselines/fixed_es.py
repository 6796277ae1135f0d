"""``fixed_es``: the thesis' own ES evolving a whole fixed network at once, McMinn-style (thesis 5.3, 6.5).

The baseline the thesis argues against (6.5): a fixed, fully recurrent network
(``fixed_spec``) whose neuron parameters, weights and connection status genes
are all evolved together by the (mu + lambda) ES of 5.3 with the task's
settings (thesis defaults: mu 100, lambda 600) and the task's neuron model
(SADM in the gait tasks).  The ES, the gene layout and the batched evaluation
are torchgrow's own (``MuPlusLambda``, ``GenomeSpec``, ``evaluate``); only the
network is not grown.  The first population holds mu + lambda genomes, every
later generation lambda children; the run stops when the next generation
would exceed the budget or the maximum is reached.
"""

from __future__ import annotations

import time

import torch

from torchgrow.baselines.fixed import fixed_spec
from torchgrow.baselines.result import BaselineResult, Recorder
from torchgrow.baselines.task import Task
from torchgrow.engine import evaluate
from torchgrow.es import MuPlusLambda


def run_fixed_es(
    task: Task, *, seed: int, budget: int, n: int, es: MuPlusLambda | None = None, method: str = "fixed_es"
) -> BaselineResult:
    """Evolve a fixed network of ``n`` neurons on ``task`` with the thesis' ES for ``budget`` evaluations (6.5)."""
    t0 = time.perf_counter()
    es = es or task.settings.es
    spec = fixed_spec(task, n)
    device = torch.device(task.settings.device)
    rec = Recorder(budget=budget, max_fitness=task.max_fitness)
    if not rec.room_for(es.mu + es.lam):
        raise ValueError(f"budget={budget}: the ES' first population alone needs {es.mu + es.lam} evaluations")
    generator = torch.Generator(device=device).manual_seed(seed)
    pop = es.init(spec, generator, device)
    fitness = evaluate(spec, pop, task.body)
    rec.record(len(pop), float(fitness.max()))
    state = es.tell(None, pop, fitness)
    while rec.room_for(es.lam):
        children = es.ask(state, spec, generator)
        fitness = evaluate(spec, children, task.body)
        rec.record(len(children), float(fitness.max()))
        state = es.tell(state, children, fitness)
    connections = int(state.parents.status[0].sum())
    return rec.result(
        method=method,
        task=task.name,
        seed=seed,
        neurons=n,
        connections=connections,
        wall_s=time.perf_counter() - t0,
        extra={"mu": es.mu, "lam": es.lam},
    )
