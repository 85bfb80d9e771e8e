#!/usr/bin/env python3
"""On-chip memory of the VFE at the maximum configuration, as a markdown table.

Internal memories come from rtl_gen's report (<n>.qor.json) of the full-size tops (words
x the width rtl_gen stores them at); the buffers between kernels (frame
buffers, remap grids, candidate list, feature lists) from the tops'
declared array sizes and element widths (hls/<blk>/include/navion/<blk>/<blk>_tops.h). Usage:
  cmake --build build/X --target ft_pyramid_rtl ft_track_rtl \
      ur_remap_rtl sm_match_rtl fd_detect_rtl fd_select_rtl \
      fc_compress_rtl gv_stereo_rtl gv_mono_rtl
  python3 scripts/vfe_memory.py build/X
"""
import json
import pathlib
import sys

# Buffers between the kernels in stereo mode: (name, words, width, why).
# Sizes from lk_track_top.h, undistort_rectify_top.h, shi_tomasi_grid_top.h,
# stereo_match_top.h, ransac_top.h.
BLOCKS = 120 * 188  # 4x4 blocks of a 752 x 480 frame, one 26-bit word each
BUFFERS = [
    ("FT pyramid level 0, previous + current (compressed)", 2 * BLOCKS, 26, "frame buffer"),
    ("FT pyramid level 1, previous + current (8-bit)", 2 * 240 * 376, 8, "frame buffer"),
    ("FT pyramid level 2, previous + current (8-bit)", 2 * 120 * 188, 8, "frame buffer"),
    ("right raw frame (compressed, UR input)", BLOCKS, 26, "frame buffer"),
    ("rectified left + right (compressed, SM input)", 2 * BLOCKS, 26, "frame buffer"),
    ("UR remap grids, left + right (x, y per node)", 2 * 2 * 5795, 20, "tables"),
    ("FD candidate list (x, y, score)", 1820, 16 + 16 + 25, "lists"),
    ("FD candidates per cell", 35, 8, "lists"),
    ("feature positions: previous, tracked (x, y)", 2 * 2 * 200, 20, "lists"),
    ("feature status", 200, 8, "lists"),
    ("SM disparity, row offset, status", 200, 18 + 8 + 8, "lists"),
    ("GV inputs: two sets of 200 x 3 (24-bit points / 18-bit bearings)", 2 * 600, 24, "lists"),
    ("GV iteration table, inlier flags", 201 + 200, 8, "lists"),
]
KERNELS = [
    ("FT pyramid", "ft_pyramid"),
    ("FT tracking", "ft_track"),
    ("UR", "ur_remap"),
    ("SM", "sm_match"),
    ("FD detect", "fd_detect"),
    ("FD select", "fd_select"),
    ("GV stereo", "gv_stereo"),
    ("GV mono", "gv_mono"),
    ("frame compression", "fc_compress"),
]


def kb(bits):
    return bits / 8 / 1000


def main():
    build = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else "build")
    rows = []
    totals = {}
    for name, words, width, kind in BUFFERS:
        bits = words * width
        totals[kind] = totals.get(kind, 0) + bits
        rows.append((name, f"{words:,}", str(width), bits, kind))
    for label, module in KERNELS:
        stats = build / "hls" / module.split("_")[0] / f"{module}_rtl" / f"{module}.qor.json"
        if not stats.exists():
            sys.exit(f"{stats}: missing (build {module}_rtl first)")
        d = json.loads(stats.read_text())
        for m in d["memories"]:
            if m["kind"] == "port" or m["width"] * m["depth"] == 0:
                continue
            bits = m["width"] * m["depth"]
            totals["kernel-internal"] = totals.get("kernel-internal", 0) + bits
            if bits >= 1000:
                rows.append((f"{label}: {m['name'].split('_i')[0]} ({m['kind']})", f"{m['depth']:,}",
                             str(m["width"]), bits, "kernel-internal"))
        small = sum(m["width"] * m["depth"] for m in d["memories"]
                    if m["kind"] != "port" and m["width"] * m["depth"] < 1000)
        if small:
            rows.append((f"{label}: smaller memories", "", "", small, "kernel-internal"))
    print("| buffer | words | width | bits | kB | kind |")
    print("|---|---|---|---|---|---|")
    for name, words, width, bits, kind in rows:
        print(f"| {name} | {words} | {width} | {bits:,} | {kb(bits):.1f} | {kind} |")
    total = sum(totals.values())
    print()
    print("| kind | bits | kB |")
    print("|---|---|---|")
    for kind, bits in totals.items():
        print(f"| {kind} | {bits:,} | {kb(bits):.1f} |")
    print(f"| **total** | **{total:,}** | **{kb(total):.1f}** |")
    print(f"| paper (Table IV) | | 439.4 (frame buffers 317.6) |")


if __name__ == "__main__":
    main()
