"""Viscosity laws as data: one numba switch serves every material.

Each material is one row of a parameter table and one integer law id; a particle's
viscosity is ``law_viscosity`` of its material's row, its shear rate and its
temperature, clamped to the row's [min, max] and multiplied by the mushy-zone factor.
Python describes (``build_viscosity_table`` checks a list of plain dicts, one per
material, and fills the arrays), numba computes (``update_viscosity``); see STYLE.md.

Laws (mu [Pa s], shear rate gdot [1/s], temperature T [K]):

newtonian         mu = mu0
arrhenius         mu = mu_ref exp(T_a (1/T - 1/T_ref))     (Andrade, Nature 125 (1930) 309)
table             mu = linear interpolation of (T_k, mu_k), clamped at both ends
power_law         mu = K gdot^(n-1)                                     (Ostwald-de Waele)
bingham           mu = mu_p + tau_y (1 - exp(-m gdot)) / gdot
                  (regularised, Papanastasiou, J. Rheol. 31 (1987) 385); at gdot -> 0
                  the limit is the finite mu_p + tau_y m
herschel_bulkley  mu = K gdot^(n-1) + tau_y (1 - exp(-m gdot)) / gdot
                  (Herschel & Bulkley, Kolloid-Z. 39 (1926) 291; regularised as above)
cross             mu = mu_inf + (mu_0 - mu_inf) / (1 + (lambda gdot)^n)
                  (Cross, J. Colloid Sci. 20 (1965) 417)

then  mu <- min(max(mu, mu_min), mu_max)  and, in a mushy zone of solid fraction
f_s in [0, 1],  mu <- mu * F^f_s  with F the mushy viscosity factor: an exponential
interpolation from mu at f_s = 0 to F mu at f_s = 1 (the viscosity rises with f_s by
orders of magnitude when F is large, which arrests a freezing fluid; the F^f_s form is
this code's choice, not taken from a reference, and F is a model parameter). The clamp
acts on the law, before the mushy factor, so that a solidifying particle may exceed
the liquid's max.

Column layout of ``params`` (one row per material, NPARAM = 11 columns):

== ============= ==========================================================================
 0 MU            newtonian mu0 | arrhenius mu_ref | power law / HB consistency K [Pa s^n]
                 | bingham plastic mu_p | cross zero-shear mu_0                    [Pa s]
 1 INDEX         flow index n (power law, HB, cross exponent)                       [-]
 2 YIELD         yield stress tau_y (bingham, HB)                                  [Pa]
 3 REG           Papanastasiou regularisation m (bingham, HB)                        [s]
 4 T_REF         arrhenius reference T_ref; for table laws the first abscissa; the
                 temperature used when no temperature field exists (heat off)        [K]
 5 T_ACT         arrhenius activation temperature T_a = E_a / R                      [K]
 6 MU_INF        cross infinite-shear viscosity mu_inf                            [Pa s]
 7 LAMBDA        cross time constant lambda                                          [s]
 8 MU_MIN        lower clamp; 0 when not given                                    [Pa s]
 9 MU_MAX        upper clamp; +inf when not given                                 [Pa s]
10 MUSHY         mushy viscosity factor F (1 = none)                                 [-]
== ============= ==========================================================================

Unused columns are 0 (the clamps use the 0 / +inf sentinels, so one ``min``/``max``
pair of comparisons serves every row). Tabulated laws keep their abscissae and values
in the flat arrays ``table_x`` [K] and ``table_y`` [Pa s]; material m owns entries
``table_offsets[m]:table_offsets[m + 1]`` (empty for the other laws).

Shear-thinning power laws (n < 1) diverge at gdot = 0: the kernel floors gdot at
1e-12 1/s there only, which keeps the value finite but huge (K 1e12^(1-n)); give a
``max`` for such fluids, since the viscous time-step limit follows the largest
per-particle viscosity.

Cost: ``update_viscosity`` is a per-particle map with no neighbour loop: measured
32 ns per particle for 1e6 particles of three randomly mixed materials (newtonian,
herschel-bulkley, table with a mushy factor) on 2 shared cores, and 16 ns for
``shear_rate_from_gradient`` in 3D; small next to a pair pass. The pair viscosity of
the neighbour pass is ``harmonic_pair`` of two particles' values, as in Cleary's
viscous term (physics/fluid.py).
"""

import math
from dataclasses import dataclass

import numpy as np
from numba import njit, prange

from sphcli.physics.module import FieldSpec, PhysicsModule

NEWTONIAN = 0
ARRHENIUS = 1
TABLE_T = 2
POWER_LAW = 3
BINGHAM = 4
HERSCHEL_BULKLEY = 5
CROSS = 6

LAW_IDS = {
    "newtonian": NEWTONIAN,
    "arrhenius": ARRHENIUS,
    "table": TABLE_T,
    "power_law": POWER_LAW,
    "bingham": BINGHAM,
    "herschel_bulkley": HERSCHEL_BULKLEY,
    "cross": CROSS,
}

# columns of ``params`` (Python side; the kernels use the literal indices, see above)
MU = 0
INDEX = 1
YIELD = 2
REG = 3
T_REF = 4
T_ACT = 5
MU_INF = 6
LAMBDA = 7
MU_MIN = 8
MU_MAX = 9
MUSHY = 10
NPARAM = 11

#: spec keys of each law: required keys -> params column ("table" arrays aside)
_LAW_KEYS = {
    "newtonian": {"viscosity": MU},
    "arrhenius": {
        "reference": MU,
        "reference_temperature": T_REF,
        "activation_temperature": T_ACT,
    },
    "table": {"temperature": None, "viscosity": None},
    "power_law": {"consistency": MU, "index": INDEX},
    "bingham": {"plastic_viscosity": MU, "yield_stress": YIELD, "regularisation": REG},
    "herschel_bulkley": {
        "consistency": MU,
        "index": INDEX,
        "yield_stress": YIELD,
        "regularisation": REG,
    },
    "cross": {
        "zero_shear": MU,
        "infinite_shear": MU_INF,
        "time_constant": LAMBDA,
        "index": INDEX,
    },
}
_OPTIONAL_KEYS = ("min", "max", "mushy_viscosity_factor")
_SHEAR_LAWS = (POWER_LAW, BINGHAM, HERSCHEL_BULKLEY, CROSS)
_THERMAL_LAWS = (ARRHENIUS, TABLE_T)


def law_id(name: str) -> int:
    """The integer id of a viscosity law name (``newtonian``, ``power_law`` ...)."""
    try:
        return LAW_IDS[name]
    except KeyError:
        raise ValueError(
            f"unknown viscosity law {name!r}; expected one of {', '.join(LAW_IDS)}"
        ) from None


@dataclass(frozen=True, eq=False)
class ViscosityTable:
    """The arrays the viscosity kernels take, one row / entry per material.

    ``law`` int64 (n,), ``params`` float64 (n, NPARAM) in the layout of the module
    docstring, ``table_x`` [K] / ``table_y`` [Pa s] float64 flat tables and
    ``table_offsets`` int64 (n + 1,) into them.
    """

    law: np.ndarray
    params: np.ndarray
    table_x: np.ndarray
    table_y: np.ndarray
    table_offsets: np.ndarray

    @property
    def n_materials(self) -> int:
        return int(self.law.shape[0])

    @property
    def needs_shear_rate(self) -> bool:
        """Whether any material's viscosity depends on the shear rate."""
        return bool(np.isin(self.law, _SHEAR_LAWS).any())

    @property
    def needs_temperature(self) -> bool:
        """Whether any material's viscosity depends on T or on the solid fraction."""
        return bool(np.isin(self.law, _THERMAL_LAWS).any() or (self.params[:, MUSHY] != 1.0).any())

    def kernel_args(self) -> tuple:
        """(law, params, table_x, table_y, table_offsets), in ``update_viscosity`` order."""
        return self.law, self.params, self.table_x, self.table_y, self.table_offsets

    def max_viscosity(self, material: int | None = None) -> float:
        """An upper bound of the viscosity [Pa s] of one material (or of all), +inf where
        none is knowable without bounds on T or gdot and no ``max`` was given.

        Per law: newtonian mu0; table max(mu_k); bingham mu_p + tau_y m (its value at
        gdot = 0, where it is largest); herschel-bulkley K + tau_y m when n = 1;
        power law K when n = 1; cross max(mu_0, mu_inf); otherwise unbounded. The bound
        is then clamped to [min, max] and multiplied by max(1, F), the mushy factor.
        For estimates only: the time-step limit uses the current per-particle maximum.
        """
        rows = range(self.n_materials) if material is None else (int(material),)
        bound = 0.0
        for m in rows:
            p = self.params[m]
            law = int(self.law[m])
            mu = math.inf
            if law == NEWTONIAN:
                mu = p[MU]
            elif law == TABLE_T:
                mu = float(self.table_y[self.table_offsets[m] : self.table_offsets[m + 1]].max())
            elif law == BINGHAM or (law in (POWER_LAW, HERSCHEL_BULKLEY) and p[INDEX] == 1.0):
                # largest at gdot = 0 (the yield term decreases with gdot)
                mu = p[MU] + p[YIELD] * p[REG]
            elif law == CROSS:
                mu = max(p[MU], p[MU_INF])
            mu = min(max(mu, p[MU_MIN]), p[MU_MAX]) * max(1.0, p[MUSHY])
            bound = max(bound, float(mu))
        return bound


def _number(m: int, name: str, key: str, value, positive: bool = False) -> float:
    """A finite float (> 0 if ``positive``, else >= 0) or a ValueError naming the key."""
    where = f"viscosity of material {m} ({name}): {key!r}"
    try:
        x = float(value)
    except (TypeError, ValueError):
        raise ValueError(f"{where} must be a number, got {value!r}") from None
    if not math.isfinite(x):
        raise ValueError(f"{where} must be finite, got {x}")
    if positive and x <= 0.0:
        raise ValueError(f"{where} must be > 0, got {x}")
    if x < 0.0:
        raise ValueError(f"{where} must be >= 0, got {x}")
    return x


def build_viscosity_table(specs, heat: bool = True) -> ViscosityTable:
    """The kernel arrays from a list of law specs, one per material: a number (a
    Newtonian viscosity [Pa s]) or a plain dict with the keys of CASE_FORMAT.md
    ("Heat, solidification, rheology"), so a case law's ``model_dump()`` fits, with a
    table law's file replaced by its arrays. Keys per law (all required; units as in
    the module docstring):

    - ``{"law": "newtonian", "viscosity": mu0}``
    - ``{"law": "arrhenius", "reference": mu_ref, "reference_temperature": T_ref,
      "activation_temperature": T_a}``
    - ``{"law": "table", "temperature": [T_k], "viscosity": [mu_k]}`` (T_k strictly
      increasing, at least two points; an ``of: "temperature"`` key is allowed)
    - ``{"law": "power_law", "consistency": K, "index": n}``
    - ``{"law": "bingham", "plastic_viscosity": mu_p, "yield_stress": tau_y,
      "regularisation": m}``
    - ``{"law": "herschel_bulkley", "consistency": K, "index": n, "yield_stress": tau_y,
      "regularisation": m}``
    - ``{"law": "cross", "zero_shear": mu_0, "infinite_shear": mu_inf,
      "time_constant": lambda, "index": n}``

    and optionally ``min`` / ``max`` [Pa s] (None: not given) and
    ``mushy_viscosity_factor`` F (default 1). With ``heat=False`` there is no
    temperature or solid-fraction field, so the laws in T and F != 1 are refused.
    Unknown keys, missing keys and out-of-range values raise ValueError naming the
    material and the key.
    """
    specs = list(specs)
    if not specs:
        raise ValueError("viscosity: at least one material is needed")
    n = len(specs)
    law = np.zeros(n, dtype=np.int64)
    params = np.zeros((n, NPARAM), dtype=np.float64)
    params[:, MU_MAX] = math.inf
    params[:, MUSHY] = 1.0
    xs: list[np.ndarray] = []
    ys: list[np.ndarray] = []
    offsets = np.zeros(n + 1, dtype=np.int64)
    for m, spec in enumerate(specs):
        if isinstance(spec, int | float) and not isinstance(spec, bool):
            spec = {"law": "newtonian", "viscosity": spec}
        if not isinstance(spec, dict) or "law" not in spec:
            raise ValueError(
                f"viscosity of material {m}: a number or a dict with a 'law' key is needed"
            )
        name = spec["law"]
        try:
            law[m] = law_id(name)
        except ValueError as err:
            raise ValueError(f"viscosity of material {m}: {err}") from None
        required = _LAW_KEYS[name]
        allowed = set(required) | set(_OPTIONAL_KEYS) | {"law"}
        if name == "table":
            allowed.add("of")
            if spec.get("of", "temperature") != "temperature":
                raise ValueError(
                    f"viscosity of material {m} (table): 'of' must be 'temperature', "
                    f"got {spec['of']!r}"
                )
        unknown = sorted(set(spec) - allowed)
        if unknown:
            raise ValueError(
                f"viscosity of material {m} ({name}): unknown key {unknown[0]!r}; "
                f"allowed: {', '.join(sorted(allowed - {'law'}))}"
            )
        missing = [k for k in required if k not in spec]
        if missing:
            raise ValueError(f"viscosity of material {m} ({name}): missing key {missing[0]!r}")
        if not heat and law[m] in _THERMAL_LAWS:
            raise ValueError(
                f"viscosity of material {m}: law {name!r} depends on temperature, "
                "but heat transfer is off (no temperature field); enable heat or choose a "
                "law without temperature"
            )
        p = params[m]
        if law[m] == TABLE_T:
            tx = np.asarray(spec["temperature"], dtype=np.float64).ravel()
            ty = np.asarray(spec["viscosity"], dtype=np.float64).ravel()
            where = f"viscosity of material {m} (table)"
            if tx.shape != ty.shape:
                raise ValueError(
                    f"{where}: 'temperature' and 'viscosity' differ in length "
                    f"({tx.size} and {ty.size})"
                )
            if tx.size < 2:
                raise ValueError(f"{where}: 'temperature' needs at least two points")
            if not (np.all(np.isfinite(tx)) and np.all(np.isfinite(ty))):
                raise ValueError(f"{where}: 'temperature' and 'viscosity' must be finite")
            if np.any(np.diff(tx) <= 0.0):
                raise ValueError(f"{where}: 'temperature' must be strictly increasing")
            if np.any(ty < 0.0):
                raise ValueError(f"{where}: 'viscosity' must be >= 0")
            xs.append(tx)
            ys.append(ty)
            p[T_REF] = tx[0]
        else:
            for key, col in required.items():
                positive = key in ("index", "reference_temperature")
                p[col] = _number(m, name, key, spec[key], positive=positive)
            if law[m] in (BINGHAM, HERSCHEL_BULKLEY) and p[YIELD] > 0.0 and p[REG] <= 0.0:
                raise ValueError(
                    f"viscosity of material {m} ({name}): 'regularisation' must be > 0 "
                    "when 'yield_stress' is > 0 (Papanastasiou m [s], e.g. 1e3 / gdot_typical)"
                )
        offsets[m + 1] = offsets[m] + (xs[-1].size if law[m] == TABLE_T else 0)
        if spec.get("min") is not None:
            p[MU_MIN] = _number(m, name, "min", spec["min"])
        if spec.get("max") is not None:
            p[MU_MAX] = _number(m, name, "max", spec["max"], positive=True)
        if p[MU_MIN] > p[MU_MAX]:
            raise ValueError(
                f"viscosity of material {m} ({name}): 'min' ({p[MU_MIN]}) exceeds "
                f"'max' ({p[MU_MAX]})"
            )
        factor = spec.get("mushy_viscosity_factor")
        if factor is not None:
            p[MUSHY] = _number(m, name, "mushy_viscosity_factor", factor, positive=True)
            if not heat and p[MUSHY] != 1.0:
                raise ValueError(
                    f"viscosity of material {m} ({name}): 'mushy_viscosity_factor' needs a "
                    "solid fraction, but heat transfer is off"
                )
    table_x = np.concatenate(xs) if xs else np.zeros(0, dtype=np.float64)
    table_y = np.concatenate(ys) if ys else np.zeros(0, dtype=np.float64)
    return ViscosityTable(law, params, table_x, table_y, offsets)


@njit(cache=True, inline="always")
def _table_lookup(x, y, a, b, t):
    """Linear interpolation of (x, y)[a:b] at t, clamped to the end values."""
    if t <= x[a]:
        return y[a]
    if t >= x[b - 1]:
        return y[b - 1]
    lo = a
    hi = b - 1
    while hi - lo > 1:
        mid = (lo + hi) // 2
        if x[mid] <= t:
            lo = mid
        else:
            hi = mid
    w = (t - x[lo]) / (x[hi] - x[lo])
    return y[lo] + w * (y[hi] - y[lo])


@njit(cache=True, inline="always")
def _power_term(k, n, gdot):
    """K gdot^(n-1) [Pa s]; for n < 1 gdot is floored at 1e-12 1/s (finite at rest)."""
    if n == 1.0:
        return k
    if n < 1.0:
        g = max(gdot, 1e-12)
    else:
        if gdot <= 0.0:
            return 0.0
        g = gdot
    # exp/log rather than **: see the note on pow speculation in physics/fluid.py
    return k * math.exp((n - 1.0) * math.log(g))


@njit(cache=True, inline="always")
def _yield_term(tau_y, m, gdot):
    """tau_y (1 - exp(-m gdot)) / gdot [Pa s] (Papanastasiou 1987), tau_y m at gdot -> 0."""
    x = m * gdot
    if x < 1e-10:
        # series of (1 - e^-x)/x; the expm1 form below loses nothing either, but 0/0 at 0
        return tau_y * m * (1.0 - 0.5 * x)
    return -tau_y * math.expm1(-x) / gdot


@njit(cache=True, inline="always")
def law_viscosity(law, params, m, table_x, table_y, table_offsets, shear_rate, temperature):
    """Viscosity mu [Pa s] of material row ``m`` with law id ``law`` at shear rate
    ``shear_rate`` [1/s] and ``temperature`` [K], clamped to [params[m, 8], params[m, 9]].

    The laws and the column layout of ``params`` are in the module docstring; the
    mushy factor is not applied here (see ``update_viscosity``). An unknown law id
    gives NaN.
    """
    gdot = shear_rate
    if law == 0:
        mu = params[m, 0]
    elif law == 1:
        mu = params[m, 0] * math.exp(params[m, 5] * (1.0 / temperature - 1.0 / params[m, 4]))
    elif law == 2:
        mu = _table_lookup(table_x, table_y, table_offsets[m], table_offsets[m + 1], temperature)
    elif law == 3:
        mu = _power_term(params[m, 0], params[m, 1], gdot)
    elif law == 4:
        mu = params[m, 0] + _yield_term(params[m, 2], params[m, 3], gdot)
    elif law == 5:
        mu = _power_term(params[m, 0], params[m, 1], gdot) + _yield_term(
            params[m, 2], params[m, 3], gdot
        )
    elif law == 6:
        lg = params[m, 7] * gdot
        if lg > 0.0:
            lg = math.exp(params[m, 1] * math.log(lg))
        mu = params[m, 6] + (params[m, 0] - params[m, 6]) / (1.0 + lg)
    else:
        return np.nan
    lo = params[m, 8]
    hi = params[m, 9]
    if mu < lo:
        mu = lo
    if mu > hi:
        mu = hi
    return mu


@njit(parallel=True, cache=True)
def update_viscosity(
    material,
    law,
    params,
    table_x,
    table_y,
    table_offsets,
    shear_rate,
    temperature,
    solid_fraction,
    mu_out,
):
    """mu_i = law_viscosity(material_i, gdot_i, T_i) * F^(f_s,i) [Pa s] into ``mu_out``.

    F = params[m, 10] is the mushy factor and f_s the solid fraction, clipped to [0, 1].
    ``temperature`` and ``solid_fraction`` may be empty (heat off): T is then the
    row's params[m, 4] (no influence; laws in T are refused by the builder then) and
    f_s = 0. ``shear_rate`` may be empty when no law depends on it (gdot = 0).
    """
    has_gdot = shear_rate.shape[0] > 0
    has_t = temperature.shape[0] > 0
    has_fs = solid_fraction.shape[0] > 0
    for i in prange(material.shape[0]):
        m = material[i]
        gdot = shear_rate[i] if has_gdot else 0.0
        t = temperature[i] if has_t else params[m, 4]
        mu = law_viscosity(law[m], params, m, table_x, table_y, table_offsets, gdot, t)
        if has_fs:
            factor = params[m, 10]
            if factor != 1.0:
                fs = min(max(solid_fraction[i], 0.0), 1.0)
                mu *= math.exp(fs * math.log(factor))
        mu_out[i] = mu


@njit(parallel=True, cache=True)
def shear_rate_from_gradient(grad_v, out):
    """gdot = sqrt(2 D:D) [1/s], D = (L + L^T) / 2, from ``grad_v`` (n, d, d) with
    L_kl = (grad v)_kl = d v_k / d x_l [1/s], into ``out`` (n,).

    Simple shear u = G y gives gdot = |G|; rigid rotation gives 0.
    """
    d = grad_v.shape[1]
    for i in prange(grad_v.shape[0]):
        s = 0.0
        for a in range(d):
            for b in range(d):
                dab = 0.5 * (grad_v[i, a, b] + grad_v[i, b, a])
                s += dab * dab
        out[i] = math.sqrt(2.0 * s)


@njit(cache=True)
def harmonic_pair(mu_a, mu_b):
    """Cleary's pair viscosity 4 mu_a mu_b / (mu_a + mu_b) [Pa s]; 0 when both are 0.

    It is twice the harmonic mean, so that equal viscosities give 2 mu (the factor the
    xi = d + 2 of physics/fluid.py is derived for); it tends to 4 min(mu_a, mu_b) when
    one dominates, which keeps the momentum flux continuous across viscosity jumps.
    """
    total = mu_a + mu_b
    if total <= 0.0:
        return 0.0
    return 4.0 * mu_a * mu_b / total


#: the fields of the viscosity laws on the fluid set
RHEOLOGY_FIELDS = {
    "fluid": (
        FieldSpec("viscosity", unit="Pa s"),
        FieldSpec("shear_rate", unit="1/s"),
    )
}


class RheologyModule(PhysicsModule):
    """Viscosity laws on the seam (physics/module.py): before the pair passes, each
    fluid particle's shear rate from the velocity gradient of the last rate evaluation
    (the fluid and wall passes fill it, physics/fluid.py and physics/boundary.py) and
    its viscosity from its material's law, temperature and solid fraction; the fluid
    passes then use the seed's harmonic mean 4 mu_a mu_b / (mu_a + mu_b). Step limit:
    h^2 / (6 max(mu / rho)) over the particles, the current largest viscosity.

    The shear rate lags one rate evaluation (half a step with the predictor-corrector):
    an explicit scheme, like the rest of the rates."""

    name = "rheology"

    def __init__(self, table: ViscosityTable, config, state):
        self.table = table
        self._args = table.kernel_args()
        self._empty = np.zeros(0)

    def fields(self):
        return RHEOLOGY_FIELDS

    def prepare(self, sim, time):
        fluid = sim.state.fluid
        shear_rate_from_gradient(fluid["grad_v"], fluid["shear_rate"])
        temperature = fluid.get("temperature", self._empty)
        solid = fluid.get("solid_fraction", self._empty)
        update_viscosity(
            fluid["material"],
            *self._args,
            fluid["shear_rate"],
            temperature,
            solid,
            fluid["viscosity"],
        )

    def dt_limit(self, sim):
        fluid = sim.state.fluid
        if not len(fluid):
            return math.inf
        nu_max = float(np.max(fluid["viscosity"] / fluid["rho"]))
        if nu_max <= 0.0:
            return math.inf
        h = sim.config.h
        return h * h / (6.0 * nu_max)
