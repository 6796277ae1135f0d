"""Figures drawn like the thesis': leg traces, fitness against modules, the connection graph, sweeps."""

from __future__ import annotations

import matplotlib.pyplot as plt
import pytest
import torch
from matplotlib.patches import Circle, FancyArrowPatch

from tests.golden.thesis_network import thesis_network
from torchgrow.bodies import Biped, Body, DualGaitBody, Quadruped, Rollout, VisionBody
from torchgrow.figures import (
    body_figure,
    body_legs_figure,
    fitness_per_module_figure,
    leg_trace_figure,
    network_graph_figure,
    save_figure,
    sweep_figure,
)
from torchgrow.network.tables import module_colour


@pytest.fixture(autouse=True)
def _close_figures():
    yield
    plt.close("all")


def test_leg_trace_of_a_body_shades_its_ground_contact_band_and_labels_the_legs(tmp_path):
    positions = torch.stack([torch.arange(500) % 180, 180 - torch.arange(500) % 180], dim=1)
    fig = body_legs_figure(Biped(actuator=180), positions, title="2 modules")
    ax = fig.axes[0]
    band = [p for p in ax.patches if p.get_label() == "ground contact"]
    assert len(band) == 1 and ax.get_ylim() == (-2, 182)
    assert [t.get_text() for t in ax.get_legend().get_texts()] == ["ground contact", "left leg", "right leg"]
    path = save_figure(fig, tmp_path / "legs.png")
    assert path.stat().st_size > 5000


def test_leg_trace_zooms_into_the_last_40_steps_so_a_one_position_shuffle_shows():
    steps = 500
    left = torch.tensor([t if t <= 10 else (11 if t % 2 else 10) for t in range(1, steps + 1)])
    positions = torch.stack([left, torch.cat([torch.zeros(1, dtype=left.dtype), left[:-1]])], dim=1)
    fig = body_legs_figure(Biped(actuator=50, steps=steps), positions)
    main, zoom = fig.axes
    assert zoom.get_xlim() == (461, 500) and zoom.get_ylim() == (8.5, 12.5)  # the 10 <-> 11 steps fill it
    assert zoom.get_title() == "zoom: steps 461-500" and len(zoom.lines) == 2
    assert list(zoom.lines[0].get_ydata()) == left[460:].float().tolist()
    assert main.get_ylim() == (-2, 52)
    short = leg_trace_figure(positions[:40], contact=(10, 40))
    assert len(short.axes) == 1
    assert len(leg_trace_figure(positions, zoom=None).axes) == 1


def test_leg_trace_colours_the_legs_by_gait_group_and_names_the_groups():
    positions = torch.stack([torch.arange(100) % 40] * 4, dim=1)
    fig = body_legs_figure(Quadruped(actuator=50, steps=100), positions)
    main = fig.axes[0]
    legend = main.get_legend()
    assert [t.get_text() for t in legend.get_texts()] == ["ground contact", "FL leg", "FR leg", "RL leg", "RR leg"]
    assert legend.get_title().get_text() == "gait groups: FL+RR | FR+RL"
    colour = {line.get_label(): line.get_color() for line in main.lines}
    style = {line.get_label(): line.get_linestyle() for line in main.lines}
    assert colour["FL leg"] == colour["RR leg"] != colour["FR leg"] == colour["RL leg"]
    assert style["FL leg"] != style["RR leg"] and style["FR leg"] != style["RL leg"]


def test_a_vision_candidate_is_drawn_as_its_patterns_and_leg_patterns_by_dispatch_on_the_body():
    body = VisionBody(grid=3, present="all")
    fired = torch.tensor([[[1.0, 0.0, 1.0, 0.0], [1.0, 1.0, 1.0, 1.0], [1.0, 1.0, 1.0, 1.0], [0.0, 0.0, 0.0, 0.0]]])
    fig = body_legs_figure(body, fired, title="stage 2")
    assert len(fig.axes) == 2 * len(body.patterns) and fig.get_suptitle() == "stage 2"
    assert [ax.get_title() for ax in fig.axes[:4]] == ["go right", "go left", "go forward", "retreat"]
    assert [ax.get_title() for ax in fig.axes[4:]] == ["1010: correct", "0101: wrong", "1111: correct", "0000: correct"]
    assert body_figure.dispatch(VisionBody) is not body_figure.dispatch(Body)  # the figures dispatch on the body


def test_a_body_registered_nowhere_gets_the_leg_trace_and_a_registered_one_its_own_figure():
    class Drawn(Biped):
        pass

    @body_figure.register(Drawn)
    def _drawn(body: Drawn, positions: torch.Tensor, *, title: str = "") -> object:
        return ("own figure", title)

    assert body_figure(Drawn(actuator=50), torch.zeros(20, 2), title="t") == ("own figure", "t")
    assert body_legs_figure(Drawn(actuator=50), torch.zeros(20, 2), title="t") == ("own figure", "t")
    assert body_figure(Biped(actuator=50), torch.zeros(20, 2)) is None
    assert not hasattr(Body, "figure")
    dual = DualGaitBody()
    fig = body_legs_figure(dual, torch.zeros(20, 2, 2), title="dual")
    assert [ax.get_title() for ax in fig.axes] == [f"switch: {g}" for g in dual.gaits]


class Unlegged(Body):
    """A body of one's own without legs (``Body.legs`` None)."""

    n_actuators, steps = 2, 20

    def rollout(self, fire: torch.Tensor) -> Rollout:
        return Rollout(fire.float().sum((0, 2)), fire.float())

    @property
    def max_fitness(self) -> float:
        return 40.0


def test_a_body_without_legs_gets_unnamed_traces_without_a_band():
    fig = body_legs_figure(Unlegged(), torch.zeros(20, 2), title="mine")
    ax = fig.axes[0]
    assert Unlegged().legs is None and len(ax.lines) == 2
    assert not [p for p in ax.patches if p.get_label() == "ground contact"]
    assert ax.get_legend().get_title().get_text() == ""  # no gait groups to name


def test_every_figure_name_of_the_old_module_is_importable_from_the_package():
    import torchgrow.figures as figures

    old = {"LEG_NAMES", "ZOOM", "leg_trace_figure", "body_legs_figure", "fitness_per_module_figure"}
    old |= {"network_graph_figure", "sweep_figure", "gait_panels_figure", "relay_figure", "vision_figure"}
    assert old | {"save_figure", "body_figure"} == set(figures.__all__)
    assert all(callable(getattr(figures, name)) for name in figures.__all__ if name.islower())


def test_fitness_per_module_marks_discarded_modules_and_the_maximum():
    fig = fitness_per_module_figure([2, 2, 3], [261, 350, 340], max_fitness=454, kept=[True, True, False])
    ax = fig.axes[0]
    assert [t.get_text() for t in ax.get_xticklabels()] == ["2", "2:2", "2:2:3"]
    labels = [t.get_text() for t in ax.get_legend().get_texts()]
    assert labels == ["best fitness", "discarded module", "maximum 454"]
    hollow = ax.lines[1]
    assert list(hollow.get_xdata()) == [3] and hollow.get_markerfacecolor() == "white"
    assert ax.get_ylabel() == "best fitness"
    plain = fitness_per_module_figure([2], [10.0], name="return")
    assert [t.get_text() for t in plain.axes[0].get_legend().get_texts()] == ["best fitness"]
    assert plain.axes[0].get_ylabel() == "best fitness (return)"


def test_graph_draws_every_neuron_and_every_connection_coloured_by_module():
    net = thesis_network()
    fig = network_graph_figure(net)
    ax = fig.axes[0]
    circles = [p for p in ax.patches if isinstance(p, Circle)]
    arrows = [p for p in ax.patches if isinstance(p, FancyArrowPatch)]
    assert len(circles) == net.n_neurons and len(arrows) == net.n_connections()
    assert {t.get_text() for t in ax.texts} >= {str(i) for i in range(7)} | {"left leg", "right leg"}
    legend = [t.get_text() for t in ax.get_legend().get_texts()]
    assert legend[:3] == ["module 1 (2)", "module 2 (2)", "module 3 (3)"]
    from matplotlib.colors import to_hex

    assert to_hex(circles[4].get_facecolor()) == module_colour(3)
    thesis = network_graph_figure(net, first_id=1)
    assert "7" in {t.get_text() for t in thesis.axes[0].texts} and "neuron ids from 1" in thesis.axes[0].get_title()


def test_sweep_figure_uses_a_numeric_axis_for_numbers_and_ticks_for_the_rest():
    numeric = sweep_figure(["3", "1", "2"], [30.0, 10.0, 20.0], [6, 2, 4], max_fitness=454, xlabel="seed")
    top, bottom = numeric.axes
    assert list(top.lines[0].get_xdata()) == [1.0, 2.0, 3.0] and list(top.lines[0].get_ydata()) == [10, 20, 30]
    assert bottom.get_xlabel() == "seed" and top.get_ylabel() == "best fitness"
    plans = sweep_figure(["[2]", "[2,2]"], [39.0, 48.0], [2, 4], xlabel="growth.module_sizes")
    assert [t.get_text() for t in plans.axes[1].get_xticklabels()] == ["[2]", "[2,2]"]


def test_the_dashboard_pngs_linked_from_the_docs_exist_and_are_small():
    import re
    from pathlib import Path

    root = Path(__file__).resolve().parents[2]
    links = set()
    for page in (root / "README.md", *(root / "docs").glob("*.md")):
        base = page.parent
        links |= {
            (base / link).resolve() for link in re.findall(r"\]\(((?:docs/)?img/[\w.-]+\.png)\)", page.read_text())
        }
    assert len(links) >= 6
    for path in links:
        assert path.read_bytes()[:4] == b"\x89PNG" and path.stat().st_size < 150_000, path
