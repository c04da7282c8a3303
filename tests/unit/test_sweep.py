"""Parameter sweeps: sweep-file checks (exit 2 before anything runs), metric reductions,
a local 2 x 2 grid whose metrics match the variants' own probe CSVs, a failing and a
diverging variant that do not stop the others, --resume, and the sweep plot."""

import csv
import json
import math
from pathlib import Path

import numpy as np
import pytest
import yaml
from click.testing import CliRunner

from sphcli.case import parse_yaml
from sphcli.cli import main
from sphcli.sweep import Metric, load_sweep, reduce_series, run_sweep

ROOT = Path(__file__).resolve().parents[2]
DAM_BREAK = ROOT / "cases" / "dam_break_2d.yaml"

GRID = {
    "materials.water.viscosity": [1.0e-3, 1.0e-1],
    "numerics.artificial_viscosity": [0.05, 0.1],
}
METRICS = [
    {"name": "front_at", "probe": "front", "column": "max", "at": 0.015},
    {"name": "front_max", "probe": "front", "column": "max", "reduce": "max"},
    {
        "name": "front_mean",
        "probe": "front",
        "column": "max",
        "reduce": "mean",
        "window": [0.005, 0.015],
    },
    {"name": "crossing", "probe": "front", "column": "max", "first_above": 0.106},
    {"name": "never", "probe": "front", "column": "min", "first_below": -1.0},
]


def write_base(folder: Path) -> Path:
    """The dam break at spacing 0.01 m to t = 0.02 s (about 250 fluid particles)."""
    data, _ = parse_yaml(DAM_BREAK.read_text())
    data["particles"]["spacing"] = 0.01
    data["time"]["end"] = 0.02
    data["output"]["interval"] = 0.01
    data["probes"] = [p for p in data["probes"] if p["name"] in ("front", "h_mid")]
    data["checkpoint"] = {"interval": 0.01, "keep": 1}
    path = folder / "base.yaml"
    path.write_text(yaml.safe_dump(data, sort_keys=False))
    return path


def write_sweep(folder: Path, name: str = "sweep.yaml", **spec) -> Path:
    spec.setdefault("base", "base.yaml")
    spec.setdefault("output", str(folder / "out"))
    path = folder / name
    path.write_text(yaml.safe_dump(spec, sort_keys=False))
    return path


def invoke(*args):
    return CliRunner().invoke(main, [str(a) for a in args], prog_name="sphcli")


def read_csv(path: Path) -> list[dict]:
    with open(path, newline="") as fh:
        return list(csv.DictReader(fh))


def expected_metric(csv_path: Path, metric: dict) -> float:
    """The metric recomputed from the probe CSV, independently of sphcli.sweep."""
    data = np.genfromtxt(csv_path, delimiter=",", names=True)
    t, v = data["time"], data[metric["column"]]
    if "at" in metric:
        return float(np.interp(metric["at"], t, v))
    if "reduce" in metric:
        lo, hi = metric.get("window", (-np.inf, np.inf))
        sel = v[(t >= lo) & (t <= hi)]
        return float({"max": np.max, "min": np.min, "mean": np.mean}[metric["reduce"]](sel))
    level = metric.get("first_above", metric.get("first_below"))
    sign = 1.0 if "first_above" in metric else -1.0
    hit = np.nonzero(sign * (v - level) >= 0)[0]
    if hit.size == 0:
        return math.nan
    i = hit[0]
    if i == 0:
        return float(t[0])
    return float(t[i - 1] + (level - v[i - 1]) * (t[i] - t[i - 1]) / (v[i] - v[i - 1]))


def same(a: float, b: float) -> bool:
    return (math.isnan(a) and math.isnan(b)) or a == pytest.approx(b, rel=1e-12, abs=1e-15)


def same_rows(a: list[dict], b: list[dict]) -> bool:
    """Rows equal, NaN equal to NaN."""

    def key(row):
        return {k: "nan" if isinstance(v, float) and math.isnan(v) else v for k, v in row.items()}

    return [key(r) for r in a] == [key(r) for r in b]


# ---------------------------------------------------------------------------- reductions


def test_reductions_on_a_known_series():
    t = [0.0, 1.0, 2.0, 3.0]
    v = [0.0, 2.0, math.nan, 6.0]

    def r(**m):
        return reduce_series(t, v, {"name": "m", "probe": "p", "column": "c", **m})

    assert r(at=0.5) == pytest.approx(1.0)
    assert r(at=2.0) == pytest.approx(4.0)  # the NaN sample is skipped
    assert math.isnan(r(at=3.5))  # no extrapolation
    assert r(reduce="max") == 6.0 and r(reduce="min") == 0.0
    assert r(reduce="mean", window=[0.5, 3.0]) == pytest.approx(4.0)
    assert math.isnan(r(reduce="mean", window=[1.2, 1.8]))
    assert r(first_above=1.0) == pytest.approx(0.5)
    assert r(first_above=3.0) == pytest.approx(1.0 + 2.0 * 1.0 / 4.0)
    assert r(first_above=-1.0) == 0.0  # already there at the first sample
    assert math.isnan(r(first_above=7.0))
    assert r(first_below=0.0) == 0.0
    assert math.isnan(r(first_below=-0.1))


@pytest.mark.parametrize(
    "extra, text",
    [
        ({}, "give exactly one of"),
        ({"at": 0.1, "reduce": "max"}, "given: at, reduce"),
        ({"at": 0.1, "window": [0.0, 1.0]}, "window goes with reduce"),
        ({"reduce": "max", "window": [1.0, 0.0]}, "t0 <= t1"),
    ],
)
def test_a_metric_has_exactly_one_reduction(extra, text):
    with pytest.raises(ValueError, match=text):
        Metric.model_validate({"name": "m", "probe": "p", "column": "c", **extra})


# ---------------------------------------------------------------------------- bad files

BAD = {
    "unknown key path": (
        {"parameters": {"materials.water.viscosty": [1.0e-3]}},
        ["parameters.materials.water.viscosty", "did you mean 'viscosity'"],
    ),
    "empty value list": (
        {"parameters": {"materials.water.viscosity": []}},
        ["parameters.materials.water.viscosity", "empty list"],
    ),
    "zip of unequal lengths": (
        {
            "mode": "zip",
            "parameters": {"materials.water.viscosity": [1e-3, 1e-2], "time.end": [0.01]},
        },
        ["mode zip needs value lists of equal length", "materials.water.viscosity: 2"],
    ),
    "wrong value type": (
        {"parameters": {"materials.water.viscosity": [1e-3, "thick"]}},
        ["parameters.materials.water.viscosity", "expected a number"],
    ),
    "unknown metric probe": (
        {
            "parameters": {"time.end": [0.01]},
            "metrics": [{"name": "m", "probe": "p_wall", "column": "pressure", "at": 0.1}],
        },
        ["metrics[0].probe", "no probe 'p_wall'", "front, h_mid"],
    ),
    "unknown metric column": (
        {
            "parameters": {"time.end": [0.01]},
            "metrics": [{"name": "m", "probe": "front", "column": "maximum", "at": 0.1}],
        },
        ["metrics[0].column", "its columns: min, max"],
    ),
    "unknown top-level key": (
        {"parameters": {"time.end": [0.01]}, "metric": []},
        ["metric", "did you mean 'metrics'"],
    ),
    "missing base case": (
        {"base": "nowhere.yaml", "parameters": {"time.end": [0.01]}},
        ["base", "base case not found"],
    ),
}


@pytest.mark.parametrize("name", list(BAD))
def test_bad_sweep_files_exit_2_before_anything_runs(tmp_path, name):
    spec, texts = BAD[name]
    write_base(tmp_path)
    path = write_sweep(tmp_path, **spec)
    result = invoke("sweep", path)
    assert result.exit_code == 2, result.output
    assert result.output.startswith(f"error: {path}:")
    for text in texts:
        assert text in result.output
    assert "Traceback" not in result.output
    assert len(result.output.strip().splitlines()) == 1
    assert not (tmp_path / "out").exists()


def test_the_example_sweep_is_valid():
    sweep = load_sweep(ROOT / "cases" / "viscosity_sweep.yaml")
    assert len(sweep.variants) == 4
    assert [v.id for v in sweep.variants] == ["v000", "v001", "v002", "v003"]
    values = [v.values["materials.water.viscosity"] for v in sweep.variants]
    assert max(values) / min(values) >= 1e3
    assert {"arrival_x0_3", "front_at_0_2"} <= set(sweep.metric_names)


# ---------------------------------------------------------------------------- running


@pytest.fixture(scope="module")
def grid_sweep(tmp_path_factory):
    folder = tmp_path_factory.mktemp("grid")
    write_base(folder)
    path = write_sweep(folder, mode="grid", parameters=GRID, metrics=METRICS)
    rows = run_sweep(path, workers=2)
    return path, folder / "out", rows


def test_a_grid_sweep_writes_every_variant_and_its_metrics(grid_sweep):
    path, out, rows = grid_sweep
    assert [r["variant"] for r in rows] == ["v000", "v001", "v002", "v003"]
    assert [r["status"] for r in rows] == ["done"] * 4, rows
    summary = read_csv(out / "summary.csv")
    names = [m["name"] for m in METRICS]
    assert list(summary[0]) == ["variant", *GRID, *names, "status", "wall_seconds", "message"]
    combos = [(r["materials.water.viscosity"], r["numerics.artificial_viscosity"]) for r in rows]
    assert combos == [(1e-3, 0.05), (1e-3, 0.1), (0.1, 0.05), (0.1, 0.1)]
    for row, line in zip(rows, summary, strict=True):
        run_dir = out / row["variant"]
        case = yaml.safe_load((run_dir / "case.yaml").read_text())
        assert case["materials"]["water"]["viscosity"] == row["materials.water.viscosity"]
        assert case["numerics"]["artificial_viscosity"] == row["numerics.artificial_viscosity"]
        assert json.loads((run_dir / "run.json").read_text())["status"] == "done"
        for metric in METRICS:
            want = expected_metric(run_dir / "probes" / f"{metric['probe']}.csv", metric)
            assert same(row[metric["name"]], want), (row["variant"], metric, want)
            assert same(float(line[metric["name"]]), want)
        assert float(line["wall_seconds"]) > 0
    assert math.isnan(rows[0]["never"]) and not math.isnan(rows[0]["crossing"])
    doc = json.loads((out / "sweep.json").read_text())
    assert doc["definition"]["parameters"] == GRID
    assert [v["variant"] for v in doc["variants"]] == ["v000", "v001", "v002", "v003"]
    assert doc["variants"][3]["parameters"] == {
        "materials.water.viscosity": 0.1,
        "numerics.artificial_viscosity": 0.1,
    }


def test_resume_runs_nothing_that_is_done_and_continues_the_unfinished(grid_sweep):
    path, out, rows = grid_sweep
    stamps = {r["variant"]: (out / r["variant"] / "run.json").stat().st_mtime_ns for r in rows}
    again = run_sweep(path, workers=2, resume=True)
    assert same_rows(again, rows)
    for vid, stamp in stamps.items():
        assert (out / vid / "run.json").stat().st_mtime_ns == stamp, vid
    # an interrupted variant continues from its checkpoint; the others stay untouched
    record_path = out / "v001" / "run.json"
    record = json.loads(record_path.read_text())
    record["status"] = "interrupted"
    record_path.write_text(json.dumps(record))
    stamps["v001"] = record_path.stat().st_mtime_ns
    third = run_sweep(path, workers=1, resume=True)
    assert [r["status"] for r in third] == ["done"] * 4
    record = json.loads(record_path.read_text())
    assert record["status"] == "done" and "restarted_from" in record
    for vid in ("v000", "v002", "v003"):
        assert (out / vid / "run.json").stat().st_mtime_ns == stamps[vid], vid
    for a, b in zip(rows, third, strict=True):
        for metric in METRICS:
            assert same(a[metric["name"]], b[metric["name"]])


def test_postprocess_sweep_plots_a_metric_against_a_parameter(grid_sweep):
    _, out, _ = grid_sweep
    result = invoke(
        "postprocess", "sweep", out, "--x", "materials.water.viscosity", "--y", "front_max"
    )
    assert result.exit_code == 0, result.output
    png = out / "front_max_vs_materials.water.viscosity.png"
    assert result.output.strip() == str(png)
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    bad = invoke("postprocess", "sweep", out, "--x", "time.end", "--y", "front_max")
    assert bad.exit_code == 2 and "--x: give one of the parameters" in bad.output
    bad = invoke("postprocess", "sweep", out, "--x", "materials.water.viscosity", "--y", "x")
    assert bad.exit_code == 2 and "--y: give one of the metrics" in bad.output


def test_a_failing_and_a_diverging_variant_do_not_stop_the_others(tmp_path):
    write_base(tmp_path)
    path = write_sweep(
        tmp_path,
        mode="zip",
        parameters={
            "materials.water.viscosity": [1.0e-3, -1.0, 1.0e-2, 1.0e-2],
            "time.end": [0.01, 0.01, 0.01, 0.01],
            # the last: the first step, 1.5e-4 s, passes; at step 29 dt is 1.4882e-4 s
            "time.dt_min": [1e-9, 1e-9, 1e-9, 1.4885e-4],
        },
        metrics=METRICS[:2],
    )
    result = invoke("sweep", path)
    assert result.exit_code == 1, result.output
    summary = read_csv(tmp_path / "out" / "summary.csv")
    assert [r["status"] for r in summary] == ["done", "failed", "done", "diverged"]
    assert "materials.water.viscosity" in summary[1]["message"]
    assert "greater than or equal to 0" in summary[1]["message"]
    assert summary[1]["front_max"] == "nan"
    assert "dt_min" in summary[3]["message"]
    for i in (0, 2):
        assert summary[i]["message"] == ""
        assert float(summary[i]["front_max"]) > 0.1
    assert "2 done, 1 failed, 1 diverged" in result.output
