#!/usr/bin/env python3
"""Switching activity of a Verilator run as OpenSTA commands.

    activity.py --top MODULE --cycles N --coverage COVERAGE.dat --out ACTIVITY.tcl --ports PORTS.json

Reads Verilator's toggle coverage (one count of value changes per bit of
every signal of the top module; `name[3]` is the net `name_3_` of the
netlist) and writes the mean toggles per clock cycle as OpenSTA's global
activity, the mean over the input ports' bits (but clk) as the input activity. The
Debian OpenSTA (2019-11) computes power from these two alone: its
`set_power_activity -pins` fails (it calls an undefined get_pins_error),
and activities set on pins through sta::set_power_pin_activity leave
report_power unchanged. Prints a JSON summary on stdout.
"""
import argparse
import json
import re
import sys


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--top", required=True)
    ap.add_argument("--cycles", type=int, required=True)
    ap.add_argument("--coverage", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--ports", required=True, help="ports.json of the top (ports.py)")
    args = ap.parse_args()
    if args.cycles <= 0:
        sys.exit("activity.py: --cycles must be positive")
    rates = {}
    for line in open(args.coverage):
        if not line.startswith("C '"):
            continue
        body, count = line[3:].rsplit("' ", 1)
        kv = dict(p.split("\x02", 1) for p in body.split("\x01") if "\x02" in p)
        if kv.get("page") != f"v_toggle/{args.top}" or kv.get("h") != f"{args.top}.{args.top}":
            continue
        m = re.fullmatch(r"(\w+)(?:\[(\d+)\])?", kv.get("o", ""))
        if not m:
            continue
        net = f"{m.group(1)}_{m.group(2)}_" if m.group(2) is not None else m.group(1)
        rates[net] = int(count) / args.cycles
    if not rates:
        sys.exit(f"activity.py: {args.coverage} has no toggle counts of module {args.top}")
    mean = sum(rates.values()) / len(rates)
    in_nets = set()
    for p in json.load(open(args.ports))["ports"]:
        if p["direction"] == "input" and p["name"] != "clk":
            w, n = p["width"], p["name"]
            in_nets |= {n} if w == 1 else {f"{n}_{i}_" for i in range(w)}
    inputs = [r for n, r in rates.items() if n in in_nets]
    mean_in = sum(inputs) / len(inputs) if inputs else mean
    with open(args.out, "w") as f:
        f.write(f"# Mean toggle rates per clock cycle of {len(rates)} bits over {args.cycles} cycles\n"
                f"# (Verilator toggle coverage of module {args.top}); input ports: {len(inputs)} bits.\n")
        f.write(f"set_power_activity -global -activity {mean:.6g} -duty 0.5\n")
        f.write(f"set_power_activity -input -activity {mean_in:.6g} -duty 0.5\n")
    json.dump({"bits": len(rates), "cycles": args.cycles, "mean_toggle_rate": mean, "input_bits": len(inputs),
               "mean_input_toggle_rate": mean_in,
               "max_toggle_rate": max(rates.values())}, sys.stdout)
    print()


if __name__ == "__main__":
    main()
