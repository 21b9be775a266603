#!/usr/bin/env python3
"""Prints the table of docs/weaving.md, "ALIGN's method per catalog knot": for every catalog
knot and both layouts, which method ALIGN used for the first weaving sequence at cut 0,
Algorithm 5's figures or why it fell back, and the plain result's segments against
Lemma 18's 2k - 1 (the geometry the tying motions plan on).

usage: python3 tests/scripts/align_table.py build/knotbench
"""
import json
import re
import subprocess
import sys

LAYOUTS = ["paper", "balanced"]


def run(binary, *args):
    p = subprocess.run([binary, *args], capture_output=True, text=True)
    return json.loads(p.stdout) if p.returncode == 0 else None


def why(error):
    """A short form of Algorithm 5's error."""
    if "step 3" in error:
        return "no turn at a joint"
    if "extra segments" in error:
        return "no room for Lemma 18's extra segment"
    if "out of order" in error:
        return "projections out of order"
    if "step 1" in error:
        return "step 1 not certified"
    if "too tight" in error:
        return "below the quality floor"
    if "one crossing" in error:
        return "one crossing: no chord"
    return re.sub(r"\s+", " ", error)[:40]


def cell(a):
    if a is None:
        return "layout fails"
    if a["method"] == "algorithm5":
        e, j, c = a["extreme_segments"], a["joints"], a["connections"]
        return (f"algorithm5: {e} extreme segment{'s' * (e != 1)}, {j} joint{'s' * (j != 1)}, "
                f"{c} connection{'s' * (c != 1)}; {a['segments']} seg")
    return f"straightened ({why(a.get('algorithm5_error', ''))}); {a['segments']} seg"


def main():
    binary = sys.argv[1]
    names = [e["name"] for e in run(binary, "list", "--json") if e["catalog"]]
    counts = {layout: {"algorithm5": 0, "straightened": 0} for layout in LAYOUTS}
    rows = []
    for name in names:
        cells, k = [], None
        for layout in LAYOUTS:
            r = run(binary, "weave", name, "--layout", layout, "--plain", "--json")
            a = r["weaving"]["aligned"] if r else None
            if a is not None and "error" in a:
                a = None
            if r:
                k = r["crossings"]
            if a:
                counts[layout][a["method"]] += 1
            cells.append(cell(a))
        rows.append([name, f"{2 * k - 1}" if k else ""] + cells)
    print("| knot | 2k − 1 | paper layout | balanced layout |")
    print("| --- | --- | --- | --- |")
    for row in rows:
        print("| " + " | ".join(row) + " |")
    print()
    for layout in LAYOUTS:
        c = counts[layout]
        print(f"- {layout} layout: algorithm5 {c['algorithm5']}, straightened {c['straightened']}")


if __name__ == "__main__":
    main()
