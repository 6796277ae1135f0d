"""How a run searched and placed its modules (thesis 5.3, 6.4, 8.3): moved to ``torchgrow.report.notes``.

Kept so that ``from torchgrow.cli.run_notes import es_line, placement_line`` goes on working.
"""

from torchgrow.report.notes import es_line, hydra_config, per_stage, placement_line, restarts_note

__all__ = ["es_line", "hydra_config", "per_stage", "placement_line", "restarts_note"]
