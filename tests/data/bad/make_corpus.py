#!/usr/bin/env python3
"""Writes the small files of the hostile OBJ corpus (tests/data/bad/).

The files are committed; this script documents how they were made and
regenerates them (python3 tests/data/bad/make_corpus.py). The two large
inputs (a 100 MB line, a valence-100000 pole) are not files here: the
robustness test generates them into a temporary directory.
"""
import math
import os
import random

HERE = os.path.dirname(os.path.abspath(__file__))


def write(name, text, mode="w"):
    with open(os.path.join(HERE, name), mode) as f:
        f.write(text)


def write_valid(name, text):
    """Inputs once refused here that OpenSubdiv Far refines: tests/data/nonmanifold/."""
    with open(os.path.join(HERE, "..", "nonmanifold", name), "w") as f:
        f.write(text)


def fmt(p):
    return "v %.6g %.6g %.6g\n" % p


def sphere(n, rings, header=""):
    """Closed sphere: north pole (vertex 1), `rings` rings of n, south pole."""
    vs = [(0.0, 0.0, 1.0)]
    for i in range(1, rings + 1):
        phi = math.pi * i / (rings + 1)
        for j in range(n):
            t = 2 * math.pi * j / n
            vs.append((math.sin(phi) * math.cos(t), math.sin(phi) * math.sin(t), math.cos(phi)))
    vs.append((0.0, 0.0, -1.0))
    S = len(vs)
    r = lambda i, j: 2 + (i - 1) * n + j % n
    fs = [(1, r(1, j), r(1, j + 1)) for j in range(n)]
    for i in range(1, rings):
        fs += [(r(i, j), r(i + 1, j), r(i + 1, j + 1), r(i, j + 1)) for j in range(n)]
    fs += [(S, r(rings, j + 1), r(rings, j)) for j in range(n)]
    return header + "".join(fmt(v) for v in vs) + "".join(
        "f " + " ".join(map(str, f)) + "\n" for f in fs)


def cap(n, rings, header="", z=lambda r, t: 0.0, open_fan=False):
    """Open polar cap: pole (vertex 1) and `rings` rings of n (the last is the boundary)."""
    vs = [(0.0, 0.0, z(0.0, 0.0))]
    for i in range(1, rings + 1):
        for j in range(n):
            t = 2 * math.pi * j / n
            vs.append((i * math.cos(t), i * math.sin(t), z(float(i), t)))
    r = lambda i, j: 2 + (i - 1) * n + j % n
    fs = [(1, r(1, j), r(1, j + 1)) for j in range(n - (1 if open_fan else 0))]
    for i in range(1, rings):
        fs += [(r(i, j), r(i + 1, j), r(i + 1, j + 1), r(i, j + 1)) for j in range(n)]
    return header + "".join(fmt(v) for v in vs) + "".join(
        "f " + " ".join(map(str, f)) + "\n" for f in fs)


QUAD = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n"

write("empty.obj", "")
write("comments_only.obj", "# nothing but comments\n\n   \t\n# and blanks\n")
rng = random.Random(6)
garbage = bytes(rng.randrange(256) for _ in range(512))
write("binary_garbage.bin", garbage, "wb")
write("binary_no_nul.bin", bytes(b if b not in (0, 10) else 0x80 for b in garbage), "wb")
write("unknown_statement.obj", QUAD + "frobnicate 1 2 3\nf 1 2 3 4\n")
write("face_0_vertices.obj", QUAD + "f\n")
write("face_1_vertex.obj", QUAD + "f 1\n")
write("face_2_vertices.obj", QUAD + "f 1 2\n")
write_valid("face_repeated_vertex.obj", QUAD + "f 1 2 2 3\n")
write("index_zero.obj", QUAD + "f 0 1 2\n")
write("index_negative.obj", QUAD + "f -1 -2 -5\n")
write("index_past_end.obj", QUAD + "f 1 2 5\n")
write("index_huge.obj", QUAD + "f 1 2 99999999999999999999\n")
write("index_bad_token.obj", QUAD + "f 1 2 3x\n")
write("negative_relative.obj", QUAD + "f -4 -3 -2 -1\n")
write("vertex_bad_w.obj", "v 0 0 0 w\nv 1 0 0\nv 1 1 0\nf 1 2 3\n")
write("vertex_too_few.obj", "v 0 0\nv 1 0 0\nv 1 1 0\nf 1 2 3\n")
# Edge 1-2 shared by three triangles.
write_valid("nonmanifold_edge.obj",
      "v 0 0 0\nv 1 0 0\nv 0.5 1 0\nv 0.5 -1 0\nv 0.5 0 1\n"
      "f 1 2 3\nf 2 1 4\nf 1 2 5\n")
# Two triangles meeting at vertex 1 only.
write_valid("bowtie.obj",
      "v 0 0 0\nv 1 0 0\nv 1 1 0\nv -1 0 0\nv -1 -1 0\nf 1 2 3\nf 1 4 5\n")
write_valid("duplicated_face.obj", QUAD + "f 1 2 3 4\nf 1 2 3 4\n")
write_valid("duplicated_face_rotated.obj", QUAD + "f 1 2 3 4\nf 3 4 1 2\n")
write("nan_coordinate.obj", "v 0 0 0\nv nan 0 0\nv 1 1 0\nf 1 2 3\n")
write("inf_coordinate.obj", "v 0 0 0\nv 1 0 0\nv 1 -inf 0\nf 1 2 3\n")
write("overflow_coordinate.obj", "v 0 0 0\nv 1 0 1e999\nv 1 1 0\nf 1 2 3\n")
write("huge_coordinate.obj", "v 0 0 0\nv 1e300 0 0\nv 1 1e300 0\nf 1 2 3\n")
# Zero-area fan: every 1-link vertex sits on the pole (a collapsed cap).
lines = cap(8, 3, "# valence-8 cap whose 1-link collapses onto the pole: zero-area fan triangles\n")
out = []
vi = 0
for ln in lines.splitlines(True):
    if ln.startswith("v "):
        vi += 1
        if 2 <= vi <= 9:
            ln = "v 0 0 0\n"
    out.append(ln)
write("degenerate_fan.obj", "".join(out))
# Collinear fan: the 1-link lies on a line through the pole.
out, vi = [], 0
for ln in lines.splitlines(True):
    if ln.startswith("v "):
        vi += 1
        if 2 <= vi <= 9:
            ln = "v %d 0 0\n" % (vi - 5)
    out.append(ln.replace("collapses onto the pole", "lies on one line"))
write("collinear_fan.obj", "".join(out))
write("pole_on_boundary.obj",
      cap(8, 3, "# a triangle fan with one triangle missing: the pole is on the boundary\n",
          open_fan=True))
write("two_poles_share_1link.obj",
      sphere(8, 1, "# north and south poles share their 1-link (one ring)\n"))
write("pole_2link_is_1link.obj",
      sphere(8, 2, "# two rings: the north pole's 2-link is the south pole's 1-link\n"))
write("two_poles_share_2link.obj",
      sphere(8, 3, "# three rings: both poles have the middle ring as 2-link\n"))
write("valence3.obj", cap(3, 3, "# a valence-3 pole\n", z=lambda r, t: 0.1 * r * r))
write("crease_fan_edge.obj",
      cap(8, 3, "# crease tag on a fan edge (pole - 1-link)\n") + "t crease 2/1/0 0 1 2.0\n")
write("crease_rim_edge.obj",
      cap(8, 3, "# crease tag on a 1-link rim edge\n") + "t crease 2/1/0 1 2 2.0\n")
write("crease_radial_edge.obj",
      cap(8, 3, "# crease tag on a 1-link - 2-link edge\n") + "t crease 2/1/0 1 9 3.0\n")
write("corner_on_pole.obj",
      cap(8, 3, "# corner tag on the pole\n") + "t corner 1/1/0 0 2.0\n")
write("unknown_tags.obj",
      cap(8, 3, "# unknown t tags and hierarchical edits\n") + "t holes 1/0/0 3\n"
      "t vertexedit 1/0/1 0 add\nt faceedit 1/0/1 3 hole\n")
write("tag_bad_counts.obj",
      cap(8, 3, "# tag whose counts overflow\n") + "t crease -1/3/0 0 1\n")
write("tag_count_mismatch.obj", cap(8, 3, "# counts announce 3 values, 2 given\n") +
      "t crease 2/1/0 0 1\n")
write("tag_index_wraps.obj", cap(8, 3, "# crease indices past 2^32 (would wrap to 0 and 1)\n") +
      "t crease 2/1/0 4294967296 4294967297 1.0\n")
write("tag_not_an_edge.obj", cap(8, 3, "# crease on two vertices without an edge\n") +
      "t crease 2/1/0 0 20 1.0\n")
write("tag_huge_sharpness.obj", cap(8, 3, "# sharpness beyond float range\n") +
      "t crease 2/1/0 9 10 1e300\n")
write("isolated_vertex.obj", QUAD + "v 5 5 5\nf 1 2 3 4\n")
