"""Figures drawn like the thesis': leg positions over time (Figs. 6-3 to 6-18),
fitness against modules (Figs. 6-3 d, 6-10 d) and the connection graph (Fig. 6-11).

One concept per module: ``legs`` (leg traces and per-pattern panels), ``graph``
(the connection graph), ``fitness`` (fitness curves), ``vision`` and ``relay``
(the figures of the vision and integration bodies), ``body`` (the figure of a
body's candidate, dispatched on the body's class) and ``save``.  Every name is
re-exported here: ``from torchgrow.figures import leg_trace_figure``.
"""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")

from torchgrow.figures.body import body_figure, body_legs_figure  # noqa: E402
from torchgrow.figures.fitness import fitness_per_module_figure, sweep_figure  # noqa: E402
from torchgrow.figures.graph import network_graph_figure  # noqa: E402
from torchgrow.figures.legs import LEG_NAMES, ZOOM, gait_panels_figure, leg_trace_figure  # noqa: E402
from torchgrow.figures.relay import relay_figure  # noqa: E402
from torchgrow.figures.save import save_figure  # noqa: E402
from torchgrow.figures.vision import vision_figure  # noqa: E402

__all__ = [
    "LEG_NAMES",
    "ZOOM",
    "body_figure",
    "body_legs_figure",
    "fitness_per_module_figure",
    "gait_panels_figure",
    "leg_trace_figure",
    "network_graph_figure",
    "relay_figure",
    "save_figure",
    "sweep_figure",
    "vision_figure",
]
