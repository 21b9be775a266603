#!/usr/bin/env python3
"""Prints the catalog table of docs/motions.md: every catalog knot folded with sliding
fingers and with fixed fingers, woven and untangled, planned and certified by
`knotbench motion`.

usage: python3 tests/scripts/motion_table.py build/knotbench [MOTION,...]
MOTION,... defaults to fold-sliding,fold-fixed,weave,untangle.

Each motion is planned on the paper layout, or on the balanced one where the paper's
fails (or does not exist), as tests/core/motion/motion_catalog_test.cpp does. The time is the CPU
time of the knotbench runs (user + system), the failed paper attempt included.
"""
import json
import resource
import subprocess
import sys

MOTIONS = ["fold-sliding", "fold-fixed", "weave", "untangle"]


def cpu():
    r = resource.getrusage(resource.RUSAGE_CHILDREN)
    return r.ru_utime + r.ru_stime


def motion(binary, knot, kind, layout):
    p = subprocess.run([binary, "motion", knot, "--motion", kind, "--layout", layout, "--json"],
                       capture_output=True, text=True)
    if p.returncode == 0:
        return json.loads(p.stdout), None
    return None, p.stderr.strip().removeprefix("knotbench: error: ")


def short(errors):
    text = " ".join(errors)
    if "too close for a rope" in text:
        return "squeezed: too close for a rope"
    if "passes through finger" in text:
        return "a finger meets the string"
    if "come within" in text:
        return "the string comes within a diameter"
    return text[:60]


def paper_figure(kind, result):
    b = result["bounds"]
    if kind == "fold-sliding":
        return f"2k = {b['sliding_fingers']} fingers"
    if kind == "fold-fixed":
        return f"6k − 3 = {b['fold_fixed_links']} links, 6k − 2 = {b['fold_fixed_fingers']} fingers"
    return f"m = {b['weave_regrasps']}"


def main():
    binary = sys.argv[1]
    motions = sys.argv[2].split(",") if len(sys.argv) > 2 else MOTIONS
    names = [e["name"] for e in json.loads(subprocess.run([binary, "list", "--json"], check=True,
                                                           capture_output=True, text=True).stdout)
             if e["catalog"]]
    print("| knot | motion | layout | links | fingers | re-grasps | paper's figure | states checked | "
          "min clearance | CPU s |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |")
    for name in names:
        for kind in motions:
            start = cpu()
            result, layout, errors = None, "", []
            for layout in ["paper", "balanced"]:
                result, error = motion(binary, name, kind, layout)
                if result:
                    break
                errors.append(error)
            took = cpu() - start
            if result:
                if "align_method" in result:  # weave, untangle: how ALIGN made the target
                    layout += f" ({result['align_method']}{', readable' if result['align_readable'] else ''})"
                print(f"| {name} | {kind} | {layout} | {result['links']} | {result['fingers_used']} | "
                      f"{result['regrasps']} | {paper_figure(kind, result)} | {result['states_checked']} | "
                      f"{result['min_clearance']:.2f} | {took:.2f} |")
            else:
                print(f"| {name} | {kind} | fails: {short(errors)} | | | | | | | {took:.2f} |")


if __name__ == "__main__":
    main()
