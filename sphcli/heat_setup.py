"""Case -> heat: the enthalpy tables, the thermal fields of fluid and walls at t = 0.

Heat is on when a material has ``thermal`` (case/materials.py). Then
- each such material gets its H(T) table (physics/thermal.py) from its specific heat
  and phase change, its tables read here and checked to cover every temperature the
  case starts or feeds it with;
- each fluid particle starts with H = H(T0) of its body's ``initial.temperature``;
- each wall particle takes the kind of its body's ``thermal`` key: adiabatic (no key),
  held, heat transfer or a conducting die, whose particles fill a band as deep as its
  ``depth`` (``wall_band_layers``) and start at ``initial_temperature``;
- each inlet emits particles at H(T) of its ``temperature``.
Materials without ``thermal`` (in a case with heat) get k = 0: they exchange no heat.
"""

import math
from functools import partial

import numpy as np

from sphcli.case.expressions import evaluate_value
from sphcli.case.heat import thermal_materials
from sphcli.case.loader import case_error
from sphcli.case.models import Case
from sphcli.io.tables import check_covers, read_property_table
from sphcli.physics.thermal import (
    HEAT_FIELDS,
    WALL_KINDS,
    ConductivityTable,
    HeatConfig,
    HeatModule,
    build_enthalpy_table,
    material_enthalpy,
)
from sphcli.solver.config import SolverConfig
from sphcli.solver.state import ParticleSet


def heat_on(case: Case) -> bool:
    """Whether any material of the case carries heat."""
    return bool(thermal_materials(case))


def _table(case: Case, path: str, spec, names: tuple[str, str], positive: bool = True):
    try:
        return read_property_table(case.resolve_path(spec.file), names, positive=positive)
    except ValueError as exc:
        raise case_error(case, path, f"table {spec.file}: {exc}") from None


def _start_temperatures(case: Case) -> dict[str, list[tuple[str, object]]]:
    """Per material name: (key path, temperature value or expression) of every body
    and inlet that starts or feeds it."""
    out: dict[str, list[tuple[str, object]]] = {}
    for i, body in enumerate(case.bodies):
        if body.role == "fluid" and body.initial.temperature is not None:
            out.setdefault(body.material, []).append(
                (f"bodies[{i}].initial.temperature", body.initial.temperature)
            )
    for i, inlet in enumerate(case.inlets):
        if inlet.temperature is not None:
            out.setdefault(inlet.material, []).append(
                (f"inlets[{i}].temperature", inlet.temperature)
            )
    return out


def _check_cover(case: Case, path: str, x: np.ndarray, starts) -> None:
    """The table at ``path`` covers every start temperature given as a number (an
    expression is checked on the particles, ``initial_fluid_heat``)."""
    for where, value in starts:
        if not isinstance(value, int | float):
            continue
        try:
            check_covers(x, value, f"{where} =")
        except ValueError as exc:
            raise case_error(case, path, str(exc)) from None


def _property(case: Case, path: str, value, label: str, starts):
    """A thermal property that is a number or a table of T: (the spec ``material_enthalpy``
    and ``ConductivityTable`` take, its values), the table read and checked to cover the
    numeric start temperatures ``starts``."""
    if isinstance(value, int | float):
        return float(value), np.array([float(value)])
    spec = _table(case, f"{path}.file", value, ("temperature [K]", label))
    _check_cover(case, f"{path}.file", spec[0], starts)
    return spec, spec[1]


def heat_config(case: Case, names: list[str]) -> HeatConfig:
    """The ``HeatConfig`` of the case's materials in table order ``names``."""
    starts = _start_temperatures(case)
    entries, conductivity, rigid, alpha = [], [], [], 0.0
    for name in names:
        mat = case.materials[name]
        thermal = getattr(mat, "thermal", None)
        if thermal is None:
            entries.append(None)
            conductivity.append(0.0)
            rigid.append(2.0)
            continue
        base = f"materials.{name}"
        c_spec, c_values = _property(
            case,
            f"{base}.thermal.specific_heat",
            thermal.specific_heat,
            "specific heat [J/kg/K]",
            starts.get(name, []),
        )
        pc = mat.phase_change
        latent, solidus, liquidus, fs_spec, rigid_above = 0.0, None, None, None, 2.0
        if pc is not None:
            latent, solidus, liquidus = pc.latent_heat, pc.solidus, pc.liquidus
            if not isinstance(pc.solid_fraction, str):
                path = f"{base}.phase_change.solid_fraction.file"
                fs_spec = _table(
                    case,
                    path,
                    pc.solid_fraction,
                    ("temperature [K]", "solid fraction"),
                    positive=False,
                )
                if np.any((fs_spec[1] < 0.0) | (fs_spec[1] > 1.0)) or np.any(
                    np.diff(fs_spec[1]) > 0
                ):
                    raise case_error(
                        case,
                        path,
                        f"table {pc.solid_fraction.file}: the solid fraction must lie"
                        " in [0, 1] and must not rise with temperature",
                    )
                _check_cover(case, path, fs_spec[0], starts.get(name, []))
            if pc.rigid_above is not None:
                rigid_above = pc.rigid_above
        entries.append(material_enthalpy(c_spec, latent, solidus, liquidus, fs_spec))
        k_spec, k_values = _property(
            case,
            f"{base}.thermal.conductivity",
            thermal.conductivity,
            "conductivity [W/m/K]",
            starts.get(name, []),
        )
        conductivity.append(k_spec)
        rigid.append(rigid_above)
        alpha = max(alpha, float(np.max(k_values)) / (mat.density * float(np.min(c_values))))
    return HeatConfig(
        build_enthalpy_table(entries), ConductivityTable.build(conductivity), np.array(rigid), alpha
    )


def add_heat_module(case: Case, config: SolverConfig) -> None:
    """Heat on: its configuration and module in ``config`` (no-op without heat)."""
    if not heat_on(case):
        return
    heat = heat_config(case, config.materials.names)
    for wall in case.bodies:
        die = getattr(wall, "thermal", None)
        if die is not None and die.kind == "conducting":
            heat.alpha_max = max(
                heat.alpha_max, die.conductivity / (die.density * die.specific_heat)
            )
    config.heat = heat
    config.extra_modules.append(partial(HeatModule, heat))
    for src in config.inlets:
        inlet = case.inlets[src.index]
        if inlet.temperature is None:
            continue
        t_in = float(inlet.temperature)
        mat = src.material
        src.fields.update(
            enthalpy=float(heat.table.enthalpy(mat, t_in)),
            temperature=t_in,
            conductivity=float(heat.conductivity.at(mat, t_in)),
            kirchhoff=float(heat.conductivity.potential(mat, t_in)),
        )


def wall_band_layers(case: Case, body, layers: int) -> int:
    """Wall layers of ``body``: a conducting die fills its ``depth`` (at least the
    kernel's ``layers``)."""
    die = getattr(body, "thermal", None)
    if die is None or die.kind != "conducting":
        return layers
    return max(layers, int(math.ceil(die.depth / case.particles.spacing - 1e-9)))


def _allocate(ps: ParticleSet) -> None:
    for spec in HEAT_FIELDS[ps.name]:
        ps.add_field(spec)


def initial_fluid_heat(case: Case, config: SolverConfig, fluid: ParticleSet) -> None:
    """H, T, k and the Kirchhoff potential of every fluid particle from its body's
    ``initial.temperature``."""
    heat = config.heat
    _allocate(fluid)
    for i, body in enumerate(case.bodies):
        if body.role != "fluid":
            continue
        sel = np.flatnonzero(fluid["body"] == i)
        if not len(sel):
            continue
        mat = config.materials.index(body.material)
        path = f"bodies[{i}].initial.temperature"
        value = body.initial.temperature
        if value is None:
            continue
        pts = fluid["x"][sel]
        coords = {name: pts[:, d] for d, name in enumerate("xyz"[: case.dimensions])}
        temperature = evaluate_value(value, t=0.0, **coords) * np.ones(len(sel))
        if not np.all(np.isfinite(temperature) & (temperature > 0.0)):
            bad = temperature[~(np.isfinite(temperature) & (temperature > 0.0))][0]
            raise case_error(
                case, path, f"initial temperature must be finite and > 0 K (given: {bad:g})"
            )
        _check_expression_cover(case, body.material, path, temperature)
        fluid["temperature"][sel] = temperature
        fluid["enthalpy"][sel] = heat.table.enthalpy(mat, temperature)
        fluid["conductivity"][sel] = heat.conductivity.at(mat, temperature)
        fluid["kirchhoff"][sel] = heat.conductivity.potential(mat, temperature)


def _check_expression_cover(case: Case, name: str, path: str, temperature: np.ndarray) -> None:
    mat = case.materials[name]
    tables = []
    c = mat.thermal.specific_heat
    if not isinstance(c, int | float):
        tables.append((f"materials.{name}.thermal.specific_heat.file", c, "specific heat [J/kg/K]"))
    k = mat.thermal.conductivity
    if not isinstance(k, int | float):
        tables.append((f"materials.{name}.thermal.conductivity.file", k, "conductivity [W/m/K]"))
    pc = mat.phase_change
    if pc is not None and not isinstance(pc.solid_fraction, str):
        tables.append(
            (
                f"materials.{name}.phase_change.solid_fraction.file",
                pc.solid_fraction,
                "solid fraction",
            )
        )
    for table_path, spec, label in tables:
        x, _ = _table(case, table_path, spec, ("temperature [K]", label), positive=False)
        try:
            check_covers(x, temperature, f"{path}: initial temperature")
        except ValueError as exc:
            raise case_error(case, table_path, str(exc)) from None


def initial_wall_heat(case: Case, config: SolverConfig, wall: ParticleSet) -> None:
    """Thermal kind, temperature and properties of every wall particle."""
    _allocate(wall)
    wall["thermal_kind"][:] = WALL_KINDS["adiabatic"]
    for i, body in enumerate(case.bodies):
        thermal = getattr(body, "thermal", None)
        if body.role != "wall" or thermal is None:
            continue
        sel = wall["body"] == i
        kind = thermal.kind
        wall["thermal_kind"][sel] = WALL_KINDS[kind]
        if kind in ("held", "heat_transfer"):
            wall["held_temperature"][sel] = thermal.temperature
            wall["temperature"][sel] = thermal.temperature
        if kind == "heat_transfer":
            wall["heat_transfer"][sel] = thermal.heat_transfer_coefficient
        if kind == "conducting":
            wall["conductivity"][sel] = thermal.conductivity
            wall["heat_capacity"][sel] = thermal.specific_heat
            wall["thermal_density"][sel] = thermal.density
            wall["temperature"][sel] = thermal.initial_temperature
            wall["enthalpy"][sel] = thermal.specific_heat * thermal.initial_temperature
