"""A run's configuration: Hydra's schemas, the checks, and the frozen ``Settings`` they give.

* ``tree``: where the config tree (``conf/``) is, installed or in a checkout;
* ``plans``: ``GrowthPlan`` (module sizes, plateau, restarts) and ``CheckpointPlan``;
* ``schema``: the structured configs Hydra composes against;
* ``settings``: ``Settings`` and ``Stage``, what a validated run is;
* ``validation``: ``validate``, config to ``Settings``, every range checked.
"""

from torchgrow.config.validation import ConfigError, Settings, Stage, validate

__all__ = ["ConfigError", "Settings", "Stage", "validate"]
