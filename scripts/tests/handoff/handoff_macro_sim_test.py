#!/usr/bin/env python3
"""The macro models simulate as rtl_gen's arrays.

    handoff_macro_sim_test.py VERILOG_DIR...

For each rtl_gen output folder, the activity driver of scripts/handoff
(activity_harness.py) runs twice under Verilator with the same stimulus: on
rtl_gen's Verilog and on the hand-off RTL (memories.py: macro instances and
their behavioural models). Both must take the same cycles and write the same
words to the same addresses in the same order (a hash of every write).
"""

import glob
import json
import os
import subprocess
import sys
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
HELPERS = os.path.join(os.path.dirname(os.path.dirname(HERE)), "handoff")
DIRS = []
CYCLES = "100000"


def verilate(top, files, harness, mdir, cwd):
    cxx = os.environ.get("CXX", "clang++-16")
    cmd = ["verilator", "--cc", "--exe", "--build", "-j", "2", "-O0", "--coverage-toggle", "-Wno-fatal", "-Wno-lint",
           "-Wno-style", "--Mdir", mdir, "--top-module", top, *files, harness,
           "-MAKEFLAGS", f"CXX={cxx} LINK={cxx} OPT_FAST=-O0 OPT_SLOW=-O0 OPT_GLOBAL=-O0", "-o", "harness"]
    p = subprocess.run(cmd, capture_output=True, text=True, cwd=cwd)
    if p.returncode:
        raise AssertionError(f"Verilator failed on {files}:\n{p.stdout[-2000:]}{p.stderr[-2000:]}")
    p = subprocess.run([os.path.join(mdir, "harness"), "--cycles", CYCLES, os.path.join(mdir, "cov.dat")],
                       capture_output=True, text=True, cwd=cwd)
    if p.returncode:
        raise AssertionError(f"harness failed: {p.stderr}")
    return p.stdout.strip()


class MacroSim(unittest.TestCase):
    def test_same_cycles_and_writes(self):
        self.assertTrue(DIRS, "no Verilog folders given")
        for d in DIRS:
            top = os.path.basename(d.rstrip("/"))[:-4]
            with self.subTest(kernel=top), tempfile.TemporaryDirectory() as tmp:
                files = [f for f in open(os.path.join(d, top + ".f")).read().split() if f]
                subprocess.run([sys.executable, os.path.join(HELPERS, "memories.py"), "--out", tmp, *files], check=True)
                topfile = next(f for f in files if os.path.basename(f) == top + ".v")
                subprocess.run([sys.executable, os.path.join(HELPERS, "ports.py"), "--top", top, "--out", tmp,
                                topfile], check=True)
                harness = os.path.join(tmp, "harness.cpp")
                subprocess.run([sys.executable, os.path.join(HELPERS, "activity_harness.py"), "--ports",
                                os.path.join(tmp, "ports.json"), "--out", harness], check=True)
                macros = sorted(glob.glob(os.path.join(tmp, "macros", "navion_*.v")))
                self.assertTrue(macros, f"{top}: no macros to compare")
                rtl = [os.path.join(tmp, "rtl", os.path.basename(f)) for f in files]
                ref = verilate(top, files, harness, os.path.join(tmp, "obj_ref"), tmp)
                got = verilate(top, macros + rtl, harness, os.path.join(tmp, "obj_macro"), os.path.join(tmp, "macros"))
                self.assertIn("writes", ref)
                self.assertEqual(got, ref, f"{top}: macro RTL '{got}' vs rtl_gen's arrays '{ref}'")


if __name__ == "__main__":
    DIRS[:] = [a for a in sys.argv[1:] if not a.startswith("-")]
    sys.argv[1:] = [a for a in sys.argv[1:] if a.startswith("-")]
    unittest.main()
