"""The tasks the baselines are compared on: an experiment config and its body (thesis 6.2, 6.3, 6.5).

A task is one of the experiment configs of ``conf/experiment/``, composed with
Hydra exactly as ``scripts/grow.py +experiment=NAME`` composes it.  Growth runs
the validated settings as they are; the fixed-topology baselines run on the
same body (``settings.body``) with the same neuron model.

Two numbers derived from the growth plan tie the methods together:

* ``grown_size``: the neurons of the modules the plan lists (biped walk 2:2:3
  = 7, quadruped trot 5:3:2:4:4:5 = 23, the thesis' final networks of 6.2 and
  6.3; the MuJoCo trot 4:2:2:2 = 10); the size of ``fixed_es``' network.  Extra modules a plan allows past
  its list (``max_modules``, for seeds that have not mastered the body yet) are
  not counted: the fixed peers get the thesis' network;
* ``plan_budget``: the evaluations of the listed modules, each evolved for all
  its generations (mu + lambda, then lambda per generation): 92,100 for the
  biped walk, 184,200 for the trot, 23,040 for the MuJoCo trot (mu 20,
  lambda 140, 40 generations); the default evaluation budget of every
  method.  Growth may run out of it before its extra modules (``max_modules``)
  or, when its plan restarts stalled modules (``growth.restarts``), before its
  listed ones: every method gets the same evaluations.

``mujoco_trot`` is a physics body (``torchgrow.bodies.mujoco``): closed loop,
fitness in metres forward, no known maximum (``max_fitness`` None), so its
comparison ranks the methods by their final best fitness.

Only single-stage tasks are supported: a fixed network cannot be deconstrained
(5.5), so a curriculum has no fixed-topology counterpart yet.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

from torchgrow.bodies import Body
from torchgrow.config import ConfigError, Settings, validate
from torchgrow.config_tree import config_dir

CONF_DIR = config_dir()
"""The project's Hydra config tree (``torchgrow.config_tree``)."""

TASKS: dict[str, str] = {
    "biped_walk": "biped walk {L},{R}, 180 positions, range 1, SADM (6.2, Fig. 6-10)",
    "quadruped_trot": "quadruped trot {FL,RR},{FR,RL}, hips only, SADM (6.3, Fig. 6-13, C.1)",
    "vision_3x3": "vision stage 2, the 3x3 block and its 4 patterns, McCulloch-Pitts neurons (8.2, Fig. 8-8)",
    "biped_walk_stride": "biped walk, 180 positions, range 1, SADM, knee-lock reset at 18, hearing its hips "
    "(the stride rule, beyond the thesis)",
    "quadruped_trot_stride": "quadruped trot, hips only, SADM, knee-lock reset at 18, hearing its hips "
    "(the stride rule, beyond the thesis)",
    "mujoco_trot": "MuJoCo quadruped, 1-DOF hips on the 50-position pulse actuator, SADM, metres forward in 5 s "
    "(physics, beyond the thesis)",
    "mujoco_trot_fast": "MuJoCo quadruped as mujoco_trot, the hip counter moving 4 positions a step on a 1 N m servo "
    "(body.slew 4, body.hip_force 1): headroom under the kinematic ceiling (physics, beyond the thesis)",
}
"""Task name (an experiment config) -> what it is."""


@dataclass(frozen=True)
class Task:
    """An experiment config validated into settings, and the numbers the comparison derives from it."""

    name: str
    settings: Settings

    @property
    def body(self) -> Body:
        """The body every method is scored on."""
        return self.settings.body

    @property
    def max_fitness(self) -> float | None:
        """The body's theoretical maximum fitness, None where none is known (a physics body)."""
        top = self.settings.body.max_fitness
        return None if top is None else float(top)

    @property
    def ceiling(self) -> float | None:
        """The body's kinematic ceiling on its distance (m), None for a body without one (``distance_limit``)."""
        return self.settings.body.describe().get("distance_limit_m")

    @property
    def fitness_unit(self) -> str | None:
        """The unit of the body's fitness where it has one: "m" (metres forward) for a physics body."""
        return "m" if self.settings.body.describe().get("physics") else None

    @property
    def grown_size(self) -> int:
        """Neurons of the modules the growth plan lists: the thesis' final network (6.2, 6.3)."""
        plan = self.settings.growth
        return sum(plan.size_of(k) for k in range(self.listed_modules))

    @property
    def plan_budget(self) -> int:
        """Evaluations of the listed modules: per module mu + lambda, then lambda a generation (5.6)."""
        es, plan = self.settings.es, self.settings.growth
        return self.listed_modules * (es.mu + es.lam + plan.generations * es.lam)

    @property
    def listed_modules(self) -> int:
        """Modules the growth plan lists (all it allows when it lists none)."""
        plan = self.settings.growth
        return min(plan.n_modules, len(plan.module_sizes) or plan.n_modules)

    def with_seed(self, seed: int) -> Settings:
        """The task's settings with ``seed`` (every random draw of a run derives from it)."""
        return replace(self.settings, seed=seed)


def load_task(name: str, *, overrides: list[str] | None = None) -> Task:
    """Compose and validate the experiment config of task ``name`` (``+experiment=name`` plus ``overrides``)."""
    if name not in TASKS:
        raise ConfigError(f"task={name!r}: unknown task; expected one of: {', '.join(TASKS)}")
    from hydra import compose, initialize_config_dir

    from torchgrow.schema import register_bodies

    register_bodies()
    with initialize_config_dir(config_dir=str(CONF_DIR), version_base=None):
        cfg = compose(config_name="config", overrides=[f"+experiment={name}", "quiet=true", *(overrides or [])])
    settings = validate(cfg)
    if len(settings.stages) > 1:
        raise ConfigError(f"task={name!r} is a curriculum of {len(settings.stages)} stages; baselines need one body")
    return Task(name, settings)
