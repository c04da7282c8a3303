"""Smoothing kernels W(r, h) and their radial derivatives.

Every kernel is written in the dimensionless distance q = r / h as
W(r, h) = sigma_d / h^d * w(q), with the normalisation sigma_d chosen so that W
integrates to one over the plane (d = 2) or space (d = 3).

Inside numba kernels the pair loops need, for one pair, W and
F = (1/r) dW/dr [1/m^(d+2)], so that grad_a W_ab = r_ab * F. ``kernel_wf`` returns
both from one switch on the kernel. The pair kernels receive the kernel as its tag
(``kernel_tag``: a tuple whose length is the id, part of its numba type), so each pass
is compiled for the case's kernel and the switch folds away; it takes the integer id
as well (Python callers, the tests).

References:
- Wendland C2: H. Wendland, Adv. Comput. Math. 4 (1995) 389; in SPH form as used by
  DualSPHysics (Crespo et al. 2015), support 2h.
- Cubic spline: J. J. Monaghan & J. C. Lattanzio, A&A 149 (1985) 135, support 2h.
- Quintic spline: J. P. Morris, P. J. Fox & Y. Zhu, JCP 136 (1997) 214, support 3h.
"""

import math

import numpy as np
from numba import njit, types
from numba.extending import overload

WENDLAND_C2 = 0
CUBIC_SPLINE = 1
QUINTIC_SPLINE = 2

KERNEL_IDS = {
    "wendland_c2": WENDLAND_C2,
    "cubic_spline": CUBIC_SPLINE,
    "quintic_spline": QUINTIC_SPLINE,
}

#: support radius in units of h
SUPPORT = {WENDLAND_C2: 2.0, CUBIC_SPLINE: 2.0, QUINTIC_SPLINE: 3.0}

#: sigma_d for d = 2 and d = 3 (W = sigma_d / h^d * w(q))
_SIGMA = {
    WENDLAND_C2: {2: 7.0 / (4.0 * math.pi), 3: 21.0 / (16.0 * math.pi)},
    CUBIC_SPLINE: {2: 10.0 / (7.0 * math.pi), 3: 1.0 / math.pi},
    QUINTIC_SPLINE: {2: 7.0 / (478.0 * math.pi), 3: 1.0 / (120.0 * math.pi)},
}


def kernel_id(name: str) -> int:
    """The integer id of a kernel name of the case file (``wendland_c2`` ...)."""
    return KERNEL_IDS[name]


def support_radius(kind: int, h: float) -> float:
    """Radius beyond which W vanishes [m]."""
    return SUPPORT[kind] * h


def normalisation(kind: int, dim: int, h: float) -> float:
    """sigma_d / h^d [1/m^d], the factor in front of w(q)."""
    return _SIGMA[kind][dim] / h**dim


def kernel_tag(kind: int) -> tuple[int, ...]:
    """The kernel as the pair kernels receive it (``SolverConfig.kern``): kind + 1 zeros.

    The switch of ``kernel_wf`` on a tag is decided when the pass is compiled, as
    ``len(axes)`` decides the dimension (physics/pairs.py): on benchmark case a the fluid
    pass is 8-15 % faster than with the integer id read at run time (2026-12-25). A case
    with another kernel compiles its own passes once."""
    return (0,) * (kind + 1)


def _kernel_kind(kernel):
    """The integer id of ``kernel``, an id or a ``kernel_tag`` (compiled only)."""
    raise NotImplementedError("compiled code only")


@overload(_kernel_kind, inline="always")
def _kernel_kind_impl(kernel):
    if isinstance(kernel, types.BaseTuple):
        kind = len(kernel) - 1
        return lambda kernel: kind
    return lambda kernel: kernel


@njit(cache=True, inline="always")
def kernel_wf(kind, q, norm, h):
    """W and F = (1/r) dW/dr for one pair at q = r/h.

    ``norm`` is sigma_d / h^d. Beyond the support both are zero.

    Wendland C2:  w = (1 - q/2)^4 (1 + 2q),             dw/dq = -5 q (1 - q/2)^3
    cubic spline: w = 1 - 3/2 q^2 + 3/4 q^3 (q < 1),    1/4 (2 - q)^3 (1 <= q < 2)
    quintic:      w = (3-q)^5 - 6 (2-q)^5 + 15 (1-q)^5, terms dropped where negative

    ``kind`` is the integer id or its ``kernel_tag``.
    """
    kind = _kernel_kind(kind)
    if kind == 0:
        if q >= 2.0:
            return 0.0, 0.0
        t = 1.0 - 0.5 * q
        t3 = t * t * t
        return norm * t3 * t * (1.0 + 2.0 * q), norm * (-5.0 * t3) / (h * h)
    if kind == 1:
        if q >= 2.0:
            return 0.0, 0.0
        if q < 1.0:
            return norm * (1.0 - 1.5 * q * q + 0.75 * q * q * q), norm * (-3.0 + 2.25 * q) / (h * h)
        t = 2.0 - q
        return norm * 0.25 * t * t * t, norm * (-0.75 * t * t) / (q * h * h)
    if q >= 3.0:
        return 0.0, 0.0
    t3 = 3.0 - q
    t2 = 2.0 - q
    t1 = 1.0 - q
    w = t3**5
    dw = -5.0 * t3**4
    if q < 2.0:
        w -= 6.0 * t2**5
        dw += 30.0 * t2**4
    if q < 1.0:
        w += 15.0 * t1**5
        dw -= 75.0 * t1**4
    if q < 1e-12:
        # dw/dq vanishes at the origin; (1/q) dw/dq tends to d2w/dq2(0) = -120
        return norm * w, norm * -120.0 / (h * h)
    return norm * w, norm * dw / (q * h * h)


def kernel_values(kind: int, r: np.ndarray, h: float, dim: int) -> np.ndarray:
    """W(r, h) for an array of distances (numpy; for probes and post-processing)."""
    q = np.asarray(r, dtype=float) / h
    norm = normalisation(kind, dim, h)
    if kind == WENDLAND_C2:
        t = np.clip(1.0 - 0.5 * q, 0.0, None)
        return norm * t**4 * (1.0 + 2.0 * q)
    if kind == CUBIC_SPLINE:
        inner = 1.0 - 1.5 * q**2 + 0.75 * q**3
        outer = 0.25 * np.clip(2.0 - q, 0.0, None) ** 3
        return norm * np.where(q < 1.0, inner, outer)
    w = np.clip(3.0 - q, 0.0, None) ** 5
    w -= 6.0 * np.clip(2.0 - q, 0.0, None) ** 5
    w += 15.0 * np.clip(1.0 - q, 0.0, None) ** 5
    return norm * w
