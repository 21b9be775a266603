#!/usr/bin/env python3
"""Prints the fixed-finger table of docs/motions.md: every catalog knot folded with fixed
fingers (Theorem 12) as `knotbench motion KNOT --motion fold-fixed` plans it without a
layout (on the minimal and compact layouts, the fewer links kept), beside the links on
the paper layout, 3S of its own target, 6k − 3 and the paper's figures.

usage: python3 tests/scripts/fold_fixed_table.py build/knotbench
"""
import json
import subprocess
import sys

PAPER = {"3_1": "7", "double-coin-paper": "18"}  # §4.1


def motion(binary, knot, layout=None):
    cmd = [binary, "motion", knot, "--motion", "fold-fixed", "--json"]
    if layout:
        cmd += ["--layout", layout]
    p = subprocess.run(cmd, capture_output=True, text=True)
    return json.loads(p.stdout) if p.returncode == 0 else None


def main():
    binary = sys.argv[1]
    listing = subprocess.run([binary, "list", "--json"], capture_output=True, text=True).stdout
    names = [e["name"] for e in json.loads(listing)]
    print("| knot | k | layout | S | links | 3S | on the paper layout | 6k − 3 | the paper's |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- | --- |")
    for name in names:
        ours = motion(binary, name)
        paper = motion(binary, name, "paper")
        if ours is None:
            print(f"| {name} | | | | fails | | | | |")
            continue
        b = ours["bounds"]
        k = (b["fold_fixed_links"] + 3) // 6
        s = b["target_links"]
        print(f"| {name} | {k} | {ours['layout']} | {s} | {ours['links']} | {3 * s} | "
              f"{paper['links'] if paper else '—'} | {6 * k - 3} | {PAPER.get(name, '')} |")


if __name__ == "__main__":
    main()
