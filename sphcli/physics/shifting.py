"""Particle shifting: keeps the particle distribution regular in sheared flow.

Fickian shifting of Lind, Xu, Stansby & Rogers (JCP 231 (2012) 1499) with the
anti-clumping factor and the free-surface treatment of the delta+-SPH of Sun,
Colagrossi, Marrone & Zhang (JCP 337 (2017) 1). After each step every fluid particle
moves against the gradient of the particle concentration,

    delta r_a = -D sum_b V_b [1 + R (W_ab / W(dx))^4] grad_a W_ab,   D = A h |v|_max dt,

with A = ``numerics.shifting`` (Lind et al. use A between 1 and 6) and R = 0.2; the
bracket pushes close pairs apart harder than the plain concentration gradient does.

Near a free surface the kernel's support is cut and grad C points into the fluid, so a
plain shift would spread the surface. The kernel sum Gamma_a = sum_b V_b W_ab (walls'
particles included) and its gradient mark the surface: a particle is at the free
surface where Gamma_a < ``SURFACE_KERNEL_SUM`` and h |grad Gamma_a| >
``SURFACE_GRADIENT``. Measured on a flat surface of a square lattice, at h = 1.5 dx
(1.3 dx): the top layer reads Gamma 0.75 (0.79) and h |grad Gamma| 0.63 (0.59), the
layer below it 0.986 (1.006) and 0.12 (0.045), the interior 1.005 (1.01) and 0. The
gradient is needed because a disordered interior has voids: in the Taylor-Green vortex
at nx = 50 Gamma falls to 0.84 there, but h |grad Gamma| stays below 0.21. A particle
at the surface, or with a neighbour that was at the surface at the last step (its
support reaches the surface: Sun et al.'s "vicinity"), shifts only along the surface,

    delta r_a <- (I - n_a n_a) delta r_a,   n_a = grad Gamma_a / |grad Gamma_a|,

as Sun et al. (2017) do with Marrone et al.'s (JCP 229 (2010) 4137) normal.

Walls: their particles count in Gamma and its gradient, so fluid beside a wall is not
at a surface, and a particle with a wall particle within its support does not shift
(physics/boundary.py ``fluid_wall_rates`` sets NEAR_WALL). Measured, each softer rule
failed a validation:
- walls' particles in grad C, shifting free: fluid was pushed into the walls (4
  particles behind the dam-break tank's walls; without the anti-clumping factor on the
  walls' share a hydrostatic tank on mDBC walls read +3 % at depth; with it a 30 m/s jet
  was shifted through a plate one spacing thick, 99 particles behind it on wall-force
  walls);
- the part towards the walls dropped: fluid ratcheted away from them (a floating box's
  draft -12 %, an inlet channel's count -5 %);
- the part along the walls' kernel-weighted normal dropped: at a contact line the shift
  along the surface ran particles up the side walls and out of a hydrostatic tank (160
  of them); with contact lines held as well, water thrown into an STL cube's corner
  was shifted along the one wall into the other (42 particles out of the domain).
Particles whose motion is imposed stay where they are: those in an inlet's buffer and
those frozen by solidification.

Only the positions move: the velocity and density are not carried to the new place
(Lind et al.'s first-order correction, eq. 12). In the Taylor-Green vortex at nx = 50
(A = 6, h = 1.5 dx, no surface or wall) the decay-rate error was 0.23 % without the
correction and 0.29 % with it, and the correction needs grad v and grad rho (12
numbers a particle in 3D) in every default run.

On by default (``numerics.shifting: 6``; 0 turns it off). Plain weakly compressible
SPH turns a square lattice into clumps under sustained strain: the Taylor-Green
vortex's kinetic energy then decays 128 % too fast at h = 1.5 dx, and within 0.10 %
of the exact rate with A = 6 (its case header gives the other coefficients tried).
D takes the largest speed of the set, not each particle's own (DualSPHysics' choice):
with its own speed a particle at a stagnation point, where the strain clumps the
lattice, is not shifted, and the vortex's E_k at t = 1 reads 0.1854 of its start
against the exact 0.2062 (nx = 50).
"""

from numba import njit, prange

#: kernel sum below which a particle may be at a free surface (module docstring)
SURFACE_KERNEL_SUM = 0.95
#: h |grad Gamma| above which such a particle is at a free surface (module docstring)
SURFACE_GRADIENT = 0.4

#: the fluid fields of shifting, in the order of the pass's ``shift_out`` tuple: the
#: anti-clumping gradient grad_c, grad Gamma, Gamma, the surface flag of the last step
#: and the flags of what is near (physics/fluid.py, physics/boundary.py)
SHIFTING_FIELDS = ("grad_c", "grad_gamma", "kernel_sum", "free_surface", "near_surface")
#: bits of ``near_surface``: a neighbour was at the free surface at the last step (the
#: fluid pass); a wall particle is within the support (the fluid-wall pass)
NEAR_FREE_SURFACE = 1
NEAR_WALL = 2


@njit(parallel=True, cache=True)
def apply_shifting(x, shift, coefficient, h, held):
    """x_a += -coefficient grad_c_a, projected on the surface's plane for particles at
    or near the free surface; sets ``free_surface`` for the next step's pass.

    ``shift`` = the arrays of ``SHIFTING_FIELDS`` as the pair passes left them; ``held``
    = True for particles that stay where they are (physics/fluid.py ``FluidModule.held``),
    or empty when none do."""
    grad_c, grad_gamma, kernel_sum, free_surface, near_surface = shift
    n, dim = x.shape
    gradient2 = (SURFACE_GRADIENT / h) ** 2
    some_held = held.shape[0] > 0
    for i in prange(n):
        n0 = grad_gamma[i, 0]
        n1 = grad_gamma[i, 1]
        n2 = grad_gamma[i, 2] if dim == 3 else 0.0
        norm2 = n0 * n0 + n1 * n1 + n2 * n2
        surface = kernel_sum[i] < SURFACE_KERNEL_SUM and norm2 > gradient2
        free_surface[i] = 1 if surface else 0
        near = near_surface[i]
        if near & NEAR_WALL or (some_held and held[i]):
            continue
        d0 = -coefficient * grad_c[i, 0]
        d1 = -coefficient * grad_c[i, 1]
        d2 = -coefficient * grad_c[i, 2] if dim == 3 else 0.0
        if (surface or near & NEAR_FREE_SURFACE) and norm2 > 0.0:
            along = (d0 * n0 + d1 * n1 + d2 * n2) / norm2
            d0 -= along * n0
            d1 -= along * n1
            d2 -= along * n2
        x[i, 0] += d0
        x[i, 1] += d1
        if dim == 3:
            x[i, 2] += d2


def shifting_coefficient(strength: float, h: float, vmax: float, dt: float) -> float:
    """D = A h |v|_max dt [m^2] (Lind et al. 2012, eq. 11)."""
    return float(strength * h * vmax * dt)
