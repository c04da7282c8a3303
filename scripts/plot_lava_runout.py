"""Plot the run-out of the lava cases against time into docs/gallery/lava_runout.png.

Reads ``probes/front.csv`` (an ``extent`` probe along x: columns ``time``, ``min``,
``max``) of each run directory given, and draws the front (``max``) against time, one
line per run, labelled by the run directory's name. Usage, from the repository root:

    python scripts/plot_lava_runout.py runs/lava_runout_2d runs/lava_runout_2d_constant

``--out`` sets the PNG (default ``docs/gallery/lava_runout.png``).
"""

from __future__ import annotations

import argparse
import csv
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read_front(run_dir: Path) -> tuple[list[float], list[float]]:
    """(times, front positions) from RUN_DIR/probes/front.csv, rows without fluid left out."""
    times, fronts = [], []
    with open(run_dir / "probes" / "front.csv", newline="") as fh:
        for row in csv.DictReader(fh):
            x = float(row["max"])
            if x == x:  # NaN before any fluid exists
                times.append(float(row["time"]))
                fronts.append(x)
    return times, fronts


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("runs", nargs="+", type=Path, help="run directories")
    parser.add_argument("--out", type=Path, default=Path("docs/gallery/lava_runout.png"))
    args = parser.parse_args()
    fig, ax = plt.subplots(figsize=(6.4, 4.0), dpi=100)
    for run in args.runs:
        t, x = read_front(run)
        ax.plot(t, x, label=run.name)
    ax.set_xlabel("time [s]")
    ax.set_ylabel("front position x [m]")
    ax.set_title("Lava run-out")
    ax.grid(True, alpha=0.3)
    ax.legend()
    fig.tight_layout()
    args.out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(args.out)
    print(args.out)


if __name__ == "__main__":
    main()
