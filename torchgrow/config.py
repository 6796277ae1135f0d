"""Config validation: turn a composed Hydra config into checked settings (thesis 5.3-5.6).

Every value is checked before any work starts; a bad one raises ``ConfigError``
whose message names the key, the value and what is allowed.  The groups are
``body`` (registry in ``torchgrow.bodies``), ``neuron`` (``torchgrow.neurons``:
``name`` plus an initial range per parameter, inside the parameter's bounds),
``placement`` (``free``, ``rear``, ``front``), ``es`` (``MuPlusLambda``) and
``growth`` (the module plan and stopping rules).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, fields, replace
from pathlib import Path
from typing import Any

from omegaconf import DictConfig, OmegaConf

import torchgrow.schema  # noqa: F401 -- registers the config schemas with Hydra
from torchgrow.bodies import BODIES, Body, make_body
from torchgrow.es import TIES, MuPlusLambda
from torchgrow.neurons import NEURONS, NeuronModel
from torchgrow.placement import PLACEMENTS, Placement
from torchgrow.plan import CheckpointPlan, GrowthPlan


class ConfigError(ValueError):
    """A config value is missing, unknown, of the wrong type or out of range."""


@dataclass(frozen=True)
class Stage:
    """One stage of a deconstraint curriculum: a body, a placement and a module plan (5.5, 5.6).

    ``isolated``: the stage grows a new controlling network (8.2: "a new
    controlling network was evolved at each stage. Connections were not allowed
    between the different stages"); the network grown so far is kept as a part,
    under its last stage's name, for later bodies (8.3) and the run's files.
    ``source``: the stage starts from this saved network file (frozen) instead of
    an empty network (it needs ``isolated`` or to be the first stage).
    ``copies``: the stage starts from this many copies of its starting network
    (7.4, "copy and paste"); the actuators are the copies' outputs in order.
    ``init_ranges``: the stage's own initial neuron parameter ranges (``neuron``
    in the stage entry; the model stays the run's), or None for the run's.
    ``es``: the stage's own ES (``es`` in the stage entry, merged onto the run's;
    8.3 evolved its interface modules 1500 generations each), or None for the run's.
    """

    name: str
    body: Body
    placement: Placement
    growth: GrowthPlan
    isolated: bool = False
    source: str | None = None
    copies: int = 1
    init_ranges: dict[str, tuple[float, float]] | None = None
    es: MuPlusLambda | None = None


@dataclass(frozen=True)
class Settings:
    """A validated run configuration with its objects built.

    ``body``, ``placement`` and ``growth`` are those of the stage being grown;
    ``stages`` is the whole curriculum (one stage when the config names none) and
    ``for_stage(k)`` the settings of stage k.
    """

    body: Body
    neuron: NeuronModel
    init_ranges: dict[str, tuple[float, float]]
    placement: Placement
    es: MuPlusLambda
    growth: GrowthPlan
    seed: int
    device: str
    quiet: bool
    checkpoint: CheckpointPlan = CheckpointPlan()
    stages: tuple[Stage, ...] = ()
    film: bool = True

    def for_stage(self, index: int) -> Settings:
        """The settings with stage ``index``'s body, placement, module plan, init ranges and ES."""
        st = self.stages[index]
        ranges = self.init_ranges if st.init_ranges is None else st.init_ranges
        es = self.es if st.es is None else st.es
        return replace(self, body=st.body, placement=st.placement, growth=st.growth, init_ranges=ranges, es=es)


def _container(cfg: DictConfig | dict, key: str) -> dict[str, Any]:
    node = cfg.get(key) if isinstance(cfg, dict) else OmegaConf.select(cfg, key)
    if node is None:
        raise ConfigError(f"config group '{key}' is missing")
    data = OmegaConf.to_container(node, resolve=True) if isinstance(node, DictConfig) else dict(node)
    if not isinstance(data, dict):
        raise ConfigError(f"'{key}' must be a mapping, got {data!r}")
    return data


def _int(key: str, value: Any, *, low: int, allow_none: bool = False) -> int | None:
    if value is None and allow_none:
        return None
    if isinstance(value, bool) or not isinstance(value, int):
        raise ConfigError(f"{key}={value!r}: expected an integer >= {low}")
    if value < low:
        raise ConfigError(f"{key}={value}: must be >= {low}")
    return value


def _real(key: str, value: Any, *, low: float, high: float) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
        raise ConfigError(f"{key}={value!r}: expected a number in [{low:g}, {high:g}]")
    if not low <= value <= high:
        raise ConfigError(f"{key}={value}: must be in [{low:g}, {high:g}]")
    return float(value)


def _unknown(group: str, data: dict[str, Any], allowed: set[str]) -> None:
    extra = sorted(set(data) - allowed)
    if extra:
        raise ConfigError(f"unknown key {group}.{extra[0]}; {group} accepts: {', '.join(sorted(allowed))}")


def _body(data: dict[str, Any]) -> Body:
    name = data.pop("name", None)
    if name not in BODIES:
        raise ConfigError(f"body.name={name!r}: unknown body; expected one of: {', '.join(BODIES)}")
    try:
        return make_body(name, **data)
    except TypeError as err:
        raise ConfigError(f"body {name!r}: {err}") from None
    except ValueError as err:
        raise ConfigError(f"body {name!r}: {err}") from None


def _neuron(data: dict[str, Any]) -> tuple[NeuronModel, dict[str, tuple[float, float]]]:
    name = data.pop("name", None)
    if name not in NEURONS:
        raise ConfigError(f"neuron.name={name!r}: unknown neuron model; expected one of: {', '.join(NEURONS)}")
    model = NEURONS[name]
    _unknown("neuron", {**data, "name": name}, {"name", *(p.name for p in model.params)})
    ranges: dict[str, tuple[float, float]] = {}
    for spec in model.params:
        value = data.get(spec.name, list(spec.init))
        pair = [value, value] if isinstance(value, (int, float)) and not isinstance(value, bool) else value
        if not isinstance(pair, list) or len(pair) != 2:
            raise ConfigError(f"neuron.{spec.name}={value!r}: expected a number or a range [low, high]")
        lo, hi = (_real(f"neuron.{spec.name}", v, low=-math.inf, high=math.inf) for v in pair)
        b_lo, b_hi = spec.bounds
        inside = b_lo <= lo <= hi and (hi < b_hi if spec.upper_open else hi <= b_hi)
        if not inside:
            raise ConfigError(
                f"neuron.{spec.name}={value!r}: {spec.name} must be in {spec.describe_bounds()}"
                + (" with low <= high" if lo > hi else "")
            )
        ranges[spec.name] = (lo, hi)
    return model, ranges


def _es(data: dict[str, Any]) -> MuPlusLambda:
    allowed = {f.name for f in fields(MuPlusLambda)}
    _unknown("es", data, allowed)
    mu = _int("es.mu", data.get("mu", 100), low=1)
    lam = _int("es.lam", data.get("lam", 600), low=1)
    probs = {
        k: _real(f"es.{k}", data[k], low=0.0, high=1.0)
        for k in ("crossover_p", "mutation_p", "status_flip_p", "status_init_p")
        if k in data
    }
    sigma = _real("es.sigma", data.get("sigma", 0.05), low=0.0, high=math.inf)
    ties = data.get("ties", "elders")
    if ties not in TIES:
        raise ConfigError(f"es.ties={ties!r}: expected one of {', '.join(TIES)} (who wins a tie in the selection)")
    return MuPlusLambda(mu=mu, lam=lam, sigma=sigma, ties=ties, **probs)


def _growth(data: dict[str, Any]) -> GrowthPlan:
    allowed = {f.name for f in fields(GrowthPlan)}
    _unknown("growth", data, allowed)
    sizes = data.get("module_sizes", [2, 2, 3])
    if not isinstance(sizes, list):
        raise ConfigError(f"growth.module_sizes={sizes!r}: expected a list of module sizes, e.g. [2, 2, 3]")
    for i, s in enumerate(sizes):
        _int(f"growth.module_sizes[{i}]", s, low=1)
    return GrowthPlan(
        module_sizes=tuple(sizes),
        max_modules=_int("growth.max_modules", data.get("max_modules"), low=0, allow_none=True),
        default_size=_int("growth.default_size", data.get("default_size", 2), low=1),
        generations=_int("growth.generations", data.get("generations", 50), low=0),
        patience=_int("growth.patience", data.get("patience", 2), low=1),
        module_patience=_int("growth.module_patience", data.get("module_patience"), low=1, allow_none=True),
        restarts=_int("growth.restarts", data.get("restarts", 0), low=0),
        listen_first=_bool("growth.listen_first", data.get("listen_first", False)),
        full_sensors=_bool("growth.full_sensors", data.get("full_sensors", False)),
        hear_sensors=_bool("growth.hear_sensors", data.get("hear_sensors", False)),
    )


def _bool(key: str, value: Any) -> bool:
    if not isinstance(value, bool):
        raise ConfigError(f"{key}={value!r}: expected true or false")
    return value


def _stages(
    cfg: DictConfig | dict,
    *,
    body_cfg: dict,
    placement: str,
    growth_cfg: dict,
    neuron_cfg: dict,
    es_cfg: dict | None = None,
) -> tuple[Stage, ...]:
    """The curriculum: ``stages`` entries merged onto the top-level body, placement and growth."""
    raw = cfg.get("stages")
    if raw is None:
        body, growth = _body(dict(body_cfg)), _growth(dict(growth_cfg))
        _check_plan("growth", growth, Placement(placement), body, body.n_actuators)
        return (Stage("main", body, Placement(placement), growth),)
    entries = OmegaConf.to_container(raw, resolve=True) if not isinstance(raw, list) else raw
    if not isinstance(entries, list) or not entries:
        raise ConfigError(f"stages={entries!r}: expected a non-empty list of stages")
    out = []
    for k, entry in enumerate(entries):
        where = f"stages[{k}]"
        if not isinstance(entry, dict):
            raise ConfigError(f"{where}={entry!r}: expected a mapping with name, body, placement, growth")
        _unknown(where, entry, {"name", "body", "placement", "growth", "isolated", "source", "copies", "neuron", "es"})
        name = entry.get("name", f"stage{k + 1}")
        own = dict(entry.get("body") or {})
        base = body_cfg if own.get("name", body_cfg.get("name")) == body_cfg.get("name") else {}
        try:
            body = _body({**base, **own})  # a stage naming another body starts from that body's defaults
            growth = _growth({**growth_cfg, **(entry.get("growth") or {})})
            isolated = _bool("isolated", entry.get("isolated", False))
            copies = _int("copies", entry.get("copies", 1), low=1)
            ranges = None
            if entry.get("neuron"):
                model, ranges = _neuron({**neuron_cfg, **entry["neuron"]})
                if model.name != neuron_cfg.get("name"):
                    raise ConfigError(f"neuron.name={model.name!r}: a stage keeps the run's neuron model")
            own_es = entry.get("es")
            if own_es is not None and not isinstance(own_es, dict):
                raise ConfigError(f"es={own_es!r}: expected a mapping of ES settings")
            es = _es({**(es_cfg or {}), **own_es}) if own_es else None
        except ConfigError as err:
            raise ConfigError(f"{where} ({name}): {err}") from None
        source = entry.get("source")
        if source is not None:
            if not isinstance(source, str) or not Path(source).is_file():
                raise ConfigError(f"{where}.source={source!r}: no such network file")
            if k and not isolated:
                raise ConfigError(f"{where}.source: a stage that loads a network starts a new one; set isolated: true")
        elif copies > 1 and (k == 0 or isolated):
            raise ConfigError(f"{where}.copies={copies}: nothing to copy; give a source file or grow an earlier stage")
        pl = entry.get("placement", placement)
        if pl not in PLACEMENTS:
            raise ConfigError(f"{where}.placement={pl!r}: unknown placement; expected one of: {', '.join(PLACEMENTS)}")
        if out and not isolated and body.n_actuators < out[-1].body.n_actuators:
            raise ConfigError(
                f"{where} ({name}): its body has {body.n_actuators} actuators, fewer than the "
                f"{out[-1].body.n_actuators} of the stage before; deconstraint only adds actuators"
            )
        fresh = source is None and (k == 0 or isolated)  # a new network: its first module drives every actuator
        if source is not None:  # the saved network's outputs are known once it is loaded (growth checks them)
            new = 0
        else:  # a fresh network drives every actuator; a carried one (or its copies, 7.4) adds the rest
            new = body.n_actuators - (0 if fresh else copies * out[-1].body.n_actuators)
        _check_plan(f"{where}.growth", growth, Placement(pl), body, new)
        out.append(Stage(str(name), body, Placement(pl), growth, isolated, source, copies, ranges, es))
    return tuple(out)


def _check_plan(where: str, plan: GrowthPlan, placement: Placement, body: Body, new: int) -> None:
    """Refuse a module plan the body cannot grow under (5.6, 6.4, 7.3): each output needs a neuron to drive it.

    The first module of a stage drives the stage's ``new`` actuators (every one
    of a fresh network, the lift joints of a deconstraint); under front
    placement every module drives all of them.
    """
    if plan.n_modules == 0:
        return
    sizes = [plan.size_of(i) for i in range(plan.n_modules)]
    if placement.outputs_from_new and min(sizes) < body.n_actuators:
        k = min(range(len(sizes)), key=lambda i: sizes[i])
        raise ConfigError(
            f"{where}.module_sizes: module {k + 1} has {sizes[k]} neurons, but under {placement.name} placement "
            f"every module drives the body's {body.n_actuators} actuators (one neuron each); "
            f"give every module (and default_size) >= {body.n_actuators}"
        )
    if new > 0 and sizes[0] < new:
        raise ConfigError(
            f"{where}.module_sizes: the first module has {sizes[0]} neurons, but it drives the body's {new} "
            f"{'new ' if new != body.n_actuators else ''}actuators (one neuron each); give it >= {new}"
        )


def validate(cfg: DictConfig | dict) -> Settings:
    """Check a composed config and build its objects; raise ``ConfigError`` on any bad value."""
    top = {
        "body",
        "neuron",
        "placement",
        "es",
        "growth",
        "seed",
        "device",
        "quiet",
        "film",
        "hydra",
        "checkpoint",
        "resume",
        "stages",
    }
    keys = set(cfg.keys())
    _unknown("config", {k: None for k in keys}, top)
    neuron_cfg = _container(cfg, "neuron")
    model, ranges = _neuron(dict(neuron_cfg))
    pl = _container(cfg, "placement")
    _unknown("placement", pl, {"name"})
    if pl.get("name") not in PLACEMENTS:
        raise ConfigError(
            f"placement.name={pl.get('name')!r}: unknown placement; expected one of: {', '.join(PLACEMENTS)}"
        )
    es = _es(_container(cfg, "es"))
    seed = _int("seed", cfg.get("seed", 0), low=0)
    device = cfg.get("device", "cpu")
    if not isinstance(device, str) or not (device == "cpu" or device.startswith("cuda")):
        raise ConfigError(f"device={device!r}: expected 'cpu' or 'cuda' (or 'cuda:N')")
    if device.startswith("cuda"):
        import torch

        if not torch.cuda.is_available():
            raise ConfigError(f"device={device!r}: CUDA is not available on this machine; use device=cpu")
    quiet = cfg.get("quiet", False)
    if not isinstance(quiet, bool):
        raise ConfigError(f"quiet={quiet!r}: expected true or false")
    film = cfg.get("film", True)
    if not isinstance(film, bool):
        raise ConfigError(f"film={film!r}: expected true or false (filmstrips of a physics body's best candidate)")
    ck = _container(cfg, "checkpoint") if cfg.get("checkpoint") is not None else {}
    _unknown("checkpoint", ck, {"every", "keep"})
    checkpoint = CheckpointPlan(
        every=_int("checkpoint.every", ck.get("every", 10), low=0),
        keep=_int("checkpoint.keep", ck.get("keep", 3), low=1),
    )
    stages = _stages(
        cfg,
        body_cfg=_container(cfg, "body"),
        placement=pl["name"],
        growth_cfg=_container(cfg, "growth"),
        neuron_cfg=neuron_cfg,
        es_cfg=_container(cfg, "es"),
    )
    first = stages[0]
    return Settings(
        first.body,
        model,
        ranges,
        first.placement,
        es,
        first.growth,
        seed,
        device,
        quiet,
        checkpoint,
        stages,  # type: ignore[arg-type]
        film=film,
    )
