#!/usr/bin/env python3
"""Plain module names in a Yosys netlist, in place.

    netlist_names.py NETLIST.v

Yosys names a parameterized module `\\$paramod\\navion_mul\\W=s32'...01000000`;
this rewrites every such escaped name to `navion_mul__W64` (parameters in
decimal), definitions and instances alike, so that every tool downstream
reads the netlist. Prints "old<TAB>new" for each renamed module.
"""
import re
import sys


def plain(name):
    body = name[len("$paramod"):] if name.startswith("$paramod") else name
    body = re.sub(r"s?\d+'([01]+)", lambda m: str(int(m.group(1), 2)), body)
    parts = [p for p in body.split("\\") if p]
    base, params = parts[0], [re.sub(r"\W", "", p) for p in parts[1:]]
    return re.sub(r"\W", "_", "__".join([base] + params))


def main():
    path = sys.argv[1]
    text = open(path).read()
    names = sorted(set(re.findall(r"^module \\(\S+)", text, re.M)), key=len, reverse=True)
    for old in names:
        new = plain(old)
        text = text.replace("\\" + old + " ", new + " ")
        print(f"{old}\t{new}")
    with open(path + ".tmp", "w") as f:
        f.write(text)
    import os
    os.replace(path + ".tmp", path)


if __name__ == "__main__":
    main()
