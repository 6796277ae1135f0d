"""A candidate drawn the way its body is drawn: figures dispatch on the body's class (5.4, 8.2).

``body_figure`` is a ``functools.singledispatch`` function keyed on the body's
class: a figure that is drawn from a body's data registers here
(``@body_figure.register``), so the bodies know nothing of the figures and the
figures import the bodies, never the other way round.  A body registered
nowhere gets None: the leg trace (``body_legs_figure``), drawn from the body's
``LegLayout`` where it has one.
"""

from __future__ import annotations

from functools import singledispatch

import torch
from matplotlib.figure import Figure

from torchgrow.bodies.base import Body
from torchgrow.bodies.dual import DualGaitBody
from torchgrow.bodies.integration import IntegrationBody
from torchgrow.bodies.layout import LegLayout
from torchgrow.bodies.vision import VisionBody
from torchgrow.figures.legs import gait_panels_figure, leg_trace_figure
from torchgrow.figures.relay import relay_figure
from torchgrow.figures.vision import vision_figure


@singledispatch
def body_figure(body: Body, positions: torch.Tensor, *, title: str = "") -> Figure | None:
    """The body's own figure of one candidate's positions, or None for the leg trace (5.4).

    Dispatches on the class of ``body``; a body with no figure registered here gets None.
    """
    return None


@body_figure.register(VisionBody)
def _vision_body_figure(body: VisionBody, positions: torch.Tensor, *, title: str = "") -> Figure:
    """Each pattern beside the leg pattern produced and the target (Figs. 8-4, 8-8, 8-9, 8.2).

    ``positions`` is one network's rollout positions, (1, K, 4): the legs that fired.
    """
    return vision_figure(body, positions[0] > 0.5, title=title)


@body_figure.register(DualGaitBody)
def _dual_gait_body_figure(body: DualGaitBody, positions: torch.Tensor, *, title: str = "") -> Figure:
    """Leg positions under each switch position, one panel per gait (Fig. 7-12); ``positions`` (T, K, legs)."""
    return gait_panels_figure(
        positions,
        [f"switch: {g}" for g in body.gaits],
        contact=body.legs.leg_range,
        full_range=body.legs.full_range,
        legs=body.legs.names,
        title=title,
    )


@body_figure.register(IntegrationBody)
def _integration_body_figure(body: IntegrationBody, positions: torch.Tensor, *, title: str = "") -> Figure:
    """Outputs against the selected gait's outputs, one panel per gait (Figs. 8-11, 8-12); positions (T, K, 2)."""
    return relay_figure(positions > 0.5, body.targets(), [f"selects {g}" for g in body.gaits], title=title)


def body_legs_figure(body: Body, positions: torch.Tensor, *, title: str = "") -> Figure:
    """The body's own figure of one candidate (``body_figure``), or ``leg_trace_figure`` with its band (5.4).

    The traces are named by the body's legs and coloured by its gait groups (``LegLayout``); a body
    without legs (``Body.legs`` None) gets unnamed traces with no band.
    """
    own = body_figure(body, positions, title=title)
    if own is not None:
        return own
    layout = body.legs if body.legs is not None else LegLayout(())
    legs = list(layout.names)
    named = len(legs) == positions.shape[-1]
    labels = [f"{leg} leg" for leg in legs] if named else None
    groups, names = None, None
    if named and layout.groups:
        groups = [[legs.index(leg) for leg in group] for group in layout.groups]
        names = ["+".join(group) for group in layout.groups]
    return leg_trace_figure(
        positions,
        contact=layout.leg_range,
        full_range=layout.full_range,
        title=title,
        labels=labels,
        groups=groups,
        group_names=names,
    )
