"""A run on disk: run directory, frames, probes, checkpoints, progress, signals.

``start_run`` fills particles and runs a case from t = 0; ``restart_run`` continues a
run directory from a checkpoint. Both return an exit status (CASE_FORMAT.md):
0 done, 3 diverged, 130 interrupted (a checkpoint is written first).

Output schedules: a frame, probe sample or checkpoint is due at the first step that
reaches its next multiple of the interval. Schedules are derived from what is on disk
(the pvd, probe CSVs, checkpoint time), so a restart continues them without duplicates
or gaps, and output never changes the state: a restarted run ends bit for bit where the
uninterrupted one does.

The last step of a run is shortened to land on the end time, which takes the state off
the path of a longer run. So the checkpoint written at the end also keeps the state of
the step before (its ``continuation``), and a restart to a later end time continues from
that one, dropping the outputs after it: ``run --end T/2`` then ``restart --end T``
gives the same files and final state as ``run --end T``.
"""

import copy
import json
import logging
import math
import os
import signal
import threading
import time
from dataclasses import dataclass, field
from datetime import UTC, datetime
from pathlib import Path

import numba
from rich.console import Console
from rich.progress import BarColumn, Progress, TextColumn, TimeRemainingColumn

from sphcli import __version__
from sphcli.case.loader import case_hash, dump_case, load_case
from sphcli.case.models import Case
from sphcli.io.checkpoints import CheckpointManager, read_checkpoint, read_continuation
from sphcli.io.frames import FrameWriter, list_frames
from sphcli.io.probes import ProbeWriter
from sphcli.setup import (
    build_config,
    build_state,
    outside_domain_warnings,
    probe_context,
    simulation_of,
)
from sphcli.solid_setup import dt_max_warning, stable_solid_dt
from sphcli.solver.simulation import Diverged, Simulation, StepInfo
from sphcli.solver.state import SimulationState

EXIT_DONE = 0
EXIT_DIVERGED = 3
EXIT_INTERRUPTED = 130

log = logging.getLogger("sphcli")


class Schedule:
    """Next due time of an output with a fixed interval [s]."""

    def __init__(self, interval: float | None, next_time: float):
        self.interval = interval
        self.next_time = next_time

    @classmethod
    def after(cls, interval: float | None, last_time: float | None) -> "Schedule":
        """The schedule whose last event was at ``last_time`` (None: never, due at 0)."""
        if interval is None:
            return cls(None, math.inf)
        if last_time is None:
            return cls(interval, 0.0)
        k = math.floor(last_time / interval * (1.0 + 1e-12) + 1e-9) + 1
        return cls(interval, k * interval)

    def due(self, t: float) -> bool:
        if t + 1e-9 * (self.interval or 0.0) >= self.next_time:
            k = math.floor(t / self.interval * (1.0 + 1e-12) + 1e-9) + 1
            self.next_time = k * self.interval
            return True
        return False


@dataclass
class RunFiles:
    """The run directory layout of CASE_FORMAT.md."""

    root: Path
    name: str

    @property
    def case_yaml(self) -> Path:
        return self.root / "case.yaml"

    @property
    def run_json(self) -> Path:
        return self.root / "run.json"

    @property
    def log(self) -> Path:
        return self.root / "run.log"

    @property
    def checkpoints(self) -> Path:
        return self.root / "checkpoints"


@dataclass
class RunRecord:
    """What ``run.json`` holds; rewritten atomically at start, each checkpoint and end."""

    files: RunFiles
    data: dict = field(default_factory=dict)

    def write(self, **updates) -> None:
        self.data.update(updates)
        tmp = self.files.run_json.with_suffix(".json.tmp")
        tmp.write_text(json.dumps(self.data, indent=2) + "\n")
        os.replace(tmp, self.files.run_json)


def _now() -> str:
    return datetime.now(UTC).isoformat(timespec="seconds")


def _setup_logging(path: Path) -> logging.Handler:
    handler = logging.FileHandler(path, mode="a")
    handler.setFormatter(logging.Formatter("%(asctime)s %(levelname)s %(message)s"))
    log.addHandler(handler)
    log.setLevel(logging.INFO)
    return handler


def _derived_header(case: Case, sim: Simulation) -> str:
    cfg = sim.config
    lines = [
        "# case as run by sphcli (defaults and overrides resolved); derived constants:",
        f"#   smoothing length h = {cfg.h:.6g} m, kernel support = {cfg.support:.6g} m",
    ]
    for i, name in enumerate(cfg.materials.names):
        mass = f"particle mass = {cfg.materials.rho0[i] * cfg.spacing**cfg.dim:.6g} kg"
        if case.materials[name].type == "solid":
            sm = cfg.solid.materials
            lines.append(
                f"#   {name}: K = {sm.bulk_modulus[i]:.6g} Pa, G = {sm.shear_modulus[i]:.6g} Pa,"
                f" c0 = {sm.sound_speed[i]:.6g} m/s, c_l = {sm.longitudinal_speed[i]:.6g} m/s,"
                f" {mass}"
            )
            continue
        lines.append(
            f"#   {name}: sound speed c_s = {cfg.materials.sound_speed[i]:.6g} m/s, {mass}"
        )
    stable = stable_solid_dt(case, cfg)
    if stable is not None:
        lines.append(f"#   stable step of the solids cfl h / c_l = {stable[0]:.6g} s")
    lines.append(f"#   initial dt = {sim.state.dt:.6g} s")
    return "\n".join(lines) + "\n"


def _warnings(case: Case, sim: Simulation) -> list[str]:
    """Warnings about the case as set up (a dt_max the solids cannot use, bodies filled
    partly outside the domain): logged and printed to stderr (also with ``--quiet``,
    which only hides the progress line); each run or restart reports them once."""
    found = [w for w in (dt_max_warning(case, sim.config),) if w is not None]
    found += outside_domain_warnings(case, sim)
    for text in found:
        log.warning("%s", text)
        Console(stderr=True).print(
            f"warning: {text}", markup=False, highlight=False, soft_wrap=True
        )
    return found


def _body_counts(case: Case, sim: Simulation) -> dict[str, int]:
    counts = {b.name: 0 for b in case.bodies}
    for ps in sim.state.sets.values():
        for i, b in enumerate(case.bodies):
            counts[b.name] += int((ps["body"] == i).sum())
    return counts


class _Interrupt:
    """SIGINT and SIGTERM during a run (runner.py's module docstring).

    While the run is set up (``setting_up``: filling particles, compiling kernels) a
    signal raises KeyboardInterrupt at once. Python may swallow that exception where it
    lands in a callback (llvmlite calls back into Python while numba compiles: "Exception
    ignored ..."), so the signal is also kept in ``signal`` and the set-up checks it when
    it ends. In the time loop a signal only sets ``signal``: the loop stops after the
    current step and writes a checkpoint; a second SIGINT (Ctrl-C again: a step may take
    minutes while numba compiles it) raises KeyboardInterrupt, and the run stops without
    one."""

    def __init__(self):
        self.signal: int | None = None
        self.setting_up = True
        self._previous = {}

    def __enter__(self):
        # handlers can only be set from the main thread (a Dask worker runs tasks in
        # threads); elsewhere the flag stays unset and the host process handles signals
        if threading.current_thread() is threading.main_thread():
            for sig in (signal.SIGINT, signal.SIGTERM):
                self._previous[sig] = signal.signal(sig, self._handle)
        return self

    def _handle(self, signum, frame):
        again = self.signal is not None
        self.signal = signum
        if self.setting_up or (again and signum == signal.SIGINT):
            raise KeyboardInterrupt

    def __exit__(self, *exc):
        for sig, handler in self._previous.items():
            signal.signal(sig, handler)


class Run:
    """One run directory driven to an end time."""

    def __init__(
        self,
        case: Case,
        sim: Simulation,
        files: RunFiles,
        record: RunRecord,
        frames: FrameWriter,
        probes: ProbeWriter,
        checkpoints: CheckpointManager,
        quiet: bool,
        continuation: SimulationState | None = None,
    ):
        self.case = case
        self.sim = sim
        self.files = files
        self.record = record
        self.frames = frames
        self.probes = probes
        self.checkpoints = checkpoints
        self.quiet = quiet
        #: the state one step before a shortened last step (see the module docstring)
        self.continuation = continuation
        state = sim.state
        frame_times = [t for t, _ in list_frames(files.root)] if files.root.exists() else []
        self.frame_schedule = Schedule.after(
            case.output.interval, frame_times[-1] if frame_times else None
        )
        last_ckpt = state.time if state.step > 0 else None
        self.checkpoint_schedule = Schedule.after(case.checkpoint.interval, last_ckpt)
        if last_ckpt is None and case.checkpoint.interval is not None:
            self.checkpoint_schedule.next_time = case.checkpoint.interval

    def _meta(self) -> dict:
        return {
            "version": __version__,
            "case_hash": case_hash(self.case),
            "threads": numba.get_num_threads(),
        }

    def _output(self, t: float) -> None:
        if any(p.type == "body" and self.probes.due(p, t) for p in self.case.probes):
            self.sim.update_wall_forces()
        self.probes.sample(self.sim.state)
        if self.frame_schedule.due(t):
            self.frames.write(self.sim.state)
            st = self.sim.state
            log.info(
                "t = %.6g s  step %d  dt = %.3e s  particles %d",
                st.time,
                st.step,
                st.dt,
                st.particle_count(),
            )
        if self.checkpoint_schedule.due(t):
            self._checkpoint()

    def _checkpoint(self, continuation: SimulationState | None = None) -> Path:
        self.sim.store_state()
        path = self.checkpoints.write(self.sim.state, self._meta(), continuation)
        self.record.write(
            steps=self.sim.state.step,
            time=self.sim.state.time,
            counters=dict(self.sim.state.counters),
            last_checkpoint=path.name,
        )
        return path

    def execute(self, end: float, interrupt: _Interrupt) -> int:
        """Run to ``end`` under ``interrupt`` (entered, its set-up over); returns the
        exit status."""
        interrupt.setting_up = False
        sim = self.sim
        st = sim.state
        start_step = st.step
        wall0 = time.perf_counter()
        eps = 1e-12 * max(1.0, abs(end))

        def keep_continuation() -> None:
            # Simulation.run shortens the next step when it would pass ``end``
            if st.time < end - eps and st.time + st.dt > end:
                sim.store_state()
                self.continuation = copy.deepcopy(st)

        console = Console(stderr=True)
        progress = Progress(
            TextColumn("[bold]{task.description}"),
            BarColumn(),
            TextColumn("t = {task.completed:.4g} / {task.total:.4g} s"),
            TextColumn("{task.fields[info]}"),
            TimeRemainingColumn(),
            console=console,
            disable=self.quiet,
            transient=False,
        )
        status, reason = EXIT_DONE, "end time reached"
        #: a second Ctrl-C stopped the run inside a step: no checkpoint of that state
        abandoned = False
        with progress:
            task = progress.add_task(self.case.name, total=end, completed=st.time, info="")
            last_update = [0.0]

            def observer(info: StepInfo) -> bool:
                self._output(info.time)
                keep_continuation()
                now = time.perf_counter()
                if now - last_update[0] > 0.25:
                    last_update[0] = now
                    rate = (info.step - start_step) * info.particles / max(now - wall0, 1e-9)
                    progress.update(
                        task,
                        completed=info.time,
                        info=(
                            f"step {info.step}  dt {info.dt:.2e}  n {info.particles}  "
                            f"{rate / 1e6:.2f} M p-steps/s"
                        ),
                    )
                return interrupt.signal is None

            try:
                if st.step == 0:
                    self._output(st.time)
                keep_continuation()
                sim.run(end, observer)
            except Diverged as exc:
                status, reason = EXIT_DIVERGED, str(exc)
            except KeyboardInterrupt:
                abandoned = True
                status = EXIT_INTERRUPTED
                reason = "interrupted twice: stopped within a step, the last checkpoint stands"
            progress.update(task, completed=st.time)
            if interrupt.signal is not None and status == EXIT_DONE and st.time < end:
                status = EXIT_INTERRUPTED
                reason = f"interrupted by signal {interrupt.signal}"
        wall = time.perf_counter() - wall0
        if status == EXIT_DONE and not self.frames_has(st.time):
            self.frames.write(st)
        if status != EXIT_DIVERGED and not abandoned:
            cont = self.continuation
            landed = (
                status == EXIT_DONE
                and cont is not None
                and cont.step == st.step - 1
                and cont.time < st.time
            )
            self._checkpoint(cont if landed else None)
        self.probes.close()
        label = {EXIT_DONE: "done", EXIT_DIVERGED: "diverged", EXIT_INTERRUPTED: "interrupted"}
        previous = self.record.data.get("wall_seconds", 0.0)
        self.record.write(
            status=label[status],
            exit_reason=reason,
            end=_now(),
            steps=st.step,
            time=st.time,
            wall_seconds=previous + wall,
            counters=dict(st.counters),
            particles=st.particle_count(),
        )
        log.info(
            "%s: %s (t = %.6g s, step %d, %.1f s wall)",
            label[status],
            reason,
            st.time,
            st.step,
            wall,
        )
        if not self.quiet or status == EXIT_INTERRUPTED:
            console.print(
                f"{label[status]}: {reason}; t = {st.time:.6g} s, {st.step} steps, "
                f"{wall:.1f} s; output in {self.files.root}",
                markup=False,
                highlight=False,
                soft_wrap=True,
            )
        if status == EXIT_DIVERGED:
            console.print(
                f"error: the run diverged: {reason}", markup=False, highlight=False, soft_wrap=True
            )
        return status

    def frames_has(self, t: float) -> bool:
        times = [ft for ft, _ in list_frames(self.files.root)]
        return bool(times) and abs(times[-1] - t) <= 1e-12 * max(1.0, abs(t))


def _ended_in_setup(record: RunRecord, status: str, reason: str, message: str) -> int:
    """A run that ends before its time loop: ``record`` (run.json) says ``status`` and
    why, and one line (``message``) goes to stderr."""
    record.write(status=status, exit_reason=reason, end=_now())
    log.info("%s: %s", status, reason)
    Console(stderr=True).print(message, markup=False, highlight=False, soft_wrap=True)
    return EXIT_DIVERGED if status == "diverged" else EXIT_INTERRUPTED


def _interrupted_in_setup(record: RunRecord, what: str) -> int:
    reason = f"interrupted during {what}"
    return _ended_in_setup(record, "interrupted", reason, f"{reason}, before the time loop ran")


def start_run(
    case: Case, run_dir: Path | None = None, quiet: bool = False, end: float | None = None
) -> int:
    """Fill particles for ``case`` and run it from t = 0 into ``run_dir``."""
    root = Path(run_dir if run_dir is not None else case.output.directory)
    root.mkdir(parents=True, exist_ok=True)
    files = RunFiles(root, case.name)
    handler = _setup_logging(files.log)
    first = {"version": __version__, "case": case.name, "case_hash": case_hash(case)}
    first.update(start=_now(), steps=0, time=0.0)
    try:
        with _Interrupt() as interrupt:
            try:
                config = build_config(case)
                state = build_state(case, config)
                sim = simulation_of(case, config, state)
                files.case_yaml.write_text(_derived_header(case, sim) + dump_case(case))
                warnings = _warnings(case, sim)
                record = RunRecord(
                    files,
                    {
                        **first,
                        "status": "running",
                        "threads": numba.get_num_threads(),
                        "particles_per_body": _body_counts(case, sim),
                        "particles": state.particle_count(),
                        **({"warnings": warnings} if warnings else {}),
                    },
                )
                record.write()
                solid = f", {len(state.sets['solid'])} solid" if "solid" in state.sets else ""
                log.info(
                    "start %s: %d fluid and %d wall particles%s, h = %.4g m",
                    case.name,
                    len(state.fluid),
                    len(state.wall),
                    solid,
                    config.h,
                )
                run = Run(
                    case,
                    sim,
                    files,
                    record,
                    FrameWriter(root, case.name, list(case.output.fields)),
                    ProbeWriter(root, case.probes, probe_context(case, config)),
                    CheckpointManager(files.checkpoints, case.name, case.checkpoint.keep),
                    quiet,
                )
            except Diverged as exc:  # a non-finite initial state
                reason = str(exc)
                message = f"error: the run diverged: {reason}"
                return _ended_in_setup(RunRecord(files, first), "diverged", reason, message)
            except KeyboardInterrupt:
                interrupt.signal = interrupt.signal or signal.SIGINT
            if interrupt.signal is not None:  # also where the KeyboardInterrupt was swallowed
                return _interrupted_in_setup(RunRecord(files, first), "set-up (filling, compiling)")
            return run.execute(end if end is not None else case.time.end, interrupt)
    finally:
        log.removeHandler(handler)
        handler.close()


class RestartError(Exception):
    """A restart that cannot proceed (no checkpoint, changed case): exit status 2."""


def restart_run(
    run_dir: Path,
    checkpoint: Path | None = None,
    end: float | None = None,
    force: bool = False,
    quiet: bool = False,
) -> int:
    """Continue ``run_dir`` from its newest (or the given) checkpoint."""
    root = Path(run_dir)
    files = RunFiles(root, "")
    if not files.case_yaml.exists():
        raise RestartError(f"{root}: not a run directory (no case.yaml)")
    case = load_case(files.case_yaml, check_resources=False)
    files.name = case.name
    manager = CheckpointManager(files.checkpoints, case.name, case.checkpoint.keep)
    if checkpoint is not None and not Path(checkpoint).is_file():
        raise RestartError(f"{checkpoint}: checkpoint file not found")
    path = Path(checkpoint) if checkpoint is not None else manager.latest()
    if path is None or not path.exists():
        raise RestartError(f"{root}: no checkpoint to restart from in {files.checkpoints}")
    try:
        state, meta = read_checkpoint(path)
        continuation = read_continuation(path)
    except (OSError, KeyError, ValueError) as exc:
        raise RestartError(f"{path}: not a readable sphcli checkpoint ({exc})") from None
    if meta.get("case_hash") != case_hash(case) and not force:
        raise RestartError(
            f"{files.case_yaml}: the case changed since checkpoint {path.name} was written; "
            "pass --force to restart anyway"
        )
    end = end if end is not None else case.time.end
    if continuation is not None and end > state.time + 1e-12 * max(1.0, abs(state.time)):
        # the checkpoint's last step was shortened to land on the old end time: go on
        # from the step before it, as the uninterrupted run did
        state, continuation = continuation, None
    handler = _setup_logging(files.log)
    record_data = json.loads(files.run_json.read_text()) if files.run_json.exists() else {}
    record = RunRecord(files, record_data)
    try:
        with _Interrupt() as interrupt:
            try:
                config = build_config(case)
                sim = simulation_of(case, config, state)
                _warnings(case, sim)
                record.write(status="running", restarted_from=path.name, restart=_now())
                log.info(
                    "restart %s from %s at t = %.6g s, step %d",
                    case.name,
                    path.name,
                    state.time,
                    state.step,
                )
                ctx = probe_context(case, config)
                run = Run(
                    case,
                    sim,
                    files,
                    record,
                    FrameWriter.resume(root, case.name, list(case.output.fields), state.time),
                    ProbeWriter.resume(root, case.probes, ctx, state.time),
                    manager,
                    quiet,
                    continuation,
                )
            except KeyboardInterrupt:
                interrupt.signal = interrupt.signal or signal.SIGINT
            if interrupt.signal is not None:  # also where the KeyboardInterrupt was swallowed
                return _interrupted_in_setup(record, f"the restart's set-up from {path.name}")
            return run.execute(end, interrupt)
    finally:
        log.removeHandler(handler)
        handler.close()
