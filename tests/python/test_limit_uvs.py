"""Limit UVs through the Python module far_polar (Refiner.limit_uvs).

Checked against things computed without the module's face-varying limit code:
  - a channel without seams whose values are two coordinates of the points
    (closed meshes, smooth modes): its limit is those coordinates of the limit
    positions (Refiner.limit: the limit stencils), poles included;
  - polar_refine --limit-positions writes the same vt (%.17g) and f v/vt;
  - a seam: the UV sphere of Blender's layout keeps u = 0 and u = 1 on its
    two sides of the u-seam, and its pole's fan corners keep their n values;
  - in mode 'all' (linear) the limits are the refined values.
Run by ctest (python.pytest) with PYTHONPATH=build/python.
"""
import os
import pathlib
import subprocess
import tempfile

import numpy as np
import pytest

import far_polar as fp

ROOT = pathlib.Path(__file__).resolve().parents[2]
TOOL = os.environ.get("FAR_POLAR_POLAR_REFINE", str(ROOT / "build" / "bin" / "polar_refine"))


def data(name):
    return str(ROOT / "data" / name)


def with_uvs(mesh, uvs, uv_indices=None, fvar_interpolation="none"):
    return fp.Mesh(mesh.points, mesh.face_sizes, mesh.face_vertices, creases=mesh.creases,
                   corners=mesh.corners, holes=mesh.holes, boundary=mesh.boundary,
                   uvs=uvs, uv_indices=uv_indices, fvar_interpolation=fvar_interpolation,
                   name=mesh.name)


@pytest.mark.parametrize("name,axes", [("globe.obj", [0, 2]), ("finger_tips.obj", [0, 1])])
@pytest.mark.parametrize("mode", ["none", "corners-only", "boundaries"])
def test_seamless_limit_uvs_are_the_limit_positions_coordinates(name, axes, mode):
    m = fp.read_obj(data(name))
    r = fp.Refiner(with_uvs(m, m.points[:, axes], fvar_interpolation=mode))
    r.refine(2)
    assert r.num_poles > 0 and r.uv_pole_continuous().all()
    scale = np.abs(m.points).max()
    for L in range(0, 3):
        values, uvi = r.limit_uvs(L)
        ref_values, ref_uvi = r.refine_uvs(L)
        fs, fv = r.faces(L)
        assert values.dtype == np.float64 and uvi.dtype == np.int32
        assert values.shape == ref_values.shape and (uvi == ref_uvi).all()
        want = r.limit(L)["positions"][fv][:, axes]
        assert np.abs(values[uvi] - want).max() <= 1e-12 * scale, (name, mode, L)
        if L > 0:  # the limit is not the refined mesh
            assert np.abs(values - ref_values).max() > 1e-4 * scale


def write_uv_sphere(path, n=8, rings=6):
    """Blender's UV sphere layout (tests/uvMeshes.h UvSphere): a u-seam, and a
    value per fan triangle at each pole (u of the triangle's centre)."""
    R = rings - 1
    lines = ["t facevaryinginterpolateboundary 1/0/0 1", "v 0 0 1"]
    for i in range(1, R + 1):
        phi = np.pi * i / rings
        for j in range(n):
            t = 2 * np.pi * j / n
            lines.append("v %.17g %.17g %.17g" % (np.sin(phi) * np.cos(t),
                                                  np.sin(phi) * np.sin(t), np.cos(phi)))
    lines.append("v 0 0 -1")
    for i in range(1, R + 1):
        for j in range(n + 1):
            lines.append("vt %.17g %.17g" % (j / n, 1 - i / rings))
    for j in range(n):
        lines.append("vt %.17g 1" % ((j + 0.5) / n))
    for j in range(n):
        lines.append("vt %.17g 0" % ((j + 0.5) / n))
    vid = lambda i, j: 2 + (i - 1) * n + j % n  # 1-based
    tid = lambda i, j: 1 + (i - 1) * (n + 1) + j
    north, south = R * (n + 1) + 1, R * (n + 1) + n + 1
    for j in range(n):
        lines.append("f 1/%d %d/%d %d/%d" % (north + j, vid(1, j), tid(1, j), vid(1, j + 1),
                                             tid(1, j + 1)))
    for i in range(1, R):
        for j in range(n):
            c = [(vid(i, j), tid(i, j)), (vid(i + 1, j), tid(i + 1, j)),
                 (vid(i + 1, j + 1), tid(i + 1, j + 1)), (vid(i, j + 1), tid(i, j + 1))]
            lines.append("f " + " ".join("%d/%d" % x for x in c))
    for j in range(n):
        lines.append("f %d/%d %d/%d %d/%d" % (2 + R * n, south + j, vid(R, j + 1), tid(R, j + 1),
                                              vid(R, j), tid(R, j)))
    pathlib.Path(path).write_text("\n".join(lines) + "\n")


def parse_vt(path):
    vt, idx = [], []
    for line in open(path):
        t = line.split()
        if t and t[0] == "vt":
            vt.append([float(x) for x in t[1:3]])
        elif t and t[0] == "f":
            idx += [int(x.split("/")[1]) - 1 for x in t[1:]]
    return np.array(vt), np.array(idx)


def test_seam_sides_and_pole_values_kept_and_tool_writes_the_same():
    with tempfile.TemporaryDirectory() as tmp:
        src, out = os.path.join(tmp, "sphere.obj"), os.path.join(tmp, "out.obj")
        write_uv_sphere(src)
        r = fp.Refiner(fp.read_obj(src))
        r.refine(3)
        values, uvi = r.limit_uvs(3)
        ref, _ = r.refine_uvs(3)
        fs, fv = r.faces(3)
        # The u-seam: its two sides keep u = 0 and u = 1 (to rounding: Far's
        # boundary rules and their limits keep a constant u).
        on_seam = np.where((ref[:, 0] == 0) | (ref[:, 0] == 1))[0]
        seam_values = np.unique(uvi[np.isin(uvi, on_seam)])
        assert len(seam_values) > 20
        assert np.abs(values[seam_values, 0] - ref[seam_values, 0]).max() <= 1e-14
        # The poles (vertex 0 and the last control vertex): n = 8 values each,
        # the fan triangles' own (j + 1/2) / 8 (the linear fan rule keeps them).
        for pole, v in ((0, 1.0), (r.num_vertices(0) - 1, 0.0)):
            at = uvi[fv == pole]
            assert len(at) == 8 * 2 ** 3
            got = np.unique(values[at], axis=0)
            want = np.array([[(j + 0.5) / 8, v] for j in range(8)])
            assert got.shape == (8, 2) and np.abs(got - want).max() <= 1e-14
        assert np.abs(values - ref).max() > 1e-3
        done = subprocess.run([TOOL, src, "--level", "3", "--limit-positions", "--out", out],
                              capture_output=True, text=True)
        assert done.returncode == 0, done.stderr
        vt, idx = parse_vt(out)
        assert (vt == values).all() and (idx == uvi).all()


def test_linear_mode_limits_are_the_refined_values_and_bad_channel_raises():
    m = fp.read_obj(data("globe_uv.obj"))
    r = fp.Refiner(with_uvs(m, m.uvs(0)[0], m.uvs(0)[1], fvar_interpolation="all"))
    r.refine(2)
    values, uvi = r.limit_uvs(2)
    ref, ref_uvi = r.refine_uvs(2)
    assert (uvi == ref_uvi).all() and np.abs(values - ref).max() <= 1e-14
    with pytest.raises(ValueError, match="UV channel 1 does not exist"):
        r.limit_uvs(2, channel=1)
