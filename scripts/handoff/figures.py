#!/usr/bin/env python3
"""One table of the figures of several hand-off folders.

    figures.py SUMMARY.json... > TABLE.md

A row per summary.json of scripts/handoff.sh: clock, worst slack, fmax,
NAND2 eq., memory kB, power (osu018 and scaled to 65 nm, 1 V), energy per
call, FPGA resources and the smallest device; a blank cell where the step
was skipped.
"""
import json
import sys


def main():
    if len(sys.argv) < 2:
        sys.exit("figures.py: no summaries")
    cols = ["top", "clock (ns)", "slack (ns)", "fmax (MHz)", "NAND2 eq.", "memory (kB)", "mW", "mW 65 nm 1 V",
            "uJ per call", "LUT", "LUTRAM", "FF", "DSP", "RAMB36 eq.", "device"]
    print("| " + " | ".join(cols) + " |\n|" + "---|" * len(cols))
    for path in sys.argv[1:]:
        s = json.load(open(path))
        a, p, f = s.get("asic", {}), s.get("power", {}), s.get("fpga", {})
        row = [s["top"], s["clock_ns"], a.get("worst_slack_ns"), a.get("fmax_mhz"), a.get("nand2_eq"),
               s["memory"]["kB"], p.get("mW"), p.get("mW_65nm_1V"), p.get("energy_per_call_uJ"), f.get("lut"),
               f.get("lutram"), f.get("ff"), f.get("dsp"), f.get("bram36_eq"), f.get("smallest_device")]
        print("| " + " | ".join("" if v is None else str(v) for v in row) + " |")


if __name__ == "__main__":
    main()
