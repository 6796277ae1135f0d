"""Golden tests of the neuron models (thesis 5.2, 8.2) and the neuron registry.

Every expected trajectory below was worked out by hand from the model equations;
the arithmetic is written next to each literal.  All inputs are chosen so that
the intermediate values are exact binary fractions (float32 represents them
exactly), hence most comparisons are exact.
"""

from __future__ import annotations

import pytest
import torch

from torchgrow.network.neurons import (
    FIRING_LEVEL,
    MMM,
    MP,
    NEURONS,
    SADM,
    NeuronModel,
    ParamSpec,
    get_neuron,
    mmm_step,
    mp_step,
    sadm_step,
)


def _t(*values: float) -> torch.Tensor:
    return torch.tensor(values, dtype=torch.float32)


def _run(step, inputs, params, state, out=None):
    """Feed ``inputs`` (one tensor per step) through ``step``; return outputs and states per step."""
    ys, states = [], []
    for s in inputs:
        y, state = step(s, params, state, out=out)
        ys.append(y.clone())
        states.append(tuple(x.clone() for x in state))
    return ys, states


# --------------------------------------------------------------------------- SADM


def _sadm_params(alpha: float, T: float, P: float, n: int = 1) -> dict[str, torch.Tensor]:
    return {"alpha": torch.full((n,), alpha), "T": torch.full((n,), T), "P": torch.full((n,), P)}


def test_sadm_constant_input_golden_trajectory():
    # s = 1, alpha = 0.5, T = 1.2, P = 2, V(0) = 0
    # k=1: U = 1 + 0.5*0        = 1.0     1.0 > 1.2? no  -> Y=0, V = 1.0
    # k=2: U = 1 + 0.5*1.0      = 1.5     yes            -> Y=1, V = 1.5 - 2 = -0.5
    # k=3: U = 1 + 0.5*(-0.5)   = 0.75    no             -> Y=0, V = 0.75
    # k=4: U = 1 + 0.5*0.75     = 1.375   yes            -> Y=1, V = 1.375 - 2 = -0.625
    # k=5: U = 1 + 0.5*(-0.625) = 0.6875  no             -> Y=0, V = 0.6875
    # k=6: U = 1 + 0.5*0.6875   = 1.34375 yes            -> Y=1, V = -0.65625
    params = _sadm_params(0.5, 1.2, 2.0)
    ys, states = _run(sadm_step, [_t(1.0)] * 6, params, SADM.init_state((1,), params["T"]))
    assert [float(y) for y in ys] == [0.0, 1.0, 0.0, 1.0, 0.0, 1.0]
    assert [float(v) for (v,) in states] == [1.0, -0.5, 0.75, -0.625, 0.6875, -0.65625]
    assert all(y.dtype == torch.float32 for y in ys)


def test_sadm_time_varying_input_accumulates_then_leaks():
    # s = 0.5, 0.5, 0.5, 0, 0; alpha = 0.75, T = 1, P = 1
    # k=1: U = 0.5                        -> Y=0, V = 0.5
    # k=2: U = 0.5 + 0.75*0.5   = 0.875   -> Y=0, V = 0.875
    # k=3: U = 0.5 + 0.75*0.875 = 1.15625 -> Y=1, V = 1.15625 - 1 = 0.15625
    # k=4: U = 0 + 0.75*0.15625 = 0.1171875   -> Y=0, V = 0.1171875
    # k=5: U = 0.75*0.1171875   = 0.087890625 -> Y=0, V = 0.087890625
    params = _sadm_params(0.75, 1.0, 1.0)
    inputs = [_t(0.5), _t(0.5), _t(0.5), _t(0.0), _t(0.0)]
    ys, states = _run(sadm_step, inputs, params, (torch.zeros(1),))
    assert [float(y) for y in ys] == [0.0, 0.0, 1.0, 0.0, 0.0]
    assert [float(v) for (v,) in states] == [0.5, 0.875, 0.15625, 0.1171875, 0.087890625]


def test_sadm_threshold_is_strict():
    # U == T exactly does not fire (G[z] = 1 only for z > 0): s = 1, alpha = 0, T = 1 -> U = 1, Y = 0, V = 1.
    y, (v,) = sadm_step(_t(1.0), _sadm_params(0.0, 1.0, 5.0), (torch.zeros(1),))
    assert float(y) == 0.0 and float(v) == 1.0
    # just above: s = 1.5 -> U = 1.5 > 1, Y = 1, V = 1.5 - 5 = -3.5
    y, (v,) = sadm_step(_t(1.5), _sadm_params(0.0, 1.0, 5.0), (torch.zeros(1),))
    assert float(y) == 1.0 and float(v) == -3.5


def test_sadm_negative_feedback_gain_raises_potential_after_a_spike():
    # P < 0 (allowed: bounds [-10, 10]) adds to V after a spike.
    # s = 1, alpha = 0.5, T = 0.5, P = -1
    # k=1: U = 1            -> Y=1, V = 1 + 1 = 2
    # k=2: U = 1 + 0.5*2 = 2 -> Y=1, V = 3
    # k=3: U = 1 + 1.5 = 2.5 -> Y=1, V = 3.5
    ys, states = _run(sadm_step, [_t(1.0)] * 3, _sadm_params(0.5, 0.5, -1.0), (torch.zeros(1),))
    assert [float(y) for y in ys] == [1.0, 1.0, 1.0]
    assert [float(v) for (v,) in states] == [2.0, 3.0, 3.5]


def test_sadm_batch_broadcasting_per_neuron_params():
    # batch (2, 3): params of shape (3,) broadcast over the batch row.
    #   neuron 0: alpha .5, T 1,  P 1;  neuron 1: alpha 0, T .5, P 2;  neuron 2: alpha .25, T -1, P .5
    params = {"alpha": _t(0.5, 0.0, 0.25), "T": _t(1.0, 0.5, -1.0), "P": _t(1.0, 2.0, 0.5)}
    s = torch.tensor([[1.0, 1.0, 0.0], [0.5, 0.25, -2.0]])
    # row 0, n0 (s=1):   U=1 -> 0, V=1 | U=1.5 -> 1, V=.5 | U=1.25 -> 1, V=.25
    # row 0, n1 (s=1):   U=1 > .5 -> 1, V=-1 every step (alpha 0)
    # row 0, n2 (s=0):   U=0 > -1 -> 1, V=-.5 | U=-.125 -> 1, V=-.625 | U=-.15625 -> 1, V=-.65625
    # row 1, n0 (s=.5):  U=.5 -> 0, V=.5 | U=.75 -> 0 | U=.875 -> 0
    # row 1, n1 (s=.25): U=.25 -> 0, V=.25 every step
    # row 1, n2 (s=-2):  U=-2 -> 0, V=-2 | U=-2.5 -> 0 | U=-2.625 -> 0
    expected_y = [
        [[0.0, 1.0, 1.0], [0.0, 0.0, 0.0]],
        [[1.0, 1.0, 1.0], [0.0, 0.0, 0.0]],
        [[1.0, 1.0, 1.0], [0.0, 0.0, 0.0]],
    ]
    expected_v = [
        [[1.0, -1.0, -0.5], [0.5, 0.25, -2.0]],
        [[0.5, -1.0, -0.625], [0.75, 0.25, -2.5]],
        [[0.25, -1.0, -0.65625], [0.875, 0.25, -2.625]],
    ]
    ys, states = _run(sadm_step, [s] * 3, params, SADM.init_state((2, 3), s))
    for k in range(3):
        assert ys[k].shape == (2, 3)
        assert torch.equal(ys[k], torch.tensor(expected_y[k]))
        assert torch.equal(states[k][0], torch.tensor(expected_v[k]))


def test_sadm_batch_params_per_candidate():
    # params of shape (P, N) = (2, 1): one value per candidate, same input s = 1.
    # cand 0: alpha 0, T 0.5, P 1 -> U=1 -> Y=1, V=0
    # cand 1: alpha 0, T 2,   P 1 -> U=1 -> Y=0, V=1
    params = {"alpha": torch.zeros(2, 1), "T": torch.tensor([[0.5], [2.0]]), "P": torch.ones(2, 1)}
    y, (v,) = sadm_step(torch.ones(2, 1), params, (torch.zeros(2, 1),))
    assert torch.equal(y, torch.tensor([[1.0], [0.0]]))
    assert torch.equal(v, torch.tensor([[0.0], [1.0]]))


def test_sadm_out_argument_receives_float_output():
    # Same trajectory as the constant-input golden test, through the ``out=`` path.
    params = _sadm_params(0.5, 1.2, 2.0)
    out = torch.full((1,), 7.0)
    state = (torch.zeros(1),)
    got_y, got_v = [], []
    for _ in range(6):
        y, state = sadm_step(_t(1.0), params, state, out=out)
        assert y.data_ptr() == out.data_ptr()
        assert out.dtype == torch.float32
        got_y.append(float(out))
        got_v.append(float(state[0]))
    assert got_y == [0.0, 1.0, 0.0, 1.0, 0.0, 1.0]
    assert got_v == [1.0, -0.5, 0.75, -0.625, 0.6875, -0.65625]


def test_sadm_out_argument_batched():
    params = {"alpha": _t(0.5, 0.0, 0.25), "T": _t(1.0, 0.5, -1.0), "P": _t(1.0, 2.0, 0.5)}
    s = torch.tensor([[1.0, 1.0, 0.0], [0.5, 0.25, -2.0]])
    out = torch.empty(2, 3)
    y, (v,) = sadm_step(s, params, (torch.zeros(2, 3),), out=out)
    # first step of the broadcasting test above
    assert torch.equal(out, torch.tensor([[0.0, 1.0, 1.0], [0.0, 0.0, 0.0]]))
    assert torch.equal(v, torch.tensor([[1.0, -1.0, -0.5], [0.5, 0.25, -2.0]]))


# --------------------------------------------------------------------------- MMM


def _mmm_params(K, t1, t2, theta) -> dict[str, torch.Tensor]:
    def vec(x):
        return torch.tensor(x if isinstance(x, list) else [x], dtype=torch.float32)

    return {"K": vec(K), "t1": vec(t1), "t2": vec(t2), "theta": vec(theta)}


def test_mmm_pulse_fires_then_refractory_then_retriggers():
    # t1 = 2, t2 = 3, K = 0.5, theta = 0.5, constant s = 1 (A stays above theta).
    # A: 1, 1 + .5 = 1.5, 1.75, 1.875, 1.9375, 1.96875, 1.984375, 1.9921875
    # k=1: idle, A > theta -> trigger: on=2, off=3; on -> +1, on=1
    # k=2: on=1 -> +1, on=0
    # k=3: off=3 -> -1, off=2   (A > theta, but refractory)
    # k=4: off=2 -> -1, off=1
    # k=5: off=1 -> -1, off=0
    # k=6: idle, trigger again: on=2, off=3 -> +1, on=1
    # k=7: +1, on=0
    # k=8: -1, off=2
    params = _mmm_params(0.5, 2.0, 3.0, 0.5)
    ys, states = _run(mmm_step, [_t(1.0)] * 8, params, MMM.init_state((1,), params["K"]))
    assert [float(y) for y in ys] == [1.0, 1.0, -1.0, -1.0, -1.0, 1.0, 1.0, -1.0]
    assert [float(a) for a, _, _ in states] == [1.0, 1.5, 1.75, 1.875, 1.9375, 1.96875, 1.984375, 1.9921875]
    assert [float(on) for _, on, _ in states] == [1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0]
    assert [float(off) for _, _, off in states] == [3.0, 3.0, 2.0, 1.0, 0.0, 3.0, 3.0, 2.0]


def test_mmm_leaky_integration_reaches_threshold_and_floors_times():
    # K = 0.5, theta = 1.2, s = 0.75; t1 = 1.9 -> floor 1 on-step, t2 = 2.5 -> floor 2 off-steps.
    # A: 0.75, 0.75 + .375 = 1.125, 0.75 + .5625 = 1.3125, 1.40625, 1.453125, 1.4765625
    # k=1: A=.75 <= 1.2, idle -> -1
    # k=2: A=1.125 <= 1.2     -> -1
    # k=3: A=1.3125 > 1.2 -> trigger: on=1, off=2 -> +1, on=0
    # k=4: off=2 -> -1, off=1
    # k=5: off=1 -> -1, off=0
    # k=6: idle, A > theta -> +1
    params = _mmm_params(0.5, 1.9, 2.5, 1.2)
    ys, states = _run(mmm_step, [_t(0.75)] * 6, params, MMM.init_state((1,), params["K"]))
    assert [float(y) for y in ys] == [-1.0, -1.0, 1.0, -1.0, -1.0, 1.0]
    assert [float(a) for a, _, _ in states] == [0.75, 1.125, 1.3125, 1.40625, 1.453125, 1.4765625]


def test_mmm_pulse_runs_its_length_even_if_activity_drops():
    # t1 = 3, t2 = 1, K = 0, theta = 0.5; s = 1, then -5 for four steps.
    # k=1: A=1 > .5 -> trigger on=3, off=1 -> +1 (on 2)
    # k=2: A=-5, on=2 -> +1 (on 1)
    # k=3: on=1 -> +1 (on 0)
    # k=4: off=1 -> -1 (off 0)
    # k=5: idle, A=-5 -> -1
    params = _mmm_params(0.0, 3.0, 1.0, 0.5)
    inputs = [_t(1.0)] + [_t(-5.0)] * 4
    ys, _ = _run(mmm_step, inputs, params, MMM.init_state((1,), params["K"]))
    assert [float(y) for y in ys] == [1.0, 1.0, 1.0, -1.0, -1.0]


def test_mmm_zero_off_time_fires_every_step():
    # t1 = 1, t2 = 0 (no refractory), K = 0, theta = 0, s = 1: each step idle at start -> +1 every step.
    # t1 = 1.0 exactly is a pulse unit (t1 >= 1), not a sigmoid.
    params = _mmm_params(0.0, 1.0, 0.0, 0.0)
    ys, _ = _run(mmm_step, [_t(1.0)] * 4, params, MMM.init_state((1,), params["K"]))
    assert [float(y) for y in ys] == [1.0, 1.0, 1.0, 1.0]


def test_mmm_idle_output_is_minus_one():
    # never above threshold -> -1 every step, counters untouched.
    params = _mmm_params(0.5, 5.0, 5.0, 10.0)
    ys, states = _run(mmm_step, [_t(1.0)] * 3, params, MMM.init_state((1,), params["K"]))
    assert [float(y) for y in ys] == [-1.0, -1.0, -1.0]
    assert all(float(on) == 0.0 and float(off) == 0.0 for _, on, off in states)


def test_mmm_sigmoid_unit_numerically():
    # t1 = 0.5 < 1 -> sigmoid unit; K = 0.5, s = 1, 1, 0
    # A: 1, 1 + .5 = 1.5, 0 + .75 = 0.75
    # O = 1/(1+e^-A): e^-1 = 0.3678794412 -> 0.7310585786
    #                 e^-1.5 = 0.2231301601 -> 0.8175744762
    #                 e^-0.75 = 0.4723665527 -> 0.6791786992
    params = _mmm_params(0.5, 0.5, 3.0, -100.0)  # theta far below: a pulse unit would trigger
    ys, states = _run(mmm_step, [_t(1.0), _t(1.0), _t(0.0)], params, MMM.init_state((1,), params["K"]))
    got = torch.stack(ys).flatten()
    assert torch.allclose(got, _t(0.7310585786, 0.8175744762, 0.6791786992), atol=1e-6, rtol=0)
    assert [float(a) for a, _, _ in states] == [1.0, 1.5, 0.75]
    # a sigmoid unit never enters the pulse counters
    assert all(float(on) == 0.0 and float(off) == 0.0 for _, on, off in states)


def test_mmm_mixed_batch_pulse_and_sigmoid_with_out():
    # neuron 0: pulse t1 = 2, t2 = 1, K = 0, theta = 0; neuron 1: sigmoid (t1 = -3), K = 0.
    # s = [2, 0] constant.
    # n0: +1, +1, -1, +1 (trigger, on, off, retrigger)
    # n1: A = 0 each step -> sigmoid(0) = 0.5
    params = _mmm_params([0.0, 0.0], [2.0, -3.0], [1.0, 1.0], [0.0, 0.0])
    out = torch.empty(2)
    state = MMM.init_state((2,), out)
    got = []
    for _ in range(4):
        y, state = mmm_step(_t(2.0, 0.0), params, state, out=out)
        assert y.data_ptr() == out.data_ptr()
        got.append(out.tolist())
    assert got == [[1.0, 0.5], [1.0, 0.5], [-1.0, 0.5], [1.0, 0.5]]


# --------------------------------------------------------------------------- MP


def test_mp_sign_of_input():
    # O = +1 iff sigmoid(s) > 0.5 iff s > 0; s = 0 -> sigmoid 0.5 not > 0.5 -> -1
    s = _t(-2.0, -1e-6, 0.0, 1e-6, 3.0)
    y, state = mp_step(s, {}, ())
    assert y.tolist() == [-1.0, -1.0, -1.0, 1.0, 1.0]
    assert y.dtype == torch.float32
    assert state == ()


def test_mp_out_argument_and_batch():
    s = torch.tensor([[0.5, -0.5], [0.0, 4.0]])
    out = torch.empty(2, 2)
    y, state = mp_step(s, {}, (), out=out)
    assert y.data_ptr() == out.data_ptr()
    assert out.tolist() == [[1.0, -1.0], [-1.0, 1.0]]
    assert state == ()
    # the input is left alone
    assert s.tolist() == [[0.5, -0.5], [0.0, 4.0]]


def test_mp_is_memoryless():
    # the same input gives the same output at every step
    ys, states = _run(mp_step, [_t(1.0, -1.0)] * 3, {}, MP.init_state((2,), torch.zeros(1)))
    assert all(y.tolist() == [1.0, -1.0] for y in ys)
    assert all(st == () for st in states)


# --------------------------------------------------------------------------- registry and specs


def test_registry_names_and_models():
    assert list(NEURONS) == ["sadm", "mmm", "mp"]
    assert get_neuron("sadm") is SADM
    assert get_neuron("mmm") is MMM
    assert get_neuron("mp") is MP
    assert get_neuron("sadm").step is sadm_step
    assert get_neuron("mmm").step is mmm_step
    assert get_neuron("mp").step is mp_step
    assert isinstance(SADM, NeuronModel)


def test_registry_unknown_name_lists_known_ones():
    with pytest.raises(KeyError, match="nosuch") as err:
        get_neuron("nosuch")
    for name in ("sadm", "mmm", "mp"):
        assert name in str(err.value)


def test_model_parameter_names_and_state_sizes():
    assert [p.name for p in SADM.params] == ["T", "P", "alpha"]
    assert [p.name for p in MMM.params] == ["K", "t1", "t2", "theta"]
    assert MP.params == ()
    assert (SADM.n_state, MMM.n_state, MP.n_state) == (1, 3, 0)
    assert (SADM.rest_output, MMM.rest_output, MP.rest_output) == (0.0, -1.0, -1.0)
    assert FIRING_LEVEL == 0.5


def test_param_lookup_and_unknown_param():
    assert SADM.param("alpha").bounds == (0.0, 1.0)
    with pytest.raises(KeyError, match="T, P, alpha"):
        SADM.param("beta")
    with pytest.raises(KeyError, match="none"):
        MP.param("T")


def test_alpha_upper_bound_is_open():
    alpha = SADM.param("alpha")
    assert alpha.upper_open
    assert alpha.high < 1.0
    assert alpha.high > 0.9999  # the largest float32 below 1, not some arbitrary margin
    assert torch.tensor(alpha.high, dtype=torch.float32) < 1.0
    assert alpha.describe_bounds() == "[0, 1)"


def test_closed_bounds():
    T = SADM.param("T")
    assert not T.upper_open
    assert T.high == 10.0
    assert T.describe_bounds() == "[-10, 10]"
    assert MMM.param("t1").describe_bounds() == "[-10, 100]"
    spec = ParamSpec("x", init=(0.0, 1.0), bounds=(-2.5, 3.0), upper_open=True)
    assert spec.high < 3.0
    assert spec.describe_bounds() == "[-2.5, 3)"


def test_init_state_shapes_and_dtype():
    like = torch.zeros(1, dtype=torch.float64)
    for model in (SADM, MMM, MP):
        state = model.init_state((2, 3), like)
        assert isinstance(state, tuple)
        assert len(state) == model.n_state
        for x in state:
            assert x.shape == (2, 3)
            assert x.dtype == torch.float64
            assert torch.count_nonzero(x) == 0


def test_mmm_sample_hook_makes_about_ten_percent_sigmoid():
    g = torch.Generator().manual_seed(1234)
    n = 20000
    t1 = 1.0 + 99.0 * torch.rand(n, generator=g)  # MMM's initial t1 range [1, 100]
    params = {"K": torch.rand(n, generator=g), "t1": t1, "t2": torch.zeros(n), "theta": torch.zeros(n)}
    hooked = MMM.sample_hook(params, g)
    sigmoid = hooked["t1"] < 1.0
    share = float(sigmoid.float().mean())
    assert 0.07 < share < 0.13
    # sigmoid units are redrawn inside [-10, 1); the others keep their t1
    assert bool((hooked["t1"][sigmoid] >= -10.0).all())
    assert torch.equal(hooked["t1"][~sigmoid], t1[~sigmoid])
    # other parameters are passed through; the input dict is not modified
    assert hooked["K"] is params["K"]
    assert params["t1"] is t1 and bool((t1 >= 1.0).all())
    # the redrawn values spread over the low range (not a single constant)
    assert float(hooked["t1"][sigmoid].min()) < -9.0 and float(hooked["t1"][sigmoid].max()) > 0.0


def test_mmm_sample_hook_is_seeded():
    def draw(seed):
        g = torch.Generator().manual_seed(seed)
        t1 = torch.full((500,), 50.0)
        return MMM.sample_hook({"t1": t1}, g)["t1"]

    assert torch.equal(draw(7), draw(7))
    assert not torch.equal(draw(7), draw(8))


def test_sadm_and_mp_have_no_sample_hook():
    assert SADM.sample_hook is None
    assert MP.sample_hook is None
