"""Parameter sweeps: one base case, many variants, one ``summary.csv``.

A sweep file (CASE_FORMAT.md, "Sweep file") names a base case, parameters as dotted
key paths with lists of values (``mode: grid``, the cartesian product, or ``zip``), an
output folder and metrics. Each variant ``v000``, ``v001``, ... is the base case with
``--set``-style overrides and runs as an ordinary run directory ``<output>/<id>/``
(its ``case.yaml`` is the resolved case, so ``sphcli restart <output>/v001`` works).

Each metric reduces one probe column of a variant to one number:

- ``at: t``: the value at time t [s], linear interpolation between samples (NaN
  outside the sampled times);
- ``reduce: max | min | mean``, optional ``window: [t0, t1]``: over the samples with
  t0 <= time <= t1 (``mean`` is the plain mean of those samples; probes sample at a
  fixed interval);
- ``first_above: v`` / ``first_below: v``: the first time the column reaches v
  (>= v / <= v), linear interpolation between the two samples around the crossing;
  the first sample's time when it starts there; NaN if never.

Variants run in a local process pool (``workers``) or as tasks on a Dask distributed
cluster (``scheduler``). One failing variant (a bad value, a diverged run, an
exception) never stops the others: its row says ``failed`` or ``diverged``.

Scripted use::

    from sphcli.sweep import run_sweep
    rows = run_sweep("cases/viscosity_sweep.yaml", workers=2)
    import pandas; pandas.DataFrame(rows)
"""

from __future__ import annotations

import contextlib
import csv
import itertools
import json
import math
import multiprocessing
import os
import shutil
import sys
import threading
import time
import traceback
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Literal

from pydantic import Field, ValidationError, model_validator

from sphcli.case.loader import (
    CaseError,
    _data_path,
    _issues_from,
    _message,
    apply_overrides,
    case_from_dict,
    case_hash,
    format_path,
    parse_yaml,
)
from sphcli.case.models import Case, CaseModel

STATUSES = ("done", "failed", "diverged")
SUMMARY = "summary.csv"
SWEEP_JSON = "sweep.json"
EXIT_DONE, EXIT_DIVERGED, EXIT_INTERRUPTED = 0, 3, 130

# ---------------------------------------------------------------------------- models


class Metric(CaseModel):
    """One number per variant from one probe column (exactly one reduction)."""

    name: str = Field(
        pattern=r"^[A-Za-z_][A-Za-z0-9_\-]*$", description="column name in summary.csv"
    )
    probe: str = Field(description="probe name of the base case (probes/<probe>.csv)")
    column: str = Field(description="column of the probe CSV, e.g. max, pressure, height")
    at: float | None = Field(default=None, description="value at this time [s] (interpolated)")
    reduce: Literal["max", "min", "mean"] | None = Field(
        default=None, description="max, min or mean of the samples (in window)"
    )
    window: tuple[float, float] | None = Field(
        default=None, description="[t0, t1] [s] for reduce; default all samples"
    )
    first_above: float | None = Field(
        default=None, description="time [s] the column first reaches this value from below"
    )
    first_below: float | None = Field(
        default=None, description="time [s] the column first reaches this value from above"
    )

    @model_validator(mode="after")
    def _one_reduction(self) -> Metric:
        given = [
            k
            for k in ("at", "reduce", "first_above", "first_below")
            if getattr(self, k) is not None
        ]
        if len(given) != 1:
            raise ValueError(
                f"metric {self.name!r}: give exactly one of at, reduce, first_above, "
                f"first_below (given: {', '.join(given) or 'none'})"
            )
        if self.window is not None:
            if self.reduce is None:
                raise ValueError(f"metric {self.name!r}: window goes with reduce")
            if not self.window[0] <= self.window[1]:
                raise ValueError(f"metric {self.name!r}: window [t0, t1] needs t0 <= t1")
        return self


class SweepSpec(CaseModel):
    """A sweep file (CASE_FORMAT.md, "Sweep file")."""

    base: str = Field(description="base case file, relative to the sweep file")
    mode: Literal["grid", "zip"] = Field(
        default="grid", description="grid: cartesian product; zip: the i-th values together"
    )
    parameters: dict[str, list[Any]] = Field(
        description="dotted key path into the case -> list of values", min_length=1
    )
    output: str = Field(description="output folder, relative to the working directory")
    metrics: list[Metric] = Field(default_factory=list, description="summary metrics")


@dataclass
class Variant:
    """One point of the sweep."""

    id: str
    values: dict[str, Any]

    @property
    def overrides(self) -> list[str]:
        return [f"{k}={json.dumps(v)}" for k, v in self.values.items()]


@dataclass
class Sweep:
    """A validated sweep: the spec, the base case data and the variants."""

    path: Path
    spec: SweepSpec
    base_path: Path
    base_data: dict
    base_lines: dict
    base_case: Case
    variants: list[Variant] = field(default_factory=list)

    @property
    def output(self) -> Path:
        return Path(self.spec.output)

    @property
    def parameters(self) -> list[str]:
        return list(self.spec.parameters)

    @property
    def metric_names(self) -> list[str]:
        return [m.name for m in self.spec.metrics]

    def columns(self) -> list[str]:
        return [
            "variant",
            *self.parameters,
            *self.metric_names,
            "status",
            "wall_seconds",
            "message",
        ]

    def variant_data(self, variant: Variant) -> dict:
        """The variant's case data (base data with its overrides applied)."""
        return apply_overrides(self.base_data, variant.overrides)

    def build(self, variant: Variant) -> Case:
        """The variant's validated case; a ``CaseError`` when a value makes it invalid."""
        return case_from_dict(
            self.base_data,
            source=self.base_path,
            base_dir=self.base_path.parent,
            lines=self.base_lines,
            overrides=variant.overrides,
        )


# ---------------------------------------------------------------------------- loading

#: pydantic error kinds that mean "wrong kind of value" (refused before any variant runs);
#: others (a bound, a whole-case check) make only the variants with that value fail
_TYPE_ERRORS = {
    "literal_error",
    "union_tag_invalid",
    "union_tag_not_found",
    "unknown_key",
    "extra_forbidden",
    "int_from_float",
    "missing",
}


def _is_type_error(kind: str) -> bool:
    return kind in _TYPE_ERRORS or kind.endswith(("_type", "_parsing"))


def load_sweep(path: str | Path) -> Sweep:
    """Read and check a sweep file; every problem is a ``CaseError`` naming the file.

    Checked before anything runs: the keys of the sweep file, the base case, every
    parameter key path (it must exist in the base case, and each value must be of the
    right kind there), empty value lists, zip lists of unequal length, and metrics
    naming a probe or column the base case does not have.
    """
    from sphcli.case.loader import read_case_text

    path = Path(path)
    file = str(path)
    try:
        text = read_case_text(path)
    except CaseError as exc:
        raise CaseError(exc.message.replace("case file", "sweep file"), file=file) from None
    data, lines = parse_yaml(text, file=file)
    if not isinstance(data, dict):
        raise CaseError(
            "a sweep file is a mapping with base, mode, parameters, output, metrics", file=file
        )
    if "parameters" in data and isinstance(data["parameters"], dict):
        for key, values in data["parameters"].items():
            if isinstance(values, list) and not values:
                raise CaseError(
                    "empty list of values: give at least one",
                    file=file,
                    path=f"parameters.{key}",
                    line=lines.get(("parameters", key)),
                )
            if not isinstance(values, list):
                raise CaseError(
                    f"expected a list of values (given: {values!r}); write [{values!r}] "
                    "for one value",
                    file=file,
                    path=f"parameters.{key}",
                    line=lines.get(("parameters", key)),
                )
    try:
        spec = SweepSpec.model_validate(data)
    except ValidationError as exc:
        issues = _issues_from(exc, data, file, lines, {})
        raise CaseError(issues=issues[:5], total=len(issues)) from None

    base_path = path.parent / spec.base
    from sphcli.case.loader import load_case

    try:
        base_case = load_case(base_path)
    except CaseError:
        if not base_path.is_file():
            raise CaseError(
                f"base case not found: {base_path}",
                file=file,
                path="base",
                line=lines.get(("base",)),
            ) from None
        raise
    base_data, base_lines = parse_yaml(read_case_text(base_path), file=str(base_path))

    if spec.mode == "zip":
        lengths = {k: len(v) for k, v in spec.parameters.items()}
        if len(set(lengths.values())) > 1:
            listing = ", ".join(f"{k}: {n}" for k, n in lengths.items())
            raise CaseError(
                f"mode zip needs value lists of equal length (given: {listing})",
                file=file,
                path="parameters",
                line=lines.get(("parameters",)),
            )

    for key, values in spec.parameters.items():
        where = ("parameters", key)
        for i, value in enumerate(values):
            _check_value(base_data, key, value, file, lines.get(where + (i,)) or lines.get(where))

    _check_metrics(spec, base_case, file, lines)

    sweep = Sweep(path, spec, base_path, base_data, base_lines, base_case)
    sweep.variants = _variants(spec)
    return sweep


def _check_value(base_data: dict, key: str, value: Any, file: str, line: int | None) -> None:
    """The key path exists in the base case and the value is of the right kind there."""
    override = f"{key}={json.dumps(value)}"
    try:
        data = apply_overrides(base_data, [override])
    except CaseError as exc:
        message = exc.message.replace(f"override {override!r}: ", "")
        raise CaseError(message, file=file, path=f"parameters.{key}", line=line) from None
    try:
        Case.model_validate(data)
    except ValidationError as exc:
        for err in exc.errors(include_url=False):
            if _is_type_error(err["type"]):
                where = format_path(_data_path(tuple(err["loc"]), data, True))
                message = _message(err)
                if where and where != key:
                    message = f"{where}: {message}"
                raise CaseError(
                    f"value {value!r}: {message}", file=file, path=f"parameters.{key}", line=line
                ) from None


def _check_metrics(spec: SweepSpec, base: Case, file: str, lines: dict) -> None:
    from types import SimpleNamespace

    from sphcli.io.probes import probe_columns

    probes = {p.name: p for p in base.probes}
    seen: set[str] = set()
    reserved = {"variant", "status", "wall_seconds", "message", *spec.parameters}
    for i, metric in enumerate(spec.metrics):
        loc = ("metrics", i)
        line = lines.get(loc)
        if metric.name in seen or metric.name in reserved:
            raise CaseError(
                f"metric name {metric.name!r} is used twice (or is a parameter or a "
                "summary column)",
                file=file,
                path=f"metrics[{i}].name",
                line=line,
            )
        seen.add(metric.name)
        probe = probes.get(metric.probe)
        if probe is None:
            names = ", ".join(probes) or "none"
            raise CaseError(
                f"the base case has no probe {metric.probe!r} (its probes: {names})",
                file=file,
                path=f"metrics[{i}].probe",
                line=line,
            )
        columns = probe_columns(probe, SimpleNamespace(dim=base.dimensions))
        if metric.column not in columns:
            raise CaseError(
                f"probe {metric.probe!r} ({probe.type}) has no column {metric.column!r} "
                f"(its columns: {', '.join(columns)})",
                file=file,
                path=f"metrics[{i}].column",
                line=line,
            )


def _variants(spec: SweepSpec) -> list[Variant]:
    keys = list(spec.parameters)
    lists = [spec.parameters[k] for k in keys]
    combos = itertools.product(*lists) if spec.mode == "grid" else zip(*lists, strict=True)
    width = 3
    combos = list(combos)
    width = max(width, len(str(len(combos) - 1)))
    return [
        Variant(f"v{i:0{width}d}", dict(zip(keys, combo, strict=True)))
        for i, combo in enumerate(combos)
    ]


# ---------------------------------------------------------------------------- metrics


def _read_probe(path: Path) -> dict[str, list[float]]:
    with open(path, newline="") as fh:
        reader = csv.reader(fh)
        header = next(reader)
        columns: dict[str, list[float]] = {name: [] for name in header}
        for row in reader:
            if len(row) != len(header):
                continue  # a row being written
            for name, text in zip(header, row, strict=True):
                try:
                    columns[name].append(float(text))
                except ValueError:
                    columns[name].append(math.nan)
    return columns


def reduce_series(times: list[float], values: list[float], metric: Metric | dict) -> float:
    """One number from a time series, as ``metric`` says (see the module docstring)."""
    m = metric if isinstance(metric, Metric) else Metric.model_validate(metric)
    pairs = [(t, v) for t, v in zip(times, values, strict=True) if not math.isnan(v)]
    if not pairs:
        return math.nan
    if m.at is not None:
        t = m.at
        if not pairs[0][0] - 1e-12 <= t <= pairs[-1][0] + 1e-12:
            return math.nan
        for (t0, v0), (t1, v1) in itertools.pairwise(pairs):
            if t0 <= t <= t1:
                return v0 if t1 == t0 else v0 + (v1 - v0) * (t - t0) / (t1 - t0)
        return pairs[0][1] if t <= pairs[0][0] else pairs[-1][1]
    if m.reduce is not None:
        if m.window is not None:
            lo, hi = m.window
            pairs = [(t, v) for t, v in pairs if lo <= t <= hi]
        vals = [v for _, v in pairs]
        if not vals:
            return math.nan
        if m.reduce == "max":
            return max(vals)
        if m.reduce == "min":
            return min(vals)
        return sum(vals) / len(vals)
    above = m.first_above is not None
    level = m.first_above if above else m.first_below

    def reached(v: float) -> bool:
        return v >= level if above else v <= level

    if reached(pairs[0][1]):
        return pairs[0][0]
    for (t0, v0), (t1, v1) in itertools.pairwise(pairs):
        if reached(v1):
            return t1 if v1 == v0 else t0 + (level - v0) * (t1 - t0) / (v1 - v0)
    return math.nan


def compute_metrics(run_dir: Path, metrics: list[Metric | dict]) -> tuple[dict[str, float], str]:
    """Metrics of one run directory from its probe CSVs; (values, problems)."""
    out: dict[str, float] = {}
    problems = []
    cache: dict[str, dict[str, list[float]]] = {}
    for metric in metrics:
        m = metric if isinstance(metric, Metric) else Metric.model_validate(metric)
        try:
            if m.probe not in cache:
                cache[m.probe] = _read_probe(Path(run_dir) / "probes" / f"{m.probe}.csv")
            columns = cache[m.probe]
            out[m.name] = reduce_series(columns["time"], columns[m.column], m)
        except (OSError, KeyError, StopIteration) as exc:
            out[m.name] = math.nan
            problems.append(f"metric {m.name}: {type(exc).__name__}: {exc}")
    return out, "; ".join(problems)


# ---------------------------------------------------------------------------- one variant

#: one variant at a time per process: numba's default threading layer does not take
#: parallel launches from two threads at once (Dask workers with several threads)
_RUN_LOCK = threading.Lock()


def _cores() -> int:
    try:
        return len(os.sched_getaffinity(0))
    except AttributeError:  # pragma: no cover - not Linux
        return os.cpu_count() or 1


def _set_threads(threads: int | None) -> None:
    if threads is None:
        return
    import numba

    numba.set_num_threads(max(1, min(int(threads), numba.config.NUMBA_NUM_THREADS)))


def run_variant(
    case_data: dict,
    run_dir: str,
    base_dir: str,
    *,
    source: str = "<variant>",
    action: str = "start",
    metrics: list[dict] = (),
    threads: int | dict | None = None,
) -> dict:
    """Run one variant (a top-level function: a process-pool or Dask task).

    ``case_data`` is the variant's case (base data with overrides), ``base_dir`` where
    its relative paths resolve, ``run_dir`` its run directory. ``action`` is ``start``
    (afresh, the folder emptied first) or ``restart`` (from its newest checkpoint, else
    afresh). ``threads``: numba threads, or a map Dask worker address -> threads.
    Returns ``{"status", "message", "wall_seconds", "metrics"}``; never raises for a
    failing variant.
    """
    wall0 = time.perf_counter()
    root = Path(run_dir)
    if isinstance(threads, dict):
        try:
            from distributed import get_worker

            threads = threads.get(get_worker().address)
        except (ImportError, ValueError):
            threads = None
    with _RUN_LOCK:
        _set_threads(threads)
        status, message = _execute(case_data, root, base_dir, source, action)
    wall = time.perf_counter() - wall0
    values: dict[str, float] = {}
    if status != "failed" and metrics:
        values, problems = compute_metrics(root, list(metrics))
        if problems:
            message = "; ".join(p for p in (message, problems) if p)
    return {"status": status, "message": message, "wall_seconds": wall, "metrics": values}


def _execute(case_data: dict, root: Path, base_dir: str, source: str, action: str):
    from sphcli.case.estimate import check_memory
    from sphcli.runner import RestartError, restart_run, start_run
    from sphcli.solver.simulation import Diverged

    try:
        case = case_from_dict(case_data, source=source, base_dir=base_dir)
        check_memory(case)
    except CaseError as exc:
        return "failed", str(exc)
    try:
        code = None
        if action == "restart":
            try:
                code = restart_run(root, quiet=True)
            except (RestartError, CaseError):
                code = None  # no usable checkpoint: afresh
        if code is None:
            if root.exists():
                shutil.rmtree(root)
            code = start_run(case, root, quiet=True)
    except CaseError as exc:
        return "failed", str(exc)
    except Diverged as exc:  # a non-finite state before the time loop (a restart)
        return "diverged", str(exc)
    except KeyboardInterrupt:  # filling particles or compiling: nothing saved
        return "failed", "interrupted before the time loop started; --resume re-runs it"
    except Exception as exc:  # a failing variant never stops the sweep
        last = traceback.extract_tb(exc.__traceback__)[-1]
        where = f" ({Path(last.filename).name}:{last.lineno})"
        return "failed", f"{type(exc).__name__}: {exc}{where}"
    if code == EXIT_DONE:
        return "done", ""
    reason = _run_record(root).get("exit_reason", "")
    if code == EXIT_DIVERGED:
        return "diverged", reason or "the run diverged"
    if code == EXIT_INTERRUPTED:
        return "failed", f"interrupted ({reason}); --resume continues it"
    return "failed", f"exit status {code}: {reason}"


def _run_record(root: Path) -> dict:
    try:
        return json.loads((root / "run.json").read_text())
    except (OSError, ValueError):
        return {}


# ---------------------------------------------------------------------------- the sweep


def _worker_init(threads: int) -> None:
    """Process-pool initializer: numba threads for this worker (before any run)."""
    if "numba" not in sys.modules:
        os.environ["NUMBA_NUM_THREADS"] = str(threads)
    _set_threads(threads)


@dataclass
class _Task:
    variant: Variant
    kwargs: dict


def _fmt_value(value: Any) -> Any:
    if isinstance(value, bool | int | float | str) or value is None:
        return value
    return json.dumps(value)


def _row(sweep: Sweep, variant: Variant, result: dict) -> dict:
    row: dict[str, Any] = {"variant": variant.id}
    for key in sweep.parameters:
        row[key] = _fmt_value(variant.values[key])
    metrics = result.get("metrics") or {}
    for name in sweep.metric_names:
        row[name] = metrics.get(name, math.nan)
    row["status"] = result["status"]
    row["wall_seconds"] = round(float(result.get("wall_seconds", 0.0)), 3)
    row["message"] = result.get("message", "")
    return row


def write_summary(sweep: Sweep, rows: list[dict]) -> Path:
    out = sweep.output / SUMMARY
    tmp = out.with_suffix(".csv.tmp")
    with open(tmp, "w", newline="") as fh:
        writer = csv.DictWriter(fh, fieldnames=sweep.columns())
        writer.writeheader()
        for row in rows:
            writer.writerow(
                {
                    k: ("nan" if isinstance(v, float) and math.isnan(v) else v)
                    for k, v in row.items()
                }
            )
    os.replace(tmp, out)
    return out


def _write_sweep_json(sweep: Sweep, rows: list[dict] | None) -> Path:
    by_id = {r["variant"]: r for r in rows or []}
    table = []
    for v in sweep.variants:
        entry = {"variant": v.id, "run_dir": v.id, "parameters": v.values, "overrides": v.overrides}
        row = by_id.get(v.id)
        if row is not None:
            entry.update(
                status=row["status"],
                wall_seconds=row["wall_seconds"],
                message=row["message"],
                metrics={
                    n: (None if isinstance(row[n], float) and math.isnan(row[n]) else row[n])
                    for n in sweep.metric_names
                },
            )
        table.append(entry)
    doc = {
        "sweep_file": str(sweep.path.resolve()),
        "base": str(sweep.base_path.resolve()),
        "definition": sweep.spec.model_dump(mode="json", exclude_none=True),
        "columns": sweep.columns(),
        "variants": table,
    }
    out = sweep.output / SWEEP_JSON
    tmp = out.with_suffix(".json.tmp")
    tmp.write_text(json.dumps(doc, indent=2) + "\n")
    os.replace(tmp, out)
    return out


def _previous_walls(sweep: Sweep) -> dict[str, float]:
    try:
        doc = json.loads((sweep.output / SWEEP_JSON).read_text())
        return {
            v["variant"]: float(v["wall_seconds"])
            for v in doc.get("variants", [])
            if "wall_seconds" in v
        }
    except (OSError, ValueError, KeyError, TypeError):
        return {}


def _plan(sweep: Sweep, resume: bool) -> tuple[list[_Task], dict[str, dict]]:
    """Tasks to run, and results known without running (invalid or already done)."""
    metrics = [m.model_dump(exclude_none=True) for m in sweep.spec.metrics]
    out = sweep.output.resolve()
    walls = _previous_walls(sweep) if resume else {}
    tasks: list[_Task] = []
    known: dict[str, dict] = {}
    for variant in sweep.variants:
        try:
            case = sweep.build(variant)
        except CaseError as exc:
            known[variant.id] = {"status": "failed", "message": str(exc), "wall_seconds": 0.0}
            continue
        run_dir = out / variant.id
        action = "start"
        if resume and run_dir.is_dir():
            record = _run_record(run_dir)
            same = record.get("case_hash") == case_hash(case)
            if same and record.get("status") == "done":
                values, problems = compute_metrics(run_dir, metrics)
                known[variant.id] = {
                    "status": "done",
                    "message": problems,
                    "wall_seconds": walls.get(variant.id, record.get("wall_seconds", 0.0)),
                    "metrics": values,
                    "skipped": True,
                }
                continue
            has_checkpoint = any((run_dir / "checkpoints").glob("*.h5"))
            if same and record.get("status") in ("running", "interrupted") and has_checkpoint:
                action = "restart"
        kwargs = {
            "case_data": sweep.variant_data(variant),
            "run_dir": str(run_dir),
            "base_dir": str(sweep.base_path.parent.resolve()),
            "source": f"{sweep.base_path} [{variant.id}: {', '.join(variant.overrides)}]",
            "action": action,
            "metrics": metrics,
        }
        tasks.append(_Task(variant, kwargs))
    return tasks, known


def _interrupted(result: dict) -> bool:
    return result["status"] == "failed" and result["message"].startswith("interrupted")


def _local(tasks: list[_Task], workers: int, report: Callable[[Variant, dict], None]) -> bool:
    """Run the tasks here; False when interrupted (Ctrl-C: the running variants write a
    checkpoint and stop, the ones not started are left for ``--resume``)."""
    if workers <= 1:
        for task in tasks:
            result = run_variant(**task.kwargs)
            report(task.variant, result)
            if _interrupted(result):
                return False
        return True
    from concurrent.futures import ProcessPoolExecutor, as_completed, wait

    threads = max(1, _cores() // workers)
    ctx = multiprocessing.get_context("spawn")
    interrupted = False
    reported: set = set()

    def collect(fut) -> None:
        nonlocal interrupted
        if fut in reported or not fut.done() or fut.cancelled():
            return
        reported.add(fut)
        result = _result(fut)
        report(futures[fut].variant, result)
        if _interrupted(result) and not interrupted:
            interrupted = True
            for other in futures:
                other.cancel()

    with ProcessPoolExecutor(
        max_workers=workers, mp_context=ctx, initializer=_worker_init, initargs=(threads,)
    ) as pool:
        futures = {pool.submit(run_variant, **t.kwargs, threads=threads): t for t in tasks}
        try:
            for fut in as_completed(futures):
                collect(fut)
        except KeyboardInterrupt:
            # the workers got the signal too: their runs write a checkpoint and return
            interrupted = True
            for fut in futures:
                fut.cancel()
            with contextlib.suppress(KeyboardInterrupt):
                wait(futures)
    for fut in futures:  # also those already queued to a worker when interrupted
        collect(fut)
    return not interrupted


def _result(fut) -> dict:
    """A finished future's result; a task that raised (a worker killed, out of memory,
    Ctrl-C before the run started) becomes a failed row."""
    exc = fut.exception()
    if exc is None:
        return fut.result()
    if isinstance(exc, KeyboardInterrupt):
        message = "interrupted before the time loop started; --resume re-runs it"
    else:
        message = f"{type(exc).__name__}: {exc}"
    return {"status": "failed", "message": message, "wall_seconds": 0.0}


def _connect(address: str, sweep: Sweep):
    """A ``distributed.Client`` for ``address``; dask is imported only here."""
    try:
        from distributed import Client
    except ImportError:
        raise CaseError(
            "--scheduler needs Dask distributed: pip install 'sphcli[dask]'", file=sweep.path
        ) from None
    try:
        return Client(address)
    except (OSError, TimeoutError, ValueError) as exc:
        raise CaseError(
            f"cannot connect to the Dask scheduler {address}: {exc}", file=sweep.path
        ) from None


def _dask(tasks: list[_Task], client, report) -> bool:
    from distributed import as_completed

    try:
        threads = _dask_threads(client)
        futures = {}
        for t in tasks:
            key = f"sphcli-{t.variant.id}-{time.time_ns()}"
            fut = client.submit(run_variant, **t.kwargs, threads=threads, pure=False, key=key)
            futures[fut] = t
        try:
            for fut in as_completed(list(futures)):
                report(futures[fut].variant, _result(fut))
        except KeyboardInterrupt:
            client.cancel(list(futures))
            return False
    finally:
        client.close()
    return True


def _dask_threads(client) -> dict[str, int]:
    """numba threads per Dask worker: its host's cores over the worker processes there."""
    workers = client.scheduler_info().get("workers", {})
    try:
        cores = client.run(_cores)
    except Exception:
        cores = {}
    per_host: dict[str, int] = {}
    for info in workers.values():
        host = info.get("host", "")
        per_host[host] = per_host.get(host, 0) + 1
    return {
        addr: max(1, int(cores.get(addr, 1)) // per_host.get(info.get("host", ""), 1))
        for addr, info in workers.items()
    }


def _print(variant: Variant, row: dict, metric_names: list[str], skipped: bool) -> None:
    values = "  ".join(f"{n}={row[n]:.4g}" for n in metric_names if isinstance(row[n], float))
    params = ", ".join(f"{k}={v}" for k, v in variant.values.items())
    state = "done (kept)" if skipped else row["status"]
    text = f"{variant.id} {state:<8} {row['wall_seconds']:7.1f} s  {params}  {values}"
    if row["message"]:
        text += f"\n      {row['message'].splitlines()[0]}"
    print(text, file=sys.stderr, flush=True)


def run_sweep(
    sweep_file: str | Path,
    workers: int = 1,
    scheduler: str | None = None,
    resume: bool = False,
    *,
    verbose: bool = False,
) -> list[dict]:
    """Run a sweep; returns the summary rows (``pandas.DataFrame(rows)``).

    ``workers`` variants at a time in local processes (numba threads split between
    them), or each variant a task on the Dask scheduler at ``scheduler``
    (``tcp://host:port``; the output folder must be on a path its workers share).
    ``resume`` keeps variants whose run finished (same resolved case), continues
    interrupted ones from their checkpoints and re-runs the rest. Writes
    ``<output>/summary.csv`` and ``<output>/sweep.json``. A ``CaseError`` for a bad
    sweep file is raised before any variant starts.
    """
    sweep = load_sweep(sweep_file)
    if workers < 1:
        raise CaseError(f"--workers must be at least 1 (given: {workers})", file=sweep.path)
    client = _connect(scheduler, sweep) if scheduler is not None else None
    sweep.output.mkdir(parents=True, exist_ok=True)
    tasks, known = _plan(sweep, resume)
    _write_sweep_json(sweep, None)
    results: dict[str, dict] = {}
    by_id = {v.id: v for v in sweep.variants}

    def report(variant: Variant, result: dict) -> None:
        results[variant.id] = result
        if verbose:
            _print(
                variant,
                _row(sweep, variant, result),
                sweep.metric_names,
                result.get("skipped", False),
            )

    for vid, result in known.items():
        report(by_id[vid], result)
    try:
        if client is not None:
            finished = _dask(tasks, client, report)
        else:
            finished = _local(tasks, workers, report)
    except KeyboardInterrupt:
        finished = False
    rows = [_row(sweep, v, results[v.id]) for v in sweep.variants if v.id in results]
    write_summary(sweep, rows)
    _write_sweep_json(sweep, rows)
    if not finished:
        raise KeyboardInterrupt
    return rows


def read_summary(output: str | Path) -> tuple[list[dict], dict]:
    """Rows of ``<output>/summary.csv`` (numbers as floats) and the sweep.json document."""
    output = Path(output)
    doc = {}
    if (output / SWEEP_JSON).exists():
        doc = json.loads((output / SWEEP_JSON).read_text())
    with open(output / SUMMARY, newline="") as fh:
        rows = []
        for raw in csv.DictReader(fh):
            row: dict[str, Any] = {}
            for k, v in raw.items():
                try:
                    row[k] = float(v) if k not in ("variant", "status", "message") else v
                except (TypeError, ValueError):
                    row[k] = v
            rows.append(row)
    return rows, doc


__all__ = [
    "Metric",
    "Sweep",
    "SweepSpec",
    "Variant",
    "compute_metrics",
    "load_sweep",
    "read_summary",
    "reduce_series",
    "run_sweep",
    "run_variant",
    "write_summary",
]
