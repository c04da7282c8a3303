"""Every broken case is refused with one clear CaseError naming the key path."""

import copy
import importlib.util
from pathlib import Path

import pytest
import yaml
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from sphcli.case import CaseError, case_from_dict, load_case

DATA = Path(__file__).resolve().parents[1] / "data"
_spec = importlib.util.spec_from_file_location("bad_cases", DATA / "bad_cases" / "__init__.py")
bad_cases = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(bad_cases)


def test_corpus_is_large_enough():
    assert len(bad_cases.BAD_CASES) >= 30


@pytest.mark.parametrize(("path", "overrides", "fragment"), bad_cases.BAD_CASES)
def test_bad_case_is_refused(path, overrides, fragment):
    with pytest.raises(CaseError) as info:
        load_case(path, overrides)
    message = str(info.value)
    assert fragment in message
    assert "Traceback" not in message
    assert len(message.splitlines()) <= 6
    if not overrides:
        assert str(path) in message  # the file is named


def test_messages_cite_lines():
    with pytest.raises(CaseError) as info:
        load_case(DATA / "bad_cases" / "negative_spacing.yaml")
    err = info.value
    assert err.path == "particles.spacing"
    assert err.line == 6
    assert "negative_spacing.yaml:6: particles.spacing" in str(err)


def test_syntax_error_has_line_and_column():
    with pytest.raises(CaseError) as info:
        load_case(DATA / "bad_cases" / "syntax_error.yaml")
    assert info.value.line is not None
    assert "column" in str(info.value)


def test_python_tag_is_not_executed(tmp_path):
    marker = tmp_path / "pwned"
    case = tmp_path / "evil.yaml"
    case.write_text(f"name: !!python/object/apply:os.system ['touch {marker}']\n")
    with pytest.raises(CaseError, match="not allowed"):
        load_case(case)
    assert not marker.exists()


def test_missing_file():
    with pytest.raises(CaseError, match="case file not found"):
        load_case(DATA / "no_such_case.yaml")


def test_folder_is_not_a_case():
    with pytest.raises(CaseError, match="folder"):
        load_case(DATA)


def test_many_errors_are_capped(tmp_path):
    text = (DATA / "good_case.yaml").read_text()
    for key in (
        "density: 1000.0",
        "spacing: 0.02",
        "end: 0.1",
        "cfl: 0.25",
        "interval: 0.02",
        "radius: 0.05",
        "frequency: 2.0",
    ):
        text = text.replace(key, key.split(":")[0] + ": -1")
    path = tmp_path / "many.yaml"
    path.write_text(text)
    with pytest.raises(CaseError) as info:
        load_case(path)
    lines = str(info.value).splitlines()
    assert len(lines) == 6
    assert lines[-1].startswith("... and")
    assert info.value.total >= 7


# ---------------------------------------------------------------------------- fuzzing

GOOD = yaml.safe_load((DATA / "good_case.yaml").read_text())


def _paths(node, prefix=()):
    yield prefix
    if isinstance(node, dict):
        for key, value in node.items():
            yield from _paths(value, prefix + (key,))
    elif isinstance(node, list):
        for i, value in enumerate(node):
            yield from _paths(value, prefix + (i,))


ALL_PATHS = [p for p in _paths(GOOD) if p]
THERMAL = yaml.safe_load((DATA / "good_thermal_case.yaml").read_text())
THERMAL_PATHS = [p for p in _paths(THERMAL) if p]

junk = st.one_of(
    st.none(),
    st.booleans(),
    st.integers(-(10**6), 10**6),
    st.floats(allow_nan=True, allow_infinity=True),
    st.text(max_size=12),
    st.lists(st.floats(-10, 10), max_size=4),
    st.lists(st.text(max_size=5), max_size=3),
    st.dictionaries(st.text(max_size=5), st.integers(), max_size=2),
    st.sampled_from(["__import__('os')", "sin(x", "x.y", "box", "fluid", "wall", "+z"]),
)


@st.composite
def mutated_case(draw, base=GOOD, paths=ALL_PATHS):
    data = copy.deepcopy(base)
    for _ in range(draw(st.integers(1, 3))):
        path = draw(st.sampled_from(paths))
        parent = data
        try:
            for part in path[:-1]:
                parent = parent[part]
            key = path[-1]
            parent[key]  # noqa: B018 - the path may be gone after an earlier mutation
        except (KeyError, IndexError, TypeError):
            continue
        if not isinstance(parent, dict | list):
            continue
        action = draw(st.sampled_from(["delete", "replace", "rename"]))
        if action == "delete":
            del parent[key]
        elif action == "replace":
            parent[key] = draw(junk)
        elif isinstance(parent, dict):
            parent[draw(st.text(min_size=1, max_size=8))] = parent.pop(key)
        else:
            parent[key] = draw(junk)
    return data


@settings(max_examples=200, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(mutated_case())
def test_mutations_raise_only_case_errors(data):
    try:
        case_from_dict(data, source="fuzz.yaml", base_dir=DATA)
    except CaseError as err:
        assert str(err)


@settings(max_examples=200, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(mutated_case(THERMAL, THERMAL_PATHS))
def test_thermal_mutations_raise_only_case_errors(data):
    """Heat, phase change, viscosity laws and wall conditions: junk is a CaseError."""
    try:
        case_from_dict(data, source="fuzz.yaml", base_dir=DATA)
    except CaseError as err:
        assert str(err)


GOOD_TEXT = (DATA / "good_case.yaml").read_text()


@settings(max_examples=200, deadline=None)
@given(st.integers(0, len(GOOD_TEXT) - 1), st.integers(0, 20), st.text(max_size=5))
def test_text_mutations_raise_only_case_errors(tmp_path_factory, start, length, insert):
    path = tmp_path_factory.mktemp("fuzz") / "case.yaml"
    path.write_text(GOOD_TEXT[:start] + insert + GOOD_TEXT[start + length :], encoding="utf-8")
    try:
        load_case(path, check_resources=False)
    except CaseError as err:
        assert str(err)
