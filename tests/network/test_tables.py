"""The thesis' Tables 1 and 2 (6.2) from a network: inspection functions, ``scripts/tables.py``, graph export.

The golden text ``tests/golden/thesis_2-2-3.tables.txt`` is what ``tables.py``
prints for the hand-built network of the thesis' Table 2 (``tests/golden/thesis_network.py``).
After a deliberate change of the layout, rewrite it with
``TORCHGROW_UPDATE_GOLDEN=1 python -m pytest tests/network/test_tables.py`` and review the diff.
"""

from __future__ import annotations

import io
import os
import re
import subprocess
import sys
from pathlib import Path

import pytest
import torch

from tests.conftest import HANG_GUARD_S
from tests.golden.thesis_network import TABLE_1, TABLE_2, thesis_network
from torchgrow.cli.tables import run
from torchgrow.network.file import save_network
from torchgrow.network.modular import ModularNetwork
from torchgrow.network.module import GrowthModule
from torchgrow.network.tables import connection_table, connections, module_of, module_table, parameter_table, to_dot

ROOT = Path(__file__).resolve().parents[2]
GOLDEN = ROOT / "tests" / "golden" / "thesis_2-2-3.tables.txt"


@pytest.fixture
def network_file(tmp_path, monkeypatch) -> Path:
    monkeypatch.chdir(tmp_path)
    body = {"name": "biped", "actuator": 180, "steps": 500}
    return save_network(Path("thesis_2-2-3.json"), thesis_network(), placement="free", body=body)


def _run(*argv: str) -> tuple[int, str]:
    out = io.StringIO()
    return run(list(argv), stream=out), out.getvalue()


@pytest.mark.integration  # a subprocess
def test_inspect_script_output_matches_the_golden_text(network_file):
    proc = subprocess.run(
        [sys.executable, str(ROOT / "scripts" / "tables.py"), str(network_file)],
        capture_output=True,
        text=True,
        timeout=HANG_GUARD_S,
    )
    assert proc.returncode == 0, proc.stderr
    if os.environ.get("TORCHGROW_UPDATE_GOLDEN"):
        GOLDEN.write_text(proc.stdout)
    assert proc.stdout == GOLDEN.read_text()


def _rows(text: str, title: str) -> dict[int, str]:
    block = text.split(title, 1)[1].split("\n\n", 1)[0].splitlines()[3:]
    return {int(line.split()[0]): line for line in block if re.match(r"^\d", line)}


def test_thesis_numbering_reproduces_tables_1_and_2_of_section_6_2(network_file):
    code, text = _run(str(network_file), "--number-from", "1")
    assert code == 0 and "numbered from 1 as in the thesis" in text
    modules = _rows(text, "Table 1")
    assert {m: [int(v) for v in re.findall(r"\d+", row.split("  ", 1)[1])[:-1]] for m, row in modules.items()} == {
        m: ids for m, ids in TABLE_1.items()
    }
    table = _rows(text, "Table 2")
    got = {n: [int(v) for v in re.findall(r"\d+", row.split(maxsplit=2)[2])] for n, row in table.items()}
    assert got == TABLE_2
    # the output module's connections from the newer modules are starred (the thesis' bold entries)
    assert table[1].split(maxsplit=2)[2] == "2, 4*, 5*, 7*"


def test_connections_lists_only_connections_that_are_on_with_their_origin():
    net = thesis_network()
    conns = connections(net)
    assert len(conns) == sum(len(v) for v in TABLE_2.values()) == net.n_connections()
    drive = next(c for c in conns if c.target == 0 and c.source == 6)
    assert drive.module == 3 and drive.later and not drive.sensor
    own = next(c for c in conns if c.target == 6 and c.source == 0)
    assert own.module == 3 and not own.later
    assert module_of(net) == [1, 1, 2, 2, 3, 3, 3]
    # switching a status gene off removes the connection from every table
    net.growth_modules[2].status_out[0, 2] = False
    assert not any(c.target == 0 and c.source == 6 for c in connections(net))
    assert "1, 3*, 4*\n" in connection_table(net) + "\n"


def _sensor_network() -> ModularNetwork:
    net = ModularNetwork(neuron="mp", n_sensors=2)
    module = GrowthModule(
        neuron="mp",
        start=0,
        n_sensors=2,
        params={},
        w_in=torch.tensor([[0.5, -0.25, 1.0]]),
        status_in=torch.tensor([[True, False, True]]),
        permit_in=torch.ones(1, 3, dtype=torch.bool),
        w_out=torch.zeros(0, 1),
        status_out=torch.zeros(0, 1, dtype=torch.bool),
        permit_out=torch.zeros(0, 1, dtype=torch.bool),
    )
    net.add_module(module.freeze(), outputs=[0])
    return net


def test_sensors_are_listed_as_sources_and_models_without_parameters_are_said_so():
    net = _sensor_network()
    table = connection_table(net, weights=True)
    assert "0          1       s0 (+0.500), 0 (+1.000)" in table and "sK is sensor K" in table
    assert "Neuron model" in module_table(net) and "mp" in module_table(net)
    assert "mp: no parameters, only weights evolve" in parameter_table(net)
    dot = to_dot(net)
    assert 's0 [label="s0", shape=box' in dot and "s0 -> n0" in dot and "s1 -> n0" not in dot


def test_dot_and_png_export_and_nothing_is_overwritten(network_file):
    code, text = _run(str(network_file), "--dot", "g.dot", "--png", "g.png")
    assert code == 0 and "graph (DOT): g.dot" in text
    dot = Path("g.dot").read_text()
    assert dot.startswith('digraph "thesis_2-2-3"') and dot.count("subgraph cluster_") == 3
    assert dot.count(" -> n") == net_connections() and "n0 -> a0" in dot
    assert Path("g.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    before = Path("g.dot").read_bytes()
    code, _ = _run(str(network_file), "--dot", "g.dot")
    assert code == 2 and Path("g.dot").read_bytes() == before


def net_connections() -> int:
    return thesis_network().n_connections()


@pytest.mark.parametrize("content", [None, "{not json", '{"format": "torchgrow-network", "version": 99}'])
def test_bad_network_files_exit_2_with_one_line(tmp_path, capsys, content):
    path = tmp_path / "bad.json"
    if content is not None:
        path.write_text(content)
    code, out = _run(str(path))
    err = capsys.readouterr().err
    assert code == 2 and out == ""
    assert err.startswith("error: ") and err.count("\n") == 1 and str(path) in err
