"""Property tables (a material property against temperature): reading and checks."""

import numpy as np
import pytest

from sphcli.io.tables import check_covers, parse_property_table, read_property_table

NAMES = ("temperature [K]", "viscosity [Pa s]")


@pytest.mark.parametrize(
    "text",
    [
        "900.0, 1.0\n950.0, 0.5\n1000.0, 0.25\n",
        "temperature [K], viscosity [Pa s]\n900, 1.0\n950, 0.5\n1000, 0.25\n",
        "# mu of T\nT;mu\n900;1.0\n\n950;0.5\n1000;0.25\n",
        "900 1.0\n950\t0.5\n1000 2.5e-1\n",
    ],
)
def test_reads_two_columns_with_or_without_header(text):
    x, y = parse_property_table(text, NAMES)
    np.testing.assert_array_equal(x, [900.0, 950.0, 1000.0])
    np.testing.assert_array_equal(y, [1.0, 0.5, 0.25])
    assert x.dtype == np.float64 and y.dtype == np.float64


@pytest.mark.parametrize(
    ("text", "message"),
    [
        ("T,mu\n900,1.0\n", "has 1 rows of numbers; expected at least 2 rows of 2 columns"),
        ("", "has 0 rows of numbers"),
        (
            "900,1.0\n950,0.5\n940,0.7\n",
            "the temperature [K] column must increase strictly; line 3 has temperature = 940"
            " after temperature = 950",
        ),
        ("900,1.0\n900,0.5\n", "must increase strictly; line 2"),
        ("900,1.0,2.0\n950,0.5,1.0\n", "line 1 has 3 columns; expected 2 columns"),
        ("900,1.0\n950,nan\n", "line 2 holds a value that is not finite"),
        ("900,1.0\nabc,0.5\n", "line 2 is not a row of numbers"),
    ],
)
def test_bad_tables_say_what_is_wrong(text, message):
    with pytest.raises(ValueError) as info:
        parse_property_table(text, NAMES)
    assert message in str(info.value)
    assert "temperature [K], viscosity [Pa s]" in str(info.value) or "line" in str(info.value)


def test_positive_values():
    x, y = parse_property_table("900,1.0\n950,0.0\n", NAMES)
    assert y[1] == 0.0
    with pytest.raises(ValueError, match=r"line 2: viscosity \[Pa s\] must be greater than 0"):
        parse_property_table("900,1.0\n950,0.0\n", NAMES, positive=True)


def test_read_from_file(tmp_path):
    path = tmp_path / "c.csv"
    path.write_text("\ufefftemperature,c\n300,900\n1000,1180\n", encoding="utf-8")
    x, y = read_property_table(path, ("temperature [K]", "specific heat [J/kg/K]"))
    np.testing.assert_array_equal(x, [300.0, 1000.0])
    np.testing.assert_array_equal(y, [900.0, 1180.0])
    with pytest.raises(ValueError, match="cannot read"):
        read_property_table(tmp_path / "missing.csv")


def test_the_test_fixture_tables_are_good():
    from pathlib import Path

    tables = Path(__file__).resolve().parents[1] / "data" / "property_tables"
    for name in ("mu_of_T.csv", "c_of_T.csv", "fs_of_T.csv"):
        x, y = read_property_table(tables / name, positive=name != "fs_of_T.csv")
        assert len(x) >= 2


def test_check_covers():
    x = np.array([900.0, 950.0, 1000.0])
    check_covers(x, 900.0, "initial temperature [K]")
    check_covers(x, [900.0, 975.0, 1000.0], "initial temperature [K]")
    with pytest.raises(ValueError) as info:
        check_covers(x, [950.0, 1200.0], "inlet temperature [K]")
    assert str(info.value) == (
        "inlet temperature [K] 1200 lies outside the table's range [900, 1000]: extend the table"
    )
    with pytest.raises(ValueError, match="850 lies outside"):
        check_covers(x, np.array([[850.0]]), "wall temperature [K]")
