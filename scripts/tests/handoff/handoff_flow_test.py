#!/usr/bin/env python3
"""scripts/handoff.sh end to end on one small kernel.

    handoff_flow_test.py VERILOG_DIR

Runs the whole hand-off (Yosys onto osu018, OpenSTA timing and power, the
Verilator activity run, Yosys synth_xilinx) on rtl_gen's output folder of a
kernel and checks the folder against independent figures:
  - timing meets the stated clock, and the summary's slack is the
    required minus arrival time that OpenSTA's path report prints;
  - the macro list's bits equal rtl_gen's memory_bits (qor.json);
  - the activity run of the hand-off RTL (macro models in place of rtl_gen's
    arrays) reaches done in rtl_gen's scheduled cycles plus the start and
    done handshake (at most 8 cycles apart);
  - energy per call = power x cycles x period (1e-6 relative);
  - the FPGA totals are the modules' counts times their instances;
  - every file of files.f exists, and a missing input names what is missing.
"""

import json
import os
import re
import subprocess
import sys
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
SCRIPT = os.path.join(os.path.dirname(os.path.dirname(HERE)), "handoff.sh")
VDIR = None
CLOCK_NS = 10.0


class Flow(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.mkdtemp(prefix="handoff_flow_test.")
        cls.out = os.path.join(cls.tmp, "handoff")
        cls.result = subprocess.run(["bash", SCRIPT, "--clock-ns", str(CLOCK_NS), "--cycles", "2000000", VDIR, cls.out],
                                 capture_output=True, text=True)

    @classmethod
    def tearDownClass(cls):
        subprocess.run(["rm", "-rf", cls.tmp])

    def summary(self):
        self.assertEqual(self.result.returncode, 0, f"handoff.sh failed:\n{self.result.stderr}")
        return json.load(open(os.path.join(self.out, "summary.json")))

    def test_timing_meets_the_clock(self):
        s = self.summary()
        a = s["asic"]
        self.assertEqual(s["clock_ns"], CLOCK_NS)
        self.assertGreaterEqual(a["worst_slack_ns"], 0.0, f"slack {a['worst_slack_ns']} ns at {CLOCK_NS} ns")
        self.assertTrue(a["met"])
        rpt = open(os.path.join(self.out, "reports", "timing.rpt")).read()
        req = float(re.search(r"^\s*(-?[0-9.]+)\s+data required time", rpt, re.M).group(1))
        arr = float(re.search(r"^\s*(-?[0-9.]+)\s+data arrival time", rpt, re.M).group(1))
        self.assertAlmostEqual(a["worst_slack_ns"], req - arr, delta=0.002,
                               msg=f"summary slack {a['worst_slack_ns']} vs report {req} - {arr}")
        self.assertAlmostEqual(a["fmax_mhz"], 1000 / (CLOCK_NS - a["worst_slack_ns"]), delta=0.01)
        self.assertGreater(a["nand2_eq"], 0)

    def test_memories_match_rtl_gen(self):
        s = self.summary()
        qor = json.load(open(os.path.join(VDIR, os.path.basename(VDIR)[:-4] + ".qor.json")))
        self.assertEqual(s["memory"]["bits"], qor["memory_bits"])
        with open(os.path.join(self.out, "memories.csv")) as f:
            self.assertEqual(len(f.read().strip().splitlines()) - 1,
                             sum(1 for m in qor["memories"] if m["kind"] in ("ram", "rom")))

    def test_activity_run_takes_the_scheduled_cycles(self):
        p = self.summary()["power"]
        qor = json.load(open(os.path.join(VDIR, os.path.basename(VDIR)[:-4] + ".qor.json")))
        sched = qor["latency"]["scheduled_cycles"]
        self.assertTrue(p["activity_done"], f"no done within {p['activity_cycles']} cycles")
        self.assertLessEqual(abs(p["activity_cycles"] - sched), 8,
                             f"activity run {p['activity_cycles']} cycles, rtl_gen schedule {sched}")

    def test_power_figures_are_consistent(self):
        s = self.summary()
        p = s["power"]
        self.assertGreater(p["mW"], 0)
        self.assertGreater(p["mean_toggle_rate"], 0)
        e = p["mW"] * 1e-3 * s["clock_ns"] * 1e-9 * p["call_cycles"] * 1e6
        self.assertAlmostEqual(p["energy_per_call_uJ"], e, delta=max(1e-6 * e, 1e-4))
        self.assertAlmostEqual(p["mW_65nm_1V"], p["mW"] * (65 / 180) / 1.8 ** 2, delta=1e-3)
        rpt = open(os.path.join(self.out, "reports", "power.rpt")).read()
        tot = float(re.search(r"^Total\s+\S+\s+\S+\s+\S+\s+(\S+)", rpt, re.M).group(1))
        self.assertAlmostEqual(p["mW"], tot * 1e3, delta=1e-3)

    def test_fpga_totals_are_module_sums(self):
        f = self.summary()["fpga"]
        mods = f["modules"]

        def flat(name, k):  # own cells plus instances x their module's, down the hierarchy
            m = mods[name]
            return m[k] + sum(n * flat(sub, k) for sub, n in m["instances"].items())

        top = self.summary()["top"]
        for k in ("lut", "ff", "dsp", "bram18", "bram36"):
            self.assertEqual(f[k], flat(top, k), f"{k}: total vs the modules' counts x instances")
        self.assertGreater(f["lut"], 0)
        self.assertIsNotNone(f["smallest_device"])

    def test_file_list_and_readme(self):
        self.summary()
        for line in open(os.path.join(self.out, "files.f")).read().split():
            self.assertTrue(os.path.isfile(os.path.join(self.out, line)), f"files.f names {line}, not in the folder")
        readme = open(os.path.join(self.out, "README.md")).read()
        for word in ("fmax (MHz)", "NAND2 eq.", "energy per call", "smallest device"):
            self.assertIn(word, readme)

    def test_missing_input_is_named(self):
        with tempfile.TemporaryDirectory() as tmp:
            p = subprocess.run(["bash", SCRIPT, os.path.join(tmp, "no_such_kernel"), os.path.join(tmp, "o")],
                               capture_output=True, text=True)
            self.assertEqual(p.returncode, 2)
            self.assertIn("no_such_kernel", p.stderr)
            self.assertFalse(os.path.exists(os.path.join(tmp, "o")))


if __name__ == "__main__":
    VDIR = sys.argv.pop(1).rstrip("/")
    unittest.main()
