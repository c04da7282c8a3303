"""Step limits of the fluid (Monaghan 1992; Morris, Fox & Zhu 1997 for the viscous one).

    limit = min( h / (c_max + |v|_max),  h^2 / (6 nu_max),  sqrt(h / |a|_max) )   [s]

The loop (solver/simulation.py) multiplies the smallest limit of all modules by
``time.cfl`` and caps it by ``time.dt_max``. With cfl = 0.25 the viscous limit is
h^2 / (24 nu), below Morris' 0.125 h^2 / nu for h = 1.3 dx.
"""

import math

import numpy as np
from numba import njit, prange


@njit(parallel=True, cache=True)
def max_norms(v, acc):
    """(max |v|, max |a|) over particles; also False when any value is not finite
    (a non-finite square compares False, so it is counted apart from the maxima)."""
    n, dim = v.shape
    vmax = 0.0
    amax = 0.0
    bad = 0
    for i in prange(n):
        sv = 0.0
        sa = 0.0
        for d in range(dim):
            sv += v[i, d] * v[i, d]
            sa += acc[i, d] * acc[i, d]
        if not (np.isfinite(sv) and np.isfinite(sa)):
            bad += 1
        vmax = max(vmax, sv)
        amax = max(amax, sa)
    return np.sqrt(vmax), np.sqrt(amax), bad == 0


def stable_dt_limit(h: float, c_max: float, nu_max: float, vmax: float, amax: float) -> float:
    """The fluid's step limit of the module docstring, before the CFL factor [s]."""
    limit = h / (c_max + vmax)
    if nu_max > 0.0:
        limit = min(limit, h * h / (6.0 * nu_max))
    if amax > 0.0:
        limit = min(limit, math.sqrt(h / amax))
    return limit
