"""Prescribed motion of wall bodies: positions and velocities at time t.

Each motion maps the wall particles' reference positions ``x0`` (their place at t = 0)
to x(t) and sets v(t) = dx/dt, so the fluid sees the wall's true velocity in the
no-slip and continuity terms. Before ``start`` a wall rests at ``x0``; after ``stop``
it rests where the motion left it.

    linear       x = x0 + u tau                               v = u
    oscillation  x = x0 + A sin(2 pi f tau) e                 v = 2 pi f A cos(2 pi f tau) e
    rotation     x = c + R(omega tau) (x0 - c)                v = omega x (x - c)
with tau = clip(t, start, stop) - start. Rotation turns the wall normals too.
"""

import numpy as np

from sphcli.solver.config import WallMotion
from sphcli.solver.state import ParticleSet


def _rotation_matrix(axis: np.ndarray, angle: float) -> np.ndarray:
    """Rodrigues' rotation by ``angle`` about unit ``axis`` (3x3)."""
    a = axis / np.linalg.norm(axis)
    k = np.array([[0.0, -a[2], a[1]], [a[2], 0.0, -a[0]], [-a[1], a[0], 0.0]])
    return np.eye(3) + np.sin(angle) * k + (1.0 - np.cos(angle)) * (k @ k)


def apply_wall_motion(wall: ParticleSet, motions: list[WallMotion], t: float, dim: int) -> None:
    """Set ``x`` and ``v`` of the wall particles of every moving body at time ``t``."""
    for motion in motions:
        sel = wall["body"] == motion.body
        x0 = wall["x0"][sel]
        active = motion.start <= t < motion.stop
        tau = min(max(t, motion.start), motion.stop) - motion.start
        if motion.kind == "linear":
            u = motion.vector[:dim]
            x = x0 + u * tau
            v = np.broadcast_to(u if active else 0.0 * u, x.shape)
        elif motion.kind == "oscillation":
            e = motion.vector[:dim]
            w = 2.0 * np.pi * motion.frequency
            x = x0 + motion.amplitude * np.sin(w * tau) * e
            speed = motion.amplitude * w * np.cos(w * tau) if active else 0.0
            v = np.broadcast_to(speed * e, x.shape)
        elif motion.kind == "rotation":
            c = motion.center[:dim]
            angle = motion.omega * tau
            rot = _rotation_matrix(motion.axis, angle)[:dim, :dim]
            rel = (x0 - c) @ rot.T
            x = c + rel
            wall["normal"][sel] = wall["normal0"][sel] @ rot.T
            omega = motion.omega if active else 0.0
            if dim == 2:
                v = omega * np.stack([-rel[:, 1], rel[:, 0]], axis=1)
            else:
                v = np.cross(omega * motion.axis / np.linalg.norm(motion.axis), rel)
        else:
            raise ValueError(f"unknown motion kind {motion.kind!r}")
        wall["x"][sel] = x
        wall["v"][sel] = v
