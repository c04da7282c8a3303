"""The ``sphcli`` command line (click).

Exit status: 0 done; 2 the case or the command line is wrong (one message naming the
file, the key path and what is expected); 3 the run diverged; 130 interrupted (the
console script, console.py, answers Ctrl-C outside a run's time loop).
"""

import json
import sys
from pathlib import Path

import click
import numba
import yaml

from sphcli import __version__
from sphcli.case import CaseError, case_from_dict, case_json_schema, load_case
from sphcli.case.estimate import GRID_BYTES_PER_CELL
from sphcli.case.loader import case_data

EXIT_USAGE = 2
EXIT_INTERRUPTED = 130


def _fail(message: str) -> None:
    click.echo(f"error: {message}", err=True)
    sys.exit(EXIT_USAGE)


def _threads(threads: int | None) -> None:
    if threads is None:
        return
    if not 1 <= threads <= numba.config.NUMBA_NUM_THREADS:
        raise click.BadParameter(
            f"expected 1 to {numba.config.NUMBA_NUM_THREADS} (the cores numba sees), "
            f"given {threads}",
            param_hint="--threads",
        )
    numba.set_num_threads(threads)


def _load(case_file: str, overrides=(), end: float | None = None):
    overrides = list(overrides)
    end_override = None
    if end is not None:
        end_override = f"time.end={end!r}"
        overrides.append(end_override)
    try:
        return load_case(Path(case_file), overrides=overrides)
    except CaseError as exc:
        message = str(exc)
        if end_override is not None:  # name the option the user gave
            message = message.replace(f"--set {end_override}", f"--end {end:g}")
        _fail(message)


@click.group(context_settings={"help_option_names": ["-h", "--help"]})
@click.version_option(__version__, prog_name="sphcli")
def main():
    """sphcli: Smoothed Particle Hydrodynamics from a YAML case file.

    \b
    Typical use:
      sphcli validate cases/dam_break_2d.yaml     check a case, see particle counts
      sphcli run cases/dam_break_2d.yaml          run it (frames, probes, checkpoints)
      sphcli restart runs/dam_break_2d            continue from the newest checkpoint
      sphcli postprocess probes runs/dam_break_2d --plot
    """


@main.command()
@click.argument("case_file", type=click.Path(dir_okay=False))
@click.option(
    "-o",
    "--output",
    "output_dir",
    type=click.Path(file_okay=False),
    help="run directory (default: output.directory of the case)",
)
@click.option(
    "--set",
    "overrides",
    multiple=True,
    metavar="KEY.PATH=VALUE",
    help="override a case value, e.g. --set materials.water.viscosity=1e-2",
)
@click.option("--end", type=float, help="end time [s] (overrides time.end)")
@click.option("--threads", type=int, help="numba threads (default: all cores)")
@click.option("-q", "--quiet", is_flag=True, help="no progress line")
def run(case_file, output_dir, overrides, end, threads, quiet):
    """Fill particles for CASE_FILE and run it."""
    from sphcli.runner import start_run

    _threads(threads)
    case = _load(case_file, overrides, end)
    try:
        status = start_run(case, Path(output_dir) if output_dir else None, quiet=quiet)
    except CaseError as exc:
        _fail(str(exc))
    sys.exit(status)


@main.command()
@click.argument("run_dir", type=click.Path(file_okay=False))
@click.option(
    "--checkpoint",
    type=click.Path(dir_okay=False),
    help="checkpoint file (default: the newest in RUN_DIR/checkpoints)",
)
@click.option("--end", type=float, help="new end time [s]")
@click.option("--force", is_flag=True, help="restart even if case.yaml changed")
@click.option("--threads", type=int, help="numba threads (default: all cores)")
@click.option("-q", "--quiet", is_flag=True, help="no progress line")
def restart(run_dir, checkpoint, end, force, threads, quiet):
    """Continue the run in RUN_DIR from a checkpoint."""
    from sphcli.runner import RestartError, restart_run

    _threads(threads)
    try:
        status = restart_run(
            Path(run_dir),
            Path(checkpoint) if checkpoint else None,
            end=end,
            force=force,
            quiet=quiet,
        )
    except (CaseError, RestartError) as exc:
        _fail(str(exc))
    sys.exit(status)


@main.command(short_help="Check a case without running it.")
@click.argument("case_file", type=click.Path(dir_okay=False))
@click.option(
    "--set", "overrides", multiple=True, metavar="KEY.PATH=VALUE", help="override a case value"
)
def validate(case_file, overrides):
    """Check CASE_FILE without running; print particle counts, h, dt and memory."""
    from sphcli.setup import (
        build_config,
        build_state,
        outside_domain_warnings,
        simulation_of,
        wave_speeds,
    )
    from sphcli.solid_setup import dt_max_warning

    case = _load(case_file, overrides)
    try:
        config = build_config(case)
        state = build_state(case, config)
        sim = simulation_of(case, config, state)
    except CaseError as exc:
        _fail(str(exc))
    click.echo(f"{case_file}: valid ({case.dimensions}D case {case.name!r})")
    empty = []
    for i, body in enumerate(case.bodies):
        count = sum(int((ps["body"] == i).sum()) for ps in state.sets.values())
        if body.role == "grains":
            count = int((state.extra["grain_body"] == i).sum())
        noun = "grains" if body.role == "grains" else "particles"
        click.echo(f"  body {body.name:<16} {body.role:<6} {count:>10} {noun}")
        if count == 0:
            empty.append(f"bodies[{i}] ({body.name})")
    bubbles = sim.module("bubbles")
    if bubbles is not None:
        params = bubbles.system.params
        rate = sum(e.rate for e in params.emitters)
        sites = sum(len(site.areas) for site in params.sites)
        click.echo(
            f"  bubbles: {len(params.emitters)} emitters ({rate:g} bubbles/s), {sites}"
            f" nucleation sites, drag {params.closure}"
        )
    total = state.particle_count()
    nbytes = sum(a.nbytes for ps in state.sets.values() for a in ps.arrays.values())
    click.echo(f"  total {total} particles, state {nbytes / 2**20:.1f} MiB")
    cells = sim.grid.total
    click.echo(
        f"  neighbour grid {cells} cells ({cells / max(total, 1):.2g} per particle),"
        f" {cells * GRID_BYTES_PER_CELL / 2**20:.1f} MiB"
    )
    c_fluid, c_solid = wave_speeds(case)
    speeds = [f"c_s = {c_fluid:.4g} m/s"] if c_fluid else []
    speeds += [f"c_l = {c_solid:.4g} m/s"] if c_solid else []
    click.echo(
        f"  h = {config.h:.4g} m, support = {config.support:.4g} m, "
        f"{', '.join(speeds)}, initial dt = {sim.state.dt:.3e} s"
    )
    steps = case.time.end / sim.state.dt
    click.echo(f"  about {steps:.3g} steps to t = {case.time.end:g} s at the initial dt")
    warnings = [w for w in (dt_max_warning(case, config),) if w is not None]
    for warning in warnings + outside_domain_warnings(case, sim):
        click.echo(f"warning: {warning}", err=True)
    for where in empty:
        click.echo(
            f"warning: {where} has no particles (is its shape smaller than the spacing, "
            "or covered by a later body?)",
            err=True,
        )


@main.command()
def schema():
    """Print the JSON schema of case files."""
    click.echo(json.dumps(case_json_schema(), indent=2))


@main.group()
def postprocess():
    """Probe time series and pictures from the frames of a run."""


def _run_case(run_dir: Path):
    case_yaml = run_dir / "case.yaml"
    if not case_yaml.exists():
        _fail(f"{run_dir}: not a run directory (no case.yaml)")
    try:
        return load_case(case_yaml, check_resources=False)
    except CaseError as exc:
        _fail(str(exc))


@postprocess.command("probes")
@click.argument("run_dir", type=click.Path(file_okay=False, exists=True))
@click.option(
    "--probes",
    "probes_file",
    type=click.Path(dir_okay=False, exists=True),
    help="YAML file with a `probes:` list (default: the case's own probes)",
)
@click.option("--plot", is_flag=True, help="also write a PNG per probe")
def postprocess_probes(run_dir, probes_file, plot):
    """Evaluate probes on the saved frames into RUN_DIR/postprocess/."""
    from sphcli.io.probes import evaluate_on_frames
    from sphcli.plots import plot_probe_csv
    from sphcli.setup import build_config, probe_context

    root = Path(run_dir)
    case = _run_case(root)
    if probes_file:
        try:
            loaded = yaml.safe_load(Path(probes_file).read_text())
        except yaml.YAMLError as exc:
            _fail(f"{probes_file}: not valid YAML: {exc}")
        probes = loaded.get("probes") if isinstance(loaded, dict) else loaded
        data = case_data(case)
        data["probes"] = probes
        try:
            case = case_from_dict(
                data, source=probes_file, base_dir=case.base_dir, check_files=False
            )
        except CaseError as exc:
            _fail(str(exc))
    ctx = probe_context(case, build_config(case))
    out = root / "postprocess"
    written = evaluate_on_frames(root, case.probes, ctx, out_dir=out)
    for name, path in written.items():
        click.echo(f"{name}: {path}")
        if plot:
            click.echo(f"{name}: {plot_probe_csv(path)}")


@postprocess.command("render")
@click.argument("run_dir", type=click.Path(file_okay=False, exists=True))
@click.option(
    "--field",
    default="velocity",
    show_default=True,
    help="frame field to colour by (vectors show their magnitude)",
)
@click.option("--times", multiple=True, type=float, help="times to render (default: all frames)")
@click.option(
    "--window",
    type=(float, float, float, float),
    default=None,
    metavar="XMIN XMAX YMIN YMAX",
    help="draw only this part [m] (3D: x and z), the particles larger",
)
@click.option(
    "--section",
    type=float,
    default=None,
    metavar="Y",
    help="3D: draw only the particles within half a spacing of the plane y = Y [m]",
)
def postprocess_render(run_dir, field, times, window, section):
    """PNG pictures of a field from the frames of RUN_DIR into RUN_DIR/render/."""
    from sphcli.plots import render_frames

    root = Path(run_dir)
    case = _run_case(root)
    if window is not None and not (window[0] < window[1] and window[2] < window[3]):
        _fail(f"--window {' '.join(f'{w:g}' for w in window)}: needs XMIN < XMAX and YMIN < YMAX")
    try:
        cut = None if section is None else (section, 0.5 * case.particles.spacing * (1 + 1e-6))
        paths = render_frames(root, case.dimensions, field, list(times) or None, window, cut)
    except KeyError as exc:
        _fail(str(exc.args[0]))
    for p in paths:
        click.echo(str(p))


@main.command(short_help="A parameter sweep, locally or on a Dask cluster.")
@click.argument("sweep_file", type=click.Path(dir_okay=False))
@click.option(
    "--workers",
    type=click.IntRange(min=1),
    default=1,
    show_default=True,
    help="variants at a time in local processes (numba threads = cores // workers)",
)
@click.option(
    "--scheduler",
    metavar="ADDRESS",
    help="Dask scheduler (tcp://host:port): each variant one task; output on a shared path",
)
@click.option(
    "--resume",
    is_flag=True,
    help="keep variants already done, continue interrupted ones, re-run the rest",
)
def sweep(sweep_file, workers, scheduler, resume):
    """Run the variants of SWEEP_FILE; write OUTPUT/summary.csv and OUTPUT/sweep.json.

    Each variant is a run directory OUTPUT/v000, OUTPUT/v001, ... that can be restarted
    or post-processed on its own. Exit status: 0 every variant done; 1 some variant
    failed or diverged (see summary.csv); 2 the sweep file is wrong (nothing ran);
    130 interrupted (--resume continues).
    """
    from sphcli.sweep import load_sweep, run_sweep

    try:
        spec = load_sweep(sweep_file)
    except CaseError as exc:
        _fail(str(exc))
    where = f"on {scheduler}" if scheduler else f"with {workers} worker(s)"
    click.echo(f"{sweep_file}: {len(spec.variants)} variants into {spec.output} {where}", err=True)
    try:
        rows = run_sweep(
            sweep_file, workers=workers, scheduler=scheduler, resume=resume, verbose=True
        )
    except CaseError as exc:
        _fail(str(exc))
    except KeyboardInterrupt:
        click.echo(
            f"interrupted: partial summary in {spec.output / 'summary.csv'}; "
            "sphcli sweep --resume continues",
            err=True,
        )
        sys.exit(EXIT_INTERRUPTED)
    counts = {s: sum(r["status"] == s for r in rows) for s in ("done", "failed", "diverged")}
    click.echo(
        f"{counts['done']} done, {counts['failed']} failed, {counts['diverged']} diverged; "
        f"summary: {spec.output / 'summary.csv'}"
    )
    sys.exit(0 if counts["done"] == len(rows) else 1)


@postprocess.command("sweep")
@click.argument("output", type=click.Path(file_okay=False))
@click.option(
    "--x",
    "x_param",
    metavar="PARAM",
    help="parameter key path on the x axis (default: the only one)",
)
@click.option(
    "--y", "y_metric", metavar="METRIC", help="metric on the y axis (default: the only one)"
)
def postprocess_sweep(output, x_param, y_metric):
    """A metric against a parameter from OUTPUT/summary.csv, as OUTPUT/<METRIC>_vs_<PARAM>.png.

    One line per combination of the other parameters; a log x axis when the values span
    more than a decade. Only variants that are done are plotted.
    """
    from sphcli.plots import plot_sweep

    try:
        path = plot_sweep(Path(output), x_param, y_metric)
    except ValueError as exc:
        _fail(f"{output}: {exc}")
    click.echo(str(path))
