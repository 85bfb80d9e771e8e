#!/usr/bin/env python3
"""Port list of an rtl_gen top as a table.

    ports.py --top MODULE --out DIR FILE.v

Reads the module header rtl_gen writes (one port a line: `input  wire [W-1:0]
name`) and names each port's protocol: the clock, the synchronous reset, the
start/done/idle handshake, the scalar arguments and return value, the
memory ports of the array arguments (<a>_addr, _ce, _we, _wdata, _be,
_rdata: address and enables in a cycle, read data the next cycle), and
stream ports (<s>_valid, _ready, _data). Writes ports.csv, ports.md and
ports.json in DIR. The NAVION_PROFILE debug port is not part of the list.
"""
import argparse
import csv
import json
import os
import re
import sys

PORT = re.compile(r"^\s*,?\s*(input|output)\s+(?:wire|reg)\s+(?:\[(\d+):0\]\s+)?(\w+)")
MEM_SUFFIX = {"_addr": "address", "_ce": "enable", "_we": "write enable", "_wdata": "write data",
              "_be": "byte enables", "_rdata": "read data (1 cycle after enable)", "_waddr": "write address"}
STREAM_SUFFIX = {"_valid": "valid", "_ready": "ready", "_data": "data"}


def fail(msg):
    print(f"ports.py: {msg}", file=sys.stderr)
    sys.exit(1)


def header(text, top, path):
    m = re.search(rf"^module\s+{top}\s*(?:#\([^;]*?\))?\s*\((.*?)^\);", text, re.M | re.S)
    if not m:
        fail(f"{path}: no module {top}")
    ports, skip = [], False
    for line in m.group(1).splitlines():
        if line.startswith("`ifdef NAVION_PROFILE"):
            skip = True
        elif line.startswith("`endif"):
            skip = False
        elif not skip:
            p = PORT.match(line)
            if p:
                ports.append((p.group(1), int(p.group(2)) + 1 if p.group(2) else 1, p.group(3)))
    if not ports:
        fail(f"{path}: module {top} has no ports rtl_gen's way (one a line)")
    return ports


def classify(ports):
    names = {n for _, _, n in ports}
    rows = []
    for d, w, n in ports:
        if n == "clk":
            proto, group = "clock (rising edge)", "clock"
        elif n == "rst":
            proto, group = "reset, synchronous, active high", "reset"
        elif n in ("start", "done", "idle"):
            proto = {"start": "pulse one cycle while idle to start a call",
                     "done": "high one cycle when the result is ready",
                     "idle": "high while waiting for start"}[n]
            group = "handshake"
        elif n == "return_value":
            proto, group = "return value, valid with done", "scalar"
        else:
            suffix = next((s for s in MEM_SUFFIX if n.endswith(s) and n[: -len(s)] + "_ce" in names), None)
            ssuf = next((s for s in STREAM_SUFFIX if n.endswith(s) and n[: -len(s)] + "_valid" in names), None)
            if suffix:
                proto, group = f"memory port '{n[: -len(suffix)]}': {MEM_SUFFIX[suffix]}", "memory"
            elif ssuf:
                proto, group = f"stream '{n[: -len(ssuf)]}': {STREAM_SUFFIX[ssuf]}", "stream"
            elif d == "input":
                proto, group = "scalar argument, sampled at start", "scalar"
            else:
                proto, group = "scalar output", "scalar"
        rows.append({"name": n, "direction": d, "width": w, "group": group, "protocol": proto})
    return rows


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--top", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("file")
    args = ap.parse_args()
    if not os.path.isfile(args.file):
        fail(f"Verilog file {args.file} not found")
    rows = classify(header(open(args.file).read(), args.top, args.file))
    fields = ["name", "direction", "width", "group", "protocol"]
    with open(os.path.join(args.out, "ports.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=fields)
        w.writeheader()
        w.writerows(rows)
    with open(os.path.join(args.out, "ports.md"), "w") as f:
        f.write("| " + " | ".join(fields) + " |\n|" + "---|" * len(fields) + "\n")
        for r in rows:
            f.write("| " + " | ".join(str(r[k]) for k in fields) + " |\n")
    with open(os.path.join(args.out, "ports.json"), "w") as f:
        json.dump({"top": args.top, "ports": rows}, f, indent=1)


if __name__ == "__main__":
    main()
