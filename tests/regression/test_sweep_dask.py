"""The same sweep on a real Dask cluster (a scheduler and two worker processes on
loopback, started here) and in a local process: identical summary metrics."""

import json
import math
from pathlib import Path

import pytest
import yaml

from sphcli.case import parse_yaml
from sphcli.sweep import run_sweep

distributed = pytest.importorskip("distributed")

ROOT = Path(__file__).resolve().parents[2]

METRICS = [
    {"name": "front_at", "probe": "front", "column": "max", "at": 0.015},
    {"name": "front_max", "probe": "front", "column": "max", "reduce": "max"},
    {"name": "crossing", "probe": "front", "column": "max", "first_above": 0.106},
]


def write_sweep(folder: Path, output: Path) -> Path:
    data, _ = parse_yaml((ROOT / "cases" / "dam_break_2d.yaml").read_text())
    data["particles"]["spacing"] = 0.01
    data["time"]["end"] = 0.02
    data["output"]["interval"] = 0.01
    data["probes"] = [p for p in data["probes"] if p["name"] == "front"]
    (folder / "base.yaml").write_text(yaml.safe_dump(data, sort_keys=False))
    spec = {
        "base": "base.yaml",
        "mode": "zip",
        "parameters": {
            "materials.water.viscosity": [1.0e-3, 1.0e-1, -1.0],  # the last one fails
            "numerics.artificial_viscosity": [0.05, 0.1, 0.1],
        },
        "output": str(output),
        "metrics": METRICS,
    }
    path = folder / f"{output.name}.yaml"
    path.write_text(yaml.safe_dump(spec, sort_keys=False))
    return path


def test_a_dask_cluster_gives_the_local_summary(tmp_path):
    local = run_sweep(write_sweep(tmp_path, tmp_path / "local"), workers=1)
    with distributed.LocalCluster(
        n_workers=2,
        threads_per_worker=1,
        processes=True,
        host="127.0.0.1",
        dashboard_address=None,
    ) as cluster:
        remote = run_sweep(
            write_sweep(tmp_path, tmp_path / "dask"), scheduler=cluster.scheduler_address
        )
    assert [r["status"] for r in remote] == ["done", "done", "failed"]
    assert [r["status"] for r in local] == [r["status"] for r in remote]
    for a, b in zip(local, remote, strict=True):
        assert a["variant"] == b["variant"]
        for m in METRICS:
            x, y = a[m["name"]], b[m["name"]]
            assert (math.isnan(x) and math.isnan(y)) or x == y, (a["variant"], m["name"], x, y)
    assert remote[2]["message"].count("viscosity") >= 1
    # the variants ran in the worker processes, each an ordinary run directory
    for vid in ("v000", "v001"):
        record = json.loads((tmp_path / "dask" / vid / "run.json").read_text())
        assert record["status"] == "done" and record["threads"] >= 1
    assert (tmp_path / "dask" / "summary.csv").read_text().count("\n") == 4
