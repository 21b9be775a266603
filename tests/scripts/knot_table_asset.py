#!/usr/bin/env python3
"""Writes assets/knots/knots_upto10.tsv, the built-in knot table, from the reference table
../shared/data/knots_upto10.tsv (KnotInfo's data): KnotInfo's columns as they are, and the
invariants knotbench adds, computed from each PD code by `knotbench info PD --json`
(alexander, determinant, signature). tests/core/codes/builtin_knots_test.cpp checks the
result: the invariants recomputed, |Δ(−1)| = |V(−1)|, the signature's relations.

usage: python3 tests/scripts/knot_table_asset.py build/knotbench ../shared/data/knots_upto10.tsv \\
           > assets/knots/knots_upto10.tsv
"""
import csv
import json
import subprocess
import sys

HEADER = """\
# The prime knots from 3_1 to 10_165 (249 knots), one a line, tab-separated, for knotbench's
# built-in table (core/codes/builtin_knots.cpp embeds this file at build time).
#
# Source: KnotInfo: Table of Knot Invariants, C. Livingston and A. H. Moore. The columns
# name, crossings, alternating, dt_notation, pd_notation and jones_polynomial are KnotInfo's
# values. The rows were cross-checked when the reference table was made: the Jones polynomial
# computed from each PD code equals KnotInfo's (Regina, and a separate Kauffman-bracket
# program), and the hyperbolic volumes match SnapPy's.
#
# Added by knotbench, computed from the PD code (conventions: docs/notation.md, Invariants):
#   alexander_polynomial  Conway-normalised: Δ(1/t) = Δ(t), Δ(1) = 1 (from the Alexander matrix)
#   determinant           |Δ(−1)|, equal to |V(−1)|
#   signature             Gordon–Litherland; the right-handed trefoil has −2
# Regenerate: python3 tests/scripts/knot_table_asset.py build/knotbench ../shared/data/knots_upto10.tsv
"""

COLUMNS = ["name", "crossings", "alternating", "dt_notation", "pd_notation", "jones_polynomial",
           "alexander_polynomial", "determinant", "signature"]


def invariants(binary, pd):
    p = subprocess.run([binary, "info", pd, "--json"], capture_output=True, text=True, check=True)
    j = json.loads(p.stdout)
    return j["alexander"], str(j["determinant"]), str(j["signature"])


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    binary, source = sys.argv[1], sys.argv[2]
    out = sys.stdout
    out.write(HEADER)
    out.write("\t".join(COLUMNS) + "\n")
    with open(source, newline="") as f:
        for row in csv.DictReader(f, delimiter="\t"):
            alexander, determinant, signature = invariants(binary, row["pd_notation"])
            cells = [row["name"], row["crossings"], row["alternating"], row["dt_notation"], row["pd_notation"],
                     row["jones_polynomial_knotinfo"], alexander, determinant, signature]
            out.write("\t".join(cells) + "\n")


if __name__ == "__main__":
    main()
