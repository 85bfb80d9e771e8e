#!/usr/bin/env python3
"""One markdown row per run of scripts/attribution.sh: NAME=RUN_DIR arguments,
each run's metrics.json read for the normalized error (SE(3) aligned), the
rotation RMSE of the aligned keyframes (ate_rot_rmse_deg), the rotation RMSE
in the initialization keyframe's gauge (keyframes.csv rot_err_init_deg), the mean 6-dof
and rotation NEES of keyframes.csv (metrics.json keyframe_diagnostics) and
the gyro bias error at the last keyframe."""
import json
import math
import os
import sys


def fmt(x, digits):
    if x is None or (isinstance(x, float) and not math.isfinite(x)):
        return "—"
    return f"{x:.{digits}f}"


def main(args):
    if not args:
        sys.exit("usage: attribution_table.py NAME=RUN_DIR...")
    print("| run | normalized error % | rotation RMSE deg | rotation RMSE, initialization "
          "gauge, deg | mean NEES (6-dof) | mean NEES (rotation) | final gyro bias error mrad/s |")
    print("|---|---|---|---|---|---|---|")
    for a in args:
        name, _, run = a.partition("=")
        path = os.path.join(run, "metrics.json")
        try:
            with open(path) as f:
                m = json.load(f)
        except (OSError, ValueError) as e:
            sys.exit(f"attribution_table.py: {path}: {e}")
        k = m.get("keyframe_diagnostics", {})
        gyro = k.get("final_gyro_bias_error")
        print(f"| {name} | {fmt(m.get('normalized_error_pct'), 3)} | "
              f"{fmt(m.get('ate_rot_rmse_deg'), 2)} | {fmt(k.get('rot_err_init_rmse_deg'), 2)} | "
              f"{fmt(k.get('nees_pose_mean'), 1)} | "
              f"{fmt(k.get('nees_rot_mean'), 1)} | "
              f"{fmt(None if gyro is None else 1000 * gyro, 2)} |")


if __name__ == "__main__":
    main(sys.argv[1:])
