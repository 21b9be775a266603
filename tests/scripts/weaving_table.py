#!/usr/bin/env python3
"""Prints the catalog table of docs/weaving.md: WEAVE at cut 0 and at the best cut.

usage: python3 tests/scripts/weaving_table.py build/knotbench [LAYOUT]
LAYOUT (balanced or paper) is the layout ALIGN starts from, balanced by default.
"""
import json
import subprocess
import sys


def run(binary, *args):
    return json.loads(subprocess.run([binary, *args], check=True, capture_output=True, text=True).stdout)


def seqs(w):
    return " ".join("(" + " ".join(str(l) for l in s) + ")" for s in w["sequences"]) or "-"


def aligned(a):
    if "error" in a:
        return "n/a" if "not part of this build" in a["error"] else "layout fails"
    extra = f", {len(a['unaligned'])} left off" if a["unaligned"] else ""
    return f"{a['method']}, {a['segments']} seg (2k−1 = {a['segment_bound']}){extra}"


def main():
    binary = sys.argv[1]
    layout = sys.argv[2] if len(sys.argv) > 2 else "balanced"
    rows = []
    for entry in run(binary, "list", "--json"):
        name = entry["name"]
        r = run(binary, "weave", name, "--layout", layout, "--json")
        w = r["weaving"]
        best = w.get("best_cut")
        best_text = (f"{best['cut']}, {best['end']}, {best['regrasps']}, {seqs(best)}" if best
                     else "(no closed code)")
        rows.append([name, str(r["crossings"]), f"{w['end']}, {w['regrasps']}, {seqs(w)}", w["lemma16"], best_text,
                     aligned(w["aligned"])])
    # The aligned column only once a layout is part of the build.
    header = ["knot", "k", "cut 0: end, m, sequences", "Lemma 16", "best cut: cut, end, m, sequences",
              "aligned (cut 0)"]
    header[-1] = f"aligned ({layout} layout, cut 0)"
    width = len(header) if any(row[-1] != "n/a" for row in rows) else len(header) - 1
    print("| " + " | ".join(header[:width]) + " |")
    print("|" + " --- |" * width)
    for row in rows:
        print("| " + " | ".join(row[:width]) + " |")


if __name__ == "__main__":
    main()
