"""PNG output with matplotlib (Agg): probe time series and frame pictures."""

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.collections import EllipseCollection  # noqa: E402

from sphcli.io.frames import POINT_SETS, list_frames, read_frame  # noqa: E402

#: edge colour of each point set's circles in ``render_frames``
POINT_SET_COLOURS = {"grains": "0.15", "bubbles": "white"}


def plot_probe_csv(path: Path) -> Path:
    """One PNG beside the CSV with every column against time."""
    data = np.genfromtxt(path, delimiter=",", names=True)
    names = data.dtype.names
    fig, ax = plt.subplots(figsize=(7, 4))
    for col in names[1:]:
        ax.plot(np.atleast_1d(data["time"]), np.atleast_1d(data[col]), label=col)
    ax.set_xlabel("time [s]")
    ax.set_title(path.stem)
    ax.legend()
    fig.tight_layout()
    out = path.with_suffix(".png")
    fig.savefig(out, dpi=120)
    plt.close(fig)
    return out


def render_frames(
    run_dir: Path,
    dim: int,
    field: str,
    times: list[float] | None,
    window: tuple[float, float, float, float] | None = None,
    section: tuple[float, float] | None = None,
) -> list[Path]:
    """Scatter pictures of ``field``: 2D in the plane, 3D projected on x-z (with
    ``section`` = (y0, half width) [m] only the particles within the half width of the
    plane y = y0: a section); with ``window`` = (x min, x max, y min, y max) of the
    picture's axes [m] only that part, with the particles drawn larger. The point sets
    of a frame (grains, bubbles: io/frames.POINT_SETS) are drawn over it as circles of
    their diameters (``_draw_point_sets``)."""
    frames = list_frames(run_dir)
    if times is not None:
        chosen = []
        for t in times:
            chosen.append(min(frames, key=lambda f, t=t: abs(f[0] - t)))
        frames = chosen
    out_dir = run_dir / "render"
    out_dir.mkdir(exist_ok=True)
    paths = []
    for t, path in frames:
        _, arrays = read_frame(path)
        if field not in arrays:
            raise KeyError(
                f"{path.name}: no field {field!r}; frames hold "
                f"{', '.join(sorted(k for k in arrays if k != 'x' and k[0] != '_'))}"
            )
        values = arrays[field]
        if values.ndim == 2:
            values = np.linalg.norm(values, axis=1)
        x = arrays["x"]
        ix, iy = (0, 1) if dim == 2 else (0, 2)
        fluid = arrays["kind"] == 0
        if section is not None and dim == 3:
            near = np.abs(x[:, 1] - section[0]) <= section[1]
            x, values, fluid = x[near], values[near], fluid[near]
        size = 1.0
        if window is not None:
            inside = (
                (x[:, ix] >= window[0])
                & (x[:, ix] <= window[1])
                & (x[:, iy] >= window[2])
                & (x[:, iy] <= window[3])
            )
            x, values, fluid = x[inside], values[inside], fluid[inside]
            size = 12.0
        fig, ax = plt.subplots(figsize=(7, 5))
        ax.scatter(x[~fluid, ix], x[~fluid, iy], s=size, c="0.6")
        sc = ax.scatter(x[fluid, ix], x[fluid, iy], s=2 * size, c=values[fluid], cmap="viridis")
        fig.colorbar(sc, ax=ax, label=field)
        _draw_point_sets(ax, path, (ix, iy), None if dim == 2 else section)
        ax.set_aspect("equal")
        if window is not None:
            ax.set_xlim(window[0], window[1])
            ax.set_ylim(window[2], window[3])
        where = "" if section is None or dim != 3 else f", section y = {section[0]:g} m"
        ax.set_title(f"{field} at t = {t:.4g} s{where}")
        fig.tight_layout()
        out = out_dir / f"{field}_{path.stem}.png"
        # a narrow window leaves the equal-aspect axes a strip of the figure: crop it
        fig.savefig(out, dpi=120, bbox_inches="tight")
        plt.close(fig)
        paths.append(out)
    return paths


def _draw_point_sets(ax, path: Path, axes: tuple[int, int], section) -> None:
    """The point sets written beside the particle frame ``path``
    (``<name>_<set>_NNNNNN.vtu``) as unfilled circles of their ``diameter`` [m] in the
    picture's plane; with ``section`` = (y0, half width) only the centres within it."""
    prefix, index = path.stem.rsplit("_", 1)
    for label in POINT_SETS:
        other = path.with_name(f"{prefix}_{label}_{index}.vtu")
        if not other.is_file():
            continue
        _, arrays = read_frame(other)
        x, d = arrays["x"], arrays["diameter"]
        if section is not None:
            near = np.abs(x[:, 1] - section[0]) <= section[1]
            x, d = x[near], d[near]
        if not len(d):
            continue
        circles = EllipseCollection(
            d,
            d,
            np.zeros(len(d)),
            units="xy",
            offsets=x[:, list(axes)],
            offset_transform=ax.transData,
            facecolors="none",
            edgecolors=POINT_SET_COLOURS[label],
            linewidths=0.6,
        )
        ax.add_collection(circles)


def plot_sweep(output: Path, x_param: str | None, y_metric: str | None) -> Path:
    """``<output>/<metric>_vs_<param>.png``: a sweep metric against one parameter.

    One line per combination of the other parameters that vary (``--x`` defaults to the
    only parameter, or the only one that varies); a log x axis when the values are
    positive and span more than a decade. Only variants that are ``done`` are drawn.
    A wrong folder, parameter or metric is a ``ValueError`` with a readable message.
    """
    from sphcli.sweep import SUMMARY, read_summary

    output = Path(output)
    if not (output / SUMMARY).is_file():
        raise ValueError(f"not a sweep output folder (no {SUMMARY})")
    rows, doc = read_summary(output)
    columns = doc.get("columns") or (list(rows[0]) if rows else [])
    definition = doc.get("definition", {})
    params = list(definition.get("parameters", {}))
    metrics = [m["name"] for m in definition.get("metrics", [])]
    if not params:  # no sweep.json: the columns between variant and the metrics
        fixed = {"variant", "status", "wall_seconds", "message"}
        params = [c for c in columns if c not in fixed]
    varying = [p for p in params if len({str(r.get(p)) for r in rows}) > 1]
    if x_param is None:
        x_param = params[0] if len(params) == 1 else (varying[0] if len(varying) == 1 else None)
    y_metric = y_metric or (metrics[0] if len(metrics) == 1 else None)
    if x_param not in params:
        raise ValueError(f"--x: give one of the parameters: {', '.join(params)}")
    if y_metric not in metrics:
        raise ValueError(f"--y: give one of the metrics: {', '.join(metrics) or 'none'}")
    done = [r for r in rows if r.get("status") == "done"]
    if any(not isinstance(r[x_param], float) for r in done):
        raise ValueError(f"--x {x_param}: the parameter's values are not numbers")
    others = [p for p in varying if p != x_param]  # fixed parameters: not a line each
    groups: dict[tuple, list[tuple[float, float]]] = {}
    for r in done:
        groups.setdefault(tuple(r[p] for p in others), []).append((r[x_param], r[y_metric]))
    fig, ax = plt.subplots(figsize=(7, 4.5))
    xs_all = [x for pts in groups.values() for x, _ in pts]
    for key, pts in groups.items():
        pts.sort()
        label = ", ".join(
            f"{p} = {v:g}" if isinstance(v, float) else f"{p} = {v}"
            for p, v in zip(others, key, strict=True)
        )
        ax.plot([p[0] for p in pts], [p[1] for p in pts], "o-", label=label or None)
    if xs_all and min(xs_all) > 0 and max(xs_all) / min(xs_all) > 10.0:
        ax.set_xscale("log")
    ax.set_xlabel(x_param)
    ax.set_ylabel(y_metric)
    ax.set_title(f"{y_metric} against {x_param} ({len(done)} of {len(rows)} variants done)")
    if others:
        ax.legend(fontsize="small")
    ax.grid(True, which="both", alpha=0.3)
    fig.tight_layout()
    out = output / f"{y_metric}_vs_{x_param}.png"
    fig.savefig(out, dpi=120)
    plt.close(fig)
    return out
