"""Tables of case files: time tables (a motion's poses, an inlet's velocities) and
property tables (a material property against temperature).

A table is a CSV file (commas, semicolons or whitespace between numbers; a header
line and ``#`` comments are skipped) with one row per abscissa, strictly increasing.
A time table's first column is the time [s], from zero or later; what the other
columns hold is the caller's (solver/motion.py, solver/inlets.py). A property table
has two columns: the abscissa (temperature [K]) and the property. This module reads
and checks the numbers, and interpolates linearly between rows, holding the first and
last row beyond the ends.
"""

import math
from pathlib import Path

import numpy as np


def _parse_rows(text: str, columns: dict[int, str]) -> tuple[np.ndarray, list[int]]:
    """The rows of numbers as an (n, k) array, n >= 2, and their line numbers.

    ``columns`` maps each accepted column count to its names, for the messages.
    """
    rows: list[list[float]] = []
    lines: list[int] = []
    for number, line in enumerate(text.splitlines(), start=1):
        stripped = line.strip()
        if not stripped or stripped.startswith("#"):
            continue
        fields = stripped.replace(",", " ").replace(";", " ").split()
        try:
            values = [float(f) for f in fields]
        except ValueError:
            if rows:
                raise ValueError(f"line {number} is not a row of numbers: {stripped!r}") from None
            continue  # a header line
        rows.append(values)
        lines.append(number)
    expected = " or ".join(f"{n} columns ({names})" for n, names in columns.items())
    if len(rows) < 2:
        raise ValueError(f"has {len(rows)} rows of numbers; expected at least 2 rows of {expected}")
    for values, number in zip(rows, lines, strict=True):
        if len(values) not in columns:
            raise ValueError(f"line {number} has {len(values)} columns; expected {expected}")
        if len(values) != len(rows[0]):
            raise ValueError(
                f"line {number} has {len(values)} columns, the first row {len(rows[0])}"
            )
        if not all(math.isfinite(v) for v in values):
            raise ValueError(f"line {number} holds a value that is not finite")
    return np.array(rows, dtype=np.float64), lines


def _check_increasing(x: np.ndarray, lines: list[int], what: str, symbol: str) -> None:
    steps = np.diff(x)
    if np.any(steps <= 0.0):
        i = int(np.argmax(steps <= 0.0)) + 1
        raise ValueError(
            f"{what} must increase strictly; line {lines[i]} has {symbol} = {x[i]:g} after"
            f" {symbol} = {x[i - 1]:g}"
        )


def parse_time_table(text: str, columns: dict[int, str], origin: str = "zero") -> np.ndarray:
    """The rows of a table as an (n, k) array, n >= 2, k one of ``columns``' keys.

    ``columns`` maps each accepted column count to its names, for the messages;
    ``origin`` names what the times count from.
    Raises ``ValueError`` with what is wrong and what is expected.
    """
    data, lines = _parse_rows(text, columns)
    times = data[:, 0]
    _check_increasing(times, lines, "times", "t")
    if times[0] < 0.0:
        raise ValueError(f"times are counted from {origin}; t = {times[0]:g} < 0")
    return data


def parse_property_table(
    text: str,
    names: tuple[str, str] = ("temperature [K]", "value"),
    *,
    positive: bool = False,
) -> tuple[np.ndarray, np.ndarray]:
    """The two columns (x, y) of a property table, x strictly increasing, n >= 2 rows.

    ``names`` names the columns in the messages, e.g. ``("temperature [K]",
    "viscosity [Pa s]")``; with ``positive`` every y must be > 0. Raises ``ValueError``
    with what is wrong and what is expected.
    """
    data, lines = _parse_rows(text, {2: ", ".join(names)})
    x, y = data[:, 0].copy(), data[:, 1].copy()
    _check_increasing(x, lines, f"the {names[0]} column", names[0].split(" [")[0])
    if positive and np.any(y <= 0.0):
        i = int(np.argmax(y <= 0.0))
        raise ValueError(f"line {lines[i]}: {names[1]} must be greater than 0 (given: {y[i]:g})")
    return x, y


def read_property_table(
    path: str | Path,
    names: tuple[str, str] = ("temperature [K]", "value"),
    *,
    positive: bool = False,
) -> tuple[np.ndarray, np.ndarray]:
    """``parse_property_table`` of a file; a file that cannot be read is a ``ValueError``."""
    try:
        text = Path(path).read_text(encoding="utf-8-sig")
    except (OSError, UnicodeDecodeError) as err:
        reason = err.strerror if isinstance(err, OSError) and err.strerror else str(err)
        raise ValueError(f"cannot read {path}: {reason}") from None
    return parse_property_table(text, names, positive=positive)


def check_covers(x: np.ndarray, values, what: str) -> None:
    """Raise ``ValueError`` when a value of ``values`` (a number or an array of any
    shape) lies outside [x[0], x[-1]] or is NaN.

    ``what`` names the values in the message, e.g. ``"initial temperature [K]"``; beyond
    the ends a table holds its first and last row, which is rarely what was meant.
    """
    v = np.asarray(values, dtype=np.float64).ravel()
    lo, hi = float(x[0]), float(x[-1])
    outside = ~((v >= lo) & (v <= hi))  # NaN is outside too
    if np.any(outside):
        bad = float(v[np.argmax(outside)])
        raise ValueError(
            f"{what} {bad:g} lies outside the table's range [{lo:g}, {hi:g}]: extend the table"
        )


def interpolate_rows(times: np.ndarray, values: np.ndarray, t: float) -> np.ndarray:
    """values (n, k) interpolated linearly at ``t``; the end rows held beyond the ends."""
    return np.array([np.interp(t, times, values[:, j]) for j in range(values.shape[1])])
