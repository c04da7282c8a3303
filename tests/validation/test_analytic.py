"""The reference series against the worked values of VALIDATION.md section 4 and 5."""

import math

import numpy as np
import pytest
from analytic import couette, martin_moyce, poiseuille, taylor_green_rate, taylor_green_umax

L = 1.0e-3
# t, Poiseuille u(L/2), u(L/4), Couette u(L/2), u(L/4)  (VALIDATION.md section 4)
WORKED = [
    (0.0225, 4.4655e-6, 4.0479e-6, 4.6055e-7, 1.0174e-8),
    (0.045, 8.4691e-6, 7.0361e-6, 2.3895e-6, 3.0971e-7),
    (0.1125, 1.6500e-5, 1.2739e-5, 7.2569e-6, 2.6360e-6),
    (0.225, 2.2200e-5, 1.6770e-5, 1.0773e-5, 5.0296e-6),
    (0.5, 2.4814e-5, 1.8619e-5, 1.2386e-5, 6.1691e-6),
    (math.inf, 2.5000e-5, 1.8750e-5, 1.2500e-5, 6.2500e-6),
]


@pytest.mark.parametrize("row", WORKED, ids=[f"t={r[0]}" for r in WORKED])
def test_series_match_worked_values(row):
    t, pc, pq, cc, cq = row
    got = [poiseuille(L / 2, t), poiseuille(L / 4, t), couette(L / 2, t), couette(L / 4, t)]
    for value, ref in zip(got, (pc, pq, cc, cq), strict=True):
        # the table has 5 significant digits
        assert abs(value - ref) <= 6e-5 * abs(ref) + 1e-12, f"t={t}: {value:.5e} vs {ref:.5e}"


def test_series_boundary_values():
    for t in (0.0, 0.01, 0.1):
        assert abs(poiseuille(0.0, t)) < 1e-12 and abs(poiseuille(L, t)) < 1e-12
        assert abs(couette(0.0, t)) < 1e-12
    assert np.all(np.abs(poiseuille(np.linspace(0, L, 11), 0.0)) < 1e-9)
    assert abs(couette(L, 0.05) - 2.5e-5) < 1e-12


def test_taylor_green_worked_values():
    # VALIDATION.md section 5, Re = 100
    assert taylor_green_rate(0.01) == pytest.approx(1.57914, rel=1e-5)
    for t, umax in [(0.5, 0.67383), (1.0, 0.45404), (2.0, 0.20615), (5.0, 0.01930)]:
        assert taylor_green_umax(t) == pytest.approx(umax, rel=3e-4)  # 4-5 digits


def test_martin_moyce_window():
    data = martin_moyce(0.8, 3.0)
    assert len(data) == 9 and np.all(np.diff(data[:, 0]) > 0)
