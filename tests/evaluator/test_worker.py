"""``evaluator.worker.SliceWorker``: bodies rebuilt once per settings, only the latest kept (issue 23's note)."""

from __future__ import annotations

from torchgrow.evaluator.worker import BODIES_KEPT, SliceWorker


def test_the_worker_reuses_a_body_and_keeps_only_the_most_recent_ones():
    worker = SliceWorker(threads=1)
    first = worker.body("biped", {"steps": 10})
    assert worker.body("biped", {"steps": 10}) is first  # built once per name and settings
    for steps in range(11, 11 + 3 * BODIES_KEPT):  # a new body each "generation", as a rough stage's draws are
        worker.body("biped", {"steps": steps})
        worker.body("biped", {"steps": 10})  # the body used every generation stays
    assert len(worker.bodies) == BODIES_KEPT and worker.body("biped", {"steps": 10}) is first
    assert worker.body("biped", {"steps": 11}).steps == 11 and len(worker.bodies) == BODIES_KEPT
