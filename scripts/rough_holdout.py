"""Score ``mujoco_trot_rough`` runs on their held-out terrains: the grown network, its flat stage alone, a clock.

    python scripts/rough_holdout.py RUN_DIR [RUN_DIR ...]

For each run directory (a finished ``mujoco_trot_rough`` run: ``network.json``
and ``summary.json``) the body recorded in the network file is rebuilt; it
stands on its held-out terrains, which no generation drew (thesis 5.5,
``torchgrow/bodies/mujoco/terrain.py``).  Three controllers are scored there,
each distance the mean over the terrains, with its range:

* the whole grown network (flat stage, then the rough stage);
* its flat stage alone: the first stage's modules, hearing the hips only (what
  growth on rough ground started from);
* the scripted diagonal trot of 25-step half-periods (the tests' ``trot``),
  open loop: what a clock tuned for flat ground does there.

Prints one markdown table row per run and a median row.
"""

from __future__ import annotations

import argparse
import json
import statistics
import sys
from pathlib import Path

import torch

from torchgrow.bodies import make_body
from torchgrow.engine import simulate_network
from torchgrow.network.file import NetworkFileError, load_network, network_from_dict, network_to_dict


def scripted_trot(steps: int, half: int = 25) -> torch.Tensor:
    """The diagonal trot (T, 1, 4): FL and RR fire for ``half`` steps, then FR and RL."""
    phase = (torch.arange(steps) % (2 * half)) < half
    return torch.stack([phase, ~phase, ~phase, phase], 1)[:, None, :]


def flat_stage(run: Path) -> tuple[object, dict]:
    """The run's network cut to its first stage's modules, hearing the sensors that stage had."""
    net, data = load_network(run / "network.json")
    summary = json.loads((run / "summary.json").read_text())
    k = len(net.growth_modules) - sum(len(st["module_sizes"]) for st in summary["stages"][1:])  # a loaded stage too
    cut = network_to_dict(net)
    cut["modules"] = cut["modules"][:k]
    cut["n_sensors"] = max(m["n_sensors"] for m in cut["modules"])
    return network_from_dict(cut, source=f"{run} (stage 1)"), data


def held_out(run: Path) -> dict[str, list[float]]:
    """Each controller's distance on each held-out terrain of the run's body."""
    net, data = load_network(run / "network.json")
    settings = data["body"]["settings"]
    body = make_body(data["body"]["name"], **settings)
    flat_net, _ = flat_stage(run)
    hips = make_body(data["body"]["name"], **{**settings, "sensors": ["hip"]})

    def per_terrain(sim_extras: dict) -> list[float]:
        return [float(d) for d in sim_extras["episode_fitness"][0]]

    return {
        "grown": per_terrain(simulate_network(net, body).extras),
        "flat stage": per_terrain(simulate_network(flat_net, hips).extras),
        "scripted trot": per_terrain(hips.rollout(scripted_trot(hips.steps)).extras),
    }


def check_run(run: Path) -> None:
    """Refuse, in one line, a directory that is not a finished rough-ground run."""
    for name in ("network.json", "summary.json"):
        if not (run / name).is_file():
            raise NetworkFileError(f"{run}: no {name}; expected a finished mujoco_trot_rough run directory")
    settings = json.loads((run / "network.json").read_text()).get("body", {}).get("settings", {})
    if not (settings.get("terrain") or {}).get("holdout"):
        raise NetworkFileError(f"{run}: its body has no held-out terrains (body.terrain.holdout); not a rough run")


def main() -> None:
    """Print the held-out table of the runs given."""
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("runs", type=Path, nargs="+")
    args = ap.parse_args()
    try:
        for run in args.runs:
            check_run(run)
    except (NetworkFileError, json.JSONDecodeError) as err:
        print(f"error: {err}", file=sys.stderr)
        sys.exit(2)
    names = ("grown", "flat stage", "scripted trot")
    print("| run | " + " | ".join(f"{n} (m), mean (range)" for n in names) + " |")
    print("|---|" + "---|" * len(names))
    means: dict[str, list[float]] = {n: [] for n in names}
    for run in args.runs:
        scores = held_out(run)
        cells = []
        for n in names:
            d = scores[n]
            means[n].append(statistics.fmean(d))
            cells.append(f"{statistics.fmean(d):.3f} ({min(d):.3f}-{max(d):.3f})")
        print(f"| {run.name} | " + " | ".join(cells) + " |")
    if len(args.runs) > 1:
        print("| median | " + " | ".join(f"{statistics.median(means[n]):.3f}" for n in names) + " |")


if __name__ == "__main__":
    main()
