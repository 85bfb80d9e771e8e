#!/usr/bin/env python3
"""rtl_gen's critical path estimate against OpenSTA, per kernel.

    calibrate.py SUMMARY.json... > TABLE.md

For each hand-off summary (scripts/handoff.sh): rtl_gen's critical_path_ns
(its delay model, qor.json) and OpenSTA's register-to-register path on
osu018 (T - worst slack of the paths from register and macro clock pins
to register and macro data pins: clock to Q, logic, setup), the error
(estimate - STA) / STA, and one fitted scale for the model's delays: the
factor k minimizing the sum of squared relative errors of k x estimate,
k = sum(e/s) / sum((e/s)^2), with the errors after it.
"""
import json
import sys


def main():
    rows = []
    for path in sys.argv[1:]:
        s = json.load(open(path))
        est = (s.get("rtl_gen") or {}).get("critical_path_ns")
        g = (s.get("asic") or {}).get("groups", {}).get("reg2reg")
        if est is None or g is None:
            sys.exit(f"calibrate.py: {path}: no rtl_gen estimate or OpenSTA reg2reg path")
        rows.append((s["top"], s["clock_ns"], est, g["path_ns"]))
    if not rows:
        sys.exit("calibrate.py: no summaries")
    r = [e / t for _, _, e, t in rows]
    k = sum(r) / sum(x * x for x in r)
    print(f"| kernel | clock (ns) | rtl_gen estimate (ns) | OpenSTA reg2reg (ns) | error | error after x {k:.3f} |")
    print("|---|---|---|---|---|---|")
    for top, clk, est, sta in sorted(rows):
        print(f"| {top} | {clk:g} | {est:.2f} | {sta:.2f} | {100 * (est - sta) / sta:+.1f} % | "
              f"{100 * (k * est - sta) / sta:+.1f} % |")
    before = sum(abs(e - t) / t for _, _, e, t in rows) / len(rows)
    after = sum(abs(k * e - t) / t for _, _, e, t in rows) / len(rows)
    print(f"\nMean absolute error {100 * before:.1f} % before, {100 * after:.1f} % after scaling by k = {k:.3f} "
          f"({len(rows)} kernels).")


if __name__ == "__main__":
    main()
