#!/usr/bin/env python3
"""Error against cycles per sequence of a `navion sweep` (results.csv): every
finished run a point, the Pareto front (no other run has both fewer cycles
per frame and a lower normalized error) marked and labelled. One PNG per
sequence, written atomically:

    python3 scripts/sweep_pareto.py OUT/results.csv --out-dir docs/figures [--prefix pareto_]
"""
import argparse
import csv
import os
import sys
import tempfile

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

FIXED = {"sequence", "point", "status", "normalized_error_pct", "ate_rmse_m",
         "rpe_trans_mean_pct", "rpe_rot_mean_deg", "keyframes", "frames",
         "cycles_per_frame", "cycles_per_keyframe", "error"}


def pareto(points):
    """The runs no other run beats on both cost and error, by cost."""
    front, best = [], float("inf")
    for p in sorted(points, key=lambda p: (p["cost"], p["err"])):
        if p["err"] < best:
            front.append(p)
            best = p["err"]
    return front


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("results")
    ap.add_argument("--out-dir", required=True)
    ap.add_argument("--prefix", default="pareto_")
    a = ap.parse_args()
    with open(a.results, newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        sys.exit(f"{a.results}: no runs")
    keys = [k for k in rows[0] if k not in FIXED]
    by_seq = {}
    skipped = 0
    for r in rows:
        if r["status"] != "complete" or not r["cycles_per_frame"] or not r["normalized_error_pct"]:
            skipped += 1
            continue
        label = " ".join(f"{k.split('.')[-1]}={r[k]}" for k in keys if r[k])
        by_seq.setdefault(r["sequence"], []).append(
            {"cost": float(r["cycles_per_frame"]) / 1e6,
             "err": float(r["normalized_error_pct"]), "label": label})
    os.makedirs(a.out_dir, exist_ok=True)
    for seq, pts in sorted(by_seq.items()):
        front = pareto(pts)
        fig, ax = plt.subplots(figsize=(7, 4.5))
        ax.scatter([p["cost"] for p in pts], [p["err"] for p in pts], s=14, color="0.6",
                   label=f"{len(pts)} runs")
        ax.plot([p["cost"] for p in front], [p["err"] for p in front], "o-", color="tab:red",
                ms=5, label="Pareto front")
        for p in front:
            ax.annotate(p["label"], (p["cost"], p["err"]), fontsize=6, xytext=(3, 3),
                        textcoords="offset points")
        ax.set_xlabel("VFE cycles per frame, cycle model [M]")
        ax.set_ylabel("normalized error [%]")
        ax.set_title(seq)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
        fig.tight_layout()
        path = os.path.join(a.out_dir, f"{a.prefix}{seq}.png")
        fd, tmp = tempfile.mkstemp(dir=a.out_dir, suffix=".png")
        os.close(fd)
        try:
            fig.savefig(tmp, dpi=110)
            os.chmod(tmp, 0o644)
            os.replace(tmp, path)
        finally:
            if os.path.exists(tmp):
                os.remove(tmp)
        plt.close(fig)
        print(f"{path}: {len(pts)} runs, {len(front)} on the front")
    if skipped:
        print(f"({skipped} runs without error or cycles left out)")


if __name__ == "__main__":
    main()
