"""Stride or shuffle on the results page: how many seeds of a legged experiment stride, and the median gait (6.2).

A run's gait is its summary's ``gait`` entry (``body_report``, ``torchgrow/bodies/legged/gait.py``)
or, for a summary written before there was one, recomputed from its network file.
"""

from __future__ import annotations

from torchgrow.report.modules import span


def run_gait(run: dict) -> tuple[dict | None, bool]:
    """The gait report of a run's best network and whether it was recomputed (5.4, 6.2, 6.3).

    The summary's ``gait`` where it has one; else, for a step-counting legged
    body (its recorded description names legs and a contact band), the report
    (``body_report``) of the network in ``network.json`` simulated again on that
    body.  (None, False) without one.
    """
    if "gait" in run:
        return run["gait"], False
    path = run["_dir"] / "network.json"
    if not path.exists():
        return None, False
    from torchgrow.bodies import is_body, make_body
    from torchgrow.engine import simulate_network
    from torchgrow.network.file import load_network

    network, data = load_network(path)
    info = data.get("body") or {}
    if not is_body(info.get("name")) or "legs" not in info or "contact" not in info:
        return None, False
    body = make_body(info["name"], **info.get("settings", {}))
    sim = simulate_network(network, body)
    gait = sim.report(body)
    return (gait, True) if gait else (None, False)


def stride_lines(runs: list[dict], median_run: dict) -> list[str]:
    """Stride or shuffle (``bodies.legged.gait``): how many seeds stride, the mean strokes, the median run's gait.

    Only for runs whose gait reports say it (``word``); empty otherwise.
    """
    found = [(r, *run_gait(r)) for r in runs]
    legged = [(r, g, again) for r, g, again in found if g and "word" in g]
    if not legged:
        return []
    strides = sum(g["word"] == "stride" for _, g, _ in legged)
    strokes = [g["mean_stroke"] for _, g, _ in legged]
    line = (
        f"Gait: stride in {strides} of {len(legged)} seeds (a mean stroke below 5 positions is a shuffle); "
        f"mean stroke {span(strokes, '{:.1f}')} positions."
    )
    median = next((g for r, g, _ in legged if r is median_run), None)
    if median is not None:
        legs, duty = "/".join(median["duty_factor"]), "/".join(f"{d:.2f}" for d in median["duty_factor"].values())
        offset = median.get("phase_offset")
        phase = "" if offset is None else f", phase offset {offset:.2f}"
        line += (
            f" Median run (seed {median_run['seed']}): {median['word']}, mean stroke {median['mean_stroke']:g} "
            f"positions, duty factor {legs} {duty}{phase}."
        )
    again = [str(r["seed"]) for r, _, recomputed in legged if recomputed]
    if again:
        line += f" Recomputed from the network files of seeds {', '.join(again)} (summaries without `gait`)."
    return [line, ""]
