#!/usr/bin/env python
"""Compare moored platforms: surge, heave, pitch and line tension of several runs.

usage: python scripts/compare_moorings.py OUT.png RUN_DIR[=LABEL] [RUN_DIR[=LABEL] ...]
                                          [--body platform] [--line tendon_1,cable_1]

For the seed's comparison of a tension-leg platform with a taut-spread mooring
(cases/oil_rig_tlp_3d.yaml, cases/oil_rig_tsm_3d.yaml): each run's ``body`` probe
(default ``platform``) gives the surge x - x(0), heave z - z(0) and pitch (the rotation
about y, degrees); the first mooring probe of each run named in ``--line`` gives the
fairlead tension [MN]. Prints the amplitudes (half the range over the last half of the
run) as a table and writes the four panels to OUT.png.
"""

from __future__ import annotations

import argparse
import math
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def read_probe(path: Path) -> dict[str, np.ndarray]:
    data = np.genfromtxt(path, delimiter=",", names=True)
    return {name: np.atleast_1d(data[name]) for name in data.dtype.names}


def series(run: Path, body: str, lines: list[str]) -> dict[str, tuple[np.ndarray, np.ndarray]]:
    """Time series of one run: surge, heave, pitch [m, m, degrees] and tension [MN]."""
    b = read_probe(run / "probes" / f"{body}.csv")
    t = b["time"]
    vertical = "position_z" if "position_z" in b else "position_y"
    pitch = b["pitch"] if "pitch" in b else b["angle"]
    out = {
        "surge [m]": (t, b["position_x"] - b["position_x"][0]),
        "heave [m]": (t, b[vertical] - b[vertical][0]),
        "pitch [degrees]": (t, np.degrees(pitch)),
    }
    for name in lines:
        path = run / "probes" / f"{name}.csv"
        if path.is_file():
            m = read_probe(path)
            out[f"fairlead tension [MN] ({name})"] = (m["time"], m["fairlead_tension"] / 1e6)
            break
    return out


def amplitude(t: np.ndarray, y: np.ndarray) -> float:
    """Half the range of ``y`` over the last half of the series."""
    late = t >= 0.5 * t[-1]
    return 0.5 * float(np.ptp(y[late])) if late.any() else math.nan


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("out", type=Path)
    parser.add_argument("runs", nargs="+")
    parser.add_argument("--body", default="platform")
    parser.add_argument("--line", default="tendon_1,cable_1")
    args = parser.parse_args(argv)
    lines = args.line.split(",")
    runs = []
    for item in args.runs:
        path, _, label = item.partition("=")
        runs.append((Path(path), label or Path(path).name))
    fig, axes = plt.subplots(4, 1, figsize=(8, 10), sharex=True)
    heads = ("surge", "heave", "pitch", "tension")
    print(f"{'run':24s} " + " ".join(f"{k:>10s}" for k in heads))
    for run, label in runs:
        data = series(run, args.body, lines)
        amps = []
        for ax, (name, (t, y)) in zip(axes, data.items(), strict=False):
            ax.plot(t, y, label=label)
            ax.set_ylabel(name.split(" (")[0])
            amps.append(amplitude(t, y))
        print(f"{label:24s} " + " ".join(f"{a:10.4g}" for a in amps))
    axes[-1].set_xlabel("t [s]")
    for ax in axes:
        ax.legend(fontsize=8)
        ax.grid(alpha=0.3)
    fig.suptitle("moored platform: surge, heave, pitch and fairlead tension")
    fig.tight_layout()
    fig.savefig(args.out, dpi=110)
    print(f"wrote {args.out}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
