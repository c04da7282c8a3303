"""The command line: help, schema, validate, a short run, postprocessing, and every way
a case or a command line can be wrong (exit status 2, one message, no traceback)."""

import csv
import importlib.util
import json
import shutil
import xml.etree.ElementTree as ET
from pathlib import Path

import h5py
import pytest
from click.testing import CliRunner

from sphcli.cli import main
from sphcli.io.checkpoints import read_checkpoint

ROOT = Path(__file__).resolve().parents[2]
DEFAULT_CASE = ROOT / "cases" / "dam_break_2d.yaml"
DATA = ROOT / "tests" / "data"
GOOD_CASE = DATA / "good_case.yaml"
NAME = "dam_break_2d"
COARSE = ["--set", "particles.spacing=0.01", "--end", "0.02", "-q"]

_spec = importlib.util.spec_from_file_location("bad_cases", DATA / "bad_cases" / "__init__.py")
bad_cases = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(bad_cases)


def invoke(*args):
    """``sphcli ARGS`` in-process; ``result.output`` holds stdout and stderr."""
    return CliRunner().invoke(main, [str(a) for a in args], prog_name="sphcli")


def assert_clean_exit(result, code: int) -> None:
    """Exit ``code`` through ``sys.exit`` (CliRunner swallows tracebacks: check it)."""
    if result.exception is not None and not isinstance(result.exception, SystemExit):
        raise AssertionError(f"uncaught {result.exception!r}\n{result.output}") from (
            result.exception
        )
    assert result.exit_code == code, result.output
    assert "Traceback" not in result.output


def assert_usage_error(result, *fragments: str) -> None:
    assert_clean_exit(result, 2)
    for fragment in fragments:
        assert fragment in result.output, result.output
    assert len(result.output.strip().splitlines()) <= 8, result.output


def read_csv(path: Path) -> tuple[list[str], list[list[float]]]:
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    return rows[0], [[float(v) for v in row] for row in rows[1:]]


def pvd_times(run_dir: Path) -> list[float]:
    root = ET.parse(run_dir / f"{NAME}.pvd").getroot()
    return [float(ds.attrib["timestep"]) for ds in root.iter("DataSet")]


@pytest.fixture(scope="module")
def coarse_run(tmp_path_factory) -> Path:
    """One short coarse run of the default case, shared by the tests that read it."""
    out = tmp_path_factory.mktemp("cli") / "run"
    result = invoke("run", DEFAULT_CASE, *COARSE, "-o", out)
    assert_clean_exit(result, 0)
    return out


@pytest.fixture
def run_copy(coarse_run, tmp_path) -> Path:
    """A private copy of the coarse run, for tests that change it."""
    dst = tmp_path / "run"
    shutil.copytree(coarse_run, dst)
    return dst


# ---------------------------------------------------------------------------- help

COMMANDS = [
    ["run"],
    ["restart"],
    ["validate"],
    ["schema"],
    ["postprocess"],
    ["postprocess", "probes"],
    ["postprocess", "render"],
    ["postprocess", "sweep"],
    ["sweep"],
]


def test_top_level_help_lists_the_commands():
    result = invoke("--help")
    assert_clean_exit(result, 0)
    for cmd in ("run", "restart", "validate", "schema", "postprocess", "sweep"):
        assert f"  {cmd} " in result.output
    assert "sphcli run cases/dam_break_2d.yaml" in result.output
    assert invoke("-h").output == result.output


def test_version():
    result = invoke("--version")
    assert_clean_exit(result, 0)
    assert result.output.startswith("sphcli, version ")


@pytest.mark.parametrize("command", COMMANDS, ids=" ".join)
def test_command_help(command):
    result = invoke(*command, "--help")
    assert_clean_exit(result, 0)
    text = result.output
    assert text.startswith(f"Usage: sphcli {' '.join(command)}")
    assert "Options:" in text and "--help" in text
    assert all(len(line) <= 100 for line in text.splitlines())
    assert len(text.splitlines()[2].strip()) > 10  # a sentence says what it does


def test_run_help_names_the_options():
    text = invoke("run", "--help").output
    for option in ("--output", "--set", "--end", "--threads", "--quiet", "KEY.PATH=VALUE"):
        assert option in text


# ---------------------------------------------------------------------------- schema, validate


def test_schema_equals_the_committed_schema():
    result = invoke("schema")
    assert_clean_exit(result, 0)
    committed = json.loads((ROOT / "schemas" / "case.schema.json").read_text())
    assert json.loads(result.output) == committed


def test_validate_default_case():
    result = invoke("validate", DEFAULT_CASE)
    assert_clean_exit(result, 0)
    text = result.output
    assert "valid (2D case 'dam_break_2d')" in text
    assert "body column" in text and "body tank" in text
    counts = {
        line.split()[1]: int(line.split()[3])
        for line in text.splitlines()
        if line.strip().startswith("body ")
    }
    assert counts["column"] > 1000 and counts["tank"] > 500
    assert f"total {counts['column'] + counts['tank']} particles" in text
    assert "h = 0.006 m" in text and "initial dt" in text


def test_validate_refuses_an_empty_body():
    result = invoke("validate", DEFAULT_CASE, "--set", "bodies[0].shape.max=[0.001, 0.001]")
    assert_usage_error(result, "bodies[0].shape")
    assert "holds no particle" in result.output


@pytest.mark.parametrize("command", ["validate", "run"])
def test_dt_min_above_the_first_stable_step_is_a_case_error(command, tmp_path):
    """The dam break's first stable step is 6e-5 s: a dt_min of 9e-4 s (below dt_max)
    is a fault of the case (exit 2, naming time.dt_min), not a divergence (exit 3)."""
    args = [command, DEFAULT_CASE, "--set", "time.dt_min=9e-4"]
    result = invoke(*args, *(["-o", tmp_path / "run", "-q"] if command == "run" else []))
    assert_usage_error(result, "time.dt_min")
    assert "above the stable time step of the initial state, 6e-05 s" in result.output


def test_a_body_partly_outside_the_domain_is_warned_with_its_loss():
    """The dam break's column raised to 0.6 m in a domain 0.4 m high: 1,400 of its 4,172
    particles (its 50 rows above 0.4 m, 28 wide at dx = 4 mm) lie outside and are lost."""
    result = invoke("validate", DEFAULT_CASE, "--set", "bodies[0].shape.max=[0.114, 0.6]")
    assert result.exit_code == 0, result.output
    assert "bodies[0] (column): 1400 of its 4172 particles lie outside the domain" in (
        result.output
    )


# ---------------------------------------------------------------------------- run and its outputs


def test_run_writes_the_run_directory(coarse_run):
    out = coarse_run
    for name in ("case.yaml", "run.json", "run.log", f"{NAME}.pvd"):
        assert (out / name).is_file(), name
    record = json.loads((out / "run.json").read_text())
    assert record["status"] == "done"
    assert record["exit_reason"] == "end time reached"
    assert record["time"] == pytest.approx(0.02)
    assert record["particles"] == sum(record["particles_per_body"].values()) > 0
    assert record["steps"] > 0 and record["case_hash"]
    # case.yaml is the case as run: the overrides are in it
    assert "spacing: 0.01" in (out / "case.yaml").read_text()
    assert "start dam_break_2d" in (out / "run.log").read_text()

    frames = sorted((out / "frames").glob("*.vtu"))
    times = pvd_times(out)
    assert len(frames) == len(times) >= 2
    assert times[0] == 0.0 and times[-1] == pytest.approx(0.02)

    for probe in ("front", "p_wall", "h_mid"):
        header, rows = read_csv(out / "probes" / f"{probe}.csv")
        assert header[0] == "time"
        assert len(rows) > 3 and all(len(r) == len(header) for r in rows)
        t = [r[0] for r in rows]
        assert t == sorted(set(t))
    header, rows = read_csv(out / "probes" / "front.csv")
    assert header == ["time", "min", "max"]
    assert rows[0][2] == pytest.approx(0.105)  # the column's rightmost particle at t = 0

    checkpoints = sorted((out / "checkpoints").glob("*.h5"))
    assert checkpoints
    state, meta = read_checkpoint(checkpoints[-1])
    assert state.time == pytest.approx(0.02) and state.step == record["steps"]
    assert meta["case_hash"] == record["case_hash"]
    with h5py.File(checkpoints[-1]) as f:
        assert f.attrs["format"] == "sphcli-checkpoint"


def test_postprocess_probes_with_plots(run_copy):
    result = invoke("postprocess", "probes", run_copy, "--plot")
    assert_clean_exit(result, 0)
    out = run_copy / "postprocess"
    for probe in ("front", "p_wall", "h_mid"):
        header, rows = read_csv(out / f"{probe}.csv")
        assert len(rows) == len(pvd_times(run_copy))  # one row per frame
        assert (out / f"{probe}.png").stat().st_size > 1000
        assert str(out / f"{probe}.png") in result.output


def test_postprocess_probes_from_a_file(run_copy, tmp_path):
    probes = tmp_path / "probes.yaml"
    probes.write_text("probes:\n  - {name: all, type: totals}\n")
    result = invoke("postprocess", "probes", run_copy, "--probes", probes)
    assert_clean_exit(result, 0)
    header, rows = read_csv(run_copy / "postprocess" / "all.csv")
    assert header == ["time", "mass", "kinetic_energy", "particles", "inflow", "outflow"]
    assert (
        rows[0][3]
        == json.loads((run_copy / "run.json").read_text())["particles_per_body"]["column"]
    )


def test_postprocess_render(run_copy):
    result = invoke("postprocess", "render", run_copy, "--field", "pressure")
    assert_clean_exit(result, 0)
    pngs = sorted((run_copy / "render").glob("pressure_*.png"))
    assert len(pngs) == len(pvd_times(run_copy))
    assert all(p.stat().st_size > 1000 for p in pngs)
    result = invoke("postprocess", "render", run_copy, "--times", "0.02")
    assert_clean_exit(result, 0)
    assert len(result.output.split()) == 1 and "velocity_" in result.output


def test_restart_of_a_finished_run_goes_on(run_copy):
    result = invoke("restart", run_copy, "--end", "0.03", "-q")
    assert_clean_exit(result, 0)
    record = json.loads((run_copy / "run.json").read_text())
    assert record["status"] == "done" and record["time"] == pytest.approx(0.03)
    assert pvd_times(run_copy)[-1] == pytest.approx(0.03)


# ---------------------------------------------------------------------------- bad cases


@pytest.mark.parametrize(("path", "overrides", "fragment"), bad_cases.BAD_CASES)
def test_bad_case_exits_2(path, overrides, fragment):
    args = [x for o in overrides for x in ("--set", o)]
    result = invoke("validate", path, *args)
    assert_usage_error(result, fragment)
    assert result.output.startswith("error: ")


# ---------------------------------------------------------------------------- bad command lines

BAD_COMMAND_LINES = [
    # (id, arguments, fragments of the message)
    ("missing_case", ["validate", "no_such.yaml"], ["no_such.yaml", "case file not found"]),
    ("missing_case_run", ["run", "no_such.yaml"], ["case file not found"]),
    ("folder_as_case", ["validate", DATA], ["is a directory"]),
    ("folder_as_case_run", ["run", DATA], ["is a directory"]),
    ("unknown_option", ["run", DEFAULT_CASE, "--bogus"], ["No such option '--bogus'"]),
    ("unknown_command", ["simulate", DEFAULT_CASE], ["No such command 'simulate'"]),
    ("missing_argument", ["run"], ["Missing argument 'CASE_FILE'"]),
    ("threads_zero", ["run", DEFAULT_CASE, "--threads", "0"], ["--threads", "given 0"]),
    ("threads_too_many", ["run", DEFAULT_CASE, "--threads", "100000"], ["--threads"]),
    ("threads_not_int", ["run", DEFAULT_CASE, "--threads", "two"], ["--threads"]),
    ("end_not_number", ["run", DEFAULT_CASE, "--end", "soon"], ["--end"]),
    ("end_negative", ["run", DEFAULT_CASE, "--end", "-1"], ["time.end", "(from --end -1)"]),
    ("set_no_equals", ["run", DEFAULT_CASE, "--set", "foo"], ["'foo'", "key.path=value"]),
    ("set_unknown_top", ["run", DEFAULT_CASE, "--set", "foo.bar=1"], ["unknown key 'foo'"]),
    (
        "set_unknown_path",
        ["validate", DEFAULT_CASE, "--set", "particles.spacng=0.01"],
        ["unknown key 'spacng' in particles (did you mean 'spacing'?)"],
    ),
    (
        "set_unknown_material",
        ["validate", DEFAULT_CASE, "--set", "materials.oil.density=900"],
        ["no entry 'oil' in materials"],
    ),
    (
        "set_bad_value",
        ["validate", DEFAULT_CASE, "--set", "time.cfl=fast"],
        ["time.cfl", "(from --set time.cfl=fast)"],
    ),
    ("set_empty_key", ["validate", DEFAULT_CASE, "--set", "=1"], ["bad key path"]),
    (
        "solid_without_moduli",
        ["validate", DEFAULT_CASE, "--set", "materials.steel={type: solid, density: 7800}"],
        ["materials.steel", "give the elastic constants: youngs_modulus + poisson_ratio"],
    ),
    (
        "motion_table_bad_columns",
        [
            "validate",
            GOOD_CASE,
            "--set",
            "bodies[2].motion={type: table, file: motion_tables/bad_columns.csv}",
        ],
        [
            "bodies[2].motion.file",
            "motion table motion_tables/bad_columns.csv: line 2 has 5 columns",
            "expected 3 columns (t, x, y) or 4 columns (t, x, y, angle_z)",
        ],
    ),
    ("sweep_missing_file", ["sweep", "no_such_sweep.yaml"], ["sweep file not found"]),
    (
        "postprocess_sweep_not_a_sweep",
        ["postprocess", "sweep", DATA, "--x", "a", "--y", "b"],
        ["not a sweep output folder (no summary.csv)"],
    ),
    ("restart_not_a_run", ["restart", DATA], ["not a run directory (no case.yaml)"]),
    ("restart_missing_dir", ["restart", "no_such_run"], ["not a run directory"]),
    ("postprocess_not_a_run", ["postprocess", "probes", DATA], ["not a run directory"]),
    ("render_missing_dir", ["postprocess", "render", "no_such_run"], ["does not exist"]),
]


@pytest.mark.parametrize(
    ("args", "fragments"),
    [pytest.param(a, f, id=i) for i, a, f in BAD_COMMAND_LINES],
)
def test_bad_command_line_exits_2(args, fragments):
    assert_usage_error(invoke(*args), *fragments)


def test_solid_material_is_refused_with_a_message():
    result = invoke(
        "validate", DEFAULT_CASE, "--set", "bodies[0].role=solid", "--set", "bodies[0].material=x"
    )
    assert_usage_error(result, "bodies[0].material")


def test_restart_without_checkpoints(run_copy):
    shutil.rmtree(run_copy / "checkpoints")
    assert_usage_error(invoke("restart", run_copy), "no checkpoint to restart from")


def test_restart_missing_checkpoint_file(run_copy):
    result = invoke("restart", run_copy, "--checkpoint", run_copy / "nope.h5")
    assert_usage_error(result, "nope.h5: checkpoint file not found")


def test_restart_from_a_file_that_is_not_a_checkpoint(run_copy):
    result = invoke("restart", run_copy, "--checkpoint", run_copy / "run.json")
    assert_usage_error(result, "run.json: not a readable sphcli checkpoint")


def test_restart_with_a_damaged_case_yaml(run_copy):
    (run_copy / "case.yaml").write_text("name: [unclosed\n")
    assert_usage_error(invoke("restart", run_copy), "case.yaml", "YAML syntax error")


def test_postprocess_probes_bad_probe_file(run_copy, tmp_path):
    probes = tmp_path / "probes.yaml"
    probes.write_text("probes:\n  - {name: x, type: thermometer}\n")
    result = invoke("postprocess", "probes", run_copy, "--probes", probes)
    assert_usage_error(result, "probes[0]", "thermometer")
    probes.write_text("probes: [unclosed\n")
    result = invoke("postprocess", "probes", run_copy, "--probes", probes)
    assert_usage_error(result, "not valid YAML")


def test_render_a_window(run_copy):
    result = invoke(
        "postprocess", "render", run_copy, "--times", "0.02", "--window", "0", "0.3", "0", "0.3"
    )
    assert_clean_exit(result, 0)
    assert Path(result.output.split()[0]).stat().st_size > 1000
    result = invoke("postprocess", "render", run_copy, "--window", "0.3", "0", "0", "0.3")
    assert_usage_error(result, "needs XMIN < XMAX and YMIN < YMAX")


def test_render_unknown_field(run_copy):
    result = invoke("postprocess", "render", run_copy, "--field", "vorticity")
    assert_usage_error(result, "no field 'vorticity'", "pressure")


def test_restart_refuses_a_changed_case_unless_forced(run_copy):
    case_yaml = run_copy / "case.yaml"
    text = case_yaml.read_text()
    assert "viscosity: 0.001\n" in text
    case_yaml.write_text(text.replace("viscosity: 0.001\n", "viscosity: 0.002\n", 1))
    result = invoke("restart", run_copy, "--end", "0.03", "-q")
    assert_usage_error(result, "case.yaml", "the case changed", "--force")
    assert json.loads((run_copy / "run.json").read_text())["status"] == "done"

    result = invoke("restart", run_copy, "--end", "0.03", "--force", "-q")
    assert_clean_exit(result, 0)
    record = json.loads((run_copy / "run.json").read_text())
    assert record["status"] == "done" and record["time"] == pytest.approx(0.03)


def test_periodic_axis_too_short_is_a_case_error():
    result = invoke(
        "validate",
        DEFAULT_CASE,
        "--set",
        "domain.periodic=[true, false]",
        "--set",
        "particles.spacing=0.2",
    )
    assert_usage_error(result, "domain")


def test_enough_cli_error_cases():
    assert len(bad_cases.BAD_CASES) + len(BAD_COMMAND_LINES) >= 30
