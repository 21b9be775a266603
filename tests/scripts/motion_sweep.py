#!/usr/bin/env python3
"""Plans and certifies motions for every knot of the shared reference table, beyond the
catalog: each row's open-string Gauss code (cut 0) through `knotbench motion CODE
--motion M --json` (the balanced layout, or the paper's where the motion does not
certify there), or with LAYOUT through `--layout LAYOUT`. Prints one line per knot and
motion, with the changes of the target its planner made (tries, flattened, spread,
spread locally, thinner rope) and a summary; docs/motions.md quotes the summary.

usage: python3 tests/scripts/motion_sweep.py build/knotbench ../shared/data/knots_upto10.tsv [MOTION,...] [LAYOUT]
MOTION,... defaults to weave,untangle.
"""
import csv
import json
import subprocess
import sys


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    binary, table = sys.argv[1], sys.argv[2]
    motions = sys.argv[3].split(",") if len(sys.argv) > 3 else ["weave", "untangle"]
    layout = ["--layout", sys.argv[4]] if len(sys.argv) > 4 else []
    with open(table, newline="") as f:
        rows = list(csv.DictReader(f, delimiter="\t"))
    certified = {m: 0 for m in motions}
    failed = {m: [] for m in motions}
    fallbacks = []
    for row in rows:
        for m in motions:
            p = subprocess.run([binary, "motion", row["open_string_gauss"], "--motion", m, "--json"] + layout,
                               capture_output=True, text=True)
            if p.returncode != 0:
                failed[m].append(row["name"])
                print(f"{row['name']} {m}: exit {p.returncode}: {p.stderr.strip()[:160]}")
                continue
            j = json.loads(p.stdout)
            certified[m] += 1
            notes = []
            last = j["attempts"][-1]
            if len(j["attempts"]) > 1:
                notes.append(f"{len(j['attempts'])} tries")
            if last.get("flattened"):
                notes.append("flattened")
            if last.get("spread"):
                notes.append("spread")
            if last.get("local_spreads", 0) > 0:
                notes.append(f"spread locally {last['local_spreads']}x")
            if last.get("rope_scale", 1) != 1:
                notes.append(f"rope {last['rope_scale']:.3g}")
            if j.get("untangle_method") == "pull-through":
                notes.append("pulled through")
            if notes:
                fallbacks.append(f"{row['name']} {m} ({', '.join(notes)})")
            print(f"{row['name']} {m}: regrasps {j['regrasps']} (m = {j['bounds']['weave_regrasps']}), "
                  f"layout {j['layout']}{'; ' + ', '.join(notes) if notes else ''}")
    for m in motions:
        print(f"{m}: {certified[m]} of {len(rows)} certified; failed: {' '.join(failed[m]) or 'none'}")
    print(f"fallbacks: {'; '.join(fallbacks) or 'none'}")


if __name__ == "__main__":
    main()
