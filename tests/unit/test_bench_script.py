"""Smoke test of scripts/bench.py: it imports, and one tiny in-process measurement
returns a record with the keys the report and the JSON need (no timing assertions)."""

import importlib.util
import math
from pathlib import Path

import pytest

SCRIPT = Path(__file__).resolve().parents[2] / "scripts" / "bench.py"


@pytest.fixture(scope="module")
def bench():
    spec = importlib.util.spec_from_file_location("sph_bench_script", SCRIPT)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_case_builders_validate(bench):
    from sphcli.case import case_from_dict

    for key, builder in bench.CASE_BUILDERS.items():
        two_d = key in bench.TWO_D_CASES
        case = case_from_dict(builder(0.2 if two_d else 0.25))
        assert case.dimensions == (2 if two_d else 3)


def test_tiny_measurement_record(bench):
    rec = bench.measure({"case": "a", "dx": 0.1}, threads=1, steps=3, warmup=1)
    expected = {
        "case",
        "dimensions",
        "particles",
        "fluid_particles",
        "wall_particles",
        "threads",
        "steps",
        "loop_seconds",
        "particle_steps_per_second",
        "seconds_per_particle_step",
        "peak_rss_bytes",
        "bytes_per_particle",
        "breakdown",
        "frame_share",
        "frame_write_seconds",
        "first_step_seconds",
        "finite",
        "error",
    }
    assert expected <= rec.keys()
    assert rec["error"] is None
    assert rec["dimensions"] == 2
    assert rec["steps"] == 3
    assert rec["particles"] == rec["fluid_particles"] + rec["wall_particles"] > 0
    assert rec["particle_steps"] == 3 * rec["particles"]
    assert rec["finite"] is True
    assert set(rec["breakdown"]) == {*bench.PHASES, "other"}
    for phase in rec["breakdown"].values():
        assert {"seconds", "fraction", "us_per_particle_step"} <= phase.keys()
    assert math.isclose(
        sum(p["seconds"] for p in rec["breakdown"].values()), rec["loop_seconds"], rel_tol=1e-6
    )


def test_threads_argument(bench):
    assert bench.parse_threads("1,2") == [1, 2]
    assert bench.parse_threads("2") == [1, 2]
    assert bench.parse_threads("1") == [1]


def test_yardstick_line_parsing(bench, monkeypatch):
    line = (
        "dim=2 particles=25600 mean_neighbours=19.7 threads=2 first_step_s=0.07 "
        "particle_steps_per_s=6.509e+05"
    )

    class Done:
        returncode = 0
        stdout = line + "\n"
        stderr = ""

    monkeypatch.setattr(bench.subprocess, "run", lambda *a, **k: Done())
    rec = bench.run_yardstick(2, 25000, 2, 1.0)
    assert rec["side"] == 158
    assert rec["particle_steps_per_s"] == pytest.approx(6.509e5)
    assert rec["particles"] == 25600 and rec["threads"] == 2
