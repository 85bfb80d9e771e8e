#!/usr/bin/python3
"""Plots of a run's keyframes.csv (navion run): rotation error over time
(after the run's alignment and in the initialization keyframe's gauge), the
gyro and accel bias estimates against the true biases, and the NEES.

    /usr/bin/python3 scripts/plot_attribution.py RUN [NAME=RUN ...] -o FILE.png

RUN is a run folder (holding keyframes.csv) or the CSV itself. With several
runs, the rotation errors and NEES of all are overlaid; the biases are the
first run's.
"""
import argparse
import csv
import os
import sys
import tempfile

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

AXES = "xyz"


def load(path):
    csv_path = os.path.join(path, "keyframes.csv") if os.path.isdir(path) else path
    try:
        with open(csv_path, newline="") as f:
            rows = list(csv.DictReader(f))
    except OSError as e:
        sys.exit(f"plot_attribution.py: {csv_path}: {e}")
    if not rows:
        sys.exit(f"plot_attribution.py: {csv_path}: no keyframes")
    cols = {}
    for name in rows[0]:
        try:
            cols[name] = [float(r[name]) for r in rows]
        except (TypeError, ValueError):
            sys.exit(f"plot_attribution.py: {csv_path}: column {name} is not numeric")
    for need in ["t_s", "rot_err_deg", "rot_err_init_deg", "nees_pose", "nees_rot"] + [
            f"{b}_{a}" for b in ("bg", "ba", "bg_true", "ba_true") for a in AXES]:
        if need not in cols:
            sys.exit(f"plot_attribution.py: {csv_path}: no column {need}")
    return cols


def main():
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("runs", nargs="+", help="RUN or NAME=RUN")
    ap.add_argument("-o", "--out", required=True, help="PNG file to write")
    a = ap.parse_args()
    runs = []
    for r in a.runs:
        name, sep, path = r.partition("=")
        if not sep:
            name, path = os.path.basename(os.path.normpath(r)), r
        runs.append((name, load(path)))

    fig, ax = plt.subplots(4, 1, figsize=(10, 13), sharex=True)
    for name, c in runs:
        (line,) = ax[0].plot(c["t_s"], c["rot_err_deg"], label=f"{name} (run's alignment)")
        ax[0].plot(c["t_s"], c["rot_err_init_deg"], "--", color=line.get_color(),
                   label=f"{name} (initialization gauge)")
        ax[3].semilogy(c["t_s"], c["nees_pose"], color=line.get_color(), label=f"{name} 6-dof")
        ax[3].semilogy(c["t_s"], c["nees_rot"], ":", color=line.get_color(),
                       label=f"{name} rotation")
    ax[0].set_ylabel("rotation error [deg]")
    ax[0].legend(fontsize=8)
    name, c = runs[0]
    for k, a_ in enumerate(AXES):
        color = f"C{k}"
        ax[1].plot(c["t_s"], [1e3 * v for v in c[f"bg_{a_}"]], color=color, label=f"b_g {a_}")
        ax[1].plot(c["t_s"], [1e3 * v for v in c[f"bg_true_{a_}"]], "--", color=color,
                   label=f"true {a_}")
        ax[2].plot(c["t_s"], c[f"ba_{a_}"], color=color, label=f"b_a {a_}")
        ax[2].plot(c["t_s"], c[f"ba_true_{a_}"], "--", color=color, label=f"true {a_}")
    ax[1].set_ylabel(f"gyro bias [mrad/s] ({name})")
    ax[2].set_ylabel(f"accel bias [m/s²] ({name})")
    ax[1].legend(fontsize=8, ncol=3)
    ax[2].legend(fontsize=8, ncol=3)
    ax[3].axhline(6, color="k", lw=0.8, label="6 (consistent 6-dof)")
    ax[3].axhline(3, color="gray", lw=0.8, label="3 (consistent rotation)")
    ax[3].set_ylim(bottom=1e-2)
    ax[3].set_ylabel("NEES")
    ax[3].set_xlabel("time from the first frame [s]")
    ax[3].legend(fontsize=8)
    for x in ax:
        x.grid(alpha=0.3)
    fig.tight_layout()
    # Written atomically: a temporary file in the same folder, then renamed.
    out_dir = os.path.dirname(os.path.abspath(a.out))
    fd, tmp = tempfile.mkstemp(suffix=".png", dir=out_dir)
    os.close(fd)
    try:
        fig.savefig(tmp, dpi=90)
        umask = os.umask(0)
        os.umask(umask)
        os.chmod(tmp, 0o666 & ~umask)  # mkstemp's file is private
        os.replace(tmp, a.out)
    except Exception:
        if os.path.exists(tmp):
            os.remove(tmp)
        raise
    print(f"plot_attribution.py: wrote {a.out}")


if __name__ == "__main__":
    main()
