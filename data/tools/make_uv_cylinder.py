#!/usr/bin/env python3
"""Writes data/cylinder_uv.obj: a closed cylinder whose triangle-fan caps are UV islands.

Run from the repository root: python3 data/tools/make_uv_cylinder.py (deterministic).

Radius 1, y from -1 to 1 (y up), 12 segments, six rings of vertices on the side (five
bands of quads), each end closed by a valence-12 triangle fan: two polar
configurations, the rim their 1-link. UVs in three islands: the side unrolled
(u = segment / 12 with a u-seam, v = 0.05 + (y + 1) / 4), and each cap projected
onto its plane as a disk of radius 0.2 of its own (centres (0.25, 0.8) and
(0.75, 0.8)). Each rim vertex has two UV values (the cap's and the side's): the
channel has a seam on the 1-link of both poles, where far_polar refines it by Far's
face-varying rules (seams kept), not by the C2PS rules.
"""
import math
import os

N, RINGS = 12, 6
OUT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "cylinder_uv.obj")


def main():
    verts, uvs, faces = [], [], []

    def vert(p):
        verts.append(p)
        return len(verts)  # 1-based

    def uv(t):
        uvs.append(t)
        return len(uvs)

    ys = [1.0 - 2.0 * k / (RINGS - 1) for k in range(RINGS)]  # top rim .. bottom rim
    ring = [[vert((math.cos(2 * math.pi * h / N), y, -math.sin(2 * math.pi * h / N)))
             for h in range(N)] for y in ys]
    side = [[uv((h / N, 0.05 + (y + 1) / 4)) for h in range(N + 1)] for y in ys]
    # Side quads, counter-clockwise seen from outside (h grows counter-clockwise from +y).
    for k in range(RINGS - 1):
        for h in range(N):
            a, b = (ring[k][h], side[k][h]), (ring[k + 1][h], side[k + 1][h])
            c = (ring[k + 1][(h + 1) % N], side[k + 1][h + 1])
            d = (ring[k][(h + 1) % N], side[k][h + 1])
            faces.append((a, b, c, d))
    # Caps: a pole and its fan; the UV disk is the cap seen from outside.
    for top, rim, centre in ((True, ring[0], (0.25, 0.8)), (False, ring[-1], (0.75, 0.8))):
        y = ys[0] if top else ys[-1]
        pole = (vert((0.0, y, 0.0)), uv(centre))
        disk = []
        for h in range(N):
            x, z = verts[rim[h] - 1][0], verts[rim[h] - 1][2]
            disk.append((rim[h], uv((centre[0] + 0.2 * x, centre[1] + 0.2 * (-z if top else z)))))
        for h in range(N):
            a, b = disk[h], disk[(h + 1) % N]
            faces.append((pole, a, b) if top else (pole, b, a))
    with open(OUT + ".tmp", "w") as f:
        f.write("# cylinder_uv.obj: made by data/tools/make_uv_cylinder.py; y up, two valence-%d\n"
                "# caps, %d side rings; UV islands: the side (a u-seam) and each cap (a disk)\n"
                % (N, RINGS))
        for p in verts:
            f.write("v %.9f %.9f %.9f\n" % p)
        for t in uvs:
            f.write("vt %.9f %.9f\n" % t)
        for face in faces:
            f.write("f " + " ".join("%d/%d" % c for c in face) + "\n")
    os.replace(OUT + ".tmp", OUT)
    print("make_uv_cylinder: %d vertices, %d faces, %d UVs -> %s"
          % (len(verts), len(faces), len(uvs), OUT))


if __name__ == "__main__":
    main()
