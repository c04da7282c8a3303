"""Kernels: normalisation, gradients, support, and the numpy/numba forms agree."""

import numpy as np
import pytest
from scipy.integrate import quad

from sphcli.physics import kernels as K

KINDS = [K.WENDLAND_C2, K.CUBIC_SPLINE, K.QUINTIC_SPLINE]


@pytest.mark.parametrize("kind", KINDS)
@pytest.mark.parametrize("dim", [2, 3])
def test_kernel_integrates_to_one(kind, dim):
    h = 0.7
    support = K.support_radius(kind, h)
    shell = (lambda r: 2.0 * np.pi * r) if dim == 2 else (lambda r: 4.0 * np.pi * r * r)
    total, _ = quad(
        lambda r: K.kernel_values(kind, r, h, dim) * shell(r),
        0.0,
        support,
        points=[h, 2 * h],
        limit=200,
    )
    assert total == pytest.approx(1.0, rel=1e-10)


@pytest.mark.parametrize("kind", KINDS)
@pytest.mark.parametrize("dim", [2, 3])
def test_derivative_matches_finite_difference(kind, dim):
    h = 1.3
    norm = K.normalisation(kind, dim, h)
    for r in np.linspace(0.05, K.support_radius(kind, h) - 0.05, 23):
        w, f = K.kernel_wf(kind, r / h, norm, h)
        assert w == pytest.approx(float(K.kernel_values(kind, r, h, dim)), rel=1e-12)
        eps = 1e-6
        dw = K.kernel_values(kind, r + eps, h, dim) - K.kernel_values(kind, r - eps, h, dim)
        assert f * r == pytest.approx(float(dw) / (2 * eps), rel=1e-6, abs=1e-12)


@pytest.mark.parametrize("kind", KINDS)
def test_kernel_tag_selects_the_same_kernel_as_its_id(kind):
    """The pair kernels get the kernel as its tag (compiled per kernel); W and F are
    those of the integer id to the last bit, inside, at and beyond the support."""
    h = 1.3
    norm = K.normalisation(kind, 3, h)
    tag = K.kernel_tag(kind)
    assert len(tag) == kind + 1
    for q in [0.0, 1e-13, 0.4, 1.0, 1.7, 2.0, 2.5, 3.0, 3.4]:
        assert K.kernel_wf(tag, q, norm, h) == K.kernel_wf(kind, q, norm, h)


@pytest.mark.parametrize("kind", KINDS)
def test_zero_beyond_support(kind):
    h = 1.0
    norm = K.normalisation(kind, 2, h)
    q = K.SUPPORT[kind]
    assert K.kernel_wf(kind, q, norm, h) == (0.0, 0.0)
    assert K.kernel_values(kind, np.array([q, q + 1.0]), h, 2).tolist() == [0.0, 0.0]


def _lattice_moments(kind, dim, ratio):
    """(sum_b V grad_a W_ab, -sum_b V (x_ab)_x (grad_a W_ab)_x) for particle a at the
    origin of a square lattice of unit spacing, h = ratio. The first is 0 by symmetry;
    the second, M, is 1 for an exact gradient: a linear field f = G x reads M G."""
    norm = K.normalisation(kind, dim, ratio)
    n = 6
    g = np.arange(-n, n + 1, dtype=float)
    pts = np.stack(np.meshgrid(*([g] * dim), indexing="ij"), axis=-1).reshape(-1, dim)
    pts = pts[np.any(pts != 0.0, axis=1)]
    r = np.linalg.norm(pts, axis=1)
    f = np.array([K.kernel_wf(kind, ri / ratio, norm, ratio)[1] for ri in r])
    grad = (-pts * f[:, None]).sum(axis=0)  # r_ab = -pts for a at the origin
    return grad, -(pts[:, 0] ** 2 * f).sum()


@pytest.mark.parametrize("kind", KINDS)
def test_lattice_gradient_sums_to_zero_and_second_moment(kind):
    """On a full lattice sum_b V grad W = 0 and -sum_b V x_ab (grad W)_x ~ 1."""
    grad, second = _lattice_moments(kind, 2, 1.3)
    assert np.allclose(grad, 0.0, atol=1e-12)
    assert second == pytest.approx(1.0, rel=0.03)


@pytest.mark.parametrize(
    ("dim", "ratio", "moment", "tol"),
    [(2, 1.3, 0.9739, 1e-4), (3, 1.3, 0.9789, 1e-4), (2, 1.5, 1.0, 0.003), (3, 1.5, 1.0, 0.003)],
)
def test_wendland_gradient_moment_against_smoothing_ratio(dim, ratio, moment, tol):
    """Why the hydrostatic validation runs at h = 1.5 dx: with Wendland C2 at 1.3 dx the
    lattice gradient reads 2.6 % (2D) and 2.1 % (3D) low, so a column at rest carries a
    pressure gradient rho g / M, that much steeper; at 1.5 dx M is within 0.3 % of 1."""
    _, second = _lattice_moments(K.WENDLAND_C2, dim, ratio)
    assert second == pytest.approx(moment, abs=tol)
