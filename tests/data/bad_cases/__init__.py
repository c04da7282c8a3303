"""The corpus of broken cases: every one must be refused with a clear ``CaseError``.

Each ``*.yaml`` file here opens with ``# expect: <fragment>``: the fragment that the
error message must contain (usually the key path and the gist of the message). Files
without such a line (binary data) are listed in ``EXTRA``. ``BAD_OVERRIDES`` are
``--set`` overrides that break the good case ``tests/data/good_case.yaml``.

``BAD_CASES`` is a list of ``pytest.param(path, overrides, fragment, id=name)``; the
CLI tests can reuse it (``sphcli validate PATH --set ...`` must exit 2 and print the
fragment). Load it by path::

    spec = importlib.util.spec_from_file_location("bad_cases", DIR / "__init__.py")
"""

from pathlib import Path

import pytest

HERE = Path(__file__).resolve().parent
GOOD_CASE = HERE.parent / "good_case.yaml"

EXTRA = {
    "binary_garbage.bin": "not a text (UTF-8) file",
}

BAD_OVERRIDES = [
    ("override_unknown_key", ["time.endd=1"], "unknown key 'endd' in time (did you mean 'end'?)"),
    ("override_unknown_entry", ["materials.watr.density=1"], "no entry 'watr' in materials"),
    ("override_bad_value", ["particles.spacing=abc"], "particles.spacing: expected a number"),
    ("override_negative", ["time.end=-1"], "(from --set time.end=-1)"),
    ("override_no_equals", ["time.end"], "is not of the form key.path=value"),
    ("override_index_range", ["bodies[9].name=x"], "index 9 out of range"),
    ("override_into_scalar", ["time.end.x=1"], "time.end is a value, not a mapping"),
    ("override_bad_yaml", ["gravity=[0, -9.81"], "is not valid YAML"),
    (
        "override_wrong_shape_key",
        ["bodies.3.shape.min=[0, 0]"],
        "unknown key 'min' in bodies[3].shape (allowed: type, center, radius)",
    ),
]


def expected_fragment(path: Path) -> str:
    """The ``# expect:`` fragment of a corpus file."""
    if path.name in EXTRA:
        return EXTRA[path.name]
    first = path.read_text(encoding="utf-8").split("\n", 1)[0]
    prefix = "# expect: "
    if not first.startswith(prefix):
        raise ValueError(f"{path} does not open with '{prefix}<fragment>'")
    return first[len(prefix) :].strip()


def _collect() -> list:
    params = []
    for path in sorted(HERE.iterdir()):
        if path.suffix == ".yaml" or path.name in EXTRA:
            params.append(pytest.param(path, [], expected_fragment(path), id=path.stem))
    for name, overrides, fragment in BAD_OVERRIDES:
        params.append(pytest.param(GOOD_CASE, overrides, fragment, id=name))
    return params


BAD_CASES = _collect()
