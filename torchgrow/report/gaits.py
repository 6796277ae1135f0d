"""Each gait's fitness after each module beside the thesis' Table 2 (8.3), for the results page."""

from __future__ import annotations

import json
from pathlib import Path

from torchgrow.report.claims import claim


def gait_rows(run_dir: Path) -> list[tuple[str, dict[str, float]]]:
    """Each gait's fitness after each module of the last stage (8.3's Table 2), from the run's network file.

    The network after module m is its first m modules (growth only adds frozen
    modules), resimulated on the body that ``network.json`` records; only for
    bodies that score several gaits (``gait_fitness``).  Empty otherwise.
    """
    path = run_dir / "network.json"
    if not path.exists():
        return []
    from torchgrow.bodies import is_body, make_body
    from torchgrow.bodies.dual import DualGaitBody
    from torchgrow.bodies.integration import IntegrationBody
    from torchgrow.engine import simulate_network
    from torchgrow.network.file import network_from_dict

    data = json.loads(path.read_text())
    info = data.get("body") or {}
    if not is_body(info.get("name")):
        return []
    body = make_body(info["name"], **info.get("settings", {}))
    if not isinstance(body, (DualGaitBody, IntegrationBody)):  # the bodies that score each gait apart
        return []
    rows = []
    for m in range(1, len(data["modules"]) + 1):
        net = network_from_dict({**data, "modules": data["modules"][:m], "outputs": []}, source=str(path))
        if any(o >= net.n_neurons for o in data["outputs"]):
            continue  # the outputs are on a later module (front placement)
        net.outputs = list(data["outputs"])
        sim = simulate_network(net, body)
        fire = sim.outputs[..., net.outputs] > 0.5
        sizes = ":".join(str(mod["size"]) for mod in data["modules"][:m])
        rows.append((sizes, {g: float(v[0]) for g, v in body.gait_fitness(fire).items()}))
    return rows


def gait_section(name: str, run: dict, rows: list[tuple[str, dict[str, float]]] | None = None) -> list[str]:
    """Markdown table of each gait's fitness per module of the median run, beside the thesis' (Table 2 of 8.3).

    ``rows`` are ``gait_rows`` of the run's directory unless given; the thesis'
    column is the claims table's (``Claim.gaits``).
    """
    rows = gait_rows(run["_dir"]) if rows is None else rows
    if not rows:
        return []
    gaits = list(rows[0][1])
    found = claim(name)
    thesis = list(found.gaits) if found else []
    head = "| modules | " + " | ".join(gaits) + " | total |"
    if thesis:
        head += " thesis (" + ", ".join(gaits) + ", total) |"
    lines = [
        f"Per-gait fitness after each module (seed {run['seed']}, the median run):",
        "",
        head,
        "|" + "---|" * (len(gaits) + 2 + (1 if thesis else 0)),
    ]
    for k, (sizes, fit) in enumerate(rows):
        cells = " | ".join(f"{fit[g]:g}" for g in gaits)
        ref = f" {', '.join(map(str, thesis[k]))} |" if k < len(thesis) else (" |" if thesis else "")
        lines.append(f"| {sizes} | {cells} | {sum(fit.values()):g} |{ref}")
    return [*lines, ""]
