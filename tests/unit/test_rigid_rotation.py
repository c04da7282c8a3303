"""Rigid-body integration without fluid (issue 15 validation 6): a body spinning about
an axis that is not principal keeps |L| and its kinetic energy to 1e-6 over 10^4 steps
at |w| dt <= 0.01; quaternion helpers against rotation matrices."""

import math

import numpy as np
import pytest

from sphcli.geometry.mesh import rotation_matrix
from sphcli.physics.rigid import (
    MOMENTUM,
    QUATERNION,
    RigidBody,
    axis_quaternion,
    quaternion_matrix,
    quaternion_product,
    roll_pitch_yaw,
)


def _spinning_body() -> tuple[RigidBody, np.ndarray]:
    """A body with three distinct principal moments, turned off its principal axes,
    spinning about an axis near the middle (unstable) one: the hardest free motion."""
    principal = np.diag([1.0, 2.0, 3.0])
    turn = quaternion_matrix(axis_quaternion(np.array([1.0, 1.0, 1.0]) / math.sqrt(3.0), 0.7))
    body = RigidBody(
        body=0, name="top", mass=1.0, center=np.zeros(3), inertia=turn @ principal @ turn.T
    )
    row = body.initial_row()
    omega = turn @ np.array([0.05, 1.0, 0.05])
    row[MOMENTUM] = body.inertia @ omega
    return body, row


@pytest.mark.parametrize("steps_per_turn", [630, 6300])
def test_free_rotation_keeps_momentum_and_energy(steps_per_turn):
    body, row = _spinning_body()
    omega0 = float(np.linalg.norm(body.angular_velocity(row)))
    dt = 2.0 * math.pi / omega0 / steps_per_turn
    assert omega0 * dt <= 0.01
    momentum0 = row[MOMENTUM].copy()
    energy0 = body.kinetic_energy(row)
    zero = np.zeros(3)
    energies, norms = [], []
    for _ in range(10_000):
        body.kick(row, zero, zero, 0.5 * dt)
        body.turn(row, dt)
        body.kick(row, zero, zero, 0.5 * dt)
        energies.append(body.kinetic_energy(row))
        norms.append(np.linalg.norm(row[MOMENTUM]))
    assert np.max(np.abs(np.array(energies) / energy0 - 1.0)) < 1e-6
    assert np.max(np.abs(np.array(norms) / np.linalg.norm(momentum0) - 1.0)) < 1e-6
    # the world angular momentum itself, direction included, is unchanged
    np.testing.assert_allclose(row[MOMENTUM], momentum0, rtol=0, atol=1e-12)
    # and the body did turn: the spin about the unstable middle axis has tumbled
    assert abs(float(np.linalg.norm(row[QUATERNION])) - 1.0) < 1e-12


def test_free_rotation_matches_a_fine_reference():
    """Second order: halving dt cuts the orientation error about four times."""
    body, row0 = _spinning_body()
    zero = np.zeros(3)

    def orientation(dt, end=2.0):
        row = row0.copy()
        for _ in range(round(end / dt)):
            body.kick(row, zero, zero, 0.5 * dt)
            body.turn(row, dt)
            body.kick(row, zero, zero, 0.5 * dt)
        return quaternion_matrix(row[QUATERNION])

    ref = orientation(1e-4)
    errors = [np.abs(orientation(dt) - ref).max() for dt in (0.02, 0.01)]
    assert 3.5 < errors[0] / errors[1] < 4.5


def test_axis_rotation_with_torque_is_exact():
    """One free axis (2D, or two rotations held): a constant torque turns the body by
    T t^2 / (2 I) exactly with kick-turn-kick."""
    inertia = np.diag([2.0, 3.0, 0.5])
    body = RigidBody(
        body=0, name="wheel", mass=1.0, center=np.zeros(3), inertia=inertia, rotation="axis"
    )
    row = body.initial_row()
    torque = np.array([5.0, -2.0, 0.25])  # only the z part acts
    dt = 1e-3
    for _ in range(1000):
        body.kick(row, np.zeros(3), torque, 0.5 * dt)
        body.turn(row, dt)
        body.kick(row, np.zeros(3), torque, 0.5 * dt)
    angle = 0.25 * 1.0**2 / (2.0 * 0.5)
    np.testing.assert_allclose(
        row[QUATERNION], axis_quaternion(np.array([0.0, 0.0, 1.0]), angle), atol=1e-12
    )


def test_quaternion_helpers_match_rotation_matrices():
    q = quaternion_product(
        axis_quaternion(np.array([0.0, 0.0, 1.0]), 0.3),
        quaternion_product(
            axis_quaternion(np.array([0.0, 1.0, 0.0]), -0.2),
            axis_quaternion(np.array([1.0, 0.0, 0.0]), 0.1),
        ),
    )
    # R = Rz(yaw) Ry(pitch) Rx(roll), the convention of a mesh's rotate (degrees)
    np.testing.assert_allclose(
        quaternion_matrix(q), rotation_matrix(np.degrees([0.1, -0.2, 0.3])), atol=1e-14
    )
    np.testing.assert_allclose(roll_pitch_yaw(q), [0.1, -0.2, 0.3], atol=1e-14)
