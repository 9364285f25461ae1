#!/usr/bin/python3
"""An independent reader of far_polar stencil files, written from
docs/stencil-format.md alone (struct, zlib; no far_polar code).

It runs polar_refine on meshes with texture coordinates (a dome whose UVs are
its (x, y), continuous at its pole with corners-only interpolation; a UV
sphere with a seam through both poles; OpenSubdiv's catmark_fvar_bound1),
reads every --stencils file it writes (three layouts, float and double) with
the document's checks, evaluates the vertex chain and channel 0's chain in
double, and compares with polar_refine --out: the `v` and `vt` lines, and the
`f v/vt` references. Exit status 0 when all agree, 1 otherwise.

Usage: stencilIOReader_test.py POLAR_REFINE SOURCE_DIR TMPDIR
"""
import math
import os
import struct
import subprocess
import sys
import zlib


class Bad(Exception):
    pass


def check(ok, what):
    if not ok:
        raise Bad(what)


def read_tables(d, pos, n, precision, num_control, buffer_size, what):
    """n tables in evaluation order, checked as a chain (checks 5 and 6)."""
    defined = [True] * num_control + [False] * (buffer_size - num_control)
    tables = []
    for t in range(n):
        ns, nsrc, src, dst, nw = struct.unpack_from("<5I", d, pos)
        pos += 20
        check(src + nsrc <= buffer_size and dst + ns <= buffer_size, f"{what} table {t} range")
        check(all(defined[src:src + nsrc]), f"{what} table {t} reads undefined elements")
        check(ns == 0 or dst >= num_control, f"{what} table {t} writes control points")
        check(ns == 0 or nsrc == 0 or not (dst < src + nsrc and src < dst + ns),
              f"{what} table {t} overlaps")
        check(not any(defined[dst:dst + ns]), f"{what} table {t} rewrites elements")
        sizes = struct.unpack_from(f"<{ns}i", d, pos)
        pos += 4 * ns
        offsets = struct.unpack_from(f"<{ns}i", d, pos)
        pos += 4 * ns
        acc = 0
        for s in range(ns):
            check(sizes[s] >= 0 and offsets[s] == acc, f"{what} table {t} offsets")
            acc += sizes[s]
        check(acc == nw, f"{what} table {t} numWeights")
        indices = struct.unpack_from(f"<{nw}i", d, pos)
        pos += 4 * nw
        check(all(0 <= i < nsrc for i in indices), f"{what} table {t} indices")
        weights = struct.unpack_from(f"<{nw}{'f' if precision == 4 else 'd'}", d, pos)
        pos += precision * nw
        check(all(math.isfinite(w) for w in weights), f"{what} table {t} weights")
        for i in range(dst, dst + ns):
            defined[i] = True
        tables.append((src, dst, sizes, offsets, indices, weights))
    return tables, pos, defined


def evaluate(tables, control, width, buffer_size):
    buf = [[0.0] * width for _ in range(buffer_size)]
    for i, c in enumerate(control):
        buf[i] = list(c)
    for src, dst, sizes, offsets, indices, weights in tables:
        for s in range(len(sizes)):
            acc = [0.0] * width
            for k in range(offsets[s], offsets[s] + sizes[s]):
                w, e = weights[k], buf[src + indices[k]]
                for c in range(width):
                    acc[c] += w * e[c]
            buf[dst + s] = acc
    return buf


def read_file(path, control_points):
    """The file's level-L points, faces, channel 0's level-L values and value
    indices (or None), every check of the document made."""
    d = open(path, "rb").read()
    check(len(d) >= 72 and d[:8] == b"FPSTENCL", "magic")
    version, precision, size, crc = struct.unpack_from("<IIQI", d, 8)
    check(version in (1, 2, 3) and precision in (4, 8) and size == len(d), "version/size")
    check(crc == zlib.crc32(d[28:], zlib.crc32(d[:24]) if version >= 2 else 0), "CRC")
    (layout, level, V0, buffer_size, out_offset, NL, num_tables, has_limit, num_faces,
     num_face_verts, field68) = struct.unpack_from("<11I", d, 28)
    check(layout <= 2 and has_limit <= 1 and level <= 12, "header fields")
    num_channels = field68 if version >= 3 else 0
    check(version >= 3 or field68 == 0, "reserved")
    check(1 <= V0 <= buffer_size and buffer_size - V0 <= len(d) // 8 and
          out_offset + NL <= buffer_size, "buffer layout")
    tables, pos, defined = read_tables(d, 72, num_tables, precision, V0, buffer_size, "vertex")
    check(all(defined[out_offset:out_offset + NL]), "level-L vertices unwritten")
    if has_limit:
        ns, nsrc, src, dst, nw = struct.unpack_from("<5I", d, pos)
        check(ns == NL and dst == 0, "limit table")
        pos += 20 + 8 * ns + (4 + 3 * precision) * nw
    face_sizes = struct.unpack_from(f"<{num_faces}i", d, pos)
    pos += 4 * num_faces
    check(all(s >= 3 for s in face_sizes) and sum(face_sizes) == num_face_verts, "face sizes")
    face_verts = struct.unpack_from(f"<{num_face_verts}i", d, pos)
    pos += 4 * num_face_verts
    check(all(0 <= v < NL for v in face_verts), "face vertices")
    flags = d[pos:pos + num_faces]
    pos += num_faces
    check(all(f == 0 or (f == 1 and face_sizes[i] == 3) for i, f in enumerate(flags)), "flags")
    channels = []
    for c in range(num_channels):
        width, interp, C0, cbuf, cout, CL, ctables, reserved = struct.unpack_from("<8I", d, pos)
        pos += 32
        check(1 <= width <= 64 and interp <= 5 and reserved == 0, f"channel {c} record")
        check(1 <= C0 <= cbuf and cbuf - C0 <= len(d) // 8 and cout + CL <= cbuf,
              f"channel {c} buffer layout")
        flat = struct.unpack_from(f"<{width * C0}d", d, pos)
        pos += 8 * width * C0
        check(all(math.isfinite(x) for x in flat), f"channel {c} control values")
        control = [flat[width * i:width * (i + 1)] for i in range(C0)]
        ct, pos, cdef = read_tables(d, pos, ctables, precision, C0, cbuf, f"channel {c}")
        check(all(cdef[cout:cout + CL]), f"channel {c} level-L values unwritten")
        value_indices = struct.unpack_from(f"<{num_face_verts}i", d, pos)
        pos += 4 * num_face_verts
        check(all(0 <= v < CL for v in value_indices), f"channel {c} value indices")
        values = evaluate(ct, control, width, cbuf)[cout:cout + CL]
        channels.append((values, value_indices))
    check(pos == len(d), "bytes after the last section")
    check(len(control_points) == V0, "control point count")
    points = evaluate(tables, control_points, 3, buffer_size)[out_offset:out_offset + NL]
    return points, face_sizes, face_verts, channels


def read_obj(path):
    v, vt, faces, tex = [], [], [], []
    for line in open(path):
        t = line.split()
        if not t:
            continue
        if t[0] == "v":
            v.append(tuple(float(x) for x in t[1:4]))
        elif t[0] == "vt":
            vt.append(tuple(float(x) for x in t[1:3]))
        elif t[0] == "f":
            faces.append([int(x.split("/")[0]) - 1 for x in t[1:]])
            tex.append([int(x.split("/")[1]) - 1 for x in t[1:]])
    return v, vt, faces, tex


def write_dome(path, n=6, rings=6):
    pts = [(0.0, 0.0, 2.0)]
    for k in range(1, rings + 1):
        for h in range(n):
            a = 2 * math.pi * (h + 0.1 * k) / n
            pts.append((k * math.cos(a), k * math.sin(a), 2 - 0.05 * k * k))
    vid = lambda k, h: 0 if k == 0 else 1 + (k - 1) * n + h % n
    faces = [[0, vid(1, h), vid(1, h + 1)] for h in range(n)]
    faces += [[vid(k, h), vid(k + 1, h), vid(k + 1, h + 1), vid(k, h + 1)]
              for k in range(1, rings) for h in range(n)]
    with open(path, "w") as f:
        f.write("t facevaryinginterpolateboundary 1/0/0 1\n")
        f.writelines("v %.17g %.17g %.17g\n" % p for p in pts)
        f.writelines("vt %.17g %.17g\n" % (p[0], p[1]) for p in pts)
        f.writelines("f " + " ".join("%d/%d" % (i + 1, i + 1) for i in fc) + "\n" for fc in faces)


def write_sphere(path, n=8, rings=6):
    R = rings - 1
    pts = [(0.0, 0.0, 1.0)]
    for i in range(1, R + 1):
        phi = math.pi * i / rings
        pts += [(math.sin(phi) * math.cos(2 * math.pi * j / n),
                 math.sin(phi) * math.sin(2 * math.pi * j / n), math.cos(phi)) for j in range(n)]
    pts.append((0.0, 0.0, -1.0))
    north, south = 0, 1 + R * n
    vid = lambda i, j: 1 + (i - 1) * n + j % n
    grid = lambda i, j: (i - 1) * (n + 1) + j
    uv = [(j / n, 1 - i / rings) for i in range(1, R + 1) for j in range(n + 1)]
    nv = len(uv)
    uv += [((j + 0.5) / n, 1.0) for j in range(n)] + [((j + 0.5) / n, 0.0) for j in range(n)]
    faces = [([north, vid(1, j), vid(1, j + 1)], [nv + j, grid(1, j), grid(1, j + 1)])
             for j in range(n)]
    faces += [([vid(i, j), vid(i + 1, j), vid(i + 1, j + 1), vid(i, j + 1)],
               [grid(i, j), grid(i + 1, j), grid(i + 1, j + 1), grid(i, j + 1)])
              for i in range(1, R) for j in range(n)]
    faces += [([south, vid(R, j + 1), vid(R, j)], [nv + n + j, grid(R, j + 1), grid(R, j)])
              for j in range(n)]
    with open(path, "w") as f:
        f.write("t facevaryinginterpolateboundary 1/0/0 1\n")
        f.writelines("v %.17g %.17g %.17g\n" % p for p in pts)
        f.writelines("vt %.17g %.17g\n" % p for p in uv)
        for fv, ft in faces:
            f.write("f " + " ".join("%d/%d" % (a + 1, b + 1) for a, b in zip(fv, ft)) + "\n")


def max_diff(a, b):
    return max((abs(x - y) for p, q in zip(a, b) for x, y in zip(p, q)), default=0.0)


def main():
    polar_refine, source, tmp = sys.argv[1:4]
    tag = "%s/stencilIOReader_%d_" % (tmp, os.getpid())
    dome, sphere = tag + "dome.obj", tag + "sphere.obj"
    write_dome(dome)
    write_sphere(sphere)
    inputs = [dome, sphere, os.path.join(source, "tests/data/opensubdiv-shapes/catmark_fvar_bound1.obj")]
    failures = 0
    for obj in inputs:
        control = read_obj(obj)[0]
        ref, fps = tag + "ref.obj", tag + "t.fps"
        subprocess.run([polar_refine, obj, "--level", "2", "--out", ref], check=True)
        rv, rvt, rf, rft = read_obj(ref)
        for layout in ([], ["--per-level"], ["--flatten"]):
            for precision, tol in (("float", 1e-6), ("double", 1e-12)):
                flags = layout + ["--precision", precision] + (["--limit"] if layout else [])
                subprocess.run([polar_refine, obj, "--level", "2", "--stencils", fps] + flags,
                               check=True)
                name = "%s %s" % (os.path.basename(obj), " ".join(flags))
                try:
                    points, sizes, verts, channels = read_file(fps, control)
                    check(len(channels) == 1, "one channel")
                    values, value_indices = channels[0]
                    dv, dvt = max_diff(points, rv), max_diff(values, rvt)
                    check(len(points) == len(rv) and dv < tol, "v differ by %.2e" % dv)
                    check(len(values) == len(rvt) and dvt < tol, "vt differ by %.2e" % dvt)
                    k, faces, tex = 0, [], []
                    for s in sizes:
                        faces.append(list(verts[k:k + s]))
                        tex.append(list(value_indices[k:k + s]))
                        k += s
                    check(faces == rf and tex == rft, "faces or f v/vt references differ")
                    print("ok %s: %d v (%.1e), %d vt (%.1e)" % (name, len(points), dv, len(values), dvt))
                except (Bad, struct.error) as e:
                    print("FAILED %s: %s" % (name, e))
                    failures += 1
        for p in (ref, fps):
            os.remove(p)
    os.remove(dome)
    os.remove(sphere)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
