#!/usr/bin/env python3
"""Figures of a hand-off folder: summary.json and README.md.

    report.py --dir DIR --top MODULE --clock-ns NS --liberty LIB [--access-ns NS] [--io-delay FRAC]

Parses the reports handoff.sh wrote in DIR/reports (Yosys stat of the osu018
and the xc7 synthesis, OpenSTA timing and power, the activity run) and the
tables of DIR (ports, memories). A report that is present but does not parse
is an error naming the file; a step left out (--skip) has no section.

Rules stated in the README:
  NAND2 eq.  = cell area / area of NAND2X1 of the liberty (memories excluded);
  fmax       = 1 / (T - worst slack), I/O delays as in the SDC;
  energy     = OpenSTA total power x cycles x T; per call with the cycles of
               the activity run when it reached done, else rtl_gen's
               scheduled cycles (qor.json);
  65 nm, 1 V = P x (65 / 180) x (1.0 / 1.8)^2 at the same clock: switched
               capacitance with the feature size, dynamic power with V^2.
"""
import argparse
import json
import os
import re
import sys

DEVICES = [  # name, LUT, FF, DSP48E1, RAMB36E1 (7-series data sheet DS180)
    ("xc7a35t", 20800, 41600, 90, 50),
    ("xc7a100t", 63400, 126800, 240, 135),
    ("xc7a200t", 134600, 269200, 740, 365),
    ("xc7k325t", 203800, 407600, 840, 445),
    ("xc7k480t", 298600, 597200, 1920, 755),
    ("xc7vx690t", 433200, 866400, 3600, 1470),
]
SCALE_65NM = (65.0 / 180.0) * (1.0 / 1.8) ** 2


def fail(msg):
    print(f"report.py: {msg}", file=sys.stderr)
    sys.exit(1)


def read(path):
    with open(path) as f:
        return f.read()


def yosys_modules(text, path):
    """{module: {cell: count}} and {module: chip area} of a Yosys stat report."""
    cells, areas = {}, {}
    for sec in re.split(r"^=== ", text, flags=re.M)[1:]:
        name = sec.split(" ===", 1)[0].strip()
        if name == "design hierarchy":
            m = re.search(r"Chip area for top module '\\?([^']+)': ([0-9.]+)", sec)
            if m:
                areas["<total>"] = float(m.group(2))
            c = {}
            for cell, n in re.findall(r"^\s+(\S+)\s+(\d+)$", sec.split("Number of cells:", 1)[-1], re.M):
                c[cell] = int(n)
            cells["<total>"] = c
            continue
        name = name.lstrip("\\")
        c = {}
        body = sec.split("Number of cells:", 1)
        if len(body) == 2:
            for cell, n in re.findall(r"^\s+(\S+)\s+(\d+)$", body[1], re.M):
                c[cell.lstrip("\\")] = int(n)
        cells[name] = c
        m = re.search(r"Chip area for module '\\?[^']+': ([0-9.]+)", sec)
        if m:
            areas[name] = float(m.group(1))
    if not cells:
        fail(f"{path}: no module statistics")
    return cells, areas


def fpga_counts(c):
    lut = sum(n for k, n in c.items() if re.fullmatch(r"LUT\d", k))
    lutram = sum(n for k, n in c.items() if k.startswith("RAM") and not k.startswith("RAMB"))
    ff = sum(n for k, n in c.items() if re.fullmatch(r"FD[CPRS]E(_1)?|FD[CPRS]|LD[CP]E?", k))
    dsp = sum(n for k, n in c.items() if k.startswith("DSP48"))
    b36 = sum(n for k, n in c.items() if k.startswith("RAMB36"))
    b18 = sum(n for k, n in c.items() if k.startswith("RAMB18"))
    return {"lut": lut, "lutram": lutram, "ff": ff, "dsp": dsp, "bram36": b36, "bram18": b18,
            "bram36_eq": b36 + b18 / 2}


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--dir", required=True)
    ap.add_argument("--top", required=True)
    ap.add_argument("--clock-ns", type=float, required=True)
    ap.add_argument("--liberty", required=True)
    ap.add_argument("--access-ns", type=float, default=2.0)
    ap.add_argument("--io-delay", type=float, default=0.2)
    args = ap.parse_args()
    d, top, T = args.dir, args.top, args.clock_ns
    rep = os.path.join(d, "reports")
    s = {"top": top, "clock_ns": T, "clock_mhz": round(1000 / T, 3)}
    ports = json.load(open(os.path.join(d, "ports.json")))["ports"]
    mems = json.load(open(os.path.join(d, "memories.json")))["memories"]
    s["ports"] = len(ports)
    macro_bits = sum(m["bits"] for m in mems if m["kind"] != "fifo")
    s["memory"] = {"macro_instances": sum(1 for m in mems if m["kind"] != "fifo"),
                   "distinct_macros": len({m["macro"] for m in mems if m["kind"] != "fifo"}),
                   "bits": macro_bits, "kB": round(macro_bits / 8192, 3),
                   "fifo_bits": sum(m["bits"] for m in mems if m["kind"] == "fifo")}
    qor_path = os.path.join(rep, "rtl_gen.qor.json")
    qor = json.load(open(qor_path)) if os.path.exists(qor_path) else None
    if qor:
        s["rtl_gen"] = {"critical_path_ns": qor.get("critical_path_ns"),
                        "scheduled_cycles": (qor.get("latency") or {}).get("scheduled_cycles"),
                        "memory_bits": qor.get("memory_bits")}

    lib = read(args.liberty)
    m = re.search(r"cell\s*\(NAND2X1\)\s*\{[^}]*?area\s*:\s*([0-9.]+)", lib, re.S)
    if not m:
        fail(f"{args.liberty}: no NAND2X1 area")
    nand2 = float(m.group(1))

    names = {}
    tsv = os.path.join(rep, "module_names.tsv")
    if os.path.exists(tsv):
        for line in read(tsv).splitlines():
            old, new = line.split("\t")
            names[old] = new
    area_path = os.path.join(rep, "asic_area.txt")
    if os.path.exists(area_path):
        cells, areas = yosys_modules(read(area_path), area_path)
        macro_names = {m["macro"] for m in mems if m["kind"] != "fifo"}
        mods = {}
        for mod, c in cells.items():
            if mod == "<total>" or mod in macro_names:
                continue
            n = names.get(mod, mod)
            ffs = sum(v for k, v in c.items() if k.startswith("DFF") or k.startswith("LATCH"))
            mods[n] = {"area": areas.get(mod, 0.0), "nand2_eq": round(areas.get(mod, 0.0) / nand2, 1),
                       "flip_flops": ffs, "cells": sum(v for k, v in c.items() if k not in cells),
                       "instances": {names.get(k, k): v for k, v in c.items() if k in cells and k != mod}}
        total = areas.get("<total>", areas.get(top))
        if total is None:
            fail(f"{area_path}: no chip area of {top}")
        s["asic"] = {"liberty": args.liberty, "nand2_area": nand2, "area": total,
                     "nand2_eq": round(total / nand2, 1), "modules": mods}
        timing = read(os.path.join(rep, "timing.rpt"))
        m = re.search(r"^navion worst_slack (\S+)", timing, re.M)
        if not m:
            fail(f"{rep}/timing.rpt: no worst slack")
        slack = float(m.group(1))
        sp = re.search(r"^Startpoint: (.*)$", timing, re.M)
        ep = re.search(r"^Endpoint: (.*)$", timing, re.M)
        arr = re.search(r"^\s*(-?[0-9.]+)\s+data arrival time", timing, re.M)
        if not (sp and ep and arr):
            fail(f"{rep}/timing.rpt: no critical path report")
        s["asic"].update({"worst_slack_ns": round(slack, 4), "met": slack >= 0,
                          "critical_path_ns": round(T - slack, 4), "fmax_mhz": round(1000 / (T - slack), 2),
                          "critical_startpoint": sp.group(1).strip(), "critical_endpoint": ep.group(1).strip(),
                          "data_arrival_ns": float(arr.group(1))})
        groups = {}
        for g, body in re.findall(r"^navion_group (\w+)\n(.*?)(?=^navion_group )", timing, re.M | re.S):
            m = re.search(r"^-{10,}\n(?:[ \t]*\n)*\S.*?\s(-?[0-9.]+)[ \t]*$", body, re.M)
            if m:
                groups[g] = {"worst_slack_ns": float(m.group(1)), "path_ns": round(T - float(m.group(1)), 4)}
        s["asic"]["groups"] = groups
        for mod, val in re.findall(r"^navion module_slack (\S+) (\S+)", timing, re.M):
            if mod in s["asic"]["modules"] and val != "none":
                ms = float(val)
                s["asic"]["modules"][mod].update({"worst_slack_ns": round(ms, 4),
                                                  "fmax_mhz": round(1000 / (T - ms), 2)})
        power_path = os.path.join(rep, "power.rpt")
        if os.path.exists(power_path):
            p = read(power_path)
            m = re.search(r"^Total\s+(\S+)\s+(\S+)\s+(\S+)\s+(\S+)", p, re.M)
            if not m:
                fail(f"{power_path}: no Total line of report_power")
            internal, switching, leakage, tot = (float(x) for x in m.groups())
            run = read(os.path.join(rep, "activity_run.txt")).split()
            ran, done = int(run[1]), run[3] == "1"
            act = json.load(open(os.path.join(rep, "activity.json")))
            call_cycles = ran if done else (s.get("rtl_gen") or {}).get("scheduled_cycles")
            mw = tot * 1e3
            s["power"] = {"mW": round(mw, 4), "internal_mW": round(internal * 1e3, 4),
                          "switching_mW": round(switching * 1e3, 4), "leakage_mW": round(leakage * 1e3, 6),
                          "activity_cycles": ran, "activity_done": done,
                          "activity_bits": act["bits"], "mean_toggle_rate": round(act["mean_toggle_rate"], 5),
                          "mean_input_toggle_rate": round(act["mean_input_toggle_rate"], 5),
                          "energy_per_cycle_pJ": round(tot * T * 1e-9 * 1e12, 4),
                          "call_cycles": call_cycles,
                          "call_cycles_from": "activity run" if done else "rtl_gen scheduled cycles",
                          "energy_per_call_uJ": round(tot * T * 1e-9 * call_cycles * 1e6, 4) if call_cycles else None,
                          "mW_65nm_1V": round(mw * SCALE_65NM, 4), "scale_65nm_1V": round(SCALE_65NM, 5)}
    fpga_path = os.path.join(rep, "fpga_stat.txt")
    if os.path.exists(fpga_path):
        cells, _ = yosys_modules(read(fpga_path), fpga_path)
        total = fpga_counts(cells.get("<total>", cells.get(top, {})))
        mods = {}
        for k, v in cells.items():
            if k == "<total>":
                continue
            mods[names.get(k, k)] = {**fpga_counts(v), "instances": {names.get(c, c): n for c, n in v.items()
                                                                      if c in cells and c != k}}
        fits = [dev for dev, lut, ff, dsp, bram in DEVICES
                if total["lut"] + total["lutram"] <= lut and total["ff"] <= ff and total["dsp"] <= dsp
                and total["bram36_eq"] <= bram]
        s["fpga"] = {"family": "xc7", **total, "smallest_device": fits[0] if fits else None, "modules": mods}
    with open(os.path.join(d, "summary.json"), "w") as f:
        json.dump(s, f, indent=1)
    with open(os.path.join(d, "README.md"), "w") as f:
        f.write(readme(s, d, args))
    json.dump(s, sys.stdout)


def table(rows, cols):
    out = "| " + " | ".join(cols) + " |\n|" + "---|" * len(cols) + "\n"
    for r in rows:
        out += "| " + " | ".join("" if v is None else str(v) for v in r) + " |\n"
    return out


def readme(s, d, args):
    top, T = s["top"], s["clock_ns"]
    o = [f"# Hand-off of `{top}`\n",
         f"Generated by `scripts/handoff.sh`. Clock {T} ns ({s['clock_mhz']} MHz), osu018 standard cells "
         "(Yosys, OpenSTA), Xilinx 7-series (Yosys `synth_xilinx`).\n",
         "## Contents\n",
         "| path | what |\n|---|---|\n"
         "| `files.f` | file list (macro models first, then the RTL) |\n"
         f"| `rtl/` | the top `{top}` and every module it instantiates; memories are macro instances |\n"
         "| `macros/` | behavioural model of each memory macro (`.v`, ROM contents `.hex`), `blackbox.v`, "
         "`macros.lib` (timing views) |\n"
         "| `ports.md`, `ports.csv` | the top's ports: direction, width, protocol |\n"
         f"| `{top}.sdc` | clock, input/output delays, reset |\n"
         "| `memories.md`, `memories.csv` | every memory for the memory compiler |\n"
         f"| `netlist/{top}.v` | osu018 gate netlist, hierarchical |\n"
         "| `reports/` | Yosys and OpenSTA scripts and logs (`timing.rpt`, `power.rpt`, `asic_area.txt`, "
         "`fpga_stat.txt`) |\n"
         "| `summary.json` | the figures below |\n"]
    o.append("## Interface\n")
    o.append("Protocol: hold `rst` high for two cycles; pulse `start` while `idle`; `done` is high one cycle when "
             "the call has finished. Memory ports drive address and enables in a cycle and expect read data the "
             "next cycle (a synchronous RAM outside). Full table: `ports.md`.\n")
    mem = s["memory"]
    o.append("## Memories\n")
    o.append(f"{mem['macro_instances']} macro instances of {mem['distinct_macros']} distinct macros, "
             f"{mem['bits']} bits ({mem['kB']} kB); all synchronous, read latency 1 cycle. Stream FIFOs in "
             f"flip-flops: {mem['fifo_bits']} bits. Their timing view (`macros/macros.lib`) assumes "
             f"{args.access_ns} ns clock to read data and 0.5 ns setup until the memory compiler's views replace "
             "it; their area and power are the memory compiler's and are not in the figures below. "
             "Table: `memories.md`.\n")
    if "asic" in s:
        a = s["asic"]
        o.append("## ASIC (osu018)\n")
        o.append(table([["worst slack (ns)", a["worst_slack_ns"]], ["timing met", "yes" if a["met"] else "no"],
                        ["critical path T - slack (ns)", a["critical_path_ns"]], ["fmax (MHz)", a["fmax_mhz"]],
                        ["critical path", f"{a['critical_startpoint']} -> {a['critical_endpoint']}"],
                        ["area (um^2, logic)", a["area"]], ["NAND2 eq.", a["nand2_eq"]]]
                       + [[f"{g}: T - worst slack (ns)", v["path_ns"]] for g, v in a["groups"].items()]
                       + ([["rtl_gen critical path estimate (ns)", s["rtl_gen"]["critical_path_ns"]]]
                          if "rtl_gen" in s else []), ["figure", "value"]))
        o.append(f"\nInputs and outputs constrained at {args.io_delay} of the period; ideal clock, no wire "
                 "load or placement; ABC mapped, buffered and sized each module for the period. "
                 "fmax = 1 / (T - worst slack). NAND2 eq. = area / NAND2X1 area "
                 f"({s['asic']['nand2_area']} um^2).\n")
        o.append("\nPer module (each synthesized once; timed on its own with the same clock, its ports "
                 "unconstrained; the top's row is the top's own logic, the figures above include its "
                 "instances):\n\n")
        o.append(table([[m, v["nand2_eq"], v["flip_flops"], v.get("worst_slack_ns"), v.get("fmax_mhz"),
                         ", ".join(f"{n} x {k}" for k, n in sorted(v["instances"].items()))]
                        for m, v in sorted(s["asic"]["modules"].items())],
                       ["module", "NAND2 eq. (own cells)", "flip-flops (own)", "worst slack (ns)", "fmax (MHz)",
                        "instances"]))
    if "power" in s:
        p = s["power"]
        o.append("\n## Power (OpenSTA `report_power`, osu018 at 1.8 V)\n")
        o.append(table([["total (mW)", p["mW"]], ["internal / switching / leakage (mW)",
                        f"{p['internal_mW']} / {p['switching_mW']} / {p['leakage_mW']}"],
                        ["energy per cycle (pJ)", p["energy_per_cycle_pJ"]],
                        [f"energy per call (uJ, {p['call_cycles']} cycles, {p['call_cycles_from']})",
                         p["energy_per_call_uJ"]],
                        ["scaled to 65 nm, 1 V (mW)", p["mW_65nm_1V"]]], ["figure", "value"]))
        o.append(f"\nActivity: Verilator toggle counts of {p['activity_bits']} bits of the top over "
                 f"{p['activity_cycles']} cycles ({'the whole call' if p['activity_done'] else 'the cycle limit'}): "
                 f"mean {p['mean_toggle_rate']} toggles per cycle, the global activity of the nets; the input ports' "
                 f"mean {p['mean_input_toggle_rate']}, their activity. This OpenSTA (Debian 2019-11) reads neither "
                 "VCD nor SAIF and its power uses the global and input activities only (per-pin activities leave "
                 "report_power unchanged). The run's memory ports return the words written, else the `--mem` "
                 "data, else pseudo-random words; scalar arguments from `--scalar` (0 otherwise). "
                 f"Scaling to 65 nm at 1 V: P x (65/180) x (1.0/1.8)^2 = P x {p['scale_65nm_1V']} at the same "
                 "clock (switched capacitance with feature size, dynamic power with V^2). Macros excluded.\n")
    if "fpga" in s:
        f = s["fpga"]
        o.append("\n## FPGA (Xilinx 7-series, Yosys `synth_xilinx`)\n")
        o.append(table([[k, f[k]] for k in ("lut", "lutram", "ff", "dsp", "bram36", "bram18")]
                       + [["smallest device that fits", f["smallest_device"] or "none of the list"]],
                       ["resource", "count"]))
        o.append("\nDevices tried, smallest first: " + ", ".join(dv[0] for dv in DEVICES) +
                 " (LUT + LUTRAM, FF, DSP48E1, RAMB36 with RAMB18 as half).\n\nPer module:\n\n")
        o.append(table([[m, v["lut"], v["lutram"], v["ff"], v["dsp"], v["bram36"], v["bram18"]]
                        for m, v in sorted(f["modules"].items())],
                       ["module", "LUT", "LUTRAM", "FF", "DSP", "RAMB36", "RAMB18"]))
    return "\n".join(o)


if __name__ == "__main__":
    main()
