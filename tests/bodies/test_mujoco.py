"""The MuJoCo bodies: the thesis' pulse actuator on servos, closed loop, flips, determinism (5.4, 7.3)."""

from __future__ import annotations

import pytest
import torch

pytest.importorskip("mujoco")

from torchgrow.bodies import body_report, make_body  # noqa: E402
from torchgrow.bodies.mujoco.body import power_strokes  # noqa: E402
from torchgrow.config.validation import ConfigError, validate  # noqa: E402
from torchgrow.engine import network_candidates, run_closed_loop, simulate_network  # noqa: E402
from torchgrow.evolve.genome import GenomeSpec  # noqa: E402
from torchgrow.network.modular import ModularNetwork  # noqa: E402
from torchgrow.network.placement import Placement  # noqa: E402

pytestmark = pytest.mark.integration  # MuJoCo physics

CPU = torch.device("cpu")


def trot(steps: int, *, legs: int = 4, dof: int = 1, lift_on_swing: bool = True, half: int = 50) -> torch.Tensor:
    """A scripted gait (T, 1, A): diagonal pairs (or the two legs) alternate every ``half`` steps.

    With 2 DOF a leg is lifted while it swings forward (``lift_on_swing``) or,
    reversed, while it pushes back.
    """
    phase = (torch.arange(steps) % (2 * half)) < half
    groups = [0, 1, 1, 0] if legs == 4 else [0, 1]
    hips = torch.stack([phase if g == 0 else ~phase for g in groups], 1)
    cols = [hips]
    if dof == 2:
        cols.append(~hips if lift_on_swing else hips)
    return torch.cat(cols, 1)[:, None, :]


def test_firing_moves_the_hip_back_one_position_a_step_and_silence_forward():
    body = make_body("mujoco_quadruped", steps=30, threads=1)
    ep = body.start(1, device=CPU, dtype=torch.float32)
    fire = torch.tensor([[True, True, False, False]])
    for _ in range(5):
        ep.step(fire)
    assert ep.counter.tolist() == [[5, 5, 0, 0]]  # clipped at 0 (fully forward)
    assert ep.ctrl[0, :2].tolist() == pytest.approx([-0.5 + 5 * 0.02] * 2)
    assert ep.ctrl[0, 2:].tolist() == pytest.approx([-0.5, -0.5])
    for _ in range(20):
        ep.step(fire)
    hips = ep.qpos[0, ep.hip_adr]
    assert hips[0] > hips[2] + 0.3 and hips[1] > hips[3] + 0.3  # the fired hips really swung back
    for _ in range(60):
        ep.step(torch.tensor([[True, False, False, False]]))
    assert ep.counter.tolist() == [[50, 0, 0, 0]]  # clipped at N (fully back)


def test_a_scripted_trot_moves_forward_and_the_reversed_lift_moves_back():
    one = make_body("mujoco_quadruped", dof=1, threads=1).rollout(trot(500, half=25))
    assert float(one.fitness[0]) > 0.5 and not bool(one.extras["flipped"][0])  # measured 1.10 m in 5 s
    two = make_body("mujoco_quadruped", dof=2, threads=1)
    forward = float(two.rollout(trot(500, dof=2, half=25)).fitness[0])
    back = float(two.rollout(trot(500, dof=2, half=25, lift_on_swing=False)).fitness[0])
    assert forward > 0.5 and back < -0.2  # feet up on the swing: forward; up on the power stroke: backward
    lunge = torch.zeros(500, 1, 4, dtype=torch.bool)
    lunge[:, 0, [0, 3]] = True  # one pair strokes back once and stays there: a lunge, not a gait
    assert float(make_body("mujoco_quadruped", threads=1).rollout(lunge).fitness[0]) < 0.15
    still = make_body("mujoco_quadruped", dof=1, threads=1).rollout(torch.zeros(300, 1, 4, dtype=torch.bool))
    assert abs(float(still.fitness[0])) < 0.01  # hips parked fully forward: the body stays put


def test_the_mudskipper_drags_itself_forward():
    roll = make_body("mujoco_biped", threads=1).rollout(trot(500, legs=2, half=25))
    assert float(roll.fitness[0]) > 0.3 and not bool(roll.extras["flipped"][0])


def test_a_flipped_body_stops_scoring():
    body = make_body("mujoco_quadruped", steps=40, threads=1)
    ep = body.start(2, device=CPU, dtype=torch.float32)
    fire = trot(40)[:, 0].expand(40, 4)
    for k in range(10):
        ep.step(fire[k].expand(2, 4))
    ep.qpos[1, 3:7] = [0.0, 1.0, 0.0, 0.0]  # candidate 1 turned upside down (180 degrees about x)
    ep.qpos[1, 2] += 0.1
    for k in range(10, 40):
        ep.step(fire[k].expand(2, 4))
    roll = ep.finish()
    assert roll.extras["flipped"].tolist() == [False, True]
    assert float(roll.fitness[1]) != float(roll.extras["distance"][1]) or abs(float(roll.fitness[1])) < 0.05
    assert float(roll.fitness[1]) == pytest.approx(float(ep.frozen[1]))


def test_same_commands_same_bits_at_any_thread_count():
    fire = trot(200).expand(200, 6, 4).clone()
    fire[:, 3] = ~fire[:, 3]
    a = make_body("mujoco_quadruped", threads=1).rollout(fire)
    b = make_body("mujoco_quadruped", threads=2).rollout(fire)
    c = make_body("mujoco_quadruped", threads=2).rollout(fire)
    assert torch.equal(a.fitness, b.fitness) and torch.equal(b.fitness, c.fitness)
    assert torch.equal(a.positions, b.positions)


def test_sensors_feed_the_network_closed_loop():
    body = make_body("mujoco_quadruped", steps=60, sensors=["hip", "contact", "tilt"], threads=1)
    assert body.n_sensors == 4 + 4 + 2
    ep = body.start(3, device=CPU, dtype=torch.float32)
    assert ep.sensors.shape == (3, 10) and bool((ep.sensors.abs() <= 1).all())
    assert ep.sensors[:, 4:8].tolist() == [[-1.0] * 4] * 3  # the body is dropped: no foot touches yet
    for _ in range(40):
        x = ep.step(torch.zeros(3, 4, dtype=torch.bool))
    assert x[:, 4:8].tolist() == [[1.0] * 4] * 3  # settled: all four feet on the ground
    assert x[:, 8:].abs().max() < 0.2  # and the torso about level
    net = ModularNetwork(neuron="sadm", n_sensors=body.n_sensors)
    g = torch.Generator().manual_seed(0)
    spec = GenomeSpec(net, Placement("free"), 4, body.n_actuators, fixed_sensors=True)
    pop = spec.sample(2, g, status_p=0.5, device=CPU)
    cand = spec.decode(pop)
    heard = run_closed_loop(cand, spec.model, 60, body.start(2, device=CPU, dtype=torch.float32))
    deaf = cand.__class__(torch.zeros_like(cand.w_s), cand.w_n, cand.params, cand.outputs, cand.sweep)
    unheard = run_closed_loop(deaf, spec.model, 60, body.start(2, device=CPU, dtype=torch.float32))
    assert heard.shape == (60, 2, 4) and not torch.equal(heard, unheard)


def test_the_engine_scores_a_network_as_the_body_scores_its_commands():
    body = make_body("mujoco_quadruped", steps=80, threads=1)
    net = ModularNetwork(neuron="sadm")
    g = torch.Generator().manual_seed(3)
    spec = GenomeSpec(net, Placement("free"), 4, 4)
    net.add_module(spec.to_module(spec.sample(1, g, status_p=0.6, device=CPU)).freeze(), outputs=spec.outputs)
    sim = simulate_network(net, body)
    fire = sim.outputs[..., network_candidates(net).outputs] > 0.5
    assert torch.equal(body.rollout(fire).fitness, sim.fitness)
    assert body.max_fitness is None
    gait = sim.report(body)
    assert set(gait) == {
        "distance_m",
        "speed_m_s",
        "flipped",
        "hip_sweep",
        "strokes",
        "mean_stroke",
        "strides",
        "ceiling_m",
        "share_of_ceiling",
    }
    assert set(gait["hip_sweep"]) == {"FL", "FR", "RL", "RR"}


@pytest.mark.parametrize(
    ("body", "message"),
    [
        ({"name": "mujoco_quadruped", "dof": 3}, "dof=3"),
        ({"name": "mujoco_biped", "dof": 2}, "dof=2"),
        ({"name": "mujoco_quadruped", "sensors": ["eyes"]}, "sensors=\\['eyes'\\]"),
        ({"name": "mujoco_quadruped", "positions": 1}, "positions=1"),
        ({"name": "mujoco_quadruped", "hip_range": 3.0}, "hip_range=3.0"),
        ({"name": "mujoco_quadruped", "substeps": 0}, "substeps=0"),
        ({"name": "mujoco_quadruped", "hip_force": 0.0}, "hip_force=0.0"),
        ({"name": "mujoco_quadruped", "slew": 0}, "slew=0"),
    ],
)
def test_bad_physics_settings_are_refused_by_name(body, message):
    cfg = {"body": body, "neuron": {"name": "sadm"}, "placement": {"name": "free"}, "es": {}, "growth": {}}
    with pytest.raises(ConfigError, match=message):
        validate(cfg)


def test_power_strokes_count_full_backward_swings_not_shuffles_or_one_lunge():
    shuffle = torch.tensor([45.0, 46, 45, 46, 45, 46, 45] * 10).numpy()
    assert power_strokes(shuffle, 12.5) == []
    lunge = torch.cat([torch.linspace(0, 45, 40), torch.full((400,), 45.0)]).numpy()
    assert power_strokes(lunge, 12.5) == [45.0]
    tri = torch.cat([torch.linspace(5, 40, 36), torch.linspace(40, 5, 36)] * 3).numpy()
    assert power_strokes(tri, 12.5) == [35.0, 35.0, 35.0]
    body = make_body("mujoco_quadruped", threads=1)
    roll = body.rollout(trot(500))
    gait = body_report(body, roll.positions[:, 0], {k: v[:1] for k, v in roll.extras.items()})
    assert gait["strides"] and min(gait["strokes"].values()) >= 4  # the scripted trot: 5 cycles of 100 steps


def test_a_shuffle_and_a_toggling_lift_do_not_carry_the_body():
    """Vibration earns nothing: hips shuffling by one position at the back, lifts toggling every step.

    With a bang-bang lift servo this pattern moved the 2-DOF body 0.35 m in 5 s
    (and a grown network 3.4 m); on the thesis' counter (5.4) the lift moves one
    position a step, and the body only makes its first stroke's worth.
    """
    steps = 500
    k = torch.arange(steps)
    hips = ((k < 25) | (k % 2 == 0))[:, None].expand(steps, 4)
    lifts = (k % 2 == 0)[:, None].expand(steps, 4)
    fire = torch.cat([hips, lifts], 1)[:, None]
    assert float(make_body("mujoco_quadruped", dof=2, threads=1).rollout(fire).fitness[0]) < 0.1
    assert float(make_body("mujoco_quadruped", dof=1, threads=1).rollout(fire[..., :4]).fitness[0]) < 0.1


def test_the_lift_servo_follows_its_own_counter():
    body = make_body("mujoco_quadruped", dof=2, steps=20, threads=1, lift_positions=4)
    ep = body.start(1, device=CPU, dtype=torch.float32)
    up = torch.tensor([[False] * 4 + [True, False, True, False]])
    for _ in range(3):
        ep.step(up)
    assert ep.lift_counter.tolist() == [[3, 0, 3, 0]]
    assert ep.ctrl[0, 4:].tolist() == pytest.approx([0.6 * 3 / 4, 0.0, 0.6 * 3 / 4, 0.0])  # FL, RL on the left: +
    for _ in range(3):
        ep.step(up)
    assert ep.lift_counter.tolist() == [[4, 0, 4, 0]]  # clipped at a full lift
    body0 = make_body("mujoco_quadruped", dof=2, steps=20, threads=1, lift_pulse=0)
    lo = body0.start(1, device=CPU, dtype=torch.float32)
    lo.step(torch.zeros(1, 8, dtype=torch.bool))
    assert lo.lift_counter.tolist() == [[1, 1, 1, 1]]  # lift_pulse 0: a silent output lifts
