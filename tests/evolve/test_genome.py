"""GenomeSpec: gene layout, decoding to dense tensors and to GrowthModules (thesis 5.2, 5.3, 6.2)."""

from __future__ import annotations

import pytest
import torch

from torchgrow.evolve.genome import Candidates, GenomeSpec, Population
from torchgrow.network.modular import ModularNetwork
from torchgrow.network.module import GrowthModule
from torchgrow.network.placement import Placement

CPU = torch.device("cpu")


def _gen(seed: int = 0) -> torch.Generator:
    return torch.Generator().manual_seed(seed)


def _add(net: ModularNetwork, placement: str, n: int, seed: int, n_actuators: int = 2) -> GenomeSpec:
    """Evolve nothing: add genome 0 of a random population as the next frozen module."""
    spec = GenomeSpec(net, Placement(placement), n, n_actuators)
    pop = spec.sample(3, _gen(seed), status_p=0.6, device=CPU)
    net.add_module(spec.to_module(pop, 0).freeze(), outputs=spec.outputs)
    return spec


@pytest.fixture
def net2() -> ModularNetwork:
    """Two frozen modules on one sensor: 2 neurons (first), then 2 neurons (free)."""
    net = ModularNetwork(neuron="sadm", n_sensors=1)
    _add(net, "free", 2, seed=1)
    _add(net, "free", 2, seed=2)
    return net


def _distinct_pop(spec: GenomeSpec, p: int, status: torch.Tensor | None = None) -> Population:
    """Real genes with distinct non-zero values (gene g of candidate c is 1 + c*100 + g)."""
    real = 1.0 + torch.arange(p, dtype=torch.float32)[:, None] * 100 + torch.arange(spec.n_real, dtype=torch.float32)
    if status is None:
        status = torch.ones(p, spec.n_status, dtype=torch.bool)
    return Population(real, status)


# --------------------------------------------------------------------------- layout


def test_layout_of_the_first_module():
    net = ModularNetwork(neuron="sadm")
    spec = GenomeSpec(net, Placement("free"), 2, 2)
    # 3 params * 2 neurons + 2*2 recurrent weights
    assert spec.n_param_genes == 6
    assert (spec.n_in, spec.n_out) == (4, 0)
    assert spec.n_real == 10
    assert spec.n_status == 4
    assert spec.start == 0
    assert spec.outputs == [0, 1]


@pytest.mark.parametrize(
    ("placement", "n_in", "n_out"),
    [
        # new module of 3 on 1 sensor + 4 neurons: permit_in (3, 1+4+3), permit_out (4, 3)
        ("free", 3 * 8, 4 * 3),
        ("rear", 3 * (2 + 3), 2 * 3),  # previous module (2) + itself (3); drives the previous module
        ("front", 3 * (2 + 3), 0),
    ],
)
def test_layout_counts(net2, placement, n_in, n_out):
    spec = GenomeSpec(net2, Placement(placement), 3, 2)
    assert (spec.n_in, spec.n_out) == (n_in, n_out)
    assert spec.n_in == int(spec.permit_in.sum()) and spec.n_out == int(spec.permit_out.sum())
    assert spec.n_real == 3 * 3 + n_in + n_out
    assert spec.n_status == n_in + n_out
    assert spec.lower.shape == spec.upper.shape == spec.init_lower.shape == spec.init_upper.shape == (spec.n_real,)


def test_bounds_param_major_then_weights():
    spec = GenomeSpec(ModularNetwork(neuron="sadm"), Placement("free"), 2, 2)
    # T, T, P, P, alpha, alpha, then 4 weights
    assert spec.lower.tolist() == [-10.0, -10.0, -10.0, -10.0, 0.0, 0.0] + [-10.0] * 4
    assert spec.upper[:4].tolist() == [10.0] * 4
    assert bool((spec.upper[4:6] < 1.0).all())  # alpha < 1
    assert spec.upper[6:].tolist() == [10.0] * 4
    assert spec.init_lower.tolist() == [-5.0, -5.0, -5.0, -5.0, 0.0, 0.0] + [-0.5] * 4
    assert spec.init_upper.tolist() == pytest.approx([1.0, 1.0, 1.0, 1.0, 0.99, 0.99] + [0.5] * 4)


def test_mp_has_only_weight_genes():
    net = ModularNetwork(neuron="mp", n_sensors=2)
    spec = GenomeSpec(net, Placement("free"), 2, 2)
    assert spec.n_param_genes == 0
    assert spec.n_real == spec.n_status == 2 * 4
    pop = spec.sample(4, _gen(), status_p=1.0, device=CPU)
    cand = spec.decode(pop)
    assert cand.params == {}
    assert cand.w_n.shape == (4, 2, 2) and cand.w_s.shape == (4, 2, 2)


# --------------------------------------------------------------------------- decode


def test_decode_shapes(net2):
    spec = GenomeSpec(net2, Placement("free"), 3, 2)
    pop = spec.sample(5, _gen(), status_p=0.5, device=CPU)
    cand = spec.decode(pop)
    assert isinstance(cand, Candidates)
    assert cand.w_n.shape == (5, 7, 7)
    assert cand.w_s.shape == (5, 7, 1)
    assert set(cand.params) == {"T", "P", "alpha"}
    assert all(v.shape == (5, 7) for v in cand.params.values())
    assert cand.outputs == [0, 1]


def test_decode_gene_positions_first_module():
    # first module, 2 neurons, 1 sensor: in genes row-major over [sensor, n0, n1]
    net = ModularNetwork(neuron="sadm", n_sensors=1)
    spec = GenomeSpec(net, Placement("free"), 2, 2)
    real = torch.tensor([[0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 1.0, 2.0, 3.0, 4.0, 5.0, 6.0]])
    cand = spec.decode(Population(real, torch.ones(1, 6, dtype=torch.bool)))
    assert torch.equal(cand.params["T"], real[:, 0:2])
    assert torch.equal(cand.params["P"], real[:, 2:4])
    assert torch.equal(cand.params["alpha"], real[:, 4:6])
    # neuron 0 hears sensor (1), n0 (2), n1 (3); neuron 1 hears sensor (4), n0 (5), n1 (6)
    assert cand.w_s.tolist() == [[[1.0], [4.0]]]
    assert cand.w_n.tolist() == [[[2.0, 3.0], [5.0, 6.0]]]


def test_decode_gene_positions_free_module(net2):
    spec = GenomeSpec(net2, Placement("free"), 3, 2)
    pop = _distinct_pop(spec, 2)
    cand = spec.decode(pop)
    st, s, n = 4, 1, 3
    for c in range(2):
        genes = pop.real[c]
        for i in range(n):
            for k, name in enumerate(("T", "P", "alpha")):
                assert cand.params[name][c, st + i] == genes[k * n + i]
            # in row of new neuron i: [sensor | neurons 0..6]
            base = 9 + i * (s + st + n)
            assert cand.w_s[c, st + i, 0] == genes[base]
            assert torch.equal(cand.w_n[c, st + i, :], genes[base + 1 : base + 1 + st + n])
        # out genes follow, row-major over permit_out (earlier neuron r, new neuron j)
        base = 9 + spec.n_in
        for r in range(st):
            assert torch.equal(cand.w_n[c, r, st:], genes[base + r * n : base + (r + 1) * n])


def test_decode_rear_places_only_permitted_weights(net2):
    spec = GenomeSpec(net2, Placement("rear"), 3, 2)
    pop = _distinct_pop(spec, 3)
    cand = spec.decode(pop)
    new_rows = cand.w_n[:, 4:, :]
    assert bool((cand.w_s[:, 4:, :] == 0).all())  # no sensors
    assert bool((new_rows[:, :, :2] == 0).all())  # not module 1
    assert bool((new_rows[:, :, 2:] != 0).all())  # module 2 and itself
    assert bool((cand.w_n[:, :2, 4:] == 0).all())  # does not drive module 1
    assert bool((cand.w_n[:, 2:4, 4:] != 0).all())  # drives module 2


def test_status_off_connections_contribute_exactly_zero(net2):
    spec = GenomeSpec(net2, Placement("free"), 3, 2)
    g = _gen(4)
    status = torch.rand(6, spec.n_status, generator=g) < 0.5
    pop = _distinct_pop(spec, 6, status)
    cand = spec.decode(pop)
    weights_in = torch.cat([cand.w_s[:, 4:, :], cand.w_n[:, 4:, :]], 2)  # (P, 3, S+N), permit_in layout
    got_in = weights_in[:, spec.in_idx[0], spec.in_idx[1]]
    got_out = cand.w_n[:, :4, 4:][:, spec.out_idx[0], spec.out_idx[1]]
    got = torch.cat([got_in, got_out], 1)  # (P, n_status), gene order
    genes = pop.real[:, spec.n_param_genes :]
    assert torch.equal(got[~status], torch.zeros(int((~status).sum())))
    assert torch.equal(got[status], genes[status])
    # all off: the new module adds nothing at all
    off = spec.decode(Population(pop.real, torch.zeros_like(status)))
    assert bool((off.w_s[:, 4:] == 0).all()) and bool((off.w_n[:, 4:] == 0).all())
    assert bool((off.w_n[:, :, 4:] == 0).all())


@pytest.mark.parametrize("placement", ["free", "rear", "front"])
def test_frozen_part_equals_network_dense(placement):
    # three frozen modules, the second one driving the first, then a new module
    net = ModularNetwork(neuron="sadm", n_sensors=2)
    _add(net, "free", 2, seed=1)
    _add(net, "free", 3, seed=2)
    _add(net, "rear", 2, seed=3)
    w_s0, w_n0, params0 = net.dense()
    assert bool((w_n0[:2, 2:5] != 0).any())  # frozen outgoing weights exist
    spec = GenomeSpec(net, Placement(placement), 2, 2)
    pop = spec.sample(4, _gen(5), status_p=0.5, device=CPU)
    cand = spec.decode(pop)
    st = 7
    for c in range(4):
        assert torch.equal(cand.w_n[c, :st, :st], w_n0)
        assert torch.equal(cand.w_s[c, :st], w_s0)
        for k, v in params0.items():
            assert torch.equal(cand.params[k][c, :st], v)
    # and the new parameters are the genomes'
    assert torch.equal(cand.params["T"][:, st:], pop.real[:, 0:2])
    assert torch.equal(cand.params["alpha"][:, st:], pop.real[:, 4:6])


def test_decoded_outputs_follow_the_placement(net2):
    pop_size = 2
    for placement, outputs in (("free", [0, 1]), ("rear", [0, 1]), ("front", [4, 5])):
        spec = GenomeSpec(net2, Placement(placement), 3, 2)
        cand = spec.decode(spec.sample(pop_size, _gen(), status_p=0.5, device=CPU))
        assert cand.outputs == outputs


# --------------------------------------------------------------------------- to_module


@pytest.mark.parametrize("placement", ["free", "rear", "front"])
def test_to_module_matches_decoded_rows(net2, placement):
    spec = GenomeSpec(net2, Placement(placement), 3, 2)
    pop = spec.sample(5, _gen(8), status_p=0.5, device=CPU)
    cand = spec.decode(pop)
    for i in (0, 3):
        module = spec.to_module(pop, i)
        assert isinstance(module, GrowthModule)
        assert (module.start, module.size, module.end, module.n_sensors) == (4, 3, 7, 1)
        assert not module.frozen
        eff_in, eff_out = module.effective_in(), module.effective_out()
        assert torch.equal(eff_in[:, :1], cand.w_s[i, 4:, :])
        assert torch.equal(eff_in[:, 1:], cand.w_n[i, 4:, :])
        assert torch.equal(eff_out, cand.w_n[i, :4, 4:])
        for k, v in module.params().items():
            assert torch.equal(v, cand.params[k][i, 4:])
        assert module.n_connections() == int(pop.status[i].sum())
        assert torch.equal(module.permit_in, spec.permit_in)
        assert torch.equal(module.permit_out, spec.permit_out)


def test_to_module_keeps_raw_weights_of_absent_connections(net2):
    spec = GenomeSpec(net2, Placement("free"), 3, 2)
    status = torch.zeros(1, spec.n_status, dtype=torch.bool)
    status[0, ::2] = True
    pop = _distinct_pop(spec, 1, status)
    module = spec.to_module(pop, 0)
    genes = pop.real[0, spec.n_param_genes :]
    raw = torch.cat([module.w_in[spec.in_idx], module.w_out[spec.out_idx]])
    assert torch.equal(raw, genes)  # every gene kept, on or off
    flags = torch.cat([module.status_in[spec.in_idx], module.status_out[spec.out_idx]])
    assert torch.equal(flags, status[0])
    assert bool((module.effective_in()[~module.status_in] == 0).all())


def test_adding_the_module_reproduces_the_candidate(net2):
    # after net.add_module(spec.to_module(pop, i)), the network's dense view is candidate i
    for placement in ("free", "rear", "front"):
        net = ModularNetwork(neuron="sadm", n_sensors=1)
        for m in net2.growth_modules:
            net.add_module(m)
        net.outputs = list(net2.outputs)
        spec = GenomeSpec(net, Placement(placement), 3, 2)
        pop = spec.sample(4, _gen(9), status_p=0.5, device=CPU)
        cand = spec.decode(pop)
        net.add_module(spec.to_module(pop, 2).freeze(), outputs=spec.outputs)
        w_s, w_n, params = net.dense()
        assert torch.equal(w_s, cand.w_s[2])
        assert torch.equal(w_n, cand.w_n[2])
        for k, v in params.items():
            assert torch.equal(v, cand.params[k][2])
        assert net.outputs == cand.outputs
        assert net.module_sizes == [2, 2, 3]


# --------------------------------------------------------------------------- sample and with_init


def test_sample_respects_initial_ranges_and_status_p(net2):
    spec = GenomeSpec(net2, Placement("free"), 3, 2)
    pop = spec.sample(2000, _gen(10), status_p=0.3, device=CPU)
    assert len(pop) == 2000
    assert bool((pop.real >= spec.init_lower).all()) and bool((pop.real <= spec.init_upper).all())
    # uniform: spread over the whole range
    assert bool((pop.real.min(0).values < spec.init_lower + 0.05 * (spec.init_upper - spec.init_lower)).all())
    assert bool((pop.real.max(0).values > spec.init_upper - 0.05 * (spec.init_upper - spec.init_lower)).all())
    assert 0.28 < float(pop.status.float().mean()) < 0.32


def test_sample_is_seeded(net2):
    spec = GenomeSpec(net2, Placement("free"), 3, 2)
    a = spec.sample(8, _gen(1), status_p=0.5, device=CPU)
    b = spec.sample(8, _gen(1), status_p=0.5, device=CPU)
    c = spec.sample(8, _gen(2), status_p=0.5, device=CPU)
    assert torch.equal(a.real, b.real) and torch.equal(a.status, b.status)
    assert not torch.equal(a.real, c.real)


def test_with_init_overrides_and_sample_respects_them(net2):
    spec = GenomeSpec(net2, Placement("rear"), 3, 2)
    default_lo, default_hi = spec.init_lower.clone(), spec.init_upper.clone()
    same = spec.with_init({"T": (0.5, 0.75), "alpha": (0.25, 0.25)})
    assert same is spec
    assert spec.init_lower[:3].tolist() == [0.5] * 3 and spec.init_upper[:3].tolist() == [0.75] * 3
    assert spec.init_lower[6:9].tolist() == [0.25] * 3 and spec.init_upper[6:9].tolist() == [0.25] * 3
    # P and the weights keep their defaults; the hard bounds are untouched
    assert torch.equal(spec.init_lower[3:6], default_lo[3:6]) and torch.equal(spec.init_upper[3:6], default_hi[3:6])
    assert torch.equal(spec.init_lower[9:], default_lo[9:]) and torch.equal(spec.init_upper[9:], default_hi[9:])
    pop = spec.sample(500, _gen(3), status_p=0.5, device=CPU)
    T, P, alpha = pop.real[:, 0:3], pop.real[:, 3:6], pop.real[:, 6:9]
    assert bool((T >= 0.5).all()) and bool((T <= 0.75).all())
    assert bool((alpha == 0.25).all())  # a single value starts every neuron there
    assert bool((P >= -5.0).all()) and bool((P <= 1.0).all()) and float(P.min()) < -4.0
    w = pop.real[:, 9:]
    assert bool((w.abs() <= 0.5).all())


def test_with_init_ignores_unknown_and_empty_overrides(net2):
    spec = GenomeSpec(net2, Placement("free"), 3, 2)
    lo, hi = spec.init_lower.clone(), spec.init_upper.clone()
    spec.with_init({})
    spec.with_init({"nosuch": (0.0, 1.0)})
    assert torch.equal(spec.init_lower, lo) and torch.equal(spec.init_upper, hi)


def test_mmm_sample_has_about_ten_percent_sigmoid_units():
    net = ModularNetwork(neuron="mmm", n_sensors=1)
    spec = GenomeSpec(net, Placement("free"), 4, 2)
    pop = spec.sample(5000, _gen(12), status_p=0.5, device=CPU)
    t1 = pop.real[:, 4:8]  # K, t1, t2, theta: param-major, 4 neurons each
    share = float((t1 < 1.0).float().mean())  # 20000 units
    assert 0.07 < share < 0.13
    assert bool((t1 >= -10.0).all()) and bool((t1 <= 100.0).all())
    # the other genes are not touched by the hook
    others = torch.cat([pop.real[:, :4], pop.real[:, 8:]], 1)
    lo = torch.cat([spec.init_lower[:4], spec.init_lower[8:]])
    hi = torch.cat([spec.init_upper[:4], spec.init_upper[8:]])
    assert bool((others >= lo).all()) and bool((others <= hi).all())
    cand = spec.decode(pop)
    assert torch.equal(cand.params["t1"], t1)


def test_clamp_keeps_genes_within_bounds():
    spec = GenomeSpec(ModularNetwork(neuron="sadm"), Placement("free"), 2, 2)
    real = torch.tensor([[-50.0, 50.0, 0.0, 3.0, -1.0, 2.0, 11.0, -11.0, 0.25, 10.0]])
    got = spec.clamp(real)
    assert got[0, :4].tolist() == [-10.0, 10.0, 0.0, 3.0]
    assert float(got[0, 4]) == 0.0 and 0.9999 < float(got[0, 5]) < 1.0
    assert got[0, 6:].tolist() == [10.0, -10.0, 0.25, 10.0]


# --------------------------------------------------------------------------- Population


def test_population_take_cat_len():
    real = torch.arange(12, dtype=torch.float32).reshape(4, 3)
    status = torch.tensor([[True, False], [False, False], [True, True], [False, True]])
    pop = Population(real, status)
    assert len(pop) == 4
    sub = pop.take(torch.tensor([2, 0]))
    assert sub.real.tolist() == [[6.0, 7.0, 8.0], [0.0, 1.0, 2.0]]
    assert sub.status.tolist() == [[True, True], [True, False]]
    both = Population.cat([sub, pop])
    assert len(both) == 6
    assert torch.equal(both.real[2:], real) and torch.equal(both.status[:2], sub.status)


def test_user_t1_range_is_not_mixed_with_sigmoid_units():
    spec = GenomeSpec(ModularNetwork(neuron="mmm"), Placement("free"), 50, 2).with_init({"t1": (5.0, 5.0)})
    pop = spec.sample(200, torch.Generator().manual_seed(0), status_p=0.5, device=torch.device("cpu"))
    t1 = pop.real[:, 50:100]
    assert torch.all(t1 == 5.0)
    default = GenomeSpec(ModularNetwork(neuron="mmm"), Placement("free"), 50, 2).with_init({"t1": (1.0, 100.0)})
    pop = default.sample(200, torch.Generator().manual_seed(0), status_p=0.5, device=torch.device("cpu"))
    assert 0.05 < float((pop.real[:, 50:100] < 1).float().mean()) < 0.15
