#!/usr/bin/env python3
"""Writes fingertip.ply: the finger marker of knotbench's renders and mesh exports.

A fingertip of radius 1 whose pad touches the origin, the finger running along +z:
a rounded tip, a slightly widening shaft of elliptical section (wider than thick) closed
at the top, and a fingernail on the back (+y) as a flattened ellipsoid. Every part is a
closed surface, so the exports can be 3D printed. Run: python3 make_fingertip.py

Also writes the same fingertip at two coarser levels of detail, fingertip-lod1.ply and
fingertip-lod2.ply, which frames draw where a fingertip covers few pixels
(render/tessellate.hpp, fingertipLevel). The shaft is a cone, so one ring along it gives
the same surface as six.
"""
import math

SEG = 24          # vertices around the finger
TIP_RINGS = 8     # rings over the rounded tip
SHAFT_RINGS = 6   # rings along the shaft
LENGTH = 4.5      # from the tip to the top cap
THICK = 0.88      # section: y radius relative to x radius


def finger(SEG=SEG, TIP_RINGS=TIP_RINGS, SHAFT_RINGS=SHAFT_RINGS):
    verts, norms, faces = [], [], []
    # Profile (z, r, dr/dz-derived normal) from the tip up.
    prof = []
    for i in range(1, TIP_RINGS + 1):
        th = (math.pi / 2) * i / TIP_RINGS
        prof.append((1 - math.cos(th), math.sin(th), (math.sin(th), -math.cos(th))))
    for i in range(1, SHAFT_RINGS + 1):
        z = 1 + (LENGTH - 1) * i / SHAFT_RINGS
        prof.append((z, 1 + 0.08 * (z - 1) / (LENGTH - 1), (1.0, -0.08 / (LENGTH - 1))))
    verts.append((0.0, 0.0, 0.0)); norms.append((0.0, 0.0, -1.0))
    for z, r, (nr, nz) in prof:
        for k in range(SEG):
            a = 2 * math.pi * k / SEG
            c, s = math.cos(a), math.sin(a)
            verts.append((r * c, r * THICK * s, z))
            n = (nr * c / 1.0, nr * s / THICK, nz)
            l = math.sqrt(sum(x * x for x in n))
            norms.append(tuple(x / l for x in n))
    for k in range(SEG):
        faces.append((0, 1 + (k + 1) % SEG, 1 + k))
    for j in range(len(prof) - 1):
        for k in range(SEG):
            k1 = (k + 1) % SEG
            a, b = 1 + j * SEG + k, 1 + j * SEG + k1
            c, d = 1 + (j + 1) * SEG + k1, 1 + (j + 1) * SEG + k
            faces.append((a, b, c)); faces.append((a, c, d))
    # Top cap: its own ring with the cap normal, and a centre vertex.
    top = len(verts)
    z, r, _ = prof[-1]
    for k in range(SEG):
        a = 2 * math.pi * k / SEG
        verts.append((r * math.cos(a), r * THICK * math.sin(a), z)); norms.append((0.0, 0.0, 1.0))
    centre = len(verts)
    verts.append((0.0, 0.0, z)); norms.append((0.0, 0.0, 1.0))
    for k in range(SEG):
        faces.append((centre, top + k, top + (k + 1) % SEG))
    return verts, norms, faces


def nail(rings=8, seg=16):
    verts, norms, faces = [], [], []
    cx, cy, cz = 0.0, 0.80, 1.55
    rx, ry, rz = 0.55, 0.20, 0.80
    verts.append((cx, cy, cz - rz)); norms.append((0.0, 0.0, -1.0))
    for i in range(1, rings):
        th = math.pi * i / rings
        for k in range(seg):
            a = 2 * math.pi * k / seg
            x, y, z = math.sin(th) * math.cos(a), math.sin(th) * math.sin(a), -math.cos(th)
            verts.append((cx + rx * x, cy + ry * y, cz + rz * z))
            n = (x / rx, y / ry, z / rz)
            l = math.sqrt(sum(v * v for v in n))
            norms.append(tuple(v / l for v in n))
    verts.append((cx, cy, cz + rz)); norms.append((0.0, 0.0, 1.0))
    last = len(verts) - 1
    for k in range(seg):
        faces.append((0, 1 + (k + 1) % seg, 1 + k))
    for j in range(rings - 2):
        for k in range(seg):
            k1 = (k + 1) % seg
            a, b = 1 + j * seg + k, 1 + j * seg + k1
            c, d = 1 + (j + 1) * seg + k1, 1 + (j + 1) * seg + k
            faces.append((a, b, c)); faces.append((a, c, d))
    base = 1 + (rings - 2) * seg
    for k in range(seg):
        faces.append((last, base + k, base + (k + 1) % seg))
    return verts, norms, faces


# The levels of detail: file, finger (around, tip rings, shaft rings), nail (rings, around).
LEVELS = [
    ("fingertip.ply", (SEG, TIP_RINGS, SHAFT_RINGS), (8, 16), ""),
    ("fingertip-lod1.ply", (16, 5, 1), (6, 10), " Level of detail 1 (of 0 ... 2)."),
    ("fingertip-lod2.ply", (10, 3, 1), (4, 6), " Level of detail 2 (of 0 ... 2)."),
]


def write(path, finger_args, nail_args, note):
    """ASCII PLY: the finger, then the nail, one mesh. Each part's vertices are listed in
    the order its faces first use them (the order an OBJ import of the same parts gave)."""
    verts, faces = [], []
    for v, n, f in (finger(*finger_args), nail(*nail_args)):
        order = {}
        for face in f:
            for i in face:
                if i not in order:
                    order[i] = len(verts) + len(order)
        first = sorted(order, key=order.get)
        verts += ["%.6f %.6f %.6f %.6f %.6f %.6f" % (v[i] + n[i]) for i in first]
        faces += ["3 %d %d %d" % tuple(order[i] for i in face) for face in f]
    out = ["ply", "format ascii 1.0",
           "comment knotbench fingertip marker, written by make_fingertip.py (do not edit by hand).",
           "comment Radius 1, pad at the origin, finger along +z. Units: one fingertip radius." + note,
           "element vertex %d" % len(verts)]
    out += ["property float " + c for c in ("x", "y", "z", "nx", "ny", "nz")]
    out += ["element face %d" % len(faces), "property list uchar int vertex_indices", "end_header"]
    with open(path + ".tmp", "w") as fh:
        fh.write("\n".join(out + verts + faces) + "\n")
    import os
    os.replace(path + ".tmp", path)


def main():
    for path, finger_args, nail_args, note in LEVELS:
        write(path, finger_args, nail_args, note)


if __name__ == "__main__":
    main()
