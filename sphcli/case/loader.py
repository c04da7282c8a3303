"""Reading a case file: safe YAML -> overrides -> validated ``Case``.

Every failure is a ``CaseError`` whose ``str()`` is one readable line per problem::

    cases/x.yaml:14: bodies[1].shape.radius: must be greater than 0 (given: -0.1)

The YAML is composed with a node-tracking safe loader so that every key path can cite
its line. Only plain YAML is accepted (mappings, lists, strings, numbers, booleans,
null): tags such as ``!!python/object`` are refused, never executed. Numbers such as
``1e-3`` (no dot) are read as floats, as YAML 1.2 and users expect.
"""

from __future__ import annotations

import copy
import difflib
import hashlib
import json
import re
from collections.abc import Iterable, Iterator
from dataclasses import dataclass
from pathlib import Path
from types import UnionType
from typing import Annotated, Any, Union, get_args, get_origin

import yaml
from pydantic import BaseModel, ValidationError

from sphcli.case.materials import TableViscosity, TemperatureTable
from sphcli.case.models import (
    Case,
    DifferenceShape,
    HeightmapShape,
    MeshShape,
    UnionShape,
    VelocityTable,
)

Loc = tuple[str | int, ...]

MAX_ISSUES = 5

# ---------------------------------------------------------------------------- errors


def format_path(path: Iterable[str | int]) -> str:
    """``("bodies", 1, "shape")`` -> ``"bodies[1].shape"``."""
    text = ""
    for part in path:
        if isinstance(part, int):
            text += f"[{part}]"
        else:
            text += ("." if text else "") + str(part)
    return text


@dataclass(frozen=True)
class CaseIssue:
    """One problem of a case: where (file, line, key path) and what."""

    message: str
    path: str = ""
    line: int | None = None
    file: str | None = None
    origin: str | None = None  # e.g. "--set time.end=-1" when an override caused it

    def __str__(self) -> str:
        where = self.file or "<case>"
        if self.origin is None and self.line is not None:
            where += f":{self.line}"
        text = f"{where}: {self.path}: {self.message}" if self.path else f"{where}: {self.message}"
        if self.origin is not None:
            text += f" (from {self.origin})"
        return text


class CaseError(Exception):
    """A case that cannot be used: the file, the key path, what is wrong.

    ``file``, ``path``, ``line`` and ``message`` describe the first problem; ``issues``
    lists all that were found (``str()`` shows up to five, one per line).
    """

    def __init__(
        self,
        message: str = "",
        *,
        file: str | Path | None = None,
        path: str = "",
        line: int | None = None,
        issues: list[CaseIssue] | None = None,
        total: int | None = None,
    ):
        if not issues:
            issues = [
                CaseIssue(
                    message=message,
                    path=path,
                    line=line,
                    file=None if file is None else str(file),
                )
            ]
        self.issues = issues
        self.total = max(total or len(issues), len(issues))
        first = issues[0]
        self.file = first.file
        self.path = first.path
        self.line = first.line
        self.message = first.message
        super().__init__(str(self))

    def __str__(self) -> str:
        lines = [str(issue) for issue in self.issues[:MAX_ISSUES]]
        more = self.total - len(lines)
        if more > 0:
            lines.append(f"... and {more} more problem(s)")
        return "\n".join(lines)


def case_error(case, path: str, message: str) -> CaseError:
    """A ``CaseError`` of ``message`` at the key ``path`` of a validated ``case``, naming
    its file: the form every set-up step (setup.py and the physics' *_setup.py) raises."""
    return CaseError(message, file=case.source_path, path=path)


# ---------------------------------------------------------------------------- YAML


class _CaseLoader(yaml.SafeLoader):
    """SafeLoader that reads 1e-3 as a float (YAML 1.2)."""


_CaseLoader.add_implicit_resolver(
    "tag:yaml.org,2002:float",
    re.compile(r"^[-+]?[0-9][0-9_]*[eE][-+]?[0-9]+$"),
    list("-+0123456789"),
)


def _index_lines(node: yaml.Node, file: str | None) -> dict[Loc, int]:
    """Key path -> 1-based line of every key and list item; duplicate keys are errors."""
    lines: dict[Loc, int] = {(): node.start_mark.line + 1}
    visited: set[int] = set()
    stack: list[tuple[yaml.Node, Loc]] = [(node, ())]
    while stack:
        current, path = stack.pop()
        if id(current) in visited:  # an alias: indexed where it was anchored
            continue
        visited.add(id(current))
        if isinstance(current, yaml.MappingNode):
            keys: set[str] = set()
            for key_node, value_node in current.value:
                key = key_node.value if isinstance(key_node, yaml.ScalarNode) else None
                if key is None or key == "<<":
                    continue
                line = key_node.start_mark.line + 1
                if key in keys:
                    raise CaseError(
                        f"duplicate key {key!r}",
                        file=file,
                        path=format_path(path + (key,)),
                        line=line,
                    )
                keys.add(key)
                lines.setdefault(path + (key,), line)
                stack.append((value_node, path + (key,)))
        elif isinstance(current, yaml.SequenceNode):
            for i, item in enumerate(current.value):
                lines.setdefault(path + (i,), item.start_mark.line + 1)
                stack.append((item, path + (i,)))
    return lines


def _yaml_error(err: yaml.YAMLError, file: str | None) -> CaseError:
    if isinstance(err, yaml.MarkedYAMLError):
        mark = err.problem_mark or err.context_mark
        line = mark.line + 1 if mark is not None else None
        problem = err.problem or ""
        tag = re.search(r"constructor for the tag '([^']*)'", problem)
        if tag:
            name = tag.group(1).replace("tag:yaml.org,2002:", "!!")
            message = (
                f"YAML tag {name!r} is not allowed: a case is plain YAML (mappings, lists,"
                " strings, numbers, true/false)"
            )
        else:
            column = f", column {mark.column + 1}" if mark is not None else ""
            context = f" {err.context}" if err.context else ""
            message = f"YAML syntax error{column}: {problem}{context}".strip()
        return CaseError(message, file=file, line=line)
    if isinstance(err, yaml.reader.ReaderError):
        return CaseError(
            f"character #x{err.character:04x} is not allowed in YAML ({err.reason})",
            file=file,
        )
    return CaseError(f"cannot read YAML: {' '.join(str(err).split())}", file=file)


def parse_yaml(text: str, file: str | None = None) -> tuple[Any, dict[Loc, int]]:
    """Safe-load one YAML document; returns the data and the key-path -> line map."""
    try:
        loader = _CaseLoader(text)
    except yaml.reader.ReaderError as err:
        line = text[: err.position].count("\n") + 1
        raise CaseError(_yaml_error(err, file).message, file=file, line=line) from None
    try:
        node = loader.get_single_node()
        if node is None:
            return None, {}
        lines = _index_lines(node, file)
        data = loader.construct_document(node)
    except yaml.YAMLError as err:
        raise _yaml_error(err, file) from None
    except RecursionError:
        raise CaseError("YAML nests too deeply", file=file) from None
    finally:
        loader.dispose()
    return data, lines


def read_case_text(path: Path) -> str:
    """The text of a case (or sweep) file; a CaseError naming it where it is missing, a
    folder, unreadable or not UTF-8 text."""
    try:
        raw = path.read_bytes()
    except FileNotFoundError:
        raise CaseError("case file not found", file=path) from None
    except IsADirectoryError:
        raise CaseError("is a folder, not a case file", file=path) from None
    except OSError as err:
        raise CaseError(f"cannot read the case file: {err.strerror or err}", file=path) from None
    try:
        text = raw.decode("utf-8-sig")
    except UnicodeDecodeError as err:
        raise CaseError(
            f"not a text (UTF-8) file: undecodable byte at offset {err.start}", file=path
        ) from None
    if "\x00" in text:
        raise CaseError("not a text file (contains NUL bytes)", file=path)
    return text


# ---------------------------------------------------------------------------- overrides


def _unwrap(tp: Any) -> Any:
    """Strip Annotated and Optional from a type."""
    while True:
        origin = get_origin(tp)
        if origin is Annotated:
            tp = get_args(tp)[0]
            continue
        if origin in (Union, UnionType):
            args = [a for a in get_args(tp) if a is not type(None)]
            if len(args) == 1:
                tp = args[0]
                continue
        return tp


def _union_models(tp: Any) -> list[type[BaseModel]]:
    """The models of a type, unions flattened (a number-or-law is its laws)."""
    origin = get_origin(tp)
    if origin in (Union, UnionType):
        return [m for a in get_args(tp) for m in _union_models(_unwrap(a))]
    if isinstance(tp, type) and issubclass(tp, BaseModel):
        return [tp]
    return []


#: keys that select a union's member (``law``: viscosity laws)
_DISCRIMINATORS = ("type", "law")


def _model_for(tp: Any, data: Any) -> type[BaseModel] | None:
    """The model a mapping is validated as (a union picks its member by ``type``/``law``)."""
    models = _union_models(_unwrap(tp))
    if len(models) == 1:
        return models[0]
    if models and isinstance(data, dict):
        for model in models:
            for key in _DISCRIMINATORS:
                field = model.model_fields.get(key)
                if field is not None and data.get(key) in get_args(field.annotation):
                    return model
    return None


def _split_override(text: str) -> tuple[list[str], str]:
    if not isinstance(text, str) or "=" not in text:
        raise CaseError(f"override {text!r} is not of the form key.path=value")
    key, value = text.split("=", 1)
    key = key.strip()
    tokens: list[str] = []
    for part in key.split("."):
        match = re.fullmatch(r"([^\[\]]*)((?:\[-?\d+\])*)", part)
        if not match or (not match.group(1) and not match.group(2)):
            raise CaseError(f"override {text!r}: bad key path {key!r}")
        if match.group(1):
            tokens.append(match.group(1))
        tokens.extend(re.findall(r"\[(-?\d+)\]", match.group(2)))
    return tokens, value


def _apply_one(data: dict, text: str) -> Loc:
    tokens, raw = _split_override(text)
    try:
        value, _ = parse_yaml(raw, file=None) if raw.strip() else (None, {})
    except CaseError as err:
        raise CaseError(f"override value {raw!r} is not valid YAML: {err.message}") from None
    node: Any = data
    tp: Any = Case
    path: list[str | int] = []
    for depth, token in enumerate(tokens):
        last = depth == len(tokens) - 1
        where = format_path(path) or "the case"
        if isinstance(node, list):
            if not re.fullmatch(r"-?\d+", token):
                raise CaseError(
                    f"override {text!r}: {where} is a list, expected an index, got {token!r}"
                )
            index = int(token)
            if not -len(node) <= index < len(node):
                raise CaseError(
                    f"override {text!r}: index {index} out of range ({where} has"
                    f" {len(node)} entries)"
                )
            index %= len(node)
            inner = _unwrap(tp)
            tp = get_args(inner)[0] if get_origin(inner) is list else Any
            path.append(index)
            if last:
                node[index] = value
            else:
                node = node[index]
            continue
        if not isinstance(node, dict):
            raise CaseError(f"override {text!r}: {where} is a value, not a mapping")
        model = _model_for(tp, node)
        inner = _unwrap(tp)
        if model is not None:
            fields = list(model.model_fields)
            misplaced = getattr(model, "misplaced_keys", {})
            if token not in model.model_fields and token in misplaced:
                raise CaseError(
                    f"override {text!r}: {misplaced[token]}", path=format_path(path + [token])
                )
            if token not in model.model_fields:
                close = difflib.get_close_matches(token, fields, n=1, cutoff=0.6)
                hint = f"did you mean {close[0]!r}?" if close else f"allowed: {', '.join(fields)}"
                raise CaseError(
                    f"override {text!r}: unknown key {token!r} in {where} ({hint})",
                    path=format_path(path + [token]),
                )
            tp = model.model_fields[token].annotation
        elif get_origin(inner) is dict:
            if token not in node and not last:
                names = [str(k) for k in node]
                close = difflib.get_close_matches(token, names, n=1, cutoff=0.6)
                hint = f"did you mean {close[0]!r}?" if close else f"defined: {', '.join(names)}"
                raise CaseError(
                    f"override {text!r}: no entry {token!r} in {where} ({hint})",
                    path=format_path(path + [token]),
                )
            tp = get_args(inner)[1]
        else:
            tp = Any
        path.append(token)
        if last:
            node[token] = value
        else:
            if node.get(token) is None:
                node[token] = {}
            node = node[token]
    return tuple(path)


def apply_overrides(data: dict, overrides: Iterable[str]) -> dict:
    """A copy of case data with ``key.path=value`` overrides applied.

    Paths may index lists as ``bodies[0]`` or ``bodies.0``; values are YAML scalars or
    flow collections (``[1, 2]``), typed later by validation. An unknown key is a
    ``CaseError`` suggesting the nearest key.
    """
    result = copy.deepcopy(data)
    for text in overrides:
        _apply_one(result, text)
    return result


# ---------------------------------------------------------------------------- validation

_GIVEN = {
    "greater_than",
    "greater_than_equal",
    "less_than",
    "less_than_equal",
    "literal_error",
    "float_parsing",
    "float_type",
    "int_parsing",
    "int_type",
    "int_from_float",
    "bool_parsing",
    "bool_type",
    "string_type",
    "finite_number",
    "union_tag_invalid",
}

_TYPE_NAMES = {
    dict: "a mapping",
    list: "a list",
    str: "a string",
    int: "an integer",
    float: "a number",
    bool: "true/false",
    type(None): "nothing (null)",
}


def _given(value: Any) -> str:
    if isinstance(value, dict | list | tuple):
        return _TYPE_NAMES.get(type(value), type(value).__name__)
    text = repr(value)
    return text if len(text) <= 60 else text[:57] + "..."


def _message(err: dict) -> str:
    kind = err["type"]
    ctx = err.get("ctx") or {}
    msg = str(err.get("msg", ""))
    value = err.get("input")
    if kind == "missing":
        return "required key is missing"
    if kind in ("model_type", "model_attributes_type", "dict_type"):
        return f"expected a mapping (key: value), got {_given_type(value)}"
    if kind == "list_type":
        return f"expected a list, got {_given_type(value)}"
    if kind == "union_tag_not_found":
        return f"missing key {_discriminator(ctx)!r} (it selects the kind)"
    if kind == "union_tag_invalid":
        tags = re.findall(r"'([^']*)'", str(ctx.get("expected_tags", "")))
        hint = _close(str(ctx.get("tag")), tags)
        key = _discriminator(ctx)
        return f"unknown {key} {ctx.get('tag')!r}; expected one of {', '.join(tags)}{hint}"
    if kind == "literal_error":
        options = re.findall(r"'([^']*)'|(-?\d+)", str(ctx.get("expected", "")))
        choices = [a or b for a, b in options]
        hint = _close(str(value), choices) if isinstance(value, str) else ""
        return f"must be one of {', '.join(choices)} (given: {_given(value)}){hint}"
    if kind in ("too_short", "too_long"):
        bound = "at least" if kind == "too_short" else "at most"
        limit = ctx.get("min_length") if kind == "too_short" else ctx.get("max_length")
        return f"must have {bound} {limit} entries (given: {ctx.get('actual_length')})"
    if kind == "float_parsing" or kind == "float_type":
        return f"expected a number (given: {_given(value)})"
    if kind.startswith("int_"):
        return f"expected an integer (given: {_given(value)})"
    if kind.startswith("bool_"):
        return f"expected true or false (given: {_given(value)})"
    if kind == "string_type":
        return f"expected a string (given: {_given(value)})"
    if kind == "value_error":
        return msg.removeprefix("Value error, ")
    msg = msg.removeprefix("Value error, ")
    if msg.startswith("Input should be"):
        msg = "must be" + msg[len("Input should be") :]
    if kind in _GIVEN and "given:" not in msg:
        msg += f" (given: {_given(value)})"
    return msg


def _discriminator(ctx: dict) -> str:
    """The key a union error was selecting on (``type``, or ``law`` for viscosity laws)."""
    return str(ctx.get("discriminator") or "'type'").strip("'\"")


def _given_type(value: Any) -> str:
    return _TYPE_NAMES.get(type(value), type(value).__name__)


def _close(word: str, choices: list[str]) -> str:
    close = difflib.get_close_matches(word, choices, n=1, cutoff=0.6)
    return f"; did you mean {close[0]!r}?" if close else ""


def _data_path(loc: tuple, data: Any, keep_last: bool) -> Loc:
    """Map a pydantic location onto the input data (drop union tags and labels)."""
    path: list[str | int] = []
    node = data
    for i, part in enumerate(loc):
        last = i == len(loc) - 1
        in_dict = isinstance(node, dict) and part in node
        in_list = (
            isinstance(node, list) and isinstance(part, int) and -len(node) <= part < len(node)
        )
        if in_dict or in_list:
            path.append(part)
            node = node[part]
        elif last and keep_last and isinstance(part, str):
            path.append(part)
            node = None
        # else: a discriminator tag or a union-member label: not a key of the data
    return tuple(path)


def line_for(path: Loc, lines: dict[Loc, int]) -> int | None:
    """The line of the key ``path``, or of its nearest parent that has one (None)."""
    for n in range(len(path), -1, -1):
        line = lines.get(path[:n])
        if line is not None:
            return line
    return None


def _issues_from(
    exc: ValidationError,
    data: Any,
    file: str | None,
    lines: dict[Loc, int],
    overrides: dict[Loc, str],
) -> list[CaseIssue]:
    raw: list[tuple[Loc, str]] = []
    for err in exc.errors(include_url=False):
        kind = err["type"]
        ctx = err.get("ctx") or {}
        base = _data_path(tuple(err["loc"]), data, keep_last=kind == "missing")
        if kind == "case_check":
            for loc, msg in ctx.get("errors", []):
                raw.append((tuple(loc), msg))
        elif kind == "unknown_key":
            for key, msg in ctx.get("keys", []):
                raw.append((base + (key,), msg))
        elif kind == "extra_forbidden":
            raw.append((_data_path(tuple(err["loc"]), data, True), "unknown key"))
        else:
            raw.append((base, _message(err)))
    issues: list[CaseIssue] = []
    seen: set[tuple[Loc, str]] = set()
    for loc, msg in raw:
        if (loc, msg) in seen:
            continue
        seen.add((loc, msg))
        origin = None
        for opath, otext in overrides.items():
            n = min(len(opath), len(loc))
            if opath[:n] == loc[:n]:
                origin = otext
                break
        issues.append(
            CaseIssue(
                message=msg,
                path=format_path(loc),
                line=line_for(loc, lines),
                file=file,
                origin=origin,
            )
        )
    issues.sort(key=lambda issue: (issue.line is None, issue.line or 0))
    return issues


def iter_files(case: Case) -> Iterator[tuple[Loc, str]]:
    """(key path, file as written) of every file a case refers to."""

    def shape_files(shape: Any, loc: Loc) -> Iterator[tuple[Loc, str]]:
        if isinstance(shape, MeshShape | HeightmapShape):
            yield loc + ("file",), shape.file
        elif isinstance(shape, UnionShape | DifferenceShape):
            for i, part in enumerate(shape.shapes):
                yield from shape_files(part, loc + ("shapes", i))

    for i, body in enumerate(case.bodies):
        yield from shape_files(body.shape, ("bodies", i, "shape"))
        motion_file = getattr(body.motion, "file", None)
        if motion_file is not None:
            yield ("bodies", i, "motion", "file"), motion_file
        for j, held in enumerate(body.held or []):
            yield from shape_files(held.region, ("bodies", i, "held", j, "region"))
            held_file = getattr(held.motion, "file", None)
            if held_file is not None:
                yield ("bodies", i, "held", j, "motion", "file"), held_file
    for i, inlet in enumerate(case.inlets):
        if isinstance(inlet.velocity, VelocityTable):
            yield ("inlets", i, "velocity", "file"), inlet.velocity.file
    for name, mat in case.materials.items():
        loc = ("materials", name)
        if isinstance(getattr(mat, "viscosity", None), TableViscosity):
            yield loc + ("viscosity", "file"), mat.viscosity.file
        thermal = getattr(mat, "thermal", None)
        for key in ("specific_heat", "conductivity"):
            table = getattr(thermal, key, None)
            if isinstance(table, TemperatureTable):
                yield loc + ("thermal", key, "file"), table.file
        phase = getattr(mat, "phase_change", None)
        if phase is not None and isinstance(phase.solid_fraction, TemperatureTable):
            yield loc + ("phase_change", "solid_fraction", "file"), phase.solid_fraction.file


def case_from_dict(
    data: Any,
    source: str | Path = "<dict>",
    base_dir: str | Path | None = None,
    *,
    lines: dict[Loc, int] | None = None,
    overrides: Iterable[str] = (),
    check_files: bool = True,
) -> Case:
    """Validate case data (already parsed YAML) into a ``Case``.

    ``source`` names the data in messages (the file); ``base_dir`` is where relative
    paths resolve (default: the working directory); ``lines`` maps key paths to YAML
    lines for the messages. Every failure is a ``CaseError``.
    """
    file = str(source)
    lines = lines or {}
    override_list = list(overrides)
    if override_list:
        data = _with_override_paths(data, override_list, file)
        data, override_paths = data
    else:
        override_paths = {}
    if not isinstance(data, dict):
        raise CaseError(
            f"a case is a mapping of keys (name, dimensions, domain, ...), got {_given_type(data)}",
            file=file,
            line=lines.get(()),
        )
    try:
        case = Case.model_validate(data)
    except ValidationError as exc:
        issues = _issues_from(exc, data, file, lines, override_paths)
        raise CaseError(issues=issues[:MAX_ISSUES], total=len(issues)) from None
    except RecursionError:
        raise CaseError("the case nests too deeply (a recursive YAML alias?)", file=file) from None
    source_path = Path(source) if source != "<dict>" else None
    case._source = source_path
    case._base_dir = Path(base_dir).resolve() if base_dir is not None else Path.cwd()
    case._lines = dict(lines)
    if check_files:
        missing = []
        for loc, name in iter_files(case):
            resolved = case.resolve_path(name)
            if not resolved.is_file():
                missing.append(
                    CaseIssue(
                        message=f"file not found: {resolved}",
                        path=format_path(loc),
                        line=line_for(loc, lines),
                        file=file,
                    )
                )
        if missing:
            raise CaseError(issues=missing[:MAX_ISSUES], total=len(missing))
    return case


def _with_override_paths(data: Any, overrides: list[str], file: str) -> tuple[Any, dict]:
    if not isinstance(data, dict):
        return data, {}
    result = copy.deepcopy(data)
    paths: dict[Loc, str] = {}
    for text in overrides:
        try:
            paths[_apply_one(result, text)] = f"--set {text}"
        except CaseError as err:
            raise CaseError(err.message, file=file, path=err.path) from None
    return result, paths


def load_case(
    path: str | Path, overrides: Iterable[str] = (), *, check_resources: bool = True
) -> Case:
    """Read, override and validate a case file.

    ``overrides`` are ``key.path=value`` strings (``--set``). With ``check_resources``
    the particle-count estimate must fit in the available memory
    (``estimate.check_memory``). Every failure is a ``CaseError``.
    """
    path = Path(path)
    text = read_case_text(path)
    data, lines = parse_yaml(text, file=str(path))
    if data is None:
        raise CaseError("the case file is empty", file=path)
    case = case_from_dict(data, source=path, base_dir=path.parent, lines=lines, overrides=overrides)
    if check_resources:
        from sphcli.case.estimate import check_memory

        check_memory(case)
    return case


# ---------------------------------------------------------------------------- dump


def case_data(case: Case, *, resolve_files: bool = False) -> dict:
    """The case as plain data (``model_dump(mode="json", exclude_none=True)``)."""
    data = case.model_dump(mode="json", exclude_none=True)
    if resolve_files:
        for loc, name in iter_files(case):
            node: Any = data
            for part in loc[:-1]:
                node = node[part]
            node[loc[-1]] = str(case.resolve_path(name))
    return data


def dump_case(case: Case, *, resolve_files: bool = True) -> str:
    """YAML of the case as run (defaults filled in, overrides applied).

    With ``resolve_files`` (default) file paths are written absolute, so the dump loads
    from any folder (the run directory's ``case.yaml``); without, they stay as written.
    """
    header = f"# sphcli case as run (sha256 {case_hash(case)[:16]})\n"
    body = yaml.safe_dump(
        case_data(case, resolve_files=resolve_files),
        sort_keys=False,
        default_flow_style=None,
        allow_unicode=True,
        width=100,
    )
    return header + body


def case_hash(case: Case) -> str:
    """sha256 of the canonical JSON of the case (file paths as written)."""
    text = json.dumps(case_data(case), sort_keys=True, separators=(",", ":"))
    return hashlib.sha256(text.encode("utf-8")).hexdigest()
