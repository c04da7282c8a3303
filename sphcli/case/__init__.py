"""Case files: YAML -> validated pydantic models (``CASE_FORMAT.md``).

from sphcli.case import load_case, CaseError
case = load_case("cases/dam_break_2d.yaml", overrides=["time.end=0.1"])
"""

from sphcli.case.estimate import check_memory, estimate_particles
from sphcli.case.expressions import Expression, ExpressionError, evaluate_value
from sphcli.case.loader import (
    CaseError,
    CaseIssue,
    apply_overrides,
    case_data,
    case_from_dict,
    case_hash,
    dump_case,
    load_case,
    parse_yaml,
)
from sphcli.case.models import Case, case_json_schema, write_schema

__all__ = [
    "Case",
    "CaseError",
    "CaseIssue",
    "Expression",
    "ExpressionError",
    "apply_overrides",
    "case_data",
    "case_from_dict",
    "case_hash",
    "case_json_schema",
    "check_memory",
    "dump_case",
    "estimate_particles",
    "evaluate_value",
    "load_case",
    "parse_yaml",
    "write_schema",
]
