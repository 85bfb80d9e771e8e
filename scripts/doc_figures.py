#!/usr/bin/env python3
"""Rewrites the generated figure tables of the docs from a build's reports.

A doc marks a generated region with two comment lines:

    <!-- figures: kernels-qor sources=hls -->
    | kernel | top | states | ... |
    <!-- /figures -->

and this script replaces the lines between them with the table the build's
reports give. Regions:

  kernels-qor [kernels=GLOB,...] [sources=DIR] [measured=yes]
      one row per kernel: top, FSM states, register bits, memory bits, the
      II of its labelled loops (p = pipelined; unlabelled loop_<line> loops
      are in kernel-loops) and scheduled cycles (rtl_gen's path analysis).
      kernels: module names or shell patterns (default all);
      sources: only kernels with a source file under a directory of that
      name (sources=hls: the chip's kernels, not rtl_gen's test kernels);
      measured=yes: a column of measured cycles (co-simulation with
      NAVION_QOR_DIR set; "-" where none was recorded), so the region then
      also depends on which co-simulations ran.
  kernel-loops kernel=NAME
      the loops of one kernel: location, trip count, II, pipelined, pipeline
      depth, cycles.

Reports read (every kernel that rtl_gen compiled in the build is found by
globbing, so the kernel list needs no edit when kernels are added or
renamed):

  <build>/**/<n>.qor.json       rtl_gen's one report per kernel: states,
                                register and memory bits, latency (scheduled
                                cycles), the loop nests (trip counts,
                                location), the scheduler's pipelines (II,
                                depth, reason), the top
  <n>.measured.json             the rtl:: wrappers with NAVION_QOR_DIR set
                                (rtl_gen/runtime/navion/qor_record.cpp); looked
                                for in --measured DIR (repeatable), default
                                <build>/qor, then next to the report

Usage:
  scripts/doc_figures.py --build build/clang           rewrite the regions
  scripts/doc_figures.py --build build/clang --check   exit 1 naming each
                                                       stale region

Exit status: 0 up to date (or rewritten); 1 a region differs (--check);
2 bad markers, missing or malformed reports (the message names the file and,
for a doc, the line).
"""

import argparse
import fnmatch
import json
import os
import re
import sys
import tempfile

BEGIN = re.compile(r"^<!--\s*figures:\s*(?P<spec>.*?)\s*-->\s*$")
END = re.compile(r"^<!--\s*/figures\s*-->\s*$")
SKIP_DIRS = {"obj", "CMakeFiles", ".git", "qor"}
UNLABELLED = re.compile(r"^loop_[0-9]+(_[0-9]+)?$")


class InputError(Exception):
    """A doc, a report or an option that cannot be used; the text names it."""


def grouped(v):
    return f"{v:,}"


def load_json(path, what):
    try:
        with open(path, encoding="utf-8") as f:
            return json.load(f)
    except FileNotFoundError:
        raise InputError(f"{path}: {what} not found") from None
    except json.JSONDecodeError as e:
        raise InputError(f"{path}: not valid JSON: {e}") from None


def field(data, path, key, kinds=(int,)):
    """data[key], checked to be of one of `kinds`; the error names file and field."""
    if not isinstance(data, dict) or key not in data:
        raise InputError(f"{path}: field '{key}' missing")
    value = data[key]
    if not isinstance(value, kinds) or isinstance(value, bool) and bool not in kinds:
        raise InputError(f"{path}: field '{key}' is {json.dumps(value)}, expected "
                         + " or ".join(k.__name__ for k in kinds))
    return value


class Kernel:
    """One kernel's figures, from its qor.json and measured.json."""

    def __init__(self, build, qor_path, measured_dirs):
        self.qor_path = qor_path
        self.directory = os.path.dirname(qor_path)
        self.relative_dir = os.path.relpath(self.directory, build)
        qor = load_json(qor_path, "QoR report")
        if qor.get("format") != "navion-qor-1":
            raise InputError(f"{qor_path}: field 'format' is {json.dumps(qor.get('format'))}, "
                             "expected \"navion-qor-1\"")
        self.module = field(qor, qor_path, "module", (str,))
        kernel = field(qor, qor_path, "kernel", (dict,))
        self.top = field(kernel, qor_path + ": kernel", "top", (str,))
        self.sources = [str(s) for s in kernel.get("sources", [])]
        self.states = field(qor, qor_path, "states")
        self.register_bits = field(qor, qor_path, "register_bits")
        self.memory_bits = field(qor, qor_path, "memory_bits")
        latency = field(qor, qor_path, "latency", (dict,))
        self.scheduled = field(latency, qor_path + ": latency", "scheduled_cycles",
                               (int, type(None)))
        self.scheduled_min = field(latency, qor_path + ": latency", "scheduled_min_cycles",
                                   (int, type(None)))
        self.loops = self._merge_loops(qor)
        self.measured = None
        for d in measured_dirs + [self.directory]:
            p = os.path.join(d, self.module + ".measured.json")
            if os.path.exists(p):
                m = load_json(p, "measurement")
                self.measured = (field(m, p, "cycles_min"), field(m, p, "cycles_max"))
                break

    def _merge_loops(self, qor):
        # The scheduler's figures ("pipelines") win over the ones the
        # QoR report derives from the FSM, as in rtl_gen_qor (qor_tool.cpp).
        loops = []
        for i, l in enumerate(field(qor, self.qor_path, "loops", (list,))):
            where = f"{self.qor_path}: loops[{i}]"
            loops.append({
                "name": field(l, where, "name", (str,)),
                "location": os.path.basename(str(l.get("location", ""))),
                "trip_count": l.get("trip_count"),
                "ii": l.get("ii_achieved"),
                "pipelined": bool(l.get("pipelined", False)),
                "depth": None,
                "cycles": l.get("cycles"),
            })
        seen = {}
        for i, s in enumerate(field(qor, self.qor_path, "pipelines", (list,))):
            where = f"{self.qor_path}: pipelines[{i}]"
            name = field(s, where, "name", (str,))
            location = os.path.basename(str(s.get("location", "")))
            # A loop inlined twice is named twice in "pipelines"; "loops"
            # numbers the copies name, name_2, name_3 ... in the same order.
            seen[name] = seen.get(name, 0) + 1
            copy = name if seen[name] == 1 else f"{name}_{seen[name]}"
            target = next((l for l in loops if l["name"] == copy), None)
            if target is None:
                target = next((l for l in loops if l["name"] == name), None)
            if target is None:
                target = next((l for l in loops if location and l["location"] == location), None)
            if target is None:
                target = {"name": name, "location": location, "trip_count": None,
                          "ii": None, "pipelined": False, "depth": None, "cycles": None}
                loops.append(target)
            ii = field(s, where, "ii_achieved")
            target["pipelined"] = bool(s.get("pipelined", False))
            if target["pipelined"] or target["ii"] is None:
                target["ii"] = ii
            if target["trip_count"] is None and isinstance(s.get("trip_count"), int):
                target["trip_count"] = s["trip_count"]
            if target["pipelined"]:
                target["depth"] = field(s, where, "depth")
                trip = target["trip_count"]
                if isinstance(trip, int) and trip > 0:
                    target["cycles"] = (trip - 1) * ii + target["depth"]
        return loops

    def has_source_under(self, directory):
        return any(("/" + directory + "/") in ("/" + s.replace(os.sep, "/")) for s in self.sources)


def find_kernels(build, measured_dirs):
    if not os.path.isdir(build):
        raise InputError(f"{build}: build directory not found")
    found = []
    for root, dirs, files in os.walk(build):
        dirs[:] = sorted(d for d in dirs if d not in SKIP_DIRS)
        for f in sorted(files):
            if f.endswith(".qor.json"):
                found.append(Kernel(build, os.path.join(root, f), measured_dirs))
    found.sort(key=lambda k: (k.module, k.relative_dir))
    return found


def cycles_cell(k):
    if k.scheduled is None:
        return "data-dep."
    if k.scheduled_min is not None and k.scheduled_min != k.scheduled:
        return f"{grouped(k.scheduled_min)}-{grouped(k.scheduled)}"
    return grouped(k.scheduled)


def measured_cell(k):
    if k.measured is None:
        return "-"
    lo, hi = k.measured
    return grouped(lo) if lo == hi else f"{grouped(lo)}-{grouped(hi)}"


def ii_cell(loop):
    if loop["ii"] is None:
        return "?"
    return f"{loop['ii']}{'p' if loop['pipelined'] else ''}"


def table(head, align, rows):
    out = ["| " + " | ".join(head) + " |",
           "|" + "".join("---:|" if a == "r" else "---|" for a in align)]
    out += ["| " + " | ".join(r) + " |" for r in rows]
    return out


def parse_spec(spec, where):
    words = spec.split()
    if not words:
        raise InputError(f"{where}: 'figures:' names no region")
    args = {}
    for w in words[1:]:
        if "=" not in w:
            raise InputError(f"{where}: region argument '{w}' is not KEY=VALUE")
        key, value = w.split("=", 1)
        args[key] = value
    return words[0], args


def check_args(name, args, allowed, where):
    for key in args:
        if key not in allowed:
            raise InputError(f"{where}: region '{name}' has no argument '{key}' "
                             f"(it takes {', '.join(sorted(allowed)) or 'none'})")


def labelled_loops(k):
    return " ".join(f"{l['name']}={ii_cell(l)}" for l in k.loops
                    if not UNLABELLED.match(l["name"])) or "-"


def region_kernels_qor(args, kernels, where, build):
    check_args("kernels-qor", args, {"kernels", "sources", "measured"}, where)
    if args.get("measured", "yes") not in ("yes", "no"):
        raise InputError(f"{where}: region 'kernels-qor': measured must be yes or no "
                         f"(got '{args['measured']}')")
    with_measured = args.get("measured") == "yes"
    patterns = args["kernels"].split(",") if "kernels" in args else []
    chosen = [k for k in kernels
              if (not patterns or any(fnmatch.fnmatchcase(k.module, p) for p in patterns))
              and ("sources" not in args or k.has_source_under(args["sources"]))]
    if not chosen:
        raise InputError(f"{where}: region 'kernels-qor {' '.join(f'{a}={v}' for a, v in args.items())}'"
                         f" matches no <n>.qor.json under {build} (build the kernels first)")
    def row(k):
        return [k.top, grouped(k.states), grouped(k.register_bits), grouped(k.memory_bits),
                labelled_loops(k), cycles_cell(k)] + ([measured_cell(k)] if with_measured else [])

    # One row per module; a module built in several directories with
    # different figures gets one row per directory.
    groups = {}
    for k in chosen:
        groups.setdefault(k.module, []).append((k, row(k)))
    rows = []
    for module, built in groups.items():
        if all(r == built[0][1] for _, r in built):
            rows.append([f"`{module}`"] + built[0][1])
        else:
            rows += [[f"`{module}` ({k.relative_dir})"] + r for k, r in built]
    head = ["kernel", "top", "states", "register bits", "memory bits", "labelled loops (II)",
            "scheduled cycles"] + (["measured cycles"] if with_measured else [])
    return table(head, ["l", "l", "r", "r", "r", "l", "r", "r"][:len(head)], rows)


def region_kernel_loops(args, kernels, where, build):
    check_args("kernel-loops", args, {"kernel"}, where)
    if "kernel" not in args:
        raise InputError(f"{where}: region 'kernel-loops' needs kernel=NAME")
    matches = [k for k in kernels if k.module == args["kernel"]]
    if not matches:
        raise InputError(f"{where}: region 'kernel-loops kernel={args['kernel']}': no "
                         f"{args['kernel']}.qor.json under {build} (build the kernel first)")
    if len(matches) > 1 and any(m.loops != matches[0].loops for m in matches[1:]):
        raise InputError(f"{where}: region 'kernel-loops kernel={args['kernel']}': the kernel is "
                         f"built with different loops in "
                         f"{', '.join(m.relative_dir for m in matches)}")
    k = matches[0]

    def num(v):
        return grouped(v) if isinstance(v, int) else "-"

    rows = [[f"`{l['name']}`", l["location"] or "-", num(l["trip_count"]), num(l["ii"]),
             "yes" if l["pipelined"] else "no", num(l["depth"]), num(l["cycles"])]
            for l in k.loops]
    if not rows:
        raise InputError(f"{where}: kernel {k.module} has no loops ({k.qor_path})")
    return table(["loop", "at", "trip count", "II", "pipelined", "pipeline depth", "cycles"],
                 ["l", "l", "r", "r", "l", "r", "r"], rows)


REGIONS = {"kernels-qor": region_kernels_qor, "kernel-loops": region_kernel_loops}


def regions_of(path, lines):
    """(begin index, end index, spec, line number) of every marked region;
    markers inside fenced code blocks (examples) are text."""
    found, start, fenced = [], None, False
    for i, line in enumerate(lines):
        if line.lstrip().startswith("```"):
            fenced = not fenced
            continue
        if fenced:
            continue
        if BEGIN.match(line):
            if start is not None:
                raise InputError(f"{path}:{i + 1}: region opened inside the region of line "
                                 f"{start + 1}")
            start = i
        elif END.match(line):
            if start is None:
                raise InputError(f"{path}:{i + 1}: '<!-- /figures -->' without a region")
            found.append((start, i, BEGIN.match(lines[start]).group("spec"), start + 1))
            start = None
    if start is not None:
        raise InputError(f"{path}:{start + 1}: region has no '<!-- /figures -->'")
    return found


def render(path, text, kernels, build):
    """The doc's text with every region regenerated, and the regions that changed."""
    lines = text.split("\n")
    out, changed, pos = [], [], 0
    for begin, end, spec, lineno in regions_of(path, lines):
        where = f"{path}:{lineno}"
        name, args = parse_spec(spec, where)
        if name not in REGIONS:
            raise InputError(f"{where}: unknown region '{name}' (known: {', '.join(sorted(REGIONS))})")
        body = REGIONS[name](args, kernels, where, build)
        if lines[begin + 1:end] != body:
            changed.append((where, spec, lines[begin + 1:end], body))
        out += lines[pos:begin + 1] + body
        pos = end
    out += lines[pos:]
    return "\n".join(out), changed


def write_atomically(path, text):
    directory = os.path.dirname(os.path.abspath(path))
    fd, tmp = tempfile.mkstemp(prefix=".doc_figures.", dir=directory)
    try:
        with os.fdopen(fd, "w", encoding="utf-8") as f:
            f.write(text)
        os.chmod(tmp, os.stat(path).st_mode & 0o777)
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise


def doc_files(docs):
    if os.path.isfile(docs):
        return [docs]
    if not os.path.isdir(docs):
        raise InputError(f"{docs}: docs directory not found")
    files = []
    for root, dirs, names in os.walk(docs):
        dirs[:] = sorted(dirs)
        files += [os.path.join(root, n) for n in sorted(names) if n.endswith(".md")]
    return files


def main(argv=None):
    here = os.path.dirname(os.path.abspath(__file__))
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--build", required=True, help="build tree whose rtl_gen reports are read")
    p.add_argument("--docs", default=os.path.relpath(os.path.join(os.path.dirname(here), "docs")),
                   help="a doc or a directory of docs (default: the repository's docs/)")
    p.add_argument("--measured", action="append", default=[], metavar="DIR",
                   help="directory of <n>.measured.json (default: <build>/qor)")
    p.add_argument("--check", action="store_true",
                   help="change nothing; exit 1 when a region differs from the reports")
    a = p.parse_args(argv)
    measured = a.measured or [os.path.join(a.build, "qor")]
    try:
        kernels = find_kernels(a.build, measured)
        results = []
        for path in doc_files(a.docs):
            with open(path, encoding="utf-8") as f:
                text = f.read()
            new, changed = render(path, text, kernels, a.build)
            results.append((path, new, changed))
    except InputError as e:
        print(f"doc_figures: {e}", file=sys.stderr)
        return 2
    stale = [(path, c) for path, _, changed in results for c in changed]
    if a.check:
        for path, (where, spec, old, new) in stale:
            print(f"doc_figures: {where}: region '{spec}' differs from the reports in {a.build}",
                  file=sys.stderr)
            old_set = set(old)
            for line in new:
                if line not in old_set:
                    print(f"  expected: {line}", file=sys.stderr)
                    break
        if stale:
            print(f"doc_figures: {len(stale)} stale region(s); run scripts/doc_figures.py "
                  f"--build {a.build} to rewrite them", file=sys.stderr)
            return 1
        return 0
    for path, new, changed in results:
        if changed:
            write_atomically(path, new)
            for where, spec, _, _ in changed:
                print(f"doc_figures: {where}: region '{spec}' rewritten")
    return 0


if __name__ == "__main__":
    sys.exit(main())
