"""Property-based fuzzing of the network-file loader (hypothesis).

Truncated, bit-flipped, wrong-version and hand-edited files must all raise the
documented ``NetworkFileError``; nothing else may escape, and a changed file is
accepted only when it still describes a valid network (re-saving it gives the
same text, i.e. the edit was not silently dropped or misread).
"""

from __future__ import annotations

import json

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from omegaconf import OmegaConf

from tests.conftest import tiny_config
from torchgrow.config.validation import validate
from torchgrow.growth import grow_network
from torchgrow.network.file import NetworkFileError, load_network, network_to_json, save_network

pytestmark = pytest.mark.integration  # fuzz (hypothesis)

FUZZ = settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])


@pytest.fixture(scope="module")
def saved(tmp_path_factory):
    net = grow_network(validate(OmegaConf.create(tiny_config(**{"growth.module_sizes": [2, 2]})))).network
    path = save_network(tmp_path_factory.mktemp("fuzz") / "net.json", net)
    return path, path.read_bytes()


def _check(path, data: bytes, original: bytes) -> None:
    path.write_bytes(data)
    try:
        network, meta = load_network(path)
    except NetworkFileError as err:
        assert str(path) in str(err)
        return
    # accepted: it must be a faithful, valid network, reproduced exactly by re-saving
    extra = {
        k: v for k, v in meta.items() if k not in ("format", "version", "neuron", "n_sensors", "outputs", "modules")
    }
    assert _normalised(json.loads(network_to_json(network, **extra))) == _normalised(meta)


def _normalised(meta):
    """The file's content as the float32 tensors hold it (a valid edited float is rounded, not rejected)."""
    if isinstance(meta, dict):
        return {k: _normalised(v) for k, v in meta.items()}
    if isinstance(meta, list):
        return [_normalised(v) for v in meta]
    if isinstance(meta, float):
        return float(np.float32(meta))
    return meta


@FUZZ
@given(cut=st.integers(min_value=0, max_value=10**6))
def test_truncated_files(saved, tmp_path, cut):
    path, original = saved
    _check(tmp_path / "t.json", original[: cut % len(original)], original)


@FUZZ
@given(
    positions=st.lists(st.integers(min_value=0, max_value=10**6), min_size=1, max_size=4),
    bits=st.lists(st.integers(min_value=0, max_value=7), min_size=4, max_size=4),
)
def test_bit_flipped_files(saved, tmp_path, positions, bits):
    path, original = saved
    data = bytearray(original)
    for p, b in zip(positions, bits, strict=False):
        data[p % len(data)] ^= 1 << b
    _check(tmp_path / "b.json", bytes(data), original)


@FUZZ
@given(version=st.one_of(st.integers(), st.text(max_size=5), st.none(), st.floats(allow_nan=True)))
def test_wrong_versions(saved, tmp_path, version):
    path, original = saved
    data = json.loads(original)
    data["version"] = version
    p = tmp_path / "v.json"
    p.write_text(json.dumps(data))
    if version == 1 and not isinstance(version, bool):
        load_network(p)
        return
    with pytest.raises(NetworkFileError, match="version|format"):
        load_network(p)


_values = st.one_of(
    st.none(),
    st.booleans(),
    st.integers(min_value=-(10**9), max_value=10**9),
    st.floats(allow_nan=True, allow_infinity=True),
    st.text(max_size=6),
    st.lists(st.integers(min_value=-3, max_value=30), max_size=3),
    st.dictionaries(st.text(max_size=3), st.integers(), max_size=2),
)


def _paths(obj, prefix=()):
    yield prefix
    if isinstance(obj, dict):
        for k, v in obj.items():
            yield from _paths(v, (*prefix, k))
    elif isinstance(obj, list):
        for i, v in enumerate(obj):
            yield from _paths(v, (*prefix, i))


@FUZZ
@given(data=st.data())
def test_hand_edited_files(saved, tmp_path, data):
    path, original = saved
    doc = json.loads(original)
    paths = [p for p in _paths(doc) if p]
    target = data.draw(st.sampled_from(paths))
    action = data.draw(st.sampled_from(["set", "delete"]))
    node = doc
    for key in target[:-1]:
        node = node[key]
    if action == "delete":
        del node[target[-1]]
    else:
        node[target[-1]] = data.draw(_values)
    _check(tmp_path / "e.json", json.dumps(doc).encode(), original)
