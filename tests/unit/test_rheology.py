"""Viscosity laws: each law against numpy values, limits, clamps, the mushy factor, the
shear rate of simple shear and rotation, the pair mean, and the builder's errors."""

import math

import numpy as np
import pytest

from sphcli.physics import rheology as R

GDOT = np.array([0.0, 1e-9, 1e-3, 0.1, 1.0, 7.5, 300.0])
TEMP = np.array([250.0, 290.0, 300.0, 310.0, 400.0])


def _mu(spec, gdot, temp=None, solid_fraction=None, heat=True):
    """update_viscosity on one material for every (gdot, T) pair."""
    table = R.build_viscosity_table([spec], heat=heat)
    gdot = np.asarray(gdot, dtype=float)
    n = gdot.size
    temp = np.zeros(0) if temp is None else np.broadcast_to(temp, (n,)).astype(float)
    fs = np.zeros(0) if solid_fraction is None else np.broadcast_to(solid_fraction, (n,)) * 1.0
    out = np.empty(n)
    R.update_viscosity(np.zeros(n, np.int64), *table.kernel_args(), gdot, temp, fs, out)
    return out


def test_law_ids():
    assert (R.NEWTONIAN, R.ARRHENIUS, R.TABLE_T, R.POWER_LAW) == (0, 1, 2, 3)
    assert (R.BINGHAM, R.HERSCHEL_BULKLEY, R.CROSS) == (4, 5, 6)
    assert R.LAW_IDS == {
        "newtonian": 0,
        "arrhenius": 1,
        "table": 2,
        "power_law": 3,
        "bingham": 4,
        "herschel_bulkley": 5,
        "cross": 6,
    }


def test_newtonian():
    mu = _mu({"law": "newtonian", "viscosity": 1e-3}, GDOT)
    assert np.all(mu == 1e-3)


def test_arrhenius():
    spec = {
        "law": "arrhenius",
        "reference": 2e-3,
        "reference_temperature": 300.0,
        "activation_temperature": 1800.0,
    }
    mu = _mu(spec, np.full(TEMP.size, 5.0), TEMP)
    ref = 2e-3 * np.exp(1800.0 * (1.0 / TEMP - 1.0 / 300.0))
    np.testing.assert_allclose(mu, ref, rtol=1e-13)
    assert mu[2] == pytest.approx(2e-3, rel=1e-15)  # mu_ref at T_ref


def test_table_interpolates_and_clamps():
    tx = np.array([280.0, 300.0, 350.0, 400.0])
    ty = np.array([5.0, 3.0, 1.0, 0.5])
    temp = np.array([200.0, 280.0, 290.0, 300.0, 325.0, 399.0, 400.0, 1e4])
    mu = _mu({"law": "table", "temperature": tx, "viscosity": ty}, np.zeros(temp.size), temp)
    np.testing.assert_allclose(mu, np.interp(temp, tx, ty), rtol=1e-14)
    assert mu[0] == 5.0 and mu[-1] == 0.5


def test_power_law():
    gd = GDOT[2:]
    for n in (0.4, 0.8, 1.5):
        mu = _mu({"law": "power_law", "consistency": 0.5, "index": n}, gd)
        np.testing.assert_allclose(mu, 0.5 * gd ** (n - 1.0), rtol=1e-13)


def test_power_law_n1_is_newtonian_and_rest_is_finite():
    mu = _mu({"law": "power_law", "consistency": 0.7, "index": 1.0}, GDOT)
    assert np.all(mu == 0.7)
    # shear thinning at rest: the 1e-12 floor keeps it finite, the max clamps it
    rest = _mu({"law": "power_law", "consistency": 0.5, "index": 0.5}, [0.0])[0]
    assert math.isfinite(rest) and rest == pytest.approx(0.5 * 1e6)
    capped = _mu({"law": "power_law", "consistency": 0.5, "index": 0.5, "max": 10.0}, [0.0])
    assert capped[0] == 10.0
    # shear thickening at rest: zero, raised by the min
    assert _mu({"law": "power_law", "consistency": 0.5, "index": 2.0}, [0.0])[0] == 0.0
    floor = _mu({"law": "power_law", "consistency": 0.5, "index": 2.0, "min": 1e-3}, [0.0])
    assert floor[0] == 1e-3


def _yield_ref(tau_y, m, gd):
    return tau_y * (1.0 - np.exp(-m * gd)) / gd


def test_bingham():
    spec = {
        "law": "bingham",
        "plastic_viscosity": 0.1,
        "yield_stress": 20.0,
        "regularisation": 50.0,
    }
    gd = GDOT[2:]
    np.testing.assert_allclose(_mu(spec, gd), 0.1 + _yield_ref(20.0, 50.0, gd), rtol=1e-12)
    # gdot -> 0: finite limit mu_p + tau_y m, reached continuously
    rest = _mu(spec, [0.0, 1e-12, 1e-9, 2.1e-12, 1.9e-12])
    np.testing.assert_allclose(rest, 0.1 + 20.0 * 50.0, rtol=1e-7)
    # both sides of the series switch at m gdot = 1e-10 agree with (1 - e^-x) / x
    x = 50.0 * np.array([2.1e-12, 1.9e-12])
    np.testing.assert_allclose(rest[3:], 0.1 + 1000.0 * (1.0 - x / 2.0), rtol=1e-15)
    # large m gdot: stress mu gdot -> tau_y + mu_p gdot (the ideal Bingham fluid)
    stress = _mu(spec, [10.0])[0] * 10.0
    assert stress == pytest.approx(20.0 + 0.1 * 10.0, rel=1e-12)


def test_bingham_without_yield_is_newtonian():
    spec = {"law": "bingham", "plastic_viscosity": 0.1, "yield_stress": 0.0, "regularisation": 0.0}
    assert np.all(_mu(spec, GDOT) == 0.1)


def test_herschel_bulkley():
    spec = {
        "law": "herschel_bulkley",
        "consistency": 0.3,
        "index": 0.6,
        "yield_stress": 5.0,
        "regularisation": 100.0,
    }
    gd = GDOT[2:]
    ref = 0.3 * gd ** (0.6 - 1.0) + _yield_ref(5.0, 100.0, gd)
    np.testing.assert_allclose(_mu(spec, gd), ref, rtol=1e-12)
    # n = 1 is Bingham with mu_p = K
    hb1 = dict(spec, index=1.0)
    bingham = {
        "law": "bingham",
        "plastic_viscosity": 0.3,
        "yield_stress": 5.0,
        "regularisation": 100.0,
    }
    np.testing.assert_allclose(_mu(hb1, GDOT), _mu(bingham, GDOT), rtol=1e-15)
    # tau_y = 0 is the power law
    hb0 = dict(spec, yield_stress=0.0)
    pl = {"law": "power_law", "consistency": 0.3, "index": 0.6}
    np.testing.assert_allclose(_mu(hb0, GDOT), _mu(pl, GDOT), rtol=1e-15)


def test_cross():
    spec = {
        "law": "cross",
        "zero_shear": 10.0,
        "infinite_shear": 0.01,
        "time_constant": 0.5,
        "index": 0.8,
    }
    mu = _mu(spec, GDOT)
    np.testing.assert_allclose(mu, 0.01 + (10.0 - 0.01) / (1.0 + (0.5 * GDOT) ** 0.8), rtol=1e-13)
    assert mu[0] == 10.0  # zero-shear limit
    assert _mu(spec, [1e12])[0] == pytest.approx(0.01, rel=1e-6)  # infinite-shear limit
    # at lambda gdot = 1, halfway between the plateaus
    assert _mu(spec, [2.0])[0] == pytest.approx(0.5 * (10.0 + 0.01), rel=1e-14)


def test_clamps():
    spec = {"law": "power_law", "consistency": 1.0, "index": 0.5, "min": 0.2, "max": 3.0}
    gd = np.array([1e-6, 0.01, 0.25, 1.0, 25.0, 1e4])
    np.testing.assert_allclose(_mu(spec, gd), np.clip(gd**-0.5, 0.2, 3.0), rtol=1e-13)
    only_min = dict(spec, max=None)
    assert _mu(only_min, [1e-6])[0] == pytest.approx(1e3)


def test_mushy_factor():
    spec = {"law": "newtonian", "viscosity": 2e-3, "mushy_viscosity_factor": 1e4, "max": 1e-3}
    fs = np.array([-0.5, 0.0, 0.25, 0.5, 1.0, 1.5])
    mu = _mu(spec, np.zeros(fs.size), np.full(fs.size, 300.0), fs)
    # the clamp acts on the law (2e-3 -> 1e-3), then the factor F^f_s, f_s in [0, 1]
    np.testing.assert_allclose(mu, 1e-3 * 1e4 ** np.clip(fs, 0.0, 1.0), rtol=1e-13)
    # no solid fraction field: no factor
    assert _mu(spec, [0.0], [300.0])[0] == 1e-3


def test_several_materials_share_one_kernel():
    specs = [
        {"law": "newtonian", "viscosity": 1e-3},
        {"law": "table", "temperature": [0.0, 10.0], "viscosity": [1.0, 2.0]},
        {"law": "power_law", "consistency": 0.5, "index": 0.6, "max": 10.0},
        {"law": "table", "temperature": [5.0, 6.0, 7.0], "viscosity": [3.0, 4.0, 6.0]},
    ]
    table = R.build_viscosity_table(specs)
    assert table.table_offsets.tolist() == [0, 0, 2, 2, 5]
    material = np.array([0, 1, 2, 3, 3, 1], np.int64)
    gdot = np.array([1.0, 1.0, 2.0, 1.0, 1.0, 1.0])
    temp = np.array([0.0, 5.0, 0.0, 6.5, 100.0, -1.0])
    out = np.empty(6)
    R.update_viscosity(material, *table.kernel_args(), gdot, temp, np.zeros(0), out)
    np.testing.assert_allclose(out, [1e-3, 1.5, 0.5 * 2.0**-0.4, 5.0, 6.0, 1.0], rtol=1e-14)
    assert table.needs_shear_rate and table.needs_temperature


def test_law_viscosity_direct_and_unknown_id():
    table = R.build_viscosity_table([{"law": "newtonian", "viscosity": 4.0}])
    args = (table.params, 0, table.table_x, table.table_y, table.table_offsets, 1.0, 300.0)
    assert R.law_viscosity(R.NEWTONIAN, *args) == 4.0
    assert math.isnan(R.law_viscosity(99, *args))


def test_max_viscosity():
    specs = [
        {"law": "newtonian", "viscosity": 1e-3},
        {"law": "bingham", "plastic_viscosity": 0.1, "yield_stress": 20.0, "regularisation": 50.0},
        {"law": "power_law", "consistency": 0.5, "index": 0.6},
        {"law": "power_law", "consistency": 0.5, "index": 0.6, "max": 10.0},
        {"law": "cross", "zero_shear": 10.0, "infinite_shear": 0.01,
         "time_constant": 0.5, "index": 0.8},
        {"law": "table", "temperature": [0.0, 10.0], "viscosity": [1.0, 2.0],
         "mushy_viscosity_factor": 100.0},
        {"law": "newtonian", "viscosity": 1e-3, "min": 0.5},
    ]  # fmt: skip
    table = R.build_viscosity_table(specs)
    got = [table.max_viscosity(m) for m in range(len(specs))]
    assert got == [1e-3, 0.1 + 20.0 * 50.0, math.inf, 10.0, 10.0, 200.0, 0.5]
    assert table.max_viscosity() == math.inf
    # the bound holds: no shear rate gives more
    mu = _mu(specs[1], np.logspace(-12, 6, 50))
    assert mu.max() <= table.max_viscosity(1) * (1 + 1e-12)


def test_shear_rate_simple_shear_and_rotation():
    g = 3.5
    grad = np.zeros((4, 2, 2))
    grad[0, 0, 1] = g  # u = G y: d u / d y
    grad[1, 0, 1], grad[1, 1, 0] = 2.0, -2.0  # rigid rotation
    grad[2] = [[1.5, 0.0], [0.0, -1.5]]  # planar extension: gdot = 2 eps
    grad[3] = [[0.0, g], [g, 0.0]]  # pure shear: gdot = 2 G
    out = np.empty(4)
    R.shear_rate_from_gradient(grad, out)
    np.testing.assert_allclose(out, [g, 0.0, 3.0, 2.0 * g], rtol=1e-15, atol=1e-15)


def test_shear_rate_3d_against_numpy():
    rng = np.random.default_rng(4)
    grad = rng.normal(size=(20, 3, 3))
    out = np.empty(20)
    R.shear_rate_from_gradient(grad, out)
    d = 0.5 * (grad + grad.transpose(0, 2, 1))
    np.testing.assert_allclose(out, np.sqrt(2.0 * np.einsum("nij,nij->n", d, d)), rtol=1e-14)
    g = np.zeros((1, 3, 3))
    g[0, 0, 2] = 2.0  # u = 2 z
    R.shear_rate_from_gradient(g, out[:1])
    assert out[0] == pytest.approx(2.0, rel=1e-15)


def test_harmonic_pair():
    assert R.harmonic_pair(0.0, 0.0) == 0.0
    assert R.harmonic_pair(2.0, 2.0) == 4.0  # 2 mu for equal viscosities
    assert R.harmonic_pair(1.0, 3.0) == pytest.approx(4.0 * 3.0 / 4.0)
    assert R.harmonic_pair(0.0, 5.0) == 0.0
    assert R.harmonic_pair(1e-3, 1e3) == pytest.approx(4e-3, rel=1e-5)
    assert R.harmonic_pair(1.0, 3.0) == R.harmonic_pair(3.0, 1.0)


@pytest.mark.parametrize(
    ("spec", "heat", "words"),
    [
        ({"law": "glue"}, True, "unknown viscosity law 'glue'"),
        ({"viscosity": 1.0}, True, "'law' key"),
        (True, True, "'law' key"),
        (
            {"law": "table", "of": "pressure", "temperature": [1.0, 2.0], "viscosity": [1, 2]},
            True,
            "'of' must be 'temperature'",
        ),
        ({"law": "newtonian", "viscosity": 1.0, "visc": 2.0}, True, "unknown key 'visc'"),
        ({"law": "power_law", "consistency": 1.0}, True, "missing key 'index'"),
        ({"law": "power_law", "consistency": 1.0, "index": 0.0}, True, "'index' must be > 0"),
        ({"law": "newtonian", "viscosity": -1.0}, True, "'viscosity' must be >= 0"),
        ({"law": "newtonian", "viscosity": "x"}, True, "must be a number"),
        ({"law": "newtonian", "viscosity": math.nan}, True, "must be finite"),
        ({"law": "newtonian", "viscosity": 1.0, "min": 2.0, "max": 1.0}, True, "exceeds"),
        (
            {"law": "bingham", "plastic_viscosity": 1.0, "yield_stress": 1.0, "regularisation": 0},
            True,
            "'regularisation' must be > 0",
        ),
        (
            {"law": "table", "temperature": [1.0, 1.0], "viscosity": [1.0, 2.0]},
            True,
            "strictly increasing",
        ),
        (
            {"law": "table", "temperature": [1.0, 2.0], "viscosity": [1.0]},
            True,
            "differ in length",
        ),
        ({"law": "table", "temperature": [1.0], "viscosity": [1.0]}, True, "two points"),
        (
            {"law": "arrhenius", "reference": 1.0, "reference_temperature": 300.0,
             "activation_temperature": 100.0},
            False,
            "heat transfer is off",
        ),
        (
            {"law": "table", "temperature": [1.0, 2.0], "viscosity": [1.0, 2.0]},
            False,
            "depends on temperature",
        ),
        (
            {"law": "newtonian", "viscosity": 1.0, "mushy_viscosity_factor": 10.0},
            False,
            "needs a solid fraction",
        ),
    ],
)  # fmt: skip
def test_builder_errors(spec, heat, words):
    with pytest.raises(ValueError, match="material 1") as err:
        R.build_viscosity_table([{"law": "newtonian", "viscosity": 1.0}, spec], heat=heat)
    assert words in str(err.value)


def test_builder_heat_off_accepts_shear_laws_and_empty_list_refused():
    table = R.build_viscosity_table(
        [{"law": "power_law", "consistency": 0.5, "index": 0.6, "mushy_viscosity_factor": 1.0}],
        heat=False,
    )
    assert not table.needs_temperature and table.needs_shear_rate
    assert table.params.shape == (1, R.NPARAM) and table.params[0, R.MU_MAX] == math.inf
    with pytest.raises(ValueError, match="at least one material"):
        R.build_viscosity_table([])


def test_builder_takes_numbers_and_case_dumps():
    # the keys of CASE_FORMAT.md, as a case law's model_dump() gives them (min/max None)
    specs = [
        1.3e-3,
        {"law": "arrhenius", "reference": 1.3e-3, "reference_temperature": 933.0,
         "activation_temperature": 2000.0, "min": None, "max": None},
        {"law": "cross", "zero_shear": 1.0, "infinite_shear": 1.0e-3, "time_constant": 0.1,
         "index": 0.8, "min": None, "max": None},
        {"law": "table", "of": "temperature", "temperature": [1.0, 2.0], "viscosity": [1, 2]},
    ]  # fmt: skip
    table = R.build_viscosity_table(specs)
    assert table.law.tolist() == [R.NEWTONIAN, R.ARRHENIUS, R.CROSS, R.TABLE_T]
    assert table.params[0, R.MU] == 1.3e-3 and table.params[1, R.T_REF] == 933.0
    assert table.params[2, R.MU] == 1.0 and table.params[2, R.MU_INF] == 1.0e-3
    assert table.params[3, R.T_REF] == 1.0  # the first abscissa
    assert np.all(table.params[:, R.MU_MIN] == 0.0) and np.all(table.params[:, R.MUSHY] == 1.0)
