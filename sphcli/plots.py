"""PNG output with matplotlib (Agg): probe time series and frame pictures."""

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from sphcli.io.frames import list_frames, read_frame  # noqa: E402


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


def render_frames(run_dir: Path, dim: int, field: str, times: list[float] | None) -> list[Path]:
    """Scatter pictures of ``field``: 2D in the plane, 3D projected on x-z."""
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
                f"{', '.join(sorted(k for k in arrays if k != 'x'))}"
            )
        values = arrays[field]
        if values.ndim == 2:
            values = np.linalg.norm(values, axis=1)
        x = arrays["x"]
        ix, iy = (0, 1) if dim == 2 else (0, 2)
        fluid = arrays["kind"] == 0
        fig, ax = plt.subplots(figsize=(7, 5))
        ax.scatter(x[~fluid, ix], x[~fluid, iy], s=1, c="0.6")
        sc = ax.scatter(x[fluid, ix], x[fluid, iy], s=2, c=values[fluid], cmap="viridis")
        fig.colorbar(sc, ax=ax, label=field)
        ax.set_aspect("equal")
        ax.set_title(f"{field} at t = {t:.4g} s")
        fig.tight_layout()
        out = out_dir / f"{field}_{path.stem}.png"
        fig.savefig(out, dpi=120)
        plt.close(fig)
        paths.append(out)
    return paths
