#!/usr/bin/env python3
"""The adapted-configuration table (the paper's "VIO independent parameters
per sequence") from `navion adapt` results (adapt.json), as Markdown; with
--doc, written into that page between the markers
<!-- adapt-table begin --> and <!-- adapt-table end --> (atomically).

    python3 scripts/adapt_table.py out/adapt/*/adapt.json [--doc docs/results.md]
"""
import argparse
import json
import os
import sys
import tempfile

BEGIN, END = "<!-- adapt-table begin -->", "<!-- adapt-table end -->"


def fmt(v, spec):
    return "—" if v is None else format(v, spec)


def table(results):
    keys = []
    for r in results:
        for k in r["space"]:
            if k not in keys:
                keys.append(k)
    head = ["sequence", "target (judged on)"] + [f"`{k}`" for k in keys] + [
        "error %", "error % at max", "M cycles/frame", "at max", "saving"]
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for r in results:
        ch, mx = r["chosen"], r["maximum"]
        params = ch.get("parameters", {}) if r["feasible"] else {}
        row = [f"`{r['dataset']}`", f"{r['target_error_pct']:g} % ({r['judged_on']} of {r['seeds']})"]
        row += [params.get(k, "—") if r["feasible"] else "—" for k in keys]
        row += [fmt(ch["error_pct"] if r["feasible"] else None, ".3f"),
                fmt(mx["error_pct"], ".3f"),
                fmt(ch["cost_cycles_per_frame"] / 1e6 if r["feasible"] else None, ".3f"),
                fmt(mx["cost_cycles_per_frame"] / 1e6 if mx["cost_cycles_per_frame"] else None, ".3f"),
                (fmt(r["saving_pct"], ".1f") + " %") if r["feasible"] else "target missed at max"]
        lines.append("| " + " | ".join(row) + " |")
    return "\n".join(lines) + "\n"


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("results", nargs="+")
    ap.add_argument("--doc")
    a = ap.parse_args()
    results = []
    for p in a.results:
        with open(p) as f:
            results.append(json.load(f))
    t = table(results)
    if not a.doc:
        sys.stdout.write(t)
        return
    with open(a.doc) as f:
        doc = f.read()
    if BEGIN not in doc or END not in doc:
        sys.exit(f"{a.doc}: no {BEGIN} ... {END} markers")
    new = doc[: doc.index(BEGIN) + len(BEGIN)] + "\n" + t + doc[doc.index(END):]
    fd, tmp = tempfile.mkstemp(dir=os.path.dirname(os.path.abspath(a.doc)))
    with os.fdopen(fd, "w") as f:
        f.write(new)
    os.chmod(tmp, 0o644)
    os.replace(tmp, a.doc)
    print(f"{a.doc}: adapted table of {len(results)} sequences")


if __name__ == "__main__":
    main()
