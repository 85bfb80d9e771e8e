#!/usr/bin/env python3
"""Markdown table comparing two sets of `navion run` results over presets and seeds.

Reads BEFORE/<preset>-<duration>s-seed<S>-<mode>/metrics.json and the same
names under AFTER (as written by scripts/vio_seeds.sh --out DIR: DIR/runs),
one mode (stereo by default), and prints per sequence the normalized error
(%), the rotation RMSE after the alignment (deg, ate_rot_rmse_deg) and the
mean 6-dof NEES of the keyframes (keyframe_diagnostics.nees_pose_mean),
before -> after, then the means per preset. A sequence missing on either
side is listed as missing, never left out silently.

  vio_seeds_compare.py BEFORE_RUNS AFTER_RUNS [--mode stereo|mono]
"""
import argparse
import json
import pathlib
import re
import statistics
import sys

PAT = re.compile(r"^(?P<preset>\w+)-(?P<dur>\d+)s-seed(?P<seed>\d+)-(?P<mode>stereo|mono)$")
ORDER = {"easy": 0, "medium": 1, "difficult": 2}


def load(runs: pathlib.Path, mode: str) -> dict:
    out = {}
    if not runs.is_dir():
        raise SystemExit(f"vio_seeds_compare.py: {runs}: not a directory")
    for d in sorted(runs.iterdir()):
        m = PAT.match(d.name)
        f = d / "metrics.json"
        if not m or m["mode"] != mode or not f.is_file():
            continue
        try:
            j = json.loads(f.read_text())
        except json.JSONDecodeError as e:
            raise SystemExit(f"vio_seeds_compare.py: {f}: not valid JSON ({e})")
        k = j.get("keyframe_diagnostics") or {}
        out[(m["preset"], int(m["dur"]), int(m["seed"]))] = (
            j.get("normalized_error_pct"),
            j.get("ate_rot_rmse_deg"),
            k.get("nees_pose_mean"),
        )
    return out


def fmt(x, digits):
    return "—" if x is None else f"{x:.{digits}f}"


def main() -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("before", type=pathlib.Path)
    ap.add_argument("after", type=pathlib.Path)
    ap.add_argument("--mode", default="stereo", choices=["stereo", "mono"])
    a = ap.parse_args()
    b, n = load(a.before, a.mode), load(a.after, a.mode)
    keys = sorted(set(b) | set(n), key=lambda k: (ORDER.get(k[0], 9), k[0], k[1], k[2]))
    if not keys:
        print("vio_seeds_compare.py: no runs found", file=sys.stderr)
        return 1
    digits = (3, 2, 1)
    print("| preset | seed | s | normalized error % | rotation RMSE deg | mean NEES (6-dof) |")
    print("|---|---|---|---|---|---|")
    for key in keys:
        cells = []
        for i in range(3):
            x = b[key][i] if key in b else None
            y = n[key][i] if key in n else None
            cells.append(f"{fmt(x, digits[i])} → {fmt(y, digits[i])}")
        print(f"| {key[0]} | {key[2]} | {key[1]} | " + " | ".join(cells) + " |")
    print()
    print("| preset | runs | normalized error % mean | rotation RMSE deg mean | mean NEES (6-dof) mean |")
    print("|---|---|---|---|---|")
    presets = sorted({k[0] for k in keys}, key=lambda p: (ORDER.get(p, 9), p))
    for p in presets:
        both = [k for k in keys if k[0] == p and k in b and k in n]
        cells = []
        for i in range(3):
            xs = [b[k][i] for k in both if b[k][i] is not None]
            ys = [n[k][i] for k in both if n[k][i] is not None]
            if xs and ys:
                cells.append(f"{statistics.mean(xs):.{digits[i]}f} → "
                             f"{statistics.mean(ys):.{digits[i]}f}")
            else:
                cells.append("—")
        print(f"| {p} | {len(both)} | " + " | ".join(cells) + " |")
    missing = [k for k in keys if k not in b or k not in n]
    for k in missing:
        side = "before" if k not in b else "after"
        print(f"\nmissing {side}: {k[0]} seed {k[2]} ({k[1]} s)", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
