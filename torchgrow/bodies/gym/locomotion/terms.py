"""The v5 locomotion terms, batch-first: observation, health, reward and info, for n copies at once.

Each function is one method of the gymnasium source file the spec names (``gymnasium/envs/mujoco/*_v5.py``),
written over arrays whose first axis is the copy.  The arithmetic is done in the order and the dtypes
gymnasium does it in, so that every copy's value has gymnasium's bits: the control cost is summed in the
action's own dtype (a float32 action gives a float32 cost, as ``np.sum(np.square(action))`` does), numpy's
row sums along the last axis are the same pairwise sums as its sums of one row, and the distance from the
origin is a BLAS dot product as ``np.linalg.norm`` takes it (a plain ``x*x + y*y`` can differ by one ulp
where the BLAS kernel fuses the multiply and the add).
"""

from __future__ import annotations

from typing import Any

import numpy as np

from torchgrow.bodies.gym.locomotion.specs import LocomotionSpec


def contact_forces(cfrc_ext: np.ndarray, opts: dict[str, Any]) -> np.ndarray:
    """Ant's ``contact_forces``: ``cfrc_ext`` (n, nbody, 6) clipped to ``contact_force_range``."""
    lo, hi = opts["contact_force_range"]
    return np.clip(cfrc_ext, lo, hi)


def observation(
    spec: LocomotionSpec, opts: dict[str, Any], qpos: np.ndarray, qvel: np.ndarray, cfrc_ext: np.ndarray | None
) -> np.ndarray:
    """``_get_obs`` of each copy, (n, obs_dim): qpos (less the skipped entries), qvel (clipped), Ant's forces."""
    position = qpos[:, spec.skipped_qpos :] if opts["exclude_current_positions_from_observation"] else qpos
    velocity = qvel if spec.qvel_clip is None else np.clip(qvel, -spec.qvel_clip, spec.qvel_clip)
    parts = [position, velocity]
    if spec.contact and opts["include_cfrc_ext_in_observation"]:
        assert cfrc_ext is not None
        parts.append(contact_forces(cfrc_ext, opts)[:, 1:].reshape(len(qpos), -1))
    return np.concatenate(parts, axis=1)


def healthy(spec: LocomotionSpec, opts: dict[str, Any], qpos: np.ndarray, qvel: np.ndarray) -> np.ndarray:
    """``is_healthy`` of each copy, (n,) bool; all True for an env without one (Swimmer, HalfCheetah)."""
    if spec.health is None:
        return np.ones(len(qpos), dtype=bool)
    if spec.health == "ant":  # finite state, min_z <= torso z <= max_z (inclusive)
        min_z, max_z = opts["healthy_z_range"]
        finite = np.isfinite(qpos).all(axis=1) & np.isfinite(qvel).all(axis=1)
        return finite & (min_z <= qpos[:, 2]) & (qpos[:, 2] <= max_z)
    z, angle = qpos[:, 1], qpos[:, 2]
    min_z, max_z = opts["healthy_z_range"]
    min_angle, max_angle = opts["healthy_angle_range"]
    ok = (min_z < z) & (z < max_z) & (min_angle < angle) & (angle < max_angle)
    if spec.health == "hopper":  # also every state entry but the x and z in (min_state, max_state)
        min_state, max_state = opts["healthy_state_range"]
        state = np.concatenate([qpos, qvel], axis=1)[:, 2:]
        ok &= np.all((min_state < state) & (state < max_state), axis=1)
    return ok


def distance_from_origin(xy: np.ndarray) -> np.ndarray:
    """``np.linalg.norm(xy, ord=2)`` of each row of ``xy`` (n, 2): the square root of BLAS's dot, as numpy's."""
    return np.sqrt((xy[:, None, :] @ xy[:, :, None])[:, 0, 0])


def reward(
    spec: LocomotionSpec,
    opts: dict[str, Any],
    velocity: np.ndarray,
    action: np.ndarray,
    is_healthy: np.ndarray,
    cfrc_ext: np.ndarray | None,
) -> tuple[np.ndarray, dict[str, np.ndarray]]:
    """``_get_rew`` of each copy: the reward (n,) and its terms, keyed as gymnasium's info.

    ``velocity`` is (n,) x velocities, or (n, 2) x and y velocities for a planar env (Swimmer, Ant).
    """
    x_velocity = velocity[:, 0] if spec.planar else velocity
    forward = opts["forward_reward_weight"] * x_velocity
    ctrl_cost = opts["ctrl_cost_weight"] * np.sum(np.square(action), axis=1)
    if spec.health is None:
        return forward - ctrl_cost, {"reward_forward": forward, "reward_ctrl": -ctrl_cost}
    survive = is_healthy * opts["healthy_reward"]
    rewards = forward + survive
    terms = {"reward_forward": forward, "reward_ctrl": -ctrl_cost}
    if spec.contact:
        assert cfrc_ext is not None
        forces = contact_forces(cfrc_ext, opts).reshape(len(action), -1)
        contact_cost = opts["contact_cost_weight"] * np.sum(np.square(forces), axis=1)
        terms["reward_contact"] = -contact_cost
        costs = ctrl_cost + contact_cost
    else:
        costs = ctrl_cost
    terms["reward_survive"] = survive
    return rewards - costs, terms


def positions(spec: LocomotionSpec, qpos: np.ndarray, init_qpos: np.ndarray) -> dict[str, np.ndarray]:
    """The position entries of ``step``'s info (also ``_get_reset_info``), each (n,)."""
    if spec.planar:
        return {
            "x_position": qpos[:, 0].copy(),
            "y_position": qpos[:, 1].copy(),
            "distance_from_origin": distance_from_origin(qpos[:, 0:2]),
        }
    out = {"x_position": qpos[:, 0].copy()}
    if spec.health is not None:  # Hopper, Walker2d
        out["z_distance_from_origin"] = qpos[:, 1] - init_qpos[1]
    return out


def velocities(spec: LocomotionSpec, velocity: np.ndarray) -> dict[str, np.ndarray]:
    """The velocity entries of ``step``'s info, each (n,)."""
    if spec.planar:
        return {"x_velocity": velocity[:, 0].copy(), "y_velocity": velocity[:, 1].copy()}
    return {"x_velocity": velocity.copy()}
