#!/usr/bin/env python3
"""Writes data/dome_uv.obj: a polar dome whose UVs are a planar projection from above.

Run from the repository root: python3 data/tools/make_uv_dome.py (deterministic).

A spherical cap (radius 1, polar angle 0..70 degrees) around the +z axis (z is
up: view it with --up z): a valence-12 triangle fan at the pole and six rings of
quads, 85 vertices, 84 faces, an open rim. Its one UV island is the (x, y) of
the control points scaled into the unit square, u = (x / s + 1) / 2,
v = (y / s + 1) / 2 with s the rim radius: every vertex has one value in all its
faces, so the channel is continuous over the polar configuration and the C2PS
rules act on the UVs exactly as on the positions (affine in (x, y)).
"""
import math
import os

N, RINGS, CAP = 12, 6, math.radians(70.0)
OUT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "dome_uv.obj")


def main():
    verts = [(0.0, 0.0, 1.0)]
    rings = []
    for k in range(1, RINGS + 2):  # ring 1 (the 1-link) .. ring 7 (the rim)
        theta = CAP * k / (RINGS + 1)
        ring = []
        for h in range(N):
            phi = 2.0 * math.pi * h / N
            ring.append(len(verts))
            verts.append((math.sin(theta) * math.cos(phi), math.sin(theta) * math.sin(phi),
                          math.cos(theta)))
        rings.append(ring)
    faces = [(0, rings[0][h], rings[0][(h + 1) % N]) for h in range(N)]  # counter-clockwise from +z
    for r0, r1 in zip(rings, rings[1:]):
        faces += [(r0[h], r1[h], r1[(h + 1) % N], r0[(h + 1) % N]) for h in range(N)]
    s = math.sin(CAP)
    with open(OUT + ".tmp", "w") as f:
        f.write("# dome_uv.obj: made by data/tools/make_uv_dome.py; z up, a valence-%d pole,\n"
                "# %d quad rings; UVs = ((x, y) / %.6f + 1) / 2, one island, continuous at the pole\n"
                % (N, RINGS, s))
        for p in verts:
            f.write("v %.9f %.9f %.9f\n" % p)
        for p in verts:
            f.write("vt %.9f %.9f\n" % ((p[0] / s + 1) / 2, (p[1] / s + 1) / 2))
        for face in faces:
            f.write("f " + " ".join("%d/%d" % (i + 1, i + 1) for i in face) + "\n")
    os.replace(OUT + ".tmp", OUT)
    print("make_uv_dome: %d vertices, %d faces -> %s" % (len(verts), len(faces), OUT))


if __name__ == "__main__":
    main()
