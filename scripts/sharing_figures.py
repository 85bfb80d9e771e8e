#!/usr/bin/env python3
"""Register and memory bits of rtl_gen kernels with and without sharing.

    scripts/sharing_figures.py BUILD [--rtl-gen OTHER] [KERNEL ...]

For every kernel (default: the chip's 23 kernels plus the back end as one
module) it finds the rtl_gen command of <kernel>.v in BUILD's ninja build,
runs it into a scratch folder as it is, with --no-share-registers and with
--no-share-memories, and prints states, register_bits and memory_bits of
the <kernel>.qor.json as a Markdown table. With --rtl-gen, the same command
also runs on another rtl_gen binary (an older build, say), whose shared
register bits get a column of their own. The build's own outputs are not
touched.
"""
import json
import pathlib
import shlex
import subprocess
import sys
import tempfile

CHIP = """be_dense_solve be_imu_factor be_linearize be_marginalize be_predict be_retract be_solve be_step
be_track be_vision_factor fc_compress fc_decompress fd_score ife_preintegrate fd_detect_small
fd_refine_small fd_select_small ft_pyramid_small ft_track_small gv_mono gv_stereo sm_match_small
ur_remap_small""".split()


def fail(msg):
    print(f"sharing_figures.py: {msg}", file=sys.stderr)
    sys.exit(2)


def rtl_gen_command(build, kernel):
    found = sorted(build.glob(f"**/{kernel}_rtl/{kernel}.v"))
    if not found:
        return None
    target = str(found[0].relative_to(build))
    out = subprocess.run(["ninja", "-C", str(build), "-t", "commands", target],
                         capture_output=True, text=True)
    if out.returncode != 0:
        fail(f"ninja -t commands {target}: {out.stderr.strip()}")
    for line in reversed(out.stdout.splitlines()):
        if "rtl_gen " in line and f"--name {kernel} " in line:
            # "cd DIR && rtl_gen ... && cmake -E cmake_transform_depfile ..."
            parts = [p.strip() for p in line.split("&&")]
            cwd = parts[0][3:] if parts[0].startswith("cd ") else str(build)
            cmd = next(p for p in parts if "rtl_gen " in p)
            return cwd, shlex.split(cmd)
    fail(f"no rtl_gen command for {target}")


def run(cwd, argv, out_dir, extra, binary=None):
    args = list(argv)
    if binary:
        args[0] = binary
    for opt in ("--out", "--depfile"):
        if opt in args:
            i = args.index(opt)
            del args[i:i + 2]
    args[1:1] = ["--out", str(out_dir)] + extra
    r = subprocess.run(args, cwd=cwd, capture_output=True, text=True)
    if r.returncode != 0:
        fail(f"{' '.join(args)}:\n{r.stderr}")
    name = args[args.index("--name") + 1]
    report = json.loads((out_dir / f"{name}.qor.json").read_text())
    if "states" not in report:  # an older rtl_gen: the figures were in .stats.json
        report = json.loads((out_dir / f"{name}.stats.json").read_text())
    return report


def pct(own, shared):
    return f"{100.0 * (own - shared) / own:.0f} %" if own else "0 %"


def main():
    args = sys.argv[1:]
    other = None
    if "--rtl-gen" in args:
        i = args.index("--rtl-gen")
        if i + 1 >= len(args):
            fail("--rtl-gen needs the path of an rtl_gen binary")
        other = str(pathlib.Path(args[i + 1]).resolve())
        if not pathlib.Path(other).is_file():
            fail(f"--rtl-gen {other}: no such file")
        del args[i:i + 2]
    if not args:
        fail("usage: sharing_figures.py BUILD [--rtl-gen OTHER] [KERNEL ...]")
    build = pathlib.Path(args[0]).resolve()
    if not (build / "build.ninja").exists():
        fail(f"{build}: not a ninja build folder (no build.ninja)")
    kernels = args[1:] or CHIP + ["be_module"]
    if other:
        print("| kernel | states | register bits, own | shared (--rtl-gen) | shared | saved "
              "| memory bits, own RAMs | shared | saved |")
        print("|---|---:|---:|---:|---:|---:|---:|---:|---:|")
    else:
        print("| kernel | states | register bits, own | shared | saved | memory bits, own RAMs | shared | saved |")
        print("|---|---:|---:|---:|---:|---:|---:|---:|")
    tot_own = tot_shared = tot_other = tot_mown = tot_mshared = 0
    with tempfile.TemporaryDirectory(prefix="navion_sharing_figures_") as tmp:
        for k in kernels:
            cmd = rtl_gen_command(build, k)
            if cmd is None:
                print(f"sharing_figures.py: {k}: not in {build} (skipped)", file=sys.stderr)
                continue
            cwd, argv = cmd
            a = run(cwd, argv, pathlib.Path(tmp) / f"{k}_s", [])
            b = run(cwd, argv, pathlib.Path(tmp) / f"{k}_n", ["--no-share-registers"])
            m = run(cwd, argv, pathlib.Path(tmp) / f"{k}_m", ["--no-share-memories"])
            for x, what in ((b, "registers"), (m, "memories")):
                if a["states"] != x["states"]:
                    fail(f"{k}: {a['states']} states shared, {x['states']} with own {what}: "
                         "sharing changed the schedule")
            own, shared = b["register_bits"], a["register_bits"]
            col = ""
            if other:
                c = run(cwd, argv, pathlib.Path(tmp) / f"{k}_o", [], other)
                if c["states"] != a["states"]:
                    fail(f"{k}: {c['states']} states with {other}, {a['states']} with the build's rtl_gen")
                col = f" {c['register_bits']:,} |"
                if k in CHIP:
                    tot_other += c["register_bits"]
            mown, mshared = m["memory_bits"], a["memory_bits"]
            if k in CHIP:
                tot_own += own
                tot_shared += shared
                tot_mown += mown
                tot_mshared += mshared
            print(f"| `{k}` | {a['states']:,} | {own:,} |{col} {shared:,} | {pct(own, shared)} | "
                  f"{mown:,} | {mshared:,} | {pct(mown, mshared)} |", flush=True)
    if tot_own:
        col = f" {tot_other:,} |" if other else ""
        print(f"| the chip's kernels | | {tot_own:,} |{col} {tot_shared:,} | {pct(tot_own, tot_shared)} | "
              f"{tot_mown:,} | {tot_mshared:,} | {pct(tot_mown, tot_mshared)} |")


if __name__ == "__main__":
    main()
