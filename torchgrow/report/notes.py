"""How a run searched and placed its modules, in words for the results page (thesis 5.3, 6.4, 8.3).

Read from the run's composed Hydra config (``.hydra/config.yaml`` in its directory):
the ES (``es_line``, with where modules restart), and the placement of each stage
with any first module that only listens (``placement_line``).  A stage's
``growth`` is read merged onto the run's, as the growth loop reads it.
"""

from __future__ import annotations

from collections.abc import Callable

import yaml


def hydra_config(run: dict) -> dict:
    """The run's composed Hydra config (``.hydra/config.yaml``), or {} if it was not recorded."""
    cfg_path = run["_dir"] / ".hydra" / "config.yaml"
    return (yaml.safe_load(cfg_path.read_text()) or {}) if cfg_path.exists() else {}


def es_line(run: dict) -> str:
    """The ES the run used, from its Hydra config (``.hydra/config.yaml``), if recorded."""
    cfg = hydra_config(run)
    es = cfg.get("es") or {}
    if not es:
        return ""
    line = (
        f"ES: ({es.get('mu')} + {es.get('lam')}), crossover {es.get('crossover_p')}, mutation {es.get('mutation_p')}, "
        f"sigma {es.get('sigma')}, status flip {es.get('status_flip_p')}, status init {es.get('status_init_p')}, "
        f"ties to the {es.get('ties', 'elders')}."
    )
    for k, stage in enumerate(cfg.get("stages") or []):
        own = stage.get("es") if isinstance(stage, dict) else None
        if own:
            name = stage.get("name", f"stage{k + 1}")
            line += f" Stage {name}: " + ", ".join(f"{key} {value}" for key, value in own.items()) + "."
    return line + restarts_note(cfg)


def per_stage(cfg: dict, note: Callable[[dict, dict], str]) -> list[str]:
    """``note(growth, stage)`` for the run, or for each stage (its growth merged onto the run's), labelled."""
    top = cfg.get("growth") or {}
    stages = [s for s in cfg.get("stages") or [] if isinstance(s, dict)]
    if not stages:
        return [part for part in [note(top, {})] if part]
    parts = []
    for k, stage in enumerate(stages):
        own = note({**top, **(stage.get("growth") or {})}, stage)
        if own:
            parts.append(f"stage {stage.get('name', f'stage{k + 1}')}: {own}")
    return parts


def restarts_note(cfg: dict) -> str:
    """Where the run restarts stalled modules (``growth.restarts``), per stage if stages set it."""

    def note(growth: dict, _stage: dict) -> str:
        n = growth.get("restarts") or 0
        if not n:
            return ""
        stall = growth.get("module_patience")
        after = f" after {stall} generations without gain" if stall else " when the generations are spent"
        return f"up to {n} restarts of a module{after}"

    parts = per_stage(cfg, note)
    return (" Restarts: " + "; ".join(parts) + ".") if parts else ""


def placement_line(run: dict) -> str:
    """Where new modules were placed (6.4), per stage, and which first modules drive nothing (listen_first)."""
    cfg = hydra_config(run)
    if not cfg:
        return ""
    top = cfg.get("placement") or {}
    top = top.get("name", "free") if isinstance(top, dict) else str(top)

    def note(growth: dict, stage: dict) -> str:
        own = stage.get("placement") or top
        where = own.get("name", top) if isinstance(own, dict) else str(own)
        listen = growth.get("listen_first")
        return where + (", its first module drives no earlier neuron (listen_first)" if listen else "")

    return "Placement: " + "; ".join(per_stage(cfg, note)) + "."
