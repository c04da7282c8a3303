"""Validation suite: puts this folder on sys.path so the benchmark folders share
``analytic`` (reference solutions) and ``validation_bench`` (the runners, also used by
``scripts/validate.py``)."""

import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
if str(HERE) not in sys.path:
    sys.path.insert(0, str(HERE))
