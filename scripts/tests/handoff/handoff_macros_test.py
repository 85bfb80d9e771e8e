#!/usr/bin/env python3
"""The macro list of scripts/handoff/memories.py against rtl_gen's own list.

    handoff_macros_test.py BUILD_DIR

For every kernel folder BUILD_DIR/hls/*/*_rtl with a Verilog file list and a
qor.json, memories.py must list each on-chip memory rtl_gen reports (kind ram
or rom in qor.json "memories", by name, depth and width) exactly once as a
macro instance, no other, and leave no `<n>_mem` array in the rewritten
Verilog. Bad input must name the file.
"""

import glob
import json
import os
import re
import subprocess
import sys
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
SCRIPT = os.path.join(os.path.dirname(os.path.dirname(HERE)), "handoff", "memories.py")
BUILD = None


def kernels():
    out = []
    for d in sorted(glob.glob(os.path.join(BUILD, "hls", "*", "*_rtl"))):
        fl = glob.glob(os.path.join(d, "*.f"))
        if len(fl) == 1 and os.path.exists(fl[0][:-2] + ".qor.json"):
            out.append((d, fl[0]))
    return out


class Macros(unittest.TestCase):
    def test_every_memory_is_one_macro(self):
        ks = kernels()
        self.assertTrue(ks, f"no rtl_gen output under {BUILD}/hls/*/*_rtl: build the RTL first")
        for d, fl in ks:
            name = os.path.basename(fl)[:-2]
            with self.subTest(kernel=name), tempfile.TemporaryDirectory() as tmp:
                files = [f for f in open(fl).read().split() if f]
                p = subprocess.run([sys.executable, SCRIPT, "--out", tmp, *files], capture_output=True, text=True)
                self.assertEqual(p.returncode, 0, f"{name}: memories.py failed: {p.stderr}")
                qor = json.load(open(fl[:-2] + ".qor.json"))
                want = sorted((m["name"], m["depth"], m["width"]) for m in qor["memories"] if m["kind"] in ("ram", "rom"))
                rows = json.load(open(os.path.join(tmp, "memories.json")))["memories"]
                got = sorted((r["instance"].split("/u_", 1)[1][:-4], r["depth"], r["width"])
                             for r in rows if r["kind"] != "fifo")
                self.assertEqual(got, want, f"{name}: macro list {got} != rtl_gen's memories {want}")
                self.assertEqual(sum(r["bits"] for r in rows if r["kind"] != "fifo"), qor["memory_bits"],
                                 f"{name}: macro bits != qor.json memory_bits")
                for f in files:
                    text = open(os.path.join(tmp, "rtl", os.path.basename(f))).read()
                    left = re.findall(r"^\s*reg .*\b(\w+_mem) \[", text, re.M)
                    self.assertEqual(left, [], f"{name}: arrays left in {os.path.basename(f)}: {left}")
                for m in {r["macro"] for r in rows if r["kind"] != "fifo"}:
                    self.assertTrue(os.path.exists(os.path.join(tmp, "macros", m + ".v")), f"{name}: no model of {m}")

    def test_missing_file_is_named(self):
        with tempfile.TemporaryDirectory() as tmp:
            p = subprocess.run([sys.executable, SCRIPT, "--out", tmp, os.path.join(tmp, "absent.v")],
                               capture_output=True, text=True)
            self.assertNotEqual(p.returncode, 0)
            self.assertIn("absent.v", p.stderr)

    def test_unknown_access_block_is_named(self):
        with tempfile.TemporaryDirectory() as tmp:
            v = os.path.join(tmp, "odd.v")
            with open(v, "w") as f:
                f.write("module odd (input wire clk);\n  // RAM 'a': 4 x 8 bits\n  reg [7:0] a_mem [0:3];\n"
                        "  reg [1:0] a_addr;\n  reg a_ce;\n  always @(posedge clk) a_mem[a_addr] <= 8'h0;\nendmodule\n")
            p = subprocess.run([sys.executable, SCRIPT, "--out", tmp, v], capture_output=True, text=True)
            self.assertNotEqual(p.returncode, 0)
            self.assertIn("odd.v:2", p.stderr)


if __name__ == "__main__":
    BUILD = sys.argv.pop(1)
    unittest.main()
