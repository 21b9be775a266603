#!/usr/bin/env python3
"""Prints the table of docs/diagrams.md ("The minimal layout"): for every knot of the shared
table cut at pass 0, the segments of the minimal and compact layouts beside Lemma 4's
lower bound and Lemma 9's 2k − 1, from `knotbench analyze CODE --layout L --json`.

usage: python3 tests/scripts/minimal_table.py build/knotbench ../shared/data/knots_upto10.tsv
"""
import csv
import json
import math
import subprocess
import sys


def segments(binary, code, layout):
    p = subprocess.run([binary, "analyze", code, "--layout", layout, "--json"], capture_output=True, text=True)
    if p.returncode != 0:
        return None
    return json.loads(p.stdout)["layout"]


def main():
    binary, table = sys.argv[1], sys.argv[2]
    rows = list(csv.DictReader(open(table), delimiter="\t"))
    print("| knot | k | Lemma 4 | minimal | compact | 2k − 1 | minimal: angle, clearance |")
    print("| --- | --- | --- | --- | --- | --- | --- |")
    for row in rows:
        k = int(row["crossings"])
        lower = math.ceil((3 + math.sqrt(8 * k + 1)) / 2)
        m = segments(binary, row["open_string_gauss"], "minimal")
        c = segments(binary, row["open_string_gauss"], "compact")
        ms = m["segments"] if m else "fails"
        cs = c["segments"] if c else "fails"
        quality = f"{m['min_crossing_angle_deg']:.0f}°, {m['min_clearance']:.3f}" if m else ""
        print(f"| {row['name']} | {k} | {lower} | {ms} | {cs} | {2 * k - 1} | {quality} |", flush=True)


if __name__ == "__main__":
    main()
