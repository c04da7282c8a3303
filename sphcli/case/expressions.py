"""Restricted arithmetic expressions of the case file.

Where a case expects a per-particle or time-varying number (an initial velocity, an
inlet velocity, a motion amplitude) it accepts a string such as
``"sin(2*pi*x)*cos(2*pi*y)"``. The string is parsed with ``ast.parse(mode="eval")``
and the tree is checked against an allow-list of node types before anything is
evaluated; Python's ``eval``/``exec`` are never used. Evaluation walks the checked
tree with numpy, so one call computes the value for every particle.

Allowed:
- numbers (int and float literals; all arithmetic is done in float64, so ``10**10**10``
  is ``inf``, not a hang),
- the variables ``x``, ``y``, ``z`` [m] and ``t`` [s] (each use site may allow fewer),
  and the constants ``pi`` and ``e``,
- ``+ - * / ** %``, unary ``-``/``+``, comparisons ``< <= > >= == !=`` (giving 1.0 or
  0.0), ``and``/``or``/``not`` on those,
- calls, with positional arguments only, of: ``sin cos tan asin acos atan atan2 sinh
  cosh tanh exp log log10 sqrt abs min max floor ceil sign clip where heaviside``.

``where(cond, a, b)`` picks ``a`` where ``cond`` is non-zero; ``heaviside(s)`` is 1 for
``s >= 0`` and 0 otherwise (a ramp-up: ``3*min(t/0.1, 1)``).
"""

from __future__ import annotations

import ast
from collections.abc import Iterable
from typing import Any

import numpy as np

ALL_VARIABLES = ("x", "y", "z", "t")

CONSTANTS = {"pi": np.pi, "e": np.e}


def _heaviside(s: np.ndarray) -> np.ndarray:
    return np.where(s >= 0.0, 1.0, 0.0)


def _where(cond: np.ndarray, a: np.ndarray, b: np.ndarray) -> np.ndarray:
    return np.where(cond != 0.0, a, b)


def _min(*args: np.ndarray) -> np.ndarray:
    return np.minimum.reduce(np.broadcast_arrays(*args))


def _max(*args: np.ndarray) -> np.ndarray:
    return np.maximum.reduce(np.broadcast_arrays(*args))


#: name -> (function, least number of arguments, most number of arguments)
FUNCTIONS: dict[str, tuple[Any, int, int]] = {
    "sin": (np.sin, 1, 1),
    "cos": (np.cos, 1, 1),
    "tan": (np.tan, 1, 1),
    "asin": (np.arcsin, 1, 1),
    "acos": (np.arccos, 1, 1),
    "atan": (np.arctan, 1, 1),
    "atan2": (np.arctan2, 2, 2),
    "sinh": (np.sinh, 1, 1),
    "cosh": (np.cosh, 1, 1),
    "tanh": (np.tanh, 1, 1),
    "exp": (np.exp, 1, 1),
    "log": (np.log, 1, 1),
    "log10": (np.log10, 1, 1),
    "sqrt": (np.sqrt, 1, 1),
    "abs": (np.abs, 1, 1),
    "min": (_min, 2, 64),
    "max": (_max, 2, 64),
    "floor": (np.floor, 1, 1),
    "ceil": (np.ceil, 1, 1),
    "sign": (np.sign, 1, 1),
    "clip": (np.clip, 3, 3),
    "where": (_where, 3, 3),
    "heaviside": (_heaviside, 1, 1),
}

_BINOPS: dict[type, Any] = {
    ast.Add: np.add,
    ast.Sub: np.subtract,
    ast.Mult: np.multiply,
    ast.Div: np.divide,
    ast.Pow: np.power,
    ast.Mod: np.mod,
}

_CMPOPS: dict[type, Any] = {
    ast.Lt: np.less,
    ast.LtE: np.less_equal,
    ast.Gt: np.greater,
    ast.GtE: np.greater_equal,
    ast.Eq: np.equal,
    ast.NotEq: np.not_equal,
}

MAX_LENGTH = 2000


class ExpressionError(ValueError):
    """A case expression that is not allowed or does not parse."""


def _describe(node: ast.AST) -> str:
    """A short human name for a refused node."""
    names = {
        ast.Attribute: "attribute access",
        ast.Subscript: "subscripts",
        ast.Lambda: "lambda",
        ast.Starred: "starred arguments",
        ast.Tuple: "tuples",
        ast.List: "lists",
        ast.Dict: "dicts",
        ast.Set: "sets",
        ast.ListComp: "comprehensions",
        ast.GeneratorExp: "comprehensions",
        ast.IfExp: "'a if c else b' (use where(c, a, b))",
        ast.NamedExpr: "assignment",
        ast.JoinedStr: "strings",
        ast.Await: "await",
    }
    for kind, text in names.items():
        if isinstance(node, kind):
            return text
    return type(node).__name__


class Expression:
    """A checked expression in ``x``, ``y``, ``z``, ``t``.

    ``Expression(text, allowed=("t",))`` refuses any variable but ``t``. ``variables`` is
    the set of variables the text actually uses; ``evaluate(x=..., t=...)`` returns a
    float64 array broadcast to the shapes of the inputs given (a constant expression
    broadcasts to the shape of ``x``).
    """

    def __init__(self, text: str, allowed: Iterable[str] = ALL_VARIABLES):
        if not isinstance(text, str):
            raise ExpressionError(f"an expression must be a string, got {type(text).__name__}")
        self.text = text.strip()
        self.allowed = tuple(allowed)
        if not self.text:
            raise ExpressionError("empty expression")
        if len(self.text) > MAX_LENGTH:
            raise ExpressionError(f"expression longer than {MAX_LENGTH} characters")
        try:
            tree = ast.parse(self.text, mode="eval")
        except SyntaxError as err:
            col = f" at column {err.offset}" if err.offset else ""
            raise ExpressionError(f"invalid expression {self.text!r}: {err.msg}{col}") from None
        except (RecursionError, MemoryError, ValueError):
            raise ExpressionError(f"expression {self.text[:40]!r}... nests too deeply") from None
        used: set[str] = set()
        try:
            self._check(tree.body, used)
        except RecursionError:
            raise ExpressionError(f"expression {self.text[:40]!r}... nests too deeply") from None
        self._tree = tree.body
        self.variables = frozenset(used)

    def __repr__(self) -> str:
        return f"Expression({self.text!r})"

    def __str__(self) -> str:
        return self.text

    @property
    def is_constant(self) -> bool:
        """True when no variable occurs in the expression."""
        return not self.variables

    def _refuse(self, what: str) -> ExpressionError:
        return ExpressionError(f"{what} not allowed in expression {self.text!r}")

    def _check(self, node: ast.AST, used: set[str]) -> None:
        if isinstance(node, ast.Constant):
            value = node.value
            if isinstance(value, bool) or not isinstance(value, int | float):
                kind = "strings" if isinstance(value, str | bytes) else repr(value)
                raise self._refuse(kind)
            return
        if isinstance(node, ast.Name):
            if node.id in CONSTANTS:
                return
            if node.id in self.allowed:
                used.add(node.id)
                return
            if node.id in ALL_VARIABLES:
                raise ExpressionError(
                    f"variable {node.id!r} not allowed here in expression {self.text!r}"
                    f" (allowed: {', '.join(self.allowed) or 'none'})"
                )
            if node.id in FUNCTIONS:
                raise ExpressionError(
                    f"function {node.id!r} used without calling it in {self.text!r}"
                )
            raise ExpressionError(
                f"unknown name {node.id!r} in expression {self.text!r} (allowed variables:"
                f" {', '.join(self.allowed) or 'none'}; constants: pi, e; functions:"
                f" {', '.join(FUNCTIONS)})"
            )
        if isinstance(node, ast.BinOp):
            if type(node.op) not in _BINOPS:
                raise self._refuse(f"operator {type(node.op).__name__}")
            self._check(node.left, used)
            self._check(node.right, used)
            return
        if isinstance(node, ast.UnaryOp):
            if not isinstance(node.op, ast.USub | ast.UAdd | ast.Not):
                raise self._refuse(f"operator {type(node.op).__name__}")
            self._check(node.operand, used)
            return
        if isinstance(node, ast.Compare):
            for op in node.ops:
                if type(op) not in _CMPOPS:
                    raise self._refuse(f"comparison {type(op).__name__}")
            self._check(node.left, used)
            for item in node.comparators:
                self._check(item, used)
            return
        if isinstance(node, ast.BoolOp):
            for item in node.values:
                self._check(item, used)
            return
        if isinstance(node, ast.Call):
            if isinstance(node.func, ast.Attribute):
                raise self._refuse(f"attribute access ('.{node.func.attr}')")
            if not isinstance(node.func, ast.Name):
                raise self._refuse(f"calling {_describe(node.func)}")
            name = node.func.id
            if name not in FUNCTIONS:
                raise ExpressionError(
                    f"function {name!r} not allowed in expression {self.text!r}"
                    f" (allowed: {', '.join(FUNCTIONS)})"
                )
            if node.keywords:
                raise self._refuse(f"keyword arguments to {name}()")
            _, least, most = FUNCTIONS[name]
            if not least <= len(node.args) <= most:
                count = str(least) if least == most else f"{least} or more"
                raise ExpressionError(
                    f"{name}() takes {count} argument(s), got {len(node.args)} in {self.text!r}"
                )
            for arg in node.args:
                if isinstance(arg, ast.Starred):
                    raise self._refuse("starred arguments")
                self._check(arg, used)
            return
        if isinstance(node, ast.Attribute):
            raise self._refuse(f"attribute access ('.{node.attr}')")
        raise self._refuse(_describe(node))

    def evaluate(self, **arrays: Any) -> np.ndarray:
        """The value at the given points and times, as a float64 array.

        Keyword arguments are the variables (``x``, ``y``, ``z`` [m], ``t`` [s]); extra
        ones are ignored, a variable that the expression uses must be given. The result
        has the broadcast shape of all inputs given.
        """
        missing = sorted(self.variables - arrays.keys())
        if missing:
            raise ExpressionError(
                f"expression {self.text!r} needs variable(s) {', '.join(missing)}"
            )
        values = {k: np.asarray(v, dtype=np.float64) for k, v in arrays.items()}
        shape = np.broadcast_shapes(*(v.shape for v in values.values())) if values else ()
        with np.errstate(all="ignore"):
            result = self._eval(self._tree, values)
        return np.array(np.broadcast_to(result, shape), dtype=np.float64)

    def _eval(self, node: ast.AST, env: dict[str, np.ndarray]) -> np.ndarray:
        if isinstance(node, ast.Constant):
            return np.float64(node.value)
        if isinstance(node, ast.Name):
            if node.id in CONSTANTS:
                return np.float64(CONSTANTS[node.id])
            return env[node.id]
        if isinstance(node, ast.BinOp):
            return _BINOPS[type(node.op)](self._eval(node.left, env), self._eval(node.right, env))
        if isinstance(node, ast.UnaryOp):
            value = self._eval(node.operand, env)
            if isinstance(node.op, ast.USub):
                return np.negative(value)
            if isinstance(node.op, ast.Not):
                return np.where(value == 0.0, 1.0, 0.0)
            return value
        if isinstance(node, ast.Compare):
            left = self._eval(node.left, env)
            result = np.float64(1.0)
            for op, comparator in zip(node.ops, node.comparators, strict=True):
                right = self._eval(comparator, env)
                result = result * _CMPOPS[type(op)](left, right)
                left = right
            return np.asarray(result, dtype=np.float64)
        if isinstance(node, ast.BoolOp):
            flags = [self._eval(v, env) != 0.0 for v in node.values]
            combine = np.logical_and if isinstance(node.op, ast.And) else np.logical_or
            return np.asarray(combine.reduce(np.broadcast_arrays(*flags)), dtype=np.float64)
        if isinstance(node, ast.Call):
            func = FUNCTIONS[node.func.id][0]  # type: ignore[union-attr]
            return np.asarray(func(*(self._eval(a, env) for a in node.args)), dtype=np.float64)
        raise self._refuse(_describe(node))  # unreachable: _check refused it already


def evaluate_value(value: float | str, **arrays: Any) -> np.ndarray:
    """A case value (a number or an expression string) at the given points/times."""
    if isinstance(value, str):
        return Expression(value).evaluate(**arrays)
    values = [np.asarray(v, dtype=np.float64) for v in arrays.values()]
    shape = np.broadcast_shapes(*(v.shape for v in values)) if values else ()
    return np.full(shape, float(value), dtype=np.float64)
