#!/usr/bin/env python3
"""Memories of rtl_gen's Verilog as macro black boxes.

    memories.py --out DIR FILE.v...

rtl_gen writes every on-chip array of a kernel as a `reg [W-1:0] <n>_mem
[0:D-1]` inside the kernel's module, with one of four access blocks
(rtl_gen/src/verilog_emitter.cpp): single port (read or write in a cycle,
optional byte lanes), one read port and one write port (a pipelined loop),
and read-only with initial contents (ROM). This tool replaces each array and
its access block by an instance of a macro:

  navion_sram_1rw_<D>x<W>[_be]  one port (ce, we, addr, wdata, [be], rdata)
  navion_sram_1r1w_<D>x<W>      read port (re, raddr, rdata), write port
                                (we, waddr, wdata), one clock
  navion_rom_<module>_<bank>    read port (ce, addr, rdata), contents in
                                <macro>.hex
  navion_sram_<kind>_<module>_<bank>  a RAM with initial contents (<macro>.hex,
                                to be loaded after power-up)

All macros are synchronous: read data one cycle after the enable (read
latency 1), registered in the macro. Written to DIR:

  rtl/<file>.v           the Verilog with the macro instances
  macros/<macro>.v       behavioural model of each macro (the array and the
                         access block rtl_gen wrote, cycle for cycle)
  macros/<macro>.hex     ROM contents ($readmemh)
  macros/blackbox.v      the macros as empty modules (synthesis)
  macros/macros.lib      their timing views (Liberty; --access-ns, --setup-ns)
  memories.csv, .md      one row per memory instance
  memories.json          the same for the other hand-off tools

navion_fifo instances (stream FIFOs, asynchronous read, flip-flops) are
listed as kind "fifo" and left in the logic. A memory declaration whose
access block is not one of the four gives an error naming file and line.
"""
import argparse
import csv
import io
import json
import os
import re
import sys

DECL = re.compile(r"^  // (RAM|ROM) '([^']*)': (\d+) x (\d+) bits\n  reg (\[\d+:0\] )?(\w+)_mem \[0:(\d+)\];\n", re.M)
MODULE = re.compile(r"^module\s+(\w+)", re.M)
FIFO = re.compile(r"^\s*navion_fifo\s+#\(\.W\((\d+)\),\s*\.DEPTH\((\d+)\)\)\s+(\w+)\s*\(", re.M)


def fail(msg):
    print(f"memories.py: {msg}", file=sys.stderr)
    sys.exit(1)


def line_of(text, pos):
    return text.count("\n", 0, pos) + 1


def addr_width(depth):
    return max(1, (depth - 1).bit_length())


def rng(w):
    return f"[{w - 1}:0] " if w > 1 else ""


class Bank:
    pass


def access_blocks(n, at, wat, lanes):
    """The access block texts rtl_gen writes for bank n (verilog_emitter.cpp)."""
    blocks = {}
    if lanes:
        lane = (f"  generate\n    genvar {n}_lane;\n    for ({n}_lane = 0; {n}_lane < {lanes}; {n}_lane = {n}_lane + 1)"
                f" begin : g_{n}_lanes\n      always @(posedge clk) begin\n        if ({n}_ce && {n}_we && {n}_be[{n}_lane])"
                f" {n}_mem[{at}][{n}_lane * 8 +: 8] <= {n}_wdata[{n}_lane * 8 +: 8];\n      end\n    end\n  endgenerate\n")
        read = f"  always @(posedge clk) begin\n    if ({n}_ce && !{n}_we) {n}_rdata <= {n}_mem[{at}];\n  end\n"
        blocks["1rw_be_read"] = lane + read
        blocks["1rw_be"] = lane
    blocks["1r1w"] = (f"  always @(posedge clk) begin\n    if ({n}_we) {n}_mem[{wat}] <= {n}_wdata;\n"
                      f"    if ({n}_ce) {n}_rdata <= {n}_mem[{at}];\n  end\n")
    head = f"  always @(posedge clk) begin\n    if ({n}_ce) begin\n"
    blocks["1rw"] = head + (f"      if ({n}_we) {n}_mem[{at}] <= {n}_wdata;\n      else {n}_rdata <= {n}_mem[{at}];\n"
                            "    end\n  end\n")
    blocks["1w"] = head + f"      if ({n}_we) {n}_mem[{at}] <= {n}_wdata;\n    end\n  end\n"
    blocks["rom"] = head + f"      {n}_rdata <= {n}_mem[{at}];\n    end\n  end\n"
    return blocks


def parse_init(text, n, depth, width, fname):
    """The initial block of bank n: (block text, list of words) or (None, []).

    rtl_gen writes one assignment per word, and a run of equal words as a loop:
      initial begin : <n>_init
        integer i;
        for (i = 0; i < 22; i = i + 1) <n>_mem[i] = 64'h0;
        <n>_mem[22] = 64'h454a0000;
      end
    """
    e = re.escape(n)
    line = (r"    (?:integer i;|for \(i = \d+; i < \d+; i = i \+ 1\) " + e + r"_mem\[i\] = [^;]+;|"
            + e + r"_mem\[\d+\] = [^;]+;)\n")
    m = re.search(r"^  initial begin(?: : \w+)?\n((?:" + line + r")+)  end\n", text, re.M)
    if not m:
        return None, []
    words = [0] * depth

    def value(lit):
        v = re.fullmatch(r"(\d+)'([hdb])([0-9a-fA-F_xz]+)", lit.strip())
        if not v:
            fail(f"{fname}:{line_of(text, m.start())}: initial value '{lit}' of {n}_mem is not a sized literal")
        base = {"h": 16, "d": 10, "b": 2}[v.group(2)]
        return int(v.group(3).replace("_", ""), base) & ((1 << width) - 1)

    for lo, hi, lit in re.findall(r"for \(i = (\d+); i < (\d+); i = i \+ 1\) " + e + r"_mem\[i\] = ([^;]+);", m.group(1)):
        if int(hi) > depth:
            fail(f"{fname}:{line_of(text, m.start())}: the initial loop of {n}_mem runs past its {depth} words")
        for k in range(int(lo), int(hi)):
            words[k] = value(lit)
    for idx, lit in re.findall(e + r"_mem\[(\d+)\] = ([^;]+);", m.group(1)):
        if int(idx) >= depth:
            fail(f"{fname}:{line_of(text, m.start())}: initial word {idx} of {n}_mem is past its {depth} words")
        words[int(idx)] = value(lit)
    return m.group(0), words


def macro_model(b):
    """Behavioural Verilog of macro b (one clock, read latency 1)."""
    a, w = b.aw, b.width
    out = io.StringIO()
    out.write(f"// {b.macro}: {b.depth} words x {b.width} bits, {b.ports_text}; read latency 1 cycle.\n")
    out.write("// Behavioural model for simulation; a memory compiler's macro replaces it.\n")
    out.write("`default_nettype none\n")
    if b.kind == "1r1w":
        out.write(f"module {b.macro} (\n  input  wire clk,\n  input  wire re,\n  input  wire {rng(a)}raddr,\n"
                  f"  output reg  {rng(w)}rdata,\n  input  wire we,\n  input  wire {rng(a)}waddr,\n"
                  f"  input  wire {rng(w)}wdata\n);\n  reg {rng(w)}mem [0:{b.depth - 1}];\n"
                  "  always @(posedge clk) begin\n    if (we) mem[waddr] <= wdata;\n"
                  "    if (re) rdata <= mem[raddr];\n  end\nendmodule\n")
    elif b.kind == "rom":
        out.write(f"module {b.macro} (\n  input  wire clk,\n  input  wire ce,\n  input  wire {rng(a)}addr,\n"
                  f"  output reg  {rng(w)}rdata\n);\n  reg {rng(w)}mem [0:{b.depth - 1}];\n"
                  f"  initial $readmemh(\"{b.macro}.hex\", mem);\n"
                  "  always @(posedge clk) begin\n    if (ce) rdata <= mem[addr];\n  end\nendmodule\n")
    else:
        init = f"  initial $readmemh(\"{b.macro}.hex\", mem);\n" if b.words else ""
        be = f"  input  wire {rng(b.lanes)}be,\n" if b.lanes else ""
        out.write(f"module {b.macro} (\n  input  wire clk,\n  input  wire ce,\n  input  wire we,\n"
                  f"  input  wire {rng(a)}addr,\n  input  wire {rng(w)}wdata,\n{be}  output reg  {rng(w)}rdata\n);\n"
                  f"  reg {rng(w)}mem [0:{b.depth - 1}];\n{init}")
        if b.lanes:
            out.write(f"  integer i;\n  always @(posedge clk) begin\n    if (ce && we)\n      for (i = 0; i < {b.lanes}; i = i + 1)\n"
                      "        if (be[i]) mem[addr][i * 8 +: 8] <= wdata[i * 8 +: 8];\n"
                      "    if (ce && !we) rdata <= mem[addr];\n  end\nendmodule\n")
        else:
            out.write("  always @(posedge clk) begin\n    if (ce) begin\n      if (we) mem[addr] <= wdata;\n"
                      "      else rdata <= mem[addr];\n    end\n  end\nendmodule\n")
    return out.getvalue()


def blackbox(b):
    a, w = b.aw, b.width
    if b.kind == "1r1w":
        ports = (f"input clk, input re, input {rng(a)}raddr, output {rng(w)}rdata, input we, "
                 f"input {rng(a)}waddr, input {rng(w)}wdata")
    elif b.kind == "rom":
        ports = f"input clk, input ce, input {rng(a)}addr, output {rng(w)}rdata"
    else:
        be = f", input {rng(b.lanes)}be" if b.lanes else ""
        ports = f"input clk, input ce, input we, input {rng(a)}addr, input {rng(w)}wdata{be}, output {rng(w)}rdata"
    return f"(* blackbox *)\nmodule {b.macro} ({ports});\nendmodule\n"


def pin_list(b):
    """(name, direction, width) of macro b's pins, clk first."""
    a, w = b.aw, b.width
    if b.kind == "1r1w":
        return [("clk", "input", 1), ("re", "input", 1), ("raddr", "input", a), ("rdata", "output", w),
                ("we", "input", 1), ("waddr", "input", a), ("wdata", "input", w)]
    if b.kind == "rom":
        return [("clk", "input", 1), ("ce", "input", 1), ("addr", "input", a), ("rdata", "output", w)]
    pins = [("clk", "input", 1), ("ce", "input", 1), ("we", "input", 1), ("addr", "input", a), ("wdata", "input", w)]
    return pins + ([("be", "input", b.lanes)] if b.lanes else []) + [("rdata", "output", w)]


def liberty(macros, access_ns, setup_ns, hold_ns):
    """Timing views of the macros: inputs set up before clk, rdata access_ns after it."""
    out = io.StringIO()
    out.write("/* Timing views of the memory macros until the memory compiler's views replace them:\n"
              f"   inputs setup {setup_ns} ns / hold {hold_ns} ns to clk, rdata valid {access_ns} ns after clk. */\n")
    out.write("library (navion_macros) {\n  delay_model : table_lookup;\n  time_unit : \"1ns\";\n"
              "  voltage_unit : \"1V\";\n  current_unit : \"1uA\";\n  pulling_resistance_unit : \"1kohm\";\n"
              "  leakage_power_unit : \"1nW\";\n  capacitive_load_unit (1, pf);\n  nom_process : 1;\n"
              "  nom_voltage : 1.8;\n  nom_temperature : 25;\n")
    for edge in ("rise", "fall"):
        out.write(f"  slew_upper_threshold_pct_{edge} : 80;\n  slew_lower_threshold_pct_{edge} : 20;\n"
                  f"  input_threshold_pct_{edge} : 50;\n  output_threshold_pct_{edge} : 50;\n")
    widths = sorted({w for b in macros.values() for _, _, w in pin_list(b) if w > 1})
    for w in widths:
        out.write(f"  type (bus{w}) {{ base_type : array; data_type : bit; bit_width : {w}; bit_from : {w - 1}; "
                  "bit_to : 0; downto : true; }\n")
    for name, b in sorted(macros.items()):
        out.write(f"  cell ({name}) {{\n    area : 0;\n    interface_timing : true;\n")
        for pin, d, w in pin_list(b):
            kind = f"bus ({pin}) {{\n      bus_type : bus{w};" if w > 1 else f"pin ({pin}) {{"
            out.write(f"    {kind}\n      direction : {d};\n")
            if pin == "clk":
                out.write("      clock : true;\n      capacitance : 0.02;\n    }\n")
            elif d == "input":
                out.write("      capacitance : 0.01;\n")
                for tt, v in (("setup_rising", setup_ns), ("hold_rising", hold_ns)):
                    out.write(f"      timing () {{ related_pin : \"clk\"; timing_type : {tt}; "
                              f"rise_constraint (scalar) {{ values (\"{v}\"); }} "
                              f"fall_constraint (scalar) {{ values (\"{v}\"); }} }}\n")
                out.write("    }\n")
            else:
                out.write("      timing () { related_pin : \"clk\"; timing_type : rising_edge; "
                          f"cell_rise (scalar) {{ values (\"{access_ns}\"); }} "
                          f"cell_fall (scalar) {{ values (\"{access_ns}\"); }} "
                          "rise_transition (scalar) { values (\"0.2\"); } "
                          "fall_transition (scalar) { values (\"0.2\"); } }\n    }\n")
        out.write("  }\n")
    out.write("}\n")
    return out.getvalue()


def instance(b):
    n = b.name
    rd = f"{n}_rdata" if b.read else ""
    addr = f"{n}_addr" if b.depth > 1 else f"{b.aw}'d0"
    if b.kind == "1r1w":
        waddr = f"{n}_waddr" if b.depth > 1 else f"{b.aw}'d0"
        conns = f".clk(clk), .re({n}_ce), .raddr({addr}), .rdata({rd}), .we({n}_we), .waddr({waddr}), .wdata({n}_wdata)"
    elif b.kind == "rom":
        conns = f".clk(clk), .ce({n}_ce), .addr({addr}), .rdata({rd})"
    else:
        be = f", .be({n}_be)" if b.lanes else ""
        conns = f".clk(clk), .ce({n}_ce), .we({n}_we), .addr({addr}), .wdata({n}_wdata){be}, .rdata({rd})"
    return f"  {b.macro} u_{n}_mem ({conns});\n"


def rewrite(path, banks_out):
    text = open(path).read()
    fname = os.path.basename(path)
    mods = [(m.start(), m.group(1)) for m in MODULE.finditer(text)]
    decls = list(DECL.finditer(text))
    for m in reversed(decls):  # back to front: earlier offsets stay valid
        b = Bank()
        b.file, b.line = fname, line_of(text, m.start())
        b.module = [name for start, name in mods if start <= m.start()][-1]
        b.rom_comment, b.source = m.group(1) == "ROM", m.group(2)
        b.depth, b.width, b.name = int(m.group(3)), int(m.group(4)), m.group(6)
        if int(m.group(7)) != b.depth - 1:
            fail(f"{fname}:{b.line}: {b.name}_mem has {int(m.group(7)) + 1} words, its comment says {b.depth}")
        n = b.name
        b.aw = addr_width(b.depth)
        b.read = re.search(rf"^  reg (\[\d+:0\] )?{n}_rdata;$", text, re.M) is not None
        b.written = re.search(rf"^  reg {n}_we;$", text, re.M) is not None
        bem = re.search(rf"^  reg (\[(\d+):0\] )?{n}_be;$", text, re.M)
        b.lanes = (int(bem.group(2)) + 1 if bem.group(2) else 1) if bem else 0
        at = f"{n}_addr" if b.depth > 1 else "0"
        wat = f"{n}_waddr" if b.depth > 1 else "0"
        blocks = access_blocks(n, at, wat, b.lanes)
        order = (["1rw_be_read", "1rw_be"] if b.lanes else []) + ["1r1w", "1rw", "1w", "rom"]
        found = next((k for k in order if blocks[k] in text), None)
        if found is None:
            fail(f"{fname}:{b.line}: the access block of {n}_mem is none of rtl_gen's memory forms")
        b.kind = {"1rw_be_read": "1rw", "1rw_be": "1rw", "1w": "1rw"}.get(found, found)
        init_block, words = parse_init(text, n, b.depth, b.width, fname)
        if b.kind == "rom":
            if init_block is None:
                fail(f"{fname}:{b.line}: read-only {n}_mem has no initial contents")
            b.macro = f"navion_rom_{b.module}_{n}"
            b.words = words
        else:
            b.macro = f"navion_sram_{b.kind}_{b.depth}x{b.width}" + ("_be" if b.lanes else "")
            b.words = words
            if init_block is not None:  # initial contents: a macro of its own, loaded after power-up
                b.macro = f"navion_sram_{b.kind}_{b.module}_{n}"
        b.ports_text = {"1r1w": "1 read port + 1 write port", "rom": "1 read port"}.get(b.kind, "1 read/write port")
        # Replace: the access block by the instance, the array by nothing,
        # the read data register by a wire the macro drives.
        text = text.replace(blocks[found], instance(b), 1)
        if init_block is not None:
            text = text.replace(init_block, "", 1)
        decl_mem = f"  reg {rng(b.width)}{n}_mem [0:{b.depth - 1}];\n"
        text = text.replace(decl_mem, f"  // {n}_mem: macro {b.macro}, instance u_{n}_mem\n", 1)
        if b.read:
            text = re.sub(rf"^  reg ((\[\d+:0\] )?){n}_rdata;$", rf"  wire \g<1>{n}_rdata;", text, count=1, flags=re.M)
        if re.search(rf"\b{n}_mem\b", text.replace(f"u_{n}_mem", "").replace(f"// {n}_mem:", "")):
            fail(f"{fname}:{b.line}: {n}_mem is used outside its access block")
        banks_out.append(b)
    fifos = []
    for m in FIFO.finditer(text):
        f = Bank()
        f.file, f.line = fname, line_of(text, m.start())
        f.module = [name for start, name in mods if start <= m.start()][-1]
        f.width, f.depth, f.name = int(m.group(1)), int(m.group(2)), m.group(3)
        fifos.append(f)
    return text, fifos


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--out", required=True)
    ap.add_argument("--access-ns", type=float, default=2.0, help="clk to read data of the macros' timing view")
    ap.add_argument("--setup-ns", type=float, default=0.5, help="input setup to clk of the macros' timing view")
    ap.add_argument("--hold-ns", type=float, default=0.1, help="input hold after clk of the macros' timing view")
    ap.add_argument("files", nargs="+")
    args = ap.parse_args()
    for d in ("rtl", "macros"):
        os.makedirs(os.path.join(args.out, d), exist_ok=True)
    banks, fifos = [], []
    for path in args.files:
        if not os.path.isfile(path):
            fail(f"Verilog file {path} not found")
        mine = []
        text, ff = rewrite(path, mine)
        banks += reversed(mine)
        fifos += ff
        with open(os.path.join(args.out, "rtl", os.path.basename(path)), "w") as f:
            f.write(text)
    macros = {}
    for b in banks:
        macros.setdefault(b.macro, b)
    bb = io.StringIO()
    bb.write("// The memory macros as black boxes (synthesis and timing of the logic).\n")
    for name, b in sorted(macros.items()):
        with open(os.path.join(args.out, "macros", name + ".v"), "w") as f:
            f.write(macro_model(b))
        if b.words:
            hexw = (b.width + 3) // 4
            with open(os.path.join(args.out, "macros", name + ".hex"), "w") as f:
                f.write("".join(f"{v:0{hexw}x}\n" for v in b.words))
        bb.write(blackbox(b))
    with open(os.path.join(args.out, "macros", "blackbox.v"), "w") as f:
        f.write(bb.getvalue())
    with open(os.path.join(args.out, "macros", "macros.lib"), "w") as f:
        f.write(liberty(macros, args.access_ns, args.setup_ns, args.hold_ns))

    rows = []
    for b in banks:
        rows.append({"instance": f"{b.module}/u_{b.name}_mem", "macro": b.macro, "kind": b.kind,
                     "depth": b.depth, "width": b.width, "bits": b.depth * b.width,
                     "byte_lanes": b.lanes, "ports": b.ports_text, "read_latency": 1,
                     "init": f"macros/{b.macro}.hex" if b.words else "",
                     "source": b.source, "verilog": f"{b.file}:{b.line}"})
    for f in fifos:
        rows.append({"instance": f"{f.module}/{f.name}", "macro": "", "kind": "fifo",
                     "depth": f.depth, "width": f.width, "bits": f.depth * f.width, "byte_lanes": 0,
                     "ports": "1 write + 1 asynchronous read (flip-flops)", "read_latency": 0, "init": "",
                     "source": "navion_fifo", "verilog": f"{f.file}:{f.line}"})
    fields = list(rows[0].keys()) if rows else ["instance", "macro", "kind", "depth", "width", "bits",
                                                 "byte_lanes", "ports", "read_latency", "init", "source", "verilog"]
    with open(os.path.join(args.out, "memories.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=fields)
        w.writeheader()
        w.writerows(rows)
    with open(os.path.join(args.out, "memories.md"), "w") as f:
        f.write("| " + " | ".join(fields) + " |\n|" + "---|" * len(fields) + "\n")
        for r in rows:
            f.write("| " + " | ".join(str(r[k]) for k in fields) + " |\n")
        macro_bits = sum(r["bits"] for r in rows if r["kind"] != "fifo")
        f.write(f"\n{len([r for r in rows if r['kind'] != 'fifo'])} macro instances, {len(macros)} distinct macros, "
                f"{macro_bits} bits ({macro_bits / 8192:.2f} kB).\n")
    with open(os.path.join(args.out, "memories.json"), "w") as f:
        json.dump({"memories": rows, "macros": sorted(macros)}, f, indent=1)


if __name__ == "__main__":
    main()
