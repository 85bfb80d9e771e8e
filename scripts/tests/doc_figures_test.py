#!/usr/bin/env python3
"""Tests of scripts/doc_figures.py on the fixture in doc_figures/.

doc_figures/docs/figures.md holds the tables written out by hand from the
fixture reports under doc_figures/build (a pipelined loop's cycles as
(trip - 1) x II + depth, the measured range from build/qor), so --check on
it compares the script with an independent reference.
"""

import os
import shutil
import subprocess
import sys
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
SCRIPT = os.path.join(os.path.dirname(HERE), "doc_figures.py")
FIXTURE = os.path.join(HERE, "doc_figures")


def run(*args):
    p = subprocess.run([sys.executable, SCRIPT, *args], capture_output=True, text=True)
    return p.returncode, p.stdout, p.stderr


class DocFigures(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.mkdtemp(prefix="doc_figures_test.")
        self.build = os.path.join(self.tmp, "build")
        self.docs = os.path.join(self.tmp, "docs")
        shutil.copytree(os.path.join(FIXTURE, "build"), self.build)
        shutil.copytree(os.path.join(FIXTURE, "docs"), self.docs)
        self.doc = os.path.join(self.docs, "figures.md")
        with open(self.doc, encoding="utf-8") as f:
            self.expected = f.read()

    def tearDown(self):
        shutil.rmtree(self.tmp)

    def edit(self, old, new, path=None):
        path = path or self.doc
        with open(path, encoding="utf-8") as f:
            text = f.read()
        self.assertIn(old, text, f"fixture {path} no longer contains {old!r}")
        with open(path, "w", encoding="utf-8") as f:
            f.write(text.replace(old, new, 1))

    def test_up_to_date_doc_passes_check(self):
        rc, out, err = run("--build", self.build, "--docs", self.docs, "--check")
        self.assertEqual(rc, 0, f"--check on the hand-written tables failed:\n{err}")

    def test_stale_figure_fails_check_naming_the_region(self):
        self.edit("| 7 | 12,345 |", "| 7 | 12,344 |")
        rc, _, err = run("--build", self.build, "--docs", self.docs, "--check")
        self.assertEqual(rc, 1, f"a stale register count passed --check:\n{err}")
        self.assertIn(f"{self.doc}:5: region 'kernels-qor sources=hls measured=yes' differs", err)
        self.assertNotIn("figures.md:13", err, "the untouched region was reported stale")
        with open(self.doc, encoding="utf-8") as f:
            self.assertNotEqual(f.read(), self.expected, "--check rewrote the doc")

    def test_rewrite_restores_the_tables_and_keeps_the_text(self):
        self.edit("| `pix_cols` | pix.h:42 | 64 | 2 | yes | 6 | 132 |", "| stale |")
        rc, out, err = run("--build", self.build, "--docs", self.docs)
        self.assertEqual(rc, 0, err)
        self.assertIn("figures.md:20: region 'kernel-loops kernel=pix' rewritten", out)
        with open(self.doc, encoding="utf-8") as f:
            self.assertEqual(f.read(), self.expected)
        leftovers = [n for n in os.listdir(self.docs) if n.startswith(".doc_figures.")]
        self.assertEqual(leftovers, [], "temporary files left next to the doc")

    def test_measurement_change_makes_only_the_measured_region_stale(self):
        self.edit('"cycles_max": 6544', '"cycles_max": 6550',
                  os.path.join(self.build, "qor", "pix.measured.json"))
        rc, _, err = run("--build", self.build, "--docs", self.docs, "--check")
        self.assertEqual(rc, 1, f"a changed measurement passed --check:\n{err}")
        self.assertIn("figures.md:5: region 'kernels-qor sources=hls measured=yes' differs", err)
        self.assertIn("| 6,533 | 6,538-6,550 |", err)
        self.assertNotIn("figures.md:13", err, "the region without measurements was reported")

    def test_report_change_makes_the_doc_stale(self):
        self.edit('"states": 7', '"states": 8',
                  os.path.join(self.build, "hls", "blk", "pix_rtl", "pix.qor.json"))
        rc, _, err = run("--build", self.build, "--docs", self.docs, "--check")
        self.assertEqual(rc, 1, f"a changed state count passed --check:\n{err}")
        self.assertIn("| `pix` | navion_pix_top | 8 |", err)

    def test_module_built_twice_gets_a_row_per_directory_when_they_differ(self):
        src = os.path.join(self.build, "hls", "blk", "pix_rtl")
        copy = os.path.join(self.build, "hls", "other", "pix_rtl")
        shutil.copytree(src, copy)
        rc, _, err = run("--build", self.build, "--docs", self.docs, "--check")
        self.assertEqual(rc, 0, f"an identical second build of pix changed the tables:\n{err}")
        self.edit('"register_bits": 12345', '"register_bits": 222', os.path.join(copy, "pix.qor.json"))
        rc, _, err = run("--build", self.build, "--docs", self.docs)
        self.assertEqual(rc, 0, err)
        with open(self.doc, encoding="utf-8") as f:
            text = f.read()
        self.assertIn("| `pix` (hls/blk/pix_rtl) | navion_pix_top | 7 | 12,345 |", text)
        self.assertIn("| `pix` (hls/other/pix_rtl) | navion_pix_top | 7 | 222 |", text)
        self.edit('"ii_achieved": 2', '"ii_achieved": 3', os.path.join(copy, "pix.qor.json"))
        rc, _, err = run("--build", self.build, "--docs", self.docs)
        self.assertEqual(rc, 2, "kernel-loops took one of two builds of pix with different loops")
        self.assertIn("region 'kernel-loops kernel=pix': the kernel is built with different loops", err)

    def test_kernel_without_loops_is_named(self):
        self.edit("kernel-loops kernel=pix", "kernel-loops kernel=toy")
        rc, _, err = run("--build", self.build, "--docs", self.docs, "--check")
        self.assertEqual(rc, 2, err)
        self.assertIn("kernel toy has no loops", err)

    def test_truncated_qor_report_is_named(self):
        qor = os.path.join(self.build, "rtl_gen", "tests", "toy_rtl", "toy.qor.json")
        with open(qor, encoding="utf-8") as f:
            text = f.read()
        with open(qor, "w", encoding="utf-8") as f:
            f.write(text[: len(text) // 2])
        rc, _, err = run("--build", self.build, "--docs", self.docs, "--check")
        self.assertEqual(rc, 2, err)
        self.assertIn(f"{qor}: not valid JSON", err)

    def test_malformed_field_is_named(self):
        path = os.path.join(self.build, "hls", "blk", "pix_rtl", "pix.qor.json")
        self.edit('"register_bits": 12345', '"register_bits": "many"', path)
        rc, _, err = run("--build", self.build, "--docs", self.docs, "--check")
        self.assertEqual(rc, 2, err)
        self.assertIn(f"{path}: field 'register_bits' is \"many\"", err)

    def test_region_of_an_unknown_kernel_is_named(self):
        self.edit("kernel-loops kernel=pix", "kernel-loops kernel=nope")
        rc, _, err = run("--build", self.build, "--docs", self.docs, "--check")
        self.assertEqual(rc, 2, err)
        self.assertIn(f"{self.doc}:20: region 'kernel-loops kernel=nope': no nope.qor.json", err)

    def test_unclosed_region_is_named(self):
        self.edit("The end.", "<!-- figures: kernels-qor -->\nThe end.")
        rc, _, err = run("--build", self.build, "--docs", self.docs, "--check")
        self.assertEqual(rc, 2, err)
        self.assertIn("figures.md:36: region has no '<!-- /figures -->'", err)

    def test_missing_build_is_named(self):
        rc, _, err = run("--build", os.path.join(self.tmp, "none"), "--docs", self.docs)
        self.assertEqual(rc, 2, err)
        self.assertIn("none: build directory not found", err)


if __name__ == "__main__":
    unittest.main()
