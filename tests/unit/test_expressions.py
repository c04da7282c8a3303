"""The restricted expression evaluator: right values, and nothing but arithmetic."""

import numpy as np
import pytest

from sphcli.case.expressions import Expression, ExpressionError, evaluate_value

X = np.linspace(-1.0, 1.0, 7)
Y = np.linspace(0.0, 2.0, 7)


def test_taylor_green_velocity():
    u = Expression("sin(2*pi*x)*cos(2*pi*y)").evaluate(x=X, y=Y)
    np.testing.assert_allclose(u, np.sin(2 * np.pi * X) * np.cos(2 * np.pi * Y), rtol=1e-15)


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        ("1 + 2*3 - 4/2", 5.0),
        ("2**10 % 7", 2.0**10 % 7),
        ("-x + +y", -X + Y),
        ("atan2(y, x)", np.arctan2(Y, X)),
        ("exp(log(2)) + log10(100) + sqrt(16)", 2.0 + 2.0 + 4.0),
        ("abs(x) + floor(x) + ceil(y)", np.abs(X) + np.floor(X) + np.ceil(Y)),
        ("min(x, y, 0.5) + max(x, 0)", np.minimum(np.minimum(X, Y), 0.5) + np.maximum(X, 0)),
        ("where(x > 0, 1, -1)", np.where(X > 0, 1.0, -1.0)),
        ("heaviside(x)", np.where(X >= 0, 1.0, 0.0)),
        ("(x < 0) * 3 + (0 <= x < 0.5)", (X < 0) * 3.0 + ((X >= 0) & (X < 0.5))),
        ("x > 0 and y > 1", ((X > 0) & (Y > 1)).astype(float)),
        ("not x > 0", (~(X > 0)).astype(float)),
        (
            "sinh(x) + cosh(x) - tanh(x) + tan(x) + asin(x) + acos(x) + atan(x)",
            np.sinh(X)
            + np.cosh(X)
            - np.tanh(X)
            + np.tan(X)
            + np.arcsin(X)
            + np.arccos(X)
            + np.arctan(X),
        ),
        ("e + pi", np.e + np.pi),
        ("clip(x, -0.5, 0.5) + sign(x)", np.clip(X, -0.5, 0.5) + np.sign(X)),
    ],
)
def test_values(text, expected):
    result = Expression(text).evaluate(x=X, y=Y)
    assert result.shape == X.shape
    np.testing.assert_allclose(result, np.broadcast_to(expected, X.shape), rtol=1e-14)


def test_constant_broadcasts_to_inputs():
    expr = Expression("2.5")
    assert expr.variables == frozenset()
    assert expr.is_constant
    out = expr.evaluate(x=np.zeros((3, 4)))
    assert out.shape == (3, 4)
    assert np.all(out == 2.5)
    assert expr.evaluate().shape == ()


def test_time_expression_broadcasts_to_points():
    out = Expression("3*min(t/0.1, 1)").evaluate(x=X, t=0.05)
    np.testing.assert_allclose(out, np.full(X.shape, 1.5))


def test_variables_used():
    assert Expression("x*t + sin(y)").variables == {"x", "y", "t"}


def test_missing_variable():
    with pytest.raises(ExpressionError, match="needs variable"):
        Expression("x + y").evaluate(x=X)


def test_big_powers_do_not_hang():
    assert np.isinf(Expression("10**10**10").evaluate())


def test_evaluate_value_accepts_numbers():
    np.testing.assert_array_equal(evaluate_value(2.0, x=X), np.full(X.shape, 2.0))
    np.testing.assert_allclose(evaluate_value("2*x", x=X), 2 * X)


@pytest.mark.parametrize(
    ("text", "fragment"),
    [
        ("__import__('os')", "function '__import__' not allowed"),
        ("__import__('os').system('ls')", "attribute access ('.system')"),
        ("x.__class__", "attribute access ('.__class__')"),
        ("().__class__", "attribute access ('.__class__')"),
        ("().__class__.__bases__[0]", "subscripts"),
        ("lambda: 1", "lambda"),
        ("'abc'", "strings"),
        ("b'abc'", "strings"),
        ("open", "unknown name 'open'"),
        ("os", "unknown name 'os'"),
        ("[1, 2]", "lists"),
        ("x[0]", "subscripts"),
        ("{1: 2}", "dicts"),
        ("[i for i in x]", "comprehensions"),
        ("1 if x else 2", "where(c, a, b)"),
        ("sin(x=1)", "keyword arguments"),
        ("sin(*x)", "starred"),
        ("sin(1, 2)", "takes 1 argument"),
        ("sin", "without calling"),
        ("x @ y", "operator MatMult"),
        ("x // y", "operator FloorDiv"),
        ("x << 1", "operator LShift"),
        ("x is y", "comparison Is"),
        ("True", "True"),
        ("1j", "1j"),
        ("(x := 1)", "assignment"),
        ("f'{x}'", "strings"),
        ("sin(x", "invalid expression"),
        ("", "empty"),
        pytest.param("x" + "+x" * 2000, "longer than", id="too-long"),
        pytest.param("(" * 500 + "x" + ")" * 500, "nested", id="too-deep"),
    ],
)
def test_refused(text, fragment):
    with pytest.raises(ExpressionError) as info:
        Expression(text)
    assert fragment in str(info.value)


def test_restricted_variables():
    Expression("sin(t)", allowed=("t",))
    with pytest.raises(ExpressionError, match="variable 'x' not allowed here"):
        Expression("x*t", allowed=("t",))


def test_expression_error_is_a_value_error():
    assert issubclass(ExpressionError, ValueError)
