"""Refiner.tessellate() and Refiner.surface() of the Python module.

tessellate(n) is polar_refine --tessellate n (compared with the tool's output,
%.17g, exactly) and a closed surface on the globe; surface(face).evaluate is
checked against the limit stencils (Refiner.limit(0): the limit of every
control vertex, an independent computation) at the corners of every quad,
against finite differences for Du and Dv, and against the tessellation's points
and normals on the quads' sample grids.

    PYTHONPATH=build/python /usr/bin/python3 -m pytest -q tests/python/test_tessellate.py
"""
import os
import pathlib
import subprocess
import warnings

import numpy as np
import pytest

import far_polar as fp

ROOT = pathlib.Path(__file__).resolve().parents[2]
TOOL = os.environ.get("FAR_POLAR_POLAR_REFINE", str(ROOT / "build" / "bin" / "polar_refine"))
SHAPES = ROOT / "tests" / "data" / "opensubdiv-shapes"


def data(name):
    return str(ROOT / "data" / name)


def parse_obj(path):
    """v, vn, vt and f (v, v//n, v/t/n; 1-based) of an OBJ written by polar_refine."""
    v, vn, vt, sizes, verts, uvs = [], [], [], [], [], []
    for line in open(path):
        t = line.split()
        if not t:
            continue
        if t[0] == "v":
            v.append([float(x) for x in t[1:4]])
        elif t[0] == "vn":
            vn.append([float(x) for x in t[1:4]])
        elif t[0] == "vt":
            vt.append([float(x) for x in t[1:3]])
        elif t[0] == "f":
            sizes.append(len(t) - 1)
            verts += [int(x.split("/")[0]) - 1 for x in t[1:]]
            uvs += [int(x.split("/")[1]) - 1 for x in t[1:] if x.split("/")[1]]
    return (np.array(v), np.array(vn), np.array(vt), np.array(sizes), np.array(verts),
            np.array(uvs))


def edge_uses(sizes, verts):
    uses = {}
    o = 0
    for s in sizes:
        for k in range(s):
            a, b = verts[o + k], verts[o + (k + 1) % s]
            e = (min(a, b), max(a, b))
            uses[e] = uses.get(e, 0) + 1
        o += s
    return uses


@pytest.mark.parametrize("name", ["globe.obj", "globe_uv.obj"])
def test_tessellate_equals_polar_refine_tessellate(tmp_path, name):
    out = tmp_path / "t.obj"
    p = subprocess.run([TOOL, data(name), "--tessellate", "6", "--out", str(out)],
                       capture_output=True, text=True)
    assert p.returncode == 0, p.stderr
    with warnings.catch_warnings(record=True) as w:
        warnings.simplefilter("always")
        t = fp.Refiner(fp.read_obj(data(name))).tessellate(6)
    v, vn, vt, sizes, verts, uvs = parse_obj(out)
    assert t["rate"] == 6
    assert np.array_equal(t["positions"], v)
    assert np.array_equal(t["normals"], vn)
    assert np.array_equal(t["face_sizes"], sizes)
    assert np.array_equal(t["face_vertices"], verts)
    assert not w and p.stderr == ""
    if "uvs" in t:  # globe_uv: the tool's vt
        assert np.array_equal(t["uvs"], vt)
        assert np.array_equal(t["face_uvs"], uvs)
        assert t["polar_uv_faces"] > 0
    else:
        assert len(vt) == 0


def test_tessellate_globe_is_closed():
    t = fp.Refiner(fp.read_obj(data("globe.obj"))).tessellate(7)  # rounds up to 8
    assert t["rate"] == 8
    uses = edge_uses(t["face_sizes"], t["face_vertices"])
    assert set(uses.values()) == {2}
    V, E, F = len(t["positions"]), len(uses), len(t["face_sizes"])
    assert V - E + F == 2
    assert np.allclose(np.linalg.norm(t["normals"], axis=1), 1.0, atol=1e-14)


# (Not the bishop: at its sharpness-6 creases Far's level-0 limit masks are
# not the limit, 1.6e-4 away from Bfr's surfaces, which isolate them.)
@pytest.mark.parametrize("name", ["globe.obj", "finger_tips.obj", "cap_valence20.obj"])
def test_surface_corners_are_the_limit_of_the_control_vertices(name):
    r = fp.Refiner(fp.read_obj(data(name)))
    lim = r.limit(0)
    sizes, verts = r.faces(0, holes=True)
    offsets = np.concatenate([[0], np.cumsum(sizes)])
    corners = [(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)]
    worst_p, worst_n, polar = 0.0, 0.0, 0
    for f in np.nonzero(sizes == 4)[0]:
        s = r.surface(int(f))
        polar += s.is_polar
        u = np.array([c[0] for c in corners])
        v = np.array([c[1] for c in corners])
        P, Du, Dv = s.evaluate(u, v)
        n = np.cross(Du, Dv)
        n /= np.linalg.norm(n, axis=1)[:, None]
        fv = verts[offsets[f]:offsets[f] + 4]
        worst_p = max(worst_p, np.abs(P - lim["positions"][fv]).max())
        worst_n = max(worst_n, (1.0 - np.abs(np.sum(n * lim["normals"][fv], axis=1))).max())
    assert polar > 0
    assert worst_p < 1e-12
    # Bfr's patches at extraordinary corners (approximation level 2) have the
    # limit point there but not exactly the limit tangents: 3e-10 in 1 - |cos|
    # on finger_tips (an angle of 2.5e-5), rounding elsewhere.
    assert worst_n < 1e-8


def test_surface_derivatives_are_finite_differences():
    r = fp.Refiner(fp.read_obj(data("globe.obj")))
    sizes, _ = r.faces(0, holes=True)
    checked = set()
    for f in range(len(sizes)):
        s = r.surface(f)
        if s.face_size != 4 or s.is_polar in checked:
            continue
        checked.add(s.is_polar)
        h, (u, v) = 1e-6, (0.3, 0.6)
        P, Du, Dv = s.evaluate(u, v)
        assert P.shape == (3,)
        fd_u = (s.evaluate(u + h, v)[0] - s.evaluate(u - h, v)[0]) / (2 * h)
        fd_v = (s.evaluate(u, v + h)[0] - s.evaluate(u, v - h)[0]) / (2 * h)
        assert np.abs(fd_u - Du).max() < 1e-7
        assert np.abs(fd_v - Dv).max() < 1e-7
    assert checked == {True, False}


def test_tessellation_points_are_surface_evaluations_on_the_quad_grids():
    r = fp.Refiner(fp.read_obj(data("globe.obj")))
    t = r.tessellate(4)
    R = t["rate"]
    sizes, _ = r.faces(0, holes=True)
    g = np.arange(R + 1) / R
    u, v = [a.ravel() for a in np.meshgrid(g, g)]
    pos = t["positions"]
    worst_p, worst_n = 0.0, 0.0
    for f in np.nonzero(sizes == 4)[0][::7]:
        P, Du, Dv = r.surface(int(f)).evaluate(u, v)
        n = np.cross(Du, Dv)
        n /= np.linalg.norm(n, axis=1)[:, None]
        d = np.linalg.norm(pos[None, :, :] - P[:, None, :], axis=2)
        near = d.argmin(axis=1)
        worst_p = max(worst_p, d.min(axis=1).max())
        worst_n = max(worst_n, np.abs(t["normals"][near] - n).max())
    assert worst_p < 1e-12
    assert worst_n < 1e-9  # the normal of whichever face evaluated the point first


def test_surface_refuses_holes_and_faces_out_of_range():
    r = fp.Refiner(fp.read_obj(str(SHAPES / "catmark_hole_test1.obj")))
    mesh = fp.read_obj(str(SHAPES / "catmark_hole_test1.obj"))
    holes = np.nonzero(r.hole_faces(0))[0]
    assert len(holes) > 0
    with pytest.raises(ValueError, match="is a hole"):
        r.surface(int(holes[0]))
    with pytest.raises(ValueError, match="out of range"):
        r.surface(10**6)
    t = r.tessellate(2)
    assert not set(t["control_face"].tolist()) & set(holes.tolist())
    assert mesh is not None


def test_valence2_interior_faces():
    # OpenSubdiv 3.5.0's Bfr crashes making these faces' surfaces: the
    # factory makes them from Far's patches, and the tessellation and
    # surface() agree there.
    r = fp.Refiner(fp.read_obj(str(SHAPES / "catmark_val2_interior.obj")))
    t = r.tessellate(2)
    assert len(t["face_sizes"]) > 0
    # The faces with a corner at a valence-2 interior vertex (two faces, each
    # of its two edges shared by two faces) are Far's patches; their corners
    # are off the limit points (and Bfr's neighbours) by about 2^-6 of a face.
    sizes, verts = r.faces(0, holes=True)[:2]
    fstart = np.concatenate([[0], np.cumsum(sizes)])
    faces = [verts[fstart[f]:fstart[f + 1]].tolist() for f in range(len(sizes))]
    edges = {}
    for fv in faces:
        for a, b in zip(fv, fv[1:] + fv[:1]):
            edges[frozenset((a, b))] = edges.get(frozenset((a, b)), 0) + 1
    ring = {}
    for e, n in edges.items():
        for v in e:
            ring.setdefault(v, []).append(n)
    val2 = {v for v, ns in ring.items() if len(ns) == 2 and all(n == 2 for n in ns)}
    starts = np.concatenate([[0], np.cumsum(t["face_sizes"])])
    checked, far = 0, 0
    for f, fv in enumerate(faces):
        s = r.surface(f)
        facets = np.nonzero(t["control_face"] == f)[0]
        if s.face_size != 4 or len(facets) == 0:
            continue
        ids = np.concatenate([t["face_vertices"][starts[q]:starts[q + 1]] for q in facets])
        pts = t["positions"][ids]
        # welded points come from the first face that reaches them: a Far
        # face's neighbours see its corners and edges
        near = any(set(fv) & set(g) for g in faces if set(g) & val2)
        tol = 2.5e-3 if near else 1e-9
        far += tol > 1e-9
        for u, v in [(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0), (0.5, 0.5)]:
            P = s.evaluate(u, v)[0]
            assert np.min(np.linalg.norm(pts - P, axis=1)) < tol
        checked += 1
    assert checked > 0 and far > 0
