#!/usr/bin/env python3
"""Writes data/cylinder_default.obj and data/cone_default.obj: Blender 3.4's default
cylinder and cone (Add > Mesh with the default settings), y up.

Run from the repository root: python3 data/tools/make_blender_primitives.py (deterministic).

Both have 32 vertices around, radius 1, depth 2 (y from -1 to 1) and n-gon caps
(Blender's default Cap Fill Type N-Gon): the cylinder one row of 32 side quads between
two 32-gons, the cone 32 side triangles from its apex to a 32-gon base. Neither has a
polar configuration as made: `polar_refine --prepare-poles` pokes the n-gons and inserts
the new links (issue 19), and the report lists what it did.
"""
import math
import os

N = 32
HERE = os.path.dirname(os.path.abspath(__file__))


def rim(y, verts):
    first = len(verts) + 1
    for h in range(N):
        a = 2 * math.pi * h / N
        verts.append((math.cos(a), y, -math.sin(a)))  # counter-clockwise seen from +y
    return [first + h for h in range(N)]


def write(name, verts, faces, note):
    path = os.path.join(HERE, "..", name)
    with open(path + ".tmp", "w") as f:
        f.write("# %s: made by data/tools/make_blender_primitives.py; y up; %s\n" % (name, note))
        for p in verts:
            f.write("v %.9f %.9f %.9f\n" % p)
        for face in faces:
            f.write("f " + " ".join(str(v) for v in face) + "\n")
    os.replace(path + ".tmp", path)


def main():
    verts, faces = [], []
    top, bottom = rim(1.0, verts), rim(-1.0, verts)
    for h in range(N):
        faces.append((top[h], bottom[h], bottom[(h + 1) % N], top[(h + 1) % N]))
    faces.append(tuple(top))
    faces.append(tuple(reversed(bottom)))
    write("cylinder_default.obj", verts, faces,
          "Blender's default cylinder: 32 segments, n-gon caps, one row of side quads")

    verts, faces = [], []
    base = rim(-1.0, verts)
    verts.append((0.0, 1.0, 0.0))
    apex = len(verts)
    for h in range(N):
        faces.append((apex, base[h], base[(h + 1) % N]))
    faces.append(tuple(reversed(base)))
    write("cone_default.obj", verts, faces,
          "Blender's default cone: 32 segments, an n-gon base, no side cuts")


if __name__ == "__main__":
    main()
