"""Case -> viscosity laws: the per-material law table of physics/rheology.py.

The laws are on (``config.rheology``, the rheology module in ``config.extra_modules``)
when a fluid material's ``viscosity`` is a law, or when a phase change raises the
viscosity of the mushy zone (``mushy_viscosity_factor`` other than 1). A material
with a plain number is then a Newtonian row of the same table. A law in temperature
(arrhenius, table) needs heat on: the message names the key. Table laws are read
here (io/tables.py).
"""

from functools import partial

from sphcli.case.heat import has_viscosity_law
from sphcli.case.loader import case_error
from sphcli.case.models import Case
from sphcli.heat_setup import heat_on
from sphcli.io.tables import read_property_table
from sphcli.physics.rheology import RheologyModule, build_viscosity_table
from sphcli.solver.config import SolverConfig


def _law_spec(case: Case, name: str, mat) -> dict | float:
    """The builder's spec of material ``name``: a number or a dict of the law's keys (a
    solid or grain material, which has no viscosity, is a zero Newtonian row)."""
    if mat.type != "fluid":
        return 0.0
    law = mat.viscosity
    if isinstance(law, int | float):
        spec: dict | float = float(law)
    else:
        spec = law.model_dump(exclude_none=True)
        if spec["law"] == "table":
            path = f"materials.{name}.viscosity.file"
            try:
                t, mu = read_property_table(
                    case.resolve_path(law.file),
                    ("temperature [K]", "viscosity [Pa s]"),
                    positive=True,
                )
            except ValueError as exc:
                raise case_error(case, path, f"table {law.file}: {exc}") from None
            spec.pop("file")
            spec.update(temperature=t, viscosity=mu)
    pc = getattr(mat, "phase_change", None)
    if pc is not None and pc.mushy_viscosity_factor != 1.0:
        if not isinstance(spec, dict):
            spec = {"law": "newtonian", "viscosity": spec}
        spec["mushy_viscosity_factor"] = pc.mushy_viscosity_factor
    return spec


def add_rheology_module(case: Case, config: SolverConfig) -> None:
    """Viscosity laws on: their table and module in ``config`` (no-op without laws)."""
    if not has_viscosity_law(case):
        return
    names = config.materials.names
    specs = [_law_spec(case, name, case.materials[name]) for name in names]
    heat = heat_on(case)
    for name, spec in zip(names, specs, strict=True):
        try:
            build_viscosity_table([spec], heat=heat)
        except ValueError as exc:
            message = str(exc).replace("viscosity of material 0", f"material {name!r}")
            raise case_error(case, f"materials.{name}.viscosity", message) from None
    table = build_viscosity_table(specs, heat=heat)
    config.rheology = table
    config.extra_modules.append(partial(RheologyModule, table))


def newtonian_viscosity(mat) -> float:
    """The material table's viscosity [Pa s]: the number, or 0 for a law (whose
    particles carry their own viscosity, physics/rheology.py)."""
    return float(mat.viscosity) if isinstance(mat.viscosity, int | float) else 0.0
